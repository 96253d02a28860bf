// The umbrella header: the whole pipeline behind a few free functions, with
// one Options struct that holds the paper's parameters and their defaults.
//
//   auto shapes = alphadecomp::load("octopus-1.gif");
//   auto shape  = alphadecomp::normalize(shapes.front());
//   auto result = alphadecomp::decompose(shape);            // alpha in [0.05, 1], tau = 0.05
//   for (const auto& part : result.decomposition.components) ...
#pragma once
#include "alphadecomp/acd.hpp"
#include "alphadecomp/bridges.hpp"
#include "alphadecomp/decompose.hpp"
#include "alphadecomp/draw.hpp"
#include "alphadecomp/errors.hpp"
#include "alphadecomp/features.hpp"
#include "alphadecomp/geometry.hpp"
#include "alphadecomp/io.hpp"
#include "alphadecomp/parts.hpp"
#include "alphadecomp/preset.hpp"
#include "alphadecomp/report.hpp"
#include "alphadecomp/types.hpp"
#include "alphadecomp/version.hpp"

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

struct Result {
  FeatureSet features;
  Decomposition decomposition;
  Timings timing;
};

// Features, cuts and components of a normalised shape, timed per stage as in
// the paper's Table 1.
Result decompose(const Shape& shape, const Options& options = {});

}  // namespace alphadecomp
