// Part cuts (docs/algorithm.md, "Part cuts"): Eq. 3's score, with each end's
// concavity counted only while that end is still reflex in the part the cut
// splits, and a greedy that makes the strongest cut first.
#include "alphadecomp/part_cuts.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <queue>
#include <set>
#include <string>

#include "alphadecomp/cuts.hpp"
#include "alphadecomp/errors.hpp"
#include "cuts/internal.hpp"
#include "geometry/exact.hpp"

namespace alphadecomp {
namespace {

using detail::operator-;

void check_options(const PartCutOptions& o) {
  if (!std::isfinite(o.min_strength) || o.min_strength <= 0)
    throw InputError("part cuts: min_strength must be a finite number > 0");
  if (!std::isfinite(o.min_concavity) || o.min_concavity < 0)
    throw InputError("part cuts: min_concavity must be a finite number >= 0");
  if (!std::isfinite(o.min_length) || o.min_length < 0)
    throw InputError("part cuts: min_length must be a finite number >= 0");
  if (!std::isfinite(o.min_part_area) || o.min_part_area < 0 || o.min_part_area > 0.5)
    throw InputError("part cuts: min_part_area must be a number in [0, 0.5]");
}

// Concavity of each vertex that may carry one: the reflex pocket minima of at
// least min_concavity. A convex or flat minimum leaves no angle above pi to
// split, so it could never count.
class Concavities {
 public:
  Concavities(const Shape& shape, const FeatureSet& features, const PartCutOptions& o)
      : shape_(shape), resolve_ends_(o.resolve_ends) {
    const Polygon& p = shape.polygon;
    value_.resize(p.boundary_count());
    for (std::size_t k = 0; k < p.boundary_count(); ++k) value_[k].assign(p.boundary(k).size(), 0.0);
    // FeatureSet is sorted by concavity, so the first feature at a vertex is its deepest.
    for (const Feature& f : features.minima) {
      const VertexRef v = f.vertex;
      if (v.boundary < 0 || static_cast<std::size_t>(v.boundary) >= p.boundary_count() || v.index < 0 ||
          static_cast<std::size_t>(v.index) >= p.boundary(static_cast<std::size_t>(v.boundary)).size())
        throw InputError("pocket minimum outside P", {}, 0, v.index);
      double& c = value_[static_cast<std::size_t>(v.boundary)][static_cast<std::size_t>(v.index)];
      if (c > 0 || !(f.concavity >= o.min_concavity) || !(f.concavity > 0)) continue;
      if (!detail::corner(shape, v).reflex()) continue;
      c = f.concavity;
      minima_.push_back(v);
    }
    std::sort(minima_.begin(), minima_.end());
    for (VertexRef v : minima_) corners_.push_back(detail::corner(shape, v));
    grid_.resize(p.boundary_count());
    for (std::size_t k = 0; k < p.boundary_count(); ++k)
      for (const Point& q : p.boundary(k)) grid_[k].push_back(to_grid(shape.grid, q));
  }
  // The place of a minimum in minima().
  [[nodiscard]] std::size_t slot(VertexRef v) const {
    return static_cast<std::size_t>(std::lower_bound(minima_.begin(), minima_.end(), v) - minima_.begin());
  }
  // P's corner at a minimum.
  [[nodiscard]] const detail::Corner& corner(VertexRef v) const { return corners_[slot(v)]; }
  // grid_vertex(shape, v) of any vertex.
  [[nodiscard]] const IPoint& grid(VertexRef v) const {
    return grid_[static_cast<std::size_t>(v.boundary)][static_cast<std::size_t>(v.index)];
  }
  // detail::corner(shape, v) of any vertex, from the grid points kept.
  [[nodiscard]] detail::Corner any_corner(VertexRef v) const {
    const std::vector<IPoint>& ring = grid_[static_cast<std::size_t>(v.boundary)];
    const std::size_t n = ring.size(), i = static_cast<std::size_t>(v.index);
    const IPoint& apex = ring[i];
    return {apex, ring[(i + 1) % n] - apex, ring[(i + n - 1) % n] - apex};
  }
  [[nodiscard]] double at(VertexRef v) const {
    return value_[static_cast<std::size_t>(v.boundary)][static_cast<std::size_t>(v.index)];
  }
  [[nodiscard]] const std::vector<VertexRef>& minima() const { return minima_; }
  [[nodiscard]] double length(VertexRef s, VertexRef t) const {
    return distance(point(s), point(t)) / shape_.diameter;
  }
  [[nodiscard]] Point point(VertexRef v) const {
    return shape_.polygon.boundary(static_cast<std::size_t>(v.boundary))[static_cast<std::size_t>(v.index)];
  }

 [[nodiscard]] bool resolve_ends() const { return resolve_ends_; }

 private:
  const Shape& shape_;
  bool resolve_ends_;
  std::vector<std::vector<double>> value_;
  std::vector<VertexRef> minima_;
  std::vector<detail::Corner> corners_;
  std::vector<std::vector<IPoint>> grid_;
};

// A diagonal with its ends on P's grid.
struct GridCut {
  VertexRef from, to;
  IPoint a, b;
  GridCut(const Concavities& conc, VertexRef s, VertexRef t) : from(s), to(t), a(conc.grid(s)), b(conc.grid(t)) {}
};

class MadeCuts {
 public:
  MadeCuts(const Shape& shape, const Concavities& conc) : shape_(shape), conc_(conc) {}
  void add(const Cut& c) {
    all_.push_back(c);
    grid_.emplace_back(conc_, c.from, c.to);
    for (VertexRef v : {c.from, c.to}) {
      At& at = at_[v];
      at.cuts.push_back(c);
      // Only a minimum's angle is asked for (end_concavity()).
      if (conc_.at(v) > 0) at.wedge = detail::reflex_wedge(shape_, v, at.cuts);
    }
    ends_[c.from.boundary].insert(c.from.index);
    ends_[c.to.boundary].insert(c.to.index);
  }
  // The first vertex after v along its boundary (v itself after a full turn)
  // that ends a made cut or one of `extra`.
  [[nodiscard]] int next_end(VertexRef v, int size, std::initializer_list<VertexRef> extra) const {
    auto ahead = [&](int i) { return (i - v.index - 1 + size) % size; };  // 0 for the vertex right after v
    int best = v.index;
    auto consider = [&](int i) {
      if (ahead(i) < ahead(best)) best = i;
    };
    if (const auto it = ends_.find(v.boundary); it != ends_.end() && !it->second.empty()) {
      const auto next = it->second.upper_bound(v.index);
      consider(next != it->second.end() ? *next : *it->second.begin());
    }
    for (VertexRef e : extra)
      if (e.boundary == v.boundary) consider(e.index);
    return best;
  }
  [[nodiscard]] const std::vector<Cut>& at(VertexRef v) const {
    static const std::vector<Cut> none;
    const auto it = at_.find(v);
    return it == at_.end() ? none : it->second.cuts;
  }
  [[nodiscard]] bool has_cut_at(VertexRef v) const { return at_.count(v) > 0; }
  // detail::reflex_wedge() of a minimum v with the made cuts at v (v must have one).
  [[nodiscard]] const std::optional<detail::Corner>& wedge(VertexRef v) const { return at_.at(v).wedge; }
  // diagonals_cross() with every made cut, on ends taken to the grid once.
  // The cuts are tried from `hint` on, round to it; it is left at the one that crosses.
  [[nodiscard]] bool crossed_by(const GridCut& c, std::size_t& hint) const {
    auto cross = [&](const GridCut& m) {
      if (c.from == m.from || c.from == m.to || c.to == m.from || c.to == m.to) return false;
      return exact::segments_cross(c.a, c.b, m.a, m.b);
    };
    const std::size_t n = grid_.size();
    for (std::size_t k = 0; k < n; ++k) {
      const std::size_t i = (hint + k) % n;
      if (cross(grid_[i])) {
        hint = i;
        return true;
      }
    }
    return false;
  }
  [[nodiscard]] bool crossed_by(const Cut& c) const {
    std::size_t hint = 0;
    return crossed_by(GridCut(conc_, c.from, c.to), hint);
  }
  [[nodiscard]] const std::vector<Cut>& all() const { return all_; }

 private:
  struct At {
    std::vector<Cut> cuts;
    std::optional<detail::Corner> wedge;
  };
  const Shape& shape_;
  const Concavities& conc_;
  std::vector<Cut> all_;
  std::vector<GridCut> grid_;
  std::map<VertexRef, At> at_;
  std::map<int, std::set<int>> ends_;
};

// c(v) for the diagonal from v towards w: v's concavity when the diagonal runs
// strictly through the angle above pi that P's edges and the made cuts at v
// leave (there is at most one such angle), else 0. With resolve_ends, only
// when it also splits that angle into two of at most pi (it resolves v), so
// that a minimum takes one cut, not a fan of slivers along its own boundary.
double end_concavity(const Concavities& conc, VertexRef v, const IPoint& w, const MadeCuts& made,
                     bool resolve_ends) {
  const double c = conc.at(v);
  if (c == 0) return 0;
  const bool cut = made.has_cut_at(v);
  const std::optional<detail::Corner>& wedge = cut ? made.wedge(v) : std::optional<detail::Corner>(conc.corner(v));
  if (!wedge) return 0;
  const detail::IVec d = w - wedge->apex;
  // With no cut made, v is a reflex vertex of P and every diagonal enters its angle.
  if (cut && !wedge->inside(d)) return 0;
  if (resolve_ends && !(detail::at_most_pi(wedge->out, d) && detail::at_most_pi(d, wedge->in))) return 0;
  return c;
}

double strength(const Concavities& conc, const GridCut& c, const MadeCuts& made) {
  const double cs = end_concavity(conc, c.from, c.b, made, conc.resolve_ends());
  const double ct = end_concavity(conc, c.to, c.a, made, conc.resolve_ends());
  return (cs + ct) / conc.length(c.from, c.to);
}

// Twice the signed area swept by each boundary of P from its vertex 0 to
// vertex i, so that the walk below crosses a run of P's edges in one step.
class BoundarySums {
 public:
  explicit BoundarySums(const Polygon& p) : area_(alphadecomp::area(p)) {
    sums_.resize(p.boundary_count());
    for (std::size_t k = 0; k < p.boundary_count(); ++k) {
      const Ring& r = p.boundary(k);
      sums_[k].assign(r.size() + 1, 0.0);
      for (std::size_t i = 0; i < r.size(); ++i) {
        const Point& a = r[i];
        const Point& b = r[(i + 1) % r.size()];
        sums_[k][i + 1] = sums_[k][i] + (a.x * b.y - b.x * a.y);
      }
    }
  }
  // From vertex i forward to vertex j of boundary k (a full turn when i == j).
  [[nodiscard]] double chain(int k, int i, int j) const {
    const std::vector<double>& s = sums_[static_cast<std::size_t>(k)];
    return j > i ? s[static_cast<std::size_t>(j)] - s[static_cast<std::size_t>(i)]
                 : s.back() - s[static_cast<std::size_t>(i)] + s[static_cast<std::size_t>(j)];
  }
  [[nodiscard]] double area() const { return area_; }

 private:
  double area_;
  std::vector<std::vector<double>> sums_;
};

// The area, within its outer boundary, of the face to the left of the
// directed diagonal from s to t once it is cut: the walk along P's edges and
// the cuts keeps the interior on its left, so at each vertex it takes the
// first edge clockwise from the one it came in by. Infinite when the face is
// no part cut off: the walk comes back along the diagonal the other way (it
// joins two boundaries) or runs clockwise (round a hole, outside it).
double side_area(const Shape& shape, const Concavities& conc, const BoundarySums& sums, const Cut& c, VertexRef s,
                 VertexRef t, const MadeCuts& made) {
  const Polygon& p = shape.polygon;
  const std::size_t limit = 2 * made.all().size() + 4;
  auto at = [&](VertexRef v) {
    return p.boundary(static_cast<std::size_t>(v.boundary))[static_cast<std::size_t>(v.index)];
  };
  double twice = 0;
  VertexRef u = s;
  VertexRef v = t;
  for (std::size_t step = 0; step < limit; ++step) {
    const Point a = at(u);
    const Point b = at(v);
    twice += a.x * b.y - b.x * a.y;
    // Along P's edges from v to the next vertex that ends a cut, then along a cut.
    for (;;) {
      const detail::Corner corner = conc.any_corner(v);
      const IPoint& apex = corner.apex;
      const detail::IVec back = conc.grid(u) - apex;
      VertexRef next{-1, -1};
      detail::IVec best = corner.out;
      auto consider = [&](VertexRef w) {
        const detail::IVec d = conc.grid(w) - apex;
        if (corner.before(d, back) && corner.before(best, d)) {
          best = d;
          next = w;
        }
      };
      for (const Cut& m : made.at(v)) consider(m.from == v ? m.to : m.from);
      if (v == c.from) consider(c.to);
      if (v == c.to) consider(c.from);
      if (next.boundary >= 0) {
        u = v;
        v = next;
        break;
      }
      const int size = static_cast<int>(p.boundary(static_cast<std::size_t>(v.boundary)).size());
      const int w = made.next_end(v, size, {c.from, c.to});
      twice += sums.chain(v.boundary, v.index, w);
      u = {v.boundary, (w + size - 1) % size};
      v = {v.boundary, w};
    }
    if (u == t && v == s) return std::numeric_limits<double>::infinity();
    if (u == s && v == t) return twice > 0 ? twice / 2 : std::numeric_limits<double>::infinity();
  }
  throw GeometryError("part cuts: the walk round a part does not close");
}

// Whether the diagonal c leaves two parts of at least min_part_area of P's
// area with the cuts made. Parts only shrink as cuts are made, so a diagonal
// that fails once fails for good.
bool keeps_parts(const Shape& shape, const Concavities& conc, const BoundarySums& sums, const Cut& c,
                 const MadeCuts& made, double least_area) {
  if (!(least_area > 0)) return true;
  return side_area(shape, conc, sums, c, c.from, c.to, made) >= least_area &&
         side_area(shape, conc, sums, c, c.to, c.from, made) >= least_area;
}

Cut diagonal(const Concavities& conc, VertexRef s, VertexRef t) {
  if (t < s) std::swap(s, t);
  Cut c;
  c.from = s;
  c.to = t;
  c.a = conc.point(s);
  c.b = conc.point(t);
  return c;
}

// How the vertices a minimum sees are found: always by the nearest-first
// search with the exact test of each vertex (what check_part_cuts() uses, so
// that it verifies the walk), or by the cheaper of that search and the walk
// over a triangulation of P. Both find the same vertices.
enum class Route { Search, Cheaper };

// Every proper diagonal from a minimum whose strength with no cuts made (an
// upper bound for any later strength) reaches min_strength, as f(s, t, bound)
// with s < t; a pair of minima is listed once.
template <class F>
void for_each_candidate(const Shape& shape, const Concavities& conc, const PartCutOptions& o, Route route, F&& f) {
  const detail::ProperDiagonals proper(shape);
  std::optional<detail::Triangulation> walk;
  // The search costs about what hides the vertices v sees, which on some
  // shapes (long spikes) is most of P for every minimum; the walk costs what
  // v sees, after a triangulation of P that costs about as much as the search
  // looking at kTriangulation * n edges. So the search goes first, and as
  // soon as it has cost on average enough per minimum that all of them would
  // cost more than that (checked during each search too), P is triangulated
  // and the rest walk, the minimum whose search was given up included.
  constexpr double kTriangulation = 2;  // in edges looked at per vertex of P
  const double triangulation = kTriangulation * static_cast<double>(shape.polygon.vertex_count());
  const auto minima = static_cast<double>(conc.minima().size());
  std::size_t looked_at = 0, searched = 0;
  bool may_walk = route == Route::Cheaper;
  double deepest = 0;
  for (VertexRef v : conc.minima()) deepest = std::max(deepest, conc.at(v));
  for (VertexRef v : conc.minima()) {
    auto wanted = [&](VertexRef w) {
      if (w == v || (conc.at(w) > 0 && w < v)) return false;
      const double length = conc.length(v, w);
      return length >= o.min_length && (conc.at(v) + conc.at(w)) / length >= o.min_strength;
    };
    // The bound reaches min_strength only within (c(v) + c(w)) D / min_strength
    // of v, and c(w) is at most the deepest minimum's concavity (in grid units;
    // the walk allows for the rounding). No two points of P are farther apart
    // than D, so a reach beyond it (with room for the rounding) limits nothing
    // and the walk is given none: it need not measure the edges it crosses.
    double reach = (conc.at(v) + deepest) / o.min_strength * shape.diameter * shape.grid.scale;
    if (reach > 1.01 * shape.diameter * shape.grid.scale + 4) reach = INFINITY;
    std::optional<std::vector<VertexRef>> seen;
    if (!walk) {
      // The most this search may cost before the average so far makes all
      // the minima cost more than the triangulation.
      const double budget = triangulation * static_cast<double>(searched + 1) / minima - static_cast<double>(looked_at);
      seen = detail::visible_vertices(shape, proper, v, wanted, looked_at,
                                      may_walk ? static_cast<std::size_t>(std::max(0.0, budget)) : SIZE_MAX);
      ++searched;
      if (!seen) {
        walk = detail::triangulate(shape);
        may_walk = false;
        // None for P with two vertices on one grid point: the search then.
        if (!walk) seen = detail::visible_vertices(shape, proper, v, wanted, looked_at, SIZE_MAX);
      }
    }
    if (walk) seen = detail::visible_vertices(*walk, v, reach, wanted);
    for (VertexRef w : *seen) f(std::min(v, w), std::max(v, w), (conc.at(v) + conc.at(w)) / conc.length(v, w));
  }
}

// The same candidates as cuts, in canonical order, scored with that bound.
std::vector<Cut> candidates(const Shape& shape, const Concavities& conc, const PartCutOptions& o, Route route) {
  std::vector<Cut> out;
  for_each_candidate(shape, conc, o, route, [&](VertexRef s, VertexRef t, double bound) {
    Cut c = diagonal(conc, s, t);
    c.score = bound;
    out.push_back(c);
  });
  std::sort(out.begin(), out.end(), [](const Cut& a, const Cut& b) { return std::pair(a.from, a.to) < std::pair(b.from, b.to); });
  return out;
}

}  // namespace

double part_cut_strength(const Shape& shape, const FeatureSet& features, VertexRef s, VertexRef t,
                         const std::vector<Cut>& made, const PartCutOptions& options) {
  check_options(options);
  const Concavities conc(shape, features, options);
  MadeCuts m(shape, conc);
  for (const Cut& c : made) m.add(c);
  return strength(conc, GridCut(conc, std::min(s, t), std::max(s, t)), m);
}

std::vector<Cut> part_cuts(const Shape& shape, const FeatureSet& features, const PartCutOptions& options,
                           PartCutStats* stats) {
  check_options(options);
  if (!(shape.diameter > 0)) throw InputError("shape has no diameter; normalise it first");
  const Concavities conc(shape, features, options);
  const BoundarySums sums(shape.polygon);
  const double least_area = options.min_part_area * sums.area();
  // A candidate's strength only falls as cuts are made (a made cut at v can
  // only narrow the angle above pi at v, or close it), so a lazy queue
  // suffices: the top is re-scored, and made only when its score still holds.
  struct Entry {
    double strength;
    VertexRef from, to;
    bool operator<(const Entry& o) const {
      if (strength != o.strength) return strength < o.strength;
      return std::pair(from, to) > std::pair(o.from, o.to);  // the earlier candidate in canonical order first
    }
  };
  // The queue is the candidates sorted once, strongest first, merged with a
  // heap of the re-scored ones: the same order as one heap of them all.
  std::vector<Entry> fresh;
  for_each_candidate(shape, conc, options, Route::Cheaper,
                     [&](VertexRef s, VertexRef t, double bound) { fresh.push_back({bound, s, t}); });
  std::sort(fresh.begin(), fresh.end(), [](const Entry& a, const Entry& b) { return b < a; });
  std::priority_queue<Entry> rescored;
  std::size_t next = 0;
  // The made cut that last crossed a candidate from each minimum: the likely
  // one to cross the next (any crossing cut gives the same answer).
  std::vector<std::size_t> last_crossing(conc.minima().size(), 0);
  MadeCuts made(shape, conc);
  while (next < fresh.size() || !rescored.empty()) {
    Entry e;
    if (next < fresh.size() && (rescored.empty() || rescored.top() < fresh[next])) {
      e = fresh[next++];
    } else {
      e = rescored.top();
      rescored.pop();
    }
    const GridCut g(conc, e.from, e.to);
    // A candidate too weak now, or crossed by a made cut, is out for good:
    // strength only falls, and a made cut stays made. The strength goes
    // first, since it is the cheap test and fails for most candidates (every
    // one at an end resolved already, whatever it meets): the crossing test
    // looks at every made cut.
    const double now = strength(conc, g, made);
    if (!(now >= options.min_strength)) continue;
    if (made.crossed_by(g, last_crossing[conc.slot(conc.at(e.from) > 0 ? e.from : e.to)])) continue;
    if (now < e.strength) {
      rescored.push({now, e.from, e.to});
      continue;
    }
    Cut c = diagonal(conc, e.from, e.to);
    if (!keeps_parts(shape, conc, sums, c, made, least_area)) continue;
    c.score = now;
    made.add(c);
  }
  std::vector<Cut> out = made.all();
  std::sort(out.begin(), out.end(), [](const Cut& a, const Cut& b) { return std::pair(a.from, a.to) < std::pair(b.from, b.to); });
  if (stats) {
    stats->candidates = static_cast<int>(fresh.size());
    stats->made = static_cast<int>(out.size());
  }
  return out;
}

std::string check_part_cuts(const Shape& shape, const FeatureSet& features, const std::vector<Cut>& cuts,
                            const PartCutOptions& options) {
  check_options(options);
  const Concavities conc(shape, features, options);
  MadeCuts made(shape, conc);
  for (const Cut& c : cuts) {
    if (conc.at(c.from) == 0 && conc.at(c.to) == 0)
      return "part cut " + std::to_string(made.all().size()) + " joins two vertices that are no pocket minima";
    made.add(c);
  }
  auto same = [](const Cut& a, const Cut& b) { return a.from == b.from && a.to == b.to; };
  const BoundarySums sums(shape.polygon);
  const double least_area = options.min_part_area * sums.area();
  for (const Cut& c : candidates(shape, conc, options, Route::Search)) {
    if (std::any_of(cuts.begin(), cuts.end(), [&](const Cut& m) { return same(m, c); })) continue;
    if (made.crossed_by(c)) continue;
    const double s = strength(conc, GridCut(conc, c.from, c.to), made);
    if (s >= options.min_strength && keeps_parts(shape, conc, sums, c, made, least_area)) {
      return "part cut left out: the diagonal from vertex " + std::to_string(c.from.boundary) + ":" +
             std::to_string(c.from.index) + " to " + std::to_string(c.to.boundary) + ":" +
             std::to_string(c.to.index) + " crosses no cut and has strength " + std::to_string(s) +
             " >= min_strength " + std::to_string(options.min_strength) + " and leaves no part below min_part_area";
    }
  }
  return "";
}

}  // namespace alphadecomp
