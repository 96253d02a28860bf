// The options' presets, and the names of every option enum.
#include "alphadecomp/preset.hpp"

#include <initializer_list>
#include <optional>

#include "alphadecomp/alphadecomp.hpp"
#include "io/io_detail.hpp"

namespace alphadecomp {

Options preset_options(Preset preset) {
  Options o;
  o.preset = preset;
  switch (preset) {
    case Preset::Paper:
      break;
    case Preset::Natural:
      // The paper's features, with each cut made on its own strength in the
      // part it splits, and none that leaves a part under 1% of the area
      // (part_cuts.hpp). min_strength and min_part_area were chosen by
      // class-level cross-validation on the human decompositions
      // (docs/results.md).
      o.decompose.rule = CutRule::PartCuts;
      o.decompose.parts = PartCutOptions{};
      o.decompose.parts.min_strength = 0.3;
      o.decompose.parts.min_part_area = 0.01;
      break;
  }
  return o;
}

// The names of every option enum, in one place: the command line, Python and
// the reports spell the choices alike because they all go through these. Each
// parse keeps the wording its front end has always shown.

namespace {
// The enumerator of `values` whose to_string is `name`, if any.
template <class E>
std::optional<E> named(const std::string& name, std::initializer_list<E> values) {
  for (E v : values)
    if (name == to_string(v)) return v;
  return std::nullopt;
}

// The same, or InputError "OPTION: 'NAME' is not one of A, B", the wording
// of Python's keyword arguments.
template <class E>
E parse_option(const char* option, const std::string& name, std::initializer_list<E> values) {
  if (const auto v = named(name, values)) return *v;
  std::string choices;
  for (E v : values) choices += (choices.empty() ? "" : ", ") + std::string(to_string(v));
  throw InputError(std::string(option) + ": '" + name + "' is not one of " + choices);
}
}  // namespace

const char* to_string(Preset preset) { return preset == Preset::Natural ? "natural" : "paper"; }

Preset parse_preset(const std::string& name) {
  if (const auto p = named(name, {Preset::Paper, Preset::Natural})) return *p;
  throw InputError("unknown preset " + io_detail::quote_token(name) + " (choose paper or natural)");
}

std::vector<Preset> all_presets() { return {Preset::Paper, Preset::Natural}; }

const char* to_string(Method method) { return method == Method::Acd ? "acd" : "alpha"; }

Method parse_method(const std::string& name) { return parse_option("method", name, {Method::Alpha, Method::Acd}); }

const char* to_string(Engine engine) { return engine == Engine::Convolution ? "convolution" : "medial"; }

Engine parse_engine(const std::string& name) {
  return parse_option("engine", name, {Engine::Medial, Engine::Convolution});
}

const char* to_string(Solver solver) { return solver == Solver::Exact ? "exact" : "dp"; }

Solver parse_solver(const std::string& name) {
  return parse_option("solver", name, {Solver::DynamicProgram, Solver::Exact});
}

const char* to_string(CutRule rule) { return rule == CutRule::PartCuts ? "parts" : "paper"; }

CutRule parse_cut_rule(const std::string& name) {
  return parse_option("cut_rule", name, {CutRule::Paper, CutRule::PartCuts});
}

const char* to_string(AcdMeasure measure) {
  switch (measure) {
    case AcdMeasure::StraightLine:
      return "sl";
    case AcdMeasure::ShortestPath:
      return "sp";
    case AcdMeasure::Hybrid:
      return "hybrid";
  }
  return "sl";
}

AcdMeasure parse_acd_measure(const std::string& name) {
  if (const auto m = named(name, {AcdMeasure::StraightLine, AcdMeasure::ShortestPath, AcdMeasure::Hybrid})) return *m;
  throw InputError("unknown ACD concavity measure '" + name + "' (expected sl, sp or hybrid)");
}

}  // namespace alphadecomp
