#include "render/html.hpp"

#include <cstddef>

#include "render/svg.hpp"

namespace alphadecomp {

namespace {

constexpr const char* kStyle = R"css(
:root { color-scheme: light; }
body { margin: 0; padding: 1.25rem 1.5rem 3rem; font-family: system-ui, -apple-system, "Segoe UI", sans-serif;
       background: #f6f7f9; color: #1d232b; line-height: 1.4; }
h1 { margin: 0 0 .5rem; font-size: 1.6rem; }
h2 { margin: 2rem 0 .4rem; font-size: 1.2rem; border-bottom: 1px solid #d5d9e0; padding-bottom: .2rem; }
h2 .count { color: #6b7480; font-weight: normal; font-size: .9rem; }
h3 { margin: 0 0 .35rem; font-size: .95rem; word-break: break-word; }
a { color: #1f4e8c; }
p { margin: .3rem 0; max-width: 60rem; }
.summary { color: #39424e; }
nav ul { list-style: none; padding: 0; margin: .5rem 0; display: flex; flex-wrap: wrap; gap: .3rem 1rem; }
.grid { display: grid; grid-template-columns: repeat(auto-fill, minmax(260px, 1fr)); gap: 1rem; margin-top: .8rem; }
.tile { margin: 0; background: #fff; border: 1px solid #dde1e7; border-radius: 6px; padding: .6rem;
        display: flex; flex-direction: column; }
.pic { display: flex; justify-content: center; align-items: center; min-height: 120px; }
.pic svg { width: 100%; height: auto; max-height: 420px; }
figcaption { margin-top: .4rem; font-size: .82rem; color: #4a5360; white-space: normal; }
table.compare { border-collapse: collapse; margin-top: .8rem; background: #fff; }
table.compare th, table.compare td { border: 1px solid #dde1e7; padding: .5rem; vertical-align: top; }
table.compare thead th { background: #eef1f5; }
table.compare th[scope=row] { text-align: left; font-size: .9rem; word-break: break-word; max-width: 10rem; }
table.compare tr.summary td, table.compare tr.summary th { background: #f3f6fa; font-size: .85rem; }
table.compare td.cell { width: 300px; }
table.compare .pic img, table.compare .pic svg { width: 280px; height: auto; max-height: 320px; }
.caption { margin-top: .3rem; font-size: .82rem; color: #4a5360; }
)css";

std::string paragraphs(const std::string& text, const char* css_class) {
  std::string out;
  std::size_t start = 0;
  while (start <= text.size()) {
    std::size_t end = text.find("\n\n", start);
    if (end == std::string::npos) end = text.size();
    std::string para = text.substr(start, end - start);
    while (!para.empty() && (para.front() == '\n' || para.front() == ' ')) para.erase(para.begin());
    while (!para.empty() && (para.back() == '\n' || para.back() == ' ')) para.pop_back();
    if (!para.empty()) {
      out += "<p";
      if (css_class != nullptr) out += std::string(" class=\"") + css_class + "\"";
      out += ">" + html_escape(para) + "</p>\n";
    }
    start = end + 2;
  }
  return out;
}

std::string with_line_breaks(const std::string& text) {
  std::string escaped = html_escape(text);
  std::string out;
  for (char c : escaped) {
    if (c == '\n')
      out += "<br>";
    else
      out += c;
  }
  return out;
}

template <class Item>
struct Group {
  std::string name;
  std::vector<const Item*> tiles;
};

// Groups in the order of their first item, so the caller controls the layout.
template <class Item>
std::vector<Group<Item>> group_tiles(const std::vector<Item>& items) {
  std::vector<Group<Item>> groups;
  for (const Item& t : items) {
    Group<Item>* g = nullptr;
    for (Group<Item>& existing : groups)
      if (existing.name == t.group) g = &existing;
    if (g == nullptr) {
      groups.push_back(Group<Item>{t.group, {}});
      g = &groups.back();
    }
    g->tiles.push_back(&t);
  }
  return groups;
}

std::string tile_html(const Tile& t) {
  std::string out = "<figure class=\"tile\">\n";
  if (!t.title.empty()) {
    out += "<h3>";
    if (!t.link.empty())
      out += "<a href=\"" + html_escape(t.link) + "\">" + html_escape(t.title) + "</a>";
    else
      out += html_escape(t.title);
    out += "</h3>\n";
  }
  out += "<div class=\"pic\">\n" + t.svg + (t.svg.empty() || t.svg.back() == '\n' ? "" : "\n") + "</div>\n";
  if (!t.caption.empty()) out += "<figcaption>" + with_line_breaks(t.caption) + "</figcaption>\n";
  out += "</figure>\n";
  return out;
}

std::string group_id(std::size_t i) { return "group-" + std::to_string(i + 1); }

template <class Item>
std::string group_nav(const std::vector<Group<Item>>& groups) {
  std::size_t named = 0;
  for (const auto& g : groups) named += g.name.empty() ? 0 : 1;
  if (named <= 1) return "";
  std::string out = "<nav>\n<ul>\n";
  for (std::size_t i = 0; i < groups.size(); ++i) {
    if (groups[i].name.empty()) continue;
    out += "<li><a href=\"#" + group_id(i) + "\">" + html_escape(groups[i].name) + "</a> (" +
           std::to_string(groups[i].tiles.size()) + ")</li>\n";
  }
  return out + "</ul>\n</nav>\n";
}

template <class Item>
std::string group_header(const Group<Item>& g, std::size_t i) {
  std::string out = "<section class=\"group\" id=\"" + group_id(i) + "\">\n";
  if (!g.name.empty())
    out += "<h2>" + html_escape(g.name) + " <span class=\"count\">(" + std::to_string(g.tiles.size()) +
           ")</span></h2>\n";
  return out;
}

std::string titled(const std::string& title, const std::string& link) {
  if (link.empty()) return html_escape(title);
  return "<a href=\"" + html_escape(link) + "\">" + html_escape(title) + "</a>";
}

std::string comparison_cell(const Tile& t) {
  std::string out = "<td class=\"cell\">\n";
  if (!t.svg.empty()) {
    out += "<div class=\"pic\">\n";
    if (!t.link.empty()) out += "<a href=\"" + html_escape(t.link) + "\">";
    out += t.svg;
    if (!t.link.empty()) out += "</a>";
    out += "\n</div>\n";
  }
  if (!t.caption.empty()) out += "<div class=\"caption\">" + with_line_breaks(t.caption) + "</div>\n";
  return out + "</td>\n";
}

}  // namespace

std::string html_escape(const std::string& s) { return xml_escape(s); }

std::string url_path(const std::string& path) {
  static constexpr char kHex[] = "0123456789ABCDEF";
  std::string out;
  out.reserve(path.size());
  for (const char c : path) {
    const auto u = static_cast<unsigned char>(c);
    const bool unreserved = (u >= 'A' && u <= 'Z') || (u >= 'a' && u <= 'z') || (u >= '0' && u <= '9') || u == '-' ||
                            u == '.' || u == '_' || u == '~' || u == '/';
    if (unreserved) {
      out += c;
    } else {
      out += '%';
      out += kHex[u >> 4];
      out += kHex[u & 15];
    }
  }
  return out;
}

std::string script_json(const std::string& json) {
  std::string out;
  out.reserve(json.size());
  for (std::size_t i = 0; i < json.size(); ++i) {
    const char c = json[i];
    if (c == '<') {
      out += "\\u003c";
    } else if (c == '>') {
      out += "\\u003e";
    } else if (c == '&') {
      out += "\\u0026";
    } else if (c == '\xE2' && i + 2 < json.size() && json[i + 1] == '\x80' && (json[i + 2] == '\xA8' || json[i + 2] == '\xA9')) {
      // U+2028 LINE SEPARATOR and U+2029 PARAGRAPH SEPARATOR end a line in JavaScript.
      out += json[i + 2] == '\xA8' ? "\\u2028" : "\\u2029";
      i += 2;
    } else {
      out += c;
    }
  }
  return out;
}

std::string html_page_head(const std::string& title, const std::string& extra_css) {
  std::string out = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
  out += "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n";
  out += "<title>" + html_escape(title) + "</title>\n<style>" + kStyle + extra_css + "</style>\n</head>\n<body>\n";
  out += "<h1>" + html_escape(title) + "</h1>\n";
  return out;
}

namespace {
// A page of groups, each a section under the navigation between them; body
// writes the inside of one group's section.
template <class Item, class Body>
std::string grouped_page(const std::string& title, const std::vector<Item>& items, const std::string& intro,
                         Body&& body) {
  const auto groups = group_tiles(items);
  std::string out = html_page_head(title);
  out += paragraphs(intro, nullptr);
  out += group_nav(groups);
  for (std::size_t i = 0; i < groups.size(); ++i) {
    out += group_header(groups[i], i);
    body(groups[i], out);
    out += "</section>\n";
  }
  out += "</body>\n</html>\n";
  return out;
}
}  // namespace

std::string gallery_page(const std::string& title, const std::vector<Tile>& tiles, const std::string& intro,
                         const std::map<std::string, std::string>& group_summary) {
  return grouped_page(title, tiles, intro, [&](const Group<Tile>& g, std::string& out) {
    if (auto it = group_summary.find(g.name); it != group_summary.end()) out += paragraphs(it->second, "summary");
    out += "<div class=\"grid\">\n";
    for (const Tile* t : g.tiles) out += tile_html(*t);
    out += "</div>\n";
  });
}

std::string comparison_page(const std::string& title, const std::vector<std::string>& columns,
                            const std::vector<ComparisonRow>& rows, const std::string& intro,
                            const std::map<std::string, std::vector<std::string>>& group_summary) {
  return grouped_page(title, rows, intro, [&](const Group<ComparisonRow>& g, std::string& out) {
    out += "<table class=\"compare\">\n<thead>\n<tr><th>shape</th>";
    for (const std::string& c : columns) out += "<th scope=\"col\">" + html_escape(c) + "</th>";
    out += "</tr>\n</thead>\n<tbody>\n";
    if (auto it = group_summary.find(g.name); it != group_summary.end()) {
      out += "<tr class=\"summary\"><th scope=\"row\">summary</th>";
      for (std::size_t c = 0; c < columns.size(); ++c)
        out += "<td>" + (c < it->second.size() ? with_line_breaks(it->second[c]) : std::string()) + "</td>";
      out += "</tr>\n";
    }
    for (const ComparisonRow* r : g.tiles) {
      out += "<tr class=\"shape\">\n<th scope=\"row\">" + titled(r->title, r->link) + "</th>\n";
      for (std::size_t c = 0; c < columns.size(); ++c) out += comparison_cell(c < r->cells.size() ? r->cells[c] : Tile{});
      out += "</tr>\n";
    }
    out += "</tbody>\n</table>\n";
  });
}

}  // namespace alphadecomp
