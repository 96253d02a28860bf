// The explorer page: the data as one inline JSON document, read by inline JS.
#include <cmath>
#include <map>
#include <stdexcept>
#include <nlohmann/json.hpp>
#include <utility>

#include "alphadecomp/errors.hpp"
#include "alphadecomp/explore.hpp"
#include "alphadecomp/html.hpp"
#include "alphadecomp/svg.hpp"
#include "explore/page_template.hpp"

namespace alphadecomp {
namespace {

using nlohmann::json;

// Derived points (bridges, tangent points) are only drawn, so 1/8192 of the
// extent is plenty; P itself stays exact so the downloads are exact.
constexpr double kQuantSteps = 8192;

// The drawing frame: grid units shifted to the bounding box and divided by a
// power of two, so P's grid integers map into it without rounding.
class Frame {
 public:
  explicit Frame(const Shape& shape) : grid_(shape.grid) {
    bool first = true;
    for (std::size_t k = 0; k < shape.polygon.boundary_count(); ++k) {
      for (const Point& p : shape.polygon.boundary(k)) {
        const IPoint g = to_grid(grid_, p);
        if (!(from_grid(grid_, g) == p)) throw InputError("explore: the shape is not normalised (a vertex is off its grid)");
        if (first || g.x < x0_) x0_ = g.x;
        if (first || g.y < y0_) y0_ = g.y;
        if (first || g.x > x1_) x1_ = g.x;
        if (first || g.y > y1_) y1_ = g.y;
        first = false;
      }
    }
    const double extent = static_cast<double>(std::max(x1_ - x0_, y1_ - y0_));
    while (extent / step_ > kQuantSteps) step_ *= 2;
  }
  [[nodiscard]] long long qx(double x) const {
    return std::llround(((x - grid_.origin_x) * grid_.scale - static_cast<double>(x0_)) / step_);
  }
  [[nodiscard]] long long qy(double y) const {
    return std::llround(((y - grid_.origin_y) * grid_.scale - static_cast<double>(y0_)) / step_);
  }
  void push(json& flat, Point p) const {
    flat.push_back(qx(p.x));
    flat.push_back(qy(p.y));
  }
  [[nodiscard]] double length(double user_units) const { return user_units * grid_.scale / step_; }
  [[nodiscard]] json header() const {
    return {{"origin_x", grid_.origin_x}, {"origin_y", grid_.origin_y}, {"scale", grid_.scale},
            {"x0", x0_},      {"y0", y0_},      {"step", step_},
            {"w", static_cast<double>(x1_ - x0_) / step_}, {"h", static_cast<double>(y1_ - y0_) / step_}};
  }

 private:
  Grid grid_;
  std::int64_t x0_ = 0, y0_ = 0, x1_ = 0, y1_ = 0;
  double step_ = 1;
};

// Index lists as [first, length] runs of consecutive indices: P~ keeps long
// stretches of P, so this is far smaller than the list.
json runs(const std::vector<int>& indices) {
  json out = json::array();
  for (std::size_t i = 0; i < indices.size();) {
    std::size_t j = i + 1;
    while (j < indices.size() && indices[j] == indices[j - 1] + 1) ++j;
    out.push_back(indices[i]);
    out.push_back(static_cast<int>(j - i));
    i = j;
  }
  return out;
}

json simplified_json(const SimplifiedPolygon& s) {
  json out = json::array();
  for (const auto& ring : s.rings) out.push_back(runs(ring));
  return out;
}

// Every component vertex is a vertex of P (cuts join vertices of P), so a
// component ring is a few stretches of P's boundaries: [boundary, first, length] triples.
class VertexIndex {
 public:
  explicit VertexIndex(const Polygon& p) : p_(p) {
    for (std::size_t k = 0; k < p.boundary_count(); ++k)
      for (std::size_t i = 0; i < p.boundary(k).size(); ++i)
        index_.emplace(std::make_pair(p.boundary(k)[i].x, p.boundary(k)[i].y), VertexRef{static_cast<int>(k), static_cast<int>(i)});
  }
  // A vertex that is not one of P's (none is expected) is written as its own
  // [-1, gx, gy] triple in grid units, so the page still draws it.
  [[nodiscard]] json ring(const Ring& r, const Grid& grid) const {
    json out = json::array();
    int k = -1, first = 0, len = 0;
    for (const Point& q : r) {
      const auto it = index_.find({q.x, q.y});
      if (it == index_.end()) {
        if (len > 0) out.insert(out.end(), {k, first, len});
        len = 0;
        const IPoint g = to_grid(grid, q);
        out.insert(out.end(), {json(-1), json(g.x), json(g.y)});
        continue;
      }
      const VertexRef v = it->second;
      const int n = static_cast<int>(p_.boundary(static_cast<std::size_t>(v.boundary)).size());
      if (len > 0 && v.boundary == k && v.index == (first + len) % n) {
        ++len;
        continue;
      }
      if (len > 0) out.insert(out.end(), {k, first, len});
      k = v.boundary;
      first = v.index;
      len = 1;
    }
    if (len > 0) out.insert(out.end(), {k, first, len});
    return out;
  }

 private:
  const Polygon& p_;
  std::map<std::pair<double, double>, VertexRef> index_;
};

json rings_json(const Shape& shape) {
  json out = json::array();
  for (std::size_t k = 0; k < shape.polygon.boundary_count(); ++k) {
    json flat = json::array();
    for (const Point& p : shape.polygon.boundary(k)) {
      const IPoint g = to_grid(shape.grid, p);
      flat.push_back(g.x);
      flat.push_back(g.y);
    }
    out.push_back(std::move(flat));
  }
  return out;
}

json features_json(const FeatureSet& fs) {
  json out = json::array();
  for (const Feature& f : fs.features) {
    out.push_back({f.vertex.boundary, f.vertex.index, f.concavity, f.alpha_birth,
                   f.survives() ? json(nullptr) : json(f.alpha_death), f.parent});
  }
  return out;
}

json alpha_json(const Shape& shape, const Frame& frame, const ExploreAlpha& a) {
  json bridges = json::array();
  for (const AlphaBridge& b : a.bridges) {
    frame.push(bridges, b.center);
    frame.push(bridges, b.a);
    frame.push(bridges, b.b);
  }
  json pockets = json::array();
  for (const PocketNode& node : a.pockets) {
    const PocketSpan s = pocket_span(shape, node);
    json p = {s.boundary, s.first, s.count};
    frame.push(p, node.bridge.a);
    frame.push(p, node.bridge.b);
    p.insert(p.end(), {node.minimum.boundary, node.minimum.index, node.concavity, node.feature, node.parent});
    pockets.push_back(std::move(p));
  }
  return {{"alpha", a.alpha},
          {"r", std::round(frame.length(a.alpha * shape.diameter / 2) * 100) / 100},
          {"bridges", std::move(bridges)},
          {"pockets", std::move(pockets)},
          {"simplified", simplified_json(a.simplified)}};
}

json stats_json(const Decomposition& d) {
  const CutStats& s = d.stats;
  return {{"components", d.components.size()}, {"candidates", s.candidates}, {"improper", s.improper},
          {"rejected", s.rejected},           {"cut_sets", s.cut_sets},     {"conflicts", s.conflicts},
          {"unresolved", s.unresolved},       {"repaired", s.repaired},     {"objective", s.objective}};
}

json tau_json(const VertexIndex& index, const Grid& grid, const ExploreTau& t, ExploreKnob knob) {
  json components = json::array();
  for (const Polygon& c : t.decomposition.components) {
    json rings = json::array({index.ring(c.outer, grid)});
    for (const Ring& h : c.holes) rings.push_back(index.ring(h, grid));
    components.push_back(std::move(rings));
  }
  json cuts = json::array();
  for (const Cut& c : t.decomposition.cuts)
    cuts.push_back({c.from.boundary, c.from.index, c.to.boundary, c.to.index, c.score});
  json stop = {{"tau", t.tau},
               {"intolerable", t.intolerable},
               {"components", std::move(components)},
               {"cuts", std::move(cuts)},
               {"stats", stats_json(t.decomposition)}};
  if (knob == ExploreKnob::MinStrength) stop["min_strength"] = t.min_strength;
  return stop;
}

json params_json(const ExploreOptions& o, const ExploreData& d) {
  const FeatureOptions& f = o.features;
  json params = {{"alphas", d.hierarchy.features.alphas},
                 {"alpha_min", f.alphas.empty() ? f.alpha_min : f.alphas.front()},
                 {"alpha_max", f.alphas.empty() ? f.alpha_max : f.alphas.back()},
                 {"alpha_steps", f.alphas.empty() ? f.alpha_steps : static_cast<int>(f.alphas.size())},
                 {"engine", f.engine == Engine::Convolution ? "convolution" : "medial"},
                 {"solver", o.decompose.solver == Solver::Exact ? "exact" : "dp"},
                 {"max_cuts", o.decompose.max_cuts}};
  // As in decompose's report: only a non-paper preset is named.
  if (o.preset != Preset::Paper) params["preset"] = to_string(o.preset);
  if (d.knob == ExploreKnob::MinStrength) {
    const PartCutOptions& p = o.decompose.parts;
    params["min_strength"] = p.min_strength;
    params["min_concavity"] = p.min_concavity;
    params["min_length"] = p.min_length;
    params["min_part_area"] = p.min_part_area;
  }
  return params;
}

json page_json(const Shape& shape, const ExploreData& data, const ExploreOptions& options) {
  const Frame frame(shape);
  const VertexIndex index(shape.polygon);
  json alphas = json::array();
  for (const ExploreAlpha& a : data.alphas) alphas.push_back(alpha_json(shape, frame, a));
  json taus = json::array();
  for (const ExploreTau& t : data.taus) taus.push_back(tau_json(index, shape.grid, t, data.knob));
  json palette = json::array();
  for (std::size_t i = 0; i < palette_size(); ++i) palette.push_back(palette_colour(i));
  return {{"title", options.title},
          {"vertices", shape.polygon.vertex_count()},
          {"holes", shape.polygon.holes.size()},
          {"diameter", shape.diameter},
          {"frame", frame.header()},
          {"rings", rings_json(shape)},
          {"params", params_json(options, data)},
          {"features", features_json(data.hierarchy.features)},
          {"alphas", std::move(alphas)},
          {"simplified", simplified_json(data.simplified)},
          {"knob", data.knob == ExploreKnob::Tau ? "tau" : "min_strength"},
          {"taus", std::move(taus)},
          {"initial_tau", data.initial_tau},
          {"palette", std::move(palette)}};
}

// The template holds @TITLE@ once, then @DATA@ once. Both are located in the
// template itself, so a title that spells a placeholder cannot move the data.
std::string fill_template(const std::string& title, const std::string& data) {
  const std::string& t = detail::explore_template();
  const std::size_t at_title = t.find("@TITLE@");
  const std::size_t at_data = t.find("@DATA@");
  if (at_title == std::string::npos || at_data == std::string::npos || at_data < at_title)
    throw std::logic_error("explore page template lost its placeholders");
  std::string out = t.substr(0, at_title);
  out += title;
  out.append(t, at_title + 7, at_data - at_title - 7);
  out += data;
  out.append(t, at_data + 6);
  return out;
}

}  // namespace

std::string explore_page(const Shape& shape, const ExploreData& data, const ExploreOptions& options) {
  if (data.alphas.empty() || data.taus.empty()) throw InputError("explore: no alpha samples or no tau stops");
  const std::string title = options.title.empty() ? "alphadecomp explore" : "alphadecomp explore: " + options.title;
  return fill_template(html_escape(title), script_json(page_json(shape, data, options).dump(
                                               -1, ' ', false, nlohmann::json::error_handler_t::replace)));
}

std::string explore_page(const Shape& shape, const ExploreOptions& options) {
  return explore_page(shape, explore_data(shape, options), options);
}

}  // namespace alphadecomp
