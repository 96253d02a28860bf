// The decomposition space of one shape as a single self-contained HTML page:
// an alpha slider over the bridges, alpha-circles, pockets, pocket
// minima and P~ at each sample (Figs. 4, 5, 7), the persistence barcode, and a
// slider over decompositions precomputed at every tau where the set of
// intolerable minima changes (or, under part cuts, at every min_strength where
// the cuts change). Pure: builds data and text, does no file IO.
#pragma once
#include <string>
#include <vector>

#include "alphadecomp/bridges.hpp"
#include "alphadecomp/cuts.hpp"
#include "alphadecomp/decompose.hpp"
#include "alphadecomp/features.hpp"
#include "alphadecomp/preset.hpp"

namespace alphadecomp {

struct ExploreOptions {
  FeatureOptions features;    // the alpha samples: the same ones the decompositions use
  DecomposeOptions decompose; // solver and max_cuts; tau is where the tau slider starts
  // The smallest tau stop, fraction of D. At 0.002 most pixel staircase
  // notches of a traced image are intolerable and the knapsack holds hundreds
  // of cut sets; the DP's bitset states keep that to a fraction of a second
  // (octopus-1: 757 cut sets, 10k conflicts).
  double tau_min = 0.002;
  int max_taus = 12;          // at most this many tau stops (the largest concavities win); each is a decompose()
  // Under CutRule::PartCuts (the natural preset) tau decides nothing, so the
  // slider runs over min_strength instead, from this smallest stop up.
  double strength_min = 0.1;
  int max_alpha_views = 48;   // at most this many alpha samples are drawn (evenly picked)
  std::string title;          // plain text; names the input in the page and its downloads
  Preset preset = Preset::Paper;  // recorded in the page's params when not Paper (the values are in features/decompose)
};

// What the page shows at one alpha sample.
struct ExploreAlpha {
  double alpha = 0;
  std::vector<AlphaBridge> bridges;  // every bridge, degenerate ones included
  std::vector<PocketNode> pockets;   // the hierarchy's pockets at this sample
  SimplifiedPolygon simplified;      // P~ of this sample alone (Fig. 7 a-d)
};

// What the decomposition slider runs over: tau under the paper's cut rule,
// min_strength under part cuts.
enum class ExploreKnob { Tau, MinStrength };

// One stop of the decomposition slider. Under ExploreKnob::Tau the
// decomposition is the same for every tau in [tau, tau_next) because
// decompose() sees tau only through which minima are intolerable
// (concavity > tau), and those change only at the concavities. Under
// ExploreKnob::MinStrength it is the same for every min_strength in
// (min_strength_previous, min_strength]: part cuts are made strongest first
// and a cut only weakens the others, so the cuts at a threshold are those of
// a lower threshold whose strength when made reaches it.
struct ExploreTau {
  double tau = 0;
  double min_strength = 0;  // the stop's value under ExploreKnob::MinStrength
  Decomposition decomposition;
  int intolerable = 0;      // Tau: minima deeper than tau; MinStrength: minima at an end of a cut
};

struct ExploreData {
  PocketHierarchy hierarchy;          // every sample, as features() computes it
  std::vector<ExploreAlpha> alphas;   // the drawn samples, ascending
  ExploreKnob knob = ExploreKnob::Tau;
  std::vector<ExploreTau> taus;       // ascending in the knob's value
  SimplifiedPolygon simplified;       // P~ over all samples: the one the cuts come from
  int initial_tau = 0;                // index of the stop holding options.decompose.tau (or .parts.min_strength)
};

// The vertices strictly inside one pocket: `count` vertices from `first` on,
// in its boundary's order, wrapping around (the same 1e-9 parameter slack as
// the hierarchy uses).
struct PocketSpan {
  int boundary = 0;
  int first = 0;
  int count = 0;
};
PocketSpan pocket_span(const Shape& shape, const PocketNode& pocket);

// P~ of one sample: P without the vertices strictly inside its pockets, with
// every pocket minimum kept. A boundary left with fewer than 3 vertices is empty.
SimplifiedPolygon simplified_at(const Shape& shape, const std::vector<PocketNode>& pockets);

// The tau stops: tau_min, every distinct feature concavity in [tau_min, inf)
// (the max_taus - 2 largest when there are more), and `initial`; sorted, unique.
// The largest stop is at least the largest concavity, where nothing is intolerable.
std::vector<double> tau_stops(const FeatureSet& features, double tau_min, double initial, int max_taus);

// The min_strength stops of part cuts: strength_min, every distinct strength
// at which part_cuts() at strength_min makes a cut and one just above the
// strongest, where nothing is cut (the max_taus - 2 largest when there are
// more), and `initial`; sorted, unique.
std::vector<double> strength_stops(const Shape& shape, const FeatureSet& features, const PartCutOptions& options,
                                   double strength_min, int max_taus);

// Runs the pipeline once for the hierarchy and once per stop. Throws what
// the stages throw (InputError, GeometryError).
ExploreData explore_data(const Shape& shape, const ExploreOptions& options = {});

// The page: one HTML file with inline CSS, JS and JSON (coordinates quantised
// to 1/8192 of the shape's extent, P's vertices exact as grid integers), no
// network resources. The page reads location.hash (alpha=A or ai=I, tau=T,
// min_strength=S or ti=J) to set its sliders, so a headless browser can drive it.
std::string explore_page(const Shape& shape, const ExploreData& data, const ExploreOptions& options = {});
std::string explore_page(const Shape& shape, const ExploreOptions& options = {});

}  // namespace alphadecomp
