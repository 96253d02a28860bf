// Private: the exterior medial axis as built from Boost.Polygon's segment
// Voronoi diagram, in a form that answers bridge queries without Boost.
#pragma once
#include <cstdint>
#include <vector>

#include "alphadecomp/bridges.hpp"
#include "alphadecomp/geometry.hpp"
#include "medial/interval_index.hpp"

namespace alphadecomp {

namespace medial {

// A Voronoi site: a vertex of P (point) or the open interior of an edge of P
// (segment). Edge `index` runs from vertex index to index+1 of `boundary`.
struct SiteRef {
  int boundary = 0;
  int index = 0;
  bool point = false;
};

// The three shapes a primary Voronoi edge can take. Each is parametrised by t
// along a line (origin o, unit direction u), so that the clearance is a
// closed-form function of t:
//   PointPoint:      x(t) = o + t u,                        c(t) = sqrt(t^2 + h^2)
//   PointSegment:    x(t) = o + t u + (t^2 + h^2)/(2h) n,   c(t) = (t^2 + h^2)/(2h)
//   SegmentSegment:  x(t) = o + t u,                        c(t) = c0 + slope t
// For PointPoint, o is the midpoint of the two sites and h half their
// distance; for PointSegment, o is the foot of the focus on the directrix and
// h the focus-directrix distance (the minimum clearance h/2 is at t = 0).
enum class Arc : std::uint8_t { PointPoint, PointSegment, SegmentSegment };

struct AxisEdge {
  Arc arc = Arc::SegmentSegment;
  // Sites on the left and right of the edge directed away from the root; the
  // pocket of a bridge on this edge runs from the left site to the right one.
  SiteRef left;
  SiteRef right;
  double ox = 0, oy = 0, ux = 0, uy = 0;
  double nx = 0, ny = 0;  // PointSegment: unit normal from the directrix towards the focus
  double h = 0;
  double c0 = 0, slope = 0;
  // Parameters of the root-side and leaf-side ends; +-inf for an infinite end.
  double t_root = 0;
  double t_leaf = 0;
  double cmin = 0;
  double cmax = 0;
  int root_vertex = -1;  // -1: the root side is at infinity
  int leaf_vertex = -1;
};

// t lies on the edge, half-open towards the root: (t_root, t_leaf]. A bridge
// exactly at a Voronoi vertex is thereby reported once, by the edge below it.
inline bool on_edge(const AxisEdge& e, double t) {
  return e.t_root < e.t_leaf ? (e.t_root < t && t <= e.t_leaf) : (e.t_leaf <= t && t < e.t_root);
}

}  // namespace medial

class MedialAxis {
 public:
  Polygon polygon;  // user coordinates
  Grid grid;
  double diameter = 0;
  // The rings in grid units, the coordinates Boost saw.
  std::vector<std::vector<IPoint>> rings;
  std::vector<medial::AxisEdge> edges;
  // Per axis vertex: clearance (grid units) and the edge leading to the root
  // (-1 at a hole's root or where the parent side is infinity).
  std::vector<double> vertex_clearance;
  std::vector<int> vertex_parent;
  medial::IntervalIndex index;  // edges by [cmin, cmax]
};

namespace medial {

// The grid-unit clearance of x(t) on e.
double clearance_at(const AxisEdge& e, double t);
// The point x(t) on e, in grid units.
void position_at(const AxisEdge& e, double t, double& x, double& y);

using Rings = std::vector<std::vector<IPoint>>;

// The integer coordinates Boost sees: x - min_x + offset (load_rings() says why).
struct Frame {
  std::int64_t min_x = 0, min_y = 0, offset = 0;
  [[nodiscard]] int boost_x(const IPoint& p) const { return static_cast<int>(p.x - min_x + offset); }
  [[nodiscard]] int boost_y(const IPoint& p) const { return static_cast<int>(p.y - min_y + offset); }
  // A Voronoi vertex in grid units. Vertices within the extent of P have
  // Boost coordinates within a factor of two of the offset, so subtracting it
  // is exact (Sterbenz) and only the final addition rounds.
  [[nodiscard]] double grid_x(double bx) const {
    return (bx - static_cast<double>(offset)) + static_cast<double>(min_x);
  }
  [[nodiscard]] double grid_y(double by) const {
    return (by - static_cast<double>(offset)) + static_cast<double>(min_y);
  }
};

// P's boundaries on the grid, and the frame of P's bounding box. Throws
// InputError for a boundary of fewer than 3 vertices, GeometryError for an
// extent of 2^28 grid units or more.
Frame load_rings(const Shape& shape, Rings& rings);

// A primary Voronoi edge as fill_edge() reads it: the sites on its left and
// right, and its start and end vertices in grid units (absent at infinity).
struct EdgeEnds {
  SiteRef left;
  SiteRef right;
  bool has_start = false;
  bool has_end = false;
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};

// The closed form of the edge (AxisEdge's parameters, t_root at the start
// and t_leaf at the end). Leaves root_vertex and leaf_vertex alone. Throws
// GeometryError for an infinite edge of a segment site.
void fill_edge(const Rings& rings, const EdgeEnds& ends, AxisEdge& out);

// Distance from (x, y) to a site, in grid units.
double site_distance(const Rings& rings, const SiteRef& s, double x, double y);

}  // namespace medial

}  // namespace alphadecomp
