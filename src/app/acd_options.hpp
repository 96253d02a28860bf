// The options that choose and tune the method, shared by the subcommands that
// decompose: --preset, the alpha options, --tau, --solver, --max-cuts,
// --method and the ACD options.
#pragma once
#include <CLI/CLI.hpp>

#include <string>
#include <vector>

#include "alphadecomp/alphadecomp.hpp"
#include "app/cli.hpp"

namespace alphadecomp::cli {

struct MethodArgs {
  std::string preset = to_string(kDefaultPreset);
  AlphaArgs alpha;
  DecomposeOptions cuts;
  std::string method = to_string(Method::Alpha);
  std::string acd_measure = to_string(AcdOptions{}.measure);
  std::vector<double> acd_weights{AcdWeights{}.concavity, AcdWeights{}.distance};
};

// --preset paper|natural.
void add_preset(CLI::App& cmd, std::string& preset);
// --method alpha|acd.
void add_method(CLI::App& cmd, std::string& method);
// --acd-measure sl|sp|hybrid, --acd-weights a,b.
void add_acd(CLI::App& cmd, MethodArgs& args);

// True when the option `name` exists on cmd and was given on the command line.
bool given(const CLI::App& cmd, const std::string& name);

// preset_options(args.preset), then every one of the options above that was
// given on cmd's command line put over it; --tau sets both methods' tau. The
// defaults shown by --help are the paper preset's.
Options resolve_options(const CLI::App& cmd, const MethodArgs& args);

}  // namespace alphadecomp::cli
