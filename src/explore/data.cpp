// The data behind the explorer page: the hierarchy at every alpha sample and
// one decomposition per tau stop.
#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

#include "alphadecomp/errors.hpp"
#include "alphadecomp/explore.hpp"
#include "alphadecomp/limits.hpp"
#include "alphadecomp/part_cuts.hpp"

namespace alphadecomp {
namespace {

// The same slack as the hierarchy's "strictly inside" test on boundary parameters.
constexpr double kParamSlack = 1e-9;

std::vector<std::size_t> view_indices(std::size_t samples, int max_views) {
  std::vector<std::size_t> out;
  const std::size_t m = std::max<std::size_t>(2, static_cast<std::size_t>(std::max(max_views, 2)));
  if (samples <= m) {
    for (std::size_t i = 0; i < samples; ++i) out.push_back(i);
    return out;
  }
  // Evenly spread, both ends included, so the range the user asked for stays visible.
  for (std::size_t j = 0; j < m; ++j) {
    const double t = static_cast<double>(j) * static_cast<double>(samples - 1) / static_cast<double>(m - 1);
    const auto i = static_cast<std::size_t>(std::llround(t));
    if (out.empty() || out.back() != i) out.push_back(i);
  }
  return out;
}

int count_intolerable(const FeatureSet& features, double tau) {
  return static_cast<int>(std::count_if(features.features.begin(), features.features.end(),
                                        [tau](const Feature& f) { return f.concavity > tau; }));
}

int count_cut_minima(const FeatureSet& features, const std::vector<Cut>& cuts) {
  return static_cast<int>(std::count_if(features.features.begin(), features.features.end(), [&](const Feature& f) {
    return std::any_of(cuts.begin(), cuts.end(),
                       [&](const Cut& c) { return c.from == f.vertex || c.to == f.vertex; });
  }));
}

// The stops, ascending: `least`, the largest max_stops - 2 distinct values,
// and `initial`.
std::vector<double> ladder(std::vector<double> values, double least, double initial, int max_stops) {
  std::sort(values.begin(), values.end(), std::greater<>());
  values.erase(std::unique(values.begin(), values.end()), values.end());
  const auto room = static_cast<std::size_t>(std::max(max_stops - 2, 1));
  if (values.size() > room) values.resize(room);
  values.push_back(least);
  values.push_back(initial);
  std::sort(values.begin(), values.end());
  values.erase(std::unique(values.begin(), values.end()), values.end());
  return values;
}

}  // namespace

PocketSpan pocket_span(const Shape& shape, const PocketNode& pocket) {
  PocketSpan s;
  s.boundary = pocket.bridge.pocket.boundary;
  if (s.boundary < 0 || static_cast<std::size_t>(s.boundary) >= shape.polygon.boundary_count())
    throw GeometryError("pocket on a boundary that P does not have", s.boundary);
  const auto n = static_cast<long long>(shape.polygon.boundary(static_cast<std::size_t>(s.boundary)).size());
  const auto first = static_cast<long long>(std::floor(pocket.start + kParamSlack)) + 1;
  const auto last = static_cast<long long>(std::ceil(pocket.start + pocket.span - kParamSlack)) - 1;
  s.count = static_cast<int>(std::clamp(last - first + 1, 0LL, n));
  s.first = static_cast<int>(((first % n) + n) % n);
  return s;
}

SimplifiedPolygon simplified_at(const Shape& shape, const std::vector<PocketNode>& pockets) {
  const Polygon& p = shape.polygon;
  std::vector<std::vector<char>> keep(p.boundary_count());
  for (std::size_t k = 0; k < keep.size(); ++k) keep[k].assign(p.boundary(k).size(), 1);
  for (const PocketNode& node : pockets) {
    const PocketSpan s = pocket_span(shape, node);
    auto& ring = keep[static_cast<std::size_t>(s.boundary)];
    for (int j = 0; j < s.count; ++j) ring[(static_cast<std::size_t>(s.first) + static_cast<std::size_t>(j)) % ring.size()] = 0;
  }
  for (const PocketNode& node : pockets) {
    const VertexRef m = node.minimum;
    if (m.boundary >= 0 && static_cast<std::size_t>(m.boundary) < keep.size() && m.index >= 0 &&
        static_cast<std::size_t>(m.index) < keep[static_cast<std::size_t>(m.boundary)].size())
      keep[static_cast<std::size_t>(m.boundary)][static_cast<std::size_t>(m.index)] = 1;
  }
  SimplifiedPolygon out;
  out.rings.resize(keep.size());
  for (std::size_t k = 0; k < keep.size(); ++k) {
    for (std::size_t i = 0; i < keep[k].size(); ++i)
      if (keep[k][i]) out.rings[k].push_back(static_cast<int>(i));
    if (out.rings[k].size() < 3) out.rings[k].clear();
  }
  return out;
}

std::vector<double> tau_stops(const FeatureSet& features, double tau_min, double initial, int max_taus) {
  if (!std::isfinite(tau_min) || tau_min < 0) throw InputError("tau_min must be a finite number >= 0");
  if (!std::isfinite(initial) || initial < 0) throw InputError("tau must be a finite number >= 0");
  std::vector<double> concavities;
  for (const Feature& f : features.features)
    if (f.concavity >= tau_min) concavities.push_back(f.concavity);
  return ladder(std::move(concavities), tau_min, initial, max_taus);
}

std::vector<double> strength_stops(const Shape& shape, const FeatureSet& features, const PartCutOptions& options,
                                   double strength_min, int max_taus) {
  if (!std::isfinite(strength_min) || strength_min <= 0)
    throw InputError("strength_min must be a finite number > 0");
  PartCutOptions lowest = options;
  lowest.min_strength = std::min(strength_min, options.min_strength);
  std::vector<double> strengths;
  for (const Cut& c : part_cuts(shape, features, lowest))
    if (c.score >= lowest.min_strength) strengths.push_back(c.score);
  // Just above the strongest cut nothing is cut, as tau's top stop leaves
  // nothing intolerable.
  if (!strengths.empty())
    strengths.push_back(std::nextafter(*std::max_element(strengths.begin(), strengths.end()),
                                       std::numeric_limits<double>::infinity()));
  return ladder(std::move(strengths), lowest.min_strength, options.min_strength, max_taus);
}

ExploreData explore_data(const Shape& shape, const ExploreOptions& options) {
  for (const int n : {options.max_alpha_views, options.max_taus})
    if (n < 2 || n > kMaxExploreStops)
      throw InputError("explore: max_alpha_views and max_taus must be from 2 to " +
                       std::to_string(kMaxExploreStops) + ", got " + std::to_string(n));
  ExploreData data;
  const SampledBridges sampled = sample_bridges(shape, options.features);
  data.hierarchy = pocket_hierarchy(shape, sampled.alphas, sampled.bridges);
  const FeatureSet& fs = data.hierarchy.features;
  const std::vector<std::size_t> views = view_indices(sampled.alphas.size(), options.max_alpha_views);
  data.knob = options.decompose.rule == CutRule::PartCuts ? ExploreKnob::MinStrength : ExploreKnob::Tau;
  const bool by_tau = data.knob == ExploreKnob::Tau;
  const std::vector<double> stops =
      by_tau ? tau_stops(fs, options.tau_min, options.decompose.tau, options.max_taus)
             : strength_stops(shape, fs, options.decompose.parts, options.strength_min, options.max_taus);
  // Each view holds P~ of its sample and each stop a decomposition of P.
  const std::uint64_t vertices = shape.polygon.vertex_count();
  if ((views.size() + stops.size()) * vertices > kMaxExploreViewVertices)
    throw InputError("explore: " + std::to_string(views.size()) + " alpha views and " +
                     std::to_string(stops.size()) + " tau stops of a shape with " + std::to_string(vertices) +
                     " vertices are more than the " + std::to_string(kMaxExploreViewVertices) +
                     " view-vertices supported; lower max_alpha_views or max_taus");
  for (const std::size_t i : views) {
    ExploreAlpha a;
    a.alpha = sampled.alphas[i];
    a.bridges = sampled.bridges[i];
    a.pockets = data.hierarchy.pockets[i];
    a.simplified = simplified_at(shape, a.pockets);
    data.alphas.push_back(std::move(a));
  }
  data.simplified = simplified_polygon(shape, fs);
  const double initial = by_tau ? options.decompose.tau : options.decompose.parts.min_strength;
  for (const double stop : stops) {
    DecomposeOptions o = options.decompose;
    ExploreTau t;
    (by_tau ? o.tau : o.parts.min_strength) = stop;
    t.tau = o.tau;
    t.min_strength = by_tau ? 0 : stop;
    t.decomposition = decompose(shape, fs, o);
    t.intolerable = by_tau ? count_intolerable(fs, stop) : count_cut_minima(fs, t.decomposition.cuts);
    if (stop == initial) data.initial_tau = static_cast<int>(data.taus.size());
    data.taus.push_back(std::move(t));
  }
  return data;
}

}  // namespace alphadecomp
