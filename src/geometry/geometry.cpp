// Section 3: the polygon P and its normalisation onto an exact integer grid.
#include "alphadecomp/geometry.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <tuple>

#include "alphadecomp/errors.hpp"
#include "geometry/sweep.hpp"
#include "geometry/exact.hpp"
#include "geometry/ring_locator.hpp"

namespace alphadecomp {

// ---------------------------------------------------------------- grid

Grid grid_for_bounds(double min_x, double min_y, double max_x, double max_y) {
  Grid g;
  // Halves first, so that neither the extent nor the centre of coordinates
  // near DBL_MAX overflows (halving is exact, so nothing else changes).
  const double half_extent = std::max(max_x / 2 - min_x / 2, max_y / 2 - min_y / 2);
  const double cx = min_x / 2 + max_x / 2, cy = min_y / 2 + max_y / 2;
  const double units = std::ldexp(1.0, kGridBits - 1) / half_extent;
  if (!(half_extent > 0) || !std::isfinite(half_extent) || !std::isfinite(units)) {
    g.origin_x = std::isfinite(min_x) ? min_x : 0;
    g.origin_y = std::isfinite(min_y) ? min_y : 0;
    return g;
  }
  // The largest power of two that maps the extent into 2^kGridBits units: a
  // power of two keeps the map exact for dyadic inputs (pixel corners, the
  // tracer's necks), so images and integer files are not moved at all.
  int exp = 0;
  std::frexp(units, &exp);
  g.scale = std::ldexp(1.0, exp - 1);
  // The origin is itself a grid point, so from_grid(to_grid(x)) is exact. A
  // centre at or beyond 2^53 grid steps from 0 is a multiple of the step
  // already.
  auto on_grid = [&](double c) { return std::abs(c * g.scale) < 0x1p53 ? std::round(c * g.scale) / g.scale : c; };
  g.origin_x = on_grid(cx);
  g.origin_y = on_grid(cy);
  return g;
}

namespace {
// std::llround (halves away from zero) without the library call, which cost
// as much as the rest of the snap: below 2^52 the truncation and the fraction
// v - trunc(v) are both exact, so the comparison with 1/2 decides as llround does.
long long round_to_integer(double v) {
  if (!(std::abs(v) < 0x1p52)) return std::llround(v);
  auto t = static_cast<long long>(v);
  const double fraction = v - static_cast<double>(t);
  if (fraction >= 0.5) ++t;
  else if (fraction <= -0.5) --t;
  return t;
}
}  // namespace

IPoint to_grid(const Grid& g, Point p) {
  return {round_to_integer((p.x - g.origin_x) * g.scale), round_to_integer((p.y - g.origin_y) * g.scale)};
}

Point from_grid(const Grid& g, IPoint p) {
  return {g.origin_x + static_cast<double>(p.x) / g.scale, g.origin_y + static_cast<double>(p.y) / g.scale};
}

namespace {
IRing ring_to_grid(const Grid& g, const Ring& r) {
  IRing out;
  out.reserve(r.size());
  for (const Point& p : r) out.push_back(to_grid(g, p));
  return out;
}
Ring ring_from_grid(const Grid& g, const IRing& r) {
  Ring out;
  out.reserve(r.size());
  for (const IPoint& p : r) out.push_back(from_grid(g, p));
  return out;
}
}  // namespace

IPolygon to_grid(const Grid& g, const Polygon& p) {
  IPolygon out;
  out.outer = ring_to_grid(g, p.outer);
  for (const Ring& h : p.holes) out.holes.push_back(ring_to_grid(g, h));
  return out;
}

Polygon from_grid(const Grid& g, const IPolygon& p) {
  Polygon out;
  out.outer = ring_from_grid(g, p.outer);
  for (const IRing& h : p.holes) out.holes.push_back(ring_from_grid(g, h));
  return out;
}

// ---------------------------------------------------------------- predicates

double signed_area(const Ring& r) {
  double a = 0;
  const std::size_t n = r.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Point& p = r[i];
    const Point& q = r[(i + 1) % n];
    a += p.x * q.y - q.x * p.y;
  }
  return a / 2;
}

double area(const Polygon& p) {
  double a = std::abs(signed_area(p.outer));
  for (const Ring& h : p.holes) a -= std::abs(signed_area(h));
  return a;
}

Point area_centroid(const Polygon& p) {
  if (p.outer.empty()) return {};
  // Summed about the first vertex to keep the products small.
  const Point o = p.outer.front();
  double area2 = 0, cx = 0, cy = 0;
  for (std::size_t k = 0; k < p.boundary_count(); ++k) {
    const Ring& ring = p.boundary(k);
    const double sign = (k == 0) == is_ccw(ring) ? 1.0 : -1.0;  // outer counts positive, holes negative
    for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++) {
      const double x0 = ring[j].x - o.x, y0 = ring[j].y - o.y, x1 = ring[i].x - o.x, y1 = ring[i].y - o.y;
      const double w = sign * (x0 * y1 - x1 * y0);
      area2 += w;
      cx += (x0 + x1) * w;
      cy += (y0 + y1) * w;
    }
  }
  if (area2 == 0) return o;
  return {o.x + cx / (3 * area2), o.y + cy / (3 * area2)};
}

bool is_ccw(const Ring& r) { return signed_area(r) > 0; }

void canonical_start(Ring& r) {
  if (r.empty()) return;
  auto less = [](const Point& a, const Point& b) { return a.x < b.x || (a.x == b.x && a.y < b.y); };
  std::rotate(r.begin(), std::min_element(r.begin(), r.end(), less), r.end());
}

double orient(Point a, Point b, Point c) { return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x); }

double distance(Point a, Point b) { return std::hypot(a.x - b.x, a.y - b.y); }

Point closest_point_on_segment(Point p, Point a, Point b) {
  const double dx = b.x - a.x;
  const double dy = b.y - a.y;
  const double len2 = dx * dx + dy * dy;
  if (len2 == 0) return a;
  const double t = std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / len2, 0.0, 1.0);
  return {a.x + t * dx, a.y + t * dy};
}

double distance_to_segment(Point p, Point a, Point b) { return distance(p, closest_point_on_segment(p, a, b)); }

int locate(const Ring& r, Point q) {
  bool inside = false;
  const std::size_t n = r.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const Point& a = r[j];
    const Point& b = r[i];
    if (exact::on_segment(a, b, q)) return 0;
    if (exact::crosses_ray(a, b, q)) inside = !inside;
  }
  return inside ? 1 : -1;
}

int locate(const Polygon& p, Point q) {
  const int o = locate(p.outer, q);
  if (o <= 0) return o;
  for (const Ring& h : p.holes) {
    const int l = locate(h, q);
    if (l >= 0) return l == 0 ? 0 : -1;
  }
  return 1;
}

bool is_reflex(const Polygon& p, VertexRef v) {
  const Ring& r = p.boundary(static_cast<std::size_t>(v.boundary));
  const std::size_t n = r.size();
  const std::size_t i = static_cast<std::size_t>(v.index);
  // The interior lies to the left of every normalised boundary, so a right
  // turn is a reflex vertex on the outer ring and on holes alike.
  return orient(r[(i + n - 1) % n], r[i], r[(i + 1) % n]) < 0;
}

int reflex_vertex_count(const Polygon& p) {
  int count = 0;
  for (std::size_t k = 0; k < p.boundary_count(); ++k) {
    for (std::size_t i = 0; i < p.boundary(k).size(); ++i) {
      count += is_reflex(p, {static_cast<int>(k), static_cast<int>(i)}) ? 1 : 0;
    }
  }
  return count;
}

// ---------------------------------------------------------------- crossings

std::vector<std::pair<EdgeRef, EdgeRef>> crossing_edges(const IPolygon& p, std::size_t max_report) {
  return sweep::meeting_edges(sweep::rings_of(p), max_report);
}

std::vector<std::pair<EdgeRef, EdgeRef>> crossing_edges(const Polygon& p, std::size_t max_report) {
  const exact::Bounds b = exact::bounds_of(p);
  return crossing_edges(to_grid(grid_for_bounds(b.x0, b.y0, b.x1, b.y1), p), max_report);
}

// ---------------------------------------------------------------- normalisation

void validate_input(const Polygon& input) {
  if (input.outer.empty()) throw InputError("polygon is empty");
  for (std::size_t k = 0; k < input.boundary_count(); ++k) {
    const Ring& r = input.boundary(k);
    for (std::size_t i = 0; i < r.size(); ++i) {
      if (!std::isfinite(r[i].x) || !std::isfinite(r[i].y)) {
        throw InputError((k == 0 ? std::string("outer boundary") : "hole " + std::to_string(k)) +
                             " has a non-finite coordinate",
                         "", 0, static_cast<int>(i));
      }
    }
  }
  auto distinct = [](const Ring& r) {
    std::vector<std::pair<double, double>> v;
    for (const Point& p : r) v.emplace_back(p.x, p.y);
    std::sort(v.begin(), v.end());
    return std::unique(v.begin(), v.end()) - v.begin();
  };
  if (distinct(input.outer) < 3) throw InputError("outer boundary has fewer than 3 distinct vertices");
  // Traced images bring tens of thousands of noise holes: one scan of the
  // outer ring per hole vertex would be quadratic.
  if (input.holes.empty()) return;
  const detail::RingLocator outer(input.outer);
  for (std::size_t k = 0; k < input.holes.size(); ++k) {
    const Ring& h = input.holes[k];
    for (std::size_t i = 0; i < h.size(); ++i) {
      if (outer.locate(h[i]) < 0) {
        throw InputError("hole " + std::to_string(k + 1) + " lies outside the outer boundary", "", 0,
                         static_cast<int>(i));
      }
    }
  }
}

}  // namespace alphadecomp
