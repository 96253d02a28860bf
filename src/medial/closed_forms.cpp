// The closed forms of the exterior medial axis's edges, and the integer frame
// Boost sees the boundary in. Both routes to the axis (build.cpp on every
// site of P, proxy.cpp on the sites alpha_min's bridges can touch) go through
// these functions, so the same sites and Voronoi vertices give the same bits.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include "alphadecomp/errors.hpp"
#include "geometry/exact.hpp"
#include "medial/axis.hpp"

namespace alphadecomp::medial {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

const IPoint& vertex(const Rings& rings, int k, int i) { return rings[k][i]; }
int ring_size(const Rings& rings, int k) { return static_cast<int>(rings[k].size()); }

double line_distance(const Rings& rings, const SiteRef& s, double x, double y) {
  const IPoint& a = vertex(rings, s.boundary, s.index);
  const IPoint& b = vertex(rings, s.boundary, (s.index + 1) % ring_size(rings, s.boundary));
  const double dx = static_cast<double>(b.x - a.x), dy = static_cast<double>(b.y - a.y);
  return std::abs(dx * (y - static_cast<double>(a.y)) - dy * (x - static_cast<double>(a.x))) / std::hypot(dx, dy);
}

double param(const AxisEdge& out, double x, double y) { return (x - out.ox) * out.ux + (y - out.oy) * out.uy; }

// PointPoint and PointSegment clearances are convex in t with their minimum
// at t = 0.
void set_range_with_turning_point(AxisEdge& out) {
  const double c_root = clearance_at(out, out.t_root);
  const double c_leaf = clearance_at(out, out.t_leaf);
  const double lo = std::min(out.t_root, out.t_leaf), hi = std::max(out.t_root, out.t_leaf);
  out.cmin = (lo < 0 && 0 < hi) ? clearance_at(out, 0) : std::min(c_root, c_leaf);
  out.cmax = std::max(c_root, c_leaf);
}

void fill_point_point(const Rings& rings, const EdgeEnds& e, AxisEdge& out) {
  out.arc = Arc::PointPoint;
  const IPoint& p = vertex(rings, out.left.boundary, out.left.index);
  const IPoint& q = vertex(rings, out.right.boundary, out.right.index);
  const double wx = static_cast<double>(p.x - q.x), wy = static_cast<double>(p.y - q.y);
  const double len = std::hypot(wx, wy);
  out.ox = (static_cast<double>(p.x) + static_cast<double>(q.x)) / 2;
  out.oy = (static_cast<double>(p.y) + static_cast<double>(q.y)) / 2;
  // The direction with the left site on the left: the half-edge's direction.
  out.ux = wy / len;
  out.uy = -wx / len;
  out.h = len / 2;
  out.t_root = e.has_start ? param(out, e.x0, e.y0) : -kInf;
  out.t_leaf = e.has_end ? param(out, e.x1, e.y1) : kInf;
  set_range_with_turning_point(out);
}

void fill_point_segment(const Rings& rings, const EdgeEnds& e, AxisEdge& out) {
  out.arc = Arc::PointSegment;
  if (!e.has_start || !e.has_end) throw GeometryError("medial axis: infinite parabolic Voronoi edge");
  const SiteRef& focus = out.left.point ? out.left : out.right;
  const SiteRef& directrix = out.left.point ? out.right : out.left;
  const IPoint& f = vertex(rings, focus.boundary, focus.index);
  const IPoint& a = vertex(rings, directrix.boundary, directrix.index);
  const IPoint& b = vertex(rings, directrix.boundary, (directrix.index + 1) % ring_size(rings, directrix.boundary));
  const double dx = static_cast<double>(b.x - a.x), dy = static_cast<double>(b.y - a.y);
  const double len = std::hypot(dx, dy);
  out.ux = dx / len;
  out.uy = dy / len;
  const double fx = static_cast<double>(f.x - a.x), fy = static_cast<double>(f.y - a.y);
  const double along = fx * out.ux + fy * out.uy;
  // Exact sign of the focus side, then its distance.
  const std::int64_t side = exact::orient(a, b, f);
  out.nx = side > 0 ? -out.uy : out.uy;
  out.ny = side > 0 ? out.ux : -out.ux;
  out.h = std::abs(static_cast<double>(side)) / len;
  out.ox = static_cast<double>(a.x) + along * out.ux;
  out.oy = static_cast<double>(a.y) + along * out.uy;
  out.t_root = param(out, e.x0, e.y0);
  out.t_leaf = param(out, e.x1, e.y1);
  set_range_with_turning_point(out);
}

void fill_segment_segment(const Rings& rings, const EdgeEnds& e, AxisEdge& out) {
  out.arc = Arc::SegmentSegment;
  if (!e.has_start || !e.has_end) throw GeometryError("medial axis: infinite Voronoi edge between two edges of P");
  const double x0 = e.x0, y0 = e.y0, x1 = e.x1, y1 = e.y1;
  const double dx = x1 - x0, dy = y1 - y0;
  const double len = std::hypot(dx, dy);
  out.ox = x0;
  out.oy = y0;
  out.ux = len > 0 ? dx / len : 0;
  out.uy = len > 0 ? dy / len : 0;
  // Along a bisector of two lines the distance to either line is affine, so
  // interpolating the end clearances is exact.
  const double c1 = line_distance(rings, out.left, x1, y1);
  out.c0 = line_distance(rings, out.left, x0, y0);
  out.slope = len > 0 ? (c1 - out.c0) / len : 0;
  out.t_root = 0;
  out.t_leaf = len;
  out.cmin = std::min(out.c0, c1);
  out.cmax = std::max(out.c0, c1);
}

}  // namespace

double clearance_at(const AxisEdge& e, double t) {
  switch (e.arc) {
    case Arc::PointPoint: return std::sqrt(t * t + e.h * e.h);
    case Arc::PointSegment: return (t * t + e.h * e.h) / (2 * e.h);
    case Arc::SegmentSegment: break;
  }
  return e.c0 + e.slope * t;
}

void position_at(const AxisEdge& e, double t, double& x, double& y) {
  x = e.ox + t * e.ux;
  y = e.oy + t * e.uy;
  if (e.arc == Arc::PointSegment) {
    const double lift = (t * t + e.h * e.h) / (2 * e.h);
    x += lift * e.nx;
    y += lift * e.ny;
  }
}

Frame load_rings(const Shape& shape, Rings& rings) {
  const Polygon& p = shape.polygon;
  rings.assign(p.boundary_count(), {});
  std::int64_t min_x = std::numeric_limits<std::int64_t>::max(), min_y = min_x;
  std::int64_t max_x = std::numeric_limits<std::int64_t>::min(), max_y = max_x;
  for (std::size_t k = 0; k < p.boundary_count(); ++k) {
    const Ring& ring = p.boundary(k);
    if (ring.size() < 3) throw InputError("boundary with fewer than 3 vertices", {}, 0, static_cast<int>(k));
    auto& g = rings[k];
    g.reserve(ring.size());
    for (const Point& q : ring) {
      const IPoint ip = to_grid(shape.grid, q);
      min_x = std::min(min_x, ip.x);
      min_y = std::min(min_y, ip.y);
      max_x = std::max(max_x, ip.x);
      max_y = std::max(max_y, ip.y);
      g.push_back(ip);
    }
  }
  // Boost sees x - min_x + O. O, a power of two >= 4 * extent, puts every
  // coordinate in [O, 1.25 O]: no Voronoi vertex lies near 0, where Boost's
  // relative error bounds fail most often. An extent below
  // 2^28 keeps O + extent below 2^31, and normalize() gives at most 2^27.
  constexpr std::int64_t kMaxExtent = std::int64_t{1} << 28;
  const std::int64_t extent = std::max({max_x - min_x, max_y - min_y, std::int64_t{1}});
  if (extent >= kMaxExtent) throw GeometryError("polygon spans 2^28 grid units or more; normalize() it first");
  std::int64_t offset = 1;
  while (offset < 4 * extent) offset *= 2;
  Frame frame;
  frame.offset = offset;
  frame.min_x = min_x;
  frame.min_y = min_y;
  return frame;
}

void fill_edge(const Rings& rings, const EdgeEnds& ends, AxisEdge& out) {
  out.left = ends.left;
  out.right = ends.right;
  if (out.left.point && out.right.point) fill_point_point(rings, ends, out);
  else if (out.left.point || out.right.point) fill_point_segment(rings, ends, out);
  else fill_segment_segment(rings, ends, out);
}

double site_distance(const Rings& rings, const SiteRef& s, double x, double y) {
  if (s.point) {
    const IPoint& p = vertex(rings, s.boundary, s.index);
    return std::hypot(x - static_cast<double>(p.x), y - static_cast<double>(p.y));
  }
  const IPoint& a = vertex(rings, s.boundary, s.index);
  const IPoint& b = vertex(rings, s.boundary, (s.index + 1) % ring_size(rings, s.boundary));
  const double ax = static_cast<double>(a.x), ay = static_cast<double>(a.y);
  const double dx = static_cast<double>(b.x) - ax, dy = static_cast<double>(b.y) - ay;
  double t = ((x - ax) * dx + (y - ay) * dy) / (dx * dx + dy * dy);
  t = std::clamp(t, 0.0, 1.0);
  return std::hypot(x - (ax + t * dx), y - (ay + t * dy));
}

}  // namespace alphadecomp::medial
