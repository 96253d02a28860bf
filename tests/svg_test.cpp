#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "alphadecomp/draw.hpp"
#include "alphadecomp/errors.hpp"
#include "render/html.hpp"
#include "render/svg.hpp"

namespace alphadecomp {
namespace {

std::size_t count(const std::string& hay, const std::string& needle) {
  std::size_t n = 0;
  for (std::size_t pos = hay.find(needle); pos != std::string::npos; pos = hay.find(needle, pos + 1)) ++n;
  return n;
}

// A tiny well-formedness check: every start tag is closed in order (HTML's
// <meta> and <br> need no closing), and no '&' starts anything but an entity.
std::string xml_problem(const std::string& s) {
  std::vector<std::string> open;
  std::size_t i = 0;
  while (i < s.size()) {
    if (s[i] == '&') {
      const std::size_t semi = s.find(';', i);
      if (semi == std::string::npos || semi - i > 6) return "bare & at " + std::to_string(i);
      i = semi + 1;
      continue;
    }
    if (s[i] != '<') {
      ++i;
      continue;
    }
    const std::size_t close = s.find('>', i);
    if (close == std::string::npos) return "unterminated tag at " + std::to_string(i);
    std::string tag = s.substr(i + 1, close - i - 1);
    if (tag.find('<') != std::string::npos) return "'<' inside a tag at " + std::to_string(i);
    if (count(tag, "\"") % 2 != 0) return "unbalanced quotes in <" + tag + ">";
    i = close + 1;
    if (tag.starts_with("?") || tag.starts_with("!")) continue;
    if (tag.starts_with("/")) {
      const std::string name = tag.substr(1);
      if (open.empty() || open.back() != name) return "unexpected </" + name + ">";
      open.pop_back();
      continue;
    }
    if (tag.ends_with("/")) continue;
    const std::string name = tag.substr(0, tag.find_first_of(" \n\t"));
    if (name == "meta" || name == "br") continue;  // HTML void elements
    open.push_back(name);
  }
  if (!open.empty()) return "unclosed <" + open.back() + ">";
  return "";
}

Polygon square_with_hole() {
  Polygon p;
  p.outer = {{0, 0}, {10, 0}, {10, 10}, {0, 10}};
  p.holes = {{{3, 3}, {3, 7}, {7, 7}, {7, 3}}};
  return p;
}

std::string busy_drawing() {
  SvgCanvas c(square_with_hole(), 300);
  c.set_title("a <title> & more");
  c.set_desc("desc");
  c.layer("shape");
  c.polygon(square_with_hole(), SvgStyle{});
  c.layer("bridges");
  c.segments({{{0, 0}, {10, 10}}, {{1, 2}, {3, 4}}}, SvgStyle{});
  c.circles({{{5, 5}, 2}}, SvgStyle{});
  c.arc({5, 5}, 3, 0, std::numbers::pi / 2, SvgStyle{});
  c.layer("minima");
  c.markers({{1, 1}, {2, 2}, {3, 3}}, 3, SvgStyle{});
  c.polyline({{0, 0}, {1, 1}, {2, 0}}, SvgStyle{});
  c.text({5, 9}, "label \"q\" <x>");
  return c.str();
}

TEST(Svg, IsWellFormedWithOneElementPerCall) {
  const std::string s = busy_drawing();
  EXPECT_EQ(xml_problem(s), "") << s;
  EXPECT_TRUE(s.starts_with("<svg xmlns=\"http://www.w3.org/2000/svg\""));
  EXPECT_EQ(count(s, "<path "), 2u);    // polygon + arc
  EXPECT_EQ(count(s, "<line "), 2u);
  EXPECT_EQ(count(s, "<circle "), 4u);  // 1 circle + 3 markers
  EXPECT_EQ(count(s, "<polyline "), 1u);
  EXPECT_EQ(count(s, "<text "), 1u);
  EXPECT_EQ(count(s, "<title>a &lt;title&gt; &amp; more</title>"), 1u);
  EXPECT_EQ(count(s, "<desc>desc</desc>"), 1u);
  EXPECT_EQ(count(s, "<g class=\"shape\">"), 1u);
  EXPECT_EQ(count(s, "<g class=\"bridges\">"), 1u);
  EXPECT_EQ(count(s, "<g class=\"minima\">"), 1u);
  EXPECT_EQ(count(s, "label &quot;q&quot; &lt;x&gt;"), 1u);
}

TEST(Svg, SameInputSameBytes) { EXPECT_EQ(busy_drawing(), busy_drawing()); }

TEST(Svg, LayersKeepFirstUseOrderAndCollectLaterElements) {
  SvgCanvas c(square_with_hole());
  c.layer("b");
  c.markers({{1, 1}}, 2, SvgStyle{});
  c.layer("a");
  c.markers({{1, 1}}, 2, SvgStyle{});
  c.layer("b");
  c.markers({{2, 2}}, 2, SvgStyle{});
  const std::string s = c.str();
  const auto b = s.find("<g class=\"b\">");
  const auto a = s.find("<g class=\"a\">");
  ASSERT_NE(b, std::string::npos);
  ASSERT_NE(a, std::string::npos);
  EXPECT_LT(b, a);
  EXPECT_EQ(count(s.substr(b, a - b), "<circle "), 2u);
  EXPECT_EQ(c.element_count(), 3u);
}

TEST(Svg, FlipsYSoTheTopOfTheShapeIsAtSmallSvgY) {
  Polygon tri;
  tri.outer = {{0, 0}, {100, 0}, {50, 200}};
  SvgCanvas c(tri, 400, 10);
  const Point top = c.to_pixels({50, 200});
  const Point bottom_left = c.to_pixels({0, 0});
  EXPECT_NEAR(top.y, 10.0, 1e-9);
  EXPECT_NEAR(bottom_left.y, 410.0, 1e-9);
  EXPECT_NEAR(bottom_left.x, 10.0, 1e-9);
  EXPECT_NEAR(top.x, 110.0, 1e-9);
  EXPECT_NEAR(c.height_px(), 420.0, 1e-9);  // the long side is fitted to 400 px
  EXPECT_NEAR(c.width_px(), 220.0, 1e-9);

  // What is written agrees with to_pixels, and nothing rescales it afterwards.
  c.markers({{50, 200}}, 2, SvgStyle{});
  c.text({0, 0}, "origin");
  const std::string s = c.str();
  EXPECT_NE(s.find("<circle cx=\"110\" cy=\"10\" r=\"2\""), std::string::npos) << s;
  EXPECT_NE(s.find("<text x=\"10\" y=\"410\""), std::string::npos) << s;
  EXPECT_EQ(s.find("transform"), std::string::npos);
  EXPECT_NE(s.find("width=\"220\" height=\"420\" viewBox=\"0 0 220 420\""), std::string::npos);
}

// A shape a millionth of a unit across and one a million units across give
// the same picture, with the same pixel stroke widths and marker sizes.
TEST(Svg, TinyAndHugeShapesLookAlike) {
  auto draw = [](double k) {
    Polygon p = square_with_hole();
    for (Ring* r : {&p.outer, &p.holes[0]})
      for (Point& q : *r) q = {q.x * k, q.y * k};
    SvgCanvas c(p, 200);
    SvgStyle st;
    st.stroke_width = 2;
    c.polygon(p, st);
    c.markers({{5 * k, 5 * k}}, 3, st);
    c.circles({{{5 * k, 5 * k}, 1 * k}}, st);
    return c.str();
  };
  const std::string tiny = draw(1e-6);
  EXPECT_EQ(tiny, draw(1e6));
  EXPECT_NE(tiny.find("stroke-width=\"2\" vector-effect=\"non-scaling-stroke\""), std::string::npos);
  EXPECT_NE(tiny.find("M8,208 208,208 208,8 8,8Z M68,148 68,68 148,68 148,148Z"), std::string::npos) << tiny;
  EXPECT_NE(tiny.find("cx=\"108\" cy=\"108\" r=\"3\""), std::string::npos);
  EXPECT_NE(tiny.find("cx=\"108\" cy=\"108\" r=\"20\""), std::string::npos);
}

TEST(Svg, FarFromTheOriginCoordinatesStayShort) {
  Polygon far;
  far.outer = {{1e9, 1e9}, {1e9 + 1, 1e9}, {1e9 + 1, 1e9 + 1}};
  const std::string s = polygon_svg(far, 100);
  EXPECT_NE(s.find("M8,108 108,108 108,8Z"), std::string::npos) << s;
  EXPECT_EQ(s.find("1000000000"), std::string::npos) << s;
}

TEST(Svg, NumbersAreShortAndNeverNegativeZero) {
  SvgCanvas c(square_with_hole());  // 48 px per unit, margin 8
  const Point at_origin{-8.0 / 48, 10 + 8.0 / 48};  // lands on pixel (0, 0)
  c.markers({at_origin}, 2.25, SvgStyle{});
  c.markers({{at_origin.x - 0.001 / 48, at_origin.y + 0.001 / 48}}, 0.5, SvgStyle{});
  c.markers({{-1, -1}}, 3, SvgStyle{});
  const std::string s = c.str();
  EXPECT_NE(s.find("cx=\"0\" cy=\"0\" r=\"2.25\""), std::string::npos) << s;
  EXPECT_NE(s.find("cx=\"0\" cy=\"0\" r=\"0.5\""), std::string::npos) << s;
  EXPECT_NE(s.find("cx=\"-40\" cy=\"536\" r=\"3\""), std::string::npos) << s;
  EXPECT_EQ(s.find("\"-0\""), std::string::npos);
}

TEST(Svg, PolygonPathHasOneSubpathPerBoundaryAndEvenOdd) {
  SvgCanvas c(square_with_hole());
  c.polygon(square_with_hole(), SvgStyle{});
  const std::string s = c.str();
  EXPECT_EQ(count(s, "M"), 2u);
  EXPECT_EQ(count(s, "Z"), 2u);
  EXPECT_EQ(count(s, "fill-rule=\"evenodd\""), 1u);
}

TEST(Svg, ComponentsCycleThroughThePalette) {
  std::vector<Polygon> parts(palette_size() + 1, square_with_hole());
  SvgCanvas c(square_with_hole());
  c.components(parts);
  const std::string s = c.str();
  EXPECT_EQ(count(s, "<path "), parts.size());
  for (std::size_t i = 0; i < palette_size(); ++i) {
    EXPECT_GE(count(s, "fill=\"" + palette_colour(i) + "\""), 1u) << i;
    for (std::size_t j = 0; j < i; ++j) EXPECT_NE(palette_colour(i), palette_colour(j));
  }
  EXPECT_EQ(count(s, "fill=\"" + palette_colour(0) + "\""), 2u);
  EXPECT_EQ(palette_colour(palette_size()), palette_colour(0));
}

TEST(Svg, ArcFlagsFollowTheSweep) {
  auto arc_path = [](double a0, double a1) {
    SvgCanvas c(square_with_hole());
    c.arc({5, 5}, 2, a0, a1, SvgStyle{});
    return c.str();
  };
  // 48 px per unit, margin 8. A quarter arc counter-clockwise from +x, (7, 5)
  // to (5, 7): small arc, and counter-clockwise with y up is SVG's negative
  // direction with y down.
  const std::string q = arc_path(0, std::numbers::pi / 2);
  EXPECT_NE(q.find("M344,248 A96,96 0 0 0 248,152\""), std::string::npos) << q;
  // Three quarters clockwise: large arc, positive direction.
  const std::string r = arc_path(0, -1.5 * std::numbers::pi);
  EXPECT_NE(r.find(" 0 1 1 248,152\""), std::string::npos) << r;
  // A full turn is closed.
  const std::string f = arc_path(0, 2 * std::numbers::pi);
  EXPECT_EQ(count(f, " A"), 2u);
  EXPECT_NE(f.find("Z\""), std::string::npos);
}

TEST(Svg, RejectsBadInput) {
  SvgCanvas c(square_with_hole());
  EXPECT_THROW(c.points({{1, 1}, {2, 2}, {3, 3}}, {1, 2}, SvgStyle{}), InputError);
  EXPECT_THROW(c.markers({{std::nan(""), 1}}, 2, SvgStyle{}), InputError);
  EXPECT_THROW(SvgCanvas(square_with_hole(), 0), InputError);
  Polygon bad;
  bad.outer = {{0, 0}, {INFINITY, 0}, {0, 1}};
  EXPECT_THROW((SvgCanvas(bad)), InputError);
}

TEST(Svg, DegenerateBoundsStillGiveAFiniteCanvas) {
  SvgBounds one;
  one.extend(Point{3, 4});
  SvgCanvas c(one, 100);
  EXPECT_TRUE(std::isfinite(c.scale()));
  EXPECT_GT(c.height_px(), 0);
  SvgCanvas empty(SvgBounds{}, 100);
  EXPECT_TRUE(std::isfinite(empty.scale()));
}

TEST(Svg, BoundsCoverCircles) {
  SvgBounds b = SvgBounds::of(square_with_hole());
  b.extend(Circle{{10, 10}, 5});
  EXPECT_EQ(b.max_x, 15);
  EXPECT_EQ(b.max_y, 15);
  EXPECT_EQ(b.min_x, 0);
}

std::vector<Tile> some_tiles() {
  return {
      {"a & b", polygon_svg(square_with_hole(), 120), "first\nsecond line", "Group <one>", "a.svg"},
      {"c", polygon_svg(square_with_hole(), 120), "", "Group two", ""},
      {"d", polygon_svg(square_with_hole(), 120), "caption d", "Group <one>", ""},
  };
}

TEST(Gallery, OneTilePerInputGroupedInFirstAppearanceOrder) {
  const std::vector<Tile> tiles = some_tiles();
  const std::string page = gallery_page("Title", tiles, "Intro text.\n\nSecond paragraph.",
                                        {{"Group two", "summary of two"}});
  EXPECT_EQ(xml_problem(page.substr(page.find("<html"))), "");
  EXPECT_EQ(count(page, "<figure class=\"tile\">"), tiles.size());
  EXPECT_EQ(count(page, "<svg "), tiles.size());
  EXPECT_EQ(count(page, "<section "), 2u);
  const auto g1 = page.find("<h2>Group &lt;one&gt;");
  const auto g2 = page.find("<h2>Group two");
  ASSERT_NE(g1, std::string::npos);
  ASSERT_NE(g2, std::string::npos);
  EXPECT_LT(g1, g2);
  // Tile d belongs to the first group, so it comes before the second header.
  EXPECT_LT(page.find("<h3>d</h3>"), g2);
  EXPECT_NE(page.find("<p class=\"summary\">summary of two</p>"), std::string::npos);
  EXPECT_NE(page.find("<a href=\"a.svg\">a &amp; b</a>"), std::string::npos);
  EXPECT_NE(page.find("first<br>second line"), std::string::npos);
  EXPECT_EQ(count(page, "<p>"), 2u);
}

TEST(Gallery, IsSelfContained) {
  const std::string page = gallery_page("T", some_tiles());
  EXPECT_EQ(page.find("<script"), std::string::npos);
  EXPECT_EQ(page.find("<link"), std::string::npos);
  EXPECT_EQ(page.find("src="), std::string::npos);
  EXPECT_EQ(page.find("url("), std::string::npos);
  EXPECT_EQ(page.find("@import"), std::string::npos);
  EXPECT_EQ(page.find("href=\"http"), std::string::npos);
  // The only "http" is the SVG namespace name, which is not fetched.
  EXPECT_EQ(count(page, "http"), count(page, "xmlns=\"http://www.w3.org/2000/svg\""));
}

TEST(Gallery, UngroupedTilesGetNoHeaderAndNoNav) {
  std::vector<Tile> tiles = some_tiles();
  for (Tile& t : tiles) t.group.clear();
  const std::string page = gallery_page("T", tiles);
  EXPECT_EQ(count(page, "<h2>"), 0u);
  EXPECT_EQ(count(page, "<nav>"), 0u);
  EXPECT_EQ(count(page, "<figure "), 3u);
  EXPECT_EQ(gallery_page("T", tiles), page);
}

}  // namespace
}  // namespace alphadecomp
