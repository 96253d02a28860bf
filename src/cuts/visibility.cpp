// The vertices a vertex of P sees: the u for which vu is a proper diagonal.
// The edges are visited nearest first (geometry/edge_index.hpp); each edge seen
// becomes an occluder in a horizon around v (cuts/horizon.hpp), and a box of
// edges is skipped when the occluders over its directions all lie between v
// and the box. So the search costs about what v sees and what hides it; each
// vertex it does reach gets the exact test of ProperDiagonals.
//
// The walk over a triangulation of P finds the same vertices without that
// test: see visible_vertices(const Triangulation&, ...) below.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>

#include "alphadecomp/cuts.hpp"
#include "cuts/horizon.hpp"
#include "cuts/internal.hpp"

namespace alphadecomp::detail {
std::vector<VertexRef> visible_vertices(const Shape& shape, const ProperDiagonals& proper, VertexRef v) {
  return visible_vertices(shape, proper, v, [](VertexRef) { return true; });
}

std::optional<std::vector<VertexRef>> visible_vertices(const Shape& shape, const ProperDiagonals& proper, VertexRef v,
                                                       const std::function<bool(VertexRef)>& wanted, std::size_t& work,
                                                       std::size_t budget) {
  const Corner c = corner(shape, v);
  const EdgeIndex& index = proper.index();
  const auto& edges = index.edges();
  Horizon horizon(c, /*open_sides=*/true);
  std::vector<VertexRef> out;
  const std::size_t start = work;
  bool over = false;
  index.by_distance(
      c.apex, [&](const EdgeIndex::Box& b) { return !horizon.hides(b); },
      [&](int id) {
        const BoundaryEdge& e = edges[static_cast<std::size_t>(id)];
        const VertexRef u{e.boundary, e.index};
        ++work;
        if (!(u == v) && c.inside(e.a - c.apex) && !horizon.hides(e.a) && wanted(u) &&
            proper(std::min(u, v), std::max(u, v)))
          out.push_back(u);
        horizon.add(e.a, e.b);
      },
      [&](double d) {
        over = d != INFINITY && work - start + horizon.steps() > budget;
        return !over;
      });
  work += horizon.steps();
  if (over) return std::nullopt;
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<VertexRef> visible_vertices(const Shape& shape, const ProperDiagonals& proper, VertexRef v,
                                        const std::function<bool(VertexRef)>& wanted, std::size_t* visited) {
  std::size_t work = 0;
  std::vector<VertexRef> out = *visible_vertices(shape, proper, v, wanted, work, SIZE_MAX);
  if (visited) *visited += work;
  return out;
}

// Why the walk finds exactly the u for which vu is a proper diagonal (no
// point of P's boundary on it but its ends, leaving both into P):
// - A wedge is an open set of rays from v that cross only open edges of the
//   triangulation (no edge of P) on their way into the triangle it is in.
//   The first wedges are the triangles at v, open on both sides: a ray along
//   a side runs along an edge at v and, beyond its far end, through a vertex.
// - A vertex r strictly inside the wedge is seen: the segment to it runs in
//   the interiors of triangles and open edges, which hold no boundary point.
//   The two halves are open at r, since rays through r go on through a
//   vertex. A vertex on a wedge's side is the end of an edge the wedge
//   crossed or lies on the ray of a vertex already passed: not seen.
// - Conversely, a segment vu with no boundary point but its ends runs near u
//   inside a triangle at u (or is an edge at v, which the fan reports) that it
//   entered across the edge opposite u; the rays about it were carried there.
// - A vertex beyond an edge is at least as far from v as the edge, so an edge
//   farther than max_distance is not crossed.
std::vector<VertexRef> visible_vertices(const Triangulation& t, VertexRef v, double max_distance,
                                        const std::function<bool(VertexRef)>& wanted) {
  const int vi = t.id(v);
  const IPoint o = t.point[static_cast<std::size_t>(vi)];
  const double limit2 = std::isfinite(max_distance) ? max_distance * max_distance * (1 + 1e-9) : INFINITY;
  // Squared distance from v to the segment xy, from below by far more than its rounding.
  auto farther = [&](int x, int y) {
    if (limit2 == INFINITY) return false;
    const IPoint& a = t.point[static_cast<std::size_t>(x)];
    const IPoint& b = t.point[static_cast<std::size_t>(y)];
    const double ax = static_cast<double>(a.x - o.x), ay = static_cast<double>(a.y - o.y);
    const double dx = static_cast<double>(b.x - a.x), dy = static_cast<double>(b.y - a.y);
    const double len2 = dx * dx + dy * dy;
    double s = len2 > 0 ? -(ax * dx + ay * dy) / len2 : 0;
    s = std::clamp(s, 0.0, 1.0);
    const double px = ax + s * dx, py = ay + s * dy;
    return (px * px + py * py) * (1 - 1e-9) > limit2;
  };
  struct State {
    int triangle;
    int corner;  // the vertex of the triangle across from the edge the wedge came in by
    IVec lo, hi;  // the wedge, open, counter-clockwise from lo to hi
  };
  std::vector<State> stack;
  std::vector<int> seen;
  // Carries the wedge across the edge of triangle tr opposite its corner j.
  auto cross_edge = [&](int tr, int j, const IVec& lo, const IVec& hi) {
    const Triangulation::Triangle& here = t.triangles[static_cast<std::size_t>(tr)];
    const int next = here.across[static_cast<std::size_t>(j)];
    if (next < 0) return;
    const int x = here.corner[static_cast<std::size_t>((j + 1) % 3)], y = here.corner[static_cast<std::size_t>((j + 2) % 3)];
    if (farther(x, y)) return;
    const auto& n = t.triangles[static_cast<std::size_t>(next)].corner;
    const int k = n[0] != x && n[0] != y ? 0 : n[1] != x && n[1] != y ? 1 : 2;
    stack.push_back({next, k, lo, hi});
  };
  for (int f = t.fan_start[static_cast<std::size_t>(vi)]; f < t.fan_start[static_cast<std::size_t>(vi) + 1]; ++f) {
    const int tr = t.fan[static_cast<std::size_t>(f)];
    const Triangulation::Triangle& fan = t.triangles[static_cast<std::size_t>(tr)];
    const auto& c = fan.corner;
    const int i = c[0] == vi ? 0 : c[1] == vi ? 1 : 2;
    const int p = c[static_cast<std::size_t>((i + 1) % 3)], q = c[static_cast<std::size_t>((i + 2) % 3)];
    // The edges vp and vq, when they are no edges of P, are diagonals.
    if (fan.across[static_cast<std::size_t>((i + 2) % 3)] >= 0) seen.push_back(p);
    if (fan.across[static_cast<std::size_t>((i + 1) % 3)] >= 0) seen.push_back(q);
    cross_edge(tr, i, t.point[static_cast<std::size_t>(p)] - o, t.point[static_cast<std::size_t>(q)] - o);
    while (!stack.empty()) {
      const State s = stack.back();
      stack.pop_back();
      // The triangle is (r, a, b) counter-clockwise; seen from v, b comes before a.
      const int k = s.corner;
      const int r = t.triangles[static_cast<std::size_t>(s.triangle)].corner[static_cast<std::size_t>(k)];
      const IVec d = t.point[static_cast<std::size_t>(r)] - o;
      const i64 after_lo = cross(s.lo, d), before_hi = cross(d, s.hi);
      if (after_lo > 0 && before_hi > 0) {
        seen.push_back(r);
        cross_edge(s.triangle, (k + 1) % 3, s.lo, d);  // edge br
        cross_edge(s.triangle, (k + 2) % 3, d, s.hi);  // edge ra
      } else if (after_lo <= 0) {
        cross_edge(s.triangle, (k + 2) % 3, s.lo, s.hi);
      } else {
        cross_edge(s.triangle, (k + 1) % 3, s.lo, s.hi);
      }
    }
  }
  std::sort(seen.begin(), seen.end());
  seen.erase(std::unique(seen.begin(), seen.end()), seen.end());
  std::vector<VertexRef> out;
  for (int u : seen) {
    const VertexRef w = t.vertex[static_cast<std::size_t>(u)];
    if (wanted(w)) out.push_back(w);
  }
  return out;
}

}  // namespace alphadecomp::detail
