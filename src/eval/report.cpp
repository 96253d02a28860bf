// The evaluation's JSON report and text table, laid out as gt_eval.py's, so
// that a figure has the same name and place in both.
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "eval/eval.hpp"

namespace alphadecomp {
namespace {

// Ordered: gt_eval writes its members in the order of its code, and a diff
// of the two reports is only readable when the orders agree.
using ojson = nlohmann::ordered_json;

// One shape's figures under gt_eval's names; the assignment figures exist
// only for a decomposition (a baseline's parts are triangles already).
ojson figures_json(const MethodShape& s) {
  const ShapeFigures& f = s.figures;
  ojson j = {{"cls", s.cls},
             {"n_annot", s.n_annot},
             {"n_tri", s.n_tri},
             {"ri", f.ri},
             {"gce", f.gce},
             {"lce", f.lce},
             {"parts", f.parts},
             {"human_parts", f.human_parts},
             {"part_diff", f.part_diff},
             {"abs_part_diff", f.abs_part_diff},
             {"human_parts_median", f.human_parts_median},
             {"parts_big", f.parts_big},
             {"human_parts_big", f.human_parts_big}};
  if (s.decomposition) {
    const TriangleAssignment& a = s.assignment;
    j["misses"] = a.misses;
    j["miss_area"] = a.miss_area;
    j["overlaps"] = a.overlaps;
    j["area_ratio"] = a.area_ratio;
    j["parts_hit"] = a.parts_hit;
  }
  if (s.human) j["pairs_sampled"] = s.pairs_sampled;
  return j;
}

ojson summary_json(const ScoreSummary& s) {
  ojson j = {{"n_shapes", s.n_shapes}};
  for (const auto& [k, v] : s.means) j[k] = v;
  for (const auto& [k, v] : s.totals) j[k] = v;
  return j;
}

// The parameters each method ran with, so that a report says by itself what
// its figures are of (a preset's name alone would not, once options override it).
ojson params_json(const Options& o) {
  if (o.method == Method::Acd) {
    return {{"method", to_string(Method::Acd)},
            {"tau", o.acd.tau},
            {"acd_measure", to_string(o.acd.measure)},
            {"acd_weights", {o.acd.weights.concavity, o.acd.weights.distance}}};
  }
  const FeatureOptions& f = o.features;
  ojson j = {{"method", to_string(Method::Alpha)}, {"preset", to_string(o.preset)}};
  if (!f.alphas.empty()) j["alphas"] = f.alphas;
  j["alpha_min"] = f.alpha_min;
  j["alpha_max"] = f.alpha_max;
  j["alpha_steps"] = f.alphas.empty() ? f.alpha_steps : static_cast<int>(f.alphas.size());
  j["engine"] = to_string(f.engine);
  j["tau"] = o.decompose.tau;
  j["solver"] = to_string(o.decompose.solver);
  j["max_cuts"] = o.decompose.max_cuts;
  return j;
}

std::string source_of(const MethodReport& m) {
  if (!m.decomposition) return m.label;
  if (m.options.method == Method::Acd) return "approximate convex decomposition";
  return std::string("alpha-decomposition, preset ") + to_string(m.options.preset);
}

}  // namespace

std::string eval_json(const EvalReport& r, bool timing) {
  ojson issues = ojson::object();
  for (const auto& [kind, v] : r.issues.lists) issues[kind] = v;
  for (const auto& [kind, m] : r.issues.by_shape) {
    ojson o = ojson::object();
    for (const auto& [name, why] : m) o[name] = why;
    issues[kind] = o;
  }
  ojson methods = ojson::object();
  for (const MethodReport& m : r.methods) {
    ojson per_class = ojson::object();
    for (const auto& [cls, s] : m.per_class) per_class[cls] = summary_json(s);
    ojson skipped = ojson::object();
    for (const auto& [kind, v] : m.skipped) skipped[kind] = v;
    ojson per_shape = ojson::object();
    for (const MethodShape& s : m.shapes) per_shape[s.name] = figures_json(s);
    ojson j = {{"kind", m.decomposition ? "decomposition" : "baseline"}, {"source", source_of(m)}};
    if (m.decomposition) j["params"] = params_json(m.options);
    j["summary"] = summary_json(m.summary);
    j["per_class"] = std::move(per_class);
    j["skipped"] = std::move(skipped);
    j["per_shape"] = std::move(per_shape);
    methods[m.label] = std::move(j);
  }
  ojson out = {{"tool", "alphadecomp eval"},
               {"split", r.split},
               {"n_shapes_listed", r.listed},
               {"data_issues", std::move(issues)},
               {"methods", std::move(methods)}};
  if (timing) out["seconds"] = r.seconds;
  // Shape names come from file names, which need not be UTF-8.
  return out.dump(1, ' ', false, nlohmann::ordered_json::error_handler_t::replace) + "\n";
}

// Fixed-width columns, labels cut at 24 bytes: a table read in a terminal
// next to gt_eval's, not parsed (the JSON is for that).
std::string eval_table(const EvalReport& r) {
  char line[256];
  std::string out;
  std::snprintf(line, sizeof line, "%-24s %5s %6s %6s %6s %6s %6s %6s %5s %5s %6s\n", "method", "n", "RI", "GCE", "LCE",
                "parts", "hum.p", "|dp|", "p1%", "h1%", "misses");
  out += line;
  out += std::string(out.size() - 1, '-') + "\n";
  for (const MethodReport& m : r.methods) {
    const ScoreSummary& s = m.summary;
    const auto total = s.totals.find("misses_total");
    const std::string misses = total == s.totals.end() ? "-" : std::to_string(total->second);
    std::snprintf(line, sizeof line, "%-24.24s %5d %6.4f %6.4f %6.4f %6.2f %6.2f %6.2f %5.2f %5.2f %6s\n",
                  m.label.c_str(), s.n_shapes, s["ri"], s["gce"], s["lce"], s["parts"], s["human_parts"],
                  s["abs_part_diff"], s["parts_big"], s["human_parts_big"], misses.c_str());
    out += line;
  }
  return out;
}

}  // namespace alphadecomp
