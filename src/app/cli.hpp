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
#include "alphadecomp/report.hpp"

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
  // Every piece of the input: the polygons of the file in order, each
  // polygon's disjoint pieces largest first (normalize_all).
  std::vector<Shape> pieces;
  std::size_t input_vertices = 0;  // before normalisation, over every polygon in the file
  std::size_t polygons = 0;        // polygons in the file
  LeftOut left_out;                // an image's components other than the one traced
  Timings timing;                  // the load stages: read, trace, normalize, mec
};
// The input, read and normalised; nothing of it is dropped.
LoadedShape load_shape(const InputArgs& args);
// The input's only piece, for a command that shows one shape; an input of
// several pieces is refused (exit 2) with a message saying so.
const Shape& single_piece(const LoadedShape& s, const InputArgs& args, const std::string& command);
// Milliseconds since the program proper began (its static initialisation,
// after the dynamic loader is done): the `total` of a timing report.
double ms_since_start();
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
