// decompose() with the time of each of its steps, for the scale benchmark
// (bench/scale_bench.cpp), which times every stage of Section 5 on its own.
#pragma once
#include "alphadecomp/decompose.hpp"

namespace alphadecomp::detail {

// Milliseconds of process CPU time and of wall time per step.
struct StageTime {
  double cpu = 0;
  double wall = 0;
};
struct DecomposeClock {
  StageTime candidates;   // P~, its CDT, properness and scores
  StageTime rejection;    // Section 5.1's early rejection
  StageTime cut_problem;  // minimum cut sets, repair cuts, conflicts
  StageTime selection;    // the DP (or the exact solver)
  StageTime leftovers;    // resolve_leftovers(): fallback and backup cuts, with any re-selection
  StageTime split;        // the components
};

// decompose(shape, features, options), filling `clock` when it is not null.
Decomposition decompose_timed(const Shape& shape, const FeatureSet& features, const DecomposeOptions& options,
                              DecomposeClock* clock);

}  // namespace alphadecomp::detail
