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
json timing_object(const Timings& t) {
  return {{"read", t.read},     {"trace", t.trace},
          {"normalize", t.normalize}, {"mec", t.mec},
          {"sources", t.sources}, {"bridges_pockets", t.bridges_pockets},
          {"cuts", t.cuts},     {"total", t.total}};
}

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
  if (options.timing) j["timing_ms"] = timing_object(timing);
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

// ---------------------------------------------------------------- several pieces

namespace {
bool single(std::size_t pieces, const LeftOut& left_out) { return pieces == 1 && left_out.components == 0; }

// The minimum enclosing circle of every piece together.
Circle whole_mec(const std::vector<Shape>& pieces) {
  if (pieces.size() == 1) return pieces.front().mec;
  Polygon all;
  for (const Shape& s : pieces) all.outer.insert(all.outer.end(), s.polygon.outer.begin(), s.polygon.outer.end());
  return min_enclosing_circle(all);
}

void add_left_out(json& j, const LeftOut& left_out) {
  if (left_out.components > 0) j["left_out"] = {{"components", left_out.components}, {"area", left_out.area}};
}

// Appends a piece's list to the whole's, tagging each item with its piece;
// minima ids and parents are shifted by `id_offset` so that they index the
// whole list.
void append_tagged(json& whole, const json& items, std::size_t piece, std::size_t id_offset = 0, bool ids = false) {
  for (json item : items) {
    item["piece"] = piece;
    if (ids) {
      item["id"] = item["id"].get<std::size_t>() + id_offset;
      if (item["parent"].get<long long>() >= 0) item["parent"] = item["parent"].get<long long>() + static_cast<long long>(id_offset);
    }
    whole.push_back(std::move(item));
  }
}

// Sums the stats of the pieces, key by key.
void add_stats(json& total, const json& piece) {
  for (auto it = piece.begin(); it != piece.end(); ++it) {
    if (!total.contains(it.key())) total[it.key()] = it.value();
    else if (it.value().is_number_integer()) total[it.key()] = total[it.key()].get<long long>() + it.value().get<long long>();
    else total[it.key()] = total[it.key()].get<double>() + it.value().get<double>();
  }
}

// The top-level figures of the whole input.
json whole_object(const std::string* input, const std::vector<Shape>& pieces) {
  std::size_t vertices = 0, holes = 0;
  for (const Shape& s : pieces) {
    vertices += s.polygon.vertex_count();
    holes += s.polygon.holes.size();
  }
  json j = {{"vertices", vertices}, {"holes", holes}, {"diameter", 2 * whole_mec(pieces).radius}};
  if (input) j["input"] = *input;
  return j;
}

json piece_object(const Shape& s) {
  return {{"vertices", s.polygon.vertex_count()},
          {"holes", s.polygon.holes.size()},
          {"area", area(s.polygon)},
          {"diameter", s.diameter}};
}
}  // namespace

std::string info_json(const std::string& input, const std::vector<Shape>& pieces, std::size_t input_vertices,
                      std::size_t polygons_in_file, const LeftOut& left_out, const ReportOptions& options) {
  if (pieces.size() == 1 && left_out.components == 0)
    return info_json(input, pieces.front(), input_vertices, polygons_in_file, options);
  json j = nlohmann::json::parse(info_json(input, pieces.front(), input_vertices, polygons_in_file, options));
  if (pieces.size() > 1) {
    const Circle c = whole_mec(pieces);
    j.update(whole_object(&input, pieces));
    j["mec"] = {{"center", point(c.center)}, {"radius", c.radius}};
    double a = 0;
    int reflex = 0;
    json list = json::array();
    for (const Shape& s : pieces) {
      a += area(s.polygon);
      reflex += reflex_vertex_count(s.polygon);
      json e = piece_object(s);
      e["mec"] = {{"center", point(s.mec.center)}, {"radius", s.mec.radius}};
      e["reflex_vertices"] = reflex_vertex_count(s.polygon);
      list.push_back(std::move(e));
    }
    j["area"] = a;
    j["reflex_vertices"] = reflex;
    j["pieces"] = std::move(list);
  }
  add_left_out(j, left_out);
  return dump(j, options);
}

std::string bridges_json(const std::vector<Shape>& pieces, const std::vector<std::vector<AlphaBridge>>& bridges,
                         double alpha, Engine engine, const ReportOptions& options) {
  if (pieces.size() == 1) return bridges_json(pieces.front(), alpha, engine, bridges.front(), options);
  json j = whole_object(nullptr, pieces);
  j.erase("vertices");
  j.erase("holes");
  j["alpha"] = alpha;
  j["radius"] = alpha * j["diameter"].get<double>() / 2;
  j["engine"] = engine_name(engine);
  json list = json::array(), per = json::array();
  for (std::size_t k = 0; k < pieces.size(); ++k) {
    const json one = nlohmann::json::parse(bridges_json(pieces[k], alpha, engine, bridges[k], options));
    append_tagged(list, one["bridges"], k);
    per.push_back({{"diameter", pieces[k].diameter}, {"radius", one["radius"]}, {"bridges", bridges[k].size()}});
  }
  j["bridges"] = std::move(list);
  j["pieces"] = std::move(per);
  return dump(j, options);
}

std::string features_json(const std::string& input, const std::vector<Shape>& pieces,
                          const std::vector<FeatureSet>& features, const FeatureOptions& feature_options, double tau,
                          const LeftOut& left_out, const ReportOptions& options) {
  if (single(pieces.size(), left_out))
    return features_json(input, pieces.front(), features.front(), feature_options, tau, options);
  json j = nlohmann::json::parse(features_json(input, pieces.front(), features.front(), feature_options, tau, options));
  if (pieces.size() > 1) {
    j.update(whole_object(&input, pieces));
    json list = json::array(), per = json::array();
    for (std::size_t k = 0; k < pieces.size(); ++k) {
      append_tagged(list, minima(pieces[k], features[k], tau), k, list.size(), true);
      json e = piece_object(pieces[k]);
      e["alphas"] = features[k].alphas;
      e["pocket_minima"] = features[k].features.size();
      per.push_back(std::move(e));
    }
    j["pocket_minima"] = std::move(list);
    j["pieces"] = std::move(per);
  }
  add_left_out(j, left_out);
  return dump(j, options);
}

std::string decomposition_json(const std::string& input, const std::vector<PieceResult>& pieces,
                               const Options& method_options, const Timings& timing, const LeftOut& left_out,
                               const ReportOptions& options) {
  const PieceResult& first = pieces.front();
  if (single(pieces.size(), left_out))
    return decomposition_json(input, first.shape, first.features, method_options, first.decomposition, timing, options);
  json j = nlohmann::json::parse(
      decomposition_json(input, first.shape, first.features, method_options, first.decomposition, timing, options));
  if (pieces.size() > 1) {
    std::vector<Shape> shapes;
    for (const PieceResult& p : pieces) shapes.push_back(p.shape);
    j.update(whole_object(&input, shapes));
    json minima_list = json::array(), cuts = json::array(), components = json::array(), stats = json::object();
    json per = json::array();
    for (std::size_t k = 0; k < pieces.size(); ++k) {
      const PieceResult& p = pieces[k];
      const json one = nlohmann::json::parse(
          decomposition_json(input, p.shape, p.features, method_options, p.decomposition, timing, options));
      append_tagged(minima_list, one["pocket_minima"], k, minima_list.size(), true);
      append_tagged(cuts, one["cuts"], k);
      append_tagged(components, one["components"], k);
      add_stats(stats, one["stats"]);
      json e = piece_object(p.shape);
      e["alphas"] = p.features.alphas;
      e["pocket_minima"] = p.features.features.size();
      e["cuts"] = p.decomposition.cuts.size();
      e["components"] = p.decomposition.components.size();
      e["stats"] = one["stats"];
      per.push_back(std::move(e));
    }
    j["pocket_minima"] = std::move(minima_list);
    j["cuts"] = std::move(cuts);
    j["components"] = std::move(components);
    j["stats"] = std::move(stats);
    j["pieces"] = std::move(per);
  }
  add_left_out(j, left_out);
  return dump(j, options);
}

std::string error_json(const std::string& input, const std::string& message) {
  return json{{"input", input}, {"error", message}}.dump() + "\n";
}

}  // namespace alphadecomp
