#include "alphadecomp/preset.hpp"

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

const char* to_string(Preset preset) { return preset == Preset::Natural ? "natural" : "paper"; }

Preset parse_preset(const std::string& name) {
  for (Preset p : all_presets())
    if (name == to_string(p)) return p;
  throw InputError("unknown preset " + io_detail::quote_token(name) + " (choose paper or natural)");
}

std::vector<Preset> all_presets() { return {Preset::Paper, Preset::Natural}; }

}  // namespace alphadecomp
