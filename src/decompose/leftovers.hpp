// The last stage of Section 5 before the split: the intolerable minima that
// the selected cut sets leave reflex. Section 5.1's backup cut, generalised
// (docs/algorithm.md §Steiner cuts): a cut from each such minimum to the
// nearest boundary point in its reflex cone, or two diagonals where no grid
// point of the cone can be reached, with the selection run again around the
// cuts that must come first.
#pragma once
#include <vector>

#include "alphadecomp/cuts.hpp"
#include "alphadecomp/decompose.hpp"

namespace alphadecomp::detail {

struct Leftovers {
  std::vector<Cut> cuts;  // every cut, in canonical order, indexed to `refined` when it is not empty
  Polygon refined;        // P with the Steiner points inserted; empty when there are none
  int unresolved = 0;     // intolerable minima still reflex
  int backups = 0;        // two-cut sets replaced by one Steiner cut
  int steiner = 0;        // cuts that end at a Steiner point
  int repaired = 0;       // as CutStats::repaired, for the problem of the final selection
  double objective = 0;   // the sum of the cuts' scores
};

// The selected cuts with the fallback cuts for the minima they leave reflex.
// A fixed capacity (options.max_cuts >= 0) is the user's cut budget: then no
// fallback cut is added and the selection's cuts stand alone.
Leftovers resolve_leftovers(const Shape& shape, const FeatureSet& features, const DecomposeOptions& options,
                            const Rejection& rejection, const CutProblem& problem, const Selection& selection);

}  // namespace alphadecomp::detail
