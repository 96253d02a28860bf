// Exact predicates on the integer grid, in one place. Grid coordinates stay
// below 2^28 in magnitude (geometry.hpp, kGridBits), so every cross product of
// two grid vectors fits an int64 with room to spare.
#pragma once
#include <algorithm>
#include <cstdint>

#include "alphadecomp/geometry.hpp"

namespace alphadecomp::exact {

using i64 = std::int64_t;
__extension__ typedef __int128 i128;

// > 0 if c lies left of a->b, < 0 right of it, 0 on its line.
inline i64 orient(const IPoint& a, const IPoint& b, const IPoint& c) {
  return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}

inline int sign(i64 v) { return (v > 0) - (v < 0); }

// Lexicographic order (x, then y): the order of the sweeps.
inline bool lex_less(const IPoint& a, const IPoint& b) { return a.x < b.x || (a.x == b.x && a.y < b.y); }

// Whether p, known to lie on the line of a-b, lies on the segment.
inline bool in_box(const IPoint& a, const IPoint& b, const IPoint& p) {
  return std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= p.y &&
         p.y <= std::max(a.y, b.y);
}

inline bool on_segment(const IPoint& a, const IPoint& b, const IPoint& p) {
  return orient(a, b, p) == 0 && in_box(a, b, p);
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
  auto sign = [](i64 v) { return (v > 0) - (v < 0); };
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

}  // namespace alphadecomp::exact
