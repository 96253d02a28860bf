// The evaluation's gallery page: the summary, then every scored shape sorted
// by RI, worst first, with the majority vote and each decomposition drawn
// side by side. A decomposition's parts take the colour of the majority
// region they overlap most (matched one to one), so that the eye sees at once
// which parts people and the method agree on.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>

#include "alphadecomp/draw.hpp"
#include "eval/eval.hpp"
#include "io/io_detail.hpp"
#include "render/html.hpp"
#include "render/svg.hpp"

namespace alphadecomp {
namespace {

constexpr double kThumb = 150;  // px

constexpr const char* kStyle = R"css(
table.figures { border-collapse: collapse; background: #fff; margin: .6rem 0; font-size: .9rem; }
table.figures th, table.figures td { border: 1px solid #dde1e7; padding: .25rem .6rem; text-align: right; }
table.figures th:first-child, table.figures td:first-child { text-align: left; }
table.figures thead th { background: #eef1f5; }
details { margin: .6rem 0; }
.issues { color: #6b4a00; font-size: .85rem; }
.gallery { display: flex; flex-direction: column; gap: .6rem; margin-top: .8rem; }
.shape { display: flex; flex-wrap: wrap; align-items: flex-start; gap: .6rem; background: #fff;
         border: 1px solid #dde1e7; border-radius: 6px; padding: .5rem .6rem; }
.shape .head { width: 11rem; font-size: .85rem; color: #4a5360; }
.shape h3 { margin: 0 0 .2rem; font-size: .95rem; color: #1d232b; word-break: break-all; }
.shape figure { margin: 0; width: 150px; }
.shape figcaption { margin: 0; font-size: .78rem; color: #4a5360; font-variant-numeric: tabular-nums; }
.shape figcaption b { color: #1d232b; }
.shape .failed { width: 150px; height: 100px; display: flex; align-items: center; justify-content: center;
                 color: #a33; font-size: .8rem; background: #fbeeee; }
)css";

// A figure no shape gave (a mean over none, NaN) shows as a dash, not as
// "nan", so that an empty cell reads as empty.
std::string fixed(double v, int digits) {
  if (!std::isfinite(v)) return "–";
  char b[48];
  std::snprintf(b, sizeof b, "%.*f", digits, v);
  return b;
}

// The boundary rings of a set of triangles (oriented CCW): the directed edges
// that no other triangle of the set runs the other way, chained. Vertices are
// matched by coordinates.
Polygon region_outline(const GroundTruth& g, const std::vector<int>& tris, const std::vector<int>& canon) {
  std::map<std::pair<int, int>, int> edges;
  for (int t : tris) {
    const Triangle& tr = g.triangles[static_cast<std::size_t>(t)];
    int v[3] = {canon[static_cast<std::size_t>(tr.p[0])], canon[static_cast<std::size_t>(tr.p[1])],
                canon[static_cast<std::size_t>(tr.p[2])]};
    if (orient(g.points[static_cast<std::size_t>(v[0])], g.points[static_cast<std::size_t>(v[1])],
               g.points[static_cast<std::size_t>(v[2])]) < 0)
      std::swap(v[1], v[2]);
    for (int k = 0; k < 3; ++k) {
      const int a = v[k], b = v[(k + 1) % 3];
      if (a == b) continue;
      if (auto it = edges.find({b, a}); it != edges.end()) {
        if (--it->second == 0) edges.erase(it);
      } else {
        ++edges[{a, b}];
      }
    }
  }
  std::multimap<int, int> next;
  for (const auto& [e, n] : edges)
    for (int i = 0; i < n; ++i) next.insert({e.first, e.second});
  Polygon p;
  while (!next.empty()) {
    Ring ring;
    auto it = next.begin();
    const int start = it->first;
    int at = start;
    while (it != next.end()) {
      ring.push_back(g.points[static_cast<std::size_t>(at)]);
      at = it->second;
      next.erase(it);
      if (at == start) break;
      it = next.find(at);
    }
    if (ring.size() < 3) continue;
    if (p.outer.empty())
      p.outer = std::move(ring);
    else
      p.holes.push_back(std::move(ring));
  }
  return p;
}

SvgBounds bounds_of(const GroundTruth& g) {
  SvgBounds b;
  for (const Point& p : g.points) b.extend(p);
  return b;
}

// A small picture whose paths go in relative steps of 1/10 px: the page holds
// about 2000 of them, and this form is a third the size of absolute
// coordinates in 1/100 px. SvgCanvas gives the frame (fit and y flip).
class Thumbnail {
 public:
  explicit Thumbnail(const SvgBounds& bounds) : frame_(bounds, kThumb, 4) {}

  void part(const Polygon& p, std::size_t colour) {
    std::string d;
    long long x = 0, y = 0;
    bool first = true, line = false;
    for (std::size_t k = 0; k < p.boundary_count(); ++k) {
      const Ring& r = p.boundary(k);
      if (r.size() < 3) continue;
      for (std::size_t i = 0; i < r.size(); ++i) {
        const Point q = frame_.to_pixels(r[i]);
        const auto qx = std::llround(q.x * 10), qy = std::llround(q.y * 10);
        if (i == 0) {
          d += first ? 'M' : 'm';
          number(d, first ? qx : qx - x, true);
          number(d, first ? qy : qy - y, false);
          line = false;
          start_x_ = qx;
          start_y_ = qy;
        } else if (qx != x || qy != y) {
          if (!line) d += 'l';
          number(d, qx - x, !line);
          number(d, qy - y, false);
          line = true;
        }
        x = qx;
        y = qy;
        first = false;
      }
      d += 'z';
      x = start_x_;  // after z the pen is back at the ring's start
      y = start_y_;
    }
    if (d.empty()) return;
    paths_ += "<path fill=\"" + palette_colour(colour) + "\" d=\"" + d + "\"/>\n";
  }

  [[nodiscard]] std::string str(const std::string& title) const {
    const std::string w = fixed(frame_.width_px(), 1), h = fixed(frame_.height_px(), 1);
    return "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + w + "\" height=\"" + h + "\" viewBox=\"0 0 " + w +
           " " + h + "\"><title>" + xml_escape(title) +
           "</title>\n<g fill-rule=\"evenodd\" stroke=\"#2b313a\" stroke-width=\"0.7\" stroke-linejoin=\"round\">\n" +
           paths_ + "</g></svg>";
  }

 private:
  // n tenths of a pixel: "3.1", "-.4", "12"; a space before it unless a
  // command letter or its own minus sign separates it from the last number.
  static void number(std::string& d, long long n, bool after_command) {
    if (!after_command && n >= 0) d += ' ';
    if (n < 0) {
      d += '-';
      n = -n;
    }
    if (n >= 10 || n == 0) d += std::to_string(n / 10);
    if (n % 10 != 0) {
      d += '.';
      d += static_cast<char>('0' + n % 10);
    }
  }

  SvgCanvas frame_;
  std::string paths_;
  long long start_x_ = 0, start_y_ = 0;
};

// The majority's regions drawn as outlines of their triangles. Points are
// first merged by coordinates (canon): a triangulation may list one place
// under two indices, and the edge two triangles share must cancel, or the
// outline would run through the region.
std::string majority_svg(const GroundTruth& g, const std::string& title) {
  Thumbnail t(bounds_of(g));
  std::vector<int> canon(g.points.size());
  std::map<std::pair<double, double>, int> seen;
  for (std::size_t i = 0; i < g.points.size(); ++i)
    canon[i] = seen.emplace(std::make_pair(g.points[i].x, g.points[i].y), static_cast<int>(i)).first->second;
  std::vector<std::vector<int>> by_region(static_cast<std::size_t>(region_count(g.majority)));
  for (std::size_t t = 0; t < g.majority.size(); ++t) by_region[static_cast<std::size_t>(g.majority[t])].push_back(static_cast<int>(t));
  for (std::size_t r = 0; r < by_region.size(); ++r) t.part(region_outline(g, by_region[r], canon), r);
  return t.str(title);
}

// Colour of each component: the majority region it shares most area with,
// matched one to one, largest overlaps first; the others get the colours
// after the majority's.
std::vector<std::size_t> matched_colours(const GroundTruth& g, const MethodShape& s) {
  const std::size_t n = s.components.size();
  std::vector<std::size_t> colour(n, 0);
  std::vector<char> done(n, 0);
  std::size_t next = 0;
  if (!g.majority.empty() && s.assignment.parts.size() == g.majority.size()) {
    std::map<std::pair<int, int>, double> overlap;
    for (std::size_t t = 0; t < g.majority.size(); ++t) overlap[{s.assignment.parts[t], g.majority[t]}] += g.weight[t];
    std::vector<std::pair<double, std::pair<int, int>>> order;
    for (const auto& [k, w] : overlap) order.push_back({w, k});
    std::stable_sort(order.begin(), order.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
    std::set<int> used;
    for (const auto& [w, k] : order) {
      const auto comp = static_cast<std::size_t>(k.first);
      if (comp >= n || done[comp] || used.count(k.second)) continue;
      done[comp] = 1;
      used.insert(k.second);
      colour[comp] = static_cast<std::size_t>(k.second);
    }
    next = static_cast<std::size_t>(region_count(g.majority));
  }
  for (std::size_t i = 0; i < n; ++i)
    if (!done[i]) colour[i] = next++;
  return colour;
}

std::string decomposition_svg(const GroundTruth& g, const MethodShape& s, const std::string& title) {
  Thumbnail t(bounds_of(g));
  const std::vector<std::size_t> colour = matched_colours(g, s);
  for (std::size_t i = 0; i < s.components.size(); ++i) t.part(s.components[i], colour[i]);
  return t.str(title);
}

std::string figure(const std::string& svg, const std::string& caption_html) {
  return "<figure>" + svg + "<figcaption>" + caption_html + "</figcaption></figure>\n";
}

std::string figures_caption(const std::string& label, const MethodShape& s) {
  std::string c = "<b>" + html_escape(label) + "</b><br>RI " + fixed(s.figures.ri, 3) + " · GCE " +
                  fixed(s.figures.gce, 3) + "<br>" + fixed(s.figures.parts, 0) + " parts, " +
                  fixed(s.figures.parts_big, 0) + " ≥ 1%";
  if (s.decomposition && s.assignment.misses > 0) c += "<br>" + std::to_string(s.assignment.misses) + " misses";
  return c;
}

std::string summary_table(const EvalReport& r) {
  std::string h = "<table class=\"figures\" id=\"summary\"><thead><tr><th>method</th><th>shapes</th><th>RI ↑</th>"
                  "<th>GCE ↓</th><th>LCE ↓</th><th>parts</th><th>parts ≥ 1%</th><th>people's parts ≥ 1%</th>"
                  "<th>misses</th></tr></thead><tbody>\n";
  for (const MethodReport& m : r.methods) {
    const ScoreSummary& s = m.summary;
    const auto misses = s.totals.find("misses_total");
    h += "<tr><td>" + html_escape(m.label) + "</td><td>" + std::to_string(s.n_shapes) + "</td><td>" + fixed(s["ri"], 4) +
         "</td><td>" + fixed(s["gce"], 4) + "</td><td>" + fixed(s["lce"], 4) + "</td><td>" + fixed(s["parts"], 2) +
         "</td><td>" + fixed(s["parts_big"], 2) + "</td><td>" + fixed(s["human_parts_big"], 2) + "</td><td>" +
         (misses == s.totals.end() ? std::string("–") : std::to_string(misses->second)) + "</td></tr>\n";
  }
  return h + "</tbody></table>\n";
}

// Worst class first by the sorting method's RI, so that where the method
// falls short of people is read at the top; collapsed, as it runs long.
std::string class_table(const EvalReport& r, const MethodReport& sort) {
  std::vector<std::pair<double, std::string>> order;
  for (const auto& [cls, s] : sort.per_class) order.push_back({s["ri"], cls});
  std::sort(order.begin(), order.end());
  std::string h = "<details><summary>Per class, sorted by " + html_escape(sort.label) +
                  "'s RI</summary>\n<table class=\"figures\" id=\"classes\"><thead><tr><th>class</th><th>shapes</th>";
  for (const MethodReport& m : r.methods) h += "<th>" + html_escape(m.label) + " RI</th>";
  h += "</tr></thead><tbody>\n";
  for (const auto& [ri, cls] : order) {
    h += "<tr><td>" + html_escape(cls) + "</td><td>" + std::to_string(sort.per_class.at(cls).n_shapes) + "</td>";
    for (const MethodReport& m : r.methods) {
      const auto it = m.per_class.find(cls);
      h += "<td>" + (it == m.per_class.end() ? std::string("–") : fixed(it->second["ri"], 3)) + "</td>";
    }
    h += "</tr>\n";
  }
  return h + "</tbody></table></details>\n";
}

// The count of each data issue and a few of the shapes it concerns: enough
// to see what went wrong without a page of names (the JSON lists them all).
std::string issues_html(const EvalReport& r) {
  std::string h;
  for (const auto& [kind, v] : r.issues.lists) {
    h += "<li>" + html_escape(kind) + ": " + std::to_string(v.size()) + " (";
    for (std::size_t i = 0; i < v.size() && i < 6; ++i) h += (i ? ", " : "") + html_escape(v[i].substr(0, v[i].find(':')));
    h += v.size() > 6 ? ", …)</li>\n" : ")</li>\n";
  }
  for (const auto& [kind, m] : r.issues.by_shape) {
    h += "<li>" + html_escape(kind) + ": " + std::to_string(m.size()) + " (";
    std::size_t i = 0;
    for (const auto& [name, why] : m) {
      if (i == 6) break;
      h += (i++ ? ", " : "") + html_escape(name);
    }
    h += m.size() > 6 ? ", …)</li>\n" : ")</li>\n";
  }
  for (const MethodReport& m : r.methods)
    for (const auto& [kind, v] : m.skipped)
      h += "<li>" + html_escape(m.label) + " skipped " + html_escape(kind) + ": " + std::to_string(v.size()) + "</li>\n";
  return h.empty() ? "" : "<details class=\"issues\"><summary>Data issues and skipped shapes</summary><ul>\n" + h +
                              "</ul></details>\n";
}

}  // namespace

std::string eval_html(const EvalReport& r, const std::string& sort_by) {
  const MethodReport* sort = sort_by.empty() ? nullptr : r.method(sort_by);
  if (!sort_by.empty() && sort == nullptr) throw InputError("eval: no method labelled " + io_detail::quote_token(sort_by) + " to sort by");
  // By default the last alpha-decomposition preset sorts: the preset a run
  // lists last is the one it is about (natural after paper).
  for (auto it = r.methods.rbegin(); sort == nullptr && it != r.methods.rend(); ++it)
    if (it->decomposition && it->options.method == Method::Alpha) sort = &*it;
  for (auto it = r.methods.rbegin(); sort == nullptr && it != r.methods.rend(); ++it)
    if (it->decomposition) sort = &*it;
  if (sort == nullptr && !r.methods.empty()) sort = &r.methods.front();

  // Per method, its entry for each shape.
  std::vector<std::map<std::string, const MethodShape*>> entry(r.methods.size());
  for (std::size_t k = 0; k < r.methods.size(); ++k)
    for (const MethodShape& s : r.methods[k].shapes) entry[k][s.name] = &s;
  const std::size_t sort_k = sort == nullptr ? 0 : static_cast<std::size_t>(sort - r.methods.data());
  auto sort_ri = [&](const GroundTruth& g) {
    if (sort == nullptr) return 0.0;
    const auto it = entry[sort_k].find(g.name);
    return it == entry[sort_k].end() ? -1.0 : it->second->figures.ri;  // no score: first
  };
  std::vector<const GroundTruth*> order;
  for (const GroundTruth& g : r.shapes) order.push_back(&g);
  std::stable_sort(order.begin(), order.end(),
                   [&](const GroundTruth* a, const GroundTruth* b) { return sort_ri(*a) < sort_ri(*b); });
  const MethodReport* human = r.method("human");
  const MethodReport* majority = r.method("majority");

  std::string h = html_page_head("alphadecomp eval: " + r.split, kStyle);
  h += "<p>Parts against people's: " + std::to_string(r.shapes.size()) +
       " shapes scored against the human decompositions of the 2D Shape Structure Dataset, with gt_eval's "
       "definitions. RI is the area-weighted Rand index (1 = the same parts as a person drew), averaged over the "
       "shape's annotators, then over shapes. <i>human</i> is one person against the others, <i>majority</i> the "
       "dataset's per-triangle majority vote.</p>\n";
  h += summary_table(r);
  if (sort != nullptr) h += class_table(r, *sort);
  h += issues_html(r);
  h += "<h2>Every shape, sorted by " + html_escape(sort == nullptr ? std::string("name") : sort->label) +
       "'s RI, worst first</h2>\n<p>Parts of a decomposition are coloured like the majority region they overlap most, "
       "one to one; a part no majority region claims gets a colour of its own.</p>\n<div class=\"gallery\">\n";
  for (std::size_t rank = 0; rank < order.size(); ++rank) {
    const GroundTruth& g = *order[rank];
    const double key = sort_ri(g);
    h += "<section class=\"shape\" id=\"shape-" + std::to_string(rank + 1) + "\" data-ri=\"" + fixed(key, 6) + "\">\n";
    h += "<div class=\"head\"><h3>" + html_escape(g.name) + "</h3><span class=\"rank\">#" + std::to_string(rank + 1) +
         " · " + html_escape(g.cls) + "</span>";
    if (human != nullptr)
      if (const auto it = entry[static_cast<std::size_t>(human - r.methods.data())].find(g.name);
          it != entry[static_cast<std::size_t>(human - r.methods.data())].end())
        h += "<br>people agree: RI " + fixed(it->second->figures.ri, 3) + "<br>people's parts ≥ 1%: " +
             fixed(it->second->figures.human_parts_big, 1);
    h += "</div>\n";
    if (!g.majority.empty()) {
      std::string cap = "<b>majority vote</b>";
      if (majority != nullptr)
        if (const auto it = entry[static_cast<std::size_t>(majority - r.methods.data())].find(g.name);
            it != entry[static_cast<std::size_t>(majority - r.methods.data())].end())
          cap = figures_caption("majority vote", *it->second);
      h += figure(majority_svg(g, g.name + ": majority vote"), cap);
    } else {
      h += "<figure><div class=\"failed\">no majority vote</div><figcaption><b>majority vote</b></figcaption></figure>\n";
    }
    for (std::size_t k = 0; k < r.methods.size(); ++k) {
      const MethodReport& m = r.methods[k];
      if (!m.decomposition) continue;
      const auto it = entry[k].find(g.name);
      if (it == entry[k].end()) {
        h += "<figure><div class=\"failed\">failed</div><figcaption><b>" + html_escape(m.label) +
             "</b></figcaption></figure>\n";
        continue;
      }
      h += figure(decomposition_svg(g, *it->second, g.name + ": " + m.label), figures_caption(m.label, *it->second));
    }
    h += "</section>\n";
  }
  h += "</div>\n</body>\n</html>\n";
  return h;
}

}  // namespace alphadecomp
