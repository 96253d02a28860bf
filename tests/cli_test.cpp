// The command line as a user drives it: exit codes, messages, schemas,
// determinism, and the batch runner's files.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "test_util.hpp"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

using alphadecomp::testing::slurp;
using alphadecomp::testing::TempDir;
using CliRun = alphadecomp::testing::ShellRun;

CliRun run_cli(const std::string& args) {
  return alphadecomp::testing::run_shell(std::string(ALPHADECOMP_CLI) + " " + args);
}

std::vector<json> json_lines(const std::string& text) {
  std::stringstream ss(text);
  std::string line;
  std::vector<json> rows;
  while (std::getline(ss, line)) rows.push_back(json::parse(line));
  return rows;
}

const char* kElbow = "POLYGON ((0 0, 10 0, 10 3, 3 3, 3 10, 0 10, 0 0))";
const char* kComb =
    "POLYGON ((0 0, 60 0, 60 40, 52 40, 52 10, 44 10, 44 40, 36 40, 36 10, 28 10, 28 40, 20 40, 20 10, 12 10, 12 40, "
    "4 40, 4 10, 0 10, 0 0))";

// A small JSON Schema checker for the keywords docs/schemas uses: type,
// required, properties, items, enum, minItems, maxItems and local $ref.
std::string validate(const json& v, const json& schema, const json& root, const std::string& where) {
  if (schema.contains("$ref")) {
    std::string ref = schema["$ref"].get<std::string>();
    json target = root;
    std::stringstream ss(ref.substr(2));
    std::string part;
    while (std::getline(ss, part, '/')) target = target[part];
    return validate(v, target, root, where);
  }
  if (schema.contains("type")) {
    std::vector<std::string> types;
    if (schema["type"].is_array()) {
      for (const auto& t : schema["type"]) types.push_back(t.get<std::string>());
    } else {
      types.push_back(schema["type"].get<std::string>());
    }
    bool ok = false;
    for (const auto& t : types) {
      ok = ok || (t == "object" && v.is_object()) || (t == "array" && v.is_array()) ||
           (t == "string" && v.is_string()) || (t == "number" && v.is_number()) ||
           (t == "integer" && v.is_number_integer()) || (t == "boolean" && v.is_boolean()) ||
           (t == "null" && v.is_null());
    }
    if (!ok) return where + ": wrong type, expected " + schema["type"].dump();
  }
  if (schema.contains("enum") && std::find(schema["enum"].begin(), schema["enum"].end(), v) == schema["enum"].end()) {
    return where + ": value " + v.dump() + " not in enum";
  }
  if (v.is_object()) {
    const json required = schema.contains("required") ? schema["required"] : json::array();
    for (const auto& key : required) {
      if (!v.contains(key.get<std::string>())) return where + ": missing " + key.get<std::string>();
    }
    const json properties = schema.contains("properties") ? schema["properties"] : json::object();
    for (const auto& [key, sub] : properties.items()) {
      if (v.contains(key)) {
        if (auto e = validate(v[key], sub, root, where + "." + key); !e.empty()) return e;
      }
    }
    if (schema.contains("additionalProperties")) {
      const json& extra = schema["additionalProperties"];
      for (const auto& [key, sub] : v.items()) {
        if (properties.contains(key)) continue;
        if (extra.is_boolean() && !extra.get<bool>()) return where + ": unexpected key " + key;
        if (extra.is_object())
          if (auto e = validate(sub, extra, root, where + "." + key); !e.empty()) return e;
      }
    }
  }
  if (v.is_array()) {
    if (schema.contains("minItems") && v.size() < schema["minItems"].get<std::size_t>()) return where + ": too few items";
    if (schema.contains("maxItems") && v.size() > schema["maxItems"].get<std::size_t>()) return where + ": too many items";
    if (schema.contains("items")) {
      for (std::size_t i = 0; i < v.size(); ++i) {
        if (auto e = validate(v[i], schema["items"], root, where + "[" + std::to_string(i) + "]"); !e.empty()) return e;
      }
    }
  }
  return "";
}

void expect_schema(const std::string& text, const std::string& schema_name) {
  const fs::path schema_path = fs::path(ALPHADECOMP_TEST_DATA).parent_path().parent_path() / "docs" / "schemas" / schema_name;
  const json schema = json::parse(slurp(schema_path));
  const json v = json::parse(text);
  EXPECT_EQ(validate(v, schema, schema, "$"), "") << text.substr(0, 400);
}

}  // namespace

TEST(Cli, EverySubcommandHasHelp) {
  for (const char* sub : {"info", "trace", "demo", "bridges", "features", "decompose", "batch"}) {
    const CliRun r = run_cli(std::string(sub) + " --help");
    EXPECT_EQ(r.code, 0) << sub;
    EXPECT_NE(r.out.find("Usage"), std::string::npos) << sub << ": " << r.out;
  }
}

TEST(Cli, BadUsageExitsWithTwo) {
  EXPECT_EQ(run_cli("").code, 2);
  EXPECT_EQ(run_cli("no-such-command").code, 2);
  EXPECT_EQ(run_cli("decompose").code, 2);
  TempDir t;
  const fs::path in = t.write("elbow.wkt", kElbow);
  EXPECT_EQ(run_cli("decompose " + in.string() + " --tau -1").code, 2);
  const CliRun r = run_cli("decompose " + in.string() + " --alphas 0.1,abc");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("'abc' is not a positive number"), std::string::npos) << r.out;
}

TEST(Cli, BadInputIsOneLineWithFileAndExitTwo) {
  TempDir t;
  const fs::path bad = t.write("broken.wkt", "POLYGON ((0 0, 1 0, 1 1)");
  const fs::path out = t.path() / "result.json";
  const CliRun r = run_cli("decompose " + bad.string() + " -o " + out.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;
  EXPECT_NE(r.out.find("broken.wkt"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(out)) << "a failed run must leave no output file";

  const fs::path flat = t.write("flat.wkt", "POLYGON ((0 0, 1 1, 2 2, 0 0))");
  const CliRun z = run_cli("info " + flat.string());
  EXPECT_EQ(z.code, 2);
  EXPECT_NE(z.out.find("flat.wkt"), std::string::npos) << z.out;
  EXPECT_NE(z.out.find("zero area"), std::string::npos) << z.out;

  const CliRun missing = run_cli("info " + (t.path() / "nothing.poly").string());
  EXPECT_EQ(missing.code, 2);
}

TEST(Cli, InfoMatchesSchema) {
  TempDir t;
  const fs::path in = t.write("elbow.wkt", kElbow);
  const CliRun r = run_cli("info " + in.string());
  ASSERT_EQ(r.code, 0) << r.out;
  expect_schema(r.out, "info.schema.json");
  const json j = json::parse(r.out);
  EXPECT_EQ(j["vertices"], 6);
  EXPECT_EQ(j["reflex_vertices"], 1);
  EXPECT_DOUBLE_EQ(j["area"].get<double>(), 51);
}

TEST(Cli, ReadsStandardInputWithFormat) {
  TempDir t;
  const fs::path in = t.write("elbow.wkt", kElbow);
  const CliRun r = run_cli("info - --format wkt < " + in.string());
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_EQ(json::parse(r.out)["vertices"], 6);
  EXPECT_EQ(run_cli("info - < " + in.string()).code, 2);
}

TEST(Cli, BridgesFeaturesAndDecomposeMatchTheirSchemas) {
  TempDir t;
  const fs::path in = t.write("comb.wkt", kComb);
  for (const char* engine : {"medial", "convolution"}) {
    const CliRun b = run_cli("bridges " + in.string() + " --alpha 0.1 --engine " + engine);
    ASSERT_EQ(b.code, 0) << b.out;
    expect_schema(b.out, "bridges.schema.json");
    EXPECT_GT(json::parse(b.out)["bridges"].size(), 0u);
  }
  const CliRun f = run_cli("features " + in.string() + " --svg " + (t.path() / "f.svg").string() + " --plot " +
                    (t.path() / "p.svg").string());
  ASSERT_EQ(f.code, 0) << f.out;
  expect_schema(f.out, "features.schema.json");
  EXPECT_NE(slurp(t.path() / "f.svg").find("<svg"), std::string::npos);
  EXPECT_NE(slurp(t.path() / "p.svg").find("class=\"bar\""), std::string::npos);

  const CliRun d = run_cli("decompose " + in.string() + " --check --svg " + (t.path() / "d.svg").string());
  ASSERT_EQ(d.code, 0) << d.out;
  expect_schema(d.out, "decompose.schema.json");
  const json j = json::parse(d.out);
  EXPECT_GE(j["components"].size(), 4u) << "a comb with 4 teeth";
  EXPECT_TRUE(j.contains("timing_ms"));
}

TEST(Cli, EvalMatchesItsSchema) {
  TempDir t;
  const fs::path out = t.path() / "eval.json";
  const std::string split = (fs::path(ALPHADECOMP_TEST_DATA) / "eval").string();
  const CliRun r = run_cli("eval --dataset " + split + " --method alpha,acd -o " + out.string());
  ASSERT_EQ(r.code, 0) << r.out;
  expect_schema(slurp(out), "eval.schema.json");
}

TEST(Cli, DecomposeIsByteIdenticalAcrossRuns) {
  TempDir t;
  const fs::path in = t.write("comb.wkt", kComb);
  const fs::path a = t.path() / "a.json", b = t.path() / "b.json";
  ASSERT_EQ(run_cli("decompose " + in.string() + " --no-timing -o " + a.string()).code, 0);
  ASSERT_EQ(run_cli("decompose " + in.string() + " --no-timing -o " + b.string()).code, 0);
  EXPECT_EQ(slurp(a), slurp(b));
  EXPECT_EQ(slurp(a).find("timing_ms"), std::string::npos);
}

TEST(Cli, ElbowGivesTwoComponentsWithEitherSolver) {
  TempDir t;
  const fs::path in = t.write("elbow.wkt", kElbow);
  for (const char* solver : {"dp", "exact"}) {
    const CliRun r = run_cli("decompose " + in.string() + " --check --preset paper --solver " + solver);
    ASSERT_EQ(r.code, 0) << r.out;
    EXPECT_EQ(json::parse(r.out)["components"].size(), 2u) << solver;
  }
}

TEST(Cli, DemoWritesOnePicturePerShape) {
  TempDir t;
  const CliRun r = run_cli("demo -o " + t.path().string());
  ASSERT_EQ(r.code, 0) << r.out;
  const std::string page = slurp(t.path() / "index.html");
  int svgs = 0;
  for (std::size_t p = page.find("<svg"); p != std::string::npos; p = page.find("<svg", p + 1)) ++svgs;
  EXPECT_GE(svgs, 8);
  EXPECT_TRUE(fs::exists(t.path() / "elbow.json"));
}

TEST(Cli, BatchResultsAreInInputOrderWhateverTheJobs) {
  TempDir t;
  fs::create_directories(t.path() / "in");
  std::ofstream(t.path() / "in" / "a-1.wkt") << kComb;
  std::ofstream(t.path() / "in" / "a-2.wkt") << kElbow;
  std::ofstream(t.path() / "in" / "b-1.wkt") << "POLYGON ((0 0, 1 0, 1 1)";  // unbalanced: fails
  std::ofstream(t.path() / "in" / "b-2.wkt") << kComb;
  const std::string in = (t.path() / "in").string();
  const CliRun one = run_cli("batch " + in + " -o " + (t.path() / "j1").string() + " --jobs 1 --no-timing");
  const CliRun two = run_cli("batch " + in + " -o " + (t.path() / "j2").string() + " --jobs 2 --no-timing");
  EXPECT_EQ(one.code, 2) << "one shape failed: " << one.out;
  EXPECT_EQ(two.code, 2) << two.out;
  const std::string r1 = slurp(t.path() / "j1" / "results.jsonl");
  EXPECT_EQ(r1, slurp(t.path() / "j2" / "results.jsonl"));
  std::stringstream lines(r1);
  std::string line;
  std::vector<json> rows;
  while (std::getline(lines, line)) rows.push_back(json::parse(line));
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_NE(rows[0]["input"].get<std::string>().find("a-1.wkt"), std::string::npos);
  EXPECT_TRUE(rows[2].contains("error"));
  expect_schema(rows[0].dump(), "decompose.schema.json");
  const std::string csv = slurp(t.path() / "j1" / "summary.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 5);
  EXPECT_TRUE(fs::exists(t.path() / "j1" / "svg" / "a-1.svg"));
  const std::string page = slurp(t.path() / "j1" / "index.html");
  EXPECT_NE(page.find("svg/a-1.svg"), std::string::npos);
  EXPECT_NE(page.find("failed"), std::string::npos);
  for (const fs::path& e : alphadecomp::testing::entries_in(t.path() / "j1")) {
    EXPECT_EQ(e.string().find(".partial"), std::string::npos) << e;
  }
}

TEST(Cli, BatchStreamsInlineGeometryAndPaths) {
  TempDir t;
  const fs::path elbow = t.write("elbow.wkt", kElbow);
  const fs::path lines = t.write("lines.txt", std::string(kComb) + "\n" + elbow.string() + "\n" +
                                                  R"({"type":"Polygon","coordinates":[[[0,0],[4,0],[4,4],[0,4],[0,0]]]})" + "\n");
  const CliRun r = run_cli("batch --stream --no-timing < " + lines.string());
  ASSERT_EQ(r.code, 0) << r.out;
  const std::vector<json> rows = json_lines(r.out);
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[1]["components"].size(), 2u);
  EXPECT_EQ(rows[2]["components"].size(), 1u);
}

TEST(Cli, BatchStreamReadsPathsThatStartLikeAWktKeywordAsPaths) {
  TempDir t;
  const fs::path named_polygon = t.write("polygon-1.wkt", kElbow);
  fs::create_directory(t.path() / "multipolygons");
  t.write("multipolygons/a.wkt", kComb);
  const fs::path with_blank = t.write("polygon (copy).wkt", kElbow);
  t.write("lines.txt", named_polygon.filename().string() + "\n" + "multipolygons/a.wkt\n" +
                                                  with_blank.filename().string() + "\n" + "polygon ((0 0, 4 0, 4 4, 0 0))\n");
  // Relative paths, as a user in the shapes' folder types them.
  const CliRun r = alphadecomp::testing::run_shell("cd '" + t.path().string() + "' && " + std::string(ALPHADECOMP_CLI) +
                                                   " batch --stream --no-timing < lines.txt");
  ASSERT_EQ(r.code, 0) << r.out;
  const std::vector<json> rows = json_lines(r.out);
  ASSERT_EQ(rows.size(), 4u);
  for (int i = 0; i < 3; ++i) EXPECT_FALSE(rows[i].contains("error")) << rows[i].dump();
  EXPECT_EQ(rows[0]["input"], "polygon-1.wkt");
  EXPECT_EQ(rows[1]["input"], "multipolygons/a.wkt");
  EXPECT_EQ(rows[2]["input"], "polygon (copy).wkt");
  EXPECT_EQ(rows[3]["input"], "line-4");
}

TEST(Cli, InfoOnEveryAcd2dPolygon) {
  ALPHADECOMP_REQUIRE_DATA("acd2d");
  int n = 0;
  for (const fs::path& f : alphadecomp::testing::files_under(data_path_, ".poly")) {
    const CliRun r = run_cli("info " + f.string());
    EXPECT_EQ(r.code, 0) << f << ": " << r.out;
    if (r.code == 0) expect_schema(r.out, "info.schema.json");
    ++n;
  }
  EXPECT_GE(n, 50);
}

TEST(Cli, InfoOnEveryMpeg7ImageInOneBatchOfProcesses) {
  ALPHADECOMP_REQUIRE_DATA("mpeg7");
  // One process per image would be slow; info reads a list through xargs.
  const CliRun r = CliRun{std::system(("ls " + data_path_.string() + "/*.gif | xargs -n 50 sh -c 'for f; do " +
                                 std::string(ALPHADECOMP_CLI) + " info \"$f\" >/dev/null || exit 255; done' _")
                                    .c_str()),
                    ""};
  EXPECT_EQ(r.code, 0);
}
