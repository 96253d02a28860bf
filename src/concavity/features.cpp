// Alpha samples and the bridge queries behind features().
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "alphadecomp/errors.hpp"
#include "alphadecomp/features.hpp"

namespace alphadecomp {
namespace {

void check_alpha(double a, const char* what) {
  if (!std::isfinite(a) || a <= 0)
    throw InputError(std::string(what) + " must be finite and positive, got " + std::to_string(a));
}

std::vector<double> explicit_samples(std::vector<double> alphas) {
  for (double a : alphas) check_alpha(a, "alpha");
  std::sort(alphas.begin(), alphas.end());
  alphas.erase(std::unique(alphas.begin(), alphas.end()), alphas.end());
  return alphas;
}

std::vector<double> geometric_samples(double lo, double hi, int steps) {
  if (steps == 1 || lo == hi) return {lo};
  std::vector<double> out;
  const double ratio = std::log(hi / lo);
  for (int i = 0; i < steps; ++i) out.push_back(lo * std::exp(ratio * i / (steps - 1)));
  out.back() = hi;
  return out;
}

// Every sample's bridges, the medial axis built once for all of them.
std::vector<std::vector<AlphaBridge>> bridges_at(const Shape& shape, const std::vector<double>& alphas, Engine engine,
                                                 const MedialAxis* axis) {
  std::vector<std::vector<AlphaBridge>> out;
  out.reserve(alphas.size());
  for (double a : alphas)
    out.push_back(engine == Engine::Medial ? bridges(*axis, a) : convolution_bridges(shape, a));
  return out;
}

}  // namespace

std::vector<double> alpha_samples(const FeatureOptions& options) {
  if (!options.alphas.empty()) return explicit_samples(options.alphas);
  check_alpha(options.alpha_min, "alpha_min");
  check_alpha(options.alpha_max, "alpha_max");
  if (options.alpha_max < options.alpha_min)
    throw InputError("alpha_max (" + std::to_string(options.alpha_max) + ") is below alpha_min (" +
                     std::to_string(options.alpha_min) + ")");
  if (options.alpha_steps < 0) throw InputError("alpha_steps must be >= 0, got " + std::to_string(options.alpha_steps));
  if (options.alpha_steps == 0) return geometric_samples(options.alpha_min, options.alpha_max, 2);
  return geometric_samples(options.alpha_min, options.alpha_max, options.alpha_steps);
}

namespace {

// Continuous mode. Between two consecutive critical alphas no bridge appears
// or vanishes, so one sample inside each such interval sees every pocket the
// axis ever yields. The samples are the interval midpoints plus the two ends:
// at a critical alpha itself the bridges are degenerate (a circle touching
// three sites) and the engine may miss one.
std::vector<double> continuous_samples(double lo, double hi, const MedialAxis& axis) {
  std::vector<double> cuts = critical_alphas(axis, lo, hi);
  cuts.push_back(lo);
  cuts.push_back(hi);
  std::sort(cuts.begin(), cuts.end());
  cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());
  std::vector<double> out{lo};
  for (std::size_t i = 0; i + 1 < cuts.size(); ++i) out.push_back((cuts[i] + cuts[i + 1]) / 2);
  if (hi > lo) out.push_back(hi);
  // Critical alphas one ulp apart have a midpoint equal to one of them.
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

bool continuous(const FeatureOptions& options) { return options.alphas.empty() && options.alpha_steps == 0; }

}  // namespace

SampledBridges sample_bridges(const Shape& shape, const FeatureOptions& options) {
  SampledBridges out;
  out.alphas = alpha_samples(options);
  if (options.engine == Engine::Medial && !continuous(options)) {
    out.bridges = medial_bridges(shape, out.alphas);
    return out;
  }
  MedialAxisPtr axis;
  if (options.engine == Engine::Medial || continuous(options)) axis = medial_axis(shape);
  if (continuous(options)) out.alphas = continuous_samples(out.alphas.front(), out.alphas.back(), *axis);
  out.bridges = bridges_at(shape, out.alphas, options.engine, axis.get());
  return out;
}

PocketHierarchy pocket_hierarchy(const Shape& shape, const FeatureOptions& options) {
  const SampledBridges sampled = sample_bridges(shape, options);
  return pocket_hierarchy(shape, sampled.alphas, sampled.bridges);
}

FeatureSet features(const Shape& shape, const FeatureOptions& options) {
  return pocket_hierarchy(shape, options).features;
}

}  // namespace alphadecomp
