"""Results that plug in (components' __geo_interface__, to_shapely, to_geojson, plot) and GeoJSON
features through `batch` (parts.geojson), round trips with the properties kept."""
import json
import warnings
import subprocess

import numpy as np
import pytest

import alphadecomp as ad


@pytest.fixture(scope="module")
def result():
    return ad.decompose(*ad.demo_shape("animal"))


@pytest.fixture(scope="module")
def holed():
    return ad.decompose(*ad.demo_shape("holes"))


def ring_area(ring):
    x, y = np.asarray(ring)[:, 0], np.asarray(ring)[:, 1]
    return 0.5 * float(np.dot(x, np.roll(y, -1)) - np.dot(y, np.roll(x, -1)))


def test_parts_are_still_outer_holes_pairs(result):
    for i, part in enumerate(result.components):
        outer, holes = part
        assert outer is part.outer and holes is part.holes and part.index == i
        assert part.area == pytest.approx(ring_area(outer) + sum(ring_area(h) for h in holes), rel=1e-12)
    assert isinstance(result.components, list) and isinstance(result.components[0], tuple)


def test_geo_interface_of_each_part_and_of_the_components(holed):
    for part in holed.components:
        g = part.__geo_interface__
        assert g["type"] == "Polygon"
        assert all(ring[0] == ring[-1] for ring in g["coordinates"])
        assert ring_area(g["coordinates"][0]) > 0  # RFC 7946: exterior counter-clockwise
        assert all(ring_area(h) < 0 for h in g["coordinates"][1:])
        json.dumps(g)  # plain JSON data
    gc = holed.components.__geo_interface__
    assert gc["type"] == "GeometryCollection" and len(gc["geometries"]) == len(holed.components)


def test_to_shapely(holed):
    shapely_geometry = pytest.importorskip("shapely.geometry")
    polygons = holed.components.to_shapely()
    assert all(p.is_valid for p in polygons)
    assert sum(p.area for p in polygons) == pytest.approx(holed.shape.area, rel=1e-12)
    assert shapely_geometry.shape(holed.components[0]).equals(holed.components[0].to_shapely())
    whole = shapely_geometry.shape(holed.shape)
    assert whole.area == pytest.approx(holed.shape.area, rel=1e-12)


def test_to_geojson_one_feature_per_part(result):
    fc = result.to_geojson()
    assert fc["type"] == "FeatureCollection" and len(fc["features"]) == len(result.components)
    for i, (f, part) in enumerate(zip(fc["features"], result.components)):
        props = f["properties"]
        assert props["part"] == i and props["area"] == part.area and props["cuts"] == list(part.cuts)
        assert 0 <= props["concavity"] < 1  # ACD's measure: alpha-decomposition's parts may exceed tau in it
        assert f["geometry"] == json.loads(json.dumps(part.__geo_interface__))
    # Every cut bounds two parts.
    owners = [i for f in fc["features"] for i in f["properties"]["cuts"]]
    assert sorted(owners) == sorted(list(range(len(result.cuts))) * 2)
    assert result.__geo_interface__ == fc


def test_acd_parts_are_within_tau_in_their_own_concavity():
    r = ad.decompose(*ad.demo_shape("animal"), method="acd", tau=0.04)
    assert all(f["properties"]["concavity"] <= 0.04 * (1 + 1e-9) for f in r.to_geojson()["features"])


def test_a_hole_joined_by_a_cut_is_a_hole_again(holed):
    shapely_geometry = pytest.importorskip("shapely.geometry")
    walked_twice = [p for p in holed.components if not p.holes and not shapely_geometry.Polygon(p.outer).is_valid]
    for part in walked_twice:
        polygon = part.to_shapely()
        assert polygon.is_valid and len(polygon.interiors) >= 1
        assert polygon.area == pytest.approx(part.area, rel=1e-12)


def test_to_geojson_with_source_properties(result):
    fc = result.to_geojson(properties={"name": "animal", "area": 1, "part": "x"}, id="a1")
    f = fc["features"][0]
    assert f["id"] == "a1"
    assert list(f["properties"]) == ["name", "source_area", "source_part", "part", "area", "concavity", "cuts"]


def test_geopandas_reads_the_result(result):
    gpd = pytest.importorskip("geopandas")
    frame = gpd.GeoDataFrame.from_features(result)
    assert len(frame) == len(result.components)
    assert frame.geometry.area.sum() == pytest.approx(result.shape.area, rel=1e-12)


def test_plot_draws_on_given_axes(result):
    plt = pytest.importorskip("matplotlib.pyplot")
    fig, ax = plt.subplots()
    assert result.plot(ax) is ax
    assert len(ax.patches) == len(result.components)
    plt.close(fig)


# ---------------------------------------------------------------- batch

SOURCE = {
    "type": "FeatureCollection",
    "features": [
        {"type": "Feature", "id": "house-7", "properties": {"name": "L", "area": 99, "storeys": 3},
         "geometry": {"type": "Polygon", "coordinates": [[[500000.1, 4100000.3], [500010.7, 4100000.3],
                                                           [500010.7, 4100002.9], [500002.9, 4100002.9],
                                                           [500002.9, 4100010.1], [500000.1, 4100010.1],
                                                           [500000.1, 4100000.3]]]}},
        {"type": "Feature", "id": 8, "properties": {"name": "broken"},
         "geometry": {"type": "Polygon", "coordinates": [[[0, 0], [1, 0], "x"]]}},
        {"type": "Feature", "properties": None,
         "geometry": {"type": "MultiPolygon", "coordinates": [[[[7.25, 46.5], [7.26, 46.5], [7.26, 46.51],
                                                                 [7.255, 46.505], [7.25, 46.51], [7.25, 46.5]]]]}},
        {"type": "Feature", "properties": {"name": "point"}, "geometry": {"type": "Point", "coordinates": [0, 0]}},
    ],
}


@pytest.fixture(scope="module")
def batch_run(cli, tmp_path_factory):
    d = tmp_path_factory.mktemp("gis")
    (d / "shapes.geojson").write_text(json.dumps(SOURCE, indent=1))
    run = subprocess.run([cli, "batch", str(d / "shapes.geojson"), "-o", str(d / "out"), "--no-svg"],
                         capture_output=True, text=True)
    return d, run


def test_batch_writes_parts_per_feature(batch_run):
    d, run = batch_run
    assert run.returncode == 2, run.stderr  # two features failed, the rest went on
    parts = json.loads((d / "out" / "parts.geojson").read_text())
    results = [json.loads(line) for line in (d / "out" / "results.jsonl").read_text().splitlines()]
    assert [r["input"] for r in results] == [f"{d / 'shapes.geojson'}#features[{i}]" for i in range(4)]
    by_source = {}
    for f in parts["features"]:
        by_source.setdefault(json.dumps(f.get("id")) + json.dumps(f["properties"].get("name")), []).append(f)
    house = by_source['"house-7""L"']
    assert [f["properties"]["part"] for f in house] == list(range(len(results[0]["components"])))
    for f in house:
        assert f["id"] == "house-7"
        assert list(f["properties"])[:3] == ["name", "source_area", "storeys"]
        assert f["properties"]["source_area"] == 99 and f["properties"]["storeys"] == 3
    assert sum(f["properties"]["area"] for f in house) == pytest.approx(10.6 * 2.6 + 2.8 * 7.2, rel=1e-9)


def test_batch_parts_keep_the_input_coordinates_exactly(batch_run):
    d, _ = batch_run
    parts = json.loads((d / "out" / "parts.geojson").read_text())
    source_vertices = {tuple(v) for f in SOURCE["features"][:1] for v in f["geometry"]["coordinates"][0]}
    house = [f for f in parts["features"] if f.get("id") == "house-7"]
    written = {tuple(v) for f in house for ring in f["geometry"]["coordinates"] for v in ring}
    assert written == source_vertices  # bit for bit: no CRS change, no rounding


def test_batch_records_failed_features(batch_run):
    d, run = batch_run
    parts = json.loads((d / "out" / "parts.geojson").read_text())
    failed = [f for f in parts["features"] if f["geometry"] is None]
    assert [f.get("id") for f in failed] == [8, None]
    assert "features[1].geometry.coordinates[0]: a position needs [x, y] (vertex 2)" in failed[0]["properties"]["error"]
    assert "features[3]" in failed[1]["properties"]["error"] and "Point" in failed[1]["properties"]["error"]
    assert "2 of 4 shapes failed" in run.stderr


def test_batch_parts_read_back_with_gdal(batch_run):
    gpd = pytest.importorskip("geopandas")
    d, _ = batch_run
    frame = gpd.read_file(d / "out" / "parts.geojson")
    assert {"name", "part", "area", "concavity"} <= set(frame.columns)
    ok = frame[frame.geometry.notna()]
    with warnings.catch_warnings():  # GeoJSON is read as EPSG:4326; the areas are planar all the same
        warnings.simplefilter("ignore")
        assert ((ok.geometry.area - ok["area"]).abs() <= 1e-9 * ok["area"]).all()


def test_python_and_batch_write_the_same_parts(batch_run):
    d, _ = batch_run
    parts = json.loads((d / "out" / "parts.geojson").read_text())
    lake = [f for f in parts["features"] if f["properties"].get("part") is not None and "id" not in f]
    r = ad.decompose(SOURCE["features"][2]["geometry"])
    mine = r.to_geojson()["features"]
    assert len(lake) == len(mine)
    for written, computed in zip(lake, mine):
        assert written["properties"] == pytest.approx(computed["properties"], rel=1e-9)
