// The geometric predicates of the pipeline, in one place. Grid coordinates
// stay below 2^28 in magnitude (geometry.hpp, kGridBits), so every cross
// product of two grid vectors fits an int64 with room to spare and every sign
// below is exact. The few tests on user coordinates (doubles) are at the end.
// Tested on their own, against a long-double reference: tests/exact_test.cpp.
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include "alphadecomp/geometry.hpp"

namespace alphadecomp::exact {

using i64 = std::int64_t;
__extension__ typedef __int128 i128;

// ---------------------------------------------------------------- vectors

struct Vec {
  i64 x = 0;
  i64 y = 0;
};

inline Vec operator-(const IPoint& a, const IPoint& b) { return {a.x - b.x, a.y - b.y}; }
inline i64 cross(const Vec& a, const Vec& b) { return a.x * b.y - a.y * b.x; }
inline i64 dot(const Vec& a, const Vec& b) { return a.x * b.x + a.y * b.y; }

inline int sign(i64 v) { return (v > 0) - (v < 0); }

// > 0 if c lies left of a->b, < 0 right of it, 0 on its line.
inline i64 orient(const IPoint& a, const IPoint& b, const IPoint& c) {
  return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}

// Lexicographic order (x, then y): the order of the sweeps.
inline bool lex_less(const IPoint& a, const IPoint& b) { return a.x < b.x || (a.x == b.x && a.y < b.y); }

// ---------------------------------------------------------------- directions

// a and b are parallel up to the grid's rounding: snapping moves each end of
// them by at most half a unit per coordinate, so vectors that were exactly
// parallel before snapping have |cross| <= sqrt(2) (|a| + |b|) + 2 after it.
// Without this a straight angle of a rotated input, snapped, reads as reflex
// by 1e-8 rad and asks for a needless second cut.
inline bool parallel_up_to_snapping(const Vec& a, const Vec& b) {
  const double la = std::hypot(static_cast<double>(a.x), static_cast<double>(a.y));
  const double lb = std::hypot(static_cast<double>(b.x), static_cast<double>(b.y));
  return std::abs(static_cast<double>(cross(a, b))) <= std::sqrt(2.0) * (la + lb) + 2;
}

// Where v points, measured counter-clockwise from ref: 0 on ref's ray, 1 in
// (0, pi), 2 on the opposite ray, 3 in (pi, 2 pi). Comparing these classes
// before a cross product orders directions without any angle arithmetic.
inline int half_turn_class(const Vec& ref, const Vec& v) {
  const i64 c = cross(ref, v);
  if (c > 0) return 1;
  if (c < 0) return 3;
  return dot(ref, v) > 0 ? 0 : 2;
}

// v comes strictly before w when sweeping counter-clockwise from ref.
inline bool ccw_before(const Vec& ref, const Vec& v, const Vec& w) {
  const int hv = half_turn_class(ref, v);
  const int hw = half_turn_class(ref, w);
  if (hv != hw) return hv < hw;
  return cross(v, w) > 0;
}

// d lies strictly inside the wedge swept counter-clockwise from `from` to `to`.
inline bool in_open_wedge(const Vec& from, const Vec& to, const Vec& d) {
  return half_turn_class(from, d) != 0 && ccw_before(from, d, to);
}

// ---------------------------------------------------------------- segments

// Whether p, known to lie on the line of a-b, lies on the segment.
inline bool in_box(const IPoint& a, const IPoint& b, const IPoint& p) {
  return std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= p.y &&
         p.y <= std::max(a.y, b.y);
}

// p lies on the closed segment a-b.
inline bool on_segment(const IPoint& a, const IPoint& b, const IPoint& p) {
  return orient(a, b, p) == 0 && in_box(a, b, p);
}

// p lies on the open segment a-b: on it, and neither end.
inline bool on_open_segment(const IPoint& a, const IPoint& b, const IPoint& p) {
  return orient(a, b, p) == 0 && dot(p - a, b - a) > 0 && dot(p - b, a - b) > 0;
}

// u and w lie on one ray from s (both other than s): the segments s-u and s-w,
// which share the end s, overlap along a piece of both.
inline bool same_ray(const IPoint& s, const IPoint& u, const IPoint& w) {
  return orient(s, u, w) == 0 && dot(u - s, w - s) > 0;
}

// Whether the closed segments a-b and c-d have a point in common.
inline bool segments_meet(const IPoint& a, const IPoint& b, const IPoint& c, const IPoint& d) {
  const int d1 = sign(orient(c, d, a));
  const int d2 = sign(orient(c, d, b));
  const int d3 = sign(orient(a, b, c));
  const int d4 = sign(orient(a, b, d));
  if (d1 * d2 < 0 && d3 * d4 < 0) return true;
  return (d1 == 0 && in_box(c, d, a)) || (d2 == 0 && in_box(c, d, b)) || (d3 == 0 && in_box(a, b, c)) ||
         (d4 == 0 && in_box(a, b, d));
}

// Whether a-b and c-d cross at a point interior to both.
inline bool segments_cross(const IPoint& a, const IPoint& b, const IPoint& c, const IPoint& d) {
  return sign(orient(a, b, c)) * sign(orient(a, b, d)) < 0 && sign(orient(c, d, a)) * sign(orient(c, d, b)) < 0;
}

// Whether p lies closer than one grid step to the segment a-b without
// touching it. Only the foot of p inside the segment counts: an end point is
// a grid point, at least a whole step from p unless it is p.
inline bool within_a_step(const IPoint& a, const IPoint& b, const IPoint& p) {
  const i64 dx = b.x - a.x, dy = b.y - a.y;
  if ((p.x - a.x) * dx + (p.y - a.y) * dy < 0 || (p.x - b.x) * dx + (p.y - b.y) * dy > 0) return false;
  const i128 o = orient(a, b, p);
  return o != 0 && o * o < static_cast<i128>(dx) * dx + static_cast<i128>(dy) * dy;
}

// ---------------------------------------------------------------- rings

// Whether the edge a-b crosses the horizontal ray from q to the right, the
// ends counted half-open in y so that a ray through a vertex counts once.
// q must not lie on the edge.
inline bool crosses_ray(const IPoint& a, const IPoint& b, const IPoint& q) {
  return (a.y > q.y) != (b.y > q.y) && (orient(a, b, q) > 0) == (b.y > a.y);
}

// Crossing parity of a horizontal ray from q. q must not lie on the ring; an
// edge walked in both directions is crossed twice and cancels, so weakly
// simple rings are handled too.
inline bool inside_ring(const IRing& r, const IPoint& q) {
  bool inside = false;
  const std::size_t n = r.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    if (crosses_ray(r[j], r[i], q)) inside = !inside;
  }
  return inside;
}

// Twice the signed area of a ring (positive: counter-clockwise). 128 bits:
// the partial sums of a long spiky ring can exceed 2^63.
inline i128 twice_area(const IRing& r) {
  i128 a = 0;
  for (std::size_t i = 0, n = r.size(); i < n; ++i) {
    const IPoint& p = r[i];
    const IPoint& q = r[i + 1 == n ? 0 : i + 1];
    a += static_cast<i128>(p.x) * q.y - static_cast<i128>(q.x) * p.y;
  }
  return a;
}

// The closed bounding box of grid points.
struct Box {
  i64 x0, y0, x1, y1;
  [[nodiscard]] bool contains(const IPoint& q) const { return x0 <= q.x && q.x <= x1 && y0 <= q.y && q.y <= y1; }
  // The open boxes overlap: boxes that only touch do not.
  [[nodiscard]] bool overlaps(const Box& o) const { return x0 < o.x1 && o.x0 < x1 && y0 < o.y1 && o.y0 < y1; }
};

// The box of a ring of at least one point.
inline Box box_of(const IRing& r) {
  Box b{r[0].x, r[0].y, r[0].x, r[0].y};
  for (const IPoint& q : r) {
    b.x0 = std::min(b.x0, q.x);
    b.y0 = std::min(b.y0, q.y);
    b.x1 = std::max(b.x1, q.x);
    b.y1 = std::max(b.y1, q.y);
  }
  return b;
}

// ---------------------------------------------------------------- user coordinates

// The bounding box of user points; empty (inverted, infinite) until a point is
// added.
struct Bounds {
  double x0 = std::numeric_limits<double>::infinity();
  double y0 = std::numeric_limits<double>::infinity();
  double x1 = -std::numeric_limits<double>::infinity();
  double y1 = -std::numeric_limits<double>::infinity();
  void add(const Point& q) {
    x0 = std::min(x0, q.x);
    y0 = std::min(y0, q.y);
    x1 = std::max(x1, q.x);
    y1 = std::max(y1, q.y);
  }
  [[nodiscard]] bool contains(const Point& q) const { return !(q.x < x0 || q.x > x1 || q.y < y0 || q.y > y1); }
};

inline Bounds bounds_of(const Ring& r) {
  Bounds b;
  for (const Point& q : r) b.add(q);
  return b;
}

// Every boundary of p.
inline Bounds bounds_of(const Polygon& p) {
  Bounds b;
  for (std::size_t k = 0; k < p.boundary_count(); ++k)
    for (const Point& q : p.boundary(k)) b.add(q);
  return b;
}

// q lies on the closed segment a-b: exact for the inputs' values (an
// orientation of exactly 0), as the file's coordinates stand.
inline bool on_segment(const Point& a, const Point& b, const Point& q) {
  return alphadecomp::orient(a, b, q) == 0 && std::min(a.x, b.x) <= q.x && q.x <= std::max(a.x, b.x) &&
         std::min(a.y, b.y) <= q.y && q.y <= std::max(a.y, b.y);
}

// crosses_ray() on user coordinates: the edge's x at q's height, rounded once,
// lies right of q. The formula of gt_eval's point-in-polygon test, so the
// evaluation's assignments agree with it.
inline bool crosses_ray(const Point& a, const Point& b, const Point& q) {
  return (a.y > q.y) != (b.y > q.y) && q.x < a.x + (q.y - a.y) * (b.x - a.x) / (b.y - a.y);
}

}  // namespace alphadecomp::exact
