// Section 5: splitting P along the chosen cuts into its components.
//
// P's boundary edges and the cuts form a plane graph whose vertices are P's
// vertices. Every face of that graph inside P is traced by walking half-edges
// with the face on the left; at each vertex the walk turns to the next edge
// clockwise, so only the angular order of the edges around each vertex is
// needed, and that order is exact on the integer grid. Faces that bound a
// region of P become components; the one face of each group of holes joined
// only among themselves that surrounds the group becomes a hole of the
// innermost component around it.
#include <algorithm>
#include <numeric>
#include <string>

#include "alphadecomp/decompose.hpp"
#include "alphadecomp/errors.hpp"
#include "geometry/edge_index.hpp"
#include "geometry/exact.hpp"

namespace alphadecomp {
namespace {
using namespace exact;

std::string vertex_name(VertexRef v) {
  return "(" + std::to_string(v.boundary) + ", " + std::to_string(v.index) + ")";
}

// P's vertices numbered consecutively, boundary by boundary.
struct VertexTable {
  std::vector<int> offset;  // first id of each boundary, plus the total at the end
  std::vector<int> boundary_of;
  std::vector<IPoint> pos;
  std::vector<Point> point;

  int id(VertexRef v) const { return offset[static_cast<std::size_t>(v.boundary)] + v.index; }
  int ring_size(int v) const { return offset[boundary_of[v] + 1] - offset[boundary_of[v]]; }
  int next(int v) const {
    const int k = boundary_of[v];
    return v + 1 < offset[k + 1] ? v + 1 : offset[k];
  }
  int prev(int v) const {
    const int k = boundary_of[v];
    return v > offset[k] ? v - 1 : offset[k + 1] - 1;
  }
};

Grid grid_of(const Polygon& p) {
  // For a normalised P this grid is its own grid or a finer power of two of
  // it, so the map is exact.
  const Bounds b = bounds_of(p);
  return grid_for_bounds(b.x0, b.y0, b.x1, b.y1);
}

VertexTable vertex_table(const Polygon& p) {
  if (p.outer.size() < 3) throw GeometryError("split: the outer boundary has fewer than 3 vertices", 0);
  const Grid g = grid_of(p);
  VertexTable t;
  t.offset.push_back(0);
  for (std::size_t k = 0; k < p.boundary_count(); ++k) {
    const Ring& r = p.boundary(k);
    if (r.size() < 3) throw GeometryError("split: boundary has fewer than 3 vertices", static_cast<int>(k));
    for (const Point& q : r) {
      t.boundary_of.push_back(static_cast<int>(k));
      t.pos.push_back(to_grid(g, q));
      t.point.push_back(q);
    }
    t.offset.push_back(static_cast<int>(t.pos.size()));
  }
  return t;
}

void require_vertex(const Polygon& p, VertexRef v, std::size_t cut) {
  const bool ok = v.boundary >= 0 && static_cast<std::size_t>(v.boundary) < p.boundary_count() &&
                  v.index >= 0 && static_cast<std::size_t>(v.index) < p.boundary(v.boundary).size();
  if (!ok) {
    throw GeometryError("split: cut " + std::to_string(cut) + " names vertex " + vertex_name(v) +
                            ", which P does not have",
                        v.boundary, v.index);
  }
}

// Around each vertex v, the edges inside P in counter-clockwise order: the
// boundary edge to the next vertex, the cuts, and the boundary edge back to
// the previous vertex. Arriving at v along edge fan[j], the face continues
// along fan[j-1].
std::vector<std::vector<int>> edge_fans(const Polygon& p, const VertexTable& t, const std::vector<Cut>& cuts) {
  const int n = static_cast<int>(t.pos.size());
  std::vector<std::vector<int>> at(static_cast<std::size_t>(n));
  for (std::size_t i = 0; i < cuts.size(); ++i) {
    require_vertex(p, cuts[i].from, i);
    require_vertex(p, cuts[i].to, i);
    const int u = t.id(cuts[i].from);
    const int v = t.id(cuts[i].to);
    if (t.pos[u] == t.pos[v]) {
      throw GeometryError("split: cut " + std::to_string(i) + " joins vertex " + vertex_name(cuts[i].from) +
                              " to itself",
                          cuts[i].from.boundary, cuts[i].from.index);
    }
    at[u].push_back(v);
    at[v].push_back(u);
  }
  std::vector<std::vector<int>> fans(static_cast<std::size_t>(n));
  for (int v = 0; v < n; ++v) {
    const Vec out = t.pos[t.next(v)] - t.pos[v];
    const Vec back = t.pos[t.prev(v)] - t.pos[v];
    auto& others = at[v];
    for (int w : others) {
      // Outside this open wedge the cut would leave P at v, run along a
      // boundary edge, or join v to itself.
      if (!in_open_wedge(out, back, t.pos[w] - t.pos[v])) {
        const VertexRef r{t.boundary_of[v], v - t.offset[t.boundary_of[v]]};
        throw GeometryError("split: a cut at vertex " + vertex_name(r) + " is not a proper diagonal of P",
                            r.boundary, r.index);
      }
    }
    std::sort(others.begin(), others.end(),
              [&](int a, int b) { return ccw_before(out, t.pos[a] - t.pos[v], t.pos[b] - t.pos[v]); });
    for (std::size_t j = 1; j < others.size(); ++j) {
      if (!ccw_before(out, t.pos[others[j - 1]] - t.pos[v], t.pos[others[j]] - t.pos[v])) {
        const VertexRef r{t.boundary_of[v], v - t.offset[t.boundary_of[v]]};
        throw GeometryError("split: two cuts at vertex " + vertex_name(r) + " overlap", r.boundary, r.index);
      }
    }
    auto& fan = fans[v];
    fan.reserve(others.size() + 2);
    fan.push_back(t.next(v));
    fan.insert(fan.end(), others.begin(), others.end());
    fan.push_back(t.prev(v));
  }
  return fans;
}

// A half-edge leaving v along fans[v][slot]; the last slot would walk the
// boundary backwards, outside P, so it is never used.
struct Faces {
  std::vector<std::vector<int>> rings;  // vertex ids, face on the left
  std::vector<int> slot_base;           // first half-edge index of each vertex
  std::vector<int> face_of;             // by half-edge index
};

Faces trace_faces(const std::vector<std::vector<int>>& fans) {
  const int n = static_cast<int>(fans.size());
  Faces f;
  f.slot_base.resize(static_cast<std::size_t>(n) + 1, 0);
  for (int v = 0; v < n; ++v) f.slot_base[v + 1] = f.slot_base[v] + static_cast<int>(fans[v].size()) - 1;
  f.face_of.assign(static_cast<std::size_t>(f.slot_base[n]), -1);
  for (int v = 0; v < n; ++v) {
    for (int s = 0; s + 1 < static_cast<int>(fans[v].size()); ++s) {
      if (f.face_of[f.slot_base[v] + s] >= 0) continue;
      const int face = static_cast<int>(f.rings.size());
      std::vector<int> ring;
      int u = v, slot = s;
      while (f.face_of[f.slot_base[u] + slot] < 0) {
        f.face_of[f.slot_base[u] + slot] = face;
        ring.push_back(u);
        const int w = fans[u][slot];
        const auto& fan = fans[w];
        // Slot 0 is the boundary edge, which arrives at w from its previous
        // vertex, the last entry of w's fan; a cut arrives among the middle ones.
        int j = static_cast<int>(fan.size()) - 1;
        if (slot != 0) j = static_cast<int>(std::find(fan.begin() + 1, fan.end() - 1, u) - fan.begin());
        u = w;
        slot = j - 1;
      }
      f.rings.push_back(std::move(ring));
    }
  }
  return f;
}

// Boundaries joined by cuts: P's outer boundary with whatever holes reach it,
// and each group of holes joined only among themselves.
std::vector<int> boundary_groups(const Polygon& p, const std::vector<Cut>& cuts) {
  std::vector<int> parent(p.boundary_count());
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  for (const Cut& c : cuts) {
    const int a = find(c.from.boundary);
    const int b = find(c.to.boundary);
    // The smaller root wins so that the outer boundary's group is rooted at 0.
    if (a != b) parent[std::max(a, b)] = std::min(a, b);
  }
  std::vector<int> group(p.boundary_count());
  for (std::size_t k = 0; k < group.size(); ++k) group[k] = find(static_cast<int>(k));
  return group;
}

// The face that surrounds a group of holes passes its lexicographically
// smallest vertex m on the side facing -x: nothing of the group lies there.
int surrounding_face(const VertexTable& t, const std::vector<std::vector<int>>& fans, const Faces& f,
                     int m) {
  const Vec west{-1, 0};
  const auto& fan = fans[m];
  for (std::size_t j = 1; j < fan.size(); ++j) {
    if (in_open_wedge(t.pos[fan[j - 1]] - t.pos[m], t.pos[fan[j]] - t.pos[m], west)) {
      return f.face_of[f.slot_base[m] + static_cast<int>(j) - 1];
    }
  }
  throw GeometryError("split: no face surrounds the hole group at vertex " + std::to_string(m));
}

IRing grid_ring(const VertexTable& t, const std::vector<int>& ids) {
  IRing r;
  r.reserve(ids.size());
  for (int v : ids) r.push_back(t.pos[v]);
  return r;
}

Ring user_ring(const VertexTable& t, const std::vector<int>& ids) {
  Ring r;
  r.reserve(ids.size());
  for (int v : ids) r.push_back(t.point[v]);
  return r;
}

bool point_less(const Point& a, const Point& b) { return a.x < b.x || (a.x == b.x && a.y < b.y); }

bool ring_less(const Ring& a, const Ring& b) {
  return std::lexicographical_compare(a.begin(), a.end(), b.begin(), b.end(), point_less);
}

// A weakly simple ring can visit its smallest vertex more than once; the
// smallest rotation among those visits keeps the start deterministic.
void canonical_rotation(Ring& r) {
  if (r.empty()) return;
  const Point first = *std::min_element(r.begin(), r.end(), point_less);
  const std::size_t n = r.size();
  std::size_t best = n;
  auto rotation_less = [&](std::size_t a, std::size_t b) {
    for (std::size_t i = 0; i < n; ++i) {
      const Point& p = r[(a + i) % n];
      const Point& q = r[(b + i) % n];
      if (point_less(p, q)) return true;
      if (point_less(q, p)) return false;
    }
    return false;
  };
  for (std::size_t i = 0; i < n; ++i) {
    if (r[i] == first && (best == n || rotation_less(i, best))) best = i;
  }
  std::rotate(r.begin(), r.begin() + static_cast<std::ptrdiff_t>(best), r.end());
}

// Rotations and order only: orientation is already right by construction.
void canonical_order(std::vector<Polygon>& components) {
  for (Polygon& c : components) {
    canonical_rotation(c.outer);
    for (Ring& h : c.holes) canonical_rotation(h);
    std::sort(c.holes.begin(), c.holes.end(), ring_less);
  }
  std::sort(components.begin(), components.end(), [](const Polygon& a, const Polygon& b) {
    if (ring_less(a.outer, b.outer)) return true;
    if (ring_less(b.outer, a.outer)) return false;
    return std::lexicographical_compare(a.holes.begin(), a.holes.end(), b.holes.begin(), b.holes.end(),
                                        ring_less);
  });
}
}  // namespace

std::vector<Polygon> split(const Polygon& p, const std::vector<Cut>& cuts) {
  const VertexTable t = vertex_table(p);
  const auto fans = edge_fans(p, t, cuts);
  const Faces f = trace_faces(fans);
  const std::vector<int> group = boundary_groups(p, cuts);

  // The lexicographically smallest vertex of each group of holes.
  std::vector<int> lowest(p.boundary_count(), -1);
  for (int v = 0; v < static_cast<int>(t.pos.size()); ++v) {
    int& m = lowest[group[t.boundary_of[v]]];
    if (m < 0 || lex_less(t.pos[v], t.pos[m])) m = v;
  }
  std::vector<char> is_hole(f.rings.size(), 0);
  std::vector<int> hole_faces;
  for (std::size_t k = 1; k < p.boundary_count(); ++k) {
    if (group[k] != static_cast<int>(k)) continue;
    const int face = surrounding_face(t, fans, f, lowest[k]);
    is_hole[face] = 1;
    hole_faces.push_back(face);
  }

  std::vector<int> component_faces;
  for (std::size_t i = 0; i < f.rings.size(); ++i) {
    if (!is_hole[i]) component_faces.push_back(static_cast<int>(i));
  }
  std::vector<IRing> rings(f.rings.size());
  for (std::size_t i = 0; i < f.rings.size(); ++i) {
    rings[i] = grid_ring(t, f.rings[i]);
  }
  auto face_group = [&](int face) { return group[t.boundary_of[f.rings[face][0]]]; };

  std::vector<Polygon> components(component_faces.size());
  std::vector<int> index_of(f.rings.size(), -1);
  for (std::size_t c = 0; c < component_faces.size(); ++c) {
    components[c].outer = user_ring(t, f.rings[component_faces[c]]);
    index_of[component_faces[c]] = static_cast<int>(c);
  }
  // The component around a group of holes holds the point just west of the
  // group's smallest vertex q (see surrounding_face()): it is the face on the
  // upper side of the edge a ray down from there meets first, every face
  // being on the left of its own edges. That face may be another group's
  // surrounding face: the group then lies in the component around that one.
  std::vector<detail::BoundaryEdge> face_edges;
  for (std::size_t c = 0; c < f.rings.size(); ++c) {
    const IRing& r = rings[c];
    for (std::size_t i = 0; i < r.size(); ++i)
      face_edges.push_back({static_cast<int>(c), static_cast<int>(i), r[i], r[(i + 1) % r.size()]});
  }
  const detail::EdgeIndex index(std::move(face_edges));
  std::vector<int> owner(p.boundary_count(), -1);  // component face around each group
  auto owner_of = [&](int g) {
    std::vector<int> chain;
    while (owner[static_cast<std::size_t>(g)] < 0) {
      if (chain.size() > hole_faces.size()) throw GeometryError("split: hole groups surround each other", g);
      chain.push_back(g);
      const int id = index.edge_below_left(t.pos[lowest[g]]);
      const detail::BoundaryEdge* e = id < 0 ? nullptr : &index.edges()[static_cast<std::size_t>(id)];
      if (e == nullptr || !(e->a.x < e->b.x)) throw GeometryError("split: a hole lies in no component", g);
      if (!is_hole[static_cast<std::size_t>(e->boundary)]) {
        owner[static_cast<std::size_t>(g)] = e->boundary;
        break;
      }
      g = face_group(e->boundary);
    }
    for (int c : chain) owner[static_cast<std::size_t>(c)] = owner[static_cast<std::size_t>(g)];
    return owner[static_cast<std::size_t>(g)];
  };
  for (int h : hole_faces) components[index_of[owner_of(face_group(h))]].holes.push_back(user_ring(t, f.rings[h]));
  canonical_order(components);
  return components;
}

void canonicalize(std::vector<Polygon>& components) {
  for (Polygon& c : components) {
    if (signed_area(c.outer) < 0) std::reverse(c.outer.begin(), c.outer.end());
    for (Ring& h : c.holes) {
      if (signed_area(h) > 0) std::reverse(h.begin(), h.end());
    }
  }
  canonical_order(components);
}

}  // namespace alphadecomp
