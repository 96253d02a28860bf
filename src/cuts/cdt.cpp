// The constrained Delaunay triangulation of P~ (the only file that includes
// CGAL's triangulation): its diagonals are the potential cuts of Section 5.1.
// Also the one of P itself, as plain arrays, for the visibility walk of the
// part cuts (cuts/visibility.cpp).
#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Constrained_triangulation_face_base_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Spatial_sort_traits_adapter_2.h>
#include <CGAL/property_map.h>
#include <CGAL/spatial_sort.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <algorithm>
#include <cmath>
#include <deque>
#include <map>
#include <numeric>
#include <optional>
#include <tuple>

#include "alphadecomp/cuts.hpp"
#include "alphadecomp/errors.hpp"
#include "cuts/internal.hpp"

namespace alphadecomp {
namespace {

using K = CGAL::Epick;
// id indexes the P~ vertex list; -1 marks a vertex CGAL added where two
// constraints cross (P~ need not be simple even though P is).
struct VertexInfo {
  int id = -1;
};
struct FaceInfo {
  int nesting = -1;
  int index = -1;  // position in CocircularClusters' union-find
  [[nodiscard]] bool in_domain() const { return nesting % 2 == 1; }
};
using Vb = CGAL::Triangulation_vertex_base_with_info_2<VertexInfo, K>;
using Fbi = CGAL::Triangulation_face_base_with_info_2<FaceInfo, K>;
using Fb = CGAL::Constrained_triangulation_face_base_2<K, Fbi>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
using CDT = CGAL::Constrained_Delaunay_triangulation_2<K, Tds, CGAL::Exact_predicates_tag>;

// Flood fill from the infinite face: crossing a constraint raises the nesting
// level, so odd levels are inside P~ (the usual CGAL domain marking).
void mark_domains(CDT& cdt) {
  for (auto f : cdt.all_face_handles()) f->info().nesting = -1;
  std::deque<std::pair<CDT::Face_handle, int>> seeds = {{cdt.infinite_face(), 0}};
  while (!seeds.empty()) {
    auto [start, level] = seeds.front();
    seeds.pop_front();
    if (start->info().nesting != -1) continue;
    std::deque<CDT::Face_handle> queue = {start};
    while (!queue.empty()) {
      CDT::Face_handle f = queue.front();
      queue.pop_front();
      if (f->info().nesting != -1) continue;
      f->info().nesting = level;
      for (int i = 0; i < 3; ++i) {
        CDT::Face_handle n = f->neighbor(i);
        if (n->info().nesting != -1) continue;
        if (cdt.is_constrained({f, i}))
          seeds.emplace_back(n, level + 1);
        else
          queue.push_back(n);
      }
    }
  }
}

// Four cocircular vertices (a rectangle or an isosceles trapezoid of grid
// points, common on pixel outlines) have two Delaunay diagonals, and CGAL
// keeps the one its insertion order leads to, so a mirrored shape would get
// the other. Such ties are settled by geometry instead: the in-domain faces
// joined across unconstrained edges whose four vertices are cocircular form
// convex polygons inscribed in one circle ("clusters"), and each cluster is
// triangulated greedily, its shortest chords first; chords of equal length
// by the distance of their nearer end from P's centroid, then of their farther
// end. Every isometry of the plane maps that triangulation onto its own.
class CocircularClusters {
 public:
  explicit CocircularClusters(const CDT& cdt) {
    int n = 0;
    for (auto f : cdt.all_face_handles()) f->info().index = n++;
    parent_.resize(static_cast<std::size_t>(n));
    std::iota(parent_.begin(), parent_.end(), 0);
    for (auto e : cdt.finite_edges())
      if (tied(cdt, e)) unite(e.first->info().index, e.first->neighbor(e.second)->info().index);
  }

  // An unconstrained edge between two in-domain faces whose vertices are cocircular.
  static bool tied(const CDT& cdt, const CDT::Edge& e) {
    if (cdt.is_constrained(e)) return false;
    const CDT::Face_handle f = e.first;
    const CDT::Face_handle g = f->neighbor(e.second);
    if (cdt.is_infinite(f) || cdt.is_infinite(g) || !f->info().in_domain() || !g->info().in_domain()) return false;
    return cdt.side_of_oriented_circle(f, g->vertex(g->index(f))->point()) == CGAL::ON_ORIENTED_BOUNDARY;
  }

  int root(CDT::Face_handle f) { return find(f->info().index); }

 private:
  int find(int i) {
    auto at = [&](int j) -> int& { return parent_[static_cast<std::size_t>(j)]; };
    while (at(i) != i) i = at(i) = at(at(i));
    return i;
  }
  void unite(int a, int b) { parent_[static_cast<std::size_t>(find(a))] = find(b); }

  std::vector<int> parent_;
};

// The cluster's vertices in counter-clockwise order, from its boundary edges:
// the face edges whose other side is not in the cluster.
std::vector<CDT::Vertex_handle> cluster_ring(const std::vector<CDT::Face_handle>& faces, CocircularClusters& clusters,
                                             int root) {
  std::map<CDT::Vertex_handle, CDT::Vertex_handle> next;
  for (auto f : faces)
    for (int i = 0; i < 3; ++i)
      if (clusters.root(f->neighbor(i)) != root) next[f->vertex(CDT::ccw(i))] = f->vertex(CDT::cw(i));
  std::vector<CDT::Vertex_handle> ring;
  if (next.empty()) return ring;
  CDT::Vertex_handle v = next.begin()->first;
  do {
    ring.push_back(v);
    v = next.at(v);
  } while (v != ring.front() && ring.size() <= next.size());
  return ring;
}

// Above this many vertices (only a hand-made polygon has so many on one
// circle) a cluster is fanned from its vertex nearest the centroid instead:
// the greedy triangulation looks at all k^2 chords.
constexpr std::size_t kGreedyClusterLimit = 64;

// The cluster's triangulation, as pairs of positions in `ring`: greedy by
// the key above; the P~ vertex order only decides for a symmetric P.
std::vector<std::pair<int, int>> canonical_chords(const std::vector<CDT::Vertex_handle>& ring, Point centroid) {
  const int k = static_cast<int>(ring.size());
  std::vector<double> radius;
  for (const auto& v : ring) radius.push_back(std::hypot(v->point().x() - centroid.x, v->point().y() - centroid.y));
  auto id = [&](int i) { return ring[static_cast<std::size_t>(i)]->info().id; };
  std::vector<std::pair<int, int>> out;
  if (ring.size() > kGreedyClusterLimit) {
    int apex = 0;
    for (int i = 1; i < k; ++i)
      if (std::pair(radius[i], id(i)) < std::pair(radius[apex], id(apex))) apex = i;
    for (int d = 2; d < k - 1; ++d) out.emplace_back(apex, (apex + d) % k);
    return out;
  }
  struct Chord {
    double length2;  // exact: grid integers
    double near, far;
    int lo_id, hi_id;
    int i, j;
  };
  std::vector<Chord> chords;
  for (int i = 0; i < k; ++i)
    for (int j = i + 2; j < k; ++j) {
      if (i == 0 && j == k - 1) continue;
      const double length2 = CGAL::squared_distance(ring[static_cast<std::size_t>(i)]->point(), ring[static_cast<std::size_t>(j)]->point());
      chords.push_back({length2, std::min(radius[i], radius[j]), std::max(radius[i], radius[j]),
                        std::min(id(i), id(j)), std::max(id(i), id(j)), i, j});
    }
  std::sort(chords.begin(), chords.end(), [](const Chord& a, const Chord& b) {
    return std::tie(a.length2, a.near, a.far, a.lo_id, a.hi_id) < std::tie(b.length2, b.near, b.far, b.lo_id, b.hi_id);
  });
  // Chords of a convex polygon cross when exactly one end of one lies strictly between the ends of the other.
  auto crosses = [](std::pair<int, int> a, const Chord& c) {
    const bool in_i = a.first < c.i && c.i < a.second;
    const bool in_j = a.first < c.j && c.j < a.second;
    return c.i != a.first && c.i != a.second && c.j != a.first && c.j != a.second && in_i != in_j;
  };
  for (const Chord& c : chords) {
    if (std::none_of(out.begin(), out.end(), [&](const auto& o) { return crosses(o, c); })) out.emplace_back(c.i, c.j);
    if (static_cast<int>(out.size()) == k - 3) break;
  }
  return out;
}

}  // namespace

std::vector<VertexPair> cdt_diagonals(const Shape& shape, const SimplifiedPolygon& simplified) {
  std::vector<VertexRef> refs;
  CDT cdt;
  // Each point is located from a face of the vertex inserted before it, its
  // neighbour along the ring: CGAL's walk from an arbitrary face crosses
  // O(sqrt n) triangles per point. The triangulation is the same. (A vertex
  // outlives the faces that constraints and flips replace.)
  CDT::Vertex_handle previous;
  for (std::size_t k = 0; k < simplified.rings.size(); ++k) {
    const auto& ring = simplified.rings[k];
    std::vector<CDT::Vertex_handle> handles;
    for (int i : ring) {
      const VertexRef v{static_cast<int>(k), i};
      const IPoint g = detail::grid_vertex(shape, v);
      // Grid integers are exact in double and keep CGAL's predicates exact.
      const CDT::Face_handle hint = cdt.dimension() == 2 ? previous->face() : CDT::Face_handle();
      CDT::Vertex_handle h = cdt.insert(K::Point_2(static_cast<double>(g.x), static_cast<double>(g.y)), hint);
      previous = h;
      if (h->info().id != -1) throw GeometryError("P~ repeats a vertex", static_cast<int>(k), i);
      h->info().id = static_cast<int>(refs.size());
      refs.push_back(v);
      handles.push_back(h);
    }
    for (std::size_t i = 0; i < handles.size(); ++i)
      cdt.insert_constraint(handles[i], handles[(i + 1) % handles.size()]);
  }
  std::vector<VertexPair> out;
  if (cdt.dimension() < 2) return out;
  mark_domains(cdt);
  auto add = [&](CDT::Vertex_handle u, CDT::Vertex_handle v) {
    const int a = u->info().id;
    const int b = v->info().id;
    if (a < 0 || b < 0) return;
    VertexRef s = refs[static_cast<std::size_t>(a)];
    VertexRef t = refs[static_cast<std::size_t>(b)];
    if (t < s) std::swap(s, t);
    out.emplace_back(s, t);
  };
  CocircularClusters clusters(cdt);
  std::map<int, std::vector<CDT::Face_handle>> tied_faces;
  for (auto e : cdt.finite_edges()) {
    if (cdt.is_constrained(e)) continue;
    CDT::Face_handle f = e.first;
    if (!f->info().in_domain() && !f->neighbor(e.second)->info().in_domain()) continue;
    if (CocircularClusters::tied(cdt, e)) continue;  // re-triangulated below
    add(f->vertex(CDT::cw(e.second)), f->vertex(CDT::ccw(e.second)));
  }
  for (auto f : cdt.finite_face_handles())
    if (f->info().in_domain()) tied_faces[clusters.root(f)].push_back(f);
  const Point centroid = detail::grid_centroid(shape);
  for (const auto& [root, faces] : tied_faces) {
    if (faces.size() < 2) continue;
    const auto ring = cluster_ring(faces, clusters, root);
    for (const auto& [i, j] : canonical_chords(ring, centroid))
      add(ring[static_cast<std::size_t>(i)], ring[static_cast<std::size_t>(j)]);
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::optional<detail::Triangulation> detail::triangulate(const Shape& shape) {
  const Polygon& p = shape.polygon;
  Triangulation out;
  for (std::size_t k = 0; k < p.boundary_count(); ++k) {
    out.offset.push_back(static_cast<int>(out.point.size()));
    for (std::size_t i = 0; i < p.boundary(k).size(); ++i) {
      const VertexRef v{static_cast<int>(k), static_cast<int>(i)};
      out.point.push_back(grid_vertex(shape, v));
      out.vertex.push_back(v);
    }
  }
  out.offset.push_back(static_cast<int>(out.point.size()));
  // The points go in along a Hilbert curve, each located from the one before,
  // and the edges of P after them all. In the order of the rings, a point on a
  // hole or at the foot of a long spike lands among the long thin triangles
  // of the points before it (the fan of a comb's bar), and each insertion
  // flips a number of them that grows with n.
  std::vector<std::pair<K::Point_2, int>> order;
  order.reserve(out.point.size());
  for (std::size_t i = 0; i < out.point.size(); ++i)
    order.emplace_back(K::Point_2(static_cast<double>(out.point[i].x), static_cast<double>(out.point[i].y)), static_cast<int>(i));
  CGAL::spatial_sort(order.begin(), order.end(),
                     CGAL::Spatial_sort_traits_adapter_2<K, CGAL::First_of_pair_property_map<std::pair<K::Point_2, int>>>());
  CDT cdt;
  std::vector<CDT::Vertex_handle> handles(out.point.size());
  CDT::Vertex_handle previous;
  for (const auto& [point, id] : order) {
    // Grid integers are exact in double and keep CGAL's predicates exact.
    const CDT::Face_handle hint = cdt.dimension() == 2 ? previous->face() : CDT::Face_handle();
    CDT::Vertex_handle h = cdt.insert(point, hint);
    previous = h;
    if (h->info().id != -1) return std::nullopt;  // two vertices on one grid point
    h->info().id = id;
    handles[static_cast<std::size_t>(id)] = h;
  }
  for (std::size_t k = 0; k < p.boundary_count(); ++k) {
    const auto first = static_cast<std::size_t>(out.offset[k]);
    const auto end = static_cast<std::size_t>(out.offset[k + 1]);
    for (std::size_t i = first; i < end; ++i) cdt.insert_constraint(handles[i], handles[i + 1 < end ? i + 1 : first]);
  }
  // A vertex CGAL added (where constraints cross or one runs through a
  // vertex) means P is not simple on the grid: no triangulation of P then.
  if (cdt.dimension() < 2 || cdt.number_of_vertices() != out.point.size()) return std::nullopt;
  mark_domains(cdt);
  std::vector<std::pair<int, CDT::Face_handle>> faces;
  for (auto f : cdt.finite_face_handles())
    if (f->info().in_domain())
      faces.emplace_back(std::min({f->vertex(0)->info().id, f->vertex(1)->info().id, f->vertex(2)->info().id}), f);
  std::stable_sort(faces.begin(), faces.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  for (auto f : cdt.all_face_handles()) f->info().index = -1;
  for (std::size_t i = 0; i < faces.size(); ++i) faces[i].second->info().index = static_cast<int>(i);
  out.triangles.reserve(faces.size());
  for (const auto& [first, f] : faces) {
    Triangulation::Triangle t{};
    for (int i = 0; i < 3; ++i) {
      t.corner[static_cast<std::size_t>(i)] = f->vertex(i)->info().id;
      const CDT::Face_handle g = f->neighbor(i);
      const bool open = !cdt.is_constrained({f, i}) && !cdt.is_infinite(g) && g->info().in_domain();
      t.across[static_cast<std::size_t>(i)] = open ? g->info().index : -1;
    }
    out.triangles.push_back(t);
  }
  // Every edge of P is a constraint: a triangle across an open edge is in P.
  out.fan_start.assign(out.point.size() + 1, 0);
  for (const auto& t : out.triangles)
    for (int v : t.corner) ++out.fan_start[static_cast<std::size_t>(v) + 1];
  for (std::size_t i = 1; i < out.fan_start.size(); ++i) out.fan_start[i] += out.fan_start[i - 1];
  out.fan.resize(static_cast<std::size_t>(out.fan_start.back()));
  std::vector<int> fill(out.fan_start.begin(), out.fan_start.end() - 1);
  for (std::size_t t = 0; t < out.triangles.size(); ++t)
    for (int v : out.triangles[t].corner) out.fan[static_cast<std::size_t>(fill[static_cast<std::size_t>(v)]++)] = static_cast<int>(t);
  return out;
}

}  // namespace alphadecomp
