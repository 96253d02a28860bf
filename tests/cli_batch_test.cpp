// `alphadecomp batch` as a person meets it: the gallery rendered by
// headless Chromium from disk, the --compare page of the paper's Fig. 10, and
// Ctrl-C in the middle of a long batch leaving complete, valid files.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "test_util.hpp"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

using alphadecomp::testing::run_shell;
using alphadecomp::testing::ShellRun;
using alphadecomp::testing::slurp;
using alphadecomp::testing::TempDir;

ShellRun run_cli(const std::string& args) { return run_shell(std::string(ALPHADECOMP_CLI) + " " + args); }

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream ss(text);
  std::string line;
  while (std::getline(ss, line)) out.push_back(line);
  return out;
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t p = text.find(what); p != std::string::npos; p = text.find(what, p + 1)) ++n;
  return n;
}

// A comb with `teeth` teeth of depths that vary with `seed`: 4 vertices a
// tooth, so a larger comb takes longer to decompose.
std::string comb(int teeth, int seed) {
  std::string wkt = "POLYGON((0 0," + std::to_string(teeth * 10) + " 0";
  for (int i = teeth - 1; i >= 0; --i) {
    const int x = i * 10, h = 40 + (i * 37 + seed * 11) % 60;
    wkt += "," + std::to_string(x + 10) + " " + std::to_string(h);
    if (i > 0) {
      wkt += "," + std::to_string(x + 5) + " " + std::to_string(h) + "," + std::to_string(x + 5) + " 20," +
             std::to_string(x) + " 20";
    } else {
      wkt += "," + std::to_string(x) + " " + std::to_string(h);
    }
  }
  return wkt + ",0 0))";
}

// Two classes of small shapes: a-1, a-2 and b-1, b-2.
fs::path small_inputs(const fs::path& dir) {
  fs::create_directories(dir / "in");
  std::ofstream(dir / "in" / "a-1.wkt") << comb(3, 1);
  std::ofstream(dir / "in" / "a-2.wkt") << comb(4, 2);
  std::ofstream(dir / "in" / "b-1.wkt") << "POLYGON ((0 0, 10 0, 10 3, 3 3, 3 10, 0 10, 0 0))";
  std::ofstream(dir / "in" / "b-2.wkt") << comb(5, 3);
  return dir / "in";
}

std::string chromium() {
  for (const char* p : {"/usr/bin/chromium", "/usr/bin/chromium-browser"}) {
    if (fs::exists(p)) return p;
  }
  return "";
}

// The DOM after Chromium has loaded the page from disk, with networking off.
std::string dump_dom(const std::string& browser, const fs::path& page, const fs::path& profile) {
  const ShellRun r = run_shell("timeout 180 " + browser +
                          " --headless --no-sandbox --disable-gpu --disable-quic --no-first-run"
                          " --disable-background-networking --disable-component-update --disable-sync"
                          " --user-data-dir=" + profile.string() + " --virtual-time-budget=3000 --dump-dom file://" +
                          fs::absolute(page).string() + " 2>/dev/null");
  EXPECT_EQ(r.code, 0) << r.out.substr(0, 2000);
  return r.out;
}

// Each element <tag class="cls"...>...</tag> of the DOM, as text.
std::vector<std::string> elements(const std::string& dom, const std::string& tag, const std::string& cls) {
  std::vector<std::string> out;
  const std::string open = "<" + tag + " class=\"" + cls + "\"", close = "</" + tag + ">";
  for (std::size_t p = dom.find(open); p != std::string::npos; p = dom.find(open, p + 1)) {
    const std::size_t e = dom.find(close, p);
    if (e == std::string::npos) break;
    out.push_back(dom.substr(p, e + close.size() - p));
  }
  return out;
}

std::string attribute(const std::string& element, const std::string& name) {
  const std::regex re(name + "=\"([^\"]*)\"");
  std::smatch m;
  return std::regex_search(element, m, re) ? m[1].str() : "";
}

}  // namespace

TEST(BatchBrowser, GalleryTilesRenderInHeadlessChromium) {
  const std::string browser = chromium();
  if (browser.empty()) GTEST_SKIP() << "chromium not found (scripts/install-deps.sh installs it)";
  TempDir t;
  const fs::path in = small_inputs(t.path());
  const fs::path out = t.path() / "out";
  const ShellRun r = run_cli("batch " + in.string() + " -o " + out.string() + " --jobs 2");
  ASSERT_EQ(r.code, 0) << r.out;
  const std::string dom = dump_dom(browser, out / "index.html", t.path() / "profile");
  ASSERT_NE(dom.find("</html>"), std::string::npos) << dom.substr(0, 2000);

  const std::vector<std::string> tiles = elements(dom, "figure", "tile");
  EXPECT_EQ(tiles.size(), 4u) << dom.substr(0, 4000);
  const std::regex count_text("[0-9]+ components"), time_text("[0-9.]+ ms");
  for (const std::string& tile : tiles) {
    SCOPED_TRACE(tile.substr(0, 300));
    EXPECT_TRUE(tile.find("<img") != std::string::npos || tile.find("<svg") != std::string::npos);
    const std::string src = attribute(tile.substr(tile.find("<img")), "src");
    ASSERT_FALSE(src.empty());
    EXPECT_EQ(src.find("://"), std::string::npos) << "pictures are relative paths";
    EXPECT_TRUE(fs::exists(out / src)) << src;
    const std::string caption = tile.substr(tile.find("<figcaption"));
    EXPECT_TRUE(std::regex_search(caption, count_text));
    EXPECT_TRUE(std::regex_search(caption, time_text));
  }
  // Classes "a" and "b", each with its summary under the header.
  EXPECT_EQ(elements(dom, "section", "group").size(), 2u);
  const std::vector<std::string> summaries = elements(dom, "p", "summary");
  ASSERT_EQ(summaries.size(), 2u);
  for (const std::string& s : summaries) {
    EXPECT_NE(s.find("2 shapes; components mean"), std::string::npos) << s;
    EXPECT_NE(s.find("mean time"), std::string::npos) << s;
  }
}

TEST(BatchBrowser, ComparisonPageRendersBothMethodsSideBySide) {
  const std::string browser = chromium();
  if (browser.empty()) GTEST_SKIP() << "chromium not found (scripts/install-deps.sh installs it)";
  TempDir t;
  const fs::path in = small_inputs(t.path());
  const fs::path out = t.path() / "out";
  const ShellRun r = run_cli("batch " + in.string() + " -o " + out.string() + " --jobs 2 --compare acd");
  ASSERT_EQ(r.code, 0) << r.out;
  const std::string dom = dump_dom(browser, out / "index.html", t.path() / "profile");
  const std::vector<std::string> rows = elements(dom, "tr", "shape");
  ASSERT_EQ(rows.size(), 4u) << dom.substr(0, 4000);
  for (const std::string& row : rows) {
    SCOPED_TRACE(row.substr(0, 300));
    const std::size_t alpha = row.find("src=\"alpha/svg/"), acd = row.find("src=\"acd/svg/");
    ASSERT_NE(alpha, std::string::npos);
    ASSERT_NE(acd, std::string::npos);
    EXPECT_LT(alpha, acd);
    EXPECT_EQ(count(row, " components, "), 2u);
    EXPECT_TRUE(fs::exists(out / attribute(row.substr(alpha), "src")));
    EXPECT_TRUE(fs::exists(out / attribute(row.substr(acd), "src")));
  }
  EXPECT_EQ(elements(dom, "tr", "summary").size(), 2u);
  // Each method's own batch is complete in its folder.
  for (const char* m : {"alpha", "acd"}) {
    EXPECT_EQ(lines_of(slurp(out / m / "results.jsonl")).size(), 4u) << m;
    EXPECT_TRUE(fs::exists(out / m / "index.html")) << m;
  }
  const json acd_first = json::parse(lines_of(slurp(out / "acd" / "results.jsonl")).at(0));
  EXPECT_EQ(acd_first["params"]["method"], "acd");
}

TEST(BatchCli, CompareRejectsTheSameMethodTwice) {
  TempDir t;
  const fs::path in = small_inputs(t.path());
  const ShellRun r = run_cli("batch " + in.string() + " -o " + (t.path() / "out").string() + " --compare alpha");
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("--compare"), std::string::npos) << r.out;
}

// batch takes decompose's --tau, --solver and --max-cuts (options of the paper's cut rule), and
// passes them to every shape.
TEST(BatchCli, CutOptionsReachEveryShape) {
  TempDir t;
  const fs::path in = small_inputs(t.path()), out = t.path() / "out";
  const ShellRun r = run_cli("batch " + in.string() + " -o " + out.string() +
                             " --jobs 1 --no-svg --preset paper --solver exact --max-cuts 1 --tau 0.04");
  ASSERT_EQ(r.code, 0) << r.out;
  const auto lines = lines_of(slurp(out / "results.jsonl"));
  ASSERT_EQ(lines.size(), 4u);
  for (const std::string& line : lines) {
    const json j = json::parse(line);
    EXPECT_EQ(j["params"]["solver"], "exact") << line.substr(0, 200);
    EXPECT_DOUBLE_EQ(j["params"]["tau"].get<double>(), 0.04);
    EXPECT_LE(j["cuts"].size(), 1u) << j["input"];
  }
  const ShellRun bad = run_cli("batch " + in.string() + " -o " + (t.path() / "bad").string() + " --max-cuts -2");
  EXPECT_EQ(bad.code, 2) << bad.out;
}

TEST(BatchCli, CtrlCLeavesCompleteValidFiles) {
  TempDir t;
  // Enough work for several seconds on one job, so the signal lands mid-way.
  const int shapes = 400;
  fs::create_directories(t.path() / "in");
  for (int i = 1; i <= shapes; ++i) {
    std::ofstream(t.path() / "in" / ("comb-" + std::to_string(i) + ".wkt")) << comb(60 + i % 40, i);
  }
  const fs::path out = t.path() / "out";
  const std::string cli = ALPHADECOMP_CLI;
  const std::string in = (t.path() / "in").string();
  const std::string err = (t.path() / "stderr.txt").string();
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    if (FILE* f = std::freopen(err.c_str(), "w", stderr); f == nullptr) _exit(127);
    execl(cli.c_str(), cli.c_str(), "batch", in.c_str(), "-o", out.c_str(), "--jobs", "1", "--no-svg",
          static_cast<char*>(nullptr));
    _exit(127);
  }
  // Wait until some shapes are written, then interrupt.
  const fs::path partial = out / "results.jsonl.partial";
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  bool started = false;
  while (std::chrono::steady_clock::now() < deadline) {
    if (fs::exists(partial) && lines_of(slurp(partial)).size() >= 5) {
      started = true;
      break;
    }
    int status = 0;
    if (waitpid(pid, &status, WNOHANG) == pid) FAIL() << "batch ended before it was interrupted: " << slurp(err);
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  ASSERT_EQ(kill(pid, SIGINT), 0);
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(started) << "no shape finished within two minutes";

  // Exit code 130 (128 + SIGINT), as docs/formats.md says, after a message.
  ASSERT_TRUE(WIFEXITED(status)) << "killed by signal " << (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
  EXPECT_EQ(WEXITSTATUS(status), 130) << slurp(err);
  EXPECT_NE(slurp(err).find("interrupted after"), std::string::npos) << slurp(err);

  // results.jsonl: only complete lines, each valid JSON, in input order.
  const std::string results = slurp(out / "results.jsonl");
  ASSERT_FALSE(results.empty());
  EXPECT_EQ(results.back(), '\n');
  const std::vector<std::string> rows = lines_of(results);
  EXPECT_GE(rows.size(), 5u);
  EXPECT_LT(rows.size(), static_cast<std::size_t>(shapes)) << "the batch was not interrupted";
  std::vector<std::string> names;
  for (const std::string& line : rows) {
    json j;
    ASSERT_NO_THROW(j = json::parse(line)) << line.substr(0, 200);
    ASSERT_TRUE(j.contains("input"));
    EXPECT_FALSE(j.contains("error")) << line.substr(0, 200);
    names.push_back(fs::path(j["input"].get<std::string>()).stem().string());
  }
  // expand_inputs sorts a folder by name: comb-1, comb-10, comb-100, ...
  std::vector<std::string> sorted;
  for (const fs::path& e : alphadecomp::testing::entries_in(t.path() / "in")) sorted.push_back(e.stem().string());
  std::sort(sorted.begin(), sorted.end());
  for (std::size_t i = 0; i < names.size(); ++i) EXPECT_EQ(names[i], sorted[i]) << i;

  // summary.csv: a header and one complete row per line of results.jsonl, same order.
  const std::string csv = slurp(out / "summary.csv");
  ASSERT_FALSE(csv.empty());
  EXPECT_EQ(csv.back(), '\n');
  const std::vector<std::string> csv_rows = lines_of(csv);
  ASSERT_EQ(csv_rows.size(), rows.size() + 1);
  const std::size_t columns = count(csv_rows[0], ",") + 1;
  for (std::size_t i = 1; i < csv_rows.size(); ++i) {
    EXPECT_EQ(count(csv_rows[i], ",") + 1, columns) << csv_rows[i];
    EXPECT_EQ(csv_rows[i].substr(0, csv_rows[i].find(',')), names[i - 1]);
    const json j = json::parse(rows[i - 1]);
    EXPECT_NE(csv_rows[i].find("," + std::to_string(j["components"].size()) + ","), std::string::npos)
        << csv_rows[i];
  }

  // index.html: complete, one tile per delivered shape.
  const std::string page = slurp(out / "index.html");
  ASSERT_GE(page.size(), 8u);
  EXPECT_EQ(page.substr(page.size() - 8), "</html>\n");
  EXPECT_EQ(count(page, "<figure class=\"tile\">"), rows.size());

  // No temporary files anywhere.
  for (const fs::path& e : alphadecomp::testing::entries_under(out)) {
    const std::string name = e.filename().string();
    EXPECT_EQ(name.find(".partial"), std::string::npos) << e;
    EXPECT_EQ(name.find(".tmp-"), std::string::npos) << e;
  }
}
