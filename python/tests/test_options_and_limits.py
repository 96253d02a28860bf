"""Bad option values and resource limits: always an alphadecomp error naming
the option, never a segfault, garbage, RuntimeError or TypeError."""
import math
import os

import numpy as np
import pytest

import alphadecomp as ad

ELBOW = [[0, 0], [10, 0], [10, 3], [3, 3], [3, 10], [0, 10]]


def test_error_classes_share_one_base():
    for cls in (ad.InputError, ad.GeometryError, ad.LimitError):
        assert issubclass(cls, ad.Error)
    assert issubclass(ad.Error, ValueError)
    assert not issubclass(ad.LimitError, ad.InputError)


@pytest.mark.parametrize("indent", [100000, 1025, 33, -2, 2.5, "2", None])
def test_json_indent_out_of_range_raises_input_error(indent):
    """indent=100000 was a segfault and 1025 garbage bytes (nlohmann's
    serializer reads past its indentation buffer)."""
    d = ad.decompose(ELBOW)
    f = ad.features(ELBOW)
    b = ad.bridges(ELBOW)
    for call in (lambda: d.json(indent=indent), lambda: f.json(indent=indent), lambda: b.json(indent=indent)):
        with pytest.raises(ad.InputError, match="indent"):
            call()


def test_json_indent_in_range_works():
    d = ad.decompose(ELBOW)
    for indent in (-1, 0, 2, 32):
        assert d.json(indent=indent, timing=False).startswith("{")
    assert "\n" not in d.json(indent=-1).rstrip("\n")


@pytest.mark.parametrize("kwargs, name", [
    ({"steps": 2 ** 40}, "steps"), ({"steps": 2.5}, "steps"), ({"steps": "8"}, "steps"), ({"steps": True}, "steps"),
    ({"steps": 10001}, "steps"), ({"max_cuts": 10 ** 12}, "max_cuts"), ({"max_cuts": 1.0}, "max_cuts"),
    ({"max_cuts": -2}, "max_cuts"), ({"tau": "0.05"}, "tau"), ({"tau": math.nan}, "tau"), ({"tau": -1}, "tau"),
    ({"method": 1}, "method"), ({"engine": b"medial"}, "engine"),
    ({"alpha": 1e308}, "alpha"), ({"alpha": (0.05, 1e308)}, "alpha"), ({"alpha": "0.1"}, "alpha"),
    ({"alphas": 5}, "alphas"), ({"alphas": [0.1, "x"]}, "alphas"), ({"alphas": [0.1] * 10001}, "alphas"),
    ({"acd_measure": 3}, "acd_measure"),
])
def test_bad_option_values_raise_input_error_naming_the_option(kwargs, name):
    with pytest.raises(ad.InputError, match=name):
        ad.decompose(ELBOW, **kwargs)


def test_an_endless_alphas_iterator_is_read_no_further_than_the_limit():
    def endless():
        while True:
            yield 0.5
    with pytest.raises(ad.InputError, match="alphas: more than the 10000"):
        ad.features(ELBOW, alphas=endless())


def test_numpy_numbers_are_accepted():
    d = ad.decompose(np.array(ELBOW), tau=np.float64(0.05), steps=np.int64(4), max_cuts=np.int32(-1))
    assert len(d) == 2
    assert ad.bridges(ELBOW, alpha=np.float32(0.1)).alpha == pytest.approx(0.1)


@pytest.mark.parametrize("kwargs", [{"alpha": "x"}, {"alpha": 0}, {"alpha": 1e7}, {"engine": 0}])
def test_bridges_options(kwargs):
    with pytest.raises(ad.InputError):
        ad.bridges(ELBOW, **kwargs)


@pytest.mark.parametrize("width", [0, -1, math.inf, "520", 1e9])
def test_svg_widths(width):
    with pytest.raises(ad.InputError, match="width"):
        ad.decompose(ELBOW).svg(width=width)


def test_load_options_are_checked(test_data):
    path = test_data / "square.wkt"
    for kwargs, name in [({"max_vertices": 0}, "max_vertices"), ({"max_vertices": "4"}, "max_vertices"),
                         ({"max_input_bytes": -1}, "max_input_bytes"), ({"invert": "yes"}, "invert"),
                         ({"format": 3}, "format"), ({"max_image_pixels": 2.5}, "max_image_pixels")]:
        with pytest.raises(ad.InputError, match=name):
            ad.load(path, **kwargs)
    with pytest.raises(ad.InputError, match="path"):
        ad.load(42)


def test_limits_raise_limit_error_naming_the_keyword(test_data, tmp_path):
    square = test_data / "square.wkt"
    with pytest.raises(ad.LimitError) as e:
        ad.load(square, max_vertices=3)
    assert e.value.limit == "max_vertices" and e.value.bound == 3 and e.value.file == str(square)
    assert str(e.value) == f"{square}: too many vertices: 4 (the limit is 3; max_vertices= raises it)"
    assert len(ad.load(square, max_vertices=4)) == 1
    with pytest.raises(ad.LimitError, match="max_input_bytes= raises it"):
        ad.load(square, max_input_bytes=10)
    with pytest.raises(ad.LimitError, match="max_image_pixels= raises it"):
        ad.load(test_data / "images" / "dark_ring.png", max_image_pixels=10)
    with pytest.raises(ad.LimitError, match="900000000 pixels"):
        ad.load(test_data / "regress" / "image_png_header_promises_900m_pixels.png")
    with pytest.raises(ad.LimitError, match="max_input_bytes"):
        ad.load("/dev/zero", format="image", max_input_bytes=1 << 20)
    huge = tmp_path / "huge.wkt"
    with open(huge, "wb") as f:
        f.truncate(3 << 30)
    with pytest.raises(ad.LimitError, match="3221225472 bytes"):
        ad.load(huge)
    os.remove(huge)
