#include "alphadecomp/report.hpp"

#include "alphadecomp/alphadecomp.hpp"

#include <nlohmann/json.hpp>

#include <cmath>

namespace alphadecomp {
namespace {
using nlohmann::json;

json point(Point p) { return json::array({p.x, p.y}); }

json ring(const Ring& r) {
  json out = json::array();
  for (const Point& p : r) out.push_back(point(p));
  return out;
}

json polygon(const Polygon& p) {
  json holes = json::array();
  for (const Ring& h : p.holes) holes.push_back(ring(h));
  return {{"outer", ring(p.outer)}, {"holes", holes}};
}

std::string dump(const json& j, const ReportOptions& options) { return j.dump(options.indent) + "\n"; }

const char* engine_name(Engine e) { return e == Engine::Medial ? "medial" : "convolution"; }

json source(const Source& s) {
  return {{"kind", s.kind == Source::Kind::Vertex ? "vertex" : "edge"}, {"boundary", s.boundary}, {"index", s.index}};
}

// JSON has no infinity: a survivor's death is null.
json alpha_or_null(double a) { return std::isfinite(a) ? json(a) : json(nullptr); }

json minima(const Shape& shape, const FeatureSet& features, double tau) {
  json out = json::array();
  for (std::size_t i = 0; i < features.features.size(); ++i) {
    const Feature& f = features.features[i];
    out.push_back({{"id", i},
                   {"boundary", f.vertex.boundary},
                   {"vertex", f.vertex.index},
                   {"x", f.point.x},
                   {"y", f.point.y},
                   {"concavity", f.concavity},
                   {"alpha_birth", f.alpha_birth},
                   {"alpha_death", alpha_or_null(f.alpha_death)},
                   {"parent", f.parent},
                   {"intolerable", f.concavity > tau}});
  }
  return out;
}

json alpha_params(const FeatureSet& features, const FeatureOptions& o) {
  return {{"alphas", features.alphas},
          {"alpha_min", o.alpha_min},
          {"alpha_max", o.alpha_max},
          {"alpha_steps", o.alphas.empty() ? o.alpha_steps : static_cast<int>(o.alphas.size())},
          {"engine", engine_name(o.engine)}};
}
}  // namespace

std::string info_json(const std::string& input, const Shape& shape, std::size_t input_vertices,
                      std::size_t polygons_in_file, const ReportOptions& options) {
  const Polygon& p = shape.polygon;
  const json j = {{"input", input},
                  {"polygons", polygons_in_file},
                  {"input_vertices", input_vertices},
                  {"vertices", p.vertex_count()},
                  {"holes", p.holes.size()},
                  {"area", area(p)},
                  {"diameter", shape.diameter},
                  {"mec", {{"center", point(shape.mec.center)}, {"radius", shape.mec.radius}}},
                  {"reflex_vertices", reflex_vertex_count(p)}};
  return dump(j, options);
}

std::string bridges_json(const Shape& shape, double alpha, Engine engine, const std::vector<AlphaBridge>& bridges,
                         const ReportOptions& options) {
  json list = json::array();
  for (const AlphaBridge& b : bridges) {
    list.push_back({{"center", point(b.center)},
                    {"a", point(b.a)},
                    {"b", point(b.b)},
                    {"source_a", source(b.source_a)},
                    {"source_b", source(b.source_b)},
                    {"pocket", {{"boundary", b.pocket.boundary}, {"first", b.pocket.first}, {"last", b.pocket.last}}}});
  }
  const json j = {{"alpha", alpha},
                  {"radius", alpha * shape.diameter / 2},
                  {"diameter", shape.diameter},
                  {"engine", engine_name(engine)},
                  {"bridges", list}};
  return dump(j, options);
}

std::string features_json(const std::string& input, const Shape& shape, const FeatureSet& features,
                          const FeatureOptions& feature_options, double tau, const ReportOptions& options) {
  json params = alpha_params(features, feature_options);
  params["tau"] = tau;
  const json j = {{"input", input},
                  {"vertices", shape.polygon.vertex_count()},
                  {"holes", shape.polygon.holes.size()},
                  {"diameter", shape.diameter},
                  {"params", params},
                  {"pocket_minima", minima(shape, features, tau)}};
  return dump(j, options);
}

namespace {
json decomposition_object(const std::string& input, const Shape& shape, const FeatureSet& features, json params,
                          double tau, const Decomposition& d, const Timings& timing, const ReportOptions& options) {
  json cuts = json::array();
  for (const Cut& c : d.cuts) {
    cuts.push_back({{"from", point(c.a)},
                    {"to", point(c.b)},
                    {"from_vertex", {c.from.boundary, c.from.index}},
                    {"to_vertex", {c.to.boundary, c.to.index}},
                    {"score", c.score}});
  }
  json components = json::array();
  for (const Polygon& c : d.components) components.push_back(polygon(c));
  const CutStats& s = d.stats;
  json j = {{"input", input},
            {"vertices", shape.polygon.vertex_count()},
            {"holes", shape.polygon.holes.size()},
            {"diameter", shape.diameter},
            {"params", params},
            {"pocket_minima", minima(shape, features, tau)},
            {"cuts", cuts},
            {"components", components},
            {"stats",
             {{"components", d.components.size()},
              {"candidates", s.candidates},
              {"improper", s.improper},
              {"rejected", s.rejected},
              {"cut_sets", s.cut_sets},
              {"conflicts", s.conflicts},
              {"unresolved", s.unresolved},
              {"repaired", s.repaired},
              {"steiner", s.steiner},
              {"backups", s.backups},
              {"objective", s.objective}}}};
  if (options.timing) {
    j["timing_ms"] = {{"sources", timing.sources},
                      {"bridges_pockets", timing.bridges_pockets},
                      {"cuts", timing.cuts},
                      {"total", timing.total}};
  }
  return j;
}
}  // namespace

std::string decomposition_json(const std::string& input, const Shape& shape, const FeatureSet& features,
                               const FeatureOptions& feature_options, const DecomposeOptions& decompose_options,
                               const Decomposition& d, const Timings& timing, const ReportOptions& options) {
  json params = alpha_params(features, feature_options);
  params["method"] = "alpha";
  params["tau"] = decompose_options.tau;
  params["solver"] = decompose_options.solver == Solver::Exact ? "exact" : "dp";
  params["max_cuts"] = decompose_options.max_cuts;
  if (decompose_options.rule == CutRule::PartCuts) {
    params["cut_rule"] = "parts";
    params["min_strength"] = decompose_options.parts.min_strength;
    params["min_concavity"] = decompose_options.parts.min_concavity;
  }
  return dump(decomposition_object(input, shape, features, params, decompose_options.tau, d, timing, options), options);
}

std::string decomposition_json(const std::string& input, const Shape& shape, const FeatureSet& features,
                               const Options& method_options, const Decomposition& d, const Timings& timing,
                               const ReportOptions& options) {
  if (method_options.method == Method::Alpha) {
    return decomposition_json(input, shape, features, method_options.features, method_options.decompose, d, timing,
                              options);
  }
  const AcdOptions& acd = method_options.acd;
  const json params = {{"method", "acd"},
                       {"tau", acd.tau},
                       {"acd_measure", acd_measure_name(acd.measure)},
                       {"acd_weights", {acd.weights.concavity, acd.weights.distance}}};
  return dump(decomposition_object(input, shape, features, params, acd.tau, d, timing, options), options);
}

std::string error_json(const std::string& input, const std::string& message) {
  return json{{"input", input}, {"error", message}}.dump() + "\n";
}

}  // namespace alphadecomp
