#include "alphadecomp/report.hpp"

#include "alphadecomp/alphadecomp.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <functional>

#include "io/json_out.hpp"

namespace alphadecomp {
namespace {
using io_detail::JsonOut;
using nlohmann::json;

// Members are written in ascending order of their names (JsonOut checks):
// the order nlohmann's objects, and so the schema in docs/formats.md, use.

void point(JsonOut& w, Point p) { w.point(p.x, p.y); }

void ring(JsonOut& w, const Ring& r) {
  w.begin_array();
  for (const Point& p : r) point(w, p);
  w.end_array();
}

void polygon(JsonOut& w, const Polygon& p) {
  w.begin_object().key("holes").begin_array();
  for (const Ring& h : p.holes) ring(w, h);
  w.end_array().key("outer");
  ring(w, p.outer);
  w.end_object();
}

std::string finish(JsonOut& w) { return w.take_line(); }

const char* engine_name(Engine e) { return e == Engine::Medial ? "medial" : "convolution"; }

void source(JsonOut& w, const Source& s) {
  w.begin_object()
      .key("boundary")
      .value(s.boundary)
      .key("index")
      .value(s.index)
      .key("kind")
      .plain(s.kind == Source::Kind::Vertex ? "vertex" : "edge")
      .end_object();
}

void minima(JsonOut& w, const FeatureSet& features, double tau) {
  w.begin_array();
  for (std::size_t i = 0; i < features.features.size(); ++i) {
    const Feature& f = features.features[i];
    w.begin_object().key("alpha_birth").value(f.alpha_birth).key("alpha_death");
    // JSON has no infinity: a survivor's death is null.
    if (std::isfinite(f.alpha_death)) w.value(f.alpha_death);
    else w.null();
    w.key("boundary")
        .value(f.vertex.boundary)
        .key("concavity")
        .value(f.concavity)
        .key("id")
        .value(i)
        .key("intolerable")
        .value(f.concavity > tau)
        .key("parent")
        .value(f.parent)
        .key("vertex")
        .value(f.vertex.index)
        .key("x")
        .value(f.point.x)
        .key("y")
        .value(f.point.y)
        .end_object();
  }
  w.end_array();
}

// The members diameter, holes and input of the features and decomposition reports.
void shape_members(JsonOut& w, const std::string& input, const Shape& shape) {
  w.key("diameter").value(shape.diameter).key("holes").value(shape.polygon.holes.size()).key("input").string(input);
}

// The members of "params" from alpha_max to engine, for the alpha method and features.
// `rule` names the part-cut rule between "alphas" and "engine" (members stay
// in ascending order) when it is not the paper's.
void alpha_params(JsonOut& w, const FeatureSet& features, const FeatureOptions& o,
                  CutRule rule = CutRule::Paper) {
  w.key("alpha_max").value(o.alpha_max).key("alpha_min").value(o.alpha_min);
  w.key("alpha_steps").value(o.alphas.empty() ? o.alpha_steps : static_cast<int>(o.alphas.size()));
  w.key("alphas").begin_array();
  for (double a : features.alphas) w.value(a);
  w.end_array();
  if (rule == CutRule::PartCuts) w.key("cut_rule").plain("parts");
  w.key("engine").plain(engine_name(o.engine));
}
}  // namespace

std::string info_json(const std::string& input, const Shape& shape, std::size_t input_vertices,
                      std::size_t polygons_in_file, const ReportOptions& options) {
  const Polygon& p = shape.polygon;
  JsonOut w(options.indent);
  w.begin_object()
      .key("area")
      .value(area(p))
      .key("diameter")
      .value(shape.diameter)
      .key("holes")
      .value(p.holes.size())
      .key("input")
      .string(input)
      .key("input_vertices")
      .value(input_vertices)
      .key("mec")
      .begin_object()
      .key("center");
  point(w, shape.mec.center);
  w.key("radius")
      .value(shape.mec.radius)
      .end_object()
      .key("polygons")
      .value(polygons_in_file)
      .key("reflex_vertices")
      .value(reflex_vertex_count(p))
      .key("vertices")
      .value(p.vertex_count())
      .end_object();
  return finish(w);
}

std::string bridges_json(const Shape& shape, double alpha, Engine engine, const std::vector<AlphaBridge>& bridges,
                         const ReportOptions& options) {
  JsonOut w(options.indent);
  w.begin_object().key("alpha").value(alpha).key("bridges").begin_array();
  for (const AlphaBridge& b : bridges) {
    w.begin_object().key("a");
    point(w, b.a);
    w.key("b");
    point(w, b.b);
    w.key("center");
    point(w, b.center);
    w.key("pocket")
        .begin_object()
        .key("boundary")
        .value(b.pocket.boundary)
        .key("first")
        .value(b.pocket.first)
        .key("last")
        .value(b.pocket.last)
        .end_object()
        .key("source_a");
    source(w, b.source_a);
    w.key("source_b");
    source(w, b.source_b);
    w.end_object();
  }
  w.end_array()
      .key("diameter")
      .value(shape.diameter)
      .key("engine")
      .plain(engine_name(engine))
      .key("radius")
      .value(alpha * shape.diameter / 2)
      .end_object();
  return finish(w);
}

std::string features_json(const std::string& input, const Shape& shape, const FeatureSet& features,
                          const FeatureOptions& feature_options, double tau, const ReportOptions& options) {
  JsonOut w(options.indent);
  w.begin_object();
  shape_members(w, input, shape);
  w.key("params").begin_object();
  alpha_params(w, features, feature_options);
  w.key("tau").value(tau).end_object().key("pocket_minima");
  minima(w, features, tau);
  w.key("vertices").value(shape.polygon.vertex_count()).end_object();
  return finish(w);
}

namespace {
std::string decomposition_text(const std::string& input, const Shape& shape, const FeatureSet& features,
                               const std::function<void(JsonOut&)>& params, double tau, const Decomposition& d,
                               const Timings& timing, const ReportOptions& options) {
  JsonOut w(options.indent);
  // About 70 bytes a coordinate pair and 400 a pocket minimum, indented.
  w.reserve(70 * (shape.polygon.vertex_count() + 2 * d.cuts.size()) + 400 * features.features.size() + 4096);
  w.begin_object().key("components").begin_array();
  for (const Polygon& c : d.components) polygon(w, c);
  w.end_array().key("cuts").begin_array();
  for (const Cut& c : d.cuts) {
    w.begin_object().key("from");
    point(w, c.a);
    w.key("from_vertex").begin_array().value(c.from.boundary).value(c.from.index).end_array();
    w.key("score").value(c.score).key("to");
    point(w, c.b);
    w.key("to_vertex").begin_array().value(c.to.boundary).value(c.to.index).end_array();
    w.end_object();
  }
  w.end_array();
  shape_members(w, input, shape);
  w.key("params").begin_object();
  params(w);
  w.end_object().key("pocket_minima");
  minima(w, features, tau);
  const CutStats& s = d.stats;
  w.key("stats")
      .begin_object()
      .key("backups")
      .value(s.backups)
      .key("candidates")
      .value(s.candidates)
      .key("components")
      .value(d.components.size())
      .key("conflicts")
      .value(s.conflicts)
      .key("cut_sets")
      .value(s.cut_sets)
      .key("improper")
      .value(s.improper)
      .key("objective")
      .value(s.objective)
      .key("rejected")
      .value(s.rejected)
      .key("repaired")
      .value(s.repaired)
      .key("steiner")
      .value(s.steiner)
      .key("unresolved")
      .value(s.unresolved)
      .end_object();
  if (options.timing) {
    w.key("timing_ms")
        .begin_object()
        .key("bridges_pockets")
        .value(timing.bridges_pockets)
        .key("cuts")
        .value(timing.cuts)
        .key("sources")
        .value(timing.sources)
        .key("total")
        .value(timing.total)
        .end_object();
  }
  w.key("vertices").value(shape.polygon.vertex_count()).end_object();
  return finish(w);
}
}  // namespace

namespace {
// The alpha-decomposition's parameters, with a non-paper preset named between
// "method" and "solver" (members stay in ascending order): a paper report is the
// same whatever the default preset.
void alpha_decomposition_params(JsonOut& w, const FeatureSet& features, const FeatureOptions& feature_options,
                                const DecomposeOptions& decompose_options, Preset preset) {
  alpha_params(w, features, feature_options, decompose_options.rule);
  w.key("max_cuts").value(decompose_options.max_cuts).key("method").plain("alpha");
  if (decompose_options.rule == CutRule::PartCuts)
    w.key("min_concavity")
        .value(decompose_options.parts.min_concavity)
        .key("min_length")
        .value(decompose_options.parts.min_length)
        .key("min_part_area")
        .value(decompose_options.parts.min_part_area)
        .key("min_strength")
        .value(decompose_options.parts.min_strength);
  if (preset != Preset::Paper) w.key("preset").string(to_string(preset));
  if (decompose_options.rule == CutRule::PartCuts) w.key("resolve_ends").value(decompose_options.parts.resolve_ends);
  w.key("solver")
      .plain(decompose_options.solver == Solver::Exact ? "exact" : "dp")
      .key("tau")
      .value(decompose_options.tau);
}
}  // namespace

std::string decomposition_json(const std::string& input, const Shape& shape, const FeatureSet& features,
                               const FeatureOptions& feature_options, const DecomposeOptions& decompose_options,
                               const Decomposition& d, const Timings& timing, const ReportOptions& options) {
  const auto params = [&](JsonOut& w) {
    alpha_decomposition_params(w, features, feature_options, decompose_options, Preset::Paper);
  };
  return decomposition_text(input, shape, features, params, decompose_options.tau, d, timing, options);
}

std::string decomposition_json(const std::string& input, const Shape& shape, const FeatureSet& features,
                               const Options& method_options, const Decomposition& d, const Timings& timing,
                               const ReportOptions& options) {
  if (method_options.method == Method::Alpha) {
    const auto params = [&](JsonOut& w) {
      alpha_decomposition_params(w, features, method_options.features, method_options.decompose,
                                 method_options.preset);
    };
    return decomposition_text(input, shape, features, params, method_options.decompose.tau, d, timing, options);
  }
  const AcdOptions& acd = method_options.acd;
  const auto params = [&](JsonOut& w) {
    w.key("acd_measure")
        .string(acd_measure_name(acd.measure))
        .key("acd_weights")
        .begin_array()
        .value(acd.weights.concavity)
        .value(acd.weights.distance)
        .end_array()
        .key("method")
        .plain("acd");
    if (method_options.preset != Preset::Paper) w.key("preset").string(to_string(method_options.preset));
    w.key("tau").value(acd.tau);
  };
  return decomposition_text(input, shape, features, params, acd.tau, d, timing, options);
}

std::string error_json(const std::string& input, const std::string& message) {
  return json{{"input", input}, {"error", message}}.dump() + "\n";
}

}  // namespace alphadecomp
