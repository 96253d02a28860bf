// The decomposition invariant checker, in the spirit of Boost.Polygon's
// verify_output: it trusts nothing the pipeline computed and re-derives every
// claim from P, the cuts and the components, exactly on P's integer grid
// wherever a sign decides the answer.
#include <polyclipping/clipper.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <sstream>
#include <string>
#include <unordered_map>
#include <unordered_set>

#include "alphadecomp/decompose.hpp"
#include "alphadecomp/part_cuts.hpp"
#include "geometry/edge_index.hpp"
#include "geometry/exact.hpp"

namespace alphadecomp {
namespace {
using namespace exact;

std::string num(double v) {
  std::ostringstream s;
  s.precision(10);
  s << v;
  return s.str();
}
std::string at(Point p) { return "(" + num(p.x) + ", " + num(p.y) + ")"; }
std::string name(VertexRef v) { return "(" + std::to_string(v.boundary) + ", " + std::to_string(v.index) + ")"; }

struct PointHash {
  std::size_t operator()(const IPoint& p) const {
    const auto x = static_cast<std::uint64_t>(p.x), y = static_cast<std::uint64_t>(p.y);
    return std::hash<std::uint64_t>()(x * 0x9E3779B97F4A7C15ULL ^ y);
  }
};
struct Edge {
  IPoint a, b;
  friend bool operator==(const Edge&, const Edge&) = default;
};
struct EdgeHash {
  std::size_t operator()(const Edge& e) const { return PointHash()(e.a) * 31 + PointHash()(e.b); }
};

// P on its grid, with each grid point mapped back to the vertex of P there,
// and an index of P's edges.
struct Context {
  const Shape& shape;
  IPolygon p;
  std::unordered_map<IPoint, VertexRef, PointHash> vertex_at;
  detail::EdgeIndex edges;

  explicit Context(const Shape& s) : shape(s), p(to_grid(s.grid, s.polygon)), edges(p) {
    for (std::size_t k = 0; k < s.polygon.boundary_count(); ++k) {
      const IRing& r = ring(k);
      for (std::size_t i = 0; i < r.size(); ++i) vertex_at.emplace(r[i], VertexRef{static_cast<int>(k), static_cast<int>(i)});
    }
  }
  [[nodiscard]] const IRing& ring(std::size_t k) const { return k == 0 ? p.outer : p.holes[k - 1]; }
  [[nodiscard]] bool has(VertexRef v) const {
    return v.boundary >= 0 && static_cast<std::size_t>(v.boundary) < shape.polygon.boundary_count() &&
           v.index >= 0 && static_cast<std::size_t>(v.index) < ring(v.boundary).size();
  }
  [[nodiscard]] const IPoint& pos(VertexRef v) const { return ring(v.boundary)[v.index]; }
  [[nodiscard]] Point point(VertexRef v) const { return shape.polygon.boundary(v.boundary)[v.index]; }
  [[nodiscard]] VertexRef next(VertexRef v) const {
    return {v.boundary, (v.index + 1) % static_cast<int>(ring(v.boundary).size())};
  }
  [[nodiscard]] VertexRef prev(VertexRef v) const {
    const int n = static_cast<int>(ring(v.boundary).size());
    return {v.boundary, (v.index + n - 1) % n};
  }
  // The open segment from v towards q starts inside P.
  [[nodiscard]] bool enters_p(VertexRef v, const IPoint& q) const {
    return in_open_wedge(pos(next(v)) - pos(v), pos(prev(v)) - pos(v), q - pos(v));
  }
  [[nodiscard]] Point user(const IPoint& q) const { return from_grid(shape.grid, q); }
};

// ---------------------------------------------------------------- cuts

std::string check_cut(const Context& c, const Cut& cut, std::size_t i) {
  const std::string label = "cut " + std::to_string(i);
  for (const VertexRef& v : {cut.from, cut.to}) {
    if (!c.has(v)) return label + " names vertex " + name(v) + ", which P does not have";
  }
  if (!(cut.a == c.point(cut.from)) || !(cut.b == c.point(cut.to))) {
    return label + " runs from " + at(cut.a) + " to " + at(cut.b) + ", not between vertices " + name(cut.from) +
           " and " + name(cut.to) + " of P";
  }
  if (cut.from == cut.to) return label + " joins vertex " + name(cut.from) + " to itself";
  const IPoint a = c.pos(cut.from);
  const IPoint b = c.pos(cut.to);
  if (!c.enters_p(cut.from, b)) return label + " leaves P at its end " + name(cut.from) + " " + at(cut.a);
  if (!c.enters_p(cut.to, a)) return label + " leaves P at its end " + name(cut.to) + " " + at(cut.b);
  // The first edge of P (boundary by boundary) that meets the cut. Edges at
  // the cut's ends meet it only there, given that it enters P.
  int first = -1;
  c.edges.any_near_segment(a, b, [&](int id) {
    const detail::BoundaryEdge& e = c.edges.edges()[static_cast<std::size_t>(id)];
    if (e.a == a || e.b == a || e.a == b || e.b == b) return false;
    if ((first < 0 || id < first) && segments_meet(a, b, e.a, e.b)) first = id;
    return false;
  });
  if (first >= 0) {
    const detail::BoundaryEdge& e = c.edges.edges()[static_cast<std::size_t>(first)];
    return label + " " + at(cut.a) + " - " + at(cut.b) + " crosses the boundary of P at edge (" +
           std::to_string(e.boundary) + ", " + std::to_string(e.index) + ")";
  }
  return "";
}

std::string check_cut_pair(const Context& c, const std::vector<Cut>& cuts, std::size_t i, std::size_t j) {
  const IPoint a = c.pos(cuts[i].from), b = c.pos(cuts[i].to);
  const IPoint p = c.pos(cuts[j].from), q = c.pos(cuts[j].to);
  const std::string pair = "cuts " + std::to_string(i) + " and " + std::to_string(j);
  if ((a == p && b == q) || (a == q && b == p)) return pair + " are the same diagonal " + at(cuts[i].a) + " - " + at(cuts[i].b);
  const bool shared = a == p || a == q || b == p || b == q;
  if (!shared) {
    if (segments_meet(a, b, p, q)) return pair + " cross";
    return "";
  }
  const IPoint s = (a == p || a == q) ? a : b;
  const IPoint u = s == a ? b : a;
  const IPoint w = (s == p) ? q : p;
  if (same_ray(s, u, w)) return pair + " overlap from " + at(c.user(s));
  return "";
}

// ---------------------------------------------------------------- components

struct Visit {
  int ring;
  int index;
};

const IRing& ring_of(const IPolygon& p, int k) { return k == 0 ? p.outer : p.holes[k - 1]; }

std::string ring_label(int k) { return k == 0 ? "its outer ring" : "hole " + std::to_string(k - 1); }

// A component ring may touch itself at a vertex, but only so that the angles
// of its visits there do not overlap: each visit's angle, from the edge out
// counter-clockwise to the edge in, must end before the next visit's begins.
bool visits_touch_only(const IRing& r, const IPoint& v, std::vector<Visit> visits) {
  const std::size_t n = r.size();
  auto out = [&](const Visit& x) { return r[(x.index + 1) % n] - v; };
  auto in = [&](const Visit& x) { return r[(x.index + n - 1) % n] - v; };
  const Vec ref = out(visits[0]);
  std::sort(visits.begin(), visits.end(), [&](const Visit& x, const Visit& y) { return ccw_before(ref, out(x), out(y)); });
  for (std::size_t i = 0; i < visits.size(); ++i) {
    const Visit& here = visits[i];
    const Visit& then = visits[(i + 1) % visits.size()];
    if (half_turn_class(out(here), out(then)) == 0) return false;
    if (ccw_before(out(here), out(then), in(here))) return false;
  }
  return true;
}

std::string check_ring_shape(const IRing& r, const std::string& label, const Context& c) {
  const std::size_t n = r.size();
  if (n < 3) return label + " has fewer than 3 vertices";
  for (std::size_t i = 0; i < n; ++i) {
    const IPoint& u = r[(i + n - 1) % n];
    const IPoint& v = r[i];
    const IPoint& w = r[(i + 1) % n];
    if (v == w) return label + " repeats vertex " + at(c.user(v));
    if (same_ray(v, u, w)) return label + " folds back at vertex " + at(c.user(v));
  }
  return "";
}

// crossing_edges() of g, through g's edge index: every pair of edges that
// meet other than where adjacent edges share their vertex (there only when
// they fold back onto each other), sorted.
std::vector<std::pair<EdgeRef, EdgeRef>> crossing_pairs(const IPolygon& g, const detail::EdgeIndex& index) {
  std::vector<std::pair<EdgeRef, EdgeRef>> out;
  const auto& edges = index.edges();
  if (edges.size() < 2) return out;
  auto adjacent = [&](const detail::BoundaryEdge& e, const detail::BoundaryEdge& f) {
    if (e.boundary != f.boundary) return false;
    const int n = static_cast<int>(ring_of(g, e.boundary).size());
    const int d = (e.index - f.index + n) % n;
    return d == 1 || d == n - 1;
  };
  auto folds_back = [](const detail::BoundaryEdge& e, const detail::BoundaryEdge& f) {
    const detail::BoundaryEdge& first = e.b == f.a ? e : f;
    const detail::BoundaryEdge& second = e.b == f.a ? f : e;
    return same_ray(first.b, first.a, second.b);
  };
  for (std::size_t i = 0; i < edges.size(); ++i) {
    const detail::BoundaryEdge& e = edges[i];
    index.any_near_segment(e.a, e.b, [&](int id) {
      if (static_cast<std::size_t>(id) <= i) return false;
      const detail::BoundaryEdge& f = edges[static_cast<std::size_t>(id)];
      if (adjacent(e, f) ? folds_back(e, f) : segments_meet(e.a, e.b, f.a, f.b))
        out.emplace_back(EdgeRef{e.boundary, e.index}, EdgeRef{f.boundary, f.index});
      return false;
    });
  }
  std::sort(out.begin(), out.end(), [](const auto& u, const auto& v) {
    return std::tie(u.first.boundary, u.first.index, u.second.boundary, u.second.index) <
           std::tie(v.first.boundary, v.first.index, v.second.boundary, v.second.index);
  });
  return out;
}

std::string check_crossings(const IPolygon& g, const detail::EdgeIndex& index, const std::string& label,
                            const Context& c, const std::unordered_set<Edge, EdgeHash>& cut_edges) {
  for (const auto& [e, f] : crossing_pairs(g, index)) {
    const IRing& re = ring_of(g, e.boundary);
    const IRing& rf = ring_of(g, f.boundary);
    const IPoint ea = re[e.index], eb = re[(e.index + 1) % re.size()];
    const IPoint fa = rf[f.index], fb = rf[(f.index + 1) % rf.size()];
    const std::string where = at(c.user(ea)) + " - " + at(c.user(eb));
    if (e.boundary != f.boundary) {
      return label + ": " + ring_label(e.boundary) + " and " + ring_label(f.boundary) + " meet at edge " + where;
    }
    if (ea == fb && eb == fa) {
      if (cut_edges.count({ea, eb}) == 0) return label + " walks edge " + where + " twice, and it is not a cut";
      continue;
    }
    const int shared = (ea == fa) + (ea == fb) + (eb == fa) + (eb == fb);
    if (shared == 0) return label + " is not simple: its edge " + where + " meets another edge";
    const IPoint s = (ea == fa || ea == fb) ? ea : eb;
    const IPoint u = s == ea ? eb : ea;
    const IPoint w = s == fa ? fb : fa;
    if (same_ray(s, u, w)) return label + " is not simple: two edges overlap at " + at(c.user(s));
  }
  return "";
}

std::string check_touching(const IPolygon& g, const std::string& label, const Context& c) {
  std::unordered_map<IPoint, std::vector<Visit>, PointHash> visits;
  for (int k = 0; k < static_cast<int>(1 + g.holes.size()); ++k) {
    const IRing& r = ring_of(g, k);
    for (int i = 0; i < static_cast<int>(r.size()); ++i) visits[r[i]].push_back({k, i});
  }
  std::vector<std::pair<IPoint, std::vector<Visit>>> repeated;
  for (auto& [v, list] : visits) {
    if (list.size() > 1) repeated.emplace_back(v, std::move(list));
  }
  // Report the lexicographically first offender whatever the hash order.
  std::sort(repeated.begin(), repeated.end(), [](const auto& x, const auto& y) { return lex_less(x.first, y.first); });
  for (const auto& [v, list] : repeated) {
    for (const Visit& x : list) {
      if (x.ring != list[0].ring) {
        return label + ": " + ring_label(list[0].ring) + " and " + ring_label(x.ring) + " touch at " + at(c.user(v));
      }
    }
    if (!visits_touch_only(ring_of(g, list[0].ring), v, list)) {
      return label + " is not simple: " + ring_label(list[0].ring) + " crosses itself at " + at(c.user(v));
    }
  }
  return "";
}

// Each hole lies inside the outer ring and in no other hole. The rings
// neither meet nor touch (checked before), so it suffices that the point
// just west of the hole's smallest vertex lies on the component's side (the
// left, for every ring) of the edge a ray down from there meets first. The
// first offender in order.
std::string check_holes_inside(const IPolygon& g, const detail::EdgeIndex& index, const std::string& label) {
  for (std::size_t h = 0; h < g.holes.size(); ++h) {
    const IPoint q = *std::min_element(g.holes[h].begin(), g.holes[h].end(), lex_less);
    const int id = index.edge_below_left(q);
    if (id >= 0 && index.edges()[static_cast<std::size_t>(id)].a.x < index.edges()[static_cast<std::size_t>(id)].b.x)
      continue;
    const int k = id < 0 ? 0 : index.edges()[static_cast<std::size_t>(id)].boundary;
    if (k == 0) return label + ": hole " + std::to_string(h) + " is not inside its outer ring";
    return label + ": hole " + std::to_string(h) + " lies inside hole " + std::to_string(k - 1);
  }
  return "";
}

// Each component is made of P's vertices and is simple except where a cut is
// walked in both directions and where its ring touches itself at a vertex.
std::string check_component(const Context& c, const Polygon& comp, std::size_t ci,
                            const std::unordered_set<Edge, EdgeHash>& cut_edges, IPolygon& g) {
  const std::string label = "component " + std::to_string(ci);
  g = IPolygon{};
  for (std::size_t k = 0; k < comp.boundary_count(); ++k) {
    IRing r;
    for (const Point& q : comp.boundary(k)) {
      const IPoint gq = to_grid(c.shape.grid, q);
      const auto it = c.vertex_at.find(gq);
      if (it == c.vertex_at.end() || !(c.point(it->second) == q)) {
        return label + " has vertex " + at(q) + ", which is not a vertex of P";
      }
      r.push_back(gq);
    }
    (k == 0 ? g.outer : g.holes.emplace_back()) = std::move(r);
  }
  for (int k = 0; k < static_cast<int>(comp.boundary_count()); ++k) {
    const IRing& r = ring_of(g, k);
    const std::string ring = label + " " + ring_label(k);
    if (std::string e = check_ring_shape(r, ring, c); !e.empty()) return e;
    const i128 a2 = exact::twice_area(r);
    if (k == 0 && a2 <= 0) return ring + " is not counter-clockwise";
    if (k > 0 && a2 >= 0) return ring + " is not clockwise";
  }
  const detail::EdgeIndex index(g);
  if (std::string e = check_crossings(g, index, label, c, cut_edges); !e.empty()) return e;
  if (std::string e = check_touching(g, label, c); !e.empty()) return e;
  return check_holes_inside(g, index, label);
}

// ---------------------------------------------------------------- tiling

using ClipperLib::Paths;

// Clipper rounds the points it computes to its integer grid. At P's own
// resolution that loses slivers where a weakly simple component walks a cut
// across a neck one grid step wide (normalize() opens touching rings that way),
// and the union then misses area the component does cover. On a grid 256 times
// finer every such ring the fuzzers found comes out exact (16 was not enough
// for one); 2^27 * 256 = 2^35 is well inside Clipper's 2^62 range.
constexpr i64 kClipScale = 256;

Paths clipper_paths(const IPolygon& g) {
  Paths out;
  for (int k = 0; k < static_cast<int>(1 + g.holes.size()); ++k) {
    ClipperLib::Path path;
    for (const IPoint& q : ring_of(g, k)) path.emplace_back(q.x * kClipScale, q.y * kClipScale);
    out.push_back(std::move(path));
  }
  return out;
}

Paths clip(const Paths& a, const Paths& b, ClipperLib::ClipType type) {
  ClipperLib::Clipper clipper;
  clipper.AddPaths(a, ClipperLib::ptSubject, true);
  if (!b.empty()) clipper.AddPaths(b, ClipperLib::ptClip, true);
  Paths out;
  clipper.Execute(type, out, ClipperLib::pftNonZero, ClipperLib::pftNonZero);
  return out;
}

double net_area(const Paths& paths) {
  double a = 0;
  for (const auto& path : paths) a += ClipperLib::Area(path);
  return a;
}

// The first vertex of the largest piece, to say where a difference lies.
IPoint somewhere(const Paths& paths) {
  const auto it = std::max_element(paths.begin(), paths.end(), [](const auto& x, const auto& y) {
    return std::abs(ClipperLib::Area(x)) < std::abs(ClipperLib::Area(y));
  });
  return {(*it)[0].X / kClipScale, (*it)[0].Y / kClipScale};
}

std::string find_overlap(const Context& c, const std::vector<IPolygon>& grids) {
  std::vector<Paths> paths;
  std::vector<Box> boxes;
  for (const IPolygon& g : grids) {
    paths.push_back(clipper_paths(g));
    boxes.push_back(box_of(g.outer));
  }
  for (std::size_t i = 0; i < grids.size(); ++i) {
    for (std::size_t j = i + 1; j < grids.size(); ++j) {
      if (!boxes[i].overlaps(boxes[j])) continue;
      const Paths both = clip(paths[i], paths[j], ClipperLib::ctIntersection);
      if (net_area(both) > 0) {
        return "components " + std::to_string(i) + " and " + std::to_string(j) + " overlap near " +
               at(c.user(somewhere(both)));
      }
    }
  }
  return "";
}

i128 twice_area(const IPolygon& g) {
  i128 a = 0;
  for (int k = 0; k < static_cast<int>(1 + g.holes.size()); ++k) a += exact::twice_area(ring_of(g, k));
  return a;
}

// Where the components fail to tile P, found with Clipper's union and
// intersections; called only once the exact edge count below has failed, to
// say where the fault lies. "" when Clipper sees no fault there: its rounding
// of crossings at needles one grid step wide can miss a fault as well as
// invent one (tests/data/regress/pipeline_*checker_false_alarm*), so it never
// decides acceptance.
std::string locate_tiling_fault(const Context& c, const std::vector<Polygon>& comps, const std::vector<IPolygon>& grids) {
  i128 sum2 = 0;
  double sum = 0;
  for (std::size_t i = 0; i < comps.size(); ++i) {
    sum2 += twice_area(grids[i]);
    sum += area(comps[i]);
  }
  const i128 total2 = twice_area(c.p);
  const std::string areas = "the components cover area " + num(sum) + " and P has area " + num(area(c.shape.polygon));
  Paths all;
  for (const IPolygon& g : grids) {
    const Paths p = clipper_paths(g);
    all.insert(all.end(), p.begin(), p.end());
  }
  const Paths cover = clip(all, {}, ClipperLib::ctUnion);
  const Paths p = clipper_paths(c.p);
  const Paths uncovered = clip(p, cover, ClipperLib::ctDifference);
  if (sum2 > total2) {
    const std::string pair = find_overlap(c, grids);
    return (pair.empty() ? "" : pair + ": ") + areas;
  }
  if (sum2 < total2) {
    std::string e = areas + " (a missing component?)";
    if (net_area(uncovered) > 0) e += "; no component covers P near " + at(c.user(somewhere(uncovered)));
    return e;
  }
  if (net_area(uncovered) > 0) return "no component covers P near " + at(c.user(somewhere(uncovered)));
  if (net_area(clip(cover, p, ClipperLib::ctDifference)) <= 0) return "";
  for (std::size_t i = 0; i < grids.size(); ++i) {
    const Paths outside = clip(clipper_paths(grids[i]), p, ClipperLib::ctDifference);
    if (net_area(outside) > 0) return "component " + std::to_string(i) + " extends outside P near " + at(c.user(somewhere(outside)));
  }
  return "";
}

// Every boundary edge of P bounds exactly one component, in P's direction;
// every cut bounds one on each side; no component has any other edge.
//
// This exact count is what proves the tiling. The components' directed edges
// then add up to P's boundary as a chain (each cut appears once each way and
// cancels), and winding numbers add with chains, so at every point off the
// edges the components' winding numbers sum to P's. check_component() has
// already shown each component weakly simple, outer ring counter-clockwise,
// holes clockwise, inside it and apart: its winding number is 1 inside it and
// 0 elsewhere. A sum of such 0/1 functions equal to P's own 0/1 function means
// no two components overlap, together they cover P, and none reaches outside
// it; the exact areas add up as a consequence.
std::string check_edges(const Context& c, const Decomposition& d, const std::vector<IPolygon>& grids) {
  struct Use {
    int count = 0;
    std::size_t component = 0;
  };
  std::unordered_map<Edge, Use, EdgeHash> uses;
  for (std::size_t ci = 0; ci < grids.size(); ++ci) {
    for (int k = 0; k < static_cast<int>(1 + grids[ci].holes.size()); ++k) {
      const IRing& r = ring_of(grids[ci], k);
      for (std::size_t i = 0; i < r.size(); ++i) {
        Use& u = uses[{r[i], r[(i + 1) % r.size()]}];
        if (u.count++ == 0) u.component = ci;
      }
    }
  }
  for (std::size_t k = 0; k < c.shape.polygon.boundary_count(); ++k) {
    const IRing& r = c.ring(k);
    for (std::size_t i = 0; i < r.size(); ++i) {
      const auto it = uses.find({r[i], r[(i + 1) % r.size()]});
      const int n = it == uses.end() ? 0 : it->second.count;
      if (n != 1) {
        return "edge (" + std::to_string(k) + ", " + std::to_string(i) + ") of P bounds " + std::to_string(n) +
               " components instead of one";
      }
      uses.erase(it);
    }
  }
  for (std::size_t i = 0; i < d.cuts.size(); ++i) {
    const IPoint a = c.pos(d.cuts[i].from), b = c.pos(d.cuts[i].to);
    for (const Edge& e : {Edge{a, b}, Edge{b, a}}) {
      const auto it = uses.find(e);
      const int n = it == uses.end() ? 0 : it->second.count;
      if (n != 1) {
        return "cut " + std::to_string(i) + " bounds " + std::to_string(n) + " components from " + at(c.user(e.a)) +
               " to " + at(c.user(e.b)) + " instead of one";
      }
      uses.erase(it);
    }
  }
  if (!uses.empty()) {
    const auto it = std::min_element(uses.begin(), uses.end(), [](const auto& x, const auto& y) {
      return x.second.component < y.second.component ||
             (x.second.component == y.second.component && lex_less(x.first.a, y.first.a));
    });
    return "component " + std::to_string(it->second.component) + " has edge " + at(c.user(it->first.a)) + " - " +
           at(c.user(it->first.b)) + ", which is neither an edge of P nor a cut";
  }
  return "";
}

// Euler: a cut between boundaries not yet joined merges a hole into another
// boundary; any other cut splits a component in two.
std::string check_counts(const Context& c, const Decomposition& d) {
  std::vector<int> parent(c.shape.polygon.boundary_count());
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  int merges = 0;
  for (const Cut& cut : d.cuts) {
    const int a = find(cut.from.boundary), b = find(cut.to.boundary);
    if (a != b) {
      parent[a] = b;
      ++merges;
    }
  }
  const std::size_t cuts = d.cuts.size();
  const std::size_t expected = 1 + cuts - static_cast<std::size_t>(merges);
  if (d.components.size() != expected) {
    return std::to_string(d.components.size()) + " components, but " + std::to_string(cuts) + " cuts of which " +
           std::to_string(merges) + " join a hole to another boundary make " + std::to_string(expected);
  }
  std::size_t holes = 0;
  for (const Polygon& comp : d.components) holes += comp.holes.size();
  const std::size_t expected_holes = c.shape.polygon.holes.size() - static_cast<std::size_t>(merges);
  if (holes != expected_holes) {
    return "the components have " + std::to_string(holes) + " holes, but P's " +
           std::to_string(c.shape.polygon.holes.size()) + " holes less " + std::to_string(merges) +
           " joined by cuts leave " + std::to_string(expected_holes);
  }
  return "";
}

// ---------------------------------------------------------------- pocket minima

// The first visit of v at which a component keeps v reflex (angle above pi),
// or -1. A straight angle counts as resolved, as in resolves() and is_reflex():
// on pixel boundaries the natural cut continues an edge of a 270-degree corner.
// `visits` lists every grid point's visits (component, ring, index) in order.
struct Visit3 {
  std::size_t component;
  int ring;
  std::size_t index;
};
using Visits = std::unordered_map<IPoint, std::vector<Visit3>, PointHash>;

Visits visits_of(const std::vector<IPolygon>& grids) {
  Visits out;
  for (std::size_t ci = 0; ci < grids.size(); ++ci)
    for (int k = 0; k < static_cast<int>(1 + grids[ci].holes.size()); ++k) {
      const IRing& r = ring_of(grids[ci], k);
      for (std::size_t i = 0; i < r.size(); ++i) out[r[i]].push_back({ci, k, i});
    }
  return out;
}

int unresolved_at(const std::vector<IPolygon>& grids, const Visits& visits, const IPoint& v) {
  const auto it = visits.find(v);
  if (it == visits.end()) return -1;
  for (const Visit3& at : it->second) {
    const IRing& r = ring_of(grids[at.component], at.ring);
    const std::size_t n = r.size(), i = at.index;
    const IPoint& a = r[(i + n - 1) % n];
    const IPoint& b = r[(i + 1) % n];
    // Straight up to the grid's rounding is resolved, as in the cut stage's at_most_pi().
    const bool straight = exact::dot(v - a, b - v) > 0 && exact::parallel_up_to_snapping(v - a, b - v);
    if (orient(a, v, b) < 0 && !straight) return static_cast<int>(at.component);
  }
  return -1;
}

std::string check_minima(const Context& c, const FeatureSet& features, const Decomposition& d,
                         const DecomposeOptions& options, const std::vector<IPolygon>& grids) {
  std::string first;
  int unresolved = 0;
  const Visits visits = visits_of(grids);
  for (std::size_t i = 0; i < features.minima.size(); ++i) {
    const Feature& f = features.minima[i];
    if (!(f.concavity > options.tau)) continue;
    if (!c.has(f.vertex)) return "feature " + std::to_string(i) + " names vertex " + name(f.vertex) + ", which P does not have";
    const IPoint v = c.pos(f.vertex);
    if (orient(c.pos(c.prev(f.vertex)), v, c.pos(c.next(f.vertex))) >= 0) continue;
    const int comp = unresolved_at(grids, visits, v);
    if (comp < 0) continue;
    if (unresolved++ == 0) {
      first = "intolerable pocket minimum " + name(f.vertex) + " at " + at(c.point(f.vertex)) + " (concavity " +
              num(f.concavity) + " > tau " + num(options.tau) + ") stays reflex in component " +
              std::to_string(comp);
    }
  }
  if (unresolved > std::max(0, d.stats.unresolved)) {
    return first + "; " + std::to_string(unresolved) + " such minima, but stats.unresolved is " +
           std::to_string(d.stats.unresolved);
  }
  return "";
}

std::string check_cuts(const Context& c, const std::vector<Cut>& cuts) {
  for (std::size_t i = 0; i < cuts.size(); ++i) {
    if (std::string e = check_cut(c, cuts[i], i); !e.empty()) return e;
  }
  // Only cuts that share a point can fail check_cut_pair(): for each cut the
  // first later one that does, through an index of the cuts.
  std::vector<detail::BoundaryEdge> segments;
  for (std::size_t i = 0; i < cuts.size(); ++i)
    segments.push_back({static_cast<int>(i), 0, c.pos(cuts[i].from), c.pos(cuts[i].to)});
  const detail::EdgeIndex index(std::move(segments));
  for (std::size_t i = 0; i < cuts.size(); ++i) {
    std::size_t first = cuts.size();
    std::string problem;
    const detail::BoundaryEdge& s = index.edges()[i];
    index.any_near_segment(s.a, s.b, [&](int id) {
      const auto j = static_cast<std::size_t>(id);
      if (j <= i || j >= first) return false;
      if (std::string e = check_cut_pair(c, cuts, i, j); !e.empty()) first = j, problem = std::move(e);
      return false;
    });
    if (!problem.empty()) return problem;
  }
  return "";
}

}  // namespace

std::string check_cuts(const Shape& shape, const std::vector<Cut>& cuts) { return check_cuts(Context(shape), cuts); }

std::string check(const Shape& shape, const FeatureSet& features, const Decomposition& d,
                  const DecomposeOptions& options) {
  if (!d.refined.outer.empty()) {
    // Cuts to Steiner points index P with those points inserted: once that
    // polygon is verified to be exactly P, it is checked in P's place.
    Shape refined;
    FeatureSet refined_features;
    if (std::string e = refined_view(shape, features, d.refined, refined, refined_features); !e.empty()) return e;
    Decomposition plain = d;
    plain.refined = {};
    return check(refined, refined_features, plain, options);
  }
  const Context c(shape);
  if (std::string e = check_cuts(c, d.cuts); !e.empty()) return e;
  std::unordered_set<Edge, EdgeHash> cut_edges;
  for (const Cut& cut : d.cuts) {
    cut_edges.insert({c.pos(cut.from), c.pos(cut.to)});
    cut_edges.insert({c.pos(cut.to), c.pos(cut.from)});
  }
  std::vector<IPolygon> grids(d.components.size());
  for (std::size_t i = 0; i < d.components.size(); ++i) {
    if (std::string e = check_component(c, d.components[i], i, cut_edges, grids[i]); !e.empty()) return e;
  }
  if (std::string e = check_edges(c, d, grids); !e.empty()) {
    const std::string where = locate_tiling_fault(c, d.components, grids);
    return where.empty() ? e : where;
  }
  if (std::string e = check_counts(c, d); !e.empty()) return e;
  if (options.rule == CutRule::PartCuts) return check_part_cuts(shape, features, d.cuts, options.parts);
  return check_minima(c, features, d, options, grids);
}

}  // namespace alphadecomp
