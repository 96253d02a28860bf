"""Polygons that fall into several disjoint pieces: normalize_all() keeps each, and
nothing else drops one silently."""
import numpy as np
import pytest

import alphadecomp as ad

# Two squares joined only by a zero-width corridor: two disjoint pieces.
CORRIDOR = np.array([[0, 0], [2, 0], [2, 1], [5, 1], [5, 0], [7, 0], [7, 3], [5, 3], [5, 1], [2, 1], [2, 3], [0, 3]],
                    dtype=float)


def test_normalize_all_returns_every_piece():
    pieces = ad.normalize_all(CORRIDOR)
    assert len(pieces) == 2
    assert sum(p.area for p in pieces) == pytest.approx(12)
    for p in pieces:
        assert len(ad.decompose(p).components) >= 1


def test_normalize_refuses_several_pieces():
    with pytest.raises(ad.InputError, match="2 disjoint pieces"):
        ad.normalize(CORRIDOR)
    with pytest.raises(ad.InputError, match="normalize_all"):
        ad.decompose(CORRIDOR)


def test_a_figure_eight_is_one_shape():
    eight = np.array([[0, 0], [-1, 1], [-2, 0], [-1, -1], [0, 0], [1, -1], [2, 0], [1, 1]], dtype=float)
    (shape,) = ad.normalize_all(eight)
    assert shape.area == pytest.approx(4, rel=1e-6)
