// Alpha queries on the exterior medial axis: the points of clearance
// r = alpha * D / 2 are exactly the centres of the alpha-bridges (Lemma 4.5).
#include <algorithm>
#include <cmath>
#include <vector>

#include "alphadecomp/errors.hpp"
#include "medial/axis.hpp"
#include "medial/query.hpp"

namespace alphadecomp {

namespace medial {

double grid_radius(double diameter, const Grid& grid, double alpha) {
  if (!std::isfinite(alpha) || alpha <= 0) throw InputError("alpha must be a positive number");
  return alpha * diameter / 2 * grid.scale;
}

namespace {

// on_edge() with the ends decided up to rounding: a solution within a
// billionth of r of an end vertex is at that vertex, so it is excluded at the
// root end and kept at the leaf end. Pixel data puts axis vertices at exactly
// the query clearance surprisingly often (r^2 is rational for alpha = 0.1,
// 0.2, 0.5, 1 when D^2 is an integer), and without this the rounding of t can
// report one bridge from two edges (beetle-5, alpha = 0.1).
bool on_edge_at(const AxisEdge& e, double t, double r) {
  const double tol = 1e-9 * r;
  if (std::isfinite(e.t_root) && std::abs(t - e.t_root) <= tol) return false;
  if (std::isfinite(e.t_leaf) && std::abs(t - e.t_leaf) <= tol) return true;
  return medial::on_edge(e, t);
}

}  // namespace

int solve(const AxisEdge& e, double r, Root roots[2]) {
  double disc = 0;
  switch (e.arc) {
    case Arc::PointPoint: disc = r * r - e.h * e.h; break;
    case Arc::PointSegment: disc = 2 * e.h * r - e.h * e.h; break;
    case Arc::SegmentSegment: {
      if (e.slope == 0) return 0;  // constant clearance: a continuum exactly at c0, none otherwise
      const double s = (r - e.c0) / e.slope;
      if (!on_edge_at(e, s, r)) return 0;
      roots[0] = {s, 0};
      return 1;
    }
  }
  if (disc < 0) return 0;
  const double tau = std::sqrt(disc);
  int n = 0;
  if (on_edge_at(e, -tau, r)) roots[n++] = {-tau, 0};
  if (tau > 0 && on_edge_at(e, tau, r)) roots[n++] = {tau, 1};
  return n;
}

namespace {

void crossings_at(const MedialAxis& axis, double r, std::vector<Crossing>& out) {
  std::vector<int> hits;
  axis.index.stab(r, hits);
  std::sort(hits.begin(), hits.end());
  for (int id : hits) {
    const AxisEdge& e = axis.edges[id];
    Root roots[2];
    const int n = solve(e, r, roots);
    for (int i = 0; i < n; ++i) out.push_back({id, roots[i].which, roots[i].t});
  }
}

Point to_user(const Grid& g, double x, double y) { return {g.origin_x + x / g.scale, g.origin_y + y / g.scale}; }

// The tangent point on one site and the source it names: a segment site whose
// closest point is an endpoint names that vertex.
void tangent(const BridgeContext& axis, const SiteRef& s, double x, double y, Point& at, Source& source) {
  const Ring& ring = axis.polygon.boundary(static_cast<std::size_t>(s.boundary));
  const int n = static_cast<int>(ring.size());
  source.boundary = s.boundary;
  if (s.point) {
    source.kind = Source::Kind::Vertex;
    source.index = s.index;
    at = ring[s.index];
    return;
  }
  const auto& g = axis.rings[s.boundary];
  const int j = (s.index + 1) % n;
  const double ax = static_cast<double>(g[s.index].x), ay = static_cast<double>(g[s.index].y);
  const double dx = static_cast<double>(g[j].x) - ax, dy = static_cast<double>(g[j].y) - ay;
  const double lambda = ((x - ax) * dx + (y - ay) * dy) / (dx * dx + dy * dy);
  if (lambda <= 0 || lambda >= 1) {
    source.kind = Source::Kind::Vertex;
    source.index = lambda <= 0 ? s.index : j;
    at = ring[source.index];
    return;
  }
  source.kind = Source::Kind::Edge;
  source.index = s.index;
  at = to_user(axis.grid, ax + lambda * dx, ay + lambda * dy);
}

}  // namespace

AlphaBridge make_bridge(const BridgeContext& axis, const AxisEdge& e, double t) {
  double x = 0, y = 0;
  position_at(e, t, x, y);
  AlphaBridge b;
  b.center = to_user(axis.grid, x, y);
  tangent(axis, e.left, x, y, b.a, b.source_a);
  tangent(axis, e.right, x, y, b.b, b.source_b);
  const int n = static_cast<int>(axis.rings[e.left.boundary].size());
  b.pocket.boundary = e.left.boundary;
  b.pocket.first = b.source_a.kind == Source::Kind::Vertex ? b.source_a.index : (b.source_a.index + 1) % n;
  b.pocket.last = b.source_b.index;
  return b;
}

std::vector<int> canonical_order(double diameter, std::vector<AlphaBridge>& made) {
  // Both engines drop a bridge whose tangent points coincide to 1e-8 D in x
  // and y (a nearly flat reflex vertex): it closes off no measurable pocket.
  const double degenerate = 1e-8 * diameter;
  std::vector<int> order;
  order.reserve(made.size());
  for (std::size_t i = 0; i < made.size(); ++i) {
    const AlphaBridge& b = made[i];
    if (std::abs(b.a.x - b.b.x) <= degenerate && std::abs(b.a.y - b.b.y) <= degenerate) continue;
    order.push_back(static_cast<int>(i));
  }
  std::sort(order.begin(), order.end(), [&](int i, int j) { return canonical_less(made[i], made[j]); });
  return order;
}

namespace {

// Bridges at alpha in canonical order, with the crossing each came from.
void sorted_bridges(const MedialAxis& axis, double alpha, std::vector<AlphaBridge>& bridges,
                    std::vector<Crossing>& crossings) {
  std::vector<Crossing> raw;
  crossings_at(axis, grid_radius(axis.diameter, axis.grid, alpha), raw);
  const BridgeContext context{axis.polygon, axis.rings, axis.grid};
  std::vector<AlphaBridge> made;
  made.reserve(raw.size());
  for (const Crossing& c : raw) made.push_back(make_bridge(context, axis.edges[c.edge], c.t));
  bridges.clear();
  crossings.clear();
  for (int i : canonical_order(axis.diameter, made)) {
    bridges.push_back(made[i]);
    crossings.push_back(raw[i]);
  }
}

// True if parameter s lies strictly between x's parameter and the root end.
bool towards_root(const AxisEdge& e, double from, double s) {
  return e.t_root < e.t_leaf ? s < from : s > from;
}

}  // namespace

}  // namespace medial

using medial::Arc;
using medial::AxisEdge;
using medial::Crossing;
using medial::Root;

std::vector<AlphaBridge> bridges(const MedialAxis& axis, double alpha) {
  std::vector<AlphaBridge> out;
  std::vector<Crossing> crossings;
  medial::sorted_bridges(axis, alpha, out, crossings);
  return out;
}

std::vector<double> critical_alphas(const MedialAxis& axis, double lo, double hi) {
  const double to_alpha = 2 / (axis.diameter * axis.grid.scale);
  std::vector<double> out;
  auto add = [&](double clearance) {
    const double a = clearance * to_alpha;
    if (a >= lo && a <= hi) out.push_back(a);
  };
  for (double c : axis.vertex_clearance) add(c);
  for (const AxisEdge& e : axis.edges) {
    if (e.arc == Arc::SegmentSegment) continue;
    const double t0 = std::min(e.t_root, e.t_leaf), t1 = std::max(e.t_root, e.t_leaf);
    if (t0 < 0 && 0 < t1) add(medial::clearance_at(e, 0));
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

std::vector<std::vector<int>> enclosing_bridges(const MedialAxis& axis, double alpha, double alpha2) {
  if (!(alpha2 > alpha)) throw InputError("enclosing_bridges needs alpha2 > alpha");
  std::vector<AlphaBridge> low, high;
  std::vector<Crossing> low_x, high_x;
  medial::sorted_bridges(axis, alpha, low, low_x);
  medial::sorted_bridges(axis, alpha2, high, high_x);
  std::vector<int> slot(2 * axis.edges.size(), -1);
  for (std::size_t i = 0; i < high_x.size(); ++i)
    slot[2 * static_cast<std::size_t>(high_x[i].edge) + static_cast<std::size_t>(high_x[i].which)] = static_cast<int>(i);

  const double r2 = medial::grid_radius(axis.diameter, axis.grid, alpha2);
  std::vector<std::vector<int>> out(low.size());
  for (std::size_t i = 0; i < low_x.size(); ++i) {
    // Every axis point between x and the root closes off a pocket that
    // contains x's (the subtree below it holds x's), so walk up the tree.
    int edge = low_x[i].edge;
    bool first_edge = true;
    while (edge >= 0) {
      const AxisEdge& e = axis.edges[edge];
      Root roots[2];
      const int n = solve(e, r2, roots);
      // Nearest to x first: descending t when t grows towards the leaf.
      const bool down = e.t_root < e.t_leaf;
      for (int k = 0; k < n; ++k) {
        const Root& root = roots[down ? n - 1 - k : k];
        if (first_edge && !medial::towards_root(e, low_x[i].t, root.t)) continue;
        const int s = slot[2 * static_cast<std::size_t>(edge) + static_cast<std::size_t>(root.which)];
        if (s >= 0) out[i].push_back(s);
      }
      first_edge = false;
      edge = e.root_vertex < 0 ? -1 : axis.vertex_parent[e.root_vertex];
    }
  }
  return out;
}

}  // namespace alphadecomp
