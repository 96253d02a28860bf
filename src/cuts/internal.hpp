// Exact angle predicates at a vertex of P, on the shape's integer grid, and a
// lookup from vertices to pocket minima. Shared by the Section 5 stages.
#pragma once
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <vector>

#include "alphadecomp/cuts.hpp"
#include "alphadecomp/features.hpp"
#include "alphadecomp/geometry.hpp"
#include "decompose/split_exact.hpp"

namespace alphadecomp::detail {

using i64 = std::int64_t;

// The exact grid vector and its products are the ones split() and check() use.
using IVec = split_detail::Vec;
using split_detail::operator-;
using split_detail::cross;
using split_detail::dot;

IPoint grid_vertex(const Shape& shape, VertexRef v);

// The interior angle of P at a vertex: the counter-clockwise sweep from `out`
// (towards the next vertex) to `in` (towards the previous one), because the
// interior lies to the left of every normalised boundary.
struct Corner {
  IPoint apex;
  IVec out;
  IVec in;
  [[nodiscard]] bool reflex() const { return cross(out, in) < 0; }
  // d points strictly into the interior angle.
  [[nodiscard]] bool inside(IVec d) const;
  // Counter-clockwise order of directions, starting at `out`.
  [[nodiscard]] bool before(IVec a, IVec b) const;
};
Corner corner(const Shape& shape, VertexRef v);

// The counter-clockwise sweep from a to b is smaller than pi.
inline bool below_pi(IVec a, IVec b) { return cross(a, b) > 0; }
// The counter-clockwise sweep from a to b is at most pi: not a reflex angle.
// A straight angle counts, up to the grid's rounding (split_exact.hpp).
inline bool at_most_pi(IVec a, IVec b) {
  return cross(a, b) > 0 || (dot(a, b) < 0 && split_detail::parallel_up_to_snapping(a, b));
}

// Whether directions sorted in the corner's order split it into angles of at
// most pi, so that no reflex angle is left (docs/algorithm.md §Resolved angle:
// why a straight angle counts as resolved).
bool splits_into_non_reflex(const Corner& c, const std::vector<IVec>& sorted_directions);

// The angle at v above pi that P's edges and the given cuts at v leave (cuts
// that do not end at v are ignored), as a corner from its first side
// counter-clockwise to its second; none when v is resolved.
std::optional<Corner> reflex_wedge(const Shape& shape, VertexRef v, const std::vector<Cut>& cuts);

// Pocket minima by vertex; when two features share a vertex the first (the
// most concave, by FeatureSet's order) wins.
class FeatureIndex {
 public:
  explicit FeatureIndex(const FeatureSet& features);
  // The feature index at v, or -1.
  [[nodiscard]] int at(VertexRef v) const;
  [[nodiscard]] double concavity(VertexRef v) const;

 private:
  const FeatureSet* features_;
  std::map<VertexRef, int> index_;
};

// make_cut() without its checks, for callers that score many cuts of one
// feature set (the index is built once).
Cut scored_cut(const Shape& shape, const FeatureIndex& index, VertexRef s, VertexRef t);

// proper_diagonals() one pair at a time, over one grid of P's edges built
// once: for callers that test candidates best first and stop at the first
// that is proper, since the test walks the whole segment through the grid.
class ProperDiagonals {
 public:
  explicit ProperDiagonals(const Shape& shape);
  ~ProperDiagonals();
  ProperDiagonals(const ProperDiagonals&) = delete;
  ProperDiagonals& operator=(const ProperDiagonals&) = delete;
  [[nodiscard]] bool operator()(VertexRef s, VertexRef t);

 private:
  struct Grid;
  const Shape& shape_;
  std::unique_ptr<Grid> grid_;
};

// repair_cuts() with what does not depend on v built once by the caller.
std::vector<Cut> repair_cuts(const Shape& shape, const FeatureIndex& index, const SimplifiedPolygon& simplified,
                             ProperDiagonals& proper, VertexRef v, int limit);

}  // namespace alphadecomp::detail
