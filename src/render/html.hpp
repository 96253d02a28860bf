// A self-contained gallery page (no scripts, fonts or network resources) that
// shows inline SVG tiles in a responsive grid, one section per group.
#pragma once
#include <map>
#include <string>
#include <vector>

namespace alphadecomp {

struct Tile {
  std::string title;    // plain text
  std::string svg;      // an <svg> element, inserted as is
  std::string caption;  // plain text; newlines become line breaks
  std::string group;    // section name; tiles of one group are shown together
  std::string link;     // optional relative URL the title links to (e.g. the tile's own .svg)
};

// Groups appear in the order their first tile appears; tiles keep their order
// within a group. `intro` and each group_summary entry are plain text, with
// blank lines separating paragraphs; a summary is shown under its group's
// header. Titles, captions and links are escaped; the SVG is trusted.
std::string gallery_page(const std::string& title, const std::vector<Tile>& tiles, const std::string& intro = "",
                         const std::map<std::string, std::string>& group_summary = {});

// One row of a comparison page: the same shape under several methods, one
// cell per column (a Tile's svg, caption and link; its title and group are
// not used).
struct ComparisonRow {
  std::string title;  // plain text; links to `link` when that is set
  std::string link;
  std::string group;  // rows of one group share a table, in the order of their first row
  std::vector<Tile> cells;
};

// A self-contained page of tables, one per group: a header row with
// `columns`, the group's summary row (group_summary: one plain-text cell per
// column) and one row per shape. Like gallery_page, text is escaped and SVG
// is trusted; a row with fewer cells than columns is padded with empty cells.
std::string comparison_page(const std::string& title, const std::vector<std::string>& columns,
                            const std::vector<ComparisonRow>& rows, const std::string& intro = "",
                            const std::map<std::string, std::vector<std::string>>& group_summary = {});

// Escapes text for HTML content and attribute values.
std::string html_escape(const std::string& s);

// A relative file path as a URL path: every byte but A-Z a-z 0-9 - . _ ~ and
// '/' percent-encoded (RFC 3986), so that '#', '?', '%', '\\', spaces and
// control characters in file names stay part of the path. html_escape() the
// result for an attribute.
std::string url_path(const std::string& path);

// JSON text made safe inside a <script> element of an HTML page: '<', '>',
// '&', U+2028 and U+2029 written as \uXXXX escapes, which decode to the same
// JSON. (Those characters only occur inside JSON strings.)
std::string script_json(const std::string& json);

// The start of every page of the project: doctype, head with the galleries'
// style sheet plus `extra_css`, and the title (plain text) as <h1>.
std::string html_page_head(const std::string& title, const std::string& extra_css = "");

}  // namespace alphadecomp
