// The Steiner fallback of decompose(): a cut from an intolerable pocket minimum
// to a point on an edge of P, for minima that no vertex-to-vertex cut set
// resolves (docs/algorithm.md §Steiner cuts).
#pragma once
#include <optional>
#include <utility>
#include <vector>

#include "alphadecomp/decompose.hpp"
#include "cuts/internal.hpp"

namespace alphadecomp::detail {

// A cut from vertex `from` of P to grid point `q` on edge (boundary, edge) of P.
// `vertex` is the vertex of P at q when q is one (then no point is inserted).
struct SteinerCut {
  VertexRef from;
  int boundary = 0;
  int edge = 0;
  IPoint q;
  std::optional<VertexRef> vertex;
  double score = 0;  // Eq. 3: concavity(from) (+ concavity at q) over the length in units of D
};

using Segment = std::pair<IPoint, IPoint>;

// What every fallback search of one decompose() shares: the minima by
// vertex and one index of P's edges (with its properness test).
struct SteinerContext {
  SteinerContext(const Shape& shape, const FeatureSet& features);
  SteinerContext(const SteinerContext&) = delete;
  SteinerContext& operator=(const SteinerContext&) = delete;
  const Shape& shape;
  FeatureIndex features;
  EdgeIndex edges;
  ProperDiagonals proper;
};

// The cut from the reflex vertex v to the nearest point of P's boundary inside
// v's reflex cone (the cone bounded by the extensions of v's two edges), moved
// to a grid point on that edge, so that the one cut leaves v no reflex angle.
// Exact on shape.grid: the cut is a proper segment of P and meets none of the
// `obstacles` (other cuts) except at a shared end. nullopt when no grid point
// of the nearest edges qualifies.
// Cuts already at v (`at_v`; others are ignored) narrow the cone to the one
// angle above pi that they leave.
std::optional<SteinerCut> steiner_cut(const Shape& shape, const FeatureSet& features, VertexRef v,
                                      const std::vector<Segment>& obstacles, const std::vector<Cut>& at_v = {});
std::optional<SteinerCut> steiner_cut(const SteinerContext& context, VertexRef v, const std::vector<Segment>& obstacles,
                                      const std::vector<Cut>& at_v = {});

// The second fallback, for a minimum whose reflex cone holds no grid point that
// one cut can reach (arbitrary float polygons: hole2.poly): the best minimum
// cut set, of at most two proper diagonals of P from v to vertices of P, that
// meets none of the `obstacles` except at a shared end. Fewest cuts first,
// then the highest total Eq. 3 score. Empty when there is none.
std::vector<Cut> vertex_cut_set(const Shape& shape, const FeatureSet& features, VertexRef v,
                                const std::vector<Segment>& obstacles);
std::vector<Cut> vertex_cut_set(const SteinerContext& context, VertexRef v, const std::vector<Segment>& obstacles);

// P with the Steiner points inserted, and where every vertex of P and every
// Steiner cut's end went.
struct Refinement {
  Polygon polygon;
  std::vector<std::vector<int>> index;  // [boundary][old index] -> new index
  std::vector<VertexRef> targets;       // per SteinerCut, its end q in `polygon`
};
Refinement refine(const Shape& shape, const std::vector<SteinerCut>& cuts);

}  // namespace alphadecomp::detail
