// Exact angle predicates at a vertex of P, on the shape's integer grid, and a
// lookup from vertices to pocket minima. Shared by the Section 5 stages.
#pragma once
#include <functional>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <iterator>
#include <map>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include "alphadecomp/cuts.hpp"
#include "alphadecomp/features.hpp"
#include "alphadecomp/geometry.hpp"
#include "geometry/edge_index.hpp"
#include "geometry/exact.hpp"

namespace alphadecomp::detail {

using i64 = std::int64_t;

// The exact grid vector and its products are the ones split() and check() use.
using IVec = exact::Vec;
using exact::operator-;
using exact::cross;
using exact::dot;

IPoint grid_vertex(const Shape& shape, VertexRef v);
// P's area centroid in grid coordinates (not rounded), the reference point of
// the tie-breaks below.
Point grid_centroid(const Shape& shape);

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
// A straight angle counts, up to the grid's rounding (geometry/exact.hpp).
inline bool at_most_pi(IVec a, IVec b) {
  return cross(a, b) > 0 || (dot(a, b) < 0 && exact::parallel_up_to_snapping(a, b));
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
  // Every vertex that is a minimum, with its feature, ascending.
  [[nodiscard]] const std::map<VertexRef, int>& minima() const { return index_; }

 private:
  const FeatureSet* features_;
  std::map<VertexRef, int> index_;
};

// Tie-breaks for Section 5 that no symmetry of the plane changes, in place of
// the vertex numbering, which a mirror reverses (docs/algorithm.md, "Ties in
// Section 5"). Every vertex of P is ranked by its distance from P's area
// centroid; only vertices at exactly equal distances, which a symmetric P
// has, fall back to their VertexRef.
class InvariantOrder {
 public:
  explicit InvariantOrder(const Shape& shape);
  [[nodiscard]] int rank(VertexRef v) const;
  // A cut's ends by rank, lower first.
  [[nodiscard]] std::pair<int, int> rank(const Cut& c) const;
  // A cut set's diagonals (indices into `diagonals`) by rank, ascending.
  [[nodiscard]] std::vector<std::pair<int, int>> rank(const CutSet& s, const std::vector<Cut>& diagonals) const;

 private:
  std::vector<std::vector<int>> rank_;
};

// Scores or concavities that differ only by rounding (the same sum formed in
// another order, or a mirrored shape's): relative 1e-9, as the selection's
// comparison of values.
inline bool equal_up_to_rounding(double a, double b) { return std::abs(a - b) <= 1e-9 * (1 + std::abs(b)); }

// Sorts [first, last) by value(x) descending, then each run of neighbours
// whose values are equal up to rounding by `tie_less`: a strict weak order
// throughout, so that ties are settled by `tie_less` and not by noise.
template <class It, class Value, class TieLess>
void sort_descending_with_ties(It first, It last, Value value, TieLess tie_less) {
  std::sort(first, last, [&](const auto& a, const auto& b) { return value(a) > value(b); });
  for (It run = first; run != last;) {
    It end = std::next(run);
    while (end != last && equal_up_to_rounding(value(*std::prev(end)), value(*end))) ++end;
    std::sort(run, end, tie_less);
    run = end;
  }
}

// make_cut() without its checks, for callers that score many cuts of one
// feature set (the index is built once).
Cut scored_cut(const Shape& shape, const FeatureIndex& index, VertexRef s, VertexRef t);

// proper_diagonals() one pair at a time, over one index of P's edges built
// once (its own, or the caller's).
class ProperDiagonals {
 public:
  explicit ProperDiagonals(const Shape& shape);
  ProperDiagonals(const Shape& shape, const EdgeIndex& index);
  ~ProperDiagonals();
  ProperDiagonals(const ProperDiagonals&) = delete;
  ProperDiagonals& operator=(const ProperDiagonals&) = delete;
  [[nodiscard]] bool operator()(VertexRef s, VertexRef t) const;
  [[nodiscard]] const EdgeIndex& index() const { return *index_; }

 private:
  const Shape& shape_;
  std::unique_ptr<EdgeIndex> owned_;
  const EdgeIndex* index_;
};

// Every vertex u of P for which vu is a proper diagonal (ProperDiagonals),
// ascending; found by a search that reaches little more than what v sees.
std::vector<VertexRef> visible_vertices(const Shape& shape, const ProperDiagonals& proper, VertexRef v);
// The same, only among the u for which wanted(u) holds (tested before the
// exact test, which is the costly part); `visited`, when given, grows by the
// search's cost (as `work` below).
std::vector<VertexRef> visible_vertices(const Shape& shape, const ProperDiagonals& proper, VertexRef v,
                                        const std::function<bool(VertexRef)>& wanted, std::size_t* visited = nullptr);
// The same search, given up (none) once it has cost more than `budget`:
// `work` grows by its cost, the edges it looked at and the spans of its
// horizon it stepped over (which on some shapes grow like the square of what
// v sees: rows of holes, each behind the ones before it over most of its
// directions).
std::optional<std::vector<VertexRef>> visible_vertices(const Shape& shape, const ProperDiagonals& proper, VertexRef v,
                                                       const std::function<bool(VertexRef)>& wanted, std::size_t& work,
                                                       std::size_t budget);

// A triangulation of P (the constrained Delaunay one of its edges), as plain
// arrays: vertex ids run boundary by boundary (boundary k from offset[k]);
// a triangle's corners are counter-clockwise, across[i] is the triangle
// beyond the edge opposite corner i, or -1 where that edge is one of P's;
// triangles are in the order of their first vertex id, so that neighbours
// along P lie near in memory; fan lists the triangles at each vertex (those
// of vertex i from fan_start[i]).
struct Triangulation {
  struct Triangle {
    std::array<int, 3> corner;
    std::array<int, 3> across;
  };
  std::vector<IPoint> point;
  std::vector<VertexRef> vertex;
  std::vector<int> offset;
  std::vector<Triangle> triangles;
  std::vector<int> fan_start, fan;
  [[nodiscard]] int id(VertexRef v) const { return offset[static_cast<std::size_t>(v.boundary)] + v.index; }
};
// None when P is not simple on its grid (two vertices on one grid point, or
// an edge through a vertex or across another).
std::optional<Triangulation> triangulate(const Shape& shape);

// The same vertices as visible_vertices(), found by walking the triangulation
// from v: a wedge of sight is carried across open edges only, so every vertex
// met strictly inside it is seen, and nothing beyond an edge of P is looked
// at. Only vertices within max_distance of v (in grid units) are looked for;
// wanted(u) filters them.
std::vector<VertexRef> visible_vertices(const Triangulation& t, VertexRef v, double max_distance,
                                        const std::function<bool(VertexRef)>& wanted);

// repair_cuts() with what does not depend on v built once by the caller.
std::vector<Cut> repair_cuts(const Shape& shape, const FeatureIndex& index, const InvariantOrder& order,
                             const SimplifiedPolygon& simplified, const ProperDiagonals& proper, VertexRef v, int limit);

}  // namespace alphadecomp::detail
