// A split of the 2D Shape Structure Dataset read and scored shape by shape,
// with gt_eval.py's handling of data defects: a defective file is reported
// under gt_eval's name for the defect and skipped, the run goes on.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "eval/eval.hpp"
#include "io/io_detail.hpp"

namespace alphadecomp {
namespace {

using json = nlohmann::json;
namespace fs = std::filesystem;

const std::vector<std::string> kBaselines{"one-part", "human", "majority"};

// What one shape contributes: its issues in the order met, and per method
// either an entry or the reason it is skipped.
struct ShapeOutcome {
  std::vector<std::pair<std::string, std::string>> lists;           // kind, entry
  std::vector<std::pair<std::string, std::string>> by_shape;        // kind, reason
  bool scored = false;
  GroundTruth truth;
  std::vector<MethodShape> entries;                                 // per method
  std::vector<std::pair<std::string, std::string>> skipped;         // per method: kind, entry ("" = scored)
};

// gt_eval's read_json: a missing file and a malformed one are issues.
bool read_json(const fs::path& path, const std::string& kind, const std::string& name, ShapeOutcome& out, json& doc) {
  std::error_code ec;
  if (!fs::exists(path, ec)) {
    out.lists.push_back({"missing_" + kind, name});
    return false;
  }
  try {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError("cannot read the file");
    std::stringstream ss;
    ss << in.rdbuf();
    doc = io_detail::parse_json(ss.str(), path.string());
    return true;
  } catch (const std::exception& e) {
    out.lists.push_back({"malformed_" + kind, name + ": " + e.what()});
    return false;
  }
}

// A label is an integer whether the file writes it as 3 or 3.0 (numpy's
// dumps do both); 3.5, NaN or a number beyond int64 is not, and drops the row
// as gt_eval drops it.
bool integral(const json& v, std::int64_t& out) {
  if (v.is_number_integer()) {
    out = v.get<std::int64_t>();
    return true;
  }
  if (v.is_number_float()) {
    const double d = v.get<double>();
    if (std::isfinite(d) && d == std::trunc(d) && std::abs(d) < 9e18) {
      out = static_cast<std::int64_t>(d);
      return true;
    }
  }
  return false;
}

// One label row; false when an entry is not an integer.
bool label_row(const json& row, std::vector<std::int64_t>& labels) {
  labels.clear();
  for (const json& v : row) {
    std::int64_t x = 0;
    if (!integral(v, x)) return false;
    labels.push_back(x);
  }
  return true;
}

// Coordinates must be numbers; a string that looks like one is refused, as
// numpy's float64 conversion of a JSON list refuses it in gt_eval.
double number(const json& v, const char* what) {
  if (!v.is_number()) throw InputError(std::string(what) + " is not a number");
  return v.get<double>();
}

// gt_eval's Shape: points, triangles, weights, centroids and adjacency.
// Throws InputError where gt_eval's constructor raises.
void read_triangulation(const json& doc, GroundTruth& g) {
  if (!doc.is_object() || !doc.contains("points") || !doc["points"].is_array()) throw InputError("'points'");
  for (const json& p : doc["points"]) {
    if (!p.is_object() || !p.contains("x") || !p.contains("y")) throw InputError("a point lacks 'x' or 'y'");
    g.points.push_back({number(p["x"], "x"), number(p["y"], "y")});
  }
  if (!doc.contains("triangles") || !doc["triangles"].is_array()) throw InputError("'triangles'");
  const auto np = static_cast<std::int64_t>(g.points.size());
  for (const json& t : doc["triangles"]) {
    Triangle tr{};
    int k = 0;
    for (const char* key : {"p1", "p2", "p3"}) {
      std::int64_t i = 0;
      if (!t.is_object() || !t.contains(key) || !integral(t[key], i)) throw InputError("a triangle lacks an integer p1, p2 or p3");
      if (i < 0 || i >= np) throw InputError("triangle index out of range or no triangles");
      tr.p[k++] = static_cast<int>(i);
    }
    g.triangles.push_back(tr);
  }
  if (g.triangles.empty()) throw InputError("triangle index out of range or no triangles");
  std::vector<double> area;
  for (const Triangle& t : g.triangles) {
    const Point& a = g.points[static_cast<std::size_t>(t.p[0])];
    const Point& b = g.points[static_cast<std::size_t>(t.p[1])];
    const Point& c = g.points[static_cast<std::size_t>(t.p[2])];
    const double d1x = b.x - a.x, d1y = b.y - a.y, d2x = c.x - a.x, d2y = c.y - a.y;
    area.push_back(0.5 * std::abs(d1x * d2y - d1y * d2x));
    g.centroids.push_back({(a.x + b.x + c.x) / 3, (a.y + b.y + c.y) / 3});
  }
  for (double a : area) g.area += a;
  if (!(g.area > 0)) throw InputError("zero total triangle area");
  for (double a : area) g.weight.push_back(a / g.area);
  g.adjacency = triangle_adjacency(g.points, g.triangles);
}

// A row of the report for one shape: the class and counts every method's
// row repeats, so that each row can be read (and averaged) on its own.
MethodShape entry_for(const GroundTruth& g, const ShapeFigures& f) {
  MethodShape m;
  m.name = g.name;
  m.cls = g.cls;
  m.n_annot = static_cast<int>(g.annotations.size());
  m.n_tri = static_cast<int>(g.triangles.size());
  m.figures = f;
  return m;
}

// One shape of the split, every method and baseline on it. A defect in the
// data drops only what depends on it (a missing majority row drops the
// majority baseline, not the shape) and is listed, so that the means are
// over the same shapes as gt_eval's.
ShapeOutcome evaluate_shape(const fs::path& root, const std::string& name, const EvalOptions& o) {
  ShapeOutcome out;
  GroundTruth& g = out.truth;
  g.name = name;
  g.cls = shape_class(name);
  const fs::path shape_path = root / "Shapes" / (name + ".json");
  json sd, ad;
  const bool have_shape = read_json(shape_path, "shape", name, out, sd);
  const bool have_annotations = read_json(root / "Annotations" / (name + ".json"), "annotation", name, out, ad);
  if (!have_shape || !have_annotations) return out;
  try {
    read_triangulation(sd, g);
  } catch (const std::exception& e) {
    out.lists.push_back({"bad_shape", name + ": " + e.what()});
    return out;
  }
  const std::size_t nt = g.triangles.size();
  std::size_t rows = 0, short_rows = 0, bad_labels = 0;
  std::vector<std::int64_t> labels;
  if (ad.is_object() && ad.contains("annotations") && ad["annotations"].is_array()) {
    for (const json& row : ad["annotations"]) {
      if (!row.is_array()) continue;
      ++rows;
      if (row.size() != nt) {
        ++short_rows;
      } else if (!label_row(row, labels)) {
        ++bad_labels;
      } else {
        g.annotations.push_back(label_regions(labels, g.adjacency));
      }
    }
  }
  if (short_rows + bad_labels > 0) {
    std::string why = std::to_string(short_rows + bad_labels) + " of " + std::to_string(rows) + " rows ";
    why += bad_labels == 0 ? "length != " + std::to_string(nt) + " triangles"
                           : "length != " + std::to_string(nt) + " triangles or with labels that are not integers";
    out.by_shape.push_back({"dropped_rows", why});
  }
  if (g.annotations.empty()) {
    out.lists.push_back({"no_valid_annotation", name});
    return out;
  }
  if (g.adjacency.size() + 1 < nt) {  // the dual graph cannot be connected
    const int groups = region_count(label_regions(std::vector<std::int64_t>(nt, 0), g.adjacency));
    if (groups > 1)
      out.by_shape.push_back({"disconnected_triangulation",
                              std::to_string(groups) + " edge-connected triangle groups (regions split there)"});
  }

  // The majority vote: for its baseline and for the gallery. A defect of the
  // majority file is an issue of the run only when its baseline is scored;
  // otherwise it only leaves the gallery without the majority picture.
  const bool want_majority = std::find(o.baselines.begin(), o.baselines.end(), "majority") != o.baselines.end();
  {
    ShapeOutcome scratch;
    json md;
    ShapeOutcome& sink = want_majority ? out : scratch;
    if (read_json(root / "Majority" / (name + ".json"), "majority", name, sink, md) && md.is_object() &&
        md.contains("majority") && md["majority"].is_array() && md["majority"].size() == nt &&
        label_row(md["majority"], labels))
      g.majority = label_regions(labels, g.adjacency);
  }

  // The decompositions, on the outline in the shape file: the triangles are
  // the ground truth's, the outline is what a user of the method would give.
  // An outline that cannot be read fails every method of the shape, and is
  // listed per method, as gt_eval lists a candidate it cannot load.
  Shape shape;
  std::string load_error;
  if (!o.methods.empty()) {
    try {
      const PolygonSet polys = io_detail::shape_json_from_json(sd, shape_path.string());
      if (polys.empty()) throw InputError("no polygon in the shape file", shape_path.string());
      shape = normalize(polys.front());
    } catch (const std::exception& e) {
      load_error = e.what();
    }
  }
  for (const EvalMethod& m : o.methods) {
    if (!load_error.empty()) {
      out.entries.emplace_back();
      out.skipped.push_back({"failed", name + ": " + load_error});
      continue;
    }
    Result r;
    MethodShape e;
    try {
      r = decompose(shape, m.options);
      TriangleAssignment a = assign_triangles(g.centroids, g.weight, g.area, r.decomposition.components);
      e = entry_for(g, score_against(a.parts, a.components, g.annotations, g.weight));
      e.decomposition = true;
      e.assignment = std::move(a);
      e.components = r.decomposition.components;
    } catch (const std::exception& x) {
      // A shape the method refuses is a skip of that method, not the end of
      // the run: the means are then over the shapes it decomposed.
      out.entries.emplace_back();
      out.skipped.push_back({"failed", name + ": " + x.what()});
      continue;
    }
    out.entries.push_back(std::move(e));
    out.skipped.push_back({"", ""});
    if (!o.parts_dir.empty()) {
      ReportOptions ro;
      ro.timing = false;
      write_file_atomic((fs::path(o.parts_dir) / m.label / (name + ".json")).string(),
                        decomposition_json(shape_path.string(), shape, r.features, m.options, r.decomposition,
                                           r.timing, ro));
    }
  }
  for (const std::string& b : o.baselines) {
    if (b == "one-part") {
      out.entries.push_back(entry_for(g, score_against(std::vector<int>(nt, 0), 1, g.annotations, g.weight)));
      out.skipped.push_back({"", ""});
    } else if (b == "human") {
      if (g.annotations.size() < 2) {
        out.entries.emplace_back();
        out.skipped.push_back({"fewer_than_2_annotations", name});
        continue;
      }
      const AnnotatorPairs pairs = annotator_pairs(static_cast<int>(g.annotations.size()), o.human_max_pairs);
      MethodShape e = entry_for(g, score_human(g.annotations, g.weight, pairs));
      e.human = true;
      e.pairs_sampled = pairs.sampled;
      out.entries.push_back(std::move(e));
      out.skipped.push_back({"", ""});
    } else {
      if (g.majority.empty()) {
        out.entries.emplace_back();
        out.skipped.push_back({"no_usable_majority", name});
        continue;
      }
      out.entries.push_back(entry_for(g, score_against(g.majority, region_count(g.majority), g.annotations, g.weight)));
      out.skipped.push_back({"", ""});
    }
  }
  out.scored = true;
  // The report keeps every shape's ground truth for the gallery, which draws
  // the majority and not the annotations; they are most of its memory.
  g.annotations.clear();
  g.annotations.shrink_to_fit();
  return out;
}

// gt_eval's mean_block.
ScoreSummary summarise(const std::vector<const MethodShape*>& rows) {
  ScoreSummary s;
  s.n_shapes = static_cast<int>(rows.size());
  if (rows.empty()) return s;
  std::map<std::string, std::vector<double>> values;
  for (const MethodShape* r : rows) {
    const ShapeFigures& f = r->figures;
    for (const auto& [k, v] : std::initializer_list<std::pair<const char*, double>>{
             {"n_annot", r->n_annot}, {"n_tri", r->n_tri}, {"ri", f.ri}, {"gce", f.gce}, {"lce", f.lce},
             {"parts", f.parts}, {"human_parts", f.human_parts}, {"part_diff", f.part_diff},
             {"abs_part_diff", f.abs_part_diff}, {"human_parts_median", f.human_parts_median},
             {"parts_big", f.parts_big}, {"human_parts_big", f.human_parts_big}})
      values[k].push_back(v);
    if (r->decomposition) {
      const TriangleAssignment& a = r->assignment;
      values["misses"].push_back(a.misses);
      values["miss_area"].push_back(a.miss_area);
      values["overlaps"].push_back(a.overlaps);
      values["area_ratio"].push_back(a.area_ratio);
      values["parts_hit"].push_back(a.parts_hit);
    }
  }
  for (const auto& [k, v] : values) {
    double sum = 0;
    for (double x : v) sum += x;
    const double mean = sum / static_cast<double>(v.size());
    s.means[k] = mean;
    // gt_eval gives the standard error of the mean of the three scores, so
    // that two methods' means can be told apart from noise.
    if ((k == "ri" || k == "gce" || k == "lce") && v.size() > 1) {
      double ss = 0;
      for (double x : v) ss += (x - mean) * (x - mean);
      s.means[k + "_sem"] = std::sqrt(ss / static_cast<double>(v.size() - 1)) / std::sqrt(static_cast<double>(v.size()));
    }
  }
  if (values.count("misses")) {
    for (const char* k : {"misses", "overlaps"}) {
      long long total = 0, shapes = 0;
      for (const MethodShape* r : rows) {
        const int v = std::string(k) == "misses" ? r->assignment.misses : r->assignment.overlaps;
        total += v;
        shapes += v > 0 ? 1 : 0;
      }
      s.totals[std::string(k) + "_total"] = total;
      s.totals["shapes_with_" + std::string(k)] = shapes;
    }
  }
  return s;
}

// The shapes of a split are the .json files of its Shapes folder, sorted so
// that the report's order does not depend on the file system.
std::vector<std::string> list_names(const fs::path& shapes_dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(shapes_dir)) {
    const std::string f = e.path().filename().string();
    if (f.size() >= 5 && f.compare(f.size() - 5, 5, ".json") == 0) names.push_back(f.substr(0, f.size() - 5));
  }
  std::sort(names.begin(), names.end());
  return names;
}

}  // namespace

double ScoreSummary::operator[](const std::string& key) const {
  const auto it = means.find(key);
  return it == means.end() ? std::numeric_limits<double>::quiet_NaN() : it->second;
}

const MethodReport* EvalReport::method(const std::string& label) const {
  for (const MethodReport& m : methods)
    if (m.label == label) return &m;
  return nullptr;
}

EvalReport evaluate_dataset(const std::string& dir, const EvalOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  const fs::path root(dir);
  std::error_code ec;
  if (!fs::is_directory(root / "Shapes", ec)) throw InputError("no Shapes folder in the dataset", dir);
  for (const std::string& b : options.baselines)
    if (std::find(kBaselines.begin(), kBaselines.end(), b) == kBaselines.end())
      throw InputError("unknown baseline " + io_detail::quote_token(b) + " (choose one-part, human, majority)");
  // A label is a key of the report and a folder of --parts, so two methods
  // may not share one.
  std::vector<std::string> labels;
  for (const EvalMethod& m : options.methods) labels.push_back(m.label);
  labels.insert(labels.end(), options.baselines.begin(), options.baselines.end());
  for (std::size_t i = 0; i < labels.size(); ++i)
    if (std::find(labels.begin(), labels.begin() + static_cast<long>(i), labels[i]) != labels.begin() + static_cast<long>(i))
      throw InputError("two methods are labelled " + io_detail::quote_token(labels[i]));
  if (!options.parts_dir.empty())
    for (const EvalMethod& m : options.methods) fs::create_directories(fs::path(options.parts_dir) / m.label);

  std::vector<std::string> names;
  for (const std::string& n : list_names(root / "Shapes")) {
    if (!options.classes.empty() &&
        std::find(options.classes.begin(), options.classes.end(), shape_class(n)) == options.classes.end())
      continue;
    if (!options.names.empty() && std::find(options.names.begin(), options.names.end(), n) == options.names.end())
      continue;
    names.push_back(n);
  }

  // Each shape's outcome has its own slot, merged in name order below, so that
  // the report is the same for any number of jobs.
  std::vector<ShapeOutcome> outcomes(names.size());
  std::atomic<std::size_t> next{0};
  std::vector<std::exception_ptr> errors(names.size());
  auto worker = [&] {
    for (std::size_t i = next++; i < names.size(); i = next++) {
      try {
        outcomes[i] = evaluate_shape(root, names[i], options);
      } catch (...) {  // a failure to write, or to allocate: the run stops
        errors[i] = std::current_exception();
        next = names.size();
      }
    }
  };
  std::vector<std::thread> pool;
  for (int j = 1; j < std::max(1, options.jobs); ++j) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  for (const std::exception_ptr& e : errors)
    if (e) std::rethrow_exception(e);

  EvalReport r;
  r.split = dir;
  r.listed = names.size();
  for (std::size_t k = 0; k < labels.size(); ++k) {
    MethodReport m;
    m.label = labels[k];
    m.decomposition = k < options.methods.size();
    if (m.decomposition) m.options = options.methods[k].options;
    r.methods.push_back(std::move(m));
  }
  for (std::size_t i = 0; i < names.size(); ++i) {
    ShapeOutcome& o = outcomes[i];
    for (auto& [kind, entry] : o.lists) r.issues.lists[kind].push_back(entry);
    for (auto& [kind, why] : o.by_shape) r.issues.by_shape[kind][names[i]] = why;
    if (!o.scored) continue;
    for (std::size_t k = 0; k < labels.size(); ++k) {
      if (!o.skipped[k].first.empty()) {
        r.methods[k].skipped[o.skipped[k].first].push_back(o.skipped[k].second);
        continue;
      }
      r.methods[k].shapes.push_back(std::move(o.entries[k]));
    }
    r.shapes.push_back(std::move(o.truth));
  }
  for (MethodReport& m : r.methods) {
    std::vector<const MethodShape*> all;
    std::map<std::string, std::vector<const MethodShape*>> by_class;
    for (const MethodShape& s : m.shapes) {
      all.push_back(&s);
      by_class[s.cls].push_back(&s);
    }
    m.summary = summarise(all);
    for (const auto& [cls, rows] : by_class) m.per_class[cls] = summarise(rows);
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

}  // namespace alphadecomp
