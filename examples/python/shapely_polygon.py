"""A shapely polygon in, shapely polygons out: the parts of a building footprint with a courtyard."""
from shapely.geometry import Polygon

import alphadecomp

footprint = Polygon([(0, 0), (30, 0), (30, 8), (12, 8), (12, 25), (0, 25)],
                    holes=[[(3, 12), (3, 15), (6, 15), (6, 12)]])
result = alphadecomp.decompose(footprint)
parts = result.components.to_shapely()  # one valid shapely Polygon per part
for part in parts:
    print(f"{part.area:7.2f} m2  {part.wkt}")
assert abs(sum(p.area for p in parts) - footprint.area) < 1e-6 * footprint.area
