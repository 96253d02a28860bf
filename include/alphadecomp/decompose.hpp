// Section 5: candidate cuts, cut sets, selection, and the split into components.
#pragma once
#include <string>
#include <vector>

#include "alphadecomp/features.hpp"
#include "alphadecomp/geometry.hpp"

namespace alphadecomp {

// A diagonal of P between two of its vertices.
struct Cut {
  VertexRef from;
  VertexRef to;
  Point a;
  Point b;
  double score = 0;  // Eq. 3, with concavities as fractions of D and length in units of D
};

enum class Solver { DynamicProgram, Exact };

// "dp", "exact": the names on the command line, in Python and in reports.
const char* to_string(Solver solver);
// Inverse of to_string, case-sensitive. Throws InputError naming the choices.
Solver parse_solver(const std::string& name);

// Which cuts are made. Paper: every pocket minimum deeper than tau is resolved
// and the knapsack of Section 5.3 picks the cut sets. PartCuts: each cut is
// judged on its own strength in the part it would split (part_cuts.hpp);
// tau, solver and max_cuts are then not used.
enum class CutRule { Paper, PartCuts };

// "paper", "parts": the names on the command line and in reports.
const char* to_string(CutRule rule);
// Inverse of to_string, case-sensitive. Throws InputError naming the choices.
CutRule parse_cut_rule(const std::string& name);

// The parameters of CutRule::PartCuts (part_cuts.hpp).
struct PartCutOptions {
  // A cut is made while its strength is at least this: the concavities of its
  // ends that are still reflex in the part it lies in, summed, over its length
  // (Eq. 3, concavities and length in units of D, so the ratio has no unit).
  double min_strength = 0.3;
  // Minima shallower than this fraction of D count as no concavity (the noise
  // floor: the features stage reports hundreds of pixel-step minima).
  double min_concavity = 0.005;
  // Diagonals shorter than this fraction of D are not cut.
  double min_length = 0;
  // A cut is made only when both parts it leaves keep at least this fraction
  // of P's area (Hoffman and Singh's relative area: a sliver is no part).
  // A part's area is measured within its outer boundary; a cut that splits
  // nothing off (it joins a hole to the rest) is never stopped.
  double min_part_area = 0;
  // An end's concavity counts only when the cut resolves it (leaves no angle
  // above pi there), so a minimum takes one cut; otherwise it counts while the
  // cut runs through the angle above pi that is left.
  bool resolve_ends = false;
};

struct DecomposeOptions {
  double tau = 0.05;            // fraction of D
  Solver solver = Solver::DynamicProgram;
  int max_cuts = -1;            // knapsack capacity n; -1 = automatic
  CutRule rule = CutRule::Paper;
  PartCutOptions parts;         // CutRule::PartCuts only
};

struct CutStats {
  int candidates = 0;           // CDT diagonals of P~
  int improper = 0;             // candidates that were not proper diagonals of P
  int rejected = 0;             // removed by the early rejection of Section 5.1
  int cut_sets = 0;
  int conflicts = 0;
  int unresolved = 0;           // intolerable minima no cut set could resolve
  int repaired = 0;             // intolerable minima only repair cuts (not CDT diagonals) resolve
  int steiner = 0;              // cuts that end at a Steiner point on an edge of P (docs/algorithm.md, "Steiner cuts")
  int backups = 0;              // chosen two-cut sets replaced by one backup cut (docs/algorithm.md, Cuts)
  double objective = 0;         // total score of the chosen cuts
};

struct Decomposition {
  std::vector<Polygon> components;  // canonical order
  std::vector<Cut> cuts;            // canonical order
  CutStats stats;
  // Empty unless a cut ends at a Steiner point: then P with those points
  // inserted into its edges (every original vertex keeps its boundary, vertex 0
  // stays first), and every cut's VertexRefs index this polygon, not P.
  Polygon refined;
};

Decomposition decompose(const Shape& shape, const FeatureSet& features, const DecomposeOptions& options = {});

// Splits P along the given cuts (proper diagonals between vertices of P; they may share endpoints
// but do not cross) into polygons with holes. A hole joined to the outer boundary (or to other
// holes) by cuts becomes part of an outer boundary. Components in canonical order.
// A cut that joins a hole to the rest without closing a loop is walked twice, once each way: the
// ring goes along the cut, around the hole and back (weakly simple). P must be normalised (its
// vertices on the grid of its bounding box); throws GeometryError for a cut that names a missing
// vertex, is not strictly inside P at its ends, or overlaps another cut.
std::vector<Polygon> split(const Polygon& p, const std::vector<Cut>& cuts);
// Outer CCW starting at lexicographically smallest vertex, holes CW likewise and sorted,
// components sorted by their outer ring (then holes), compared vertex by vertex.
void canonicalize(std::vector<Polygon>& components);

// "" when every cut joins two vertices of P (its a and b are those vertices), its open segment
// lies strictly inside P, and no two cuts cross, overlap or repeat; otherwise the first problem.
// Exact on shape.grid. check() runs this first.
std::string check_cuts(const Shape& shape, const std::vector<Cut>& cuts);

// When `refined` is P with extra vertices that lie exactly inside P's edges (same boundaries, the
// original vertices in order from index 0, on shape.grid), fills `out` with the refined shape
// (same grid, circle, diameter) and `out_features` with the features re-indexed to it, and
// returns ""; otherwise the first problem. check() runs this for a Decomposition with `refined`.
std::string refined_view(const Shape& shape, const FeatureSet& features, const Polygon& refined, Shape& out,
                         FeatureSet& out_features);

// Invariant checker, run by every test and by --check. Returns "" when the
// decomposition tiles P exactly, each component is simple, each cut lies in P
// and every intolerable pocket minimum is resolved; otherwise the first problem.
std::string check(const Shape& shape, const FeatureSet& features, const Decomposition& d,
                  const DecomposeOptions& options = {});

}  // namespace alphadecomp
