// Sections 4.1 and 4.3: concavity, the pocket hierarchy and persistence across alpha.
#pragma once
#include <limits>
#include <vector>

#include "alphadecomp/bridges.hpp"
#include "alphadecomp/geometry.hpp"

namespace alphadecomp {

// A pocket minimum tracked across the alpha samples.
struct Feature {
  VertexRef vertex;
  Point point;
  // Concavity as a fraction of D: the value when the feature died, or at the
  // last sample if it survives (Lemma 4.9: a survivor's concavity only grows).
  double concavity = 0;
  double alpha_birth = 0;
  // The first sample at which it is no longer a pocket minimum; +inf if it survives.
  double alpha_death = std::numeric_limits<double>::infinity();
  // The feature that absorbed it when it died (its minimum survived in the
  // parent pocket), or -1 if it survives or its pocket vanished. A parent is
  // always alive at this feature's alpha_death.
  int parent = -1;
  [[nodiscard]] bool survives() const { return alpha_death == std::numeric_limits<double>::infinity(); }
};

struct FeatureOptions {
  // Explicit samples, ascending. If empty, geometric spacing from alpha_min to
  // alpha_max with alpha_steps samples; alpha_steps == 0 is the continuous mode.
  std::vector<double> alphas;
  double alpha_min = 0.05;
  double alpha_max = 1.0;
  int alpha_steps = 8;
  Engine engine = Engine::Medial;
};

struct FeatureSet {
  std::vector<double> alphas;     // the samples actually used
  std::vector<Feature> minima;    // the pocket minima, by concavity descending; ties by vertex
  // in_pocket[k][i]: vertex i of boundary k lies strictly inside some pocket
  // at some sample. P~ keeps the vertices where this is false, plus the minima.
  std::vector<std::vector<char>> in_pocket;
};

// The samples that features() uses before it looks at the shape: the explicit
// list sorted and without duplicates, or alpha_steps geometric samples from
// alpha_min to alpha_max (both included; one step gives {alpha_min}). In the
// continuous mode (alpha_steps == 0) only the two ends; features() adds every
// critical alpha of the medial axis between them. Throws InputError for a
// sample that is not finite and positive, alpha_max < alpha_min or alpha_steps < 0.
std::vector<double> alpha_samples(const FeatureOptions& options);

FeatureSet features(const Shape& shape, const FeatureOptions& options = {});

// One pocket at one alpha sample and its place in the hierarchy.
struct PocketNode {
  AlphaBridge bridge;
  // Boundary parameters (vertex index plus the fraction along the edge that
  // follows it) of the tangent points: the pocket runs from `start` (at a) for
  // `span` along its boundary's order, wrapping around.
  double start = 0;
  double span = 0;
  int parent = -1;        // shortest pocket of the same sample that contains it
  int next = -1;          // shortest pocket of the next sample that contains it (Lemma 4.8)
  VertexRef minimum;      // the pocket minimum
  double concavity = 0;   // fraction of D: Eq. 1, or Eq. 2 over its children of both samples
  int feature = -1;       // index into FeatureSet::features; -1 if its minimum's feature already died
};

struct PocketHierarchy {
  FeatureSet features;
  // Per sample, in the order of the bridges given (degenerate bridges, whose
  // pocket holds no vertex strictly between a and b, are left out).
  std::vector<std::vector<PocketNode>> pockets;
};

// The pure core of features(): the hierarchy and persistence for given
// bridges per sample. `alphas` ascending, one bridge list per sample. Throws
// GeometryError for a bridge whose sources do not lie on its pocket's boundary.
PocketHierarchy pocket_hierarchy(const Shape& shape, const std::vector<double>& alphas,
                                 const std::vector<std::vector<AlphaBridge>>& bridges);
// The first stage of the paper's Table 1 ("sources"): the bridges at every
// sample, from options.engine (the medial axis is built once for all samples).
struct SampledBridges {
  std::vector<double> alphas;
  std::vector<std::vector<AlphaBridge>> bridges;
};
SampledBridges sample_bridges(const Shape& shape, const FeatureOptions& options = {});

// The same with the bridges computed by options.engine at alpha_samples(options)
// (plus the critical alphas in the continuous mode).
PocketHierarchy pocket_hierarchy(const Shape& shape, const FeatureOptions& options = {});

}  // namespace alphadecomp
