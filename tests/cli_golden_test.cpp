// Golden files (tests/data/golden/): the exact JSON that `alphadecomp`
// writes without timings for each built-in demo shape, each regression input
// and each bad input, so that a change anywhere in the pipeline or the report
// that moves one byte of output shows up here, by name. Inputs that are
// refused keep their exit code and one-line message instead.
//
// After a change that is meant to move the output, rewrite the files with
//   ALPHADECOMP_UPDATE_GOLDEN=1 ctest --test-dir build -R Golden
// and review the diff of tests/data/golden/ like any other change.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "../fuzz/pipeline_bytes.hpp"
#include "alphadecomp/alphadecomp.hpp"
#include "alphadecomp/demo.hpp"
#include "test_util.hpp"

namespace alphadecomp {
namespace {

namespace fs = std::filesystem;
using testing::files_in;
using testing::slurp;
using testing::test_data;

fs::path golden_dir() { return test_data() / "golden"; }

bool updating() {
  const char* v = std::getenv("ALPHADECOMP_UPDATE_GOLDEN");
  return v != nullptr && std::string(v) == "1";
}

// Compares `actual` with the golden file, or rewrites it when updating. A
// missing golden file fails (it is written only on request), so that a new
// fixture cannot pass unrecorded.
void expect_golden(const fs::path& golden, const std::string& actual) {
  if (updating()) {
    fs::create_directories(golden.parent_path());
    std::ofstream(golden, std::ios::binary) << actual;
    return;
  }
  ASSERT_TRUE(fs::exists(golden)) << golden << " is missing; write it with ALPHADECOMP_UPDATE_GOLDEN=1";
  const std::string expected = slurp(golden);
  if (expected == actual) return;
  // The first differing line says where to look; the whole diff is one
  // `diff` away, so the files are not printed here.
  std::size_t at = 0, line = 1;
  while (at < expected.size() && at < actual.size() && expected[at] == actual[at])
    if (expected[at++] == '\n') ++line;
  const auto line_at = [&](const std::string& s) {
    const std::size_t from = s.rfind('\n', at == 0 ? 0 : at - 1);
    const std::size_t begin = from == std::string::npos ? 0 : from + 1;
    return s.substr(begin, s.find('\n', begin) - begin);
  };
  ADD_FAILURE() << golden << " differs at line " << line << ":\n  golden: " << line_at(expected)
                << "\n  actual: " << line_at(actual) << "\n(rewrite with ALPHADECOMP_UPDATE_GOLDEN=1 if intended)";
}

// What `alphadecomp decompose NAME --no-timing` writes, run inside the input's
// folder so that the report and messages name the file, not a path on this
// machine: the JSON on success, else "exit N" and the message.
struct CliOutput {
  bool refused = false;
  std::string text;
};

CliOutput decompose_output(const fs::path& input) {
  const testing::TempDir tmp("golden");
  const fs::path out = tmp.path() / "out.json", err = tmp.path() / "err.txt";
  const testing::ShellRun r =
      testing::run_shell("(cd '" + input.parent_path().string() + "' && " + ALPHADECOMP_CLI + " decompose '" +
                         input.filename().string() + "' --no-timing -o '" + out.string() + "' 2>'" + err.string() + "')");
  if (r.code == 0) return {false, slurp(out)};
  EXPECT_FALSE(fs::exists(out)) << input << ": an output file despite exit " << r.code;
  return {true, "exit " + std::to_string(r.code) + "\n" + slurp(err)};
}

// The golden file of an input is NAME.json when the input is accepted and
// NAME.error when it is refused; which of the two exists says what is expected.
CliOutput check_file(const std::string& group, const fs::path& input) {
  const CliOutput actual = decompose_output(input);
  const fs::path base = golden_dir() / group / input.filename();
  fs::path json = base, error = base;
  json += ".json";
  error += ".error";
  if (updating()) fs::remove(actual.refused ? json : error);
  else if (actual.refused && fs::exists(json)) ADD_FAILURE() << input << " is now refused: " << actual.text;
  else if (!actual.refused && fs::exists(error)) ADD_FAILURE() << input << " is now accepted";
  expect_golden(actual.refused ? error : json, actual.text);
  return actual;
}

// A .pipeline file is the fuzzer's byte code (fuzz/pipeline_bytes.hpp), which
// the CLI does not read: its shapes go through the library with the same
// report the CLI writes, one JSON document a shape, with the fuzzer's engine.
std::string pipeline_output(const fs::path& input) {
  const std::string text = slurp(input);
  const auto* bytes = reinterpret_cast<const std::uint8_t*>(text.data());
  Options options;
  options.features.engine = fuzz::engine_from_bytes(bytes, text.size());
  ReportOptions ro;
  ro.timing = false;
  std::string out;
  try {
    for (const Shape& shape : normalize_all(fuzz::polygon_from_bytes(bytes, text.size()))) {
      const Result r = decompose(shape, options);
      out += decomposition_json(input.filename().string(), shape, r.features, options, r.decomposition, r.timing, ro);
    }
  } catch (const InputError& e) {
    out += std::string("InputError: ") + e.what() + "\n";
  }
  return out;
}

std::vector<fs::path> inputs(const std::string& group) {
  std::vector<fs::path> out;
  for (const fs::path& f : files_in(test_data() / group))
    if (f.filename() != "README.md") out.push_back(f);
  return out;
}

std::string test_name(const fs::path& p) {
  std::string name = p.stem().string() + "_" + (p.has_extension() ? p.extension().string().substr(1) : "none");
  for (char& ch : name)
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  return name;
}

// ------------------------------------------------------------------ demo shapes

// `alphadecomp demo` once, into a folder kept for the whole suite.
const fs::path& demo_output() {
  static const fs::path dir = [] {
    const fs::path d = fs::temp_directory_path() / ("alphadecomp-golden-demo-" + std::to_string(::getpid()));
    fs::remove_all(d);
    const testing::ShellRun r = testing::run_cli("demo -o '" + d.string() + "'");
    EXPECT_EQ(r.code, 0) << r.out;
    return d;
  }();
  return dir;
}

struct DemoCleanup : ::testing::Environment {
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(fs::temp_directory_path() / ("alphadecomp-golden-demo-" + std::to_string(::getpid())), ec);
  }
};
[[maybe_unused]] const auto* const demo_cleanup = ::testing::AddGlobalTestEnvironment(new DemoCleanup);

std::vector<std::string> demo_names() {
  std::vector<std::string> names;
  for (const DemoShape& d : demo_shapes()) names.push_back(d.name);
  return names;
}

class GoldenDemo : public ::testing::TestWithParam<std::string> {};

TEST_P(GoldenDemo, DecompositionJson) {
  const std::string name = GetParam();
  expect_golden(golden_dir() / "demo" / (name + ".json"), slurp(demo_output() / (name + ".json")));
}

INSTANTIATE_TEST_SUITE_P(Shape, GoldenDemo, ::testing::ValuesIn(demo_names()),
                         [](const ::testing::TestParamInfo<std::string>& info) { return info.param; });

// ------------------------------------------------------------------ regression inputs

class GoldenRegress : public ::testing::TestWithParam<fs::path> {};

TEST_P(GoldenRegress, DecomposeOutput) {
  const fs::path& input = GetParam();
  if (input.extension() == ".pipeline") {
    fs::path golden = golden_dir() / "regress" / input.filename();
    golden += ".json";
    expect_golden(golden, pipeline_output(input));
  } else {
    check_file("regress", input);
  }
}

INSTANTIATE_TEST_SUITE_P(File, GoldenRegress, ::testing::ValuesIn(inputs("regress")),
                         [](const ::testing::TestParamInfo<fs::path>& info) { return test_name(info.param); });

// ------------------------------------------------------------------ explorer pages

// The explorer's whole page (the embedded HTML/JS and the data) for a few
// small inputs of tests/data, so that a change of the page or of what it is
// given shows up byte for byte.
class GoldenExplore : public ::testing::TestWithParam<std::string> {};

TEST_P(GoldenExplore, Page) {
  const fs::path input = test_data() / GetParam();
  const testing::TempDir tmp("golden-explore");
  const fs::path out = tmp.path() / "page.html";
  const testing::ShellRun r = testing::run_shell("(cd '" + input.parent_path().string() + "' && " + ALPHADECOMP_CLI +
                                                 " explore '" + input.filename().string() + "' -o '" + out.string() + "')");
  ASSERT_EQ(r.code, 0) << r.out;
  fs::path golden = golden_dir() / "explore" / input.filename();
  golden += ".html";
  expect_golden(golden, slurp(out));
}

INSTANTIATE_TEST_SUITE_P(File, GoldenExplore, ::testing::Values("crlf.poly", "square_hole.geojson"),
                         [](const ::testing::TestParamInfo<std::string>& info) { return test_name(info.param); });

// ------------------------------------------------------------------ bad inputs

class GoldenBad : public ::testing::TestWithParam<fs::path> {};

TEST_P(GoldenBad, RefusedWithMessage) {
  const fs::path& input = GetParam();
  const CliOutput actual = check_file("bad", input);
  EXPECT_EQ(actual.text.rfind("exit 2\n", 0), 0u) << actual.text;
}

INSTANTIATE_TEST_SUITE_P(File, GoldenBad, ::testing::ValuesIn(inputs("bad")),
                         [](const ::testing::TestParamInfo<fs::path>& info) { return test_name(info.param); });

// Every golden file belongs to an input that still exists: a renamed or
// removed fixture must take its golden file with it.
TEST(GoldenFiles, EachHasItsInput) {
  if (updating()) GTEST_SKIP() << "rewriting the golden files";
  ASSERT_TRUE(fs::is_directory(golden_dir())) << golden_dir();
  std::size_t count = 0;
  for (const fs::path& g : testing::files_under(golden_dir())) {
    ++count;
    const std::string group = g.parent_path().filename().string();
    const fs::path input = g.stem();  // NAME.EXT of NAME.EXT.json / .error
    if (group == "explore") {
      EXPECT_TRUE(fs::exists(test_data() / input)) << g << " has no input " << test_data() / input;
    } else if (group == "demo") {
      const auto names = demo_names();
      EXPECT_NE(std::find(names.begin(), names.end(), input.string()), names.end()) << g;
    } else {
      EXPECT_TRUE(fs::exists(test_data() / group / input)) << g << " has no input " << test_data() / group / input;
    }
  }
  EXPECT_GE(count, demo_names().size() + inputs("regress").size() + inputs("bad").size() + 2);
}

}  // namespace
}  // namespace alphadecomp
