// Section 3: normalisation. Any input polygon becomes the simple polygons P
// that every later stage works on, exactly on an integer grid: a simple input
// is only snapped, cleaned and put in canonical order; anything else is
// repaired with Clipper, touching pieces are joined through necks, and what
// is left apart is returned piece by piece.
#include <polyclipping/clipper.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>
#include <optional>
#include <set>
#include <span>
#include <sstream>
#include <string>
#include <tuple>

#include "alphadecomp/errors.hpp"
#include "alphadecomp/geometry.hpp"
#include "geometry/edge_index.hpp"
#include "geometry/exact.hpp"
#include "geometry/sweep.hpp"

namespace alphadecomp {
namespace {
using exact::i64;
using exact::in_box;
using exact::segments_meet;
inline i64 iorient(const IPoint& a, const IPoint& b, const IPoint& c) { return exact::orient(a, b, c); }
constexpr std::size_t kEveryPair = std::numeric_limits<std::size_t>::max();
}  // namespace

namespace {
using ClipperLib::IntPoint;
using ClipperLib::Path;

Path to_clipper(const IRing& r) {
  Path out;
  out.reserve(r.size());
  for (const IPoint& p : r) out.push_back(IntPoint(p.x, p.y));
  return out;
}

// Exact removal of repeated and collinear vertices (which also removes
// zero-width spikes, whose apex is collinear with its neighbours), one vertex
// at a time so that snapping and cleaning are one pass.
void push_clean(IRing& s, const IPoint& p) {
  while (s.size() >= 2 && iorient(s[s.size() - 2], s.back(), p) == 0) s.pop_back();
  if (!s.empty() && s.back() == p) return;
  s.push_back(p);
}

void finish_clean(IRing& s) {
  bool changed = true;
  while (changed && s.size() >= 3) {
    changed = false;
    const std::size_t n = s.size();
    if (s.back() == s.front() || iorient(s[n - 2], s[n - 1], s[0]) == 0) {
      s.pop_back();
      changed = true;
    } else if (iorient(s[n - 1], s[0], s[1]) == 0) {
      s.erase(s.begin());
      changed = true;
    }
  }
  if (s.size() < 3) s.clear();
}

IRing clean_ring(const Path& in) {
  IRing s;
  s.reserve(in.size());
  for (const IntPoint& ip : in) push_clean(s, {ip.X, ip.Y});
  finish_clean(s);
  return s;
}

void canonical_start(IRing& r) {
  auto less = [](const IPoint& a, const IPoint& b) { return a.x < b.x || (a.x == b.x && a.y < b.y); };
  std::rotate(r.begin(), std::min_element(r.begin(), r.end(), less), r.end());
}

struct Piece {
  IRing outer;
  std::vector<IRing> holes;
  exact::i128 area2 = 0;
};

// Outer rings of the tree, each with its holes; islands inside holes become
// pieces of their own.
void collect(const ClipperLib::PolyNode* node, std::vector<Piece>& out) {
  for (const ClipperLib::PolyNode* child : node->Childs) {
    if (child->IsHole()) continue;
    Piece piece;
    piece.outer = clean_ring(child->Contour);
    for (const ClipperLib::PolyNode* hole : child->Childs) {
      IRing h = clean_ring(hole->Contour);
      if (!h.empty()) piece.holes.push_back(std::move(h));
      collect(hole, out);
    }
    if (piece.outer.empty()) continue;
    if (exact::twice_area(piece.outer) < 0) std::reverse(piece.outer.begin(), piece.outer.end());
    piece.area2 = exact::twice_area(piece.outer);
    for (IRing& h : piece.holes) {
      if (exact::twice_area(h) > 0) std::reverse(h.begin(), h.end());
      piece.area2 += exact::twice_area(h);
      canonical_start(h);
    }
    canonical_start(piece.outer);
    std::sort(piece.holes.begin(), piece.holes.end(), [](const IRing& a, const IRing& b) {
      return std::tie(a[0].x, a[0].y) < std::tie(b[0].x, b[0].y);
    });
    if (piece.area2 > 0) out.push_back(std::move(piece));
  }
}

IRing& ring_of(IPolygon& p, int k) { return k == 0 ? p.outer : p.holes[static_cast<std::size_t>(k - 1)]; }
const IRing& ring_of(const IPolygon& p, int k) {
  return k == 0 ? p.outer : p.holes[static_cast<std::size_t>(k - 1)];
}

// Whether direction d points strictly into P's interior angle at a vertex
// with neighbours p (before) and n (after); the interior is on the left.
bool into_interior(const IPoint& p, const IPoint& v, const IPoint& n, i64 dx, i64 dy) {
  const IPoint d{v.x + dx, v.y + dy};
  const bool left_of_next = iorient(v, n, d) > 0;
  const bool left_of_prev = iorient(p, v, d) > 0;
  return iorient(p, v, n) > 0 ? (left_of_next && left_of_prev) : (left_of_next || left_of_prev);
}

// Exact point location on the grid for the points a round of nudges may move
// to, found in a sweep over the polygon as it was before the round, and more
// of them in a second. The polygon is one piece whose rings only touch: a
// point directly above an edge of the outer ring with its interior above lies
// in P, one directly above a hole's edge lies in that hole or, outside it, in P.
class Locations {
 public:
  // `uncrossed`: no two edges of p cross (see sweep::locate).
  Locations(const IPolygon& p, bool uncrossed) : p_(p), uncrossed_(uncrossed) {}
  // Locates those of `more` not located yet.
  void add(std::vector<IPoint> more) {
    std::sort(more.begin(), more.end(), exact::lex_less);
    more.erase(std::unique(more.begin(), more.end()), more.end());
    more.erase(std::remove_if(more.begin(), more.end(),
                              [&](const IPoint& q) { return std::binary_search(points_.begin(), points_.end(), q, exact::lex_less); }),
               more.end());
    if (more.empty()) return;
    std::vector<sweep::Location> found = sweep::locate(sweep::rings_of(p_), more, uncrossed_);
    std::vector<IPoint> points;
    std::vector<sweep::Location> all;
    points.reserve(points_.size() + more.size());
    all.reserve(points.capacity());
    for (std::size_t i = 0, j = 0; i < points_.size() || j < more.size();) {
      const bool old = j == more.size() || (i < points_.size() && exact::lex_less(points_[i], more[j]));
      points.push_back(old ? points_[i] : more[j]);
      all.push_back(old ? found_[i++] : found[j++]);
    }
    points_ = std::move(points);
    found_ = std::move(all);
  }
  // +1 strictly inside P, 0 on its boundary, -1 outside.
  int in_polygon(const IPoint& q) const {
    const sweep::Location& l = at(q);
    if (l.on_boundary) return 0;
    if (l.ring < 0) return -1;
    return (l.ring == 0) == l.inside ? 1 : -1;
  }
  // The same for ring k alone, as a closed curve.
  int in_ring(const IPoint& q, int k) const {
    const sweep::Location& l = at(q);
    if (l.on_boundary) return 0;
    if (k == 0) return l.ring < 0 || (l.ring == 0 && !l.inside) ? -1 : 1;
    return l.ring == k && l.inside ? 1 : -1;
  }

 private:
  const sweep::Location& at(const IPoint& q) const {
    const auto it = std::lower_bound(points_.begin(), points_.end(), q, exact::lex_less);
    if (it == points_.end() || !(*it == q)) throw GeometryError("internal: a nudge target was not located");
    return found_[static_cast<std::size_t>(it - points_.begin())];
  }
  const IPolygon& p_;
  bool uncrossed_;
  std::vector<IPoint> points_;
  std::vector<sweep::Location> found_;
};

using Segment = std::pair<IPoint, IPoint>;
// An edge that a vertex (boundary, index) of a contact touches.
using Touch = std::pair<std::pair<int, int>, Segment>;

// Where a vertex of a touching contact may move: a grid point next to it that
// lies strictly inside P (into P's interior angle there), or failing that one
// strictly outside P on the vertex's own side (into its own hole, or out of the
// outer ring), which gives P the neck at the contact instead. The second case
// arises where a hole's corner rests in a convex corner of the outer ring and
// leaves P only wedges too thin to hold a neighbouring grid point.
class Nudge {
 public:
  // `near` holds the edges of the contact: the new edges must not meet them.
  Nudge(int boundary, const IRing& r, std::size_t i, std::span<const Touch> near)
      : own_(boundary), near_(near) {
    const std::size_t n = r.size();
    p_ = r[(i + n - 1) % n];
    v_ = r[i];
    q_ = r[(i + 1) % n];
    const double ax = static_cast<double>(p_.x - v_.x), ay = static_cast<double>(p_.y - v_.y);
    const double bx = static_cast<double>(q_.x - v_.x), by = static_cast<double>(q_.y - v_.y);
    const double la = std::hypot(ax, ay), lb = std::hypot(bx, by);
    shortest_ = std::min(la, lb);
    mx_ = ax / la + bx / lb;
    my_ = ay / la + by / lb;
    if (iorient(p_, v_, q_) < 0) {  // reflex: the bisector of the interior points away
      mx_ = -mx_;
      my_ = -my_;
    }
    if (mx_ == 0 && my_ == 0) {  // straight angle: the interior is the left normal
      mx_ = -by;
      my_ = bx;
    }
    const double m = std::hypot(mx_, my_);
    mx_ /= m;
    my_ /= m;
  }

  // The points step_inside() looks up, and those target() may look up
  // besides, to be located beforehand: only steps into the angle tried
  // are looked up (see qualifies()).
  void neighbours(std::vector<IPoint>& out) const { lookups(true, false, out); }
  void candidates(std::vector<IPoint>& out) const {
    lookups(true, true, out);
    lookups(false, false, out);
    lookups(false, true, out);
  }

  // The neighbour target() tries first, or v itself when none qualifies.
  IPoint step_inside(const Locations& where) const {
    where_ = &where;
    return best_neighbour(true);
  }

  // The step, or v itself when none qualifies.
  IPoint target(const Locations& where) const {
    where_ = &where;
    if (const IPoint t = best_neighbour(true); t != v_) return t;
    if (const IPoint t = along_bisector(true); t != v_) return t;
    if (const IPoint t = best_neighbour(false); t != v_) return t;
    return along_bisector(false);
  }

 private:
  // The points qualifies() looks up for the eight neighbours or the steps
  // along the bisector into P's interior angle (into_p) or the exterior angle.
  void lookups(bool into_p, bool bisector, std::vector<IPoint>& out) const {
    auto add = [&](i64 dx, i64 dy) {
      if ((dx != 0 || dy != 0) && (into_p ? into_interior(p_, v_, q_, dx, dy) : into_interior(q_, v_, p_, dx, dy)))
        out.push_back({v_.x + dx, v_.y + dy});
    };
    if (!bisector) {
      for (i64 dx = -1; dx <= 1; ++dx)
        for (i64 dy = -1; dy <= 1; ++dy) add(dx, dy);
      return;
    }
    const double side = into_p ? 1 : -1;
    for (double len = 2; len <= std::min(kMaxSteps, shortest_ / 4); len *= 2)
      add(std::llround(side * mx_ * len), std::llround(side * my_ * len));
  }

  // A step strictly into P's interior angle that lands strictly inside P; or
  // strictly into the exterior angle, landing strictly outside P on v's side.
  bool qualifies(i64 dx, i64 dy, bool into_p) const {
    if (dx == 0 && dy == 0) return false;
    const IPoint to{v_.x + dx, v_.y + dy};
    if (into_p) {
      if (!into_interior(p_, v_, q_, dx, dy) || where_->in_polygon(to) != 1) return false;
    } else {
      // The exterior angle at v is the interior angle of the reversed ring.
      if (!into_interior(q_, v_, p_, dx, dy) || where_->in_polygon(to) != -1 ||
          where_->in_ring(to, own_) != (own_ == 0 ? -1 : 1))
        return false;
    }
    // A contact the old edge a-v already has away from v belongs to another
    // move (of a, say, a hair across an edge); only new contacts count.
    auto worse = [&](const IPoint& a, const IPoint& c, const IPoint& d) {
      return meets(a, to, c, d) && !meets(v_, a, c, d);
    };
    // Nor may the vertex stay within a step of them (a step along a
    // nearly parallel edge keeps a gap too thin to resolve).
    return std::none_of(near_.begin(), near_.end(), [&](const Touch& t) {
      const auto& [c, d] = t.second;
      return worse(p_, c, d) || worse(q_, c, d) || exact::within_a_step(c, d, to);
    });
  }

  // Whether the new edge a-b (a fixed, b the moved vertex) meets edge c-d
  // anywhere but at a: a contact at the fixed end is its own (a neighbour's,
  // or one that another move of this round opens).
  static bool meets(const IPoint& a, const IPoint& b, const IPoint& c, const IPoint& d) {
    if (!segments_meet(a, b, c, d)) return false;
    if (iorient(c, d, a) != 0 || !in_box(c, d, a)) return true;
    // a lies on c-d: two segments share more than that point only along a line.
    return iorient(c, d, b) == 0;
  }

  // Of the eight neighbours, the one closest to the bisector of the chosen side.
  IPoint best_neighbour(bool into_p) const {
    const double side = into_p ? 1 : -1;
    double best = -2;
    IPoint chosen = v_;
    for (i64 dx = -1; dx <= 1; ++dx) {
      for (i64 dy = -1; dy <= 1; ++dy) {
        if (!qualifies(dx, dy, into_p)) continue;
        const double c = side * (static_cast<double>(dx) * mx_ + static_cast<double>(dy) * my_) /
                         std::hypot(static_cast<double>(dx), static_cast<double>(dy));
        if (c > best) {
          best = c;
          chosen = {v_.x + dx, v_.y + dy};
        }
      }
    }
    return chosen;
  }

  // A wedge of angle t holds a grid point on its bisector about 1/t steps out:
  // doubling lengths, up to a small fraction of the shorter edge so the new
  // edges stay close to the old ones.
  IPoint along_bisector(bool into_p) const {
    const double side = into_p ? 1 : -1;
    for (double len = 2; len <= std::min(kMaxSteps, shortest_ / 4); len *= 2) {
      const i64 dx = std::llround(side * mx_ * len), dy = std::llround(side * my_ * len);
      if (qualifies(dx, dy, into_p)) return {v_.x + dx, v_.y + dy};
    }
    return v_;
  }

  static constexpr double kMaxSteps = 4096;
  int own_;  // the vertex's boundary
  std::span<const Touch> near_;
  mutable const Locations* where_ = nullptr;
  IPoint p_, v_, q_;
  double mx_ = 0, my_ = 0, shortest_ = 0;
};

std::pair<IPoint, IPoint> edge_of(const sweep::Rings& rings, const EdgeRef& e) {
  const IRing& r = *rings[static_cast<std::size_t>(e.boundary)];
  const auto i = static_cast<std::size_t>(e.index);
  return {r[i], r[i + 1 == r.size() ? 0 : i + 1]};
}

// The contacts within a piece: edges that meet, and vertices within a grid
// step of an edge, a gap the medial engine cannot resolve (see
// sweep::close_pairs); both are opened the same way.
std::vector<std::pair<EdgeRef, EdgeRef>> contact_pairs(sweep::Contacts c) {
  c.meeting.insert(c.meeting.end(), c.close.begin(), c.close.end());
  return c.meeting;
}

// Of the endpoints f0, f1, e0, e1 (0..3), the one closest to the other
// segment, if it lies within one grid step of it; otherwise -1.
int endpoint_within_a_step(const IPoint& e0, const IPoint& e1, const IPoint& f0, const IPoint& f1) {
  auto distance_to = [](const IPoint& a, const IPoint& b, const IPoint& x) {
    const double dx = static_cast<double>(b.x - a.x), dy = static_cast<double>(b.y - a.y);
    const double len2 = dx * dx + dy * dy;
    double t = len2 > 0 ? (static_cast<double>(x.x - a.x) * dx + static_cast<double>(x.y - a.y) * dy) / len2 : 0;
    t = std::clamp(t, 0.0, 1.0);
    return std::hypot(static_cast<double>(x.x - a.x) - t * dx, static_cast<double>(x.y - a.y) - t * dy);
  };
  const double d[4] = {distance_to(e0, e1, f0), distance_to(e0, e1, f1), distance_to(f0, f1, e0),
                       distance_to(f0, f1, e1)};
  const int best = static_cast<int>(std::min_element(d, d + 4) - d);
  return d[best] <= 1 ? best : -1;
}

// The pairs of edges of p that meet, one of them an edge at one of the
// vertices `at`, each pair once with the smaller EdgeRef first, sorted (what
// sweep::meeting_edges() reports of those edges): one pass over the edges
// against an index of the few edges at `at`.
std::vector<std::pair<EdgeRef, EdgeRef>> meeting_at(const IPolygon& p, const std::set<std::pair<int, int>>& at) {
  std::vector<std::pair<EdgeRef, EdgeRef>> out;
  if (at.empty()) return out;
  const sweep::Rings rings = sweep::rings_of(p);
  std::vector<detail::BoundaryEdge> edges;
  for (const auto& [k, i] : at) {
    const int n = static_cast<int>(ring_of(p, k).size());
    for (const int j : {(i + n - 1) % n, i}) {
      const auto [a, b] = edge_of(rings, EdgeRef{k, j});
      edges.push_back({k, j, a, b});
    }
  }
  std::sort(edges.begin(), edges.end(), [](const auto& x, const auto& y) {
    return std::tie(x.boundary, x.index) < std::tie(y.boundary, y.index);
  });
  edges.erase(std::unique(edges.begin(), edges.end(),
                          [](const auto& x, const auto& y) { return x.boundary == y.boundary && x.index == y.index; }),
              edges.end());
  const detail::EdgeIndex index(edges);
  const auto& indexed = index.edges();
  for (std::size_t k = 0; k < rings.size(); ++k) {
    const IRing& r = *rings[k];
    for (std::size_t j = 0; j < r.size(); ++j) {
      const IPoint& c = r[j];
      const IPoint& d = r[j + 1 == r.size() ? 0 : j + 1];
      const EdgeRef f{static_cast<int>(k), static_cast<int>(j)};
      index.any_near_segment(c, d, [&](int id) {
        const detail::BoundaryEdge& e = indexed[static_cast<std::size_t>(id)];
        if ((e.boundary != f.boundary || e.index != f.index) && exact::segments_meet(e.a, e.b, c, d)) {
          const EdgeRef x{e.boundary, e.index};
          out.push_back(std::tie(x.boundary, x.index) < std::tie(f.boundary, f.index) ? std::pair{x, f} : std::pair{f, x});
        }
        return false;
      });
    }
  }
  auto key = [](const std::pair<EdgeRef, EdgeRef>& q) {
    return std::tuple{q.first.boundary, q.first.index, q.second.boundary, q.second.index};
  };
  std::sort(out.begin(), out.end(), [&](const auto& x, const auto& y) { return key(x) < key(y); });
  out.erase(std::unique(out.begin(), out.end(), [&](const auto& x, const auto& y) { return key(x) == key(y); }), out.end());
  return out;
}

// Clipper's strictly simple output may still let rings touch: a hole at a
// vertex of the outer ring, two holes at a corner, a vertex on another ring's
// edge. Later stages need P simple (the medial axis needs the two sides of P
// apart), so each touching vertex moves one grid step (2^-27 of the extent)
// into P's interior angle there, which opens the contact into a neck.
// `first` holds sweep::contacts() of p as it comes in; when no step opens
// every contact, the error is thrown with `last` holding sweep::contacts() of
// p as it is left.
void separate_touching(IPolygon& p, const sweep::Contacts& first, sweep::Contacts& last) {
  // Rounds go on while they leave fewer contacts than before (a vertex that
  // waits, or a new contact a step made, takes another); contacts that steps
  // only shuffle around end them.
  std::size_t fewest = std::numeric_limits<std::size_t>::max();
  for (int round = 0, idle = 0; round < 16 && idle < 3; ++round) {
    last = round == 0 ? first : sweep::contacts(sweep::rings_of(p));
    const auto pairs = contact_pairs(last);
    idle = pairs.size() < fewest ? 0 : idle + 1;
    fewest = std::min(fewest, pairs.size());
    if (pairs.empty()) return;
    std::vector<std::pair<int, int>> moves;  // (boundary, vertex)
    for (const auto& [e, f] : pairs) {
      const IRing& re = ring_of(p, e.boundary);
      const IRing& rf = ring_of(p, f.boundary);
      const IPoint e0 = re[static_cast<std::size_t>(e.index)], e1 = re[(static_cast<std::size_t>(e.index) + 1) % re.size()];
      const IPoint f0 = rf[static_cast<std::size_t>(f.index)], f1 = rf[(static_cast<std::size_t>(f.index) + 1) % rf.size()];
      auto touches = [](const IPoint& a, const IPoint& b, const IPoint& x) {
        return iorient(a, b, x) == 0 && in_box(a, b, x);
      };
      // Of two coinciding vertices the later one moves; a vertex on an edge moves.
      const int fn = static_cast<int>(rf.size()), en = static_cast<int>(re.size());
      if (touches(e0, e1, f0)) moves.emplace_back(f.boundary, f.index);
      else if (touches(e0, e1, f1)) moves.emplace_back(f.boundary, (f.index + 1) % fn);
      else if (touches(f0, f1, e0)) moves.emplace_back(e.boundary, e.index);
      else if (touches(f0, f1, e1)) moves.emplace_back(e.boundary, (e.index + 1) % en);
      // Clipper rounds the points where edges cross to the grid, so a vertex
      // it makes may end up a fraction of a step across another edge: that
      // vertex moves as if it touched the edge.
      else if (const int near_end = endpoint_within_a_step(e0, e1, f0, f1); near_end >= 0)
        moves.emplace_back(near_end < 2 ? f.boundary : e.boundary,
                           near_end == 0   ? f.index
                           : near_end == 1 ? (f.index + 1) % fn
                           : near_end == 2 ? e.index
                                           : (e.index + 1) % en);
      else
        throw GeometryError("boundary edges cross after repair: (" + std::to_string(e0.x) + "," + std::to_string(e0.y) +
                                ")-(" + std::to_string(e1.x) + "," + std::to_string(e1.y) + ") and (" +
                                std::to_string(f0.x) + "," + std::to_string(f0.y) + ")-(" + std::to_string(f1.x) + "," +
                                std::to_string(f1.y) + ") on boundaries " + std::to_string(f.boundary),
                            e.boundary, e.index);
    }
    std::sort(moves.begin(), moves.end());
    moves.erase(std::unique(moves.begin(), moves.end()), moves.end());
    const IPolygon before = p;
    // The edges each vertex of a contact touches: its moved edges must stay
    // off them. By vertex (boundary, index), in one sorted array.
    std::vector<Touch> touched;
    touched.reserve(4 * pairs.size());
    auto segment = [&](const EdgeRef& e) {
      const IRing& r = ring_of(before, e.boundary);
      return Segment{r[static_cast<std::size_t>(e.index)], r[(static_cast<std::size_t>(e.index) + 1) % r.size()]};
    };
    for (const auto& [e, f] : pairs) {
      for (const auto& [from, to] : {std::pair{e, f}, std::pair{f, e}}) {
        const int n = static_cast<int>(ring_of(before, from.boundary).size());
        touched.emplace_back(std::pair{from.boundary, from.index}, segment(to));
        touched.emplace_back(std::pair{from.boundary, (from.index + 1) % n}, segment(to));
      }
    }
    // (Only which edges a vertex touches matters, not their order.)
    std::sort(touched.begin(), touched.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
    auto near_of = [&](int k, int i) {
      const auto lo = std::partition_point(touched.begin(), touched.end(),
                                           [&](const Touch& t) { return t.first < std::pair{k, i}; });
      const auto hi = std::partition_point(lo, touched.end(), [&](const Touch& t) { return t.first == std::pair{k, i}; });
      return std::span<const Touch>(touched.data() + (lo - touched.begin()), static_cast<std::size_t>(hi - lo));
    };
    // Where several vertices coincide, only the last moves in this round:
    // moving two of them at once can make their edges cross.
    std::set<std::pair<i64, i64>> moved;
    std::vector<std::pair<std::pair<int, int>, Nudge>> nudges;
    std::vector<IPoint> candidates;
    for (auto it = moves.rbegin(); it != moves.rend(); ++it) {
      const auto [k, i] = *it;
      const IPoint at = ring_of(before, k)[static_cast<std::size_t>(i)];
      if (!moved.insert({at.x, at.y}).second) continue;
      nudges.emplace_back(*it, Nudge(k, ring_of(before, k), static_cast<std::size_t>(i), near_of(k, i)));
      nudges.back().second.neighbours(candidates);
    }
    // Most vertices step to a neighbour inside P: their neighbours are
    // located first, and the further points only for the others.
    std::vector<IPoint> steps(nudges.size());
    // No pair of the round's contacts crosses: then no edges cross at all.
    const sweep::Rings before_rings = sweep::rings_of(before);
    const bool uncrossed = std::none_of(last.meeting.begin(), last.meeting.end(), [&](const auto& m) {
      const sweep::Rings& rings = before_rings;
      const auto [a, b] = edge_of(rings, m.first);
      const auto [c, d] = edge_of(rings, m.second);
      return exact::segments_cross(a, b, c, d);
    });
    Locations where(before, uncrossed);
    where.add(std::move(candidates));
    candidates.clear();
    for (std::size_t j = 0; j < nudges.size(); ++j) {
      steps[j] = nudges[j].second.step_inside(where);
      if (steps[j] == ring_of(before, nudges[j].first.first)[static_cast<std::size_t>(nudges[j].first.second)])
        nudges[j].second.candidates(candidates);
    }
    where.add(std::move(candidates));
    // A vertex no step can free stays where it is: the others still move, so
    // that closing with squares (see open_contacts) is left only the
    // contacts nudging cannot open.
    std::optional<GeometryError> stuck;
    std::set<std::pair<i64, i64>> targets;
    std::set<std::pair<int, int>> far;  // vertices that stepped along the bisector
    auto key = [](const IPoint& q) { return std::pair{q.x, q.y}; };
    for (std::size_t j = 0; j < nudges.size(); ++j) {
      const auto& [vertex, nudge] = nudges[j];
      const auto [k, i] = vertex;
      const IRing& r = ring_of(before, k);
      const auto at = static_cast<std::size_t>(i);
      const IPoint v = r[at];
      const IPoint to = steps[j] != v ? steps[j] : nudge.target(where);
      if (to == v) {
        if (!stuck) stuck.emplace("cannot separate boundaries that touch", k, i);
        continue;
      }
      // Two vertices stepping onto one point would touch there again: the
      // second waits for the next round.
      if (!targets.insert(key(to)).second) continue;
      ring_of(p, k)[at] = to;
      if (std::abs(to.x - v.x) > 1 || std::abs(to.y - v.y) > 1) far.insert({k, i});
    }
    // A step along the bisector can reach across an edge that is no part of
    // the contact: such a step is taken back (the vertex counts as stuck).
    // Steps to a neighbour need no check: each lands strictly inside P as it
    // was, never where another vertex was. Only a crossing at an edge of a
    // vertex in `far` undoes anything, so only the edges that meet those are
    // looked at, pair by pair in order, each pass over the vertices of `far`
    // still away from where they were.
    for (bool undone = !far.empty(); undone;) {
      undone = false;
      for (auto it = far.begin(); it != far.end();) {
        const auto [k, i] = *it;
        it = ring_of(p, k)[static_cast<std::size_t>(i)] == ring_of(before, k)[static_cast<std::size_t>(i)] ? far.erase(it)
                                                                                                           : std::next(it);
      }
      const sweep::Rings rings = sweep::rings_of(p);
      for (const auto& [e, f] : meeting_at(p, far)) {
        const auto [a, b] = edge_of(rings, e);
        const auto [c, d] = edge_of(rings, f);
        if (!exact::segments_cross(a, b, c, d)) continue;
        for (const EdgeRef& x : {e, f}) {
          IRing& r = ring_of(p, x.boundary);
          const IRing& was = ring_of(before, x.boundary);
          for (const std::size_t j : {static_cast<std::size_t>(x.index), (static_cast<std::size_t>(x.index) + 1) % r.size()}) {
            if (r[j] == was[j] || !far.count({x.boundary, static_cast<int>(j)})) continue;
            r[j] = was[j];
            undone = true;
            if (!stuck) stuck.emplace("cannot separate boundaries that touch", x.boundary, static_cast<int>(j));
          }
        }
      }
    }
    if (stuck && std::none_of(nudges.begin(), nudges.end(), [&](const auto& n) {
          const auto [k, i] = n.first;
          return ring_of(p, k)[static_cast<std::size_t>(i)] != ring_of(before, k)[static_cast<std::size_t>(i)];
        }))
      throw *stuck;
  }
  last = sweep::contacts(sweep::rings_of(p));
  if (!contact_pairs(last).empty()) throw GeometryError("cannot separate boundaries that touch");
}

// Where two edges meet: the end points that lie on the other edge, or failing
// that (a proper crossing, or a near touch Clipper rounded across) where
// their lines meet, or both ends of the first when they are parallel.
void meeting_points(const IPoint& a, const IPoint& b, const IPoint& c, const IPoint& d, std::vector<IPoint>& at) {
  bool found = false;
  for (const auto& [x, y0, y1] : {std::tuple{a, c, d}, std::tuple{b, c, d}, std::tuple{c, a, b}, std::tuple{d, a, b}}) {
    if (iorient(y0, y1, x) == 0 && in_box(y0, y1, x)) {
      at.push_back(x);
      found = true;
    }
  }
  if (found) return;
  const double rx = static_cast<double>(b.x - a.x), ry = static_cast<double>(b.y - a.y);
  const double sx = static_cast<double>(d.x - c.x), sy = static_cast<double>(d.y - c.y);
  const double den = rx * sy - ry * sx;
  if (den != 0) {
    const double t = std::clamp((static_cast<double>(c.x - a.x) * sy - static_cast<double>(c.y - a.y) * sx) / den, 0.0, 1.0);
    at.push_back({static_cast<i64>(std::llround(static_cast<double>(a.x) + t * rx)),
                  static_cast<i64>(std::llround(static_cast<double>(a.y) + t * ry))});
  } else {
    at.push_back(a);
    at.push_back(b);
  }
}

// The union of the rings (outer rings counter-clockwise, holes clockwise)
// with a square of half-side `half` grid steps around each point.
std::vector<Piece> unite_with_squares(const sweep::Rings& rings, const std::vector<IPoint>& at, i64 half) {
  ClipperLib::Clipper clipper;
  for (const IRing* r : rings) clipper.AddPath(to_clipper(*r), ClipperLib::ptSubject, true);
  for (const IPoint& q : at) {
    const Path square{IntPoint(q.x - half, q.y - half), IntPoint(q.x + half, q.y - half), IntPoint(q.x + half, q.y + half),
                      IntPoint(q.x - half, q.y + half)};
    clipper.AddPath(square, ClipperLib::ptClip, true);
  }
  ClipperLib::PolyTree tree;
  clipper.Execute(ClipperLib::ctUnion, tree, ClipperLib::pftNonZero, ClipperLib::pftNonZero);
  std::vector<Piece> pieces;
  collect(&tree, pieces);
  return pieces;
}

// The points where rings of p meet, and the vertices within a step of an
// edge, from sweep::contacts() of p.
std::vector<IPoint> contact_points(const IPolygon& p, const sweep::Contacts& contacts) {
  const sweep::Rings rings = sweep::rings_of(p);
  std::vector<IPoint> at;
  for (const auto& [e, f] : contacts.meeting) {
    const auto [a, b] = edge_of(rings, e);
    const auto [c, d] = edge_of(rings, f);
    meeting_points(a, b, c, d, at);
  }
  for (const auto& [e, f] : contacts.close) {
    const auto [a, b] = edge_of(rings, e);
    const auto [c, d] = edge_of(rings, f);
    for (const auto& [x, y0, y1] : {std::tuple{a, c, d}, std::tuple{b, c, d}, std::tuple{c, a, b}, std::tuple{d, a, b}})
      if (exact::within_a_step(y0, y1, x)) at.push_back(x);
  }
  std::sort(at.begin(), at.end(), exact::lex_less);
  at.erase(std::unique(at.begin(), at.end()), at.end());
  return at;
}


// Of the sorted points `at`, those within `reach` grid steps (in x and in y)
// of one of `left`.
std::vector<IPoint> near_any(const std::vector<IPoint>& at, const std::vector<IPoint>& left, i64 reach) {
  std::vector<IPoint> out;
  for (const IPoint& q : at) {
    const bool near = std::any_of(
        std::lower_bound(left.begin(), left.end(), IPoint{q.x - reach, std::numeric_limits<i64>::min()}, exact::lex_less),
        std::upper_bound(left.begin(), left.end(), IPoint{q.x + reach, std::numeric_limits<i64>::max()}, exact::lex_less),
        [&](const IPoint& l) { return std::abs(l.y - q.y) <= reach; });
    if (near) out.push_back(q);
  }
  return out;
}

// Where nudging cannot open every contact (three or more rings meeting near one
// point, or contacts closer than a grid step to each other), Clipper closes them
// instead: P grows by a square of half-side `half` grid steps at each contact,
// which fills the tips that touch and leaves a wall between the rings. Each
// square adds at most (2 half)^2 square grid steps, i.e. about 1e-15 of P's area.
// Every square overlaps P, so P stays one piece. Only the contacts near those
// that nudging left (`left`, sorted) are closed: the others open again by
// nudging, and a self-crossing ring of thousands of vertices, whose repair
// has tens of thousands of contacts, keeps its size. `contacts` are
// sweep::contacts() of p.
IPolygon close_contacts(const IPolygon& p, const sweep::Contacts& contacts, i64 half, const std::vector<IPoint>& left) {
  std::vector<IPoint> at = contact_points(p, contacts);
  if (std::vector<IPoint> near = near_any(at, left, half + 4); !near.empty()) at = std::move(near);
  std::vector<Piece> pieces = unite_with_squares(sweep::rings_of(p), at, half);
  if (pieces.size() != 1) throw GeometryError("cannot separate boundaries that touch");
  return IPolygon{std::move(pieces.front().outer), std::move(pieces.front().holes)};
}

// Moving a vertex of a contact can leave a hole on the wrong side of the outer
// ring where the two share a run of collinear edges (fuzzing found one: a
// sliver hole left outside, so P's area was wrong). Every hole must stay
// inside the outer ring. p has no contacts left, and `contacts` are
// sweep::contacts() of p, which test the nesting as well.
void require_nested(const IPolygon& p, const sweep::Contacts& contacts) {
  if (!contacts.nested)
    throw GeometryError("a hole left the outer ring while separating contacts", p.holes.empty() ? 0 : 1, 0);
}

// Contacts that neither nudging nor closing with squares of up to 256 grid
// steps can remove: rings that meet in detail finer than the grid (fuzzing
// found a ring of needles a few units wide and 1.9e8 long). Closing with
// larger squares would change P by far more than its own detail, so the
// input is refused, at the place in its own coordinates.
InputError unseparable(const Grid& g, const IPolygon& p, const GeometryError& e) {
  std::string where;
  if (e.boundary() >= 0 && static_cast<std::size_t>(e.boundary()) <= p.holes.size() && e.vertex() >= 0 &&
      static_cast<std::size_t>(e.vertex()) < ring_of(p, e.boundary()).size()) {
    const Point q = from_grid(g, ring_of(p, e.boundary())[static_cast<std::size_t>(e.vertex())]);
    std::ostringstream at;
    at.precision(10);
    at << " near (" << q.x << ", " << q.y << ")";
    where = at.str();
  }
  std::ostringstream step;
  step.precision(3);
  step << 1 / g.scale;
  return InputError("boundaries touch" + where + " in detail finer than the coordinate grid (step " + step.str() +
                    ") can separate");
}

// Contacts within one piece: nudged open, or closed with squares where
// nudging cannot (see close_contacts), or refused. The squares start at four
// grid steps: one-step squares around a vertex no step frees mostly left new
// contacts (a random 2000-point ring needed a further pass of moves over all
// its ~80,000 contacts), and four steps still change P by ~1e-14 of its area.
IPolygon open_contacts(const Grid& g, IPolygon ip) {
  for (i64 half = 4;; half *= 4) {
    IPolygon opened = ip;
    // The contacts of ip, found once for the nudging and for the squares.
    const sweep::Contacts contacts = sweep::contacts(sweep::rings_of(ip));
    sweep::Contacts left;
    bool nested = true;
    try {
      separate_touching(opened, contacts, left);
      nested = false;
      require_nested(opened, left);
      return opened;
    } catch (const GeometryError& e) {
      if (half > 256) throw unseparable(g, opened, e);
      try {
        // When nudging let a hole out of the outer ring, every contact is closed.
        ip = close_contacts(ip, contacts, half, nested ? contact_points(opened, left) : std::vector<IPoint>{});
      } catch (const GeometryError& closing) {
        throw unseparable(g, ip, closing);
      }
    }
  }
}

// Pieces of the repair that touch or cross one another at points (the lobes
// of a figure-8, a ring crossing itself, a lobe on a pinch, an island resting
// on its hole's edge) are one shape: they are united with a square of
// half-side one grid step at each point where they meet, a neck that joins
// them (then 4, 16, 64, 256 steps where a contact remains). Pieces that do
// not meet stay apart.
std::vector<Piece> join_touching(const Grid& g, std::vector<Piece> pieces) {
  for (i64 half = 1;; half *= 4) {
    sweep::Rings rings;
    std::vector<std::size_t> piece_of;
    for (std::size_t i = 0; i < pieces.size(); ++i) {
      rings.push_back(&pieces[i].outer);
      piece_of.push_back(i);
      for (const IRing& h : pieces[i].holes) {
        rings.push_back(&h);
        piece_of.push_back(i);
      }
    }
    std::vector<std::size_t> root(pieces.size());
    std::iota(root.begin(), root.end(), 0);
    auto find = [&](std::size_t i) {
      while (root[i] != i) i = root[i] = root[root[i]];
      return i;
    };
    std::vector<std::pair<std::size_t, IPoint>> at;  // (piece, contact)
    if (pieces.size() > 1) {
      for (const auto& [e, f] : sweep::meeting_edges(rings, kEveryPair)) {
        const std::size_t pe = piece_of[static_cast<std::size_t>(e.boundary)];
        const std::size_t pf = piece_of[static_cast<std::size_t>(f.boundary)];
        if (pe == pf) continue;
        root[find(pe)] = find(pf);
        std::vector<IPoint> points;
        const auto [a, b] = edge_of(rings, e);
        const auto [c, d] = edge_of(rings, f);
        meeting_points(a, b, c, d, points);
        for (const IPoint& q : points) at.emplace_back(pe, q);
      }
    }
    if (at.empty()) return pieces;
    if (half > 256) {
      const Point q = from_grid(g, at.front().second);
      std::ostringstream where;
      where.precision(10);
      where << "pieces touch near (" << q.x << ", " << q.y << ") in detail finer than the coordinate grid can join";
      throw InputError(where.str());
    }
    std::map<std::size_t, std::vector<std::size_t>> groups;
    for (std::size_t i = 0; i < pieces.size(); ++i) groups[find(i)].push_back(i);
    std::map<std::size_t, std::vector<IPoint>> contacts;
    for (const auto& [i, q] : at) contacts[find(i)].push_back(q);
    std::vector<Piece> next;
    for (auto& [r, members] : groups) {
      if (members.size() == 1) {
        next.push_back(std::move(pieces[members.front()]));
        continue;
      }
      sweep::Rings group;
      for (std::size_t i : members) {
        group.push_back(&pieces[i].outer);
        for (const IRing& h : pieces[i].holes) group.push_back(&h);
      }
      for (Piece& p : unite_with_squares(group, contacts[r], half)) next.push_back(std::move(p));
    }
    pieces = std::move(next);
  }
}

void canonical_order(IPolygon& ip) {
  canonical_start(ip.outer);
  for (IRing& h : ip.holes) canonical_start(h);
  std::sort(ip.holes.begin(), ip.holes.end(), [](const IRing& a, const IRing& b) {
    return std::tie(a[0].x, a[0].y) < std::tie(b[0].x, b[0].y);
  });
}

double ms_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

Shape shape_of(const Grid& g, IPolygon ip, double& mec_ms) {
  canonical_order(ip);
  Shape s;
  s.grid = g;
  s.polygon = from_grid(g, ip);
  const auto t0 = std::chrono::steady_clock::now();
  s.mec = min_enclosing_circle(s.polygon);
  s.diameter = 2 * s.mec.radius;
  mec_ms += ms_since(t0);
  return s;
}

constexpr double kLargestCoordinate = 1e150;
constexpr double kSmallestExtent = 1e-150;

std::string short_number(double v) {
  std::ostringstream out;
  out.precision(3);
  out << v;
  return out.str();
}

// The grid for the input's bounding box, in one pass that also refuses
// non-finite coordinates (naming the vertex, as validate_input does).
Grid grid_of(const Polygon& input) {
  exact::Bounds b;
  for (std::size_t k = 0; k < input.boundary_count(); ++k) {
    const Ring& r = input.boundary(k);
    for (std::size_t i = 0; i < r.size(); ++i) {
      const Point& q = r[i];
      if (!std::isfinite(q.x) || !std::isfinite(q.y))
        throw InputError((k == 0 ? std::string("outer boundary") : "hole " + std::to_string(k)) +
                             " has a non-finite coordinate",
                         "", 0, static_cast<int>(i));
      b.add(q);
    }
  }
  const auto [x0, y0, x1, y1] = b;
  // Areas, squared lengths and the shoelace products of later stages are
  // doubles in the input's units: beyond these bounds they would overflow or
  // underflow, so such input cannot be represented and is refused.
  const double reach = std::max({std::abs(x0), std::abs(y0), std::abs(x1), std::abs(y1)});
  const double extent = std::max(x1 - x0, y1 - y0);
  if (reach > kLargestCoordinate)
    throw InputError("coordinates reach " + short_number(reach) + ", beyond the +-1e150 that areas and lengths in "
                     "doubles can represent");
  if (extent > 0 && extent < kSmallestExtent)
    throw InputError("the polygon spans only " + short_number(extent) + ", below the 1e-150 that areas in doubles "
                     "can represent");
  return grid_for_bounds(x0, y0, x1, y1);
}

// Snapped and cleaned in one pass per ring.
IPolygon snap_clean(const Grid& g, const Polygon& input) {
  auto ring = [&](const Ring& r) {
    IRing s;
    s.reserve(r.size());
    for (const Point& q : r) push_clean(s, to_grid(g, q));
    finish_clean(s);
    return s;
  };
  IPolygon out;
  out.outer = ring(input.outer);
  out.holes.reserve(input.holes.size());
  for (const Ring& h : input.holes) out.holes.push_back(ring(h));
  return out;
}

// What a simple input becomes: the same rings, outer counter-clockwise and
// holes clockwise (exactly what the repair makes of a simple input).
IPolygon oriented(IPolygon p) {
  if (exact::twice_area(p.outer) < 0) std::reverse(p.outer.begin(), p.outer.end());
  for (IRing& h : p.holes)
    if (exact::twice_area(h) > 0) std::reverse(h.begin(), h.end());
  return p;
}

// Clipper's union by the non-zero rule: the outer ring is filled whatever its
// orientation, so a traced ring that crosses itself keeps every lobe; holes
// are subtracted. The tree gives outer rings with their holes; islands inside
// holes are pieces of their own.
std::vector<Piece> repair(const IPolygon& snapped) {
  Path outer = to_clipper(snapped.outer);
  if (!ClipperLib::Orientation(outer)) ClipperLib::ReversePath(outer);
  ClipperLib::Clipper clipper;
  clipper.AddPath(outer, ClipperLib::ptSubject, true);
  for (const IRing& h : snapped.holes) {
    Path hole = to_clipper(h);
    if (!ClipperLib::Orientation(hole)) ClipperLib::ReversePath(hole);
    clipper.AddPath(hole, ClipperLib::ptClip, true);
  }
  ClipperLib::PolyTree tree;
  clipper.Execute(ClipperLib::ctDifference, tree, ClipperLib::pftNonZero, ClipperLib::pftNonZero);
  std::vector<Piece> pieces;
  collect(&tree, pieces);
  return pieces;
}

std::vector<Shape> normalize_pieces(const Polygon& input, double& mec_ms) {
  if (input.outer.empty()) throw InputError("polygon is empty");
  const Grid g = grid_of(input);
  IPolygon cleaned = snap_clean(g, input);
  // Most inputs (every traced image, nearly every GIS polygon) are simple
  // already: one sweep proves it, and the repair is skipped.
  if (sweep::is_simple_and_nested(cleaned)) return {shape_of(g, oriented(std::move(cleaned)), mec_ms)};

  validate_input(input);
  std::vector<Piece> pieces = repair(to_grid(g, input));
  if (pieces.empty()) throw InputError("polygon has zero area");
  pieces = join_touching(g, std::move(pieces));
  std::vector<IPolygon> opened;
  opened.reserve(pieces.size());
  for (Piece& p : pieces) opened.push_back(open_contacts(g, IPolygon{std::move(p.outer), std::move(p.holes)}));
  // Largest first; ties by position so that the order is deterministic.
  std::vector<std::pair<exact::i128, std::size_t>> order;
  for (std::size_t i = 0; i < opened.size(); ++i) {
    canonical_order(opened[i]);
    exact::i128 a = exact::twice_area(opened[i].outer);
    for (const IRing& h : opened[i].holes) a += exact::twice_area(h);
    order.emplace_back(a, i);
  }
  std::stable_sort(order.begin(), order.end(), [&](const auto& x, const auto& y) {
    if (x.first != y.first) return x.first > y.first;
    const IPoint& a = opened[x.second].outer[0];
    const IPoint& b = opened[y.second].outer[0];
    return std::tie(a.x, a.y) < std::tie(b.x, b.y);
  });
  std::vector<Shape> out;
  out.reserve(opened.size());
  for (const auto& [a, i] : order) out.push_back(shape_of(g, std::move(opened[i]), mec_ms));
  return out;
}
}  // namespace

std::vector<Shape> normalize_all(const Polygon& input, NormalizeTiming& timing) {
  const auto t0 = std::chrono::steady_clock::now();
  timing.mec_ms = 0;
  std::vector<Shape> out = normalize_pieces(input, timing.mec_ms);
  timing.normalize_ms = ms_since(t0) - timing.mec_ms;
  return out;
}

std::vector<Shape> normalize_all(const Polygon& input) {
  NormalizeTiming timing;
  return normalize_all(input, timing);
}

Shape normalize(const Polygon& input) {
  std::vector<Shape> pieces = normalize_all(input);
  if (pieces.size() > 1) {
    const Point q = pieces[1].polygon.outer.front();
    std::ostringstream where;
    where.precision(10);
    where << "the polygon falls into " << pieces.size() << " disjoint pieces (the second at (" << q.x << ", " << q.y
          << ")): normalize_all() returns each";
    throw InputError(where.str());
  }
  return std::move(pieces.front());
}

}  // namespace alphadecomp
