#include "alphadecomp/report.hpp"

#include "alphadecomp/errors.hpp"
#include "alphadecomp/limits.hpp"
#include "alphadecomp/options.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <functional>

#include "write/json_out.hpp"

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

// Every report's writer: an indent of thousands of spaces a level only makes
// a report larger (nlohmann's own serializer read past its buffer above 1024).
JsonOut writer(const ReportOptions& options) {
  if (options.indent < -1 || options.indent > kMaxJsonIndent)
    throw InputError("indent must be from -1 (one line) to " + std::to_string(kMaxJsonIndent) + ", got " +
                     std::to_string(options.indent));
  return JsonOut(options.indent);
}

std::string finish(JsonOut& w) { return w.take_line(); }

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
  for (std::size_t i = 0; i < features.minima.size(); ++i) {
    const Feature& f = features.minima[i];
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
  if (rule == CutRule::PartCuts) w.key("cut_rule").plain(to_string(rule));
  w.key("engine").plain(to_string(o.engine));
}
}  // namespace

std::string info_json(const std::string& input, const Shape& shape, std::size_t input_vertices,
                      std::size_t polygons_in_file, const ReportOptions& options) {
  const Polygon& p = shape.polygon;
  JsonOut w = writer(options);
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
  JsonOut w = writer(options);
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
      .plain(to_string(engine))
      .key("radius")
      .value(alpha * shape.diameter / 2)
      .end_object();
  return finish(w);
}

std::string features_json(const std::string& input, const Shape& shape, const FeatureSet& features,
                          const FeatureOptions& feature_options, double tau, const ReportOptions& options) {
  JsonOut w = writer(options);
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
  JsonOut w = writer(options);
  // About 70 bytes a coordinate pair and 400 a pocket minimum, indented.
  w.reserve(70 * (shape.polygon.vertex_count() + 2 * d.cuts.size()) + 400 * features.minima.size() + 4096);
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
        .key("mec")
        .value(timing.mec)
        .key("normalize")
        .value(timing.normalize)
        .key("read")
        .value(timing.read)
        .key("sources")
        .value(timing.sources)
        .key("total")
        .value(timing.total)
        .key("trace")
        .value(timing.trace)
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
  w.key("max_cuts").value(decompose_options.max_cuts).key("method").plain(to_string(Method::Alpha));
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
      .plain(to_string(decompose_options.solver))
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
        .string(to_string(acd.measure))
        .key("acd_weights")
        .begin_array()
        .value(acd.weights.concavity)
        .value(acd.weights.distance)
        .end_array()
        .key("method")
        .plain(to_string(Method::Acd));
    if (method_options.preset != Preset::Paper) w.key("preset").string(to_string(method_options.preset));
    w.key("tau").value(acd.tau);
  };
  return decomposition_text(input, shape, features, params, acd.tau, d, timing, options);
}

// ---------------------------------------------------------------- several pieces

namespace {
// An input of several pieces is reported by merging the pieces' own reports,
// read back as nlohmann values (JsonOut writes the same bytes nlohmann
// would, so one piece's figures read the same in both).
std::string dump(const json& j, const ReportOptions& options) { return j.dump(options.indent) + "\n"; }

json point(Point p) { return json::array({p.x, p.y}); }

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
  j["engine"] = to_string(engine);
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
      const json one = nlohmann::json::parse(features_json(input, pieces[k], features[k], feature_options, tau, options));
      append_tagged(list, one["pocket_minima"], k, list.size(), true);
      json e = piece_object(pieces[k]);
      e["alphas"] = features[k].alphas;
      e["pocket_minima"] = features[k].minima.size();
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
      e["pocket_minima"] = p.features.minima.size();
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
  // Names of inputs are bytes from the file system, not always UTF-8.
  return json{{"input", input}, {"error", message}}.dump(-1, ' ', false, json::error_handler_t::replace) + "\n";
}

}  // namespace alphadecomp
