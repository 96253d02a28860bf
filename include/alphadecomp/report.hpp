// JSON reports of each stage, shared by the CLI, the batch runner and the
// bindings. Pure: each returns text; the schemas are in docs/formats.md.
// Coordinates are in the input's own units, concavities and alphas are
// fractions of D. Output is deterministic for the same input and options.
#pragma once
#include <string>
#include <vector>

#include "alphadecomp/bridges.hpp"
#include "alphadecomp/decompose.hpp"
#include "alphadecomp/features.hpp"
#include "alphadecomp/geometry.hpp"

namespace alphadecomp {

// Wall-clock time of each stage, in ms: the load path (filled by whoever
// loads: the CLI, the batch runner) and the three stages of the paper's
// Table 1 (filled by decompose()).
struct Timings {
  double read = 0;             // reading and parsing the input; for an image, decoding it
  double trace = 0;            // tracing an image (0 for polygon files)
  double normalize = 0;        // snapping, the simplicity test and any repair
  double mec = 0;              // the minimum enclosing circle
  double sources = 0;          // the medial axis and the bridges at every sample
  double bridges_pockets = 0;  // concavity, hierarchy and persistence
  double cuts = 0;             // candidates, cut sets, selection and the split
  // decompose(): the three paper stages. The CLI and batch: everything from
  // the start of loading to the start of writing the output.
  double total = 0;
};

// What an input held beyond what is decomposed: the foreground components of
// an image other than the largest, which is the one traced.
struct LeftOut {
  std::size_t components = 0;
  double area = 0;  // in the input's units (pixels)
};

// One disjoint piece of an input (normalize_all) with what was found on it.
struct PieceResult {
  Shape shape;
  FeatureSet features;
  Decomposition decomposition;
};

struct ReportOptions {
  int indent = 2;        // -1 writes one line (JSONL)
  bool timing = true;    // false omits timing_ms, for byte-identical reruns
};

// `input` is the name the report gives for where the polygon came from.
std::string info_json(const std::string& input, const Shape& shape, std::size_t input_vertices,
                      std::size_t polygons_in_file, const ReportOptions& options = {});

std::string bridges_json(const Shape& shape, double alpha, Engine engine, const std::vector<AlphaBridge>& bridges,
                         const ReportOptions& options = {});

std::string features_json(const std::string& input, const Shape& shape, const FeatureSet& features,
                          const FeatureOptions& feature_options, double tau, const ReportOptions& options = {});

std::string decomposition_json(const std::string& input, const Shape& shape, const FeatureSet& features,
                               const FeatureOptions& feature_options, const DecomposeOptions& decompose_options,
                               const Decomposition& d, const Timings& timing, const ReportOptions& options = {});

// The same for either method of Options (alphadecomp.hpp): "params" names the
// "method"; for "acd" it holds tau, "acd_measure" and "acd_weights" instead of
// the alpha and solver parameters, and "pocket_minima" is empty.
struct Options;
std::string decomposition_json(const std::string& input, const Shape& shape, const FeatureSet& features,
                               const Options& method_options, const Decomposition& d, const Timings& timing,
                               const ReportOptions& options = {});

// Reports of a whole input, which may fall into several pieces. For one
// piece and nothing left out each is exactly the single-shape report above.
// For several, the top level describes the whole input: "vertices", "holes"
// (and for info "area", "reflex_vertices") add up over the pieces,
// "diameter" (and "mec") is the minimum enclosing circle of all of them, the
// lists ("pocket_minima", "cuts", "components", "bridges") hold every
// piece's items in piece order, each tagged with its "piece" (ids and
// parents of minima count over the whole list), "stats" add up, and
// "pieces" gives each piece's own figures (its D, its alpha samples, how many
// items of each list are its own). A non-empty LeftOut adds "left_out":
// {"components", "area"}. Schemas: docs/formats.md.
std::string info_json(const std::string& input, const std::vector<Shape>& pieces, std::size_t input_vertices,
                      std::size_t polygons_in_file, const LeftOut& left_out, const ReportOptions& options = {});
std::string bridges_json(const std::vector<Shape>& pieces, const std::vector<std::vector<AlphaBridge>>& bridges,
                         double alpha, Engine engine, const ReportOptions& options = {});
std::string features_json(const std::string& input, const std::vector<Shape>& pieces,
                          const std::vector<FeatureSet>& features, const FeatureOptions& feature_options, double tau,
                          const LeftOut& left_out, const ReportOptions& options = {});
std::string decomposition_json(const std::string& input, const std::vector<PieceResult>& pieces,
                               const Options& method_options, const Timings& timing, const LeftOut& left_out,
                               const ReportOptions& options = {});

// One line for a shape that failed in a batch: {"input":..., "error":...}.
std::string error_json(const std::string& input, const std::string& message);

}  // namespace alphadecomp
