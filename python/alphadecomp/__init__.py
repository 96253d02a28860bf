"""alpha-decomposition of polygons into natural parts (Lu, Lien, Ghosh, Amato, C&G 36, 2012).

    import alphadecomp
    result = alphadecomp.decompose(shape)   # rings, a mask, a shapely geometry, a GeoJSON dict
    result.components                       # the parts, each (outer, holes) with __geo_interface__
    result.to_geojson()                     # a FeatureCollection, one feature per part

docs/api.md describes every call.
"""
from ._core import (
    Bridge,
    Bridges,
    Cut,
    Decomposition,
    Error,
    Features,
    GeometryError,
    InputError,
    LimitError,
    PocketMinimum,
    Shape,
    Source,
    __version__,
    bridges,
    decompose,
    decompose_many,
    demo_shape,
    demo_shape_names,
    features,
    load,
    normalize,
    normalize_all,
)
from ._geo import Components, Part

__all__ = [
    "Bridge",
    "Bridges",
    "Components",
    "Cut",
    "Decomposition",
    "Error",
    "Features",
    "GeometryError",
    "InputError",
    "LimitError",
    "Part",
    "PocketMinimum",
    "Shape",
    "Source",
    "__version__",
    "bridges",
    "decompose",
    "decompose_many",
    "demo_shape",
    "demo_shape_names",
    "features",
    "load",
    "normalize",
    "normalize_all",
]
