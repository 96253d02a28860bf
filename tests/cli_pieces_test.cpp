// The command line on inputs of several disjoint pieces: every piece is
// decomposed and reported, nothing is dropped, and a one-piece input's report
// is unchanged.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>

#include "test_util.hpp"

using nlohmann::json;
using alphadecomp::testing::run_shell;
using alphadecomp::testing::ShellRun;

namespace {
ShellRun cli(const std::string& args) { return run_shell(std::string(ALPHADECOMP_CLI) + " " + args); }

std::string data(const std::string& name) { return (alphadecomp::testing::test_data() / name).string(); }

double ring_area(const json& ring) {
  double a = 0;
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const json& p = ring[i];
    const json& q = ring[(i + 1) % ring.size()];
    a += p[0].get<double>() * q[1].get<double>() - q[0].get<double>() * p[1].get<double>();
  }
  return std::abs(a) / 2;
}

double components_area(const json& j) {
  double a = 0;
  for (const json& c : j["components"]) {
    a += ring_area(c["outer"]);
    for (const json& h : c["holes"]) a -= ring_area(h);
  }
  return a;
}
}  // namespace

TEST(CliPieces, DecomposeReportsEveryPolygonOfAMultiPolygon) {
  const ShellRun r = cli("decompose --no-timing " + data("multi.wkt"));
  ASSERT_EQ(r.code, 0) << r.out;
  const json j = json::parse(r.out);
  ASSERT_TRUE(j.contains("pieces"));
  ASSERT_EQ(j["pieces"].size(), 2u);
  EXPECT_EQ(j["vertices"], 11);
  EXPECT_EQ(j["stats"]["components"], j["components"].size());
  EXPECT_NEAR(components_area(j), 15 + 2, 1e-9);  // the square with its hole, and the triangle
  std::size_t own = 0;
  for (const json& p : j["pieces"]) own += p["components"].get<std::size_t>();
  EXPECT_EQ(own, j["components"].size());
  for (const json& c : j["components"]) EXPECT_TRUE(c.contains("piece"));
  for (std::size_t i = 0; i < j["pocket_minima"].size(); ++i) EXPECT_EQ(j["pocket_minima"][i]["id"], i);
  // Each piece has its own D; the top level gives the whole input's.
  EXPECT_NEAR(j["pieces"][0]["diameter"].get<double>(), std::sqrt(32.0), 1e-9);
  EXPECT_GT(j["diameter"].get<double>(), j["pieces"][0]["diameter"].get<double>());
}

TEST(CliPieces, InfoFeaturesAndBridgesCoverEveryPiece) {
  const ShellRun info = cli("info " + data("multi.wkt"));
  ASSERT_EQ(info.code, 0) << info.out;
  const json i = json::parse(info.out);
  EXPECT_DOUBLE_EQ(i["area"].get<double>(), 17);
  EXPECT_EQ(i["pieces"].size(), 2u);
  const ShellRun features = cli("features " + data("multi.wkt"));
  ASSERT_EQ(features.code, 0) << features.out;
  EXPECT_EQ(json::parse(features.out)["pieces"].size(), 2u);
  const ShellRun bridges = cli("bridges --alpha 0.2 " + data("multi.wkt"));
  ASSERT_EQ(bridges.code, 0) << bridges.out;
  EXPECT_EQ(json::parse(bridges.out)["pieces"].size(), 2u);
}

TEST(CliPieces, ExploreRefusesSeveralPiecesByName) {
  const auto out = std::filesystem::temp_directory_path() / "cli_pieces_explore.html";
  std::filesystem::remove(out);
  const ShellRun r = cli("explore " + data("multi.wkt") + " -o " + out.string());
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("multi.wkt"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("2 disjoint pieces"), std::string::npos) << r.out;
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(CliPieces, OnePieceReportsHaveNoPieceFields) {
  const ShellRun r = cli("decompose --no-timing " + data("square.wkt"));
  ASSERT_EQ(r.code, 0) << r.out;
  const json j = json::parse(r.out);
  EXPECT_FALSE(j.contains("pieces"));
  EXPECT_FALSE(j.contains("left_out"));
  for (const json& c : j["components"]) EXPECT_FALSE(c.contains("piece"));
}

TEST(CliPieces, ALobeOnAPinchIsDecomposedWithTheBody) {
  const ShellRun r = cli("decompose --no-timing " + data("regress/shape_json_lobe_touching_the_body_at_a_vertex.json"));
  ASSERT_EQ(r.code, 0) << r.out;
  const json j = json::parse(r.out);
  EXPECT_FALSE(j.contains("pieces"));
  EXPECT_NEAR(components_area(j), 8.75, 1e-6);
}

TEST(CliPieces, AnImageSaysWhatItLeavesOut) {
  // Two foreground blobs: the larger is traced, the other is reported.
  const auto img = std::filesystem::temp_directory_path() / "cli_pieces_two_blobs.pgm";
  {
    std::ofstream out(img, std::ios::binary);
    out << "P2\n8 4\n255\n";
    const char* rows[] = {"11100000", "11100010", "11100000", "00000000"};
    for (const char* row : rows) {
      for (int x = 0; x < 8; ++x) out << (row[x] == '1' ? 255 : 0) << ' ';
      out << '\n';
    }
  }
  const ShellRun r = cli("decompose --no-timing " + img.string());
  ASSERT_EQ(r.code, 0) << r.out;
  const json j = json::parse(r.out);
  ASSERT_TRUE(j.contains("left_out")) << r.out;
  EXPECT_EQ(j["left_out"]["components"], 1);
  EXPECT_DOUBLE_EQ(j["left_out"]["area"].get<double>(), 1);
  const ShellRun info = cli("info " + img.string());
  EXPECT_EQ(json::parse(info.out)["left_out"]["components"], 1);
  std::filesystem::remove(img);
}

TEST(CliPieces, TimingsCoverTheLoadStages) {
  const ShellRun r = cli("decompose " + data("square_hole.geojson"));
  ASSERT_EQ(r.code, 0) << r.out;
  const json t = json::parse(r.out)["timing_ms"];
  for (const char* k : {"read", "trace", "normalize", "mec", "sources", "bridges_pockets", "cuts", "total"})
    EXPECT_TRUE(t.contains(k)) << k;
  EXPECT_GE(t["total"].get<double>(), t["read"].get<double>() + t["normalize"].get<double>() + t["mec"].get<double>() +
                                          t["sources"].get<double>() + t["bridges_pockets"].get<double>() +
                                          t["cuts"].get<double>());
}

// Coordinates near DBL_MAX were an internal error (exit 1) in every reader
// and in stream mode; a triangle at 1e130 had no diameter. Now a shape works
// when its areas and lengths fit a double, and is refused (exit 2, the file
// named) when they do not.
TEST(CliScale, HugeCoordinatesAreRefusedByNameInEveryReader) {
  const auto dir = std::filesystem::temp_directory_path() / "cli_scale";
  std::filesystem::create_directories(dir);
  const std::pair<std::string, std::string> files[] = {
      {"huge.wkt", "POLYGON ((-1.7e308 -1.7e308, 1.7e308 -1.7e308, 0 1.7e308, -1.7e308 -1.7e308))"},
      {"huge.geojson", R"({"type":"Polygon","coordinates":[[[-1.7e308,-1.7e308],[1.7e308,-1.7e308],[0,1.7e308],[-1.7e308,-1.7e308]]]})"},
      {"huge.poly", "1\n3 out\n-1.7e308 -1.7e308\n1.7e308 -1.7e308\n0 1.7e308\n1 2 3\n"},
      {"huge.json", R"({"points":[{"x":-1.7e308,"y":-1.7e308},{"x":1.7e308,"y":-1.7e308},{"x":0,"y":1.7e308}]})"},
  };
  for (const auto& [name, text] : files) {
    const auto path = dir / name;
    std::ofstream(path) << text << "\n";
    for (const char* command : {"info", "decompose"}) {
      const ShellRun r = cli(std::string(command) + " " + path.string());
      EXPECT_EQ(r.code, 2) << name << " " << command << ": " << r.out;
      EXPECT_NE(r.out.find(name), std::string::npos) << r.out;
      EXPECT_NE(r.out.find("1e150"), std::string::npos) << r.out;
    }
  }
  const ShellRun stream = run_shell("echo 'POLYGON ((0 0, 1e300 0, 0 1e300, 0 0))' | " + std::string(ALPHADECOMP_CLI) +
                                    " batch --stream --no-timing");
  EXPECT_EQ(stream.code, 2) << stream.out;
  EXPECT_NE(stream.out.find("1e150"), std::string::npos) << stream.out;
  std::filesystem::remove_all(dir);
}

TEST(CliScale, ATriangleAt1e130HasItsDiameter) {
  const ShellRun r = cli("info " + data("regress/wkt_triangle_at_1e130_has_a_diameter.wkt"));
  ASSERT_EQ(r.code, 0) << r.out;
  const json j = json::parse(r.out);
  ASSERT_TRUE(j["diameter"].is_number()) << r.out;
  EXPECT_NEAR(j["diameter"].get<double>() / 1e130, std::sqrt(2.0), 1e-6);
  const ShellRun d = cli("decompose --no-timing " + data("regress/wkt_triangle_at_1e130_has_a_diameter.wkt"));
  EXPECT_EQ(d.code, 0) << d.out;
}
