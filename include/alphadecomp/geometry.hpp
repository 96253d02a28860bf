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

// Snaps to the grid and puts each ring in canonical order: outer boundary CCW,
// holes CW, each ring starting at its lexicographically smallest vertex,
// repeated and collinear vertices removed. An input that is simple already (a
// sweep tells, in O(n log n)) needs nothing more. Anything else is repaired
// with Clipper (non-zero fill of the outer ring, holes subtracted); pieces
// that touch or cross at points become one shape, joined through a neck about
// a grid step wide at each contact, and rings that touch within a piece are
// opened the same way. Throws InputError for empty input, fewer than 3
// distinct vertices, zero area, non-finite coordinates, or a hole outside the
// outer boundary.
//
// normalize_all() returns every piece that is left apart from the others (the
// lobes of a ring that meet only along a zero-width corridor, an island
// inside a hole), largest first. normalize() is for inputs that are one
// piece: it throws InputError, naming where the second piece lies, when there
// are more. Neither ever drops part of the input.
std::vector<Shape> normalize_all(const Polygon& input);
Shape normalize(const Polygon& input);

// normalize_all(), and the wall-clock time it spent, in ms: on the minimum
// enclosing circles, and on everything else.
struct NormalizeTiming {
  double normalize_ms = 0;
  double mec_ms = 0;
};
std::vector<Shape> normalize_all(const Polygon& input, NormalizeTiming& timing);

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
// of adjacent edges. Empty means P is simple. Edge (k, i) runs from vertex i
// to i+1 of boundary k. A plane sweep, exact on the grid and O((n + k) log n):
// every pair is reported while no two edges cross properly (where rings only
// touch, all edges through each contact pair up); past the first proper
// crossing at least that one is.
struct EdgeRef {
  int boundary = 0;
  int index = 0;
};
std::vector<std::pair<EdgeRef, EdgeRef>> crossing_edges(const Polygon& p, std::size_t max_report = 16);
// Same on the integer grid, with exact integer predicates.
std::vector<std::pair<EdgeRef, EdgeRef>> crossing_edges(const IPolygon& p, std::size_t max_report = 16);

}  // namespace alphadecomp
