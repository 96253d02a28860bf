#include "app/acd_options.hpp"

#include <iostream>
#include <sstream>

namespace alphadecomp::cli {

namespace {
std::vector<std::string> preset_names() {
  std::vector<std::string> names;
  for (Preset p : all_presets()) names.emplace_back(to_string(p));
  return names;
}

// What natural sets over paper, in command-line terms, so that --help cannot
// drift from preset_options().
std::string natural_settings() {
  const PartCutOptions p = preset_options(Preset::Natural).decompose.parts;
  std::ostringstream s;
  s << "--cut-rule parts --min-strength " << p.min_strength << " --min-part-area " << p.min_part_area;
  return s.str();
}
}  // namespace

void add_preset(CLI::App& cmd, std::string& preset) {
  cmd.add_option("--preset", preset,
                 "paper: the paper's alpha-decomposition; natural: cuts closer to the ones people make (" +
                     natural_settings() +
                     "). Options given explicitly override the preset's values; the defaults shown are paper's")
      ->check(CLI::IsMember(preset_names()))
      ->capture_default_str();
}

void add_method(CLI::App& cmd, std::string& method) {
  cmd.add_option("--method", method, "alpha: alpha-decomposition; acd: approximate convex decomposition (the baseline)")
      ->check(CLI::IsMember({"alpha", "acd"}))
      ->capture_default_str();
}

void add_acd(CLI::App& cmd, MethodArgs& args) {
  cmd.add_option("--acd-measure", args.acd_measure, "ACD concavity measure: sl (straight line to the bridge), sp (shortest path inside the pocket), "
                 "hybrid (sl where the pocket is monotone along its bridge, else sp)")
      ->check(CLI::IsMember({"sl", "sp", "hybrid"}))
      ->capture_default_str();
  cmd.add_option("--acd-weights", args.acd_weights, "ACD cut score weights: concavity,distance")
      ->delimiter(',')
      ->expected(2)
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
}

bool given(const CLI::App& cmd, const std::string& name) {
  const CLI::Option* o = cmd.get_option_no_throw(name);
  return o != nullptr && o->count() > 0;
}

Method method_from(const std::string& name) { return name == "acd" ? Method::Acd : Method::Alpha; }

Options resolve_options(const CLI::App& cmd, const MethodArgs& args) {
  Options o = preset_options(parse_preset(args.preset));
  // The alpha samples: explicit samples replace the range and a range given
  // on the command line replaces the preset's explicit samples.
  FeatureOptions& f = o.features;
  const bool range = given(cmd, "--alpha-min") || given(cmd, "--alpha-max") || given(cmd, "--alpha-steps");
  if (given(cmd, "--alpha-min")) f.alpha_min = args.alpha.alpha_min;
  if (given(cmd, "--alpha-max")) f.alpha_max = args.alpha.alpha_max;
  if (given(cmd, "--alpha-steps")) f.alpha_steps = args.alpha.alpha_steps;
  if (range) f.alphas.clear();
  if (given(cmd, "--alphas")) f.alphas = parse_alphas(args.alpha.alphas);
  if (given(cmd, "--engine")) f.engine = engine_from(args.alpha.engine);
  if (f.alphas.empty() && f.alpha_min > f.alpha_max) throw InputError("--alpha-min must not exceed --alpha-max");

  if (given(cmd, "--tau")) o.decompose.tau = o.acd.tau = args.cuts.tau;
  if (given(cmd, "--solver")) o.decompose.solver = args.cuts.solver;
  if (given(cmd, "--max-cuts")) o.decompose.max_cuts = args.cuts.max_cuts;
  if (given(cmd, "--cut-rule")) o.decompose.rule = args.cuts.rule;
  if (given(cmd, "--min-strength")) o.decompose.parts.min_strength = args.cuts.parts.min_strength;
  if (given(cmd, "--min-concavity")) o.decompose.parts.min_concavity = args.cuts.parts.min_concavity;
  if (given(cmd, "--min-length")) o.decompose.parts.min_length = args.cuts.parts.min_length;
  if (given(cmd, "--min-part-area")) o.decompose.parts.min_part_area = args.cuts.parts.min_part_area;
  if (given(cmd, "--resolve-ends")) o.decompose.parts.resolve_ends = args.cuts.parts.resolve_ends;
  if (given(cmd, "--method")) o.method = method_from(args.method);
  if (given(cmd, "--acd-measure")) o.acd.measure = acd_measure_from_name(args.acd_measure);
  if (given(cmd, "--acd-weights")) {
    o.acd.weights.concavity = args.acd_weights.at(0);
    o.acd.weights.distance = args.acd_weights.at(1);
  }
  // Part cuts have their own threshold, so these options would be ignored
  // without a word; say so once, on stderr, and go on.
  if (o.method == Method::Alpha && o.decompose.rule == CutRule::PartCuts) {
    std::string unused;
    int count = 0;
    for (const char* name : {"--tau", "--solver", "--max-cuts"})
      if (given(cmd, name)) unused += std::string(count++ ? ", " : "") + name;
    if (count > 0)
      std::cerr << "alphadecomp " << cmd.get_name() << ": note: " << unused << (count > 1 ? " have" : " has")
                << " no effect on part cuts ("
                << (given(cmd, "--cut-rule") ? "--cut-rule parts" : "--preset " + std::string(to_string(o.preset)))
                << "), whose threshold is --min-strength; --cut-rule paper or --preset paper uses " << (count > 1 ? "them" : "it") << "\n";
  }
  return o;
}

}  // namespace alphadecomp::cli
