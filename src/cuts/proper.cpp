// Which CDT diagonals of P~ are proper diagonals of P. P~ drops pocket
// vertices, so its diagonals can cross the pockets of P; every candidate is
// tested exactly against the edges of P near it (geometry/edge_index.hpp).
#include "alphadecomp/cuts.hpp"
#include "cuts/internal.hpp"

namespace alphadecomp {
namespace detail {

ProperDiagonals::ProperDiagonals(const Shape& shape)
    : shape_(shape), owned_(std::make_unique<EdgeIndex>(shape)), index_(owned_.get()) {}

ProperDiagonals::ProperDiagonals(const Shape& shape, const EdgeIndex& index) : shape_(shape), index_(&index) {}

ProperDiagonals::~ProperDiagonals() = default;

bool ProperDiagonals::operator()(VertexRef s, VertexRef t) const {
  if (s == t) return false;
  const Corner cs = corner(shape_, s);
  const Corner ct = corner(shape_, t);
  // Leaving both endpoints into the interior rules out the incident edges
  // and the exterior; then no other edge may be touched.
  if (!cs.inside(ct.apex - cs.apex) || !ct.inside(cs.apex - ct.apex)) return false;
  const IPoint& a = cs.apex;
  const IPoint& b = ct.apex;
  const auto& edges = index_->edges();
  return !index_->any_near_segment(a, b, [&](int i) {
    const BoundaryEdge& e = edges[static_cast<std::size_t>(i)];
    if (e.a == a || e.b == a || e.a == b || e.b == b) return false;
    return exact::segments_meet(a, b, e.a, e.b);
  });
}

}  // namespace detail

std::vector<char> proper_diagonals(const Shape& shape, const std::vector<VertexPair>& pairs) {
  detail::ProperDiagonals proper(shape);
  std::vector<char> out(pairs.size(), 0);
  for (std::size_t i = 0; i < pairs.size(); ++i) out[i] = proper(pairs[i].first, pairs[i].second) ? 1 : 0;
  return out;
}

}  // namespace alphadecomp
