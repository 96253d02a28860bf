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

std::vector<Cut> repair_cuts(const Shape& shape, const FeatureSet& features, VertexRef v, int limit) {
  std::vector<Cut> out;
  if (limit <= 0 || !detail::corner(shape, v).reflex()) return out;
  const SimplifiedPolygon simplified = simplified_polygon(shape, features);
  std::vector<VertexPair> pairs;
  for (std::size_t k = 0; k < simplified.rings.size(); ++k) {
    for (int i : simplified.rings[k]) {
      const VertexRef u{static_cast<int>(k), i};
      if (u == v) continue;
      pairs.emplace_back(std::min(u, v), std::max(u, v));
    }
  }
  // Whether a cut resolves v depends only on its direction, which is cheap;
  // properness walks the cut through the polygon, so it is asked last.
  const detail::FeatureIndex index(features);
  std::vector<VertexPair> resolving;
  std::vector<Cut> cuts;
  for (const VertexPair& pair : pairs) {
    Cut c = detail::scored_cut(shape, index, pair.first, pair.second);
    if (!resolves(shape, v, {c})) continue;
    resolving.push_back(pair);
    cuts.push_back(c);
  }
  const std::vector<char> proper = proper_diagonals(shape, resolving);
  for (std::size_t i = 0; i < resolving.size(); ++i)
    if (proper[i]) out.push_back(cuts[i]);
  // Best score first, ties in canonical order.
  std::sort(out.begin(), out.end(), [](const Cut& a, const Cut& b) {
    if (a.score != b.score) return a.score > b.score;
    return std::pair(a.from, a.to) < std::pair(b.from, b.to);
  });
  if (out.size() > static_cast<std::size_t>(limit)) out.resize(static_cast<std::size_t>(limit));
  return out;
}

bool diagonals_cross(const Shape& shape, const Cut& a, const Cut& b) {
  if (a.from == b.from || a.from == b.to || a.to == b.from || a.to == b.to) return false;
  const IPoint p = detail::grid_vertex(shape, a.from), q = detail::grid_vertex(shape, a.to);
  const IPoint r = detail::grid_vertex(shape, b.from), s = detail::grid_vertex(shape, b.to);
  auto side = [](const IPoint& o, const IPoint& e, const IPoint& x) {
    const detail::i64 c = detail::cross(detail::operator-(e, o), detail::operator-(x, o));
    return (c > 0) - (c < 0);
  };
  // Proper diagonals pass through no vertex, so meeting means crossing.
  return side(p, q, r) * side(p, q, s) < 0 && side(r, s, p) * side(r, s, q) < 0;
}

}  // namespace alphadecomp
