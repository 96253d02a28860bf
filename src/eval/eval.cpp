#include "alphadecomp/eval.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "alphadecomp/html.hpp"
#include "alphadecomp/svg.hpp"

namespace alphadecomp {
namespace {

using json = nlohmann::json;
namespace fs = std::filesystem;

int count_parts(const std::vector<int>& s) {
  std::vector<int> v = s;
  std::sort(v.begin(), v.end());
  return static_cast<int>(std::unique(v.begin(), v.end()) - v.begin());
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) throw InputError("cannot read", p.string());
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

json parse_text(const std::string& text, const fs::path& p) {
  try {
    return json::parse(text);
  } catch (const json::exception& e) {
    throw InputError(std::string("invalid JSON: ") + e.what(), p.string());
  }
}

json parse_file(const fs::path& p) { return parse_text(slurp(p), p); }

std::vector<int> int_row(const json& row, std::size_t n, const std::string& file) {
  if (!row.is_array() || row.size() != n)
    throw InputError("label row does not hold one label per triangle", file);
  std::vector<int> out;
  for (const json& v : row) {
    if (!v.is_number_integer()) throw InputError("label is not an integer", file);
    out.push_back(v.get<int>());
  }
  return out;
}

std::string class_of(const std::string& name) {
  const auto dash = name.rfind('-');
  if (dash == std::string::npos || dash + 1 == name.size()) return name;
  if (!std::all_of(name.begin() + static_cast<long>(dash) + 1, name.end(), [](char c) { return std::isdigit(static_cast<unsigned char>(c)); }))
    return name;
  return name.substr(0, dash);
}

const char* method_name(Method m) { return m == Method::Acd ? "acd" : "alpha"; }

SegmentScores mean(const std::vector<SegmentScores>& v) {
  SegmentScores m;
  for (const auto& s : v) {
    m.rand_index += s.rand_index;
    m.gce += s.gce;
    m.lce += s.lce;
    m.part_diff += s.part_diff;
  }
  const double n = v.empty() ? 1.0 : static_cast<double>(v.size());
  m.rand_index /= n;
  m.gce /= n;
  m.lce /= n;
  m.part_diff /= n;
  return m;
}

double tri_area(const std::vector<Point>& pts, const Triangle& t) {
  return std::abs(orient(pts[static_cast<std::size_t>(t.p[0])], pts[static_cast<std::size_t>(t.p[1])],
                         pts[static_cast<std::size_t>(t.p[2])])) /
         2;
}

Point centroid(const std::vector<Point>& pts, const Triangle& t) {
  Point c;
  for (int k : t.p) {
    c.x += pts[static_cast<std::size_t>(k)].x / 3;
    c.y += pts[static_cast<std::size_t>(k)].y / 3;
  }
  return c;
}

struct Loaded {
  EvalShape shape;
  std::vector<double> area;
  std::vector<std::vector<int>> humans;  // regions
  Shape normalised;
};

Loaded load_shape_files(const fs::path& dir, const std::string& name, std::vector<std::string>& problems) {
  Loaded l;
  l.shape.name = name;
  l.shape.cls = class_of(name);
  const fs::path sp = dir / "Shapes" / (name + ".json");
  const std::string text = slurp(sp);
  std::istringstream in(text);
  const PolygonSet polys = read_shape_json(in, sp.string());
  l.normalised = normalize(polys.at(0));
  const json doc = parse_text(text, sp);
  for (const json& p : doc.at("points")) l.shape.points.push_back({p.at("x").get<double>(), p.at("y").get<double>()});
  const auto np = static_cast<int>(l.shape.points.size());
  if (!doc.contains("triangles") || !doc["triangles"].is_array()) throw InputError("missing \"triangles\"", sp.string());
  for (const json& t : doc["triangles"]) {
    Triangle tr{{t.at("p1").get<int>(), t.at("p2").get<int>(), t.at("p3").get<int>()}};
    for (int k : tr.p)
      if (k < 0 || k >= np) throw InputError("triangle index out of range", sp.string());
    l.shape.triangles.push_back(tr);
  }
  for (const auto& t : l.shape.triangles) l.area.push_back(tri_area(l.shape.points, t));
  const std::size_t n = l.shape.triangles.size();
  const fs::path ap = dir / "Annotations" / (name + ".json");
  const json ann = parse_file(ap);
  if (!ann.contains("annotations") || !ann["annotations"].is_array()) throw InputError("missing \"annotations\"", ap.string());
  for (const json& row : ann["annotations"]) l.humans.push_back(label_regions(int_row(row, n, ap.string()), l.shape.triangles));
  if (l.humans.empty()) throw InputError("no annotation rows", ap.string());
  const fs::path mp = dir / "Majority" / (name + ".json");
  try {
    const json maj = parse_file(mp);
    l.shape.majority = label_regions(int_row(maj.at("majority"), n, mp.string()), l.shape.triangles);
  } catch (const std::exception& e) {
    problems.push_back(mp.string() + ": " + e.what() + " (no majority row for this shape)");
  }
  return l;
}

SegmentScores against_humans(const std::vector<int>& seg, const Loaded& l) {
  std::vector<SegmentScores> v;
  for (const auto& h : l.humans) v.push_back(compare_segmentations(seg, h, l.area));
  return mean(v);
}

SegmentScores human_vs_human(const Loaded& l) {
  std::vector<SegmentScores> v;
  for (std::size_t i = 0; i < l.humans.size(); ++i)
    for (std::size_t j = i + 1; j < l.humans.size(); ++j) v.push_back(compare_segmentations(l.humans[i], l.humans[j], l.area));
  return mean(v);
}

// Rows: methods..., one-part, majority, human.
void score_shape(Loaded& l, const EvalOptions& o, std::vector<std::string>& problems) {
  const std::size_t nm = o.methods.size();
  l.shape.scores.assign(nm + 3, {});
  l.shape.ok.assign(nm + 3, 0);
  l.shape.parts.assign(nm, {});
  for (std::size_t m = 0; m < nm; ++m) {
    try {
      Options opt = o.options;
      opt.method = o.methods[m];
      const Result r = decompose(l.normalised, opt);
      l.shape.parts[m] = r.decomposition.components;
      std::vector<int> seg = assign_triangles(l.shape.points, l.shape.triangles, l.shape.parts[m]);
      l.shape.scores[m].push_back(against_humans(seg, l));
      l.shape.ok[m] = 1;
    } catch (const std::exception& e) {
      problems.push_back(l.shape.name + ": " + method_name(o.methods[m]) + " failed: " + e.what());
    }
  }
  l.shape.scores[nm].push_back(against_humans(std::vector<int>(l.shape.triangles.size(), 0), l));
  l.shape.ok[nm] = 1;
  if (!l.shape.majority.empty()) {
    l.shape.scores[nm + 1].push_back(against_humans(l.shape.majority, l));
    l.shape.ok[nm + 1] = 1;
  }
  if (l.humans.size() > 1) {
    l.shape.scores[nm + 2].push_back(human_vs_human(l));
    l.shape.ok[nm + 2] = 1;
  }
}

std::vector<std::string> row_names(const EvalOptions& o) {
  std::vector<std::string> n;
  for (Method m : o.methods) n.emplace_back(method_name(m));
  n.insert(n.end(), {"one-part", "majority", "human"});
  return n;
}

std::string fmt(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.4f", v);
  return b;
}

}  // namespace

SegmentScores compare_segmentations(const std::vector<int>& a, const std::vector<int>& b,
                                    const std::vector<double>& area) {
  if (a.size() != b.size() || a.size() != area.size()) throw InputError("segmentations of different sizes");
  std::map<int, double> sa, sb;
  std::map<std::pair<int, int>, double> sab;
  double total = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    sa[a[i]] += area[i];
    sb[b[i]] += area[i];
    sab[{a[i], b[i]}] += area[i];
    total += area[i];
  }
  if (!(total > 0)) throw InputError("segmentations of zero area");
  double qa = 0, qb = 0, qab = 0, ea = 0, eb = 0, lce = 0;
  for (const auto& [k, v] : sa) qa += v * v;
  for (const auto& [k, v] : sb) qb += v * v;
  for (const auto& [k, n] : sab) {
    qab += n * n;
    // Local refinement error of every point in the cell (a, b), both ways.
    const double e1 = (sa[k.first] - n) / sa[k.first];
    const double e2 = (sb[k.second] - n) / sb[k.second];
    ea += n * e1;
    eb += n * e2;
    lce += n * std::min(e1, e2);
  }
  SegmentScores s;
  s.rand_index = 1 - (qa + qb - 2 * qab) / (total * total);
  s.gce = std::min(ea, eb) / total;
  s.lce = lce / total;
  s.part_diff = std::abs(static_cast<double>(count_parts(a) - count_parts(b)));
  return s;
}

std::vector<int> label_regions(const std::vector<int>& labels, const std::vector<Triangle>& triangles) {
  if (labels.size() != triangles.size()) throw InputError("one label per triangle expected");
  std::map<std::pair<int, int>, std::vector<int>> by_edge;
  for (std::size_t t = 0; t < triangles.size(); ++t)
    for (int e = 0; e < 3; ++e) {
      int u = triangles[t].p[e], v = triangles[t].p[(e + 1) % 3];
      by_edge[{std::min(u, v), std::max(u, v)}].push_back(static_cast<int>(t));
    }
  std::vector<int> region(labels.size(), -1);
  int next = 0;
  for (std::size_t s = 0; s < labels.size(); ++s) {
    if (region[s] >= 0) continue;
    std::vector<int> stack{static_cast<int>(s)};
    region[s] = next;
    while (!stack.empty()) {
      const auto t = static_cast<std::size_t>(stack.back());
      stack.pop_back();
      for (int e = 0; e < 3; ++e) {
        int u = triangles[t].p[e], v = triangles[t].p[(e + 1) % 3];
        for (int o : by_edge[{std::min(u, v), std::max(u, v)}]) {
          const auto oo = static_cast<std::size_t>(o);
          if (region[oo] < 0 && labels[oo] == labels[t]) {
            region[oo] = next;
            stack.push_back(o);
          }
        }
      }
    }
    ++next;
  }
  return region;
}

std::vector<int> assign_triangles(const std::vector<Point>& points, const std::vector<Triangle>& triangles,
                                  const std::vector<Polygon>& components) {
  std::vector<int> out;
  for (const auto& t : triangles) {
    const Point c = centroid(points, t);
    int found = -1;
    for (std::size_t k = 0; k < components.size() && found < 0; ++k)
      if (locate(components[k], c) > 0) found = static_cast<int>(k);
    // On a cut: the nearest component still owns it.
    for (std::size_t k = 0; k < components.size() && found < 0; ++k)
      if (locate(components[k], c) == 0) found = static_cast<int>(k);
    out.push_back(found);
  }
  return out;
}

EvalReport evaluate_dataset(const std::string& dir, const EvalOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  const fs::path root(dir);
  for (const char* sub : {"Shapes", "Annotations"})
    if (!fs::is_directory(root / sub)) throw InputError(std::string("no ") + sub + " folder in the dataset", dir);
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(root / "Shapes"))
    if (e.path().extension() == ".json") names.push_back(e.path().stem().string());
  std::sort(names.begin(), names.end());

  std::vector<Loaded> loaded(names.size());
  std::vector<std::vector<std::string>> problems(names.size());
  std::vector<char> good(names.size(), 0);
  std::atomic<std::size_t> next{0};
  auto worker = [&] {
    for (std::size_t i = next++; i < names.size(); i = next++) {
      try {
        loaded[i] = load_shape_files(root, names[i], problems[i]);
        score_shape(loaded[i], options, problems[i]);
        good[i] = 1;
      } catch (const std::exception& e) {
        problems[i].push_back(names[i] + ": skipped: " + e.what());
      }
    }
  };
  std::vector<std::thread> pool;
  for (int j = 1; j < std::max(1, options.jobs); ++j) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();

  EvalReport r;
  const std::vector<std::string> rn = row_names(options);
  for (std::size_t i = 0; i < names.size(); ++i) {
    r.problems.insert(r.problems.end(), problems[i].begin(), problems[i].end());
    if (good[i]) r.shapes.push_back(std::move(loaded[i].shape));
  }
  std::map<std::string, std::vector<std::size_t>> by_class;
  for (std::size_t i = 0; i < r.shapes.size(); ++i) by_class[r.shapes[i].cls].push_back(i);
  for (const auto& [cls, idx] : by_class) {
    r.classes.push_back(cls);
    std::vector<EvalRow> rows;
    for (std::size_t k = 0; k < rn.size(); ++k) {
      std::vector<SegmentScores> v;
      for (std::size_t i : idx)
        if (r.shapes[i].ok[k]) v.push_back(r.shapes[i].scores[k].front());
      rows.push_back({rn[k], mean(v), static_cast<int>(v.size())});
    }
    r.per_class.push_back(rows);
  }
  for (std::size_t k = 0; k < rn.size(); ++k) {
    std::vector<SegmentScores> v;
    int shapes = 0;
    for (const auto& rows : r.per_class)
      if (rows[k].shapes > 0) {
        v.push_back(rows[k].scores);
        shapes += rows[k].shapes;
      }
    r.rows.push_back({rn[k], mean(v), shapes});
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

namespace {
json scores_json(const SegmentScores& s) {
  return {{"rand_index", s.rand_index}, {"gce", s.gce}, {"lce", s.lce}, {"part_diff", s.part_diff}};
}
}  // namespace

std::string eval_json(const EvalReport& r, bool timing) {
  json out;
  out["rows"] = json::array();
  for (const auto& row : r.rows) out["rows"].push_back({{"name", row.name}, {"shapes", row.shapes}, {"scores", scores_json(row.scores)}});
  out["classes"] = json::object();
  for (std::size_t c = 0; c < r.classes.size(); ++c) {
    json rows = json::object();
    for (const auto& row : r.per_class[c]) rows[row.name] = {{"shapes", row.shapes}, {"scores", scores_json(row.scores)}};
    out["classes"][r.classes[c]] = rows;
  }
  out["shapes"] = json::array();
  for (const auto& s : r.shapes) {
    json js{{"name", s.name}, {"class", s.cls}, {"triangles", s.triangles.size()}};
    json sc = json::object();
    for (std::size_t k = 0; k < r.rows.size(); ++k)
      if (s.ok[k]) sc[r.rows[k].name] = scores_json(s.scores[k].front());
    js["scores"] = sc;
    out["shapes"].push_back(js);
  }
  out["problems"] = r.problems;
  if (timing) out["seconds"] = r.seconds;
  return out.dump(2) + "\n";
}

std::string eval_html(const EvalReport& r, const std::string& shape) {
  std::ostringstream h;
  h << "<!DOCTYPE html><html><head><meta charset=\"utf-8\"><title>alphadecomp eval</title>"
       "<style>body{font-family:sans-serif}td,th{padding:2px 8px;text-align:right}</style></head><body>"
       "<h1>Evaluation against human decompositions</h1><table><tr><th>class</th><th>row</th><th>shapes</th>"
       "<th>Rand index</th><th>GCE</th><th>LCE</th><th>|parts diff|</th></tr>";
  auto line = [&](const std::string& cls, const EvalRow& row) {
    h << "<tr><td>" << html_escape(cls) << "</td><td>" << html_escape(row.name) << "</td><td>" << row.shapes << "</td><td>"
      << fmt(row.scores.rand_index) << "</td><td>" << fmt(row.scores.gce) << "</td><td>" << fmt(row.scores.lce)
      << "</td><td>" << fmt(row.scores.part_diff) << "</td></tr>";
  };
  for (const auto& row : r.rows) line("all classes", row);
  for (std::size_t c = 0; c < r.classes.size(); ++c)
    for (const auto& row : r.per_class[c]) line(r.classes[c], row);
  h << "</table>";
  const EvalShape* s = nullptr;
  for (const auto& x : r.shapes)
    if (x.name == shape || (shape.empty() && s == nullptr)) s = &x;
  if (s != nullptr) {
    h << "<h2>" << html_escape(s->name) << "</h2><div style=\"display:flex;gap:16px\">";
    Polygon outline{Ring(s->points.begin(), s->points.end()), {}};
    for (std::size_t m = 0; m < s->parts.size(); ++m) {
      SvgCanvas c(outline, 360);
      c.components(s->parts[m]);
      h << "<figure>" << c.str() << "<figcaption>" << html_escape(r.rows[m].name) << "</figcaption></figure>";
    }
    if (!s->majority.empty()) {
      SvgCanvas c(outline, 360);
      for (std::size_t t = 0; t < s->triangles.size(); ++t) {
        Polygon tri;
        for (int k : s->triangles[t].p) tri.outer.push_back(s->points[static_cast<std::size_t>(k)]);
        SvgStyle st;
        st.fill = palette_colour(static_cast<std::size_t>(s->majority[t]));
        st.stroke = st.fill;
        st.stroke_width = 0.5;
        c.polygon(tri, st);
      }
      h << "<figure>" << c.str() << "<figcaption>majority vote</figcaption></figure>";
    }
    h << "</div>";
  }
  h << "</body></html>\n";
  return h.str();
}

}  // namespace alphadecomp
