// Shared pieces of the subcommands: how an input is named and loaded, how the
// alpha and tau options are spelled, and how outputs are written.
#pragma once
#include <CLI/CLI.hpp>

#include <functional>
#include <string>

#include "alphadecomp/decompose.hpp"
#include "alphadecomp/features.hpp"
#include "alphadecomp/geometry.hpp"
#include "alphadecomp/io.hpp"

namespace alphadecomp::cli {

// What a subcommand does once its options are parsed; returns the exit code.
using Action = std::function<int()>;

struct InputArgs {
  std::string path;
  std::string format;  // empty = by extension
  bool invert = false;
  std::size_t max_vertices = LoadOptions{}.max_vertices;
};
void add_input(CLI::App& cmd, InputArgs& args);

struct LoadedShape {
  Shape shape;
  std::size_t input_vertices = 0;  // before normalisation, over every polygon in the file
  std::size_t polygons = 0;        // polygons in the file
};
// The largest polygon of the input, normalised.
LoadedShape load_shape(const InputArgs& args);
LoadOptions load_options(const InputArgs& args);

struct AlphaArgs {
  double alpha_min = 0.05;
  double alpha_max = 1.0;
  int alpha_steps = FeatureOptions{}.alpha_steps;
  std::string alphas;  // "a,b,c"
  std::string engine = "medial";
};
void add_alpha(CLI::App& cmd, AlphaArgs& args);
FeatureOptions feature_options(const AlphaArgs& args);
// The samples of --alphas "a,b,c" (empty for ""); InputError for one that is not a positive number.
std::vector<double> parse_alphas(const std::string& list);
Engine engine_from(const std::string& name);

// --tau, --solver and --max-cuts, spelled the same by every subcommand that decomposes.
void add_cut_options(CLI::App& cmd, DecomposeOptions& options);

// "-" writes to stdout; anything else is written atomically.
void write_output(const std::string& path, const std::string& content);

// Registration of each subcommand; each sets `action` when it is chosen.
void add_info(CLI::App& app, Action& action);
void add_trace(CLI::App& app, Action& action);
void add_demo(CLI::App& app, Action& action);
void add_bridges(CLI::App& app, Action& action);
void add_features(CLI::App& app, Action& action);
void add_decompose(CLI::App& app, Action& action);
void add_batch(CLI::App& app, Action& action);
void add_explore(CLI::App& app, Action& action);
void add_eval(CLI::App& app, Action& action);

}  // namespace alphadecomp::cli
