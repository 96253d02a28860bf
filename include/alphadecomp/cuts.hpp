// Section 5 stage by stage: the simplified polygon P~, candidate cuts from its
// CDT, early rejection, minimum cut sets with their conflicts, and the cut
// selection. Each stage is a pure function so it can be tested alone;
// decompose() chains them.
#pragma once
#include <string>
#include <utility>
#include <vector>

#include "alphadecomp/decompose.hpp"
#include "alphadecomp/features.hpp"
#include "alphadecomp/geometry.hpp"

namespace alphadecomp {

// ---------------------------------------------------------------- P~ and candidates

// P~ (Section 5.1): P with every pocket vertex replaced by the pocket minima.
// rings[k] lists, in boundary order, the indices of boundary k of P that P~
// keeps. A boundary that would keep fewer than 3 vertices is dropped (empty).
struct SimplifiedPolygon {
  std::vector<std::vector<int>> rings;
};

SimplifiedPolygon simplified_polygon(const Shape& shape, const FeatureSet& features);

using VertexPair = std::pair<VertexRef, VertexRef>;

// The diagonals of the constrained Delaunay triangulation of P~: edges between
// two P~ vertices that lie inside P~ and are not P~ boundary edges. Where
// cocircular vertices leave a choice, it is made by geometry (shortest chords
// first, then by their ends' distances from P's centroid), so every symmetry
// of the plane maps the result onto its own. Each pair has first < second; the
// list is sorted.
std::vector<VertexPair> cdt_diagonals(const Shape& shape, const SimplifiedPolygon& simplified);

// For each pair, whether the segment is a proper diagonal of P: the open
// segment lies strictly inside P (so it touches no boundary, holes included).
// Exact on shape.grid; a uniform grid of P's edges keeps it near-linear.
std::vector<char> proper_diagonals(const Shape& shape, const std::vector<VertexPair>& pairs);

// Eq. 3: (concavity(s) + concavity(t)) / l, l in units of D.
Cut make_cut(const Shape& shape, const FeatureSet& features, VertexRef s, VertexRef t);

struct CandidateCuts {
  std::vector<Cut> cuts;  // the proper ones, canonical order
  int candidates = 0;     // every CDT diagonal of P~
  int improper = 0;       // those that were not proper diagonals of P
};

CandidateCuts candidate_cuts(const Shape& shape, const FeatureSet& features);

// ---------------------------------------------------------------- early rejection

struct Rejection {
  std::vector<Cut> kept;  // canonical order
  int rejected = 0;       // the sum of the four rules below
  int outside = 0;        // joins two vertices outside pockets
  int subtree = 0;        // joins two minima in one subtree of the hierarchy
  int tolerable = 0;      // joins no intolerable minimum, so resolves nothing that must be
  int pruned = 0;         // a minimum's cut to the outside beyond its backup and partners
};

// Section 5.1's early rejection (docs/algorithm.md, "Early rejection", has the exact rules):
// intolerable means concavity > tau.
Rejection early_rejection(const Shape& shape, const FeatureSet& features, const std::vector<Cut>& cuts, double tau);

// ---------------------------------------------------------------- angles at a vertex

// Whether the cuts incident to v split the angle of P at v so that no reflex
// angle (> pi) is left; a straight angle counts as resolved, as in
// is_reflex(). Cuts not incident to v are ignored. A vertex that is not reflex
// is resolved by no cut at all.
bool resolves(const Shape& shape, VertexRef v, const std::vector<Cut>& cuts);

// ---------------------------------------------------------------- cut sets (Section 5.2)

struct CutSet {
  VertexRef vertex;            // the intolerable pocket minimum it resolves
  std::vector<int> diagonals;  // one or two indices into the diagonal list, ascending
};

// The minimum cut sets of v among `diagonals` (those incident to v are used):
// sets of at most two diagonals that resolve v and from which no diagonal can
// be removed. Empty when v is not reflex. Ordered by their diagonal indices.
std::vector<CutSet> minimum_cut_sets(const Shape& shape, VertexRef v, const std::vector<Cut>& diagonals);

// Conflicting pairs (i < j, sorted) of cut sets: two cut sets of one vertex;
// and a cut set C of v containing a diagonal vw that alone is a cut set of w
// conflicts with every other cut set of w (Fig. 6: {vx,vz} conflicts with
// {xa,xb} and {xc,xb}, but {xv} does not conflict with {vy}).
std::vector<std::pair<int, int>> conflicting_cut_sets(const std::vector<Cut>& diagonals,
                                                      const std::vector<CutSet>& sets);

// Repair for a reflex minimum that no kept diagonal resolves: up to `limit`
// proper diagonals of P from v to vertices of P~ that resolve v alone, best
// score first (docs/algorithm.md, "Cut sets and conflicts").
std::vector<Cut> repair_cuts(const Shape& shape, const FeatureSet& features, VertexRef v, int limit);

// Two proper diagonals of P cross (they meet other than at a shared endpoint).
bool diagonals_cross(const Shape& shape, const Cut& a, const Cut& b);

// The selection problem of Section 5.3.
struct CutProblem {
  std::vector<Cut> diagonals;          // C: the cuts in some cut set, canonical order
  std::vector<VertexRef> intolerable;  // reflex minima with concavity > tau, ascending
  // By vertex, most concave first, then singles before pairs, each by score,
  // highest first; ties by the vertices' distances from P's centroid, so that
  // no symmetry of the plane changes the order (the selection's sweep is greedy).
  std::vector<CutSet> sets;
  // conflicting_cut_sets(), plus every pair of cut sets whose diagonals cross
  // (only repair cuts can cross another candidate).
  std::vector<std::pair<int, int>> conflicts;
  int repaired = 0;                    // minima that only repair cuts can resolve
};

// kRepairCuts bounds the repair cuts per minimum.
inline constexpr int kRepairCuts = 3;
CutProblem cut_problem(const Shape& shape, const FeatureSet& features, const std::vector<Cut>& kept, double tau);

// ---------------------------------------------------------------- selection (Section 5.3)

struct Selection {
  std::vector<int> sets;       // chosen cut sets, ascending
  std::vector<int> diagonals;  // their union, ascending
  int resolved = 0;            // intolerable minima with a chosen cut set
  double objective = 0;        // total score of `diagonals`
  int capacity = 0;            // the n that was used
};

// Resolves as many intolerable minima as possible (all, when they can be) and,
// among those selections, maximises the total score of the union of the chosen
// cut sets, with no two conflicting sets and at most `capacity` diagonals.
// capacity < 0: the smallest n at which the solver resolves its most minima.
// Solver::DynamicProgram is Eqs. 4-5; Solver::Exact is a 0/1 program in GLPK.
// time_limit_ms > 0 bounds each GLPK solve (Exact only); reaching it throws
// LimitError("GLPK time limit ...") with bound() == time_limit_ms.
Selection select_cuts(const CutProblem& problem, Solver solver, int capacity = -1, int time_limit_ms = 0);

// "" when `s` satisfies every constraint of `problem` at `capacity` and its
// counts and objective are consistent; otherwise the first problem found.
std::string check_selection(const CutProblem& problem, const Selection& s, int capacity);

}  // namespace alphadecomp
