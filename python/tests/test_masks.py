"""decompose(mask): a 2-D numpy array traced exactly like an image file of the same pixels."""
import math

import numpy as np
import pytest

import alphadecomp as ad

PIL = pytest.importorskip("PIL.Image")

DTYPES = [np.bool_, np.int8, np.int16, np.int32, np.int64, np.uint8, np.uint16, np.uint32, np.uint64,
          np.float16, np.float32, np.float64, np.longdouble]


def letter_mask():
    """An E with a hole in its middle bar: arms, a hole, corners touching diagonally."""
    m = np.zeros((40, 32), dtype=np.uint8)
    m[4:36, 4:10] = 1
    for top in (4, 17, 30):
        m[top:top + 6, 4:28] = 1
    m[19:21, 14:18] = 0  # a hole
    m[36, 28] = 1        # a pixel touching the foot only at a corner (8-connected)
    return m


def report(result):
    """The decompose JSON without what names the input or times it."""
    return result.json(input="mask", timing=False)


@pytest.fixture(scope="module")
def file_result(tmp_path_factory):
    """The same pixels written as a PNG and decomposed as a file."""
    path = tmp_path_factory.mktemp("mask") / "letter.png"
    PIL.fromarray(np.where(letter_mask() > 0, 0, 255).astype(np.uint8)).save(path)  # dark shape, light border
    (outer, holes), = ad.load(path)
    return ad.decompose(outer, holes)


@pytest.mark.parametrize("dtype", DTYPES, ids=lambda d: np.dtype(d).name)
def test_every_dtype_traces_like_the_image_file(dtype, file_result):
    mask = letter_mask().astype(dtype)
    assert report(ad.decompose(mask)) == report(file_result)


@pytest.mark.parametrize("dtype", [np.int16, np.float32], ids=lambda d: np.dtype(d).name)
def test_any_non_zero_value_is_shape(dtype, file_result):
    mask = letter_mask().astype(dtype) * np.array(-7, dtype=dtype)
    assert report(ad.decompose(mask)) == report(file_result)


def test_background_value(file_result):
    mask = np.where(letter_mask() > 0, 3, 9).astype(np.int32)
    assert report(ad.decompose(mask, background=9)) == report(file_result)
    inverted = ~letter_mask().astype(bool)
    assert report(ad.decompose(inverted, background=True)) == report(file_result)


def test_nan_is_refused_unless_it_is_the_background(file_result):
    mask = letter_mask().astype(np.float64)
    mask[3, 5] = np.nan
    with pytest.raises(ad.InputError, match=r"mask: NaN at row 3, column 5"):
        ad.decompose(mask)
    nan_background = np.where(letter_mask() > 0, 1.0, np.nan)
    assert report(ad.decompose(nan_background, background=math.nan)) == report(file_result)


def test_rows_map_to_y_from_the_bottom():
    # Row 0 is the top: a pixel at (row 0, column 0) of a 3 x 4 mask covers x 0..1, y 2..3.
    mask = np.zeros((3, 4), dtype=bool)
    mask[0, 0] = True
    outer = ad.decompose(mask).shape.outer
    assert sorted(map(tuple, outer.tolist())) == [(0.0, 2.0), (0.0, 3.0), (1.0, 2.0), (1.0, 3.0)]


def test_origin_and_pixel_size_place_the_mask():
    mask = letter_mask()
    outer, holes = ad.decompose(mask).shape.polygon  # pixel-corner coordinates
    origin, size = np.array([500000.0, 4100000.0]), 0.5
    placed = ad.decompose(mask, origin=tuple(origin), pixel_size=size)
    by_hand = ad.decompose(outer * size + origin, [h * size + origin for h in holes])
    assert report(placed) == report(by_hand)
    assert placed.shape.outer.min(axis=0).tolist() == [500000.0 + 4 * 0.5, 4100000.0 + 3 * 0.5]
    stretched = ad.decompose(mask, pixel_size=(2.0, 1.0))
    by_hand = ad.decompose(outer * [2.0, 1.0], [h * [2.0, 1.0] for h in holes])
    assert report(stretched) == report(by_hand)


def test_an_n_by_2_array_stays_a_ring_unless_a_mask_option_says_otherwise():
    square = np.array([[0, 0], [4, 0], [4, 4], [0, 4]])
    assert ad.decompose(square).shape.area == 16
    column = np.zeros((6, 2), dtype=np.uint8)
    column[1:5, 0] = 1
    assert ad.decompose(column, background=0).shape.area == 4  # four pixels
    assert ad.decompose(column.astype(bool)).shape.area == 4  # bool is always a mask


def test_the_largest_component_is_traced_like_a_file(file_result):
    mask = letter_mask()
    mask[0, 30] = 1  # a lone pixel far from the letter
    assert report(ad.decompose(mask)) == report(file_result)


@pytest.mark.parametrize("bad, message", [
    (np.zeros((4, 4), dtype=bool), "no foreground"),
    (np.zeros((0, 5), dtype=bool), r"mask: empty, shape \(0, 5\)"),
    (np.ones((2, 3, 4), dtype=bool), r"mask: expected a 2-D array, got shape \(2, 3, 4\)"),
    (np.ones((3, 3), dtype=np.complex64), r"expected an array of bool, integers or floats, got dtype complex64"),
])
def test_bad_masks_raise_input_error(bad, message):
    with pytest.raises(ad.InputError, match=message):
        ad.decompose(bad, background=0)


@pytest.mark.parametrize("kwargs, message", [
    ({"pixel_size": 0}, "pixel_size: must be finite > 0"),
    ({"pixel_size": (1, -1)}, "pixel_size: must be finite > 0"),
    ({"origin": 3}, r"origin: expected an \(x, y\) pair"),
    ({"origin": (0, math.inf)}, "origin: must be a finite number"),
    ({"background": "white"}, "background: expected a number"),
])
def test_bad_placement_raises_input_error(kwargs, message):
    with pytest.raises(ad.InputError, match=message):
        ad.decompose(letter_mask(), **kwargs)


def test_non_contiguous_views_are_read_as_they_look():
    mask = letter_mask()
    wide = np.zeros((40, 64), dtype=np.uint8)
    wide[:, ::2] = mask
    assert report(ad.decompose(wide[:, ::2])) == report(ad.decompose(mask))
    assert report(ad.decompose(np.asfortranarray(mask))) == report(ad.decompose(mask))
