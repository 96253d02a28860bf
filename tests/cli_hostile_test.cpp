// The command line on hostile input and options: usage errors are
// exit 2 with one short line, limits name the option that raises them, the
// outputs of a run are written together or not at all and never replace the
// input, and every file name survives the gallery, the CSV and the explorer.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "test_util.hpp"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

using alphadecomp::testing::run_shell;
using alphadecomp::testing::ShellRun;
using alphadecomp::testing::slurp;
using alphadecomp::testing::TempDir;
using alphadecomp::testing::test_data;

const char* kElbow = "POLYGON ((0 0, 10 0, 10 3, 3 3, 3 10, 0 10, 0 0))";

// Single quotes for the shell, with ' itself written as '\''.
std::string quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}
std::string quoted(const fs::path& p) { return quoted(p.string()); }

ShellRun cli(const std::string& args) { return run_shell(std::string(ALPHADECOMP_CLI) + " " + args); }

// The run's output is one line of stderr that starts "alphadecomp: ".
void expect_one_line_error(const ShellRun& r, const std::string& part) {
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_EQ(r.out.rfind("alphadecomp: ", 0), 0u) << r.out;
  EXPECT_NE(r.out.find(part), std::string::npos) << r.out;
  EXPECT_LT(r.out.size(), 300u) << r.out;
}

std::size_t entries(const fs::path& dir) { return alphadecomp::testing::entries_in(dir).size(); }

}  // namespace

// ---------------------------------------------------------------- messages

TEST(HostileMessages, OptionRangesAreShortAndInTheOptionsTerms) {
  TempDir t;
  const fs::path in = t.write("elbow.wkt", kElbow);
  const std::pair<const char*, const char*> cases[] = {
      {"--tau -1", "--tau: must be a number >= 0, got -1"},
      {"--tau nan", "--tau: 'nan' is not a finite number"},
      {"--max-vertices 0", "--max-vertices: must be an integer from 1 to 2147483647, got 0"},
      {"--alpha-max 1e308", "--alpha-max: must be a number from 1e-09 to 1e+06, got 1e308"},
      {"--alpha-steps 1000000", "--alpha-steps: must be an integer from 0 to 10000, got 1000000"},
      {"--alpha-steps 2.5", "--alpha-steps: must be an integer from 0 to 10000, got 2.5"},
      {"--max-cuts 1000000000000", "--max-cuts: must be an integer from -1 to 10000, got 1000000000000"},
      {"--max-input-bytes -5", "--max-input-bytes: must be an integer >= 1, got -5"},
      {"--max-image-pixels 99999999999999999999",
       "--max-image-pixels: must be an integer from 1 to 9223372036854775807, got 99999999999999999999"},
  };
  for (const auto& [option, message] : cases) {
    const ShellRun r = cli("decompose " + quoted(in) + " " + option);
    EXPECT_EQ(r.code, 2) << option;
    EXPECT_NE(r.out.find("alphadecomp: " + std::string(message) + "\n"), std::string::npos) << r.out;
    // Never DBL_MAX written out in 309 digits.
    EXPECT_LT(r.out.size(), 200u) << r.out;
  }
  // The same option has the same message in every subcommand.
  for (const char* sub : {"features", "explore", "demo", "batch", "eval --dataset x -o y.json"}) {
    const ShellRun r = cli(std::string(sub) + " " + (std::string(sub) == "demo" ? "" : quoted(in)) + " --tau -1");
    EXPECT_NE(r.out.find("--tau: must be a number >= 0, got -1"), std::string::npos) << sub << ": " << r.out;
  }
}

TEST(HostileMessages, AFileNameWithANewlineGivesAOneLineError) {
  TempDir t;
  const fs::path in = t.write("two\nlines.wkt", "POLYGON ((0 0, 1 0))");
  const ShellRun r = cli("info " + quoted(in));
  expect_one_line_error(r, "two\\x0alines.wkt");
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;
}

TEST(HostileMessages, AFileNameThatIsNotUtf8StillGivesValidJson) {
  TempDir t;
  const fs::path in = t.write("bad\xff.wkt", kElbow);
  const ShellRun r = run_shell(std::string(ALPHADECOMP_CLI) + " decompose " + quoted(in) + " --no-timing");
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_NE(json::parse(r.out)["input"].get<std::string>().find("bad\xEF\xBF\xBD.wkt"), std::string::npos);
}

TEST(HostileMessages, TraceWritesWktToStdoutWithoutOutput) {
  const fs::path image = test_data() / "images" / "dark_ring.png";
  const ShellRun r = run_shell(std::string(ALPHADECOMP_CLI) + " trace " + quoted(image) + " 2>&1");
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_EQ(r.out.rfind("POLYGON", 0), 0u) << r.out.substr(0, 200);
  const ShellRun g = run_shell(std::string(ALPHADECOMP_CLI) + " trace " + quoted(image) + " --output-format geojson");
  EXPECT_EQ(g.code, 0);
  EXPECT_EQ(json::parse(g.out)["type"], "FeatureCollection");
  // The same polygon as decompose reads from the image.
  TempDir t;
  const fs::path wkt = t.write("ring.wkt", r.out);
  EXPECT_EQ(json::parse(cli("info " + quoted(wkt)).out)["area"], json::parse(cli("info " + quoted(image)).out)["area"]);
  expect_one_line_error(cli("trace " + quoted(image) + " -o out.xyz"), "--output-format");
}

TEST(HostileMessages, AStreamLineWithANulByteNamesTheLineAndTheReason) {
  const ShellRun r =
      run_shell("printf 'a\\0b.wkt\\n' | " + std::string(ALPHADECOMP_CLI) + " batch --stream --no-timing");
  EXPECT_EQ(r.code, 2) << r.out;
  const json line = json::parse(r.out);
  EXPECT_EQ(line["error"].get<std::string>(), "line-1: the line holds a NUL byte, so it is not a path");
}

// ---------------------------------------------------------------- batch usage

TEST(HostileBatchUsage, OutputFolderProblemsAreUsageErrors) {
  TempDir t;
  const fs::path in = t.write("elbow.wkt", kElbow);
  const fs::path file = t.write("a-file", "x");
  expect_one_line_error(cli("batch " + quoted(in)), "-o OUTDIR is required");
  expect_one_line_error(cli("batch " + quoted(in) + " -o " + quoted(file)), "the output is not a folder");
  // Other programs on the machine may have replaced /dev/null already; this run must not.
  const bool dev_null_was_a_device = fs::is_character_file(fs::status("/dev/null"));
  expect_one_line_error(cli("batch " + quoted(in) + " -o /dev/null"), "/dev/null: the output is not a folder");
  EXPECT_EQ(fs::is_character_file(fs::status("/dev/null")), dev_null_was_a_device);
  expect_one_line_error(cli("batch " + quoted(in) + " -o " + quoted(file / "sub")), "cannot create the output folder");
  expect_one_line_error(cli("batch " + quoted(in) + " -o /proc/alphadecomp-no-such/out"),
                        "cannot create the output folder");
  EXPECT_EQ(slurp(file), "x");
}

// ---------------------------------------------------------------- limits

TEST(HostileLimits, EveryLimitIsExitTwoAndNamesItsOption) {
  TempDir t;
  const fs::path in = t.write("elbow.wkt", kElbow);
  const fs::path regress = test_data() / "regress";
  expect_one_line_error(cli("info " + quoted(in) + " --max-input-bytes 10"), "--max-input-bytes raises it");
  expect_one_line_error(cli("info " + quoted(in) + " --max-vertices 5"), "too many vertices: 6 (the limit is 5; --max-vertices raises it)");
  expect_one_line_error(cli("info " + quoted(regress / "image_png_header_promises_900m_pixels.png")),
                        "30000 x 30000 = 900000000 pixels (the limit is 100000000; --max-image-pixels raises it)");
  expect_one_line_error(cli("info " + quoted(test_data() / "images" / "dark_ring.png") + " --max-image-pixels 10"),
                        "--max-image-pixels raises it");
  expect_one_line_error(cli("info /dev/zero --format image --max-input-bytes 100000"), "/dev/zero: input is too large");
  expect_one_line_error(cli("trace /dev/zero --max-input-bytes 100000"), "/dev/zero: input is too large");
  expect_one_line_error(run_shell("head -c 300000 /dev/zero | " + std::string(ALPHADECOMP_CLI) +
                                  " info - --format wkt --max-input-bytes 100000 2>&1"),
                        "<stdin>: input is too large");
  // batch takes the same limits, and reports the shape over one as failed.
  const ShellRun b = cli("batch " + quoted(in) + " -o " + quoted(t.path() / "out") + " --max-vertices 5");
  EXPECT_EQ(b.code, 2) << b.out;
  EXPECT_NE(slurp(t.path() / "out" / "results.jsonl").find("--max-vertices raises it"), std::string::npos);
}

TEST(HostileLimits, AStreamLineLongerThanTheLimitStopsTheStream) {
  const ShellRun r = run_shell("head -c 3000000 /dev/zero | " + std::string(ALPHADECOMP_CLI) +
                               " batch --stream --max-input-bytes 100000");
  EXPECT_EQ(r.code, 2);
  // stdout's one line, then stderr's.
  EXPECT_NE(json::parse(r.out.substr(0, r.out.find('\n')))["error"].get<std::string>().find("line 1 is too long"),
            std::string::npos)
      << r.out;
}

TEST(HostileLimits, AListFileIsReadNoFurtherThanTheInputLimit) {
  TempDir t;
  expect_one_line_error(cli("batch @/dev/zero -o " + quoted(t.path() / "out") + " --max-input-bytes 100000"),
                        "/dev/zero: input is too large");
}

// 256 threads reserve 2 GB of stacks: under a low address-space limit the
// batch runs on the threads that could start (it aborted with "terminate
// called without an active exception").
TEST(HostileLimits, ManyJobsUnderALowAddressSpaceLimitStillFinish) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "AddressSanitizer needs more address space than the limit";
#else
  TempDir t;
  std::string inputs;
  for (int i = 0; i < 300; ++i) inputs += " " + quoted(t.write("s-" + std::to_string(i) + ".wkt", kElbow));
  const ShellRun r = run_shell("ulimit -v 1000000; " + std::string(ALPHADECOMP_CLI) + " batch" + inputs + " -o " +
                               quoted(t.path() / "out") + " -j 256 --no-svg");
  EXPECT_EQ(r.code, 0) << r.out;
  std::ifstream results(t.path() / "out" / "results.jsonl");
  EXPECT_EQ(std::count(std::istreambuf_iterator<char>(results), {}, '\n'), 300);
#endif
}

// ---------------------------------------------------------------- outputs

TEST(HostileOutputs, AllOutputsOfARunOrNone) {
  TempDir t;
  const fs::path in = t.write("elbow.wkt", kElbow);
  const std::string json = quoted(t.path() / "out.json");
  for (const std::string& run : {"decompose " + quoted(in) + " -o " + json + " --svg /nonexistent/x.svg",
                                 "features " + quoted(in) + " -o " + json + " --plot /nonexistent/x.svg",
                                 "features " + quoted(in) + " -o " + json + " --svg /nonexistent/x.svg",
                                 "bridges " + quoted(in) + " --alpha 0.1 -o " + json + " --svg /nonexistent/x.svg"}) {
    expect_one_line_error(cli(run), "/nonexistent/x.svg: cannot write");
    EXPECT_FALSE(fs::exists(t.path() / "out.json")) << run;
    EXPECT_EQ(entries(t.path()), 1u) << run;  // the input alone: no temporary file either
  }
}

TEST(HostileOutputs, AnOutputThatNamesTheInputOrAnotherOutputIsRefused) {
  TempDir t;
  const fs::path in = t.write("self.wkt", kElbow);
  fs::create_symlink("self.wkt", t.path() / "alias.json");
  expect_one_line_error(cli("decompose " + quoted(in) + " -o " + quoted(in)), "the output would overwrite the input");
  expect_one_line_error(cli("decompose " + quoted(in) + " --svg " + quoted(t.path() / "alias.json")),
                        "the output would overwrite the input");
  expect_one_line_error(cli("trace " + quoted(test_data() / "images" / "dark_ring.png") + " -o " +
                            quoted(test_data() / "images" / "dark_ring.png")),
                        "the output would overwrite the input");
  EXPECT_EQ(slurp(in), kElbow);
  const std::string f = quoted(t.path() / "f");
  expect_one_line_error(cli("decompose " + quoted(in) + " -o " + f + " --svg " + f), "two outputs name the same file");
  expect_one_line_error(cli("features " + quoted(in) + " --svg - --plot -"), "two outputs go to stdout");
  EXPECT_FALSE(fs::exists(t.path() / "f"));
}

TEST(HostileOutputs, AnOutputThatIsASymlinkIsWrittenThroughIt) {
  TempDir t;
  const fs::path in = t.write("elbow.wkt", kElbow);
  fs::create_directories(t.path() / "results");
  fs::create_symlink("results/elbow.json", t.path() / "latest.json");
  const ShellRun r = cli("decompose " + quoted(in) + " -o " + quoted(t.path() / "latest.json") + " --no-timing");
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_TRUE(fs::is_symlink(fs::symlink_status(t.path() / "latest.json")));
  EXPECT_EQ(json::parse(slurp(t.path() / "results" / "elbow.json"))["stats"]["components"], 2);
}

// ---------------------------------------------------------------- batch names

namespace {

struct BatchRun {
  ShellRun run;
  std::vector<json> lines;
  std::string csv, gallery;
};

BatchRun batch(const TempDir& t, const std::vector<fs::path>& inputs) {
  std::string args;
  for (const fs::path& p : inputs) args += " " + quoted(p);
  BatchRun b;
  b.run = cli("batch" + args + " -o " + quoted(t.path() / "out") + " --no-timing --jobs 2");
  std::stringstream ss(slurp(t.path() / "out" / "results.jsonl"));
  std::string line;
  while (std::getline(ss, line)) b.lines.push_back(json::parse(line));
  b.csv = slurp(t.path() / "out" / "summary.csv");
  b.gallery = slurp(t.path() / "out" / "index.html");
  return b;
}

// RFC 3986 percent-decoding of a URL path.
std::string url_decode(const std::string& s) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '%' && i + 2 < s.size()) {
      out += static_cast<char>(std::stoi(s.substr(i + 1, 2), nullptr, 16));
      i += 2;
    } else {
      out += s[i];
    }
  }
  return out;
}

std::string html_unescape(std::string s) {
  for (const auto& [from, to] : {std::pair<std::string, std::string>{"&lt;", "<"}, {"&gt;", ">"}, {"&quot;", "\""},
                                 {"&#39;", "'"}, {"&apos;", "'"}, {"&amp;", "&"}}) {
    for (std::size_t p = s.find(from); p != std::string::npos; p = s.find(from, p + to.size()))
      s.replace(p, from.size(), to);
  }
  return s;
}

// The files the gallery's pictures point at, as the browser resolves them.
std::vector<std::string> gallery_pictures(const std::string& html) {
  std::vector<std::string> out;
  const std::regex src("<img class=\"shape\" src=\"([^\"]*)\"");
  for (auto it = std::sregex_iterator(html.begin(), html.end(), src); it != std::sregex_iterator(); ++it)
    out.push_back(url_decode(html_unescape((*it)[1].str())));
  return out;
}

}  // namespace

TEST(HostileBatchNames, EveryInputGetsItsOwnPictureWhateverTheNames) {
  TempDir t;
  for (const char* d : {"a", "b", "c", "d"}) fs::create_directories(t.path() / d);
  const std::string comb = "POLYGON ((0 0, 30 0, 30 20, 25 20, 25 5, 20 5, 20 20, 0 20, 0 0))";
  const std::vector<fs::path> inputs = {t.write("a/x-1.wkt", kElbow), t.write("b/x-1.wkt", comb),
                                        t.write("c/x-1~2.wkt", "POLYGON ((0 0, 9 0, 9 9, 0 9, 0 0))"),
                                        t.write("d/X-1.wkt", kElbow)};
  const BatchRun b = batch(t, inputs);
  ASSERT_EQ(b.run.code, 0) << b.run.out;
  ASSERT_EQ(b.lines.size(), 4u);
  const std::vector<std::string> pictures = gallery_pictures(b.gallery);
  ASSERT_EQ(pictures.size(), 4u) << b.gallery;
  std::set<std::string> distinct;
  for (std::size_t i = 0; i < 4; ++i) {
    // Tile i shows input i: its picture is that shape's own drawing.
    EXPECT_EQ(b.lines[i]["input"], inputs[i].string());
    const fs::path svg = t.path() / "out" / pictures[i];
    ASSERT_TRUE(fs::exists(svg)) << svg;
    distinct.insert(fs::canonical(svg).string());
    // The picture holds as many components as the JSON line of that input.
    const std::string picture = slurp(svg);
    const std::size_t from = picture.find("<g class=\"components\">");
    const std::string group = picture.substr(from, picture.find("</g>", from) - from);
    std::size_t drawn = 0;
    for (std::size_t p = group.find("<path"); p != std::string::npos; p = group.find("<path", p + 1)) ++drawn;
    EXPECT_EQ(drawn, b.lines[i]["stats"]["components"].get<std::size_t>()) << pictures[i];
  }
  EXPECT_EQ(distinct.size(), 4u);
  // The first of each name keeps it; a later one takes a suffix no input has.
  EXPECT_TRUE(fs::exists(t.path() / "out" / "svg" / "x-1.svg"));
  EXPECT_TRUE(fs::exists(t.path() / "out" / "svg" / "x-1~2.svg"));
  EXPECT_TRUE(fs::exists(t.path() / "out" / "svg" / "x-1~3.svg"));
  EXPECT_TRUE(fs::exists(t.path() / "out" / "svg" / "X-1~4.svg"));
  // Deterministic: the same inputs give the same names and results.
  fs::remove_all(t.path() / "out");
  const BatchRun again = batch(t, inputs);
  EXPECT_EQ(gallery_pictures(again.gallery), pictures);
  EXPECT_EQ(again.lines, b.lines);
}

TEST(HostileBatchNames, GalleryLinksArePercentEncodedAndReachTheirFiles) {
  TempDir t;
  const std::vector<std::string> names = {"hash#1-1", "what?-1", "100%-1", "back\\slash-1", "new\nline-1",
                                          "tab\tbed-1", "space d-1", "quote\"'<&>-1"};
  std::vector<fs::path> inputs;
  for (const std::string& n : names) inputs.push_back(t.write(n + ".wkt", kElbow));
  const BatchRun b = batch(t, inputs);
  ASSERT_EQ(b.run.code, 0) << b.run.out;
  const std::vector<std::string> pictures = gallery_pictures(b.gallery);
  ASSERT_EQ(pictures.size(), names.size());
  for (std::size_t i = 0; i < names.size(); ++i) {
    EXPECT_EQ(pictures[i], "svg/" + names[i] + ".svg");
    EXPECT_TRUE(fs::exists(t.path() / "out" / pictures[i])) << pictures[i];
  }
  // In the raw page no URL holds a character that ends or splits it.
  const std::regex src("src=\"([^\"]*)\"");
  for (auto it = std::sregex_iterator(b.gallery.begin(), b.gallery.end(), src); it != std::sregex_iterator(); ++it) {
    EXPECT_EQ((*it)[1].str().find_first_of("#?\\\n\t <>'"), std::string::npos) << (*it)[1].str();
  }
}

namespace {

// RFC 4180 rows: quoted cells may hold commas, quotes and newlines.
std::vector<std::vector<std::string>> parse_csv(const std::string& text) {
  std::vector<std::vector<std::string>> rows(1);
  std::string cell;
  bool quoted_cell = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted_cell) {
      if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') {
        cell += '"';
        ++i;
      } else if (c == '"') {
        quoted_cell = false;
      } else {
        cell += c;
      }
    } else if (c == '"') {
      quoted_cell = true;
    } else if (c == ',') {
      rows.back().push_back(cell);
      cell.clear();
    } else if (c == '\n') {
      rows.back().push_back(cell);
      cell.clear();
      rows.emplace_back();
    } else {
      cell += c;
    }
  }
  if (rows.back().empty()) rows.pop_back();
  return rows;
}

}  // namespace

TEST(HostileBatchNames, SummaryCsvCellsAreNeverFormulasAndNamesStayJoinable) {
  TempDir t;
  const std::vector<std::string> names = {"=HYPERLINK(\"x\",\"y\")-1", "+1-1", "-minus-1", "@at-1",
                                          "\ttab-1", "new\nline-1", "plain-1"};
  std::vector<fs::path> inputs;
  for (const std::string& n : names) inputs.push_back(t.write(n + ".wkt", kElbow));
  const BatchRun b = batch(t, inputs);
  ASSERT_EQ(b.run.code, 0) << b.run.out;
  const auto rows = parse_csv(b.csv);
  ASSERT_EQ(rows.size(), names.size() + 1) << b.csv;
  for (std::size_t i = 0; i < names.size(); ++i) {
    const std::vector<std::string>& row = rows[i + 1];
    ASSERT_GE(row.size(), 3u);
    for (const std::string& cell : row)
      EXPECT_TRUE(cell.empty() || std::string("=+-@\t\r").find(cell[0]) == std::string::npos) << cell;
    // OWASP: a leading ' neutralises the cell; without it the cell is the name.
    const std::string name = row[0][0] == '\'' ? row[0].substr(1) : row[0];
    EXPECT_EQ(name, names[i]);
    const std::string input = row[2][0] == '\'' ? row[2].substr(1) : row[2];
    EXPECT_EQ(input, b.lines[i]["input"].get<std::string>());
  }
}
