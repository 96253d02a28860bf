// The comparison page of `batch --compare` (the paper's Fig. 10 beside its
// Figs. 11 and 12): rows matched by name, one table per class, a summary row
// with every method's mean counts, and nothing that needs a network. And what
// the batch makes of hostile file names: links percent-encoded, one name per
// input, CSV cells that no spreadsheet runs as a formula.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "batch/batch.hpp"
#include "render/html.hpp"

using namespace alphadecomp;

namespace {

GalleryEntry entry(const std::string& name, const std::string& group, std::size_t components, double ms,
                   const std::string& prefix) {
  GalleryEntry e;
  e.name = name;
  e.group = group;
  e.ok = true;
  e.components = components;
  e.vertices = 100;
  e.total_ms = ms;
  e.svg_path = prefix + "svg/" + name + ".svg";
  e.link = e.svg_path;
  return e;
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t p = text.find(what); p != std::string::npos; p = text.find(what, p + 1)) ++n;
  return n;
}

std::vector<GalleryColumn> two_methods() {
  GalleryColumn alpha{"α-decomposition", {}}, acd{"ACD", {}};
  alpha.entries = {entry("octopus-1", "octopus", 9, 2.0, "alpha/"), entry("octopus-2", "octopus", 11, 4.0, "alpha/"),
                   entry("dog-1", "dog", 8, 1.0, "alpha/")};
  // Another order, and one shape that failed, to show that rows are matched by name.
  acd.entries = {entry("dog-1", "dog", 7, 0.5, "acd/"), entry("octopus-2", "octopus", 14, 0.25, "acd/")};
  GalleryEntry failed;
  failed.name = "octopus-1";
  failed.group = "octopus";
  failed.error = "octopus-1.gif: no polygon <in> the input";
  acd.entries.push_back(failed);
  return {alpha, acd};
}

}  // namespace

TEST(ComparisonGallery, OneRowPerShapeWithEveryMethodSideBySide) {
  const std::string page = comparison_gallery("Fig. 10", two_methods());
  EXPECT_EQ(count(page, "<tr class=\"shape\">"), 3u);
  EXPECT_EQ(count(page, "<table class=\"compare\">"), 2u);  // octopus, dog
  EXPECT_EQ(count(page, "<tr class=\"summary\">"), 2u);
  EXPECT_NE(page.find("<th scope=\"col\">α-decomposition</th><th scope=\"col\">ACD</th>"), std::string::npos);
  // dog-1's row holds the alpha picture, then the ACD picture.
  const std::size_t row = page.find("<th scope=\"row\">dog-1</th>");
  ASSERT_NE(row, std::string::npos);
  const std::size_t a = page.find("alpha/svg/dog-1.svg", row), b = page.find("acd/svg/dog-1.svg", row);
  ASSERT_NE(a, std::string::npos);
  ASSERT_NE(b, std::string::npos);
  EXPECT_LT(a, b);
  EXPECT_LT(b, page.find("</tr>", row));
  EXPECT_NE(page.find("8 components, 1.000 ms", row), std::string::npos);
  EXPECT_NE(page.find("7 components, 0.500 ms", row), std::string::npos);
  // Rows keep the first column's order.
  EXPECT_LT(page.find(">octopus-1</th>"), page.find(">octopus-2</th>"));
  EXPECT_LT(page.find(">octopus-2</th>"), page.find(">dog-1</th>"));
  // The failure is shown, escaped, in its cell.
  EXPECT_NE(page.find("failed: octopus-1.gif: no polygon &lt;in&gt; the input"), std::string::npos);
}

TEST(ComparisonGallery, SummaryRowGivesEachMethodsMeanCounts) {
  const std::string page = comparison_gallery("Fig. 10", two_methods());
  const std::size_t octopus = page.find("<tr class=\"summary\">");
  ASSERT_NE(octopus, std::string::npos);
  const std::string row = page.substr(octopus, page.find("</tr>", octopus) - octopus);
  EXPECT_NE(row.find("2 shapes<br>components mean 10.000 (min 9, max 11)<br>mean time 3.000 ms"), std::string::npos)
      << row;
  // The ACD column's octopus class: one shape ran, one failed.
  EXPECT_NE(row.find("2 shapes<br>components mean 14.000 (min 14, max 14)<br>mean time 0.250 ms<br>1 failed"),
            std::string::npos)
      << row;
}

TEST(ComparisonGallery, ShapesMissingFromAColumnSayNotRun) {
  std::vector<GalleryColumn> columns = two_methods();
  columns[1].entries.pop_back();  // octopus-1 never reached ACD (Ctrl-C)
  const std::string page = comparison_gallery("T", columns);
  const std::size_t row = page.find(">octopus-1</th>");
  ASSERT_NE(row, std::string::npos);
  EXPECT_NE(page.find("not run", row), std::string::npos);
  EXPECT_LT(page.find("not run", row), page.find("</tr>", row));
}

TEST(ComparisonGallery, SelfContainedAndDeterministic) {
  const std::string page = comparison_gallery("Fig. 10", two_methods());
  EXPECT_EQ(page, comparison_gallery("Fig. 10", two_methods()));
  EXPECT_EQ(page.rfind("</html>\n"), page.size() - 8);
  EXPECT_EQ(page.find("<script"), std::string::npos);
  EXPECT_EQ(page.find("http://"), std::string::npos);
  EXPECT_EQ(page.find("https://"), std::string::npos);
}

TEST(ComparisonPage, PadsShortRowsAndEscapesText) {
  ComparisonRow r;
  r.title = "a<b";
  r.link = "x.svg?a=1&b=2";
  r.group = "g";
  Tile t;
  t.svg = "<svg></svg>";
  t.caption = "one\ntwo";
  r.cells.push_back(t);
  const std::string page = comparison_page("T & U", {"left", "right"}, {r}, "", {{"g", {"sum<1>"}}});
  EXPECT_NE(page.find("<title>T &amp; U</title>"), std::string::npos);
  EXPECT_NE(page.find("<a href=\"x.svg?a=1&amp;b=2\">a&lt;b</a>"), std::string::npos);
  EXPECT_NE(page.find("one<br>two"), std::string::npos);
  EXPECT_NE(page.find("<td>sum&lt;1&gt;</td><td></td>"), std::string::npos);
  EXPECT_EQ(count(page, "<td class=\"cell\">"), 2u);
}

TEST(HtmlEscaping, UrlPathPercentEncodesEverythingButUnreservedAndSlash) {
  EXPECT_EQ(url_path("svg/a-1.svg"), "svg/a-1.svg");
  EXPECT_EQ(url_path("svg/a#b?c%d\\e\tf\ng h\"'<&>~_.svg"),
            "svg/a%23b%3Fc%25d%5Ce%09f%0Ag%20h%22%27%3C%26%3E~_.svg");
  EXPECT_EQ(url_path("\xC3\xA9"), "%C3%A9");
}

TEST(HtmlEscaping, ScriptJsonWritesHtmlSignificantCharactersAsEscapes) {
  EXPECT_EQ(script_json("{\"a\":\"</script><!--&\xE2\x80\xA8\xE2\x80\xA9\xE2\x80\xA7\"}"),
            "{\"a\":\"\\u003c/script\\u003e\\u003c!--\\u0026\\u2028\\u2029\xE2\x80\xA7\"}");
}

// Gallery links are URLs: a file name with '#' or '?' must not become a
// fragment or a query, nor a newline split the attribute.
TEST(BatchGallery, PictureAndTileLinksArePercentEncodedAndEscaped) {
  GalleryEntry e = entry("a#b?c%d-1", "a", 3, 1.0, "");
  const std::string page = batch_gallery("t", {e});
  EXPECT_NE(page.find("src=\"svg/a%23b%3Fc%25d-1.svg\""), std::string::npos) << page;
  EXPECT_NE(page.find("href=\"svg/a%23b%3Fc%25d-1.svg\""), std::string::npos) << page;
  const std::string compare = comparison_gallery("t", {{"alpha", {entry("x&y\n-1", "x", 1, 1.0, "alpha/")}}});
  EXPECT_NE(compare.find("src=\"alpha/svg/x%26y%0A-1.svg\""), std::string::npos) << compare;
}

TEST(BatchNames, EveryInputGetsANameNoOtherInputHas) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("alphadecomp-names-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  for (const char* d : {"a", "b", "c", "d"}) fs::create_directories(dir / d);
  for (const char* f : {"a/x-1.gif", "b/x-1.gif", "c/x-1~2.wkt", "d/X-1.wkt"}) std::ofstream(dir / f) << "x";
  std::vector<std::string> args;
  for (const char* f : {"a/x-1.gif", "b/x-1.gif", "c/x-1~2.wkt", "d/X-1.wkt"}) args.push_back((dir / f).string());
  const std::vector<BatchInput> inputs = expand_inputs(args);
  fs::remove_all(dir);
  ASSERT_EQ(inputs.size(), 4u);
  // The first of a name keeps it, later ones take the first suffix that no
  // input has; names differing only in case collide, as on macOS.
  EXPECT_EQ(inputs[0].name, "x-1");
  EXPECT_EQ(inputs[1].name, "x-1~3");
  EXPECT_EQ(inputs[2].name, "x-1~2");
  EXPECT_EQ(inputs[3].name, "X-1~4");
}

TEST(SummaryCsv, CellsThatStartLikeAFormulaAreNeutralisedAndNewlinesKept) {
  ShapeOutcome o;
  o.input.name = "=HYPERLINK(\"http://x\")-1";
  o.input.group = "@g";
  o.input.source = "-x\ny.wkt";
  o.error = "\tmessage, with a comma";
  const std::string row = summary_csv_row(o);
  EXPECT_EQ(row.substr(0, row.find(",0,")),
            "\"'=HYPERLINK(\"\"http://x\"\")-1\",\"'@g\",\"'-x\ny.wkt\"");
  EXPECT_NE(row.find(",\"'\tmessage, with a comma\"\n"), std::string::npos) << row;
  o.input.name = "plain-1";
  o.input.group = "plain";
  o.input.source = "a/plain-1.wkt";
  o.error = "";
  EXPECT_EQ(summary_csv_row(o).substr(0, 28), "plain-1,plain,a/plain-1.wkt,");
}
