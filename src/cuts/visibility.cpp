// The vertices a vertex of P sees: the u for which vu is a proper diagonal.
// The edges are visited nearest first (cuts/edge_index.hpp); each edge seen
// becomes an occluder in a horizon around v (cuts/horizon.hpp), and a box of
// edges is skipped when the occluders over its directions all lie between v
// and the box. So the search costs about what v sees and what hides it; each
// vertex it does reach gets the exact test of ProperDiagonals.
#include "alphadecomp/cuts.hpp"
#include "cuts/horizon.hpp"
#include "cuts/internal.hpp"

namespace alphadecomp::detail {
std::vector<VertexRef> visible_vertices(const Shape& shape, const ProperDiagonals& proper, VertexRef v) {
  return visible_vertices(shape, proper, v, [](VertexRef) { return true; });
}

std::vector<VertexRef> visible_vertices(const Shape& shape, const ProperDiagonals& proper, VertexRef v,
                                        const std::function<bool(VertexRef)>& wanted) {
  const Corner c = corner(shape, v);
  const EdgeIndex& index = proper.index();
  const auto& edges = index.edges();
  Horizon horizon(c);
  std::vector<VertexRef> out;
  index.by_distance(
      c.apex, [&](const EdgeIndex::Box& b) { return !horizon.hides(b); },
      [&](int id) {
        const BoundaryEdge& e = edges[static_cast<std::size_t>(id)];
        const VertexRef u{e.boundary, e.index};
        if (!(u == v) && c.inside(e.a - c.apex) && !horizon.hides(e.a) && wanted(u) &&
            proper(std::min(u, v), std::max(u, v)))
          out.push_back(u);
        horizon.add(e.a, e.b);
      },
      [](double) { return true; });
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace alphadecomp::detail
