// A repair the paper does not need to describe: a reflex pocket minimum whose
// CDT diagonals cannot resolve it (on pixel boundaries the CDT often offers a
// 270-degree corner no diagonal inside its 90-degree window) gets proper
// diagonals of P to other P~ vertices that resolve it alone. They are not CDT
// edges, so they may cross other candidates; cut_problem() makes such cut
// sets conflict.
#include <algorithm>

#include "alphadecomp/cuts.hpp"
#include "cuts/internal.hpp"

namespace alphadecomp {

namespace detail {

std::vector<Cut> repair_cuts(const Shape& shape, const FeatureIndex& index, const InvariantOrder& order,
                             const SimplifiedPolygon& simplified, const ProperDiagonals& proper, VertexRef v, int limit) {
  std::vector<Cut> out;
  if (limit <= 0 || !corner(shape, v).reflex()) return out;
  // Whether a cut resolves v depends only on its direction, which is cheap;
  // properness walks the cut through the polygon, so it is asked last, best
  // score first (ties by InvariantOrder), and only until `limit` are found.
  std::vector<Cut> resolving;
  for (std::size_t k = 0; k < simplified.rings.size(); ++k) {
    for (int i : simplified.rings[k]) {
      const VertexRef u{static_cast<int>(k), i};
      if (u == v) continue;
      Cut c = scored_cut(shape, index, std::min(u, v), std::max(u, v));
      if (resolves(shape, v, {c})) resolving.push_back(c);
    }
  }
  sort_descending_with_ties(
      resolving.begin(), resolving.end(), [](const Cut& c) { return c.score; },
      [&](const Cut& a, const Cut& b) { return order.rank(a) < order.rank(b); });
  for (const Cut& c : resolving) {
    if (out.size() == static_cast<std::size_t>(limit)) break;
    if (proper(c.from, c.to)) out.push_back(c);
  }
  return out;
}

}  // namespace detail

std::vector<Cut> repair_cuts(const Shape& shape, const FeatureSet& features, VertexRef v, int limit) {
  if (limit <= 0 || !detail::corner(shape, v).reflex()) return {};
  const detail::FeatureIndex index(features);
  const detail::InvariantOrder order(shape);
  detail::ProperDiagonals proper(shape);
  return detail::repair_cuts(shape, index, order, simplified_polygon(shape, features), proper, v, limit);
}

bool diagonals_cross(const Shape& shape, const Cut& a, const Cut& b) {
  if (a.from == b.from || a.from == b.to || a.to == b.from || a.to == b.to) return false;
  const IPoint p = detail::grid_vertex(shape, a.from), q = detail::grid_vertex(shape, a.to);
  const IPoint r = detail::grid_vertex(shape, b.from), s = detail::grid_vertex(shape, b.to);
  // Proper diagonals pass through no vertex, so meeting means crossing.
  return exact::segments_cross(p, q, r, s);
}

}  // namespace alphadecomp
