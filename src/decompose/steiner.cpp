// Steiner cuts: for a pocket minimum whose reflex cone holds no vertex of P
// that a proper diagonal reaches, cut to the nearest boundary point in that
// cone, as ACD does. The nearest point of the boundary inside the cone is
// always visible from v (anything in the way would be nearer and in the cone),
// so only the move to the grid needs an exact re-check.
#include "decompose/steiner.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <numeric>
#include <queue>
#include <string>
#include <tuple>

#include "alphadecomp/cuts.hpp"
#include "cuts/horizon.hpp"
#include "cuts/internal.hpp"
#include "geometry/exact.hpp"

namespace alphadecomp::detail {
namespace {

namespace sx = exact;

struct Near {
  double distance;
  double t_lo, t_hi, t_best;  // parameters along the edge: the part inside the cone, its point nearest v
  std::size_t edge;
};

// The part of edge e inside the closed cone at v from w0 counter-clockwise to
// w1 (narrower than pi, so it is the intersection of two half-planes), and its
// point nearest v. In doubles: the grid point chosen from it is checked exactly.
std::optional<Near> nearest_in_cone(const IPoint& v, IVec w0, IVec w1, const BoundaryEdge& e, std::size_t id) {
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

// The obstacle meets the closed segment vq other than at a shared end, or
// there collinearly.
bool blocks(const IPoint& v, const IPoint& q, const Segment& obstacle) {
  const auto& [a, b] = obstacle;
  const bool shared = a == v || b == v || a == q || b == q;
  if (!shared) return sx::segments_meet(v, q, a, b);
  if ((a == v && b == q) || (a == q && b == v)) return true;
  const IPoint s = (a == v || b == v) ? v : q;
  const IPoint u = s == v ? q : v;
  const IPoint w = s == a ? b : a;
  if (sx::same_ray(s, u, w)) return true;
  // Sharing one end, they can still meet at the other end's segment.
  return sx::on_segment(s, w, u) || sx::on_segment(s, u, w);
}

// No obstacle blocks the closed segment vq.
bool clear_of(const IPoint& v, const IPoint& q, const std::vector<Segment>& obstacles) {
  return std::none_of(obstacles.begin(), obstacles.end(), [&](const Segment& o) { return blocks(v, q, o); });
}

class Finder {
 public:
  Finder(const SteinerContext& context, VertexRef v, const Corner& wedge, const std::vector<Segment>& obstacles)
      : context_(context), shape_(context.shape), edges_(context.edges.edges()), v_(v), corner_(wedge),
        obstacles_(obstacles), centroid_(grid_centroid(context.shape)) {}

  std::optional<SteinerCut> find() {
    if (!corner_.reflex()) return std::nullopt;
    // The cone where one ray resolves v (the wedge, when cuts at v narrow it):
    // from -in counter-clockwise to -out.
    const IVec w0{-corner_.in.x, -corner_.in.y};
    const IVec w1{-corner_.out.x, -corner_.out.y};
    // The edges that meet the cone, nearest first, as many as on_edge()
    // tries: a heap of those seen, released once no edge still to come can be
    // nearer. Equally near points (a mirror numbers the edges the other way
    // round) go by their distance from P's centroid, so a run of ties is
    // released only once no edge still to come can join it.
    auto point_of = [&](const Near& n) {
      const BoundaryEdge& e = edges_[n.edge];
      return Point{static_cast<double>(e.a.x) + n.t_best * static_cast<double>(e.b.x - e.a.x),
                   static_cast<double>(e.a.y) + n.t_best * static_cast<double>(e.b.y - e.a.y)};
    };
    auto tie_less = [&](const Near& x, const Near& y) {
      return std::pair(distance(point_of(x), centroid_), x.edge) < std::pair(distance(point_of(y), centroid_), y.edge);
    };
    constexpr std::size_t kEdges = 64;
    auto later = [](const Near& x, const Near& y) {
      return x.distance != y.distance ? x.distance > y.distance : x.edge > y.edge;
    };
    std::priority_queue<Near, std::vector<Near>, decltype(later)> seen(later);
    std::size_t tried = 0;
    std::optional<SteinerCut> found;
    context_.edges.by_distance(
        corner_.apex, [&](const EdgeIndex::Box& b) { return may_meet_cone(b, w0, w1); },
        [&](int id) {
          const BoundaryEdge& e = edges_[static_cast<std::size_t>(id)];
          if (e.a == corner_.apex || e.b == corner_.apex) return;
          if (auto n = nearest_in_cone(corner_.apex, w0, w1, e, static_cast<std::size_t>(id))) seen.push(*n);
        },
        [&](double bound) {
          // Distances are computed from points rounded to about 2^-22 units.
          const double below = bound * (1 - 1e-12) - 1e-5;
          while (!seen.empty() && tried < kEdges) {
            std::vector<Near> run{seen.top()};
            seen.pop();
            while (!seen.empty() && detail::equal_up_to_rounding(run.back().distance, seen.top().distance)) {
              run.push_back(seen.top());
              seen.pop();
            }
            const double last = run.back().distance;
            if (!(last + 1e-9 * (1 + std::abs(last)) < below)) {
              for (const Near& n : run) seen.push(n);
              break;
            }
            std::sort(run.begin(), run.end(), tie_less);
            for (const Near& n : run) {
              if (tried == kEdges) break;
              ++tried;
              if ((found = on_edge(n))) return false;
            }
          }
          return tried < kEdges;
        });
    if (found) return found;
    // The nearest point can be a vertex that the cone only grazes; rays
    // through the cone's interior hit edges away from its sides.
    for (const double t : {0.5, 0.25, 0.75, 0.125, 0.875, 0.375, 0.625}) {
      if (auto hit = ray_hit(w0, w1, t))
        if (auto c = on_edge(*hit)) return c;
    }
    return std::nullopt;
  }

 private:
  // Whether an edge inside the box can meet the closed cone from w0 to w1 as
  // nearest_in_cone() computes it in doubles: false only when the whole box
  // lies beyond one side by far more than that rounding.
  [[nodiscard]] bool may_meet_cone(const EdgeIndex::Box& b, IVec w0, IVec w1) const {
    const IPoint corners[4] = {{b.x0, b.y0}, {b.x1, b.y0}, {b.x0, b.y1}, {b.x1, b.y1}};
    double reach = 0;
    for (const IPoint& c : corners)
      reach = std::max(reach, static_cast<double>(std::abs(c.x - corner_.apex.x) + std::abs(c.y - corner_.apex.y)));
    auto beyond = [&](auto side, IVec w) {
      const double margin = 1e-9 * static_cast<double>(std::abs(w.x) + std::abs(w.y)) * reach + 1;
      return std::all_of(std::begin(corners), std::end(corners),
                         [&](const IPoint& c) { return static_cast<double>(side(c - corner_.apex)) < -margin; });
    };
    return !beyond([&](IVec d) { return cross(w0, d); }, w0) && !beyond([&](IVec d) { return cross(d, w1); }, w1);
  }

  // The first edge that meets the cone and that the ray from v in direction
  // (1 - t) w0 + t w1 (unit vectors) meets, with the hit as the best
  // parameter; of edges hit at the same parameter, the first. The edges come
  // nearest first: the direction is at most a unit vector, so an edge at
  // distance d is hit at a parameter of at least d.
  std::optional<Near> ray_hit(IVec w0, IVec w1, double t) const {
    const double l0 = std::hypot(static_cast<double>(w0.x), static_cast<double>(w0.y));
    const double l1 = std::hypot(static_cast<double>(w1.x), static_cast<double>(w1.y));
    const double rx = (1 - t) * static_cast<double>(w0.x) / l0 + t * static_cast<double>(w1.x) / l1;
    const double ry = (1 - t) * static_cast<double>(w0.y) / l0 + t * static_cast<double>(w1.y) / l1;
    // The ray meets a box widened by a grid unit (far more than the rounding
    // of the hits computed below).
    auto on_ray = [&](const EdgeIndex::Box& b) {
      double lo = 0, hi = INFINITY;
      auto slab = [&](double o, double r, double b0, double b1) {
        if (r == 0) return b0 - 1 <= o && o <= b1 + 1;
        double t0 = (b0 - 1 - o) / r, t1 = (b1 + 1 - o) / r;
        if (t0 > t1) std::swap(t0, t1);
        lo = std::max(lo, t0), hi = std::min(hi, t1);
        return lo <= hi;
      };
      return slab(static_cast<double>(corner_.apex.x), rx, static_cast<double>(b.x0), static_cast<double>(b.x1)) &&
             slab(static_cast<double>(corner_.apex.y), ry, static_cast<double>(b.y0), static_cast<double>(b.y1));
    };
    std::optional<Near> best;
    context_.edges.by_distance(
        corner_.apex, [&](const EdgeIndex::Box& b) { return on_ray(b) && may_meet_cone(b, w0, w1); },
        [&](int id) {
          const BoundaryEdge& e = edges_[static_cast<std::size_t>(id)];
          if (e.a == corner_.apex || e.b == corner_.apex) return;
          const auto n = nearest_in_cone(corner_.apex, w0, w1, e, static_cast<std::size_t>(id));
          if (!n) return;
          const double ax = static_cast<double>(e.a.x - corner_.apex.x), ay = static_cast<double>(e.a.y - corner_.apex.y);
          const double dx = static_cast<double>(e.b.x - e.a.x), dy = static_cast<double>(e.b.y - e.a.y);
          // v + s r = a + u d
          const double den = rx * dy - ry * dx;
          if (den == 0) return;
          const double s = (ax * dy - ay * dx) / den;
          const double u = (ax * ry - ay * rx) / den;
          if (s <= 0 || u < 0 || u > 1) return;
          if (best && (s > best->distance || (s == best->distance && n->edge > best->edge))) return;
          best = Near{s, n->t_lo, n->t_hi, std::clamp(u, n->t_lo, n->t_hi), n->edge};
        },
        [&](double bound) { return !best || bound <= best->distance * (1 + 1e-9) + 1e-6; });
    return best;
  }

  // The grid points on the edge are a + j (b - a) / g, j = 0..g: try those in
  // the cone's part of the edge, nearest to the best parameter first.
  std::optional<SteinerCut> on_edge(const Near& n) const {
    const BoundaryEdge& e = edges_[n.edge];
    const i64 g = std::gcd(std::abs(e.b.x - e.a.x), std::abs(e.b.y - e.a.y));
    if (g == 0) return std::nullopt;
    const double gd = static_cast<double>(g);
    const i64 j_lo = std::max<i64>(0, static_cast<i64>(std::floor(n.t_lo * gd)));
    const i64 j_hi = std::min<i64>(g, static_cast<i64>(std::ceil(n.t_hi * gd)));
    const i64 j0 = std::clamp<i64>(std::llround(n.t_best * gd), j_lo, j_hi);
    constexpr i64 kTries = 12;
    // Nearest v first, exactly; equally near ones (the two sides of the foot)
    // by their distance from P's centroid, not by the edge's direction.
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

  std::optional<SteinerCut> accept(const BoundaryEdge& e, const IPoint& q, i64 j, i64 g) const {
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
    c.score = (context_.features.concavity(v_) + (c.vertex ? context_.features.concavity(*c.vertex) : 0.0)) / length;
    return c;
  }

  // No boundary edge but those at v and q, and no obstacle but at a shared
  // end (and then not collinear with it), meets the closed segment vq.
  bool clear(const BoundaryEdge& target, const IPoint& q, bool q_is_vertex) const {
    const IPoint& v = corner_.apex;
    if (!clear_of_obstacles(v, q)) return false;
    const bool blocked = context_.edges.any_near_segment(v, q, [&](int id) {
      const BoundaryEdge& e = edges_[static_cast<std::size_t>(id)];
      if (e.a == v || e.b == v) return false;
      if (q_is_vertex ? (e.a == q || e.b == q) : (e.boundary == target.boundary && e.index == target.index)) return false;
      return sx::segments_meet(v, q, e.a, e.b);
    });
    return !blocked;
  }

  // clear_of() starting with the obstacle that blocked last: the candidates
  // of one minimum are mostly blocked by the same cut.
  bool clear_of_obstacles(const IPoint& v, const IPoint& q) const {
    if (hint_ < obstacles_.size() && blocks(v, q, obstacles_[hint_])) return false;
    for (std::size_t i = 0; i < obstacles_.size(); ++i) {
      if (blocks(v, q, obstacles_[i])) {
        hint_ = i;
        return false;
      }
    }
    return true;
  }

  const SteinerContext& context_;
  const Shape& shape_;
  const std::vector<BoundaryEdge>& edges_;
  VertexRef v_;
  Corner corner_;
  const std::vector<Segment>& obstacles_;
  Point centroid_;  // P's area centroid in grid coordinates, for ties
  mutable std::size_t hint_ = 0;
};

}  // namespace

SteinerContext::SteinerContext(const Shape& s, const FeatureSet& f)
    : shape(s), features(f), edges(s), proper(s, edges) {}

std::optional<SteinerCut> steiner_cut(const Shape& shape, const FeatureSet& features, VertexRef v,
                                      const std::vector<Segment>& obstacles, const std::vector<Cut>& at_v) {
  const SteinerContext context(shape, features);
  return steiner_cut(context, v, obstacles, at_v);
}

std::optional<SteinerCut> steiner_cut(const SteinerContext& context, VertexRef v, const std::vector<Segment>& obstacles,
                                      const std::vector<Cut>& at_v) {
  const std::optional<Corner> wedge = reflex_wedge(context.shape, v, at_v);
  if (!wedge) return std::nullopt;
  return Finder(context, v, *wedge, obstacles).find();
}

std::vector<Cut> vertex_cut_set(const Shape& shape, const FeatureSet& features, VertexRef v,
                                const std::vector<Segment>& obstacles) {
  const SteinerContext context(shape, features);
  return vertex_cut_set(context, v, obstacles);
}

namespace {

// The two-diagonal fallback from the vertices v sees, as the paper's cut
// sets would choose: the best single diagonal that resolves v, else the best
// pair. Exact but linear in what v sees; vertex_cut_set() below finds the
// same answer from the best candidates down and falls back on this.
std::vector<Cut> vertex_cut_set_from_visible(const SteinerContext& context, VertexRef v,
                                             const std::vector<Segment>& obstacles) {
  const Shape& shape = context.shape;
  std::vector<VertexPair> pairs;
  for (const VertexRef u : visible_vertices(shape, context.proper, v)) pairs.emplace_back(std::min(u, v), std::max(u, v));
  const IPoint apex = grid_vertex(shape, v);
  const FeatureIndex& index = context.features;
  auto other = [&](const VertexPair& pair) { return pair.first == v ? pair.second : pair.first; };
  auto usable = [&](const VertexPair& pair) { return clear_of(apex, grid_vertex(shape, other(pair)), obstacles); };
  // Ties keep the first in pair order, as minimum_cut_sets() orders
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

// The cuts from v that may be usable, to the vertices u that want(u,
// direction) accepts, best Eq. 3 score first, ties by u. The minima are
// ranked up front; the other vertices score concavity(v) / length and come
// from the edge index nearest first (boxes that keep() rejects hold no vertex
// that want() accepts), each released once no vertex still to come can score
// higher. A horizon of the obstacles and of the edges seen so far leaves out
// the vertices, and the boxes, that a cut from v cannot reach unblocked.
class BestFirst {
 public:
  using Keep = std::function<bool(const EdgeIndex::Box&)>;
  using Want = std::function<bool(VertexRef, IVec)>;
  struct Candidate {
    Cut cut;
    VertexRef u;
    IVec direction;
  };

  BestFirst(const SteinerContext& context, VertexRef v, const std::vector<Segment>& obstacles, Keep keep, Want want)
      : context_(context), v_(v), apex_(grid_vertex(context.shape, v)), keep_(std::move(keep)), want_(std::move(want)),
        near_(context.edges, apex_), concavity_(context.features.concavity(v)), horizon_(corner(context.shape, v)) {
    for (const auto& [a, b] : obstacles) horizon_.add(a, b);
    for (const auto& [u, feature] : context.features.minima())
      if (!(u == v)) offer(u);
  }

  std::optional<Candidate> next() {
    for (;;) {
      if (!pending_ && !done_) {
        int first = 0, count = 0;
        double d = 0;
        auto keep = [&](const EdgeIndex::Box& b) { return keep_(b) && !horizon_.hides(b); };
        if (near_.next(keep, first, count, d)) pending_ = Leaf{first, count, d};
        else done_ = true;
      }
      if (!heap_.empty() && (done_ || heap_.front().cut.score > best_unseen(pending_->distance))) {
        std::pop_heap(heap_.begin(), heap_.end(), later);
        Candidate c = std::move(heap_.back());
        heap_.pop_back();
        return c;
      }
      if (done_) return std::nullopt;
      const auto& edges = context_.edges.edges();
      for (int i = pending_->first; i < pending_->first + pending_->count; ++i) {
        const BoundaryEdge& e = edges[static_cast<std::size_t>(i)];
        const VertexRef u{e.boundary, e.index};
        if (!(u == v_) && context_.features.at(u) < 0) offer(u);
        horizon_.add(e.a, e.b);
      }
      pending_.reset();
    }
  }

 private:
  struct Leaf {
    int first, count;
    double distance;
  };
  static bool later(const Candidate& a, const Candidate& b) {
    if (a.cut.score != b.cut.score) return a.cut.score < b.cut.score;
    return b.u < a.u;
  }
  void offer(VertexRef u) {
    const IPoint q = grid_vertex(context_.shape, u);
    const IVec d = q - apex_;
    if (!want_(u, d) || horizon_.hides(q)) return;
    heap_.push_back({scored_cut(context_.shape, context_.features, v_, u), u, d});
    std::push_heap(heap_.begin(), heap_.end(), later);
  }
  // The highest score a vertex that is no minimum and lies at least `grid`
  // units from v can have. Lengths are in user units, where the vertices lie
  // exactly, so the computed length is off by a few ulps at most.
  [[nodiscard]] double best_unseen(double grid) const {
    const double length = grid / context_.shape.grid.scale * (1 - 1e-10);
    if (!(length > 0)) return INFINITY;
    return concavity_ / (length / context_.shape.diameter) * (1 + 1e-12);
  }

  const SteinerContext& context_;
  VertexRef v_;
  IPoint apex_;
  Keep keep_;
  Want want_;
  EdgeIndex::Nearest near_;
  double concavity_;
  Horizon horizon_;
  std::vector<Candidate> heap_;
  std::optional<Leaf> pending_;
  bool done_ = false;
};

// The squared distance from v beyond which every vertex in v's one-cut
// window lies behind one obstacle; the largest integer when none shows it.
// The window's directions d, |d| = L, have at_most_pi(out, d) and
// at_most_pi(d, in): up to the snapping allowance (parallel_up_to_snapping())
// they lie in the cone from -in to -out, widened on each side by at most
// asin((sqrt 2 (|e| + L) + 2) / (|e| L)) for that side's edge e, which
// shrinks as L grows. An obstacle whose directions from v hold that widened
// cone for L = R, the distance of its farther end, crosses every ray of the
// window within R: a vertex in the window farther than R sees the obstacle
// cross its cut from v, away from both ends (neither end can be v, nor that
// vertex). Angles in doubles with a margin far above their rounding.
std::int64_t window_blocked_beyond(const Corner& c, const std::vector<Segment>& obstacles) {
  std::int64_t best = std::numeric_limits<std::int64_t>::max();
  const IVec base{-c.in.x, -c.in.y};
  auto angle = [&](IVec d) { return std::atan2(static_cast<double>(cross(base, d)), static_cast<double>(dot(base, d))); };
  auto length = [](IVec d) { return std::hypot(static_cast<double>(d.x), static_cast<double>(d.y)); };
  const double omega = angle({-c.out.x, -c.out.y});
  const double l_out = length(c.out), l_in = length(c.in);
  constexpr double kMargin = 1e-9;
  for (const auto& [a, b] : obstacles) {
    if (a == c.apex || b == c.apex || sx::orient(a, b, c.apex) == 0) continue;
    const IVec da = a - c.apex, db = b - c.apex;
    const std::int64_t r2 = std::max(dot(da, da), dot(db, db));
    if (r2 >= best) continue;
    const double r = std::sqrt(static_cast<double>(r2)) * (1 - 1e-12);
    const double s_out = std::sqrt(2.0) / r + std::sqrt(2.0) / l_out + 2 / (l_out * r);
    const double s_in = std::sqrt(2.0) / r + std::sqrt(2.0) / l_in + 2 / (l_in * r);
    if (!(s_out < 1 && s_in < 1)) continue;
    const double widen_out = std::asin(s_out) * (1 + 1e-9), widen_in = std::asin(s_in) * (1 + 1e-9);
    if (omega + widen_out + kMargin >= std::numbers::pi || widen_in + kMargin >= std::numbers::pi - omega) continue;
    const double alpha = angle(da), beta = angle(db);
    if (std::abs(alpha - beta) >= std::numbers::pi - kMargin) continue;
    if (std::min(alpha, beta) < -widen_in - kMargin && std::max(alpha, beta) > omega + widen_out + kMargin) best = r2;
  }
  return best;
}

// Directions d with at_most_pi(a, d) have cross(a, d) of at least this
// (parallel_up_to_snapping()'s allowance) for |d| up to `reach`.
double snap_allowance(IVec a, double reach) {
  return std::sqrt(2.0) * (std::hypot(static_cast<double>(a.x), static_cast<double>(a.y)) + reach) + 2;
}

}  // namespace

std::vector<Cut> vertex_cut_set(const SteinerContext& context, VertexRef v, const std::vector<Segment>& obstacles) {
  const Shape& shape = context.shape;
  const Corner c = corner(shape, v);
  if (!c.reflex()) return {};
  const IPoint apex = c.apex;
  std::size_t hint = 0;
  auto usable = [&](VertexRef u, IVec d) {
    const IPoint q{apex.x + d.x, apex.y + d.y};
    if (hint < obstacles.size() && blocks(apex, q, obstacles[hint])) return false;
    for (std::size_t i = 0; i < obstacles.size(); ++i)
      if (blocks(apex, q, obstacles[i])) {
        hint = i;
        return false;
      }
    return context.proper(std::min(u, v), std::max(u, v));
  };
  // splits_into_non_reflex(c, {d}), without building the list.
  auto alone = [&](IVec d) { return at_most_pi(c.out, d) && at_most_pi(d, c.in); };
  // Fewer cuts win, so when one diagonal alone can resolve v the answer is
  // the best usable one whose direction does: candidates best score first,
  // from the boxes that reach v's one-cut window.
  auto window = [&](const EdgeIndex::Box& b) {
    const IPoint corners[4] = {{b.x0, b.y0}, {b.x1, b.y0}, {b.x0, b.y1}, {b.x1, b.y1}};
    double reach = 0;
    for (const IPoint& q : corners) reach = std::max(reach, std::hypot(static_cast<double>(q.x - apex.x), static_cast<double>(q.y - apex.y)));
    auto outside = [&](auto side, IVec ref) {
      const double allowance = snap_allowance(ref, reach) * (1 + 1e-9) + 1;
      return std::all_of(std::begin(corners), std::end(corners),
                         [&](const IPoint& q) { return static_cast<double>(side(q - apex)) < -allowance; });
    };
    return !outside([&](IVec d) { return cross(c.out, d); }, c.out) && !outside([&](IVec d) { return cross(d, c.in); }, c.in);
  };
  const std::int64_t reach2 = window_blocked_beyond(c, obstacles);
  const double reach = std::sqrt(static_cast<double>(reach2)) * (1 + 1e-9) + 1;
  auto near_window = [&](const EdgeIndex::Box& b) {
    const double dx = static_cast<double>(std::max({b.x0 - apex.x, apex.x - b.x1, std::int64_t{0}}));
    const double dy = static_cast<double>(std::max({b.y0 - apex.y, apex.y - b.y1, std::int64_t{0}}));
    return std::hypot(dx, dy) <= reach && window(b);
  };
  BestFirst singles(context, v, obstacles, near_window, [&](VertexRef, IVec d) {
    return dot(d, d) <= reach2 && c.inside(d) && alone(d);
  });
  while (auto s = singles.next())
    if (usable(s->u, s->direction)) return {s->cut};

  // Otherwise the best pair that splits v's angle into angles of at most pi
  // (minimum_cut_sets()' pairs), ties by the pair's vertices: pairs from the
  // best candidates down, stopping once no pair left can reach the best sum.
  BestFirst candidates(context, v, obstacles, [](const EdgeIndex::Box&) { return true; },
                       [&](VertexRef, IVec d) { return c.inside(d) && !alone(d); });
  std::vector<BestFirst::Candidate> list;
  std::vector<signed char> ok;  // per candidate: -1 untested, else usable
  // Past this many candidates without any pair, the search is no faster than
  // looking at everything v sees.
  constexpr std::size_t kPatience = 4096;
  bool found = false, patient = true;
  auto get = [&](std::size_t i) {
    while (list.size() <= i) {
      if (!found && list.size() >= kPatience) return patient = false;
      auto next = candidates.next();
      if (!next) return false;
      list.push_back(std::move(*next));
      ok.push_back(-1);
    }
    return true;
  };
  auto is_usable = [&](std::size_t i) {
    if (ok[i] < 0) ok[i] = usable(list[i].u, list[i].direction) ? 1 : 0;
    return ok[i] == 1;
  };
  double best_sum = 0;
  std::size_t best_first = 0, best_second = 0;
  for (std::size_t i = 0; get(i) && get(i + 1); ++i) {
    if (found && list[i].cut.score + list[i + 1].cut.score < best_sum) break;
    if (!is_usable(i)) continue;
    for (std::size_t j = i + 1; get(j); ++j) {
      const double sum = list[i].cut.score + list[j].cut.score;
      if (found && sum < best_sum) break;
      // The two rays in the corner's counter-clockwise order (same direction: by vertex).
      const bool i_first = c.before(list[i].direction, list[j].direction) ||
                           (!c.before(list[j].direction, list[i].direction) && list[i].u < list[j].u);
      const std::size_t a = i_first ? i : j, b = i_first ? j : i;
      if (!at_most_pi(c.out, list[a].direction) || !at_most_pi(list[a].direction, list[b].direction) ||
          !at_most_pi(list[b].direction, c.in))
        continue;
      const auto key = std::minmax(list[i].u, list[j].u);
      const bool better = !found || sum > best_sum ||
                          (sum == best_sum && key < std::minmax(list[best_first].u, list[best_second].u));
      if (!better || !is_usable(j)) continue;
      found = true;
      best_sum = sum;
      best_first = a;
      best_second = b;
    }
  }
  if (!patient) return vertex_cut_set_from_visible(context, v, obstacles);
  if (!found) return {};
  // minimum_cut_sets() stops pairing a ray at the first ray more than pi
  // beyond it; up to the grid's snapping that is the same as this test,
  // except for a pair that leans past pi, which the full search settles.
  if (cross(list[best_first].direction, list[best_second].direction) < 0)
    return vertex_cut_set_from_visible(context, v, obstacles);
  std::vector<Cut> out = {list[best_first].cut, list[best_second].cut};
  if (list[best_second].u < list[best_first].u) std::swap(out[0], out[1]);
  return out;
}

Refinement refine(const Shape& shape, const std::vector<SteinerCut>& cuts) {
  const Polygon& p = shape.polygon;
  // Per edge, the distinct inserted points ordered along it.
  std::vector<std::vector<std::vector<IPoint>>> on(p.boundary_count());
  for (std::size_t k = 0; k < p.boundary_count(); ++k) on[k].resize(p.boundary(k).size());
  for (const SteinerCut& c : cuts)
    if (!c.vertex) on[static_cast<std::size_t>(c.boundary)][static_cast<std::size_t>(c.edge)].push_back(c.q);
  Refinement r;
  r.index.resize(p.boundary_count());
  r.polygon.holes.resize(p.holes.size());
  for (std::size_t k = 0; k < p.boundary_count(); ++k) {
    const Ring& ring = p.boundary(k);
    Ring& out = r.polygon.boundary(k);
    for (std::size_t i = 0; i < ring.size(); ++i) {
      r.index[k].push_back(static_cast<int>(out.size()));
      out.push_back(ring[i]);
      auto& pts = on[k][i];
      const IPoint a = to_grid(shape.grid, ring[i]);
      std::sort(pts.begin(), pts.end(), [&](const IPoint& x, const IPoint& y) {
        return dot(x - a, x - a) < dot(y - a, y - a);
      });
      pts.erase(std::unique(pts.begin(), pts.end()), pts.end());
      for (const IPoint& q : pts) out.push_back(from_grid(shape.grid, q));
    }
  }
  for (const SteinerCut& c : cuts) {
    if (c.vertex) {
      r.targets.push_back({c.vertex->boundary, r.index[static_cast<std::size_t>(c.vertex->boundary)][static_cast<std::size_t>(c.vertex->index)]});
      continue;
    }
    const auto& pts = on[static_cast<std::size_t>(c.boundary)][static_cast<std::size_t>(c.edge)];
    const auto at = std::find(pts.begin(), pts.end(), c.q) - pts.begin();
    r.targets.push_back({c.boundary, r.index[static_cast<std::size_t>(c.boundary)][static_cast<std::size_t>(c.edge)] + 1 +
                                         static_cast<int>(at)});
  }
  return r;
}

}  // namespace alphadecomp::detail

namespace alphadecomp {

std::string refined_view(const Shape& shape, const FeatureSet& features, const Polygon& refined, Shape& out,
                         FeatureSet& out_features) {
  namespace sx = exact;
  using sx::operator-;
  const Polygon& p = shape.polygon;
  if (refined.boundary_count() != p.boundary_count())
    return "the refined polygon has " + std::to_string(refined.boundary_count()) + " boundaries, P has " +
           std::to_string(p.boundary_count());
  std::vector<std::vector<int>> index(p.boundary_count());
  for (std::size_t k = 0; k < p.boundary_count(); ++k) {
    const Ring& r = p.boundary(k);
    const Ring& f = refined.boundary(k);
    const std::string where = "refined boundary " + std::to_string(k);
    std::size_t j = 0;
    for (std::size_t i = 0; i < r.size(); ++i) {
      if (j >= f.size() || !(f[j] == r[i]))
        return where + " does not keep vertex " + std::to_string(i) + " of P in order";
      index[k].push_back(static_cast<int>(j++));
      // Extra vertices up to the next vertex of P must lie strictly inside this edge, in order.
      const IPoint a = to_grid(shape.grid, r[i]), b = to_grid(shape.grid, r[(i + 1) % r.size()]);
      IPoint last = a;
      for (; j < f.size() && !(i + 1 < r.size() && f[j] == r[i + 1]); ++j) {
        const IPoint q = to_grid(shape.grid, f[j]);
        const bool exact = from_grid(shape.grid, q) == f[j];
        const bool inside = sx::on_open_segment(a, b, q);
        if (!exact || !inside || sx::dot(q - last, b - a) <= 0)
          return where + " vertex " + std::to_string(j) + " does not lie on edge " + std::to_string(i) + " of P";
        last = q;
      }
    }
    if (j != f.size()) return where + " has vertices after the last vertex of P";
  }
  out = shape;
  out.polygon = refined;
  out_features = features;
  for (Feature& f : out_features.minima) {
    const auto k = static_cast<std::size_t>(f.vertex.boundary);
    if (k >= index.size() || f.vertex.index < 0 || static_cast<std::size_t>(f.vertex.index) >= index[k].size())
      return "a pocket minimum names a vertex that P does not have";
    f.vertex.index = index[k][static_cast<std::size_t>(f.vertex.index)];
  }
  if (!features.in_pocket.empty()) {
    if (features.in_pocket.size() != index.size()) return "pocket flags do not match P's boundaries";
    for (std::size_t k = 0; k < index.size(); ++k) {
      if (features.in_pocket[k].size() != index[k].size()) return "pocket flags do not match P's boundaries";
      auto& flags = out_features.in_pocket[k];
      flags.assign(refined.boundary(k).size(), 0);
      for (std::size_t i = 0; i < index[k].size(); ++i)
        flags[static_cast<std::size_t>(index[k][i])] = features.in_pocket[k][i];
    }
  }
  return "";
}

}  // namespace alphadecomp
