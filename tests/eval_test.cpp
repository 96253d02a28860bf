#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "eval/eval.hpp"
#include "test_util.hpp"

using namespace alphadecomp;

namespace {
const std::vector<double> kQuarter{0.25, 0.25, 0.25, 0.25};
std::filesystem::path fixture() { return alphadecomp::testing::test_data() / "eval"; }
}  // namespace

TEST(EvalMetrics, IdenticalPartitionsAgreeFully) {
  const PartitionScores s = compare_partitions({0, 0, 1, 2}, {0, 0, 1, 2}, kQuarter);
  EXPECT_NEAR(s.ri, 1, 1e-15);
  EXPECT_NEAR(s.gce, 0, 1e-15);
  EXPECT_NEAR(s.lce, 0, 1e-15);
}

TEST(EvalMetrics, OnePartAgainstQuartersRefines) {
  // Two points fall in the same of k equal parts with probability 1/k.
  const PartitionScores s = compare_partitions({0, 0, 0, 0}, {0, 1, 2, 3}, kQuarter);
  EXPECT_DOUBLE_EQ(s.ri, 0.25);
  EXPECT_NEAR(s.gce, 0, 1e-15);  // one refines the other
  EXPECT_NEAR(s.lce, 0, 1e-15);
}

TEST(EvalMetrics, CrossingHalvesAreAreaWeighted) {
  // {0,1}|{2,3} against {0,2}|{1,3}: every point loses half its region both ways.
  const PartitionScores s = compare_partitions({0, 0, 1, 1}, {0, 1, 0, 1}, kQuarter);
  EXPECT_DOUBLE_EQ(s.ri, 0.5);
  EXPECT_DOUBLE_EQ(s.gce, 0.5);
  EXPECT_DOUBLE_EQ(s.lce, 0.5);
  // The big element dominates: the pair disagrees with probability 2 * 3/4 * 1/4.
  const PartitionScores w = compare_partitions({0, 1}, {0, 0}, {0.75, 0.25});
  EXPECT_DOUBLE_EQ(w.ri, 1 - 2 * 0.75 * 0.25);
  EXPECT_THROW(compare_partitions({0, 1}, {0}, {0.5, 0.5}), InputError);
}

TEST(EvalMetrics, BigPartsCountOnePercentAndMore) {
  EXPECT_EQ(big_parts({0, 0, 1, 2}, {0.5, 0.49, 0.005, 0.005}), 1);
  EXPECT_EQ(big_parts({0, 1, 2}, {0.98, 0.01, 0.01}), 3);
}

TEST(EvalRegions, SameLabelSplitIntoConnectedRegions) {
  // A strip of three triangles; the two ends share a label but do not touch.
  const std::vector<Point> p{{0, 0}, {1, 0}, {0, 1}, {1, 1}, {0, 2}};
  const std::vector<Triangle> t{{{0, 1, 2}}, {{1, 3, 2}}, {{2, 3, 4}}};
  const std::vector<TriangleEdge> adj = triangle_adjacency(p, t);
  EXPECT_EQ(adj.size(), 2u);
  EXPECT_EQ(label_regions({0, 1, 0}, adj), (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(label_regions({0, 0, 1}, adj), (std::vector<int>{0, 0, 1}));
  EXPECT_EQ(label_regions({5, 5, 5}, adj), (std::vector<int>{0, 0, 0}));
}

TEST(EvalRegions, RepeatedOutlinePointsDoNotCutEdges) {
  // Point 3 repeats point 0 (a closed outline): the two triangles still share an edge.
  const std::vector<Point> p{{0, 0}, {1, 0}, {1, 1}, {0, 0}, {0, 1}};
  const std::vector<Triangle> t{{{0, 1, 2}}, {{3, 2, 4}}};
  EXPECT_EQ(triangle_adjacency(p, t), (std::vector<TriangleEdge>{{1, 0}}));  // in edge-slot order, as gt_eval
}

TEST(EvalAssign, CentroidsGoToTheirComponentAndMissesToTheNearest) {
  // The unit square in two halves; a centroid outside both goes to the nearer one.
  const Polygon left{{{0, 0}, {0.5, 0}, {0.5, 1}, {0, 1}}, {}};
  const Polygon right{{{0.5, 0}, {1, 0}, {1, 1}, {0.5, 1}}, {}};
  const Polygon dot{{{0, 0}, {0.1, 0}}, {}};  // fewer than 3 vertices: left out
  const std::vector<Point> c{{0.2, 0.5}, {0.8, 0.5}, {1.3, 0.5}};
  const TriangleAssignment a = assign_triangles(c, {0.4, 0.4, 0.2}, 1.0, {left, dot, right});
  EXPECT_EQ(a.parts, (std::vector<int>{0, 1, 1}));
  EXPECT_EQ(a.components, 2);
  EXPECT_EQ(a.misses, 1);
  EXPECT_DOUBLE_EQ(a.miss_area, 0.2);
  EXPECT_EQ(a.overlaps, 0);
  EXPECT_DOUBLE_EQ(a.area_ratio, 1.0);
  EXPECT_EQ(a.parts_hit, 2);
  // A hole keeps its centroid out of the component.
  const Polygon framed{{{0, 0}, {1, 0}, {1, 1}, {0, 1}}, {{{0.25, 0.25}, {0.25, 0.75}, {0.75, 0.75}, {0.75, 0.25}}}};
  const Polygon inner{{{0.25, 0.25}, {0.75, 0.25}, {0.75, 0.75}, {0.25, 0.75}}, {}};
  EXPECT_EQ(assign_triangles({{0.5, 0.5}, {0.1, 0.1}}, {0.5, 0.5}, 1.0, {framed, inner}).parts, (std::vector<int>{1, 0}));
  EXPECT_THROW(assign_triangles(c, {0.4, 0.4, 0.2}, 1.0, {dot}), InputError);
}

// The pairs must be numpy's: default_rng(0).integers(0, 2178, 6) is
// [1852, 1387, 1113, 587, 670, 89], then integers(1, 2178, 6) is
// [164, 36, 382, 1771, 1414, 1988] (numpy 1.24).
TEST(EvalHumanPairs, SampledPairsAreNumpysDefaultRng) {
  const AnnotatorPairs p = annotator_pairs(2178, 6);
  ASSERT_TRUE(p.sampled);
  const std::vector<std::pair<int, int>> expected{{1852, 2016}, {1387, 1423}, {1113, 1495},
                                                  {587, 180},   {670, 2084},  {89, 2077}};
  EXPECT_EQ(p.pairs, expected);
}

TEST(EvalHumanPairs, AllPairsUpToTheLimit) {
  const AnnotatorPairs p = annotator_pairs(4, 6);
  EXPECT_FALSE(p.sampled);
  EXPECT_EQ(p.pairs.size(), 6u);
  EXPECT_FALSE(annotator_pairs(2000, 0).sampled);  // 0: always exact
}

TEST(EvalFigures, AgainstAnnotatorsAndHumanLeaveOneOut) {
  const std::vector<std::vector<int>> h{{0, 0, 1, 1}, {0, 0, 0, 0}};
  const ShapeFigures f = score_against({0, 0, 1, 1}, 2, h, kQuarter);
  EXPECT_DOUBLE_EQ(f.ri, (1 + 0.5) / 2);
  EXPECT_DOUBLE_EQ(f.parts, 2);
  EXPECT_DOUBLE_EQ(f.human_parts, 1.5);
  EXPECT_DOUBLE_EQ(f.part_diff, 0.5);
  EXPECT_DOUBLE_EQ(f.abs_part_diff, 0.5);
  EXPECT_DOUBLE_EQ(f.human_parts_median, 1.5);
  EXPECT_DOUBLE_EQ(f.parts_big, 2);
  EXPECT_DOUBLE_EQ(f.human_parts_big, 1.5);
  const ShapeFigures hh = score_human(h, kQuarter, annotator_pairs(2, 20000));
  EXPECT_DOUBLE_EQ(hh.ri, 0.5);
  EXPECT_DOUBLE_EQ(hh.parts, 1.5);
  EXPECT_DOUBLE_EQ(hh.part_diff, 0);
  EXPECT_DOUBLE_EQ(hh.abs_part_diff, 1);
}

TEST(EvalClasses, NameBeforeTheNumberElseExtra) {
  EXPECT_EQ(shape_class("device0-7"), "device0");
  EXPECT_EQ(shape_class("a-b-12"), "a-b");
  EXPECT_EQ(shape_class("imageA12"), "extra");
  EXPECT_EQ(shape_class("dino"), "extra");
  EXPECT_EQ(shape_class("horse-"), "extra");
  EXPECT_EQ(shape_class("-3"), "");
}

TEST(EvalDataset, MissingFolderIsAnInputError) {
  EXPECT_THROW(evaluate_dataset((fixture() / "missing").string(), {}), InputError);
  EvalOptions o;
  o.baselines = {"people"};
  EXPECT_THROW(evaluate_dataset(fixture().string(), o), InputError);
}

// The fixture split: the malformed annotation file, the row of the wrong
// length, the missing majority file and the single annotator are each
// reported as gt_eval reports them, and the rest is scored.
TEST(EvalDataset, FixtureSplitReportsEachDefect) {
  EvalOptions o;
  o.methods = {{"paper", preset_options(Preset::Paper)}};
  const EvalReport r = evaluate_dataset(fixture().string(), o);
  EXPECT_EQ(r.listed, 4u);
  ASSERT_EQ(r.shapes.size(), 3u);
  EXPECT_EQ(r.shapes[0].name, "comb-1");
  ASSERT_EQ(r.issues.lists.count("malformed_annotation"), 1u);
  EXPECT_EQ(r.issues.lists.at("malformed_annotation").front().rfind("blob: ", 0), 0u);
  EXPECT_EQ(r.issues.lists.at("missing_majority"), std::vector<std::string>{"comb-2"});
  EXPECT_EQ(r.issues.by_shape.at("dropped_rows").at("comb-2"), "1 of 4 rows length != 10 triangles");
  const MethodReport* human = r.method("human");
  ASSERT_NE(human, nullptr);
  EXPECT_EQ(human->skipped.at("fewer_than_2_annotations"), std::vector<std::string>{"square-1"});
  EXPECT_EQ(r.method("majority")->skipped.at("no_usable_majority"), std::vector<std::string>{"comb-2"});
  const MethodReport* paper = r.method("paper");
  ASSERT_NE(paper, nullptr);
  EXPECT_EQ(paper->summary.n_shapes, 3);
  EXPECT_GT(paper->summary["parts"], 1);
  EXPECT_EQ(paper->summary.totals.at("misses_total"), 0);
  EXPECT_NEAR(paper->summary["area_ratio"], 1, 1e-6);  // snapped to the grid
  EXPECT_EQ(r.method("one-part")->summary["parts"], 1);
  // gt_eval's figures for the baselines on this split.
  EXPECT_NEAR(r.method("one-part")->summary["ri"], 0.6454, 5e-5);
  EXPECT_NEAR(human->summary["ri"], 0.7161, 5e-5);
  EXPECT_NEAR(r.method("majority")->summary["ri"], 0.8581, 5e-5);
  EXPECT_EQ(paper->per_class.size(), 2u);  // comb, square
}

TEST(EvalDataset, ReportDoesNotDependOnJobsAndWritesCandidates) {
  const alphadecomp::testing::TempDir dir("eval-parts");
  EvalOptions o;
  o.methods = {{"paper", preset_options(Preset::Paper)}, {"acd", Options{}}};
  o.methods[1].options.method = Method::Acd;
  o.parts_dir = (dir.path() / "parts").string();
  const EvalReport one = evaluate_dataset(fixture().string(), o);
  o.jobs = 3;
  o.parts_dir.clear();
  const EvalReport three = evaluate_dataset(fixture().string(), o);
  EXPECT_EQ(eval_json(one, false), eval_json(three, false));
  EXPECT_EQ(eval_html(one), eval_html(three));
  for (const char* label : {"paper", "acd"})
    for (const char* name : {"comb-1", "comb-2", "square-1"}) {
      const auto path = dir.path() / "parts" / label / (std::string(name) + ".json");
      ASSERT_TRUE(std::filesystem::exists(path)) << path;
      const auto doc = nlohmann::json::parse(alphadecomp::testing::slurp(path));
      EXPECT_FALSE(doc.at("components").empty());
      EXPECT_FALSE(doc.contains("timing_ms"));
    }
  const auto j = nlohmann::json::parse(eval_json(one, true));
  EXPECT_TRUE(j.contains("seconds"));
  EXPECT_EQ(j["methods"]["paper"]["params"]["preset"], "paper");
  EXPECT_EQ(j["methods"]["acd"]["params"]["method"], "acd");
  EXPECT_EQ(j["methods"]["human"]["per_shape"]["comb-1"]["pairs_sampled"], false);
  EXPECT_EQ(j["methods"]["paper"]["per_shape"]["comb-1"]["cls"], "comb");
}

// The gallery lists every scored shape once, worst RI first, and escapes
// every name.
TEST(EvalGallery, SortedByRiAndEscaped) {
  const alphadecomp::testing::TempDir dir("eval-gallery");
  for (const char* sub : {"Shapes", "Annotations", "Majority"}) {
    std::filesystem::create_directories(dir.path() / sub);
    for (const std::filesystem::path& e : alphadecomp::testing::entries_in(fixture() / sub))
      std::filesystem::copy(e, dir.path() / sub / e.filename());
  }
  const std::string hostile = "<img src=x onerror=alert(1)>&\"'-1";
  for (const char* sub : {"Shapes", "Annotations", "Majority"})
    std::filesystem::copy(fixture() / sub / "comb-1.json", dir.path() / sub / (hostile + ".json"));
  EvalOptions o;
  o.methods = {{"paper", preset_options(Preset::Paper)}, {"natural", preset_options(Preset::Natural)}};
  const EvalReport r = evaluate_dataset(dir.path().string(), o);
  ASSERT_EQ(r.shapes.size(), 4u);
  const std::string page = eval_html(r);
  EXPECT_EQ(page.find("<img"), std::string::npos);
  EXPECT_NE(page.find("&lt;img src=x onerror=alert(1)&gt;&amp;&quot;&#39;-1"), std::string::npos);
  std::vector<double> ris;
  for (std::size_t at = page.find("data-ri=\""); at != std::string::npos; at = page.find("data-ri=\"", at + 1))
    ris.push_back(std::stod(page.substr(at + 9)));
  ASSERT_EQ(ris.size(), 4u);
  EXPECT_TRUE(std::is_sorted(ris.begin(), ris.end()));
  EXPECT_NE(page.find("sorted by natural's RI"), std::string::npos);
  EXPECT_NE(eval_html(r, "paper").find("sorted by paper's RI"), std::string::npos);
  EXPECT_THROW(eval_html(r, "nobody"), InputError);
}

// The real split: every shape but the two with unusable annotations is scored.
TEST(EvalDataset, DevSplitScoresAllButTheDefectiveShapes) {
  ALPHADECOMP_REQUIRE_DATA("shape-structure");
  EvalOptions o;
  o.methods = {{"paper", preset_options(Preset::Paper)}};
  o.baselines = {"one-part", "majority"};
  o.jobs = 2;
  const EvalReport r = evaluate_dataset(data_path_.string(), o);
  const MethodReport* paper = r.method("paper");
  ASSERT_NE(paper, nullptr);
  EXPECT_EQ(paper->summary.n_shapes + 2, static_cast<int>(r.listed));
  EXPECT_TRUE(paper->skipped.empty());
  ASSERT_EQ(r.issues.lists.count("malformed_annotation"), 1u);
  EXPECT_EQ(r.issues.lists.at("malformed_annotation").front().rfind("deer-2: ", 0), 0u);
  EXPECT_GT(paper->summary["ri"], r.method("one-part")->summary["ri"]);
  EXPECT_LT(paper->summary["ri"], r.method("majority")->summary["ri"]);
}
