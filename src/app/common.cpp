#include <unistd.h>

#include <charconv>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <limits>
#include <sstream>

#include "alphadecomp/errors.hpp"
#include "alphadecomp/limits.hpp"
#include "app/cli.hpp"

namespace alphadecomp::cli {
namespace {

std::string shortest(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

bool parse_number(const std::string& text, double& v) {
  const char* end = text.data() + text.size();
  auto [ptr, ec] = std::from_chars(text.data(), end, v);
  return ec == std::errc() && ptr == end && std::isfinite(v);
}

}  // namespace

CLI::Validator number_in(double lo, double hi, bool lo_open) {
  const bool bounded = hi != std::numeric_limits<double>::infinity();
  const std::string range = bounded ? "in [" + shortest(lo) + ", " + shortest(hi) + "]"
                                    : std::string(lo_open ? "> " : ">= ") + shortest(lo);
  const std::string wanted = bounded ? "a number from " + shortest(lo) + " to " + shortest(hi) : "a number " + range;
  return CLI::Validator(
      [lo, hi, lo_open, wanted](std::string& text) -> std::string {
        double v = 0;
        if (!parse_number(text, v)) return "'" + text + "' is not a finite number";
        if (v < lo || (lo_open && v == lo) || v > hi) return "must be " + wanted + ", got " + text;
        return "";
      },
      range);
}

CLI::Validator integer_in(long long lo, long long hi) {
  const bool bounded = hi < kUnbounded;
  return CLI::Validator(
      [lo, hi, bounded](std::string& text) -> std::string {
        long long v = 0;
        const char* end = text.data() + text.size();
        auto [ptr, ec] = std::from_chars(text.data(), end, v);
        const bool whole = ec == std::errc() && ptr == end;
        // Past what a long long holds, an unbounded option has its bound after all.
        const bool too_large = ec == std::errc::result_out_of_range && text.front() != '-';
        if (!whole || v < lo || v > hi)
          return (bounded || too_large
                      ? "must be an integer from " + std::to_string(lo) + " to " + std::to_string(hi)
                      : "must be an integer >= " + std::to_string(lo)) +
                 ", got " + text;
        return "";
      },
      bounded ? "in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]" : ">= " + std::to_string(lo));
}

void add_limits(CLI::App& cmd, LimitArgs& args) {
  cmd.add_option("--max-vertices", args.max_vertices, "Refuse inputs with more vertices than this, in all")
      ->capture_default_str()
      ->check(integer_in(1, std::numeric_limits<int>::max()));
  cmd.add_option("--max-input-bytes", args.max_input_bytes, "Refuse input files larger than this")
      ->capture_default_str()
      ->check(integer_in(1, kUnbounded));
  cmd.add_option("--max-image-pixels", args.max_image_pixels,
                 "Refuse images with more pixels than this (width x height, from the header)")
      ->capture_default_str()
      ->check(integer_in(1, kUnbounded));
}

void apply_limits(const LimitArgs& args, LoadOptions& o) {
  o.max_vertices = args.max_vertices;
  o.max_input_bytes = args.max_input_bytes;
  o.max_image_pixels = args.max_image_pixels;
}

void add_input(CLI::App& cmd, InputArgs& args) {
  cmd.add_option("input", args.path, "Input file (.poly .wkt .geojson .json .png .gif .pgm .bmp), or - for stdin")
      ->required();
  cmd.add_option("--format", args.format, "Input format when it cannot come from the extension")
      ->check(CLI::IsMember({"poly", "wkt", "geojson", "json", "image"}));
  cmd.add_flag("--invert", args.invert, "Images: swap foreground and background");
  add_limits(cmd, args.limits);
}

LoadOptions load_options(const InputArgs& args) {
  LoadOptions o;
  if (!args.format.empty()) o.format = format_from_name(args.format);
  o.invert = args.invert;
  apply_limits(args.limits, o);
  return o;
}

namespace {
// Set while the program's statics are initialised, before main().
const std::chrono::steady_clock::time_point g_started = std::chrono::steady_clock::now();
}  // namespace

LoadedShape load_shape(const InputArgs& args) {
  LoadedShape out;
  LoadReport report;
  const PolygonSet polygons = load(args.path, load_options(args), report);
  if (polygons.empty()) throw InputError("no polygon in the input", args.path);
  out.polygons = polygons.size();
  out.timing.read = report.read_ms;
  out.timing.trace = report.trace_ms;
  out.left_out = {report.components_left_out, static_cast<double>(report.pixels_left_out)};
  for (std::size_t i = 0; i < polygons.size(); ++i) {
    out.input_vertices += polygons[i].vertex_count();
    try {
      NormalizeTiming t;
      for (Shape& s : normalize_all(polygons[i], t)) out.pieces.push_back(std::move(s));
      out.timing.normalize += t.normalize_ms;
      out.timing.mec += t.mec_ms;
    } catch (const InputError& e) {
      // Geometry errors do not know the file; name it, and the polygon when
      // the file holds several.
      if (!e.file().empty()) throw;
      const std::string where = polygons.size() > 1 ? "polygon " + std::to_string(i + 1) + ": " : "";
      throw InputError(where + e.message(), args.path, e.line(), e.vertex());
    }
  }
  return out;
}

const Shape& single_piece(const LoadedShape& s, const InputArgs& args, const std::string& command) {
  if (s.pieces.size() != 1)
    throw InputError(command + " shows one shape, and the input falls into " + std::to_string(s.pieces.size()) +
                         " disjoint pieces (decompose, info, bridges and features handle several)",
                     args.path);
  return s.pieces.front();
}

double ms_since_start() {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - g_started).count();
}

namespace {
// An option whose value is one of an enum's names: checked against them
// before anything runs, parsed into `value`, its default shown by name.
template <class E>
void add_choice(CLI::App& cmd, const std::string& name, E& value, E (*parse)(const std::string&),
                std::vector<std::string> choices, const std::string& help) {
  cmd.add_option_function<std::string>(name, [&value, parse](const std::string& text) { value = parse(text); }, help)
      ->check(CLI::IsMember(std::move(choices)))
      ->default_str(to_string(value));
}
}  // namespace

void add_tau(CLI::App& cmd, double& tau, const std::string& help) {
  cmd.add_option("--tau", tau, help)
      ->check(number_in(0, std::numeric_limits<double>::infinity(), false))
      ->capture_default_str();
}

void add_cut_options(CLI::App& cmd, DecomposeOptions& options) {
  add_tau(cmd, options.tau, "Concavity tolerance, as a fraction of D");
  add_solver(cmd, options.solver);
  add_max_cuts(cmd, options.max_cuts);
  add_choice(cmd, "--cut-rule", options.rule, parse_cut_rule, names_of(CutRule::Paper, CutRule::PartCuts),
             "paper: resolve every minimum deeper than tau (Section 5); parts: make each cut whose strength is at "
             "least --min-strength (docs/algorithm.md, Part cuts)");
  cmd.add_option("--min-strength", options.parts.min_strength,
                 "parts rule: the least strength of a cut (concavities of its reflex ends over its length)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd.add_option("--min-concavity", options.parts.min_concavity,
                 "parts rule: minima shallower than this fraction of D count as no concavity")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd.add_option("--min-length", options.parts.min_length, "parts rule: no cut shorter than this fraction of D")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd.add_option("--min-part-area", options.parts.min_part_area,
                 "parts rule: no cut that leaves a part of less than this fraction of the shape's area")
      ->check(CLI::Range(0.0, 0.5))
      ->capture_default_str();
  cmd.add_option("--resolve-ends", options.parts.resolve_ends,
                 "parts rule: true = an end's concavity counts only when the cut resolves it (one cut per minimum)")
      ->capture_default_str();
}

void add_solver(CLI::App& cmd, Solver& solver) {
  add_choice(cmd, "--solver", solver, parse_solver, names_of(Solver::DynamicProgram, Solver::Exact),
             "dp: the paper's knapsack dynamic program; exact: 0/1 program in GLPK");
}

void add_max_cuts(CLI::App& cmd, int& max_cuts) {
  cmd.add_option("--max-cuts", max_cuts, "Knapsack capacity n; -1 = the smallest n that resolves every minimum")
      ->check(integer_in(-1, kMaxCuts))
      ->capture_default_str();
}

void add_jobs(CLI::App& cmd, int& jobs, int least, const std::string& help) {
  cmd.add_option("-j,--jobs", jobs, help)->check(integer_in(least, kMaxJobs))->capture_default_str();
}

CLI::Validator alpha_value() { return number_in(kMinAlpha, kMaxAlpha, false); }

void add_alpha(CLI::App& cmd, AlphaArgs& args) {
  cmd.add_option("--alpha-min", args.alpha_min, "Smallest alpha, as a fraction of D")
      ->check(alpha_value())
      ->capture_default_str();
  cmd.add_option("--alpha-max", args.alpha_max, "Largest alpha, as a fraction of D")
      ->check(alpha_value())
      ->capture_default_str();
  cmd.add_option("--alpha-steps", args.alpha_steps,
                 "Number of geometric alpha samples; 0 = continuous (every event of the medial axis)")
      ->check(integer_in(0, kMaxAlphaSamples))
      ->capture_default_str();
  cmd.add_option("--alphas", args.alphas, "Explicit alpha samples, comma-separated (overrides the range)");
  add_engine(cmd, args.engine);
}

void add_engine(CLI::App& cmd, Engine& engine) {
  add_choice(cmd, "--engine", engine, parse_engine, names_of(Engine::Medial, Engine::Convolution),
             "Bridge engine: medial (the exterior medial axis) or convolution (the paper's own route)");
}

std::vector<double> parse_alphas(const std::string& list) {
  std::vector<double> alphas;
  if (list.empty()) return alphas;
  std::stringstream ss(list);
  std::string item;
  while (std::getline(ss, item, ',')) {
    double a = 0;
    if (!parse_number(item, a) || a <= 0) throw InputError("--alphas: '" + item + "' is not a positive number");
    if (a < kMinAlpha || a > kMaxAlpha)
      throw InputError("--alphas: must be numbers from " + shortest(kMinAlpha) + " to " + shortest(kMaxAlpha) +
                       ", got " + item);
    if (alphas.size() == static_cast<std::size_t>(kMaxAlphaSamples))
      throw InputError("--alphas: more than the " + std::to_string(kMaxAlphaSamples) + " samples supported");
    alphas.push_back(a);
  }
  return alphas;
}

FeatureOptions feature_options(const AlphaArgs& args) {
  FeatureOptions o;
  o.alpha_min = args.alpha_min;
  o.alpha_max = args.alpha_max;
  o.alpha_steps = args.alpha_steps;
  o.engine = args.engine;
  o.alphas = parse_alphas(args.alphas);
  if (o.alphas.empty() && o.alpha_min > o.alpha_max) {
    throw InputError("--alpha-min must not exceed --alpha-max");
  }
  return o;
}

void check_outputs(const std::vector<std::string>& paths, const std::string& input) {
  check_output_paths(paths, {input});
}

void write_all(OutputFile a, OutputFile b, OutputFile c) {
  std::vector<OutputFile> wanted;
  for (OutputFile* o : {&a, &b, &c})
    if (!o->path.empty()) wanted.push_back(std::move(*o));
  write_outputs(wanted);
}

void prepare_folder(const std::string& dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const auto status = fs::status(dir, ec);
  if (fs::exists(status) && !fs::is_directory(status)) throw InputError("the output is not a folder", dir);
  fs::create_directories(dir, ec);
  if (ec) throw InputError("cannot create the output folder: " + ec.message(), dir);
  if (::access(dir.c_str(), W_OK | X_OK) != 0) throw InputError("cannot write into the output folder", dir);
}

}  // namespace alphadecomp::cli
