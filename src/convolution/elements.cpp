// The alpha-convolution elements and their clipping (Sections 3 and 4.2).
//
// Instead of intersecting all pairs of elements and testing each
// intersection's alpha-circle afterwards, every element is clipped against
// the open r-neighbourhoods (stadiums) of the ring's edges. What survives lies
// on the boundary of the Minkowski sum P (+) r-disc (Lemma 4.7's orientable
// loops), and each interior end point of a surviving interval is an
// intersection of two non-adjacent elements whose alpha-circle is empty: an
// alpha-bridge centre (Lemma 4.5, Definition 4.6).
#include <algorithm>
#include <cmath>
#include <limits>

#include "convolution/edge_tree.hpp"
#include "convolution/elements.hpp"

namespace alphadecomp::conv {

LocalRing make_local_ring(const Polygon& polygon, int k, Point origin) {
  const Ring& ring = polygon.boundary(static_cast<std::size_t>(k));
  LocalRing out;
  out.boundary = k;
  const int n = static_cast<int>(ring.size());
  out.v.reserve(ring.size());
  for (const Point& p : ring) out.v.push_back(p - origin);
  out.dir.resize(ring.size());
  out.normal.resize(ring.size());
  out.length.resize(ring.size());
  out.convex.resize(ring.size());
  for (int i = 0; i < n; ++i) {
    const Point d = out.v[out.next(i)] - out.v[i];
    const double len = norm(d);
    out.length[i] = len;
    out.dir[i] = (1.0 / len) * d;
    out.normal[i] = {out.dir[i].y, -out.dir[i].x};
    out.mean_length += len;
  }
  if (n > 0) out.mean_length /= n;
  for (int i = 0; i < n; ++i) {
    // The orientation test on the user coordinates, which are exact grid points.
    out.convex[i] = orient(ring[out.prev(i)], ring[i], ring[out.next(i)]) > 0 ? 1 : 0;
  }
  return out;
}

namespace {
// 1 - cos(theta) from the cosine and sine, without cancellation near 0.
double one_minus_cos(double c, double s) { return c > 0 ? s * s / (1 + c) : 1 - c; }
}  // namespace

Element edge_element(const LocalRing& ring, int i, double r) {
  Element e;
  e.arc = false;
  e.index = i;
  e.origin = ring.v[i] + r * ring.normal[i];
  e.dir = ring.dir[i];
  e.length = ring.length[i];
  return e;
}

Element arc_element(const LocalRing& ring, int i, double r) {
  const Point n0 = ring.normal[ring.prev(i)];
  const Point n1 = ring.normal[i];
  Element e;
  e.arc = true;
  e.index = i;
  e.origin = ring.v[i];
  e.radius = r;
  e.dir = n0;
  e.length = one_minus_cos(dot(n0, n1), cross(n0, n1));
  return e;
}

// A piece of an element is first clipped against the edges this close along
// the ring: on pixel staircases they block most of it, and they are the
// edges a range query around the piece finds first anyway.
constexpr int kLocal = 2;
// Above this many nearby edges a piece of an element is halved before it is
// clipped exactly, which keeps the exact step local.
constexpr std::size_t kExactCap = 8;
// Pieces shorter than this fraction of r are clipped exactly however crowded.
constexpr double kSmallestPiece = 1e-3;
// A covering edge must reach the cover's points this much (relative to r)
// inside r, so that a piece it drops is blocked everywhere by far more than
// rounding and the exact clip would have dropped it too.
constexpr double kCoverMargin = 1e-9;
// Covers, the recent blockers and the chord screen pay off once r spans
// several edges (on pixel staircases they cost more than they save below
// four mean edge lengths).
constexpr double kCoverFrom = 4;
// The grid's cell side, relative to r, and its largest number of cells per edge.
constexpr double kGridCell = 2.0;
constexpr std::size_t kGridCellsPerEdge = 16;
// A grid is only built for at least this many edges and with at least this
// many cells per edge, and used when its non-empty cells hold at most
// kGridMaxFill edges on average.
constexpr std::size_t kGridFrom = 64;
constexpr double kGridMinCellsPerEdge = 0.25;
constexpr double kGridMaxFill = 16;
// The grid serves radii up to this many mean edge lengths, with cells of
// kGridCoverCell r where covers are on.
constexpr double kGridTo = 16;
constexpr double kGridCoverCell = 1.0;

struct Root {
  double s;
  Cause cause;
};

// The crossings of an element with one stadium: at most two per side and
// two per cap.
struct Roots {
  Root v[8];
  int n = 0;
  void add(double s, Cause c) { v[n++] = {s, c}; }
};

struct Blocked {
  double s0;
  double s1;
  Cause left;
  Cause right;
};

namespace {

// The parameter of a point on an arc element's circle, or -1 if it lies in
// the half turn before the start (and so off the arc, which is shorter).
double arc_parameter(const Element& e, Point q) {
  const Point u = q - e.origin;
  const double c = dot(e.dir, u);
  const double s = cross(e.dir, u);
  if (s < 0) return -1;
  const double l = norm(u);
  return one_minus_cos(c / l, s / l);
}

inline void roots_with_segment(const Element& e, Point a, Point b, Cause cause, Roots& out) {
  const Point w = b - a;
  if (!e.arc) {
    const double den = cross(e.dir, w);
    if (std::fabs(den) <= 1e-15 * norm(w)) return;  // parallel: no isolated crossing
    const Point f = a - e.origin;
    const double tau = cross(f, e.dir) / den;
    if (tau < 0 || tau > 1) return;
    out.add(cross(f, w) / den, cause);
    return;
  }
  const Point f = a - e.origin;
  const double ww = dot(w, w);
  const double bq = dot(w, f);
  const double c = dot(f, f) - e.radius * e.radius;
  const double disc = bq * bq - ww * c;
  if (disc < 0) return;
  const double sq = std::sqrt(disc);
  for (const double tau : {(-bq - sq) / ww, (-bq + sq) / ww}) {
    if (tau < 0 || tau > 1) continue;
    out.add(arc_parameter(e, a + tau * w), cause);
  }
}

// The parameters (in no particular order) where e crosses the circle of
// radius r around `center`; returns how many.
int circle_parameters(const Element& e, Point center, double r, double* out) {
  if (!e.arc) {
    const Point f = e.origin - center;
    const double bq = dot(e.dir, f);
    const double disc = bq * bq - (dot(f, f) - r * r);
    if (disc < 0) return 0;
    const double sq = std::sqrt(disc);
    out[0] = -bq - sq;
    out[1] = -bq + sq;
    return 2;
  }
  const Point d = center - e.origin;
  const double l = norm(d);
  if (l == 0 || l >= 2 * r) return 0;
  const Point mid = e.origin + 0.5 * d;
  const double h = std::sqrt(r * r - 0.25 * l * l);
  const Point perp{-d.y / l, d.x / l};
  out[0] = arc_parameter(e, mid + h * perp);
  out[1] = arc_parameter(e, mid - h * perp);
  return 2;
}

}  // namespace

// The crossings of the element with the circle of radius r around vertex w;
// each vertex caps two edges, so they are computed once per element.
inline void ElementClipper::circle_roots(int w, Roots& roots) {
  CircleRoots& c = circles_[static_cast<std::size_t>(w)];
  if (c.stamp != stamp_) {
    c.stamp = stamp_;
    c.count = circle_parameters(*e_, ring_.v[w], r_, c.s);
  }
  const Cause cause{Cause::Kind::Vertex, w};
  for (int k = 0; k < c.count; ++k) roots.add(c.s[k], cause);
}

// The parts of [lo, hi] on `e` closer than r to edge j, bounded by the
// crossings of e with the stadium's sides (Edge j) and end caps (Vertex).
void ElementClipper::blocked_by_edge(int j, double lo, double hi) {
  const LocalRing& ring = ring_;
  const Element& e = *e_;
  const double r = r_;
  std::vector<Blocked>& out = blocked_;
  const Point a = ring.v[j];
  const Point b = ring.v[ring.next(j)];
  const Point off = r * ring.normal[j];
  Roots all;
  roots_with_segment(e, a + off, b + off, {Cause::Kind::Edge, j}, all);
  roots_with_segment(e, a - off, b - off, {Cause::Kind::Edge, j}, all);
  circle_roots(j, all);
  circle_roots(ring.next(j), all);
  // Those inside the piece, by parameter and vertices first on ties; the
  // insertion sort is stable, as std::sort is on so few.
  Roots roots;
  for (int k = 0; k < all.n; ++k) {
    const Root x = all.v[k];
    if (!(x.s > lo && x.s < hi)) continue;
    int pos = roots.n++;
    while (pos > 0) {
      const Root& y = roots.v[pos - 1];
      const bool before = x.s != y.s ? x.s < y.s
                                     : x.cause.kind == Cause::Kind::Vertex && y.cause.kind != Cause::Kind::Vertex;
      if (!before) break;
      roots.v[pos] = y;
      --pos;
    }
    roots.v[pos] = x;
  }

  double start = lo;
  Cause start_cause{};
  bool open = false;  // a blocked run is in progress
  Blocked run{};
  for (int k = 0; k <= roots.n; ++k) {
    const double end = k < roots.n ? roots.v[k].s : hi;
    const Cause end_cause = k < roots.n ? roots.v[k].cause : Cause{};
    if (end > start) {
      const bool blocked = ring.edge_distance2(e.at(0.5 * (start + end)), j) < r * r;
      if (blocked && !open) run = {start, end, start_cause, end_cause};
      if (blocked) {
        run.s1 = end;
        run.right = end_cause;
      }
      if (!blocked && open) out.push_back(run);
      open = blocked;
      start = end;
      start_cause = end_cause;
    }
  }
  if (open) out.push_back(run);
}

namespace {
double bbox_area(const LocalRing& ring) {
  double x0 = ring.v[0].x, y0 = ring.v[0].y, x1 = x0, y1 = y0;
  for (const Point& p : ring.v) {
    x0 = std::min(x0, p.x);
    y0 = std::min(y0, p.y);
    x1 = std::max(x1, p.x);
    y1 = std::max(y1, p.y);
  }
  return (x1 - x0) * (y1 - y0);
}
}  // namespace

bool uses_covers(const LocalRing& ring, double r) { return r > kCoverFrom * ring.mean_length; }

EdgeGrid clip_grid(const LocalRing& ring, double r) {
  // Far above a few edges the tree prunes better: a query disc holds many
  // edges and the tree's nearest-first order finds the ones that clip most.
  if (r > kGridTo * ring.mean_length) return EdgeGrid(ring, 0, 0);
  const std::size_t n = static_cast<std::size_t>(ring.size());
  // A piece's query disc has radius r + h < 2r, so with cells of 2r it
  // spans at most 3 x 3 of them; with covers the capped queries want fewer
  // edges per cell. Too few cells for the edges (r large next to the shape,
  // as on a star with long spikes) and the tree prunes better: refused
  // before building.
  const double side = (uses_covers(ring, r) ? kGridCoverCell : kGridCell) * r;
  if (n < kGridFrom || kGridMinCellsPerEdge * side * side * static_cast<double>(n) > bbox_area(ring)) {
    return EdgeGrid(ring, 0, 0);
  }
  return EdgeGrid(ring, side, kGridCellsPerEdge * n + 4096, kGridMaxFill);
}

ElementClipper::ElementClipper(const LocalRing& ring, const EdgeTree& tree, double r, const EdgeGrid* grid,
                               double* dead)
    : ring_(ring),
      dead_(dead),
      tree_(tree),
      grid_(grid != nullptr && grid->usable() ? grid : nullptr),
      r_(r),
      covers_(uses_covers(ring, r)),
      applied_(static_cast<std::size_t>(ring.size()), 0),
      circles_(static_cast<std::size_t>(ring.size())) {}
ElementClipper::~ElementClipper() = default;

// The parts of [lo, hi] not closer than r to any edge in `near` (skipped
// edges aside); the ends lo and hi keep the causes they came with.
void ElementClipper::clip(double lo, double hi, Cause left, Cause right, const std::vector<int>& near,
                          const EdgeTree::Cover& cover, std::vector<FreeInterval>& free) {
  blocked_.clear();
  // The exact clip costs several square roots; a third of the edges in
  // reach of an arc piece's bounding disc are farther than r from the piece.
  const bool arc = e_->arc;
  const ArcReach reach_test = arc ? ArcReach(e_->origin, e_->at(lo), e_->at(hi), r_) : ArcReach();
  for (const int j : near) {
    if (j == skip_[0] || j == skip_[1] || j == skip_[2]) continue;
    const Point a = ring_.v[j];
    const Point b = ring_.v[ring_.next(j)];
    if (arc ? !reach_test.reaches(a, b) : cover.clears(a, b)) continue;
    blocked_by_edge(j, lo, hi);
  }
  std::sort(blocked_.begin(), blocked_.end(), [](const Blocked& x, const Blocked& y) { return x.s0 < y.s0; });
  free.clear();
  double reach = lo;
  Cause reach_cause = left;
  for (const Blocked& b : blocked_) {
    if (b.s0 > reach) free.push_back({reach, b.s0, reach_cause, b.left});
    if (b.s1 > reach) {
      reach = b.s1;
      reach_cause = b.right;
    }
  }
  if (hi > reach) free.push_back({reach, hi, reach_cause, right});
}

// Appends a free interval, joining it to the previous one across an
// artificial cut between two pieces of the element.
void ElementClipper::emit(const FreeInterval& f) {
  if (!out_.empty() && out_.back().s1 == f.s0 && out_.back().right.kind == Cause::Kind::None &&
      f.left.kind == Cause::Kind::None) {
    out_.back().s1 = f.s1;
    out_.back().right = f.right;
    return;
  }
  out_.push_back(f);
}

bool cover_piece(const Element& e, double lo, double hi, double r, EdgeTree::Cover& cover) {
  const double reach = r * (1 - kCoverMargin);
  cover.reach2 = reach * reach;
  cover.pts[0] = e.at(lo);
  cover.pts[1] = e.at(hi);
  cover.count = 2;
  // A piece of a translated edge is its own chord: an edge farther than r
  // from it (by more than rounding) blocks none of it. Arc pieces are
  // screened by their exact reach instead (ArcReach, set by the caller).
  cover.chord0 = cover.pts[0];
  cover.chord1 = cover.pts[1];
  if (!e.arc) {
    const double clear = r * (1 + kCoverMargin);
    cover.clear2 = clear * clear;
    return true;
  }
  cover.clear2 = -1;
  const Point u0 = cover.pts[0] - e.origin;
  const Point u1 = cover.pts[1] - e.origin;
  const double c = dot(u0, u1) / (r * r);  // cosine of the piece's angle
  if (!(c > -0.5)) {
    cover.count = 0;
    return false;
  }
  // On the bisector at r / cos(angle / 2) from the centre.
  cover.pts[2] = e.origin + (1 / (1 + c)) * (u0 + u1);
  cover.count = 3;
  return true;
}

bool ElementClipper::cover_of(double lo, double hi, EdgeTree::Cover& cover) const {
  return covers_ && cover_piece(*e_, lo, hi, r_, cover);
}

bool ElementClipper::recently_blocked(Point m, double inner2, const EdgeTree::Cover* cover) {
  for (int k = 0; k < kRecent && recent_[k] >= 0; ++k) {
    const int j = recent_[k];
    const Point a = ring_.v[j];
    const Point b = ring_.v[ring_.next(j)];
    // A cover implies the Lipschitz test (up to its margin), which is only
    // needed when there is none.
    if (cover != nullptr && cover->count > 0 ? cover->by(a, b) : segment_distance2(m, a, b) < inner2) {
      blocked_recently(j);
      return true;
    }
  }
  return false;
}

void ElementClipper::blocked_recently(int j) {
  int k = 0;
  while (k < kRecent - 1 && recent_[k] != j) ++k;
  for (; k > 0; --k) recent_[k] = recent_[k - 1];
  recent_[0] = j;
}

// The exact free part of [lo, hi], which the applied edges no longer block.
void ElementClipper::piece(double lo, double hi, Cause left, Cause right, int depth) {
  const Element& e = *e_;
  const double mid = 0.5 * (lo + hi);
  const Point m = e.at(mid);
  const double h = e.reach(lo, hi, m);
  // Distance to P is 1-Lipschitz and the arc length bounds the chord: an
  // edge closer than r - h to the middle is closer than r to all of it. A
  // cover is sharper; the edge that last gave one is tried before the tree.
  EdgeTree::Cover cover;
  cover_of(lo, hi, cover);
  // The queries collect only the edges that reach an arc piece.
  ArcReach reach;
  if (covers_ && e.arc) {
    reach = ArcReach(e.origin, cover.pts[0], cover.pts[1], r_);
    cover.reach = &reach;
  }
  const EdgeTree::Cover* c = covers_ ? &cover : nullptr;
  const double inner = r_ - h;
  if (covers_ && recently_blocked(m, inner > 0 ? inner * inner : -1.0, c)) return;
  near_.clear();
  int rejector = -1;
  if (grid_ != nullptr && !covers_) {
    // All edges in reach, uncapped: the grid query costs little more for a
    // few more edges, and the exact clip by them all is final.
    if (grid_->near(m, inner, r_ + h, applied_.data(), stamp_, near_)) return;
    if (free_.size() <= static_cast<std::size_t>(depth)) free_.resize(static_cast<std::size_t>(depth) + 1);
    clip(lo, hi, left, right, near_, cover, free_[static_cast<std::size_t>(depth)]);
    for (const FreeInterval& f : free_[static_cast<std::size_t>(depth)]) emit(f);
    return;
  }
  EdgeTree::Near q = grid_ != nullptr
                         ? grid_->near(m, inner, r_ + h, kExactCap, applied_.data(), stamp_, near_, c, &rejector)
                         : tree_.near(m, inner, r_ + h, kExactCap, applied_.data(), stamp_, near_, c, &rejector);
  if (q == EdgeTree::Near::Reject) {
    blocked_recently(rejector);
    return;
  }
  if (q == EdgeTree::Near::Capped && h <= kSmallestPiece * r_) {
    near_.clear();
    q = tree_.near(m, 0, r_ + h, static_cast<std::size_t>(ring_.size()), applied_.data(), stamp_, near_);
  }
  if (free_.size() <= static_cast<std::size_t>(depth)) free_.resize(static_cast<std::size_t>(depth) + 1);
  clip(lo, hi, left, right, near_, cover, free_[static_cast<std::size_t>(depth)]);
  const std::size_t count = free_[static_cast<std::size_t>(depth)].size();
  if (q == EdgeTree::Near::Complete) {
    for (std::size_t k = 0; k < count; ++k) emit(free_[static_cast<std::size_t>(depth)][k]);
    return;
  }
  // Clipping by the nearest edges alone only over-estimates the free part;
  // what is left is refined against the rest, which need not look at these
  // edges again. A piece nothing cut is halved.
  const std::size_t undo = undo_.size();
  for (const int j : near_) {
    applied_[static_cast<std::size_t>(j)] = stamp_;
    undo_.push_back(j);
  }
  if (count == 1 && free_[static_cast<std::size_t>(depth)][0].s0 == lo &&
      free_[static_cast<std::size_t>(depth)][0].s1 == hi) {
    piece(lo, mid, left, {}, depth + 1);
    piece(mid, hi, {}, right, depth + 1);
  } else {
    for (std::size_t k = 0; k < count; ++k) {
      // The recursion may grow free_, so the interval is copied out first.
      const FreeInterval f = free_[static_cast<std::size_t>(depth)][k];
      piece(f.s0, f.s1, f.left, f.right, depth + 1);
    }
  }
  for (std::size_t k = undo; k < undo_.size(); ++k) applied_[static_cast<std::size_t>(undo_[k])] = 0;
  undo_.resize(undo);
}

const std::vector<FreeInterval>& ElementClipper::free_intervals(const Element& e) {
  double* dead = dead_ != nullptr ? dead_ + 2 * e.index + (e.arc ? 1 : 0) : nullptr;
  if (dead != nullptr && dead_at(*dead, r_)) {
    out_.clear();
    return out_;
  }
  clip_element(e);
  if (dead != nullptr && out_.empty() && r_ < *dead) *dead = r_;
  return out_;
}

void ElementClipper::clip_element(const Element& e) {
  e_ = &e;
  out_.clear();
  const int i = e.index;
  if (e.arc) {
    skip_[0] = ring_.prev(i);
    skip_[1] = i;
    skip_[2] = -1;
  } else {
    // A convex junction's neighbour edge is never closer than r to the
    // translated edge; at a reflex junction it cuts the edge's end off, which
    // is where the bisector bridge of the reflex vertex sits.
    skip_[0] = i;
    skip_[1] = ring_.convex[i] ? ring_.prev(i) : -1;
    skip_[2] = ring_.convex[ring_.next(i)] ? ring_.next(i) : -1;
  }
  if (!(e.length > 0)) return;
  ++stamp_;
  const int n = ring_.size();
  const Point m = e.at(0.5 * e.length);
  const double h = e.reach(0, e.length, m);
  locals_.clear();
  if (n <= 2 * kLocal + 1) {
    for (int j = 0; j < n; ++j) locals_.push_back(j);
  } else {
    for (int d = -kLocal; d <= kLocal; ++d) locals_.push_back(i + d < 0 ? i + d + n : i + d >= n ? i + d - n : i + d);
  }
  // Most elements lie deep inside the r-neighbourhood of P; one test on the
  // whole element drops them before any clipping, usually by an edge next to
  // it along the ring. (Not for the arcs: seen from its middle, a quarter
  // turn reaches too far for the test to ever succeed.)
  const double inner = r_ - h;
  const double inner2 = inner > 0 ? inner * inner : -1.0;
  const double reach2 = (r_ + h) * (r_ + h);
  near_.clear();
  for (const int j : locals_) {
    // The skipped edges neither block nor reject.
    if (j == skip_[0] || j == skip_[1] || j == skip_[2]) continue;
    const double d2 = ring_.edge_distance2(m, j);
    if (d2 < inner2) return;
    // Edges out of reach of the element cannot block it.
    if (d2 < reach2) near_.push_back(j);
  }
  // Then an edge whose stadium holds the whole element: a recent one, or
  // (for a translated edge) one from the tree. A quarter-turn arc is rarely
  // held by one edge, and a failed search costs more than its clip.
  EdgeTree::Cover cover;
  cover_of(0, e.length, cover);
  if (covers_ && recently_blocked(m, inner2, &cover)) return;
  if (!e.arc) {
    if (!covers_) {
      if (grid_ != nullptr ? grid_->any_within(m, inner) : tree_.any_within(m, inner)) return;
    } else {
      const int j = tree_.blocker(m, inner, cover);
      if (j >= 0) {
        blocked_recently(j);
        return;
      }
    }
  }
  // The local edges are clipped first and the tree search leaves them out
  // from then on.
  for (const int j : locals_) applied_[static_cast<std::size_t>(j)] = stamp_;
  if (free_.empty()) free_.resize(1);
  clip(0, e.length, {}, {}, near_, cover, free_[0]);
  if (n <= 2 * kLocal + 1) {
    for (const FreeInterval& f : free_[0]) emit(f);
    return;
  }
  for (std::size_t k = 0; k < free_[0].size(); ++k) {
    const FreeInterval f = free_[0][k];
    piece(f.s0, f.s1, f.left, f.right, 1);
  }
}

}  // namespace alphadecomp::conv
