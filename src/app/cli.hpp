// Shared pieces of the subcommands: how an input is named and loaded, how the
// options are spelled and checked, and how outputs are written.
#pragma once
#include <CLI/CLI.hpp>

#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "alphadecomp/decompose.hpp"
#include "alphadecomp/features.hpp"
#include "alphadecomp/geometry.hpp"
#include "alphadecomp/io.hpp"
#include "alphadecomp/report.hpp"

namespace alphadecomp::cli {

// What a subcommand does once its options are parsed; returns the exit code.
using Action = std::function<int()>;

// Checks of option values with messages in the option's terms: "--tau: must
// be a number >= 0, got -1". lo_open excludes lo itself; hi may be infinity.
CLI::Validator number_in(double lo, double hi, bool lo_open);
// hi = kUnbounded: no upper bound but what a long long holds.
inline constexpr long long kUnbounded = std::numeric_limits<long long>::max();
CLI::Validator integer_in(long long lo, long long hi);

// The names of an option's choices (to_string of each), for CLI::IsMember:
// a choice is spelt once, next to its enum.
template <class... E>
std::vector<std::string> names_of(E... values) {
  return {to_string(values)...};
}

// --max-vertices, --max-input-bytes, --max-image-pixels (limits.hpp).
struct LimitArgs {
  std::size_t max_vertices = LoadOptions{}.max_vertices;
  std::uint64_t max_input_bytes = LoadOptions{}.max_input_bytes;
  std::uint64_t max_image_pixels = LoadOptions{}.max_image_pixels;
};
void add_limits(CLI::App& cmd, LimitArgs& args);
void apply_limits(const LimitArgs& args, LoadOptions& options);

struct InputArgs {
  std::string path;
  std::string format;  // empty = by extension
  bool invert = false;
  LimitArgs limits;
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
  Engine engine = FeatureOptions{}.engine;
};
// --alpha-min, --alpha-max, --alpha-steps, --alphas and --engine.
void add_alpha(CLI::App& cmd, AlphaArgs& args);
// --engine medial|convolution.
void add_engine(CLI::App& cmd, Engine& engine);
FeatureOptions feature_options(const AlphaArgs& args);
// The samples of --alphas "a,b,c" (empty for ""); InputError for one that is not a positive number.
std::vector<double> parse_alphas(const std::string& list);
// The range of one alpha value (--alpha of bridges).
CLI::Validator alpha_value();

// --tau, spelled the same by every subcommand; `help` says what tau does there.
void add_tau(CLI::App& cmd, double& tau, const std::string& help);
// --solver dp|exact.
void add_solver(CLI::App& cmd, Solver& solver);
// --max-cuts, the knapsack capacity.
void add_max_cuts(CLI::App& cmd, int& max_cuts);
// The cut options of every subcommand that decomposes: --tau, --solver,
// --max-cuts, --cut-rule and the thresholds of the parts rule.
void add_cut_options(CLI::App& cmd, DecomposeOptions& options);
// -j, --jobs from `least` to kMaxJobs.
void add_jobs(CLI::App& cmd, int& jobs, int least, const std::string& help);

// Before any work: InputError when two outputs name the same file or one
// names the input (empty paths are outputs not asked for).
void check_outputs(const std::vector<std::string>& paths, const std::string& input);
// Writes the outputs with a path, all or none ("-" is stdout, written last).
// Taken by value: a caller moves its texts in (a report of a large shape is
// megabytes, and each copy of it costs fresh pages).
void write_all(OutputFile a, OutputFile b = {}, OutputFile c = {});
// Creates an output folder; InputError when the path is a file (or a
// device), cannot be created or cannot be written into.
void prepare_folder(const std::string& dir);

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
