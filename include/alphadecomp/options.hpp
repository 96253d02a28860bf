// The parameters of the whole pipeline in one struct, with the paper's
// defaults: what the umbrella header's decompose() and the reports take.
#pragma once
#include <string>

#include "alphadecomp/acd.hpp"
#include "alphadecomp/decompose.hpp"
#include "alphadecomp/features.hpp"
#include "alphadecomp/preset.hpp"

namespace alphadecomp {

// Alpha: the paper's alpha-decomposition. Acd: its baseline, approximate
// convex decomposition (acd.hpp); no features, only `acd` is used.
enum class Method { Alpha, Acd };

// "alpha", "acd": the names on the command line, in Python and in reports.
const char* to_string(Method method);
// Inverse of to_string, case-sensitive. Throws InputError naming the choices.
Method parse_method(const std::string& name);

struct Options {
  FeatureOptions features;    // the alpha samples and the bridge engine
  DecomposeOptions decompose; // tau, the solver and the knapsack capacity
  Method method = Method::Alpha;
  AcdOptions acd;             // tau, measure and weights of --method acd
  // The preset these values started from (preset.hpp). Reports name it when
  // it is not Paper; the values above are what the pipeline uses.
  Preset preset = Preset::Paper;
};

}  // namespace alphadecomp
