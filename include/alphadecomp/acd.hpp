// The paper's baseline (Section 6.1, Fig. 10): approximate convex
// decomposition (ACD, Lien and Amato, CGTA 35, 2006). Holes are joined to the
// boundary first; then the most concave notch is resolved, again and again,
// until every component's concavity is at most tau * D.
#pragma once
#include <string>

#include "alphadecomp/decompose.hpp"
#include "alphadecomp/geometry.hpp"

namespace alphadecomp {

// How the concavity of a pocket vertex is measured against its bridge (an
// edge of the convex hull that is not an edge of the component).
// StraightLine: the distance to the bridge segment (ACD's SL-concavity).
// ShortestPath: the length of the shortest path to the bridge that stays
// inside the pocket (SP-concavity); never less than SL.
// Hybrid: SL for a pocket that is monotone along its bridge (where SL equals
// SP and is cheaper), SP for the others.
enum class AcdMeasure { StraightLine, ShortestPath, Hybrid };

struct AcdWeights {
  // A cut from the notch r to a vertex x scores
  //   concavity * min(1, concavity(x) / concavity(r)) - distance * |rx| / D,
  // so cuts that also reach another concave vertex and short cuts are preferred.
  double concavity = 0.5;
  double distance = 0.5;
};

struct AcdOptions {
  double tau = 0.05;  // fraction of D, the diameter of the minimum enclosing circle
  AcdMeasure measure = AcdMeasure::StraightLine;
  AcdWeights weights;
};

// The ACD of a normalised shape. Every cut joins two vertices of P (no Steiner
// points), so the result passes check() with an empty FeatureSet. In the stats,
// `candidates` counts the cuts scored, `rejected` those that were not diagonals,
// `unresolved` the components left above tau (only when a notch has no
// diagonal at all) and `objective` the total score. Throws InputError for a
// negative or non-finite tau or weight.
Decomposition acd_decompose(const Shape& shape, const AcdOptions& options = {});

// check() with no pocket minima, then every component's concavity <= tau * D
// (with a relative slack of 1e-9 for the rounding of distances). "" when all
// hold, otherwise the first problem.
std::string check_acd(const Shape& shape, const Decomposition& d, const AcdOptions& options = {});

// The concavity of one component in its own units: the largest concavity
// (under `measure`) of a vertex in a pocket; 0 for a convex polygon. A polygon
// with holes is never approximately convex here, so it returns +infinity.
// The outer ring may be weakly simple (a hole joined by a cut walked twice).
double max_component_concavity(const Polygon& component, AcdMeasure measure = AcdMeasure::StraightLine);

// The measure's name in reports and on the command line: "sl", "sp", "hybrid".
const char* to_string(AcdMeasure measure);
// Inverse of to_string, case-sensitive. Throws InputError naming the choices.
AcdMeasure parse_acd_measure(const std::string& name);

}  // namespace alphadecomp
