#include <cmath>
#include <iostream>
#include <sstream>

#include "alphadecomp/errors.hpp"
#include "app/cli.hpp"

namespace alphadecomp::cli {

void add_input(CLI::App& cmd, InputArgs& args) {
  cmd.add_option("input", args.path, "Input file (.poly .wkt .geojson .json .png .gif .pgm .bmp), or - for stdin")
      ->required();
  cmd.add_option("--format", args.format, "Input format when it cannot come from the extension")
      ->check(CLI::IsMember({"poly", "wkt", "geojson", "json", "image"}));
  cmd.add_flag("--invert", args.invert, "Images: swap foreground and background");
  cmd.add_option("--max-vertices", args.max_vertices, "Refuse inputs with more vertices than this, in all")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
}

LoadOptions load_options(const InputArgs& args) {
  LoadOptions o;
  if (!args.format.empty()) o.format = format_from_name(args.format);
  o.invert = args.invert;
  o.max_vertices = args.max_vertices;
  return o;
}

LoadedShape load_shape(const InputArgs& args) {
  const PolygonSet polygons = load(args.path, load_options(args));
  if (polygons.empty()) throw InputError("no polygon in the input", args.path);
  LoadedShape out;
  out.polygons = polygons.size();
  bool have = false;
  for (std::size_t i = 0; i < polygons.size(); ++i) {
    out.input_vertices += polygons[i].vertex_count();
    try {
      // Several outer boundaries: keep the largest piece over all of them.
      for (Shape& s : normalize_all(polygons[i], {true})) {
        if (!have || area(s.polygon) > area(out.shape.polygon)) {
          out.shape = std::move(s);
          have = true;
        }
      }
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

void add_cut_options(CLI::App& cmd, DecomposeOptions& options) {
  cmd.add_option("--tau", options.tau, "Concavity tolerance, as a fraction of D")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd.add_option_function<std::string>(
         "--solver",
         [&options](const std::string& name) { options.solver = name == "exact" ? Solver::Exact : Solver::DynamicProgram; },
         "dp: the paper's knapsack dynamic program; exact: 0/1 program in GLPK")
      ->check(CLI::IsMember({"dp", "exact"}))
      ->default_str("dp");
  cmd.add_option("--max-cuts", options.max_cuts, "Knapsack capacity n; -1 = the smallest n that resolves every minimum")
      ->check(CLI::Range(-1, 1000000))
      ->capture_default_str();
  cmd.add_option_function<std::string>(
         "--cut-rule",
         [&options](const std::string& name) { options.rule = name == "parts" ? CutRule::PartCuts : CutRule::Paper; },
         "paper: resolve every minimum deeper than tau (Section 5); parts: make each cut whose strength is at least "
         "--min-strength (docs/algorithm.md, Part cuts)")
      ->check(CLI::IsMember({"paper", "parts"}))
      ->default_str("paper");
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

void add_alpha(CLI::App& cmd, AlphaArgs& args) {
  cmd.add_option("--alpha-min", args.alpha_min, "Smallest alpha, as a fraction of D")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd.add_option("--alpha-max", args.alpha_max, "Largest alpha, as a fraction of D")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd.add_option("--alpha-steps", args.alpha_steps,
                 "Number of geometric alpha samples; 0 = continuous (every event of the medial axis)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd.add_option("--alphas", args.alphas, "Explicit alpha samples, comma-separated (overrides the range)");
  cmd.add_option("--engine", args.engine, "Bridge engine")
      ->check(CLI::IsMember({"medial", "convolution"}))
      ->capture_default_str();
}

Engine engine_from(const std::string& name) { return name == "convolution" ? Engine::Convolution : Engine::Medial; }

std::vector<double> parse_alphas(const std::string& list) {
  std::vector<double> alphas;
  if (list.empty()) return alphas;
  std::stringstream ss(list);
  std::string item;
  while (std::getline(ss, item, ',')) {
    std::size_t used = 0;
    double a = 0;
    try {
      a = std::stod(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != item.size() || !std::isfinite(a) || a <= 0) {
      throw InputError("--alphas: '" + item + "' is not a positive number");
    }
    alphas.push_back(a);
  }
  return alphas;
}

FeatureOptions feature_options(const AlphaArgs& args) {
  FeatureOptions o;
  o.alpha_min = args.alpha_min;
  o.alpha_max = args.alpha_max;
  o.alpha_steps = args.alpha_steps;
  o.engine = engine_from(args.engine);
  o.alphas = parse_alphas(args.alphas);
  if (o.alphas.empty() && o.alpha_min > o.alpha_max) {
    throw InputError("--alpha-min must not exceed --alpha-max");
  }
  return o;
}

void write_output(const std::string& path, const std::string& content) {
  if (path == "-") {
    std::cout << content << std::flush;
  } else {
    write_file_atomic(path, content);
  }
}

}  // namespace alphadecomp::cli
