// The umbrella header: the whole pipeline behind a few free functions, with
// one Options struct (options.hpp) that holds the paper's parameters and
// their defaults.
//
//   auto shapes = alphadecomp::load("octopus-1.gif");
//   auto shape  = alphadecomp::normalize(shapes.front());
//   auto result = alphadecomp::decompose(shape);            // alpha in [0.05, 1], tau = 0.05
//   for (const auto& part : result.decomposition.components) ...
#pragma once
#include "alphadecomp/acd.hpp"
#include "alphadecomp/bridges.hpp"
#include "alphadecomp/decompose.hpp"
#include "alphadecomp/errors.hpp"
#include "alphadecomp/features.hpp"
#include "alphadecomp/geometry.hpp"
#include "alphadecomp/io.hpp"
#include "alphadecomp/options.hpp"
#include "alphadecomp/parts.hpp"
#include "alphadecomp/preset.hpp"
#include "alphadecomp/report.hpp"
#include "alphadecomp/types.hpp"
#include "alphadecomp/version.hpp"

namespace alphadecomp {

struct Result {
  FeatureSet features;
  Decomposition decomposition;
  Timings timing;
};

// Features, cuts and components of a normalised shape, timed per stage as in
// the paper's Table 1.
Result decompose(const Shape& shape, const Options& options = {});

}  // namespace alphadecomp
