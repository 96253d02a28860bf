"""alphadecomp.decompose(): the result object, its invariants and its agreement with the CLI."""
import json
import subprocess
import threading

import numpy as np
import pytest

import alphadecomp as ad

TAU = 0.05


def ring_area(r):
    x, y = r[:, 0], r[:, 1]
    return 0.5 * float(np.dot(x, np.roll(y, -1)) - np.dot(y, np.roll(x, -1)))


def polygon_area(outer, holes):
    return ring_area(outer) + sum(ring_area(h) for h in holes)  # holes are CW: negative


def wkt(outer, holes):
    def ring(r):
        pts = list(r) + [r[0]]
        return "(" + ", ".join(f"{float(x)!r} {float(y)!r}" for x, y in pts) + ")"

    return "POLYGON (" + ", ".join(ring(r) for r in [outer, *holes]) + ")"


@pytest.fixture(scope="module")
def comb():
    return ad.demo_shape("comb")


def test_module_metadata():
    assert ad.__version__.count(".") == 2
    assert issubclass(ad.InputError, ValueError)
    assert issubclass(ad.GeometryError, ValueError)
    assert "comb" in ad.demo_shape_names()


def test_components_tile_the_shape(comb):
    r = ad.decompose(*comb)
    assert r.check() == ""
    assert len(r.components) > 1 and len(r) == len(r.components)
    for outer, holes in r.components:
        assert isinstance(outer, np.ndarray) and outer.dtype == np.float64
        assert outer.ndim == 2 and outer.shape[1] == 2 and outer.shape[0] >= 3
        assert ring_area(outer) > 0  # CCW
        assert isinstance(holes, list)
    total = sum(polygon_area(o, h) for o, h in r.components)
    assert total == pytest.approx(r.shape.area, rel=1e-12)


def test_cuts_and_minima(comb):
    r = ad.decompose(*comb)
    # Non-crossing diagonals of a polygon without holes: each adds one piece.
    assert len(r.cuts) == len(r.components) - 1
    assert r.cut_segments.shape == (len(r.cuts), 2, 2)
    for c, seg in zip(r.cuts, r.cut_segments):
        assert seg.tolist() == [list(c.a), list(c.b)]
        assert c.score >= 0
        for b, i in (c.from_vertex, c.to_vertex):
            assert tuple(r.shape.boundary(b)[i]) in (c.a, c.b)
    concavities = [m.concavity for m in r.pocket_minima]
    assert concavities == sorted(concavities, reverse=True)
    assert r.intolerable_minima, "the comb's teeth make intolerable minima"
    assert all(m.concavity > TAU for m in r.intolerable_minima)
    assert {m.vertex for m in r.intolerable_minima} <= {m.vertex for m in r.pocket_minima}
    for m in r.pocket_minima:
        assert tuple(r.shape.boundary(m.vertex[0])[m.vertex[1]]) == m.point


def test_timings_stats_and_json(comb):
    r = ad.decompose(*comb)
    assert set(r.timings) == {"sources", "bridges_pockets", "cuts", "total"}
    assert all(v >= 0 for v in r.timings.values())
    assert r.timings["total"] >= r.timings["cuts"]
    assert r.stats["components"] == len(r.components)
    assert r.stats["unresolved"] == 0
    j = json.loads(r.json(input="comb"))
    assert j["input"] == "comb"
    assert j["params"]["method"] == "alpha" and j["params"]["tau"] == TAU
    assert [c["outer"] for c in j["components"]] == [o.tolist() for o, _ in r.components]
    assert len(j["pocket_minima"]) == len(r.pocket_minima)
    assert "timing_ms" in j and "timing_ms" not in json.loads(r.json(timing=False))
    assert "\n" not in r.json(indent=-1).rstrip("\n")
    assert r.svg().startswith("<svg")


def test_convex_shape_is_one_component():
    square = np.array([[0, 0], [4, 0], [4, 4], [0, 4]])  # integers are converted
    r = ad.decompose(square)
    assert len(r.components) == 1 and r.cuts == [] and r.intolerable_minima == []
    np.testing.assert_array_equal(r.components[0][0], square.astype(float))


def test_list_input_and_clockwise_input_are_normalised():
    cw = [[0.0, 0.0], [0.0, 3.0], [3.0, 3.0], [3.0, 0.0]]
    s = ad.normalize(cw)
    assert ring_area(s.outer) > 0
    assert s.outer[0].tolist() == [0.0, 0.0]  # canonical start
    assert s.diameter == pytest.approx(3 * 2**0.5)


def test_holes_stay_holes_or_are_cut_open():
    outer, holes = ad.demo_shape("holes")
    assert holes
    r = ad.decompose(outer, holes)
    assert r.check() == ""
    assert sum(polygon_area(o, h) for o, h in r.components) == pytest.approx(r.shape.area, rel=1e-12)
    for _, hs in r.components:
        for h in hs:
            assert ring_area(h) < 0


def test_normalized_shape_can_be_passed_again(comb):
    shape = ad.normalize(*comb)
    a = ad.decompose(shape).json(timing=False)
    b = ad.decompose(*comb).json(timing=False)
    assert a == b
    with pytest.raises(ad.InputError, match="holes"):
        ad.decompose(shape, [np.zeros((3, 2))])


def test_alpha_forms():
    outer, holes = ad.demo_shape("animal")
    assert ad.decompose(outer, holes, alpha=0.2).alphas == [0.2]
    assert ad.decompose(outer, holes, alphas=[0.3, 0.1, 0.3]).alphas == [0.1, 0.3]
    r = ad.decompose(outer, holes, alpha=(0.1, 0.4), steps=3)
    assert r.alphas[0] == pytest.approx(0.1) and r.alphas[-1] == pytest.approx(0.4) and len(r.alphas) == 3
    continuous = ad.decompose(outer, holes, steps=0)
    assert len(continuous.alphas) > 2 and continuous.check() == ""


@pytest.mark.parametrize("solver", ["dp", "exact"])
@pytest.mark.parametrize("engine", ["medial", "convolution"])
def test_solvers_and_engines(solver, engine):
    r = ad.decompose(*ad.demo_shape("star"), solver=solver, engine=engine)
    assert r.check() == ""
    assert json.loads(r.json())["params"]["solver"] == solver


def test_acd_method(comb):
    r = ad.decompose(*comb, method="acd", tau=0.02)
    assert r.method == "acd" and r.tau == 0.02
    assert r.check() == ""
    assert r.pocket_minima == [] and len(r.components) > 1
    assert json.loads(r.json())["params"]["method"] == "acd"


@pytest.mark.parametrize("measure", ["sl", "sp", "hybrid"])
def test_acd_measure_reaches_the_report(comb, measure):
    r = ad.decompose(*comb, method="acd", tau=0.02, acd_measure=measure)
    assert r.check() == ""
    assert json.loads(r.json())["params"]["acd_measure"] == measure


def test_unknown_acd_measure_is_an_input_error(comb):
    with pytest.raises(ad.InputError, match="geodesic"):
        ad.decompose(*comb, method="acd", acd_measure="geodesic")


def test_stats_name_every_fallback(comb):
    r = ad.decompose(*comb)
    keys = {"repaired", "steiner", "backups"}
    assert keys <= set(r.stats) and keys <= set(json.loads(r.json())["stats"])


def test_deterministic_and_thread_safe(comb):
    expected = ad.decompose(*comb).json(timing=False)
    out = [None] * 4

    def run(i):
        out[i] = ad.decompose(*comb).json(timing=False)

    threads = [threading.Thread(target=run, args=(i,)) for i in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert out == [expected] * 4


@pytest.mark.parametrize("name", ["comb", "holes", "spiral"])
def test_same_report_as_the_cli(name, cli, tmp_path):
    outer, holes = ad.demo_shape(name)
    path = tmp_path / f"{name}.wkt"
    path.write_text(wkt(outer, holes) + "\n")
    cli_json = subprocess.run([cli, "decompose", str(path), "--no-timing"], check=True,
                              capture_output=True, text=True).stdout
    polygons = ad.load(path)
    assert len(polygons) == 1
    assert ad.decompose(*polygons[0]).json(input=str(path), timing=False) == cli_json


def test_natural_preset_is_the_default_and_paper_names_no_preset(comb):
    default = ad.decompose(*comb)
    natural = ad.decompose(*comb, preset="natural")
    assert default.preset == "natural"
    assert natural.json(timing=False) == default.json(timing=False)
    paper = ad.decompose(*comb, preset="paper")
    assert paper.preset == "paper"
    assert "preset" not in json.loads(paper.json())["params"]


def test_natural_preset_is_named_in_the_report(comb):
    r = ad.decompose(*comb, preset="natural")
    assert r.preset == "natural"
    assert r.check() == ""
    assert json.loads(r.json())["params"]["preset"] == "natural"


def test_explicit_arguments_override_the_preset(comb):
    for preset in ("paper", "natural"):
        r = ad.decompose(*comb, preset=preset, tau=0.2, steps=3, engine="convolution", solver="exact")
        params = json.loads(r.json())["params"]
        assert (r.tau, params["alpha_steps"], params["engine"], params["solver"]) == (0.2, 3, "convolution", "exact")
    assert ad.decompose(*comb, preset="paper", method="acd").method == "acd"


def test_unknown_preset_is_an_input_error(comb):
    with pytest.raises(ad.InputError, match="unknown preset 'people'"):
        ad.decompose(*comb, preset="people")


def test_part_cut_keywords_set_natural_thresholds(comb):
    default = ad.decompose(*comb)
    params = json.loads(default.json())["params"]
    assert (params["min_strength"], params["min_part_area"]) == (0.3, 0.01)
    strict = ad.decompose(*comb, min_strength=100.0, min_part_area=0.2)
    params = json.loads(strict.json())["params"]
    assert (params["min_strength"], params["min_part_area"]) == (100.0, 0.2)
    assert len(strict) <= len(default)
    assert len(ad.decompose(*comb, min_strength=1e9)) == 1
    many = ad.decompose_many([comb, comb], jobs=1, min_strength=100.0)
    assert [len(r) for r in many] == [len(strict)] * 2


@pytest.mark.parametrize("kwargs, message", [
    ({"min_strength": 0}, "min_strength: must be a number > 0"),
    ({"min_strength": "strong"}, "min_strength: expected a number"),
    ({"min_part_area": 0.6}, "min_part_area: must be a number from 0 to 0.5"),
])
def test_bad_part_cut_keywords_are_input_errors(comb, kwargs, message):
    with pytest.raises(ad.InputError, match=message):
        ad.decompose(*comb, **kwargs)
