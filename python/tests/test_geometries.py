"""decompose() of geometries: shapely objects, geopandas rows and series items, GeoJSON dicts, and
anything else with __geo_interface__, read by the library's GeoJSON reader."""
import json

import numpy as np
import pytest

import alphadecomp as ad

shapely_geometry = pytest.importorskip("shapely.geometry")

L_OUTER = [(0, 0), (10, 0), (10, 2), (2, 2), (2, 10), (0, 10)]
HOLE = [(0.5, 0.5), (0.5, 1.5), (1.5, 1.5), (1.5, 0.5)]


def report(result):
    return result.json(timing=False)


@pytest.fixture(scope="module")
def from_rings():
    return ad.decompose(np.array(L_OUTER, dtype=float), [np.array(HOLE, dtype=float)])


class GeoStandIn:
    """The least a library needs to offer: an object with __geo_interface__ (geopandas-style)."""

    def __init__(self, geometry):
        self.__geo_interface__ = geometry


def polygon_dict():
    return {"type": "Polygon", "coordinates": [L_OUTER + L_OUTER[:1], HOLE + HOLE[:1]]}


def test_shapely_polygon_equals_rings(from_rings):
    assert report(ad.decompose(shapely_geometry.Polygon(L_OUTER, [HOLE]))) == report(from_rings)


def test_shapely_multipolygon_of_one_polygon(from_rings):
    mp = shapely_geometry.MultiPolygon([shapely_geometry.Polygon(L_OUTER, [HOLE])])
    assert report(ad.decompose(mp)) == report(from_rings)


def test_multipolygon_of_pieces_apart_is_refused():
    mp = shapely_geometry.MultiPolygon([shapely_geometry.Polygon(L_OUTER),
                                        shapely_geometry.box(20, 20, 30, 30)])
    with pytest.raises(ad.InputError, match=r"holds 2 polygons, 2 pieces apart; decompose each"):
        ad.decompose(mp)
    parts = ad.decompose_many(list(mp.geoms))
    assert [len(r.shape.outer) for r in parts] == [6, 4]


@pytest.mark.parametrize("wrap", ["dict", "feature", "collection", "stand-in", "json-round-trip"])
def test_geojson_dicts_and_stand_ins(wrap, from_rings):
    g = polygon_dict()
    item = {
        "dict": g,
        "feature": {"type": "Feature", "properties": {"name": "L"}, "geometry": g},
        "collection": {"type": "FeatureCollection", "features": [{"type": "Feature", "properties": {}, "geometry": g}]},
        "stand-in": GeoStandIn(g),
        "json-round-trip": json.loads(json.dumps(g)),
    }[wrap]
    assert report(ad.decompose(item)) == report(from_rings)


def test_numpy_coordinates_inside_a_geometry(from_rings):
    g = {"type": "Polygon", "coordinates": [np.array(L_OUTER, dtype=np.float32), np.array(HOLE)]}
    assert report(ad.decompose(g)) == report(from_rings)


def test_outer_and_holes_in_one_tuple(from_rings):
    pair = (np.array(L_OUTER, dtype=float), [np.array(HOLE, dtype=float)])
    assert report(ad.decompose(pair)) == report(from_rings)


def test_geopandas_rows_and_series_items(from_rings):
    gpd = pytest.importorskip("geopandas")
    frame = gpd.GeoDataFrame({"name": ["L", "box"]},
                             geometry=[shapely_geometry.Polygon(L_OUTER, [HOLE]), shapely_geometry.box(0, 0, 3, 1)])
    assert report(ad.decompose(frame.geometry.iloc[0])) == report(from_rings)  # a GeoSeries item
    assert report(ad.decompose(frame.iloc[0].geometry)) == report(from_rings)  # a row's geometry
    feature = next(frame.iterfeatures())                                      # a row as a Feature
    assert report(ad.decompose(feature)) == report(from_rings)
    results = ad.decompose_many(frame.geometry, jobs=2)                       # a whole GeoSeries
    assert [len(r.components) for r in results] == [len(from_rings.components), 1]


@pytest.mark.parametrize("geometry, message", [
    ({"type": "Polygon", "coordinates": [[[0, 0], [1, 0], [float("nan"), 1], [0, 0]]]},
     r"^coordinates\[0\]: coordinate is not a number \(vertex 2\)$"),
    ({"type": "Polygon", "coordinates": [[[0, 0], [4, 0], [4, 4], [0, 0]], [[1, 1], [2], [2, 1.5], [1, 1]]]},
     r"^coordinates\[1\]: a position needs \[x, y\] \(vertex 1\)$"),
    ({"type": "MultiPolygon", "coordinates": [[[[0, 0], [1, 0], [1, 1], [0, 0]]], [[[0, 0], [1, 0]]]]},
     r"coordinates\[1\]\[0\]"),
    ({"type": "Point", "coordinates": [0, 0]}, r"unsupported GeoJSON type 'Point'"),
    ({"type": "Feature", "geometry": None}, r"the feature has no geometry \(null\)"),
    ({"type": "Polygon", "coordinates": [[[0, 0], [1, 0], {1, 2}]]}, r"cannot read a value of type set"),
])
def test_bad_geometries_name_the_ring_and_vertex(geometry, message):
    with pytest.raises(ad.InputError, match=message) as e:
        ad.decompose(geometry)
    if "vertex" in message:
        assert e.value.vertex >= 0


def test_errors_are_the_files_errors(tmp_path):
    bad = {"type": "Polygon", "coordinates": [[[0, 0], [4, 0], [4, 4], [0, 0]], [[1, 1], [2], [2, 1.5], [1, 1]]]}
    path = tmp_path / "bad.geojson"
    path.write_text(json.dumps(bad))
    with pytest.raises(ad.InputError) as from_file:
        ad.load(path)
    with pytest.raises(ad.InputError) as from_memory:
        ad.decompose(bad)
    assert from_file.value.message == from_memory.value.message
    assert from_file.value.vertex == from_memory.value.vertex


def test_deep_nesting_is_refused():
    deep = []
    for _ in range(200):
        deep = [deep]
    with pytest.raises(ad.InputError, match="nested deeper than 64 levels"):
        ad.decompose({"type": "Polygon", "coordinates": deep})


def test_the_other_calls_take_geometries_too():
    p = shapely_geometry.Polygon(L_OUTER)
    assert ad.normalize(p).vertex_count == 6
    assert len(ad.features(p)) >= 1
    assert ad.bridges(p, alpha=0.1).check() == ""
