// Named sets of parameters. `paper` is the paper's alpha-decomposition with
// its published parameters (alpha in [0.05, 1], tau = 0.05 of D, the knapsack
// DP); `natural` extends it towards the cuts people make. Every
// front end (CLI, batch, explore, eval, Python) starts from a preset and puts
// the options the user gives explicitly over it.
#pragma once
#include <string>
#include <vector>

namespace alphadecomp {

struct Options;

enum class Preset { Paper, Natural };

// The preset the front ends use when none is named: natural, which meets the
// agreement-with-people targets held out (docs/results.md); paper reproduces
// the paper.
inline constexpr Preset kDefaultPreset = Preset::Natural;

// The options of a preset; preset_options(Preset::Paper) == Options{}, and
// the result's `preset` names the preset.
Options preset_options(Preset preset);

// "paper", "natural": the names on the command line and in reports.
const char* to_string(Preset preset);
// Inverse of to_string, case-sensitive. Throws InputError naming the choices.
Preset parse_preset(const std::string& name);
// Every preset, in declaration order.
std::vector<Preset> all_presets();

}  // namespace alphadecomp
