// --preset on every subcommand that decomposes, and `eval` as a user drives it.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "test_util.hpp"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

using alphadecomp::testing::run_cli;
using alphadecomp::testing::slurp;
using alphadecomp::testing::TempDir;
using CliRun = alphadecomp::testing::ShellRun;

const char* kComb =
    "POLYGON ((0 0, 60 0, 60 40, 52 40, 52 10, 44 10, 44 40, 36 40, 36 10, 28 10, 28 40, 20 40, 20 10, 12 10, 12 40, "
    "4 40, 4 10, 0 10, 0 0))";

// The report alone: stderr (a note on options that do not apply) goes elsewhere.
json decompose(const fs::path& in, const std::string& options) {
  const CliRun r = alphadecomp::testing::run_shell("{ " + std::string(ALPHADECOMP_CLI) + " decompose " + in.string() +
                                                   " --no-timing " + options + " 2>/dev/null; }");
  EXPECT_EQ(r.code, 0) << r.out;
  return json::parse(r.out);
}

std::string eval_fixture() { return (alphadecomp::testing::test_data() / "eval").string(); }

}  // namespace

TEST(CliPreset, NaturalIsTheDefaultAndPaperNamesNoPreset) {
  TempDir t;
  const fs::path in = t.write("comb.wkt", kComb);
  const CliRun a = run_cli("decompose " + in.string() + " --no-timing");
  const CliRun b = run_cli("decompose " + in.string() + " --no-timing --preset natural");
  ASSERT_EQ(a.code, 0) << a.out;
  EXPECT_EQ(a.out, b.out);
  EXPECT_EQ(json::parse(a.out)["params"]["preset"], "natural");
  const CliRun paper = run_cli("decompose " + in.string() + " --no-timing --preset paper");
  ASSERT_EQ(paper.code, 0) << paper.out;
  EXPECT_FALSE(json::parse(paper.out)["params"].contains("preset"));
}

TEST(CliPreset, NaturalIsNamedInEveryReport) {
  TempDir t;
  const fs::path in = t.write("comb.wkt", kComb);
  EXPECT_EQ(decompose(in, "--preset natural")["params"]["preset"], "natural");
  const CliRun batch = run_cli("batch --stream --no-timing --preset natural < " + t.write("list.txt", in.string()).string());
  ASSERT_EQ(batch.code, 0) << batch.out;
  EXPECT_EQ(json::parse(batch.out)["params"]["preset"], "natural");
  const fs::path page = t.path() / "page.html";
  ASSERT_EQ(run_cli("explore " + in.string() + " --preset natural -o " + page.string()).code, 0);
  EXPECT_NE(slurp(page).find("\"preset\":\"natural\""), std::string::npos);
  ASSERT_EQ(run_cli("explore " + in.string() + " --preset paper -o " + page.string()).code, 0);
  EXPECT_EQ(slurp(page).find("\"preset\""), std::string::npos);
}

TEST(CliPreset, ExplicitOptionsOverrideThePreset) {
  TempDir t;
  const fs::path in = t.write("comb.wkt", kComb);
  for (const char* preset : {"paper", "natural"}) {
    SCOPED_TRACE(preset);
    const json p = decompose(in, std::string("--preset ") + preset +
                                     " --tau 0.3 --alpha-steps 3 --engine convolution --solver exact --max-cuts 5")["params"];
    EXPECT_EQ(p["tau"], 0.3);
    EXPECT_EQ(p["alpha_steps"], 3);
    EXPECT_EQ(p["alphas"].size(), 3u);
    EXPECT_EQ(p["engine"], "convolution");
    EXPECT_EQ(p["solver"], "exact");
    EXPECT_EQ(p["max_cuts"], 5);
    const json explicit_alphas = decompose(in, std::string("--preset ") + preset + " --alphas 0.1,0.5")["params"];
    EXPECT_EQ(explicit_alphas["alphas"], json::array({0.1, 0.5}));
    const json acd = decompose(in, std::string("--preset ") + preset + " --method acd --tau 0.2")["params"];
    EXPECT_EQ(acd["method"], "acd");
    EXPECT_EQ(acd["tau"], 0.2);
  }
  // An option given at its paper value is still the same report.
  EXPECT_EQ(decompose(in, "--tau 0.05 --alpha-min 0.05"), decompose(in, ""));
}

TEST(CliPreset, OptionsThatPartCutsIgnoreAreNamedInANote) {
  TempDir t;
  const fs::path in = t.write("comb.wkt", kComb);
  const std::string note = "note: --tau, --max-cuts have no effect on part cuts (--preset natural)";
  const CliRun natural = run_cli("decompose " + in.string() + " --no-timing --tau 0.3 --max-cuts 5 -o " +
                                 (t.path() / "n.json").string());
  EXPECT_EQ(natural.code, 0);
  EXPECT_NE(natural.out.find(note), std::string::npos) << natural.out;
  EXPECT_EQ(std::count(natural.out.begin(), natural.out.end(), '\n'), 1) << natural.out;
  // Where they apply (the paper's rule, or ACD's tau) there is no note.
  for (const char* quiet : {"--preset paper --tau 0.3 --max-cuts 5", "--method acd --tau 0.3",
                            "--min-strength 0.5"}) {
    const CliRun r = run_cli("decompose " + in.string() + " --no-timing -o " + (t.path() / "q.json").string() + " " + quiet);
    EXPECT_EQ(r.code, 0);
    EXPECT_EQ(r.out, "") << quiet;
  }
}

TEST(CliPreset, UnknownPresetIsBadUsage) {
  TempDir t;
  const fs::path in = t.write("comb.wkt", kComb);
  for (const char* sub : {"decompose", "explore", "batch"}) {
    const fs::path out = t.path() / (std::string(sub) + ".out");
    EXPECT_EQ(run_cli(std::string(sub) + " " + in.string() + " --preset people -o " + out.string()).code, 2) << sub;
    EXPECT_FALSE(fs::exists(out)) << sub;
  }
  EXPECT_EQ(run_cli("eval --dataset " + eval_fixture() + " --preset people -o " + (t.path() / "e.json").string()).code, 2);
}

TEST(CliEval, WritesGtEvalsLayoutCandidatesAndTheGallery) {
  TempDir t;
  const fs::path out = t.path() / "eval.json", page = t.path() / "eval.html", parts = t.path() / "parts";
  const CliRun r = run_cli("eval --dataset " + eval_fixture() + " --method alpha,acd --no-timing -o " + out.string() +
                           " --html " + page.string() + " --parts " + parts.string());
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("RI"), std::string::npos) << "the table on stderr";
  const auto j = nlohmann::ordered_json::parse(slurp(out));  // methods in the report's order
  EXPECT_EQ(j["tool"], "alphadecomp eval");
  EXPECT_FALSE(j.contains("seconds"));
  std::vector<std::string> labels;
  for (const auto& [k, v] : j["methods"].items()) labels.push_back(k);
  EXPECT_EQ(labels, (std::vector<std::string>{"paper", "natural", "acd", "one-part", "human", "majority"}));
  EXPECT_EQ(j["methods"]["paper"]["kind"], "decomposition");
  EXPECT_EQ(j["methods"]["natural"]["params"]["preset"], "natural");
  EXPECT_EQ(j["methods"]["one-part"]["kind"], "baseline");
  EXPECT_EQ(j["methods"]["paper"]["summary"]["n_shapes"], 3);
  EXPECT_TRUE(j["data_issues"].contains("malformed_annotation"));
  for (const char* label : {"paper", "natural", "acd"}) EXPECT_TRUE(fs::exists(parts / label / "comb-1.json")) << label;
  EXPECT_NE(slurp(page).find("sorted by natural's RI"), std::string::npos);
  // Options reach every preset; the baselines can be chosen.
  const CliRun tau = run_cli("eval --dataset " + eval_fixture() + " --preset natural --tau 0.4 --baseline human -o " +
                             out.string());
  ASSERT_EQ(tau.code, 0) << tau.out;
  const json k = json::parse(slurp(out));
  EXPECT_EQ(k["methods"]["natural"]["params"]["tau"], 0.4);
  EXPECT_EQ(k["methods"].size(), 2u);
}

TEST(CliEval, BadUsageExitsTwoAndWritesNothing) {
  TempDir t;
  const fs::path out = t.path() / "eval.json";
  EXPECT_EQ(run_cli("eval --dataset " + (t.path() / "none").string() + " -o " + out.string()).code, 2);
  EXPECT_EQ(run_cli("eval --dataset " + eval_fixture() + " --sort nobody -o " + out.string()).code, 2);
  EXPECT_EQ(run_cli("eval --dataset " + eval_fixture() + " --baseline people -o " + out.string()).code, 2);
  EXPECT_FALSE(fs::exists(out));
}
