"""The parts of a decomposition as GIS and plotting libraries take them.

A part is still the ``(outer, holes)`` pair of N x 2 arrays it always was; it
also speaks the ``__geo_interface__`` protocol (a GeoJSON Polygon), which
shapely, geopandas, folium and most GIS code read. shapely and matplotlib are
optional: only to_shapely() and plot() import them, when called.
"""
from __future__ import annotations

from typing import TYPE_CHECKING, Any, Dict, List, Optional, Sequence, Tuple

import numpy as np

if TYPE_CHECKING:  # pragma: no cover
    from ._core import Decomposition


def _closed(ring: np.ndarray) -> List[Tuple[float, float]]:
    points = [(float(x), float(y)) for x, y in ring.tolist()]
    return points + points[:1]


def _need(module: str, package: str, what: str) -> Any:
    try:
        return __import__(module, fromlist=["_"])
    except ImportError as e:
        raise ImportError(f"{what} needs {module} (Debian: {package})") from e


class Part(tuple):
    """One component of a decomposition: ``(outer, holes)``.

    outer is an N x 2 array (counter-clockwise), holes a list of such arrays
    (clockwise), in the input's coordinates. index is the part's place in
    ``result.components``, area its area, concavity its own concavity as a
    fraction of the whole shape's D (ACD's straight-line measure; inf for a
    part with holes), cuts the indices into ``result.cuts`` of the cuts on
    its boundary.
    """

    outer: np.ndarray
    holes: List[np.ndarray]
    index: int
    area: float
    concavity: float
    cuts: Tuple[int, ...]

    def __new__(cls, outer: np.ndarray, holes: List[np.ndarray], index: int, area: float, concavity: float,
                cuts: Sequence[int], simple: Optional[Tuple[np.ndarray, List[np.ndarray]]] = None) -> "Part":
        self = super().__new__(cls, (outer, holes))
        self.outer, self.holes, self.index = outer, holes, index
        self.area, self.concavity, self.cuts = area, concavity, tuple(cuts)
        # The rings as a valid polygon: a hole that a cut joins to the outer
        # ring (walked there twice, both ways) is a hole again.
        self._simple = simple if simple is not None else (outer, holes)
        return self

    @property
    def __geo_interface__(self) -> Dict[str, Any]:
        """A GeoJSON Polygon, valid in the OGC sense: rings closed, exterior counter-clockwise."""
        outer, holes = self._simple
        return {"type": "Polygon", "coordinates": [_closed(r) for r in (outer, *holes)]}

    def to_shapely(self) -> Any:
        """This part as a (valid) shapely Polygon (needs shapely)."""
        geometry = _need("shapely.geometry", "python3-shapely", "to_shapely()")
        return geometry.Polygon(*self._simple)

    def __repr__(self) -> str:
        return (f"<alphadecomp.Part {self.index}: {len(self.outer)} vertices, {len(self.holes)} holes, "
                f"area={self.area:g}, cuts={list(self.cuts)}>")

    def __reduce__(self) -> Any:
        return (Part, (self.outer, self.holes, self.index, self.area, self.concavity, self.cuts, self._simple))


class Components(list):
    """The parts of a decomposition, a list of Part in canonical order.

    Its ``__geo_interface__`` is a GeometryCollection of the parts' Polygons
    (not a MultiPolygon: parts share their cut edges, which a valid
    MultiPolygon may not).
    """

    @property
    def __geo_interface__(self) -> Dict[str, Any]:
        return {"type": "GeometryCollection", "geometries": [p.__geo_interface__ for p in self]}

    def to_shapely(self) -> List[Any]:
        """A list of shapely Polygons, one per part (needs shapely): ``geopandas.GeoSeries(parts.to_shapely())``."""
        geometry = _need("shapely.geometry", "python3-shapely", "to_shapely()")
        return [p.to_shapely() for p in self]


def _polygon_path(outer: np.ndarray, holes: List[np.ndarray]) -> Any:
    from matplotlib.path import Path

    vertices: List[Tuple[float, float]] = []
    codes: List[int] = []
    for ring in (outer, *holes):
        vertices.extend(_closed(ring))
        codes.extend([Path.MOVETO] + [Path.LINETO] * (len(ring) - 1) + [Path.CLOSEPOLY])
    return Path(vertices, codes)


def plot(result: "Decomposition", ax: Optional[Any] = None) -> Any:
    """Draws the parts, each in its own colour, the cuts in black and the pocket minima as red
    dots sized by concavity (filled when intolerable; those far below tau are left out).
    ax: a matplotlib Axes, or None for the current one. Returns the Axes."""
    plt = _need("matplotlib.pyplot", "python3-matplotlib", "plot()")
    from matplotlib.patches import PathPatch

    if ax is None:
        ax = plt.gca()
    colours = plt.get_cmap("tab20").colors
    for part in result.components:
        ax.add_patch(PathPatch(_polygon_path(part.outer, part.holes), facecolor=colours[part.index % len(colours)],
                               edgecolor="#222", linewidth=0.8, alpha=0.9))
    for (ax_, ay), (bx, by) in result.cut_segments:
        ax.plot([ax_, bx], [ay, by], color="black", linewidth=1.6, zorder=3)
    # Minima far below tau (pixel staircases) would only clutter the picture.
    for m in result.pocket_minima:
        if m.concavity < 0.2 * result.tau:
            continue
        ax.scatter(*m.point, s=8 + 800 * m.concavity, zorder=2, linewidths=1,
                   facecolors="red" if m.concavity > result.tau else "none", edgecolors="red")
    outer = result.shape.outer
    pad = 0.03 * result.shape.diameter
    ax.set_xlim(outer[:, 0].min() - pad, outer[:, 0].max() + pad)
    ax.set_ylim(outer[:, 1].min() - pad, outer[:, 1].max() + pad)
    ax.set_aspect("equal")  # shape coordinates are y-up, like matplotlib's
    return ax
