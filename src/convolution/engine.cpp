// The paper's own bridge engine (Section 4.2): alpha-bridges from the
// alpha-convolution, independent of the medial-axis engine.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <memory>
#include <sstream>
#include <string>
#include <utility>

#include "alphadecomp/bridges.hpp"
#include "alphadecomp/convolution.hpp"
#include "alphadecomp/errors.hpp"
#include "convolution/edge_tree.hpp"
#include "convolution/elements.hpp"
#include "convolution/hole_root.hpp"
#include "convolution/pocket.hpp"

namespace alphadecomp {

namespace {

using conv::Cause;
using conv::Element;
using conv::LocalRing;
using conv::operator+;
using conv::operator-;
using conv::operator*;

// A third source this close to the alpha-circle (relative to r) makes its
// centre a medial-axis vertex.
constexpr double kTouchTolerance = 1e-9;

bool close(Point p, Point q, double tol) { return std::fabs(p.x - q.x) <= tol && std::fabs(p.y - q.y) <= tol; }

void require_alpha(double alpha) {
  if (!(alpha > 0) || !std::isfinite(alpha)) {
    std::ostringstream text;
    text << "alpha must be a positive finite number, got " << alpha;
    throw InputError(text.str());
  }
}

// A source of a bridge with its tangent point (local coordinates).
struct Touch {
  Source source;
  Point point;
};

Touch own_touch(const LocalRing& ring, const Element& e, Point x) {
  const int k = ring.boundary;
  if (e.arc) return {{Source::Kind::Vertex, k, e.index}, ring.v[e.index]};
  return {{Source::Kind::Edge, k, e.index}, closest_point_on_segment(x, ring.v[e.index], ring.v[ring.next(e.index)])};
}

// The other source. A crossing at the very end of an edge's stadium side is
// the end vertex's circle as well; the vertex is then the source.
Touch cause_touch(const LocalRing& ring, Cause c, Point x) {
  const int k = ring.boundary;
  if (c.kind == Cause::Kind::Vertex) return {{Source::Kind::Vertex, k, c.index}, ring.v[c.index]};
  const int j = c.index;
  const Point a = ring.v[j];
  const Point d = ring.v[ring.next(j)] - a;
  const double t = conv::dot(x - a, d) / conv::dot(d, d);
  if (t <= 0) return {{Source::Kind::Vertex, k, j}, a};
  if (t >= 1) return {{Source::Kind::Vertex, k, ring.next(j)}, ring.v[ring.next(j)]};
  return {{Source::Kind::Edge, k, j}, a + t * d};
}

struct BoundaryContext {
  const Shape& shape;
  const LocalRing& ring;
  const conv::LoopSums& sums;
  Point origin;
};

// Orders the two touches along the pocket: on the outer boundary the pocket
// loop is clockwise; in a hole it is the side without the root.
AlphaBridge make_bridge(const BoundaryContext& ctx, Point x, Touch t1, Touch t2) {
  const int n = ctx.ring.size();
  const int first = conv::pocket_first(t1.source, n);
  const int last = conv::pocket_last(t2.source);
  bool keep = true;
  if (ctx.ring.boundary == 0) {
    keep = 2 * ctx.sums.twice_area(t1.point, first, last, t2.point) < ctx.sums.twice_ring_area();
  } else {
    keep = !ctx.sums.contains_probe(t1.point, first, last, t2.point);
  }
  if (!keep) std::swap(t1, t2);
  auto user = [&](const Touch& t) {
    // Vertices come back exactly as stored.
    if (t.source.kind == Source::Kind::Vertex) {
      return ctx.shape.polygon.boundary(static_cast<std::size_t>(t.source.boundary))[static_cast<std::size_t>(t.source.index)];
    }
    return t.point + ctx.origin;
  };
  AlphaBridge b;
  b.center = x + ctx.origin;
  b.a = user(t1);
  b.b = user(t2);
  b.source_a = t1.source;
  b.source_b = t2.source;
  b.pocket = {ctx.ring.boundary, conv::pocket_first(t1.source, n), conv::pocket_last(t2.source)};
  return b;
}

void collect_element(const BoundaryContext& ctx, conv::ElementClipper& clipper, const Element& e,
                     std::vector<AlphaBridge>& out) {
  for (const conv::FreeInterval& f : clipper.free_intervals(e)) {
    for (const auto& [s, cause] : {std::pair{f.s0, f.left}, std::pair{f.s1, f.right}}) {
      if (cause.kind == Cause::Kind::None) continue;  // a junction with the next element
      const Point x = e.at(s);
      out.push_back(make_bridge(ctx, x, own_touch(ctx.ring, e, x), cause_touch(ctx.ring, cause, x)));
    }
  }
}

int vertex_sources(const AlphaBridge& b) {
  return (b.source_a.kind == Source::Kind::Vertex ? 1 : 0) + (b.source_b.kind == Source::Kind::Vertex ? 1 : 0);
}

// Every centre is found from both of its elements, and a centre whose
// tangent point is a vertex from both the vertex's arc and the edge's side.
// Keeps one bridge per (centre, a, b), preferring vertex sources.
std::vector<AlphaBridge> deduplicate(std::vector<AlphaBridge> raw, double tol) {
  std::sort(raw.begin(), raw.end(), [](const AlphaBridge& x, const AlphaBridge& y) {
    return x.center.x < y.center.x || (x.center.x == y.center.x && x.center.y < y.center.y);
  });
  std::vector<char> used(raw.size(), 0);
  std::vector<AlphaBridge> out;
  for (std::size_t i = 0; i < raw.size(); ++i) {
    if (used[i]) continue;
    std::size_t best = i;
    for (std::size_t j = i + 1; j < raw.size() && raw[j].center.x - raw[i].center.x <= tol; ++j) {
      if (used[j] || !close(raw[i].center, raw[j].center, tol)) continue;
      if (!close(raw[i].a, raw[j].a, tol) || !close(raw[i].b, raw[j].b, tol)) continue;
      used[j] = 1;
      const int vj = vertex_sources(raw[j]);
      const int vb = vertex_sources(raw[best]);
      if (vj > vb || (vj == vb && canonical_less(raw[j], raw[best]))) best = j;
    }
    // Both engines drop a bridge whose tangent points coincide: it closes off
    // no measurable pocket.
    if (!close(raw[best].a, raw[best].b, tol)) out.push_back(raw[best]);
  }
  return out;
}

int pocket_length(const AlphaBridge& b, int n) { return (b.pocket.last - b.pocket.first + n) % n; }

// The points where the alpha-circle at x touches the ring: more than two
// when x is a vertex of the medial axis at clearance exactly r.
// `near` and `out` are the caller's, so that one bridge after another reuses them.
void touches(const BoundaryContext& ctx, const conv::EdgeTree& tree, const conv::EdgeGrid& grid, Point x, double r,
             double tol, std::vector<int>& near, std::vector<Touch>& out) {
  near.clear();
  out.clear();
  if (grid.usable()) {
    grid.within(x, r * (1 + kTouchTolerance), near);
  } else {
    tree.within(x, r * (1 + kTouchTolerance), static_cast<std::size_t>(ctx.ring.size()), near);
  }
  for (const int j : near) {
    const Touch t = cause_touch(ctx.ring, {Cause::Kind::Edge, j}, x);
    if (t.source.kind == Source::Kind::Vertex) {
      // A vertex touches only if it is a local minimum of the distance along
      // the ring, i.e. the nearest point of both its edges; otherwise it is
      // merely the end of an edge whose own tangent point lies nearby.
      const int v = t.source.index;
      const int other = v == j ? ctx.ring.prev(v) : v;
      if (cause_touch(ctx.ring, {Cause::Kind::Edge, other}, x).source != t.source) continue;
    }
    const bool seen = std::any_of(out.begin(), out.end(), [&](const Touch& u) { return close(u.point, t.point, tol); });
    if (!seen) out.push_back(t);
  }
}

// A circle that touches three or more points is a medial-axis vertex at
// clearance r. All pairs of touch points are bridges then; like the medial
// engine, which counts a vertex on the edge towards the root, keep only the
// one whose pocket holds all the others (the bridge that persists as alpha
// grows past the vertex).
std::vector<AlphaBridge> resolve_vertices(const BoundaryContext& ctx, const conv::EdgeTree& tree,
                                          const conv::EdgeGrid& grid, std::vector<AlphaBridge> found, double r,
                                          double tol) {
  std::vector<AlphaBridge> out;
  std::vector<Point> resolved;
  const int n = ctx.ring.size();
  std::vector<int> near;
  std::vector<Touch> t;
  for (const AlphaBridge& b : found) {
    if (std::any_of(resolved.begin(), resolved.end(), [&](Point c) { return close(c, b.center, tol); })) continue;
    const Point x = b.center - ctx.origin;
    touches(ctx, tree, grid, x, r, tol, near, t);
    if (t.size() <= 2) {
      out.push_back(b);
      continue;
    }
    resolved.push_back(b.center);
    AlphaBridge best = b;
    bool have = false;
    for (std::size_t i = 0; i < t.size(); ++i) {
      for (std::size_t j = i + 1; j < t.size(); ++j) {
        const AlphaBridge c = make_bridge(ctx, x, t[i], t[j]);
        if (!have || pocket_length(c, n) > pocket_length(best, n) ||
            (pocket_length(c, n) == pocket_length(best, n) && canonical_less(c, best))) {
          best = c;
          have = true;
        }
      }
    }
    out.push_back(best);
  }
  return out;
}

}  // namespace

namespace {

bool same_bits(const void* a, const void* b, std::size_t bytes) { return std::memcmp(a, b, bytes) == 0; }

// One boundary's share of the work that does not depend on alpha: the ring in
// local coordinates, its edge tree, its loop sums and (for a hole) its root.
struct PreparedBoundary {
  PreparedBoundary(const Shape& shape, int k, Circle hole_root)
      : root(hole_root),
        ring(conv::make_local_ring(shape.polygon, k, shape.mec.center)),
        tree(ring),
        sums(ring.v, k > 0 ? root.center - shape.mec.center : Point{}) {}
  Circle root;
  LocalRing ring;
  conv::EdgeTree tree;
  conv::LoopSums sums;
  // conv::ElementClipper's dead radii: the smallest radius at which each
  // element was found wholly blocked by an earlier call. Callers sweep alpha
  // upwards (features() over its scales) or repeat one (the explorer), and
  // most elements are wholly blocked; each then costs O(1).
  std::vector<double> dead;
  // The clip grids of the last few radii (keyed by r, so a hit is the grid a
  // fresh build would give): a grid costs about a twentieth of an alpha, and
  // callers often repeat an alpha (the explorer, benchmarks).
  static constexpr std::size_t kGrids = 2;
  std::vector<std::pair<double, std::unique_ptr<conv::EdgeGrid>>> grids;
  const conv::EdgeGrid& grid(double r) {
    for (const auto& g : grids) {
      if (same_bits(&g.first, &r, sizeof(double))) return *g.second;
    }
    if (grids.size() == kGrids) grids.erase(grids.begin());
    grids.emplace_back(r, std::make_unique<conv::EdgeGrid>(conv::clip_grid(ring, r)));
    return *grids.back().second;
  }
};

struct Prepared {
  Shape shape;  // the copy it was built from
  std::vector<std::unique_ptr<PreparedBoundary>> boundaries;
};

// Bitwise, so that a hit gives exactly what a fresh build would.
bool same_shape(const Shape& a, const Shape& b) {
  if (!same_bits(&a.grid, &b.grid, sizeof(Grid)) || !same_bits(&a.mec, &b.mec, sizeof(Circle)) ||
      !same_bits(&a.diameter, &b.diameter, sizeof(double)) ||
      a.polygon.boundary_count() != b.polygon.boundary_count()) {
    return false;
  }
  for (std::size_t k = 0; k < a.polygon.boundary_count(); ++k) {
    const Ring& x = a.polygon.boundary(k);
    const Ring& y = b.polygon.boundary(k);
    if (x.size() != y.size() || !same_bits(x.data(), y.data(), x.size() * sizeof(Point))) return false;
  }
  return true;
}

// Callers ask for many alphas of one shape in a row (features() over its
// scales, the explorer's slider, the cross-checks), so each thread keeps the
// last shape's prepared boundaries. Checking the key costs one pass over the
// vertices, far less than the trees and the holes' Voronoi diagrams.
Prepared& prepared(const Shape& shape) {
  thread_local std::unique_ptr<Prepared> last;
  if (last != nullptr && same_shape(last->shape, shape)) return *last;
  last.reset();
  auto p = std::make_unique<Prepared>();
  p->shape = shape;
  for (std::size_t k = 0; k < shape.polygon.boundary_count(); ++k) {
    const Circle root = k > 0 ? conv::hole_root(shape, static_cast<int>(k)) : Circle{};
    p->boundaries.push_back(std::make_unique<PreparedBoundary>(shape, static_cast<int>(k), root));
  }
  last = std::move(p);
  return *last;
}

}  // namespace

std::vector<AlphaBridge> convolution_bridges(const Shape& shape, double alpha) {
  require_alpha(alpha);
  const double r = alpha * shape.diameter / 2;
  const Point origin = shape.mec.center;
  // Centres and tangent points closer than this are the same.
  const double tol = 1e-8 * shape.diameter;
  Prepared& prep = prepared(shape);
  std::vector<AlphaBridge> out;
  for (std::size_t k = 0; k < shape.polygon.boundary_count(); ++k) {
    PreparedBoundary& pb = *prep.boundaries[k];
    if (k > 0 && pb.root.radius < r) continue;  // no alpha-circle fits in this hole
    const LocalRing& ring = pb.ring;
    const BoundaryContext ctx{shape, ring, pb.sums, origin};
    // At small r the range queries go to a grid built for this r.
    const conv::EdgeGrid& grid = pb.grid(r);
    if (pb.dead.empty()) {
      pb.dead.assign(2 * static_cast<std::size_t>(ring.size()), std::numeric_limits<double>::infinity());
    }
    conv::ElementClipper clipper(ring, pb.tree, r, &grid, pb.dead.data());
    std::vector<AlphaBridge> raw;
    for (int i = 0; i < ring.size(); ++i) {
      collect_element(ctx, clipper, conv::edge_element(ring, i, r), raw);
      if (ring.convex[i]) collect_element(ctx, clipper, conv::arc_element(ring, i, r), raw);
    }
    for (AlphaBridge& b : resolve_vertices(ctx, pb.tree, grid, deduplicate(std::move(raw), tol), r, tol)) {
      out.push_back(std::move(b));
    }
  }
  std::sort(out.begin(), out.end(), canonical_less);
  return out;
}

std::vector<ConvolutionElement> convolution(const Shape& shape, double alpha) {
  require_alpha(alpha);
  const double r = alpha * shape.diameter / 2;
  std::vector<ConvolutionElement> out;
  for (std::size_t k = 0; k < shape.polygon.boundary_count(); ++k) {
    const LocalRing ring = conv::make_local_ring(shape.polygon, static_cast<int>(k), Point{});
    for (int i = 0; i < ring.size(); ++i) {
      const Point n0 = ring.normal[ring.prev(i)];
      const Point n1 = ring.normal[i];
      ConvolutionElement arc;
      arc.kind = ConvolutionElement::Kind::Arc;
      arc.center = ring.v[i];
      arc.radius = r;
      arc.angle_from = std::atan2(n0.y, n0.x);
      arc.angle_to = arc.angle_from + std::atan2(conv::cross(n0, n1), conv::dot(n0, n1));
      arc.p = ring.v[i] + r * n0;
      arc.q = ring.v[i] + r * n1;
      arc.boundary = static_cast<int>(k);
      arc.index = i;
      out.push_back(arc);
      ConvolutionElement seg;
      seg.kind = ConvolutionElement::Kind::Segment;
      seg.p = arc.q;
      seg.q = ring.v[ring.next(i)] + r * n1;
      seg.radius = r;
      seg.boundary = static_cast<int>(k);
      seg.index = i;
      out.push_back(seg);
    }
  }
  return out;
}

}  // namespace alphadecomp
