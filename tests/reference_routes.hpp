// The routes that Section 5's fallbacks and selection took before they were
// made to scale, kept as the reference the fast routes must match exactly
// (tests/scale_routes_test.cpp): the Steiner cut and the two-diagonal
// fallback scanning every edge and every vertex of P, and the DP recomputing
// each state from its members.
#pragma once
#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <memory>
#include <numeric>
#include <optional>
#include <tuple>
#include <vector>

#include "alphadecomp/cuts.hpp"
#include "cuts/internal.hpp"
#include "geometry/exact.hpp"
#include "decompose/steiner.hpp"
#include "select/model.hpp"

namespace alphadecomp::reference {

using namespace alphadecomp::detail;

namespace steiner {
namespace {
namespace sx = exact;

struct EdgeAt {
  int boundary;
  int index;
  IPoint a, b;
};

std::vector<EdgeAt> edges_of(const IPolygon& p) {
  std::vector<EdgeAt> out;
  for (std::size_t k = 0; k < 1 + p.holes.size(); ++k) {
    const IRing& r = k == 0 ? p.outer : p.holes[k - 1];
    for (std::size_t i = 0; i < r.size(); ++i)
      out.push_back({static_cast<int>(k), static_cast<int>(i), r[i], r[(i + 1) % r.size()]});
  }
  return out;
}

struct Near {
  double distance;
  double t_lo, t_hi, t_best;  // parameters along the edge: the part inside the cone, its point nearest v
  std::size_t edge;
};

// The part of edge e inside the closed cone at v from w0 counter-clockwise to
// w1 (narrower than pi, so it is the intersection of two half-planes), and its
// point nearest v. In doubles: the grid point chosen from it is checked exactly.
std::optional<Near> nearest_in_cone(const IPoint& v, IVec w0, IVec w1, const EdgeAt& e, std::size_t id) {
  const double ax = static_cast<double>(e.a.x - v.x), ay = static_cast<double>(e.a.y - v.y);
  const double dx = static_cast<double>(e.b.x - e.a.x), dy = static_cast<double>(e.b.y - e.a.y);
  double lo = 0, hi = 1;
  // Keep f(t) = f0 + f1 t >= 0 for both half-planes.
  auto clip = [&](double f0, double f1) {
    if (f1 == 0) return f0 >= 0;
    const double t = -f0 / f1;
    if (f1 > 0) lo = std::max(lo, t);
    else hi = std::min(hi, t);
    return lo <= hi;
  };
  const double w0x = static_cast<double>(w0.x), w0y = static_cast<double>(w0.y);
  const double w1x = static_cast<double>(w1.x), w1y = static_cast<double>(w1.y);
  if (!clip(w0x * ay - w0y * ax, w0x * dy - w0y * dx)) return std::nullopt;   // cross(w0, p - v) >= 0
  if (!clip(ax * w1y - ay * w1x, dx * w1y - dy * w1x)) return std::nullopt;   // cross(p - v, w1) >= 0
  const double len2 = dx * dx + dy * dy;
  const double t = len2 > 0 ? std::clamp(-(ax * dx + ay * dy) / len2, lo, hi) : lo;
  const double px = ax + t * dx, py = ay + t * dy;
  return Near{std::hypot(px, py), lo, hi, t, id};
}

// No obstacle meets the closed segment vq except at a shared end, and there
// not collinearly.
bool clear_of(const IPoint& v, const IPoint& q, const std::vector<Segment>& obstacles) {
  for (const auto& [a, b] : obstacles) {
    const bool shared = a == v || b == v || a == q || b == q;
    if (!shared) {
      if (sx::segments_meet(v, q, a, b)) return false;
      continue;
    }
    if ((a == v && b == q) || (a == q && b == v)) return false;
    const IPoint s = (a == v || b == v) ? v : q;
    const IPoint u = s == v ? q : v;
    const IPoint w = s == a ? b : a;
    if (sx::same_ray(s, u, w)) return false;
    // Sharing one end, they can still meet at the other end's segment.
    if (sx::on_segment(s, w, u) || sx::on_segment(s, u, w)) return false;
  }
  return true;
}

class Finder {
 public:
  Finder(const Shape& shape, const FeatureSet& features, VertexRef v, const Corner& wedge,
         const std::vector<Segment>& obstacles)
      : shape_(shape), index_(features), v_(v), corner_(wedge), grid_(to_grid(shape.grid, shape.polygon)),
        edges_(edges_of(grid_)), obstacles_(obstacles), centroid_(detail::grid_centroid(shape)) {
    // clear() runs for many candidate points of one apex; an edge farther
    // from the apex than the candidate cannot meet the cut, so the edges are
    // visited nearest first and the scan stops early.
    // Only edges that can reach the window of accept() matter: an edge with
    // both ends beyond one of its sides cannot meet a cut inside it. The sides
    // are those of at_most_pi(), which lets a cut lean out by the snapping
    // tolerance of parallel_up_to_snapping(); the margins below cover it for
    // the longest possible cut.
    reach_.reserve(edges_.size());
    double longest = 0;
    for (const EdgeAt& e : edges_) {
      reach_.push_back(apex_distance(e));
      longest = std::max({longest, length_of(e.a - corner_.apex), length_of(e.b - corner_.apex)});
    }
    const IVec w0{-corner_.in.x, -corner_.in.y};
    const IVec w1{-corner_.out.x, -corner_.out.y};
    const double m0 = (std::sqrt(2.0) * (length_of(w0) + longest) + 2) * (1 + 1e-9) + 1;
    const double m1 = (std::sqrt(2.0) * (length_of(w1) + longest) + 2) * (1 + 1e-9) + 1;
    for (std::size_t i = 0; i < edges_.size(); ++i) {
      const IVec a = edges_[i].a - corner_.apex, b = edges_[i].b - corner_.apex;
      const bool beyond0 = static_cast<double>(cross(w0, a)) < -m0 && static_cast<double>(cross(w0, b)) < -m0;
      const bool beyond1 = static_cast<double>(cross(a, w1)) < -m1 && static_cast<double>(cross(b, w1)) < -m1;
      if (!beyond0 && !beyond1) order_.push_back(i);
    }
    std::sort(order_.begin(), order_.end(), [&](std::size_t x, std::size_t y) { return reach_[x] < reach_[y]; });
  }

  std::optional<SteinerCut> find() {
    if (!corner_.reflex()) return std::nullopt;
    // The cone where one ray resolves v (the wedge, when cuts at v narrow it):
  // from -in counter-clockwise to -out.
    const IVec w0{-corner_.in.x, -corner_.in.y};
    const IVec w1{-corner_.out.x, -corner_.out.y};
    std::vector<Near> near;
    for (std::size_t i = 0; i < edges_.size(); ++i) {
      const EdgeAt& e = edges_[i];
      if (e.a == corner_.apex || e.b == corner_.apex) continue;
      if (auto n = nearest_in_cone(corner_.apex, w0, w1, e, i)) near.push_back(*n);
    }
    auto point_of = [&](const Near& n) {
      const EdgeAt& e = edges_[n.edge];
      return Point{static_cast<double>(e.a.x) + n.t_best * static_cast<double>(e.b.x - e.a.x),
                   static_cast<double>(e.a.y) + n.t_best * static_cast<double>(e.b.y - e.a.y)};
    };
    detail::sort_descending_with_ties(
        near.begin(), near.end(), [](const Near& n) { return -n.distance; },
        [&](const Near& x, const Near& y) {
          return std::pair(distance(point_of(x), centroid_), x.edge) < std::pair(distance(point_of(y), centroid_), y.edge);
        });
    constexpr std::size_t kEdges = 64;
    for (std::size_t i = 0; i < std::min(near.size(), kEdges); ++i)
      if (auto c = on_edge(near[i])) return c;
    // The nearest point can be a vertex that the cone only grazes; rays
    // through the cone's interior hit edges away from its sides.
    std::sort(near.begin(), near.end(), [](const Near& x, const Near& y) { return x.edge < y.edge; });
    for (const double t : {0.5, 0.25, 0.75, 0.125, 0.875, 0.375, 0.625}) {
      if (auto hit = ray_hit(w0, w1, t, near))
        if (auto c = on_edge(*hit)) return c;
    }
    return std::nullopt;
  }

 private:
  // The first edge that the ray from v in direction (1 - t) w0 + t w1 (unit
  // vectors) meets, with the hit as the best parameter.
  std::optional<Near> ray_hit(IVec w0, IVec w1, double t, const std::vector<Near>& near) const {
    const double l0 = std::hypot(static_cast<double>(w0.x), static_cast<double>(w0.y));
    const double l1 = std::hypot(static_cast<double>(w1.x), static_cast<double>(w1.y));
    const double rx = (1 - t) * static_cast<double>(w0.x) / l0 + t * static_cast<double>(w1.x) / l1;
    const double ry = (1 - t) * static_cast<double>(w0.y) / l0 + t * static_cast<double>(w1.y) / l1;
    std::optional<Near> best;
    double best_s = 0;
    for (const Near& n : near) {
      const EdgeAt& e = edges_[n.edge];
      const double ax = static_cast<double>(e.a.x - corner_.apex.x), ay = static_cast<double>(e.a.y - corner_.apex.y);
      const double dx = static_cast<double>(e.b.x - e.a.x), dy = static_cast<double>(e.b.y - e.a.y);
      // v + s r = a + u d
      const double den = rx * dy - ry * dx;
      if (den == 0) continue;
      const double s = (ax * dy - ay * dx) / den;
      const double u = (ax * ry - ay * rx) / den;
      if (s <= 0 || u < 0 || u > 1 || (best && s >= best_s)) continue;
      best_s = s;
      best = Near{s, n.t_lo, n.t_hi, std::clamp(u, n.t_lo, n.t_hi), n.edge};
    }
    return best;
  }

  // The grid points on the edge are a + j (b - a) / g, j = 0..g: try those in
  // the cone's part of the edge, nearest to the best parameter first.
  std::optional<SteinerCut> on_edge(const Near& n) const {
    const EdgeAt& e = edges_[n.edge];
    const i64 g = std::gcd(std::abs(e.b.x - e.a.x), std::abs(e.b.y - e.a.y));
    if (g == 0) return std::nullopt;
    const double gd = static_cast<double>(g);
    const i64 j_lo = std::max<i64>(0, static_cast<i64>(std::floor(n.t_lo * gd)));
    const i64 j_hi = std::min<i64>(g, static_cast<i64>(std::ceil(n.t_hi * gd)));
    const i64 j0 = std::clamp<i64>(std::llround(n.t_best * gd), j_lo, j_hi);
    constexpr i64 kTries = 12;
    struct Try {
      i64 distance2;
      double radius;
      i64 j;
      IPoint q;
    };
    std::vector<Try> tries;
    for (i64 j = std::max(j_lo, j0 - kTries); j <= std::min(j_hi, j0 + kTries); ++j) {
      const IPoint q{e.a.x + j * ((e.b.x - e.a.x) / g), e.a.y + j * ((e.b.y - e.a.y) / g)};
      const IVec d = q - corner_.apex;
      const Point qd{static_cast<double>(q.x), static_cast<double>(q.y)};
      tries.push_back({dot(d, d), distance(qd, centroid_), j, q});
    }
    std::sort(tries.begin(), tries.end(), [](const Try& x, const Try& y) {
      return std::tie(x.distance2, x.radius, x.j) < std::tie(y.distance2, y.radius, y.j);
    });
    for (const Try& t : tries)
      if (auto c = accept(e, t.q, t.j, g)) return c;
    return std::nullopt;
  }

  std::optional<SteinerCut> accept(const EdgeAt& e, const IPoint& q, i64 j, i64 g) const {
    const IPoint& v = corner_.apex;
    const IVec d = q - v;
    if (!corner_.inside(d) || !at_most_pi(corner_.out, d) || !at_most_pi(d, corner_.in)) return std::nullopt;
    if (!(to_grid(shape_.grid, from_grid(shape_.grid, q)) == q)) return std::nullopt;
    SteinerCut c;
    c.from = v_;
    c.boundary = e.boundary;
    c.edge = e.index;
    c.q = q;
    if (j == 0 || j == g) {
      const int n = static_cast<int>(shape_.polygon.boundary(static_cast<std::size_t>(e.boundary)).size());
      const VertexRef u{e.boundary, j == 0 ? e.index : (e.index + 1) % n};
      if (!corner(shape_, u).inside(v - q)) return std::nullopt;
      c.vertex = u;
    } else if (sx::orient(e.a, e.b, v) <= 0) {
      return std::nullopt;  // v must see the edge from P's side
    }
    if (!clear(e, q, c.vertex.has_value())) return std::nullopt;
    const double length = distance(from_grid(shape_.grid, v), from_grid(shape_.grid, q)) / shape_.diameter;
    c.score = (index_.concavity(v_) + (c.vertex ? index_.concavity(*c.vertex) : 0.0)) / length;
    return c;
  }

  // No boundary edge but those at v and q, and no obstacle but at a shared
  // end (and then not collinear with it), meets the closed segment vq.
  bool clear(const EdgeAt& target, const IPoint& q, bool q_is_vertex) const {
    const IPoint& v = corner_.apex;
    const double dx = static_cast<double>(q.x - v.x), dy = static_cast<double>(q.y - v.y);
    const double length = std::hypot(dx, dy);
    // Far above the rounding of a distance between grid points (< 2^29 units).
    const double limit = length * (1 + 1e-9) + 1;
    for (const std::size_t i : order_) {
      if (reach_[i] > limit) break;
      const EdgeAt& e = edges_[i];
      if (e.a == v || e.b == v) continue;
      if (q_is_vertex ? (e.a == q || e.b == q) : (e.boundary == target.boundary && e.index == target.index)) continue;
      if (sx::segments_meet(v, q, e.a, e.b)) return false;
    }
    return clear_of(v, q, obstacles_);
  }

  static double length_of(IVec d) { return std::hypot(static_cast<double>(d.x), static_cast<double>(d.y)); }

  double apex_distance(const EdgeAt& e) const {
    const double ax = static_cast<double>(e.a.x - corner_.apex.x), ay = static_cast<double>(e.a.y - corner_.apex.y);
    const double dx = static_cast<double>(e.b.x - e.a.x), dy = static_cast<double>(e.b.y - e.a.y);
    const double len2 = dx * dx + dy * dy;
    const double t = len2 > 0 ? std::clamp(-(ax * dx + ay * dy) / len2, 0.0, 1.0) : 0.0;
    return std::hypot(ax + t * dx, ay + t * dy);
  }

  const Shape& shape_;
  FeatureIndex index_;
  VertexRef v_;
  Corner corner_;
  IPolygon grid_;
  std::vector<EdgeAt> edges_;
  std::vector<double> reach_;       // per edge: its distance from the apex
  std::vector<std::size_t> order_;  // the edges that can block a cut, by reach_, nearest first
  const std::vector<Segment>& obstacles_;
  Point centroid_;  // P's area centroid in grid coordinates, for ties
};

}  // namespace

inline std::optional<SteinerCut> steiner_cut(const Shape& shape, const FeatureSet& features, VertexRef v,
                                      const std::vector<Segment>& obstacles, const std::vector<Cut>& at_v) {
  const std::optional<Corner> wedge = reflex_wedge(shape, v, at_v);
  if (!wedge) return std::nullopt;
  return Finder(shape, features, v, *wedge, obstacles).find();
}

inline std::vector<Cut> vertex_cut_set(const Shape& shape, const FeatureSet& features, VertexRef v,
                                const std::vector<Segment>& obstacles, const ProperDiagonals& proper) {
  if (!corner(shape, v).reflex()) return {};
  std::vector<VertexPair> pairs;
  for (std::size_t k = 0; k < shape.polygon.boundary_count(); ++k)
    for (std::size_t i = 0; i < shape.polygon.boundary(k).size(); ++i) {
      const VertexRef u{static_cast<int>(k), static_cast<int>(i)};
      if (!(u == v)) pairs.emplace_back(std::min(u, v), std::max(u, v));
    }
  const IPoint apex = grid_vertex(shape, v);
  const FeatureIndex index(features);
  auto other = [&](const VertexPair& pair) { return pair.first == v ? pair.second : pair.first; };
  auto usable = [&](const VertexPair& pair) {
    return proper(pair.first, pair.second) && clear_of(apex, grid_vertex(shape, other(pair)), obstacles);
  };
  // Fewer cuts win, so when one diagonal alone can resolve v the answer is
  // the best such diagonal: the pairs whose direction resolves v are tried
  // best score first, and the costly properness test stops at the first that
  // passes. Ties keep the first in pair order, as minimum_cut_sets() orders
  // single-cut sets by diagonal.
  const Corner c = corner(shape, v);
  std::vector<std::pair<Cut, VertexPair>> alone;
  for (const VertexPair& pair : pairs) {
    const VertexRef u = other(pair);
    if (splits_into_non_reflex(c, {grid_vertex(shape, u) - apex})) alone.emplace_back(scored_cut(shape, index, v, u), pair);
  }
  std::stable_sort(alone.begin(), alone.end(), [](const auto& x, const auto& y) { return x.first.score > y.first.score; });
  for (const auto& [cut, pair] : alone)
    if (usable(pair)) return {cut};
  std::vector<Cut> cuts;
  for (const VertexPair& pair : pairs)
    if (usable(pair)) cuts.push_back(scored_cut(shape, index, v, other(pair)));
  const std::vector<CutSet> sets = minimum_cut_sets(shape, v, cuts);
  const CutSet* best = nullptr;
  double best_score = 0;
  for (const CutSet& s : sets) {
    double score = 0;
    for (int d : s.diagonals) score += cuts[static_cast<std::size_t>(d)].score;
    // Sets come in canonical order, so ties keep the first.
    if (!best || s.diagonals.size() < best->diagonals.size() ||
        (s.diagonals.size() == best->diagonals.size() && score > best_score))
      best = &s, best_score = score;
  }
  std::vector<Cut> out;
  if (best)
    for (int d : best->diagonals) out.push_back(cuts[static_cast<std::size_t>(d)]);
  return out;
}

}  // namespace steiner

namespace dp {
namespace {
using Word = std::uint64_t;
constexpr int kWordBits = 64;

std::size_t words_for(std::size_t bits) { return (bits + kWordBits - 1) / kWordBits; }
bool test(const std::vector<Word>& b, int i) {
  return (b[static_cast<std::size_t>(i) / kWordBits] >> (static_cast<unsigned>(i) % kWordBits)) & 1U;
}
void set(std::vector<Word>& b, int i) {
  b[static_cast<std::size_t>(i) / kWordBits] |= Word{1} << (static_cast<unsigned>(i) % kWordBits);
}
bool intersects(const std::vector<Word>& a, const std::vector<Word>& b) {
  for (std::size_t w = 0; w < a.size(); ++w)
    if (a[w] & b[w]) return true;
  return false;
}
// Calls f(i) for every set bit i, ascending.
template <class F>
void for_each_bit(const std::vector<Word>& b, F f) {
  for (std::size_t w = 0; w < b.size(); ++w) {
    for (Word x = b[w]; x != 0; x &= x - 1) f(static_cast<int>(w * kWordBits + static_cast<std::size_t>(std::countr_zero(x))));
  }
}

struct State {
  std::vector<Word> sets;  // the chosen cut sets
  Value value;
  int size = 0;  // |union of the sets' diagonals|
};
using StatePtr = std::shared_ptr<const State>;

class Knapsack {
 public:
  explicit Knapsack(const SelectionModel& model)
      : model_(model), problem_(*model.problem), set_words_(words_for(problem_.sets.size())),
        diagonal_words_(words_for(problem_.diagonals.size())), owner_words_(words_for(problem_.intolerable.size())),
        conflicts_(problem_.sets.size(), std::vector<Word>(set_words_, 0)), endpoint_owner_(problem_.diagonals.size()) {
    for (std::size_t i = 0; i < problem_.sets.size(); ++i)
      for (int j : model_.conflicts[i]) set(conflicts_[i], j);
    for (std::size_t d = 0; d < problem_.diagonals.size(); ++d) {
      const Cut& c = problem_.diagonals[d];
      const VertexRef ends[2] = {c.from, c.to};
      for (int e = 0; e < 2; ++e) {
        const auto it = std::lower_bound(problem_.intolerable.begin(), problem_.intolerable.end(), ends[e]);
        endpoint_owner_[d][e] = (it != problem_.intolerable.end() && *it == ends[e])
                                    ? static_cast<int>(it - problem_.intolerable.begin())
                                    : -1;
      }
    }
  }

  StatePtr empty() const {
    auto s = std::make_shared<State>();
    s->sets.assign(set_words_, 0);
    return s;
  }

  // (S \ complement(C_m)) + C_m, plus the cut sets of other vertices that the
  // new diagonals already form (so a cut shared by two minima resolves both).
  StatePtr add(const StatePtr& s, int m) {
    if (test(s->sets, m)) return s;
    auto out = std::make_shared<State>();
    out->sets = s->sets;
    const std::vector<Word>& complement = conflicts_[static_cast<std::size_t>(m)];
    for (std::size_t w = 0; w < set_words_; ++w) out->sets[w] &= ~complement[w];
    set(out->sets, m);
    std::vector<Word> diagonals(diagonal_words_, 0), owners(owner_words_, 0);
    for_each_bit(out->sets, [&](int i) { take(i, diagonals, owners); });
    for (int d : problem_.sets[static_cast<std::size_t>(m)].diagonals) {
      for (int owner : endpoint_owner_[static_cast<std::size_t>(d)]) {
        if (owner < 0 || test(owners, owner)) continue;
        for (int j : model_.sets_of[static_cast<std::size_t>(owner)]) {
          if (!formed(j, diagonals) || intersects(out->sets, conflicts_[static_cast<std::size_t>(j)])) continue;
          set(out->sets, j);
          take(j, diagonals, owners);
          break;
        }
      }
    }
    // Summed in ascending diagonal order, so equal unions give equal scores.
    for_each_bit(diagonals, [&](int d) {
      out->value.score += problem_.diagonals[static_cast<std::size_t>(d)].score;
      ++out->size;
    });
    for (Word w : owners) out->value.resolved += std::popcount(w);
    return out;
  }

  std::vector<int> members(const State& s) const {
    std::vector<int> out;
    for_each_bit(s.sets, [&](int i) { out.push_back(i); });
    return out;
  }

 private:
  void take(int i, std::vector<Word>& diagonals, std::vector<Word>& owners) const {
    for (int d : problem_.sets[static_cast<std::size_t>(i)].diagonals) set(diagonals, d);
    set(owners, model_.owner[static_cast<std::size_t>(i)]);
  }
  bool formed(int j, const std::vector<Word>& diagonals) const {
    const auto& d = problem_.sets[static_cast<std::size_t>(j)].diagonals;
    return std::all_of(d.begin(), d.end(), [&](int x) { return test(diagonals, x); });
  }

  const SelectionModel& model_;
  const CutProblem& problem_;
  std::size_t set_words_, diagonal_words_, owner_words_;
  std::vector<std::vector<Word>> conflicts_;       // per cut set: its complement
  std::vector<std::array<int, 2>> endpoint_owner_;  // per diagonal end: intolerable index or -1
};

constexpr int kMaxSweeps = 16;

}  // namespace

inline Selection select_dynamic_program(const SelectionModel& model, int capacity) {
  const CutProblem& problem = *model.problem;
  const int top = capacity >= 0 ? capacity : model.max_useful_capacity();
  const auto columns = static_cast<std::size_t>(top) + 1;
  Knapsack knapsack(model);
  std::vector<StatePtr> prev(columns, knapsack.empty());
  std::vector<StatePtr> cur(columns), added(columns);
  std::vector<Value> settled(columns);
  for (int sweep = 0; sweep < kMaxSweeps; ++sweep) {
    for (std::size_t m = 0; m < problem.sets.size(); ++m) {
      const int k_max = static_cast<int>(problem.sets[m].diagonals.size());
      for (std::size_t j = 0; j < columns; ++j)
        added[j] = (j > 0 && prev[j] == prev[j - 1]) ? added[j - 1] : knapsack.add(prev[j], static_cast<int>(m));
      for (int n = 0; n <= top; ++n) {
        StatePtr best = prev[static_cast<std::size_t>(n)];
        for (int k = 0; k <= std::min(k_max, n); ++k) {
          // f = 0 when the cut set does not fit in n after the complement is removed.
          const StatePtr& candidate = added[static_cast<std::size_t>(n - k)];
          if (candidate->size <= n && better(candidate->value, best->value)) best = candidate;
        }
        // Fewer cuts than n is a valid choice for n too.
        if (n > 0 && better(cur[static_cast<std::size_t>(n - 1)]->value, best->value))
          best = cur[static_cast<std::size_t>(n - 1)];
        cur[static_cast<std::size_t>(n)] = std::move(best);
      }
      std::swap(prev, cur);
    }
    bool improved = false;
    for (std::size_t n = 0; n < columns; ++n) {
      if (better(prev[n]->value, settled[n])) improved = true;
      settled[n] = prev[n]->value;
    }
    if (!improved) break;
  }
  std::size_t chosen = columns - 1;
  if (capacity < 0) {
    while (chosen > 0 && prev[chosen - 1]->value.resolved == prev[columns - 1]->value.resolved) --chosen;
  }
  return evaluate(problem, knapsack.members(*prev[chosen]), static_cast<int>(chosen));
}

}  // namespace dp
}  // namespace alphadecomp::reference
