#include <gtest/gtest.h>

#include "alphadecomp/eval.hpp"
#include "test_util.hpp"

using namespace alphadecomp;

TEST(EvalMetrics, IdenticalSegmentationsAgreeFully) {
  const std::vector<int> a{0, 0, 1, 2};
  const SegmentScores s = compare_segmentations(a, {5, 5, 7, 9}, {1, 1, 1, 1});
  EXPECT_DOUBLE_EQ(s.rand_index, 1);
  EXPECT_DOUBLE_EQ(s.gce, 0);
  EXPECT_DOUBLE_EQ(s.lce, 0);
  EXPECT_DOUBLE_EQ(s.part_diff, 0);
}

TEST(EvalMetrics, OnePartAgainstEqualHalvesAndQuarters) {
  // Two points fall in the same of k equal parts with probability 1/k.
  const SegmentScores s = compare_segmentations({0, 0, 0, 0}, {0, 1, 2, 3}, {1, 1, 1, 1});
  EXPECT_DOUBLE_EQ(s.rand_index, 0.25);
  EXPECT_DOUBLE_EQ(s.gce, 0);  // one refines the other
  EXPECT_DOUBLE_EQ(s.part_diff, 3);
}

TEST(EvalMetrics, CrossingHalvesAreAreaWeighted) {
  // a splits {0,1}|{2,3}, b splits {0,2}|{1,3}: every point loses half its region both ways.
  const SegmentScores s = compare_segmentations({0, 0, 1, 1}, {0, 1, 0, 1}, {1, 1, 1, 1});
  EXPECT_DOUBLE_EQ(s.rand_index, 0.5);
  EXPECT_DOUBLE_EQ(s.gce, 0.5);
  EXPECT_DOUBLE_EQ(s.lce, 0.5);
  // Weighting by area: the big triangle dominates.
  const SegmentScores w = compare_segmentations({0, 1}, {0, 0}, {3, 1});
  EXPECT_DOUBLE_EQ(w.rand_index, 1 - 2 * 3.0 / 16);
}

TEST(EvalRegions, SameLabelSplitIntoConnectedRegions) {
  // A strip of three triangles; the two ends share a label but do not touch.
  const std::vector<Triangle> t{{{0, 1, 2}}, {{1, 3, 2}}, {{2, 3, 4}}};
  EXPECT_EQ(label_regions({0, 1, 0}, t), (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(label_regions({0, 0, 1}, t), (std::vector<int>{0, 0, 1}));
}

TEST(EvalDataset, MissingFolderIsAnInputError) {
  ALPHADECOMP_REQUIRE_DATA("shape-structure");
  EXPECT_THROW(evaluate_dataset((data_path_ / "missing").string(), {}), InputError);
}

// The whole evaluation on a small linked subset of the human decompositions,
// with the dataset's malformed deer-2 annotation file among them: the other
// shapes are scored, the bad one is listed, and the scores are sane.
TEST(EvalDataset, ScoresASubsetAndReportsTheMalformedFile) {
  ALPHADECOMP_REQUIRE_DATA("shape-structure");
  const alphadecomp::testing::TempDir dir("eval-subset");
  const std::vector<std::string> names{"beetle-1", "deer-2", "horse-1", "octopus-1"};
  for (const char* sub : {"Shapes", "Annotations", "Majority"}) {
    std::filesystem::create_directories(dir.path() / sub);
    for (const std::string& n : names) {
      const auto from = data_path_ / sub / (n + ".json");
      if (std::filesystem::exists(from)) std::filesystem::create_symlink(from, dir.path() / sub / (n + ".json"));
    }
  }
  EvalOptions o;
  o.methods = {Method::Alpha, Method::Acd};
  const EvalReport r = evaluate_dataset(dir.path().string(), o);
  ASSERT_EQ(r.shapes.size(), 3u);
  bool deer_listed = false;
  for (const std::string& p : r.problems) deer_listed = deer_listed || p.find("deer-2.json") != std::string::npos;
  EXPECT_TRUE(deer_listed);
  ASSERT_EQ(r.rows.size(), 5u);  // alpha, acd, one-part, majority, human
  for (const EvalRow& row : r.rows) {
    SCOPED_TRACE(row.name);
    EXPECT_EQ(row.shapes, 3);
    EXPECT_GE(row.scores.rand_index, 0);
    EXPECT_LE(row.scores.rand_index, 1);
    EXPECT_GE(row.scores.gce, 0);
    EXPECT_LE(row.scores.lce, row.scores.gce + 1e-12);  // LCE takes the better direction at each point
  }
  for (const EvalShape& s : r.shapes) {
    SCOPED_TRACE(s.name);
    ASSERT_EQ(s.parts.size(), 2u);
    EXPECT_GT(s.parts[0].size(), 1u);  // these three shapes have parts
  }
  // One part is what the humans never drew for these shapes: its part count is off.
  EXPECT_GT(r.rows[2].scores.part_diff, r.rows[0].scores.part_diff);
  EvalOptions two = o;
  two.jobs = 2;
  EXPECT_EQ(eval_json(r, false), eval_json(evaluate_dataset(dir.path().string(), two), false));
}
