// Section 3: the polygon P, its normalisation and the minimum enclosing circle.
#pragma once
#include <cstdint>
#include <vector>

#include "alphadecomp/types.hpp"

namespace alphadecomp {

// The integer grid that every normalised polygon lies on exactly.
// A coordinate x maps to the integer round((x - origin_x) * scale). scale is a
// power of two chosen so that the polygon's extent spans at most 2^27 units,
// which keeps Boost.Polygon's 32-bit Voronoi input exact with room to spare and
// makes the map invertible without rounding for normalised polygons.
struct Grid {
  double origin_x = 0;
  double origin_y = 0;
  double scale = 1;
};

struct IPoint {
  std::int64_t x = 0;
  std::int64_t y = 0;
  friend bool operator==(const IPoint&, const IPoint&) = default;
};
using IRing = std::vector<IPoint>;
struct IPolygon {
  IRing outer;
  std::vector<IRing> holes;
};

inline constexpr int kGridBits = 27;

// The grid for a polygon (or any point set) with the given bounding box.
Grid grid_for_bounds(double min_x, double min_y, double max_x, double max_y);
IPoint to_grid(const Grid& g, Point p);
Point from_grid(const Grid& g, IPoint p);
IPolygon to_grid(const Grid& g, const Polygon& p);
Polygon from_grid(const Grid& g, const IPolygon& p);

// A normalised polygon with what every later stage needs to know about it.
struct Shape {
  Polygon polygon;  // user coordinates, every vertex exactly on `grid`
  Grid grid;
  Circle mec;       // minimum enclosing circle
  double diameter = 0;  // D = 2 * mec.radius, the unit of alpha and tau
};

struct NormalizeOptions {
  // Keep every outer boundary instead of only the one with the largest area.
  bool keep_all = false;
};

// Snaps to the grid, repairs self-intersections and self-touching points with
// Clipper, removes repeated and collinear vertices, orients the outer
// boundary CCW and holes CW, and puts each ring in canonical order (starting at
// its lexicographically smallest vertex). Throws InputError for empty input,
// fewer than 3 distinct vertices, zero area, non-finite coordinates, or a hole
// outside the outer boundary.
Shape normalize(const Polygon& input);
std::vector<Shape> normalize_all(const Polygon& input, const NormalizeOptions& options = {});

// Validates without repairing (NaN, too few vertices, ...). Throws InputError.
void validate_input(const Polygon& input);

// Minimum enclosing circle of all vertices (CGAL Min_circle_2). D = 2 * radius
// is the unit of alpha and tau everywhere.
Circle min_enclosing_circle(const Polygon& p);
double diameter(const Polygon& p);

// Signed area: positive for CCW rings.
double signed_area(const Ring& r);
// Area of P: |outer| - sum |holes|.
double area(const Polygon& p);
// The centroid of P's area (holes subtract); a reference point that every
// isometry carries along with P, for tie-breaks that must not depend on
// orientation or vertex numbering.
Point area_centroid(const Polygon& p);
bool is_ccw(const Ring& r);
// Rotate so the ring starts at its lexicographically smallest (x, then y) vertex.
void canonical_start(Ring& r);

// Orientation predicate: > 0 if c is left of a->b.
double orient(Point a, Point b, Point c);
double distance(Point a, Point b);
double distance_to_segment(Point p, Point a, Point b);
Point closest_point_on_segment(Point p, Point a, Point b);

// Point location: +1 strictly inside P, 0 on the boundary, -1 outside.
int locate(const Polygon& p, Point q);
int locate(const Ring& r, Point q);

// Number of reflex vertices (interior angle > pi) over all boundaries.
int reflex_vertex_count(const Polygon& p);
bool is_reflex(const Polygon& p, VertexRef v);

// Pairs of boundary edges of P that intersect other than at a shared endpoint
// of adjacent edges. Empty means P is (weakly) simple. Edge (k, i) runs from
// vertex i to i+1 of boundary k. Uses a uniform grid, so it is near-linear.
struct EdgeRef {
  int boundary = 0;
  int index = 0;
};
std::vector<std::pair<EdgeRef, EdgeRef>> crossing_edges(const Polygon& p, std::size_t max_report = 16);
// Same on the integer grid, with exact integer predicates.
std::vector<std::pair<EdgeRef, EdgeRef>> crossing_edges(const IPolygon& p, std::size_t max_report = 16);

}  // namespace alphadecomp
