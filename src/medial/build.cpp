// Builds the exterior medial axis (Section 4.2, Lemma 4.5) from Boost.Polygon's
// segment Voronoi diagram of every boundary edge, on the integer grid. This is
// the only file that sees Boost.Polygon (with circle_events.hpp, its builder's
// circle events).
#include <boost/polygon/voronoi.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <vector>

#include "alphadecomp/errors.hpp"
#include "geometry/exact.hpp"
#include "medial/axis.hpp"
#include "medial/circle_events.hpp"

namespace alphadecomp {

void MedialAxisDeleter::operator()(MedialAxis* m) const { delete m; }


namespace {

namespace bp = boost::polygon;
using CoordinateTraits = bp::detail::voronoi_ctype_traits<int>;
// Circle events in a local frame (circle_events.hpp): same diagram, far fewer
// multi-precision fallbacks.
using VoronoiBuilder = bp::voronoi_builder<int, CoordinateTraits, medial::LocalFramePredicates<CoordinateTraits>>;
using Diagram = bp::voronoi_diagram<double>;
using VEdge = Diagram::edge_type;
using VCell = Diagram::cell_type;
using VVertex = Diagram::vertex_type;
using medial::AxisEdge;
using medial::SiteRef;

constexpr double kInf = std::numeric_limits<double>::infinity();

enum Side : std::uint8_t { kUnknown = 0, kExterior = 1, kInterior = 2 };

class DisjointSets {
 public:
  explicit DisjointSets(std::size_t n) : parent_(n) { std::iota(parent_.begin(), parent_.end(), std::size_t{0}); }
  std::size_t find(std::size_t x) {
    while (parent_[x] != x) x = parent_[x] = parent_[parent_[x]];
    return x;
  }
  void unite(std::size_t a, std::size_t b) {
    a = find(a);
    b = find(b);
    if (a != b) parent_[std::max(a, b)] = std::min(a, b);
  }

 private:
  std::vector<std::size_t> parent_;
};

class Builder {
 public:
  Builder(const Shape& shape, MedialAxis& axis) : shape_(shape), axis_(axis) {}

  void run() {
    load_rings();
    feed_builder();
    name_cells();
    classify_sides();
    collect_exterior_edges();
    orient_from_infinity();
    orient_remaining_components();
    fill_geometry();
    build_index();
  }

 private:
  // ------------------------------------------------------------ input
  void load_rings() { frame_ = medial::load_rings(shape_, axis_.rings); }

  void feed_builder() {
    VoronoiBuilder builder;
    for (std::size_t k = 0; k < axis_.rings.size(); ++k) {
      const auto& g = axis_.rings[k];
      const int n = static_cast<int>(g.size());
      for (int i = 0; i < n; ++i) {
        const IPoint& a = g[i];
        const IPoint& b = g[(i + 1) % n];
        builder.insert_segment(frame_.boost_x(a), frame_.boost_y(a), frame_.boost_x(b), frame_.boost_y(b));
        segment_site_.push_back({static_cast<int>(k), i, false});
      }
    }
    builder.construct(&vd_);
  }

  double grid_x(const VVertex& v) const { return frame_.grid_x(v.x()); }
  double grid_y(const VVertex& v) const { return frame_.grid_y(v.y()); }

  // ------------------------------------------------------------ indexing
  std::size_t id(const VEdge* e) const { return static_cast<std::size_t>(e - vd_.edges().data()); }
  std::size_t id(const VCell* c) const { return static_cast<std::size_t>(c - vd_.cells().data()); }
  std::size_t id(const VVertex* v) const { return static_cast<std::size_t>(v - vd_.vertices().data()); }
  const SiteRef& site(const VCell* c) const { return cell_site_[id(c)]; }
  int ring_size(int k) const { return static_cast<int>(axis_.rings[k].size()); }
  const IPoint& vertex(int k, int i) const { return axis_.rings[k][i]; }

  // A left turn, as the interior lies to the left of every boundary.
  bool convex(int k, int i) const {
    const int n = ring_size(k);
    return exact::orient(vertex(k, (i + n - 1) % n), vertex(k, i), vertex(k, (i + 1) % n)) > 0;
  }

  // The vertex shared by two segment sites, or -1 if they are not adjacent.
  int shared_vertex(const SiteRef& a, const SiteRef& b) const {
    if (a.boundary != b.boundary) return -1;
    const int n = ring_size(a.boundary);
    if ((a.index + 1) % n == b.index) return b.index;
    if ((b.index + 1) % n == a.index) return a.index;
    return -1;
  }

  void name_cells() {
    cell_site_.resize(vd_.cells().size());
    for (const VCell& c : vd_.cells()) {
      SiteRef s = segment_site_[c.source_index()];
      if (c.contains_point()) {
        s.point = true;
        if (c.source_category() == bp::SOURCE_CATEGORY_SEGMENT_END_POINT) s.index = (s.index + 1) % ring_size(s.boundary);
      }
      cell_site_[id(&c)] = s;
    }
  }

  // ------------------------------------------------------------ sides
  // A Voronoi vertex lies on the boundary of P exactly when it is a vertex p of
  // P: then (and only then) its cells include p and both edges at p, because a
  // point at positive distance equidistant from p and both edges at p would
  // have its foot at p on two non-parallel edges.
  bool on_polygon_vertex(const VVertex& v) const {
    scratch_.clear();
    const VEdge* e = v.incident_edge();
    do {
      scratch_.push_back(site(e->cell()));
      e = e->rot_next();
    } while (e != v.incident_edge());
    for (const SiteRef& p : scratch_) {
      if (!p.point) continue;
      const int n = ring_size(p.boundary);
      bool before = false, after = false;
      for (const SiteRef& s : scratch_) {
        if (s.point || s.boundary != p.boundary) continue;
        before = before || s.index == (p.index + n - 1) % n;
        after = after || s.index == p.index;
      }
      if (before && after) return true;
    }
    return false;
  }

  // The side an edge's own sites prove, or kUnknown. A point site p's cell lies
  // in the wedge at p where the angle exceeds pi, which is outside P iff p is
  // convex; two adjacent edges share a bisector only on the side where their
  // angle is below pi, which is outside P iff their common vertex is reflex.
  Side proven_side(const VEdge& e) const {
    if (e.is_infinite()) return kExterior;
    const SiteRef& a = site(e.cell());
    const SiteRef& b = site(e.twin()->cell());
    if (a.point) return convex(a.boundary, a.index) ? kExterior : kInterior;
    if (b.point) return convex(b.boundary, b.index) ? kExterior : kInterior;
    const int v = shared_vertex(a, b);
    if (v >= 0) return convex(a.boundary, v) ? kInterior : kExterior;
    return kUnknown;
  }

  // Voronoi edges cross the boundary of P only at its vertices, so all edges
  // meeting at any other Voronoi vertex lie on one side. Connected classes
  // inherit the side proven exactly by any member; no floating-point test.
  void classify_sides() {
    const auto& edges = vd_.edges();
    DisjointSets sets(edges.size());
    for (std::size_t i = 0; i < edges.size(); i += 2) sets.unite(i, i + 1);
    for (const VVertex& v : vd_.vertices()) {
      if (on_polygon_vertex(v)) continue;
      const VEdge* first = v.incident_edge();
      for (const VEdge* e = first->rot_next(); e != first; e = e->rot_next()) sets.unite(id(first), id(e));
    }
    std::vector<Side> side(edges.size(), kUnknown);
    for (std::size_t i = 0; i < edges.size(); i += 2) {
      const Side s = proven_side(edges[i]);
      if (s == kUnknown) continue;
      Side& root = side[sets.find(i)];
      if (root != kUnknown && root != s)
        throw GeometryError("medial axis: Voronoi edges on both sides of P meet; is P simple?");
      root = s;
    }
    edge_side_.resize(edges.size() / 2);
    for (std::size_t i = 0; i < edges.size(); i += 2) {
      edge_side_[i / 2] = side[sets.find(i)];
      if (edge_side_[i / 2] == kUnknown) throw GeometryError("medial axis: Voronoi edge of unknown side");
    }
  }

  // ------------------------------------------------------------ the axis graph
  int axis_vertex(const VVertex* v) {
    if (v->color() != 0) return static_cast<int>(v->color()) - 1;
    const int n = static_cast<int>(vertex_ptr_.size());
    v->color(static_cast<std::size_t>(n) + 1);
    vertex_ptr_.push_back(v);
    axis_.vertex_clearance.push_back(
        medial::site_distance(axis_.rings, site(v->incident_edge()->cell()), grid_x(*v), grid_y(*v)));
    axis_.vertex_parent.push_back(-1);
    vertex_done_.push_back(0);
    return n;
  }

  // The medial axis of the complement is the primary part of the diagram there.
  void collect_exterior_edges() {
    const auto& edges = vd_.edges();
    for (std::size_t i = 0; i < edges.size(); i += 2) {
      const VEdge& e = edges[i];
      if (!e.is_primary() || edge_side_[i / 2] != kExterior) continue;
      if (site(e.cell()).boundary != site(e.twin()->cell()).boundary)
        throw GeometryError("medial axis: exterior Voronoi edge between two boundaries; is P simple?");
      const std::size_t a = axis_half_.size();
      e.color(a + 1);
      e.twin()->color(a + 1);
      axis_half_.push_back(nullptr);
      undirected_.push_back(&e);
      if (e.vertex0()) axis_vertex(e.vertex0());
      if (e.vertex1()) axis_vertex(e.vertex1());
    }
  }

  static int axis_edge_of(const VEdge* e) { return static_cast<int>(e->color()) - 1; }

  // Directs every undirected axis edge reachable from vertex `start` away from
  // it. The axis of each complement component is a tree (with infinity as one
  // node for the outside), so this is a plain search.
  void orient_from(int start) {
    std::vector<int> stack{start};
    vertex_done_[start] = 1;
    while (!stack.empty()) {
      const int v = stack.back();
      stack.pop_back();
      const VEdge* first = vertex_ptr_[v]->incident_edge();
      const VEdge* e = first;
      do {
        const int a = axis_edge_of(e);
        if (a >= 0 && axis_half_[a] == nullptr) {
          axis_half_[a] = e;
          if (e->vertex1()) {
            const int w = axis_vertex(e->vertex1());
            if (!vertex_done_[w]) {
              vertex_done_[w] = 1;
              axis_.vertex_parent[w] = a;
              stack.push_back(w);
            }
          }
        }
        e = e->rot_next();
      } while (e != first);
    }
  }

  // The outside of the outer boundary is rooted at infinity: its infinite
  // edges start there.
  void orient_from_infinity() {
    for (std::size_t a = 0; a < undirected_.size(); ++a) {
      const VEdge* e = undirected_[a];
      if (e->is_finite()) continue;
      if (!e->vertex0() && !e->vertex1()) throw GeometryError("medial axis: Voronoi edge without vertices");
      const VEdge* half = e->vertex0() ? e->twin() : e;
      axis_half_[a] = half;
      const int w = axis_vertex(half->vertex1());
      if (!vertex_done_[w]) {
        vertex_done_[w] = 1;
        axis_.vertex_parent[w] = static_cast<int>(a);
        orient_from(w);
      }
    }
  }

  // Each hole's axis is rooted at its vertex of largest clearance, the centre
  // of the hole's largest empty circle (ties: smallest x, then y). A component
  // of the outside not reached from infinity would be rooted the same way.
  void orient_remaining_components() {
    for (std::size_t a = 0; a < undirected_.size(); ++a) {
      if (axis_half_[a] != nullptr) continue;
      const int root = largest_clearance_vertex(static_cast<int>(a));
      orient_from(root);
    }
  }

  int largest_clearance_vertex(int seed) {
    // Components are disjoint, so one set of marks serves every call.
    std::vector<char>& seen_edge = seen_edge_;
    seen_edge.resize(undirected_.size(), 0);
    std::vector<int> stack{seed};
    seen_edge[seed] = 1;
    int best = -1;
    auto consider = [&](const VVertex* p) {
      if (!p) return;
      const int v = axis_vertex(p);
      if (best < 0) {
        best = v;
        return;
      }
      const double cv = axis_.vertex_clearance[v], cb = axis_.vertex_clearance[best];
      const VVertex* b = vertex_ptr_[best];
      if (cv > cb || (cv == cb && (p->x() < b->x() || (p->x() == b->x() && p->y() < b->y())))) best = v;
    };
    while (!stack.empty()) {
      const VEdge* e = undirected_[stack.back()];
      stack.pop_back();
      consider(e->vertex0());
      consider(e->vertex1());
      for (const VVertex* p : {e->vertex0(), e->vertex1()}) {
        if (!p) continue;
        const VEdge* f = p->incident_edge();
        do {
          const int b = axis_edge_of(f);
          if (b >= 0 && !seen_edge[b] && axis_half_[b] == nullptr) {
            seen_edge[b] = 1;
            stack.push_back(b);
          }
          f = f->rot_next();
        } while (f != p->incident_edge());
      }
    }
    return best;
  }

  // ------------------------------------------------------------ closed forms
  void fill_geometry() {
    axis_.edges.resize(axis_half_.size());
    for (std::size_t a = 0; a < axis_half_.size(); ++a) {
      const VEdge& e = *axis_half_[a];
      AxisEdge& out = axis_.edges[a];
      out.root_vertex = e.vertex0() ? axis_vertex(e.vertex0()) : -1;
      out.leaf_vertex = e.vertex1() ? axis_vertex(e.vertex1()) : -1;
      medial::EdgeEnds ends;
      ends.left = site(e.cell());
      ends.right = site(e.twin()->cell());
      if (e.vertex0()) {
        ends.has_start = true;
        ends.x0 = grid_x(*e.vertex0());
        ends.y0 = grid_y(*e.vertex0());
      }
      if (e.vertex1()) {
        ends.has_end = true;
        ends.x1 = grid_x(*e.vertex1());
        ends.y1 = grid_y(*e.vertex1());
      }
      medial::fill_edge(axis_.rings, ends, out);
    }
  }

  void build_index() {
    std::vector<medial::IntervalIndex::Interval> ranges;
    ranges.reserve(axis_.edges.size());
    for (const AxisEdge& e : axis_.edges) {
      // Widened so that only the closed forms decide membership.
      const double slack = 1e-12 * (1 + std::abs(e.cmax == kInf ? e.cmin : e.cmax));
      ranges.push_back({e.cmin - slack, e.cmax + slack});
    }
    axis_.index.build(ranges);
  }

  const Shape& shape_;
  MedialAxis& axis_;
  medial::Frame frame_;
  std::vector<SiteRef> segment_site_;
  Diagram vd_;
  std::vector<SiteRef> cell_site_;
  std::vector<Side> edge_side_;  // per twin pair
  mutable std::vector<SiteRef> scratch_;
  std::vector<const VEdge*> undirected_;  // per axis edge: one of its half-edges
  std::vector<const VEdge*> axis_half_;   // per axis edge: the half-edge directed away from the root
  std::vector<const VVertex*> vertex_ptr_;
  std::vector<char> vertex_done_;
  std::vector<char> seen_edge_;
};

}  // namespace

MedialAxisPtr medial_axis(const Shape& shape) {
  if (shape.polygon.outer.size() < 3) throw InputError("polygon has fewer than 3 vertices");
  if (!(shape.diameter > 0)) throw InputError("polygon has zero diameter");
  MedialAxisPtr axis(new MedialAxis);
  axis->polygon = shape.polygon;
  axis->grid = shape.grid;
  axis->diameter = shape.diameter;
  Builder(shape, *axis).run();
  return axis;
}

double axis_diameter(const MedialAxis& axis) { return axis.diameter; }

}  // namespace alphadecomp
