// The Steiner fallback of decompose(): a minimum whose reflex cone holds no
// vertex of P is cut to a point on an edge, and check() verifies the result
// against the original P. Then every shape of the paper's five MPEG-7 classes.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "alphadecomp/decompose.hpp"
#include "alphadecomp/features.hpp"
#include "alphadecomp/geometry.hpp"
#include "alphadecomp/cuts.hpp"
#include "alphadecomp/trace.hpp"
#include "decompose/steiner.hpp"
#include "test_util.hpp"

namespace alphadecomp {
namespace {

VertexRef vertex_at(const Shape& s, Point q) {
  for (std::size_t k = 0; k < s.polygon.boundary_count(); ++k) {
    const Ring& r = s.polygon.boundary(k);
    for (std::size_t i = 0; i < r.size(); ++i)
      if (r[i] == q) return {static_cast<int>(k), static_cast<int>(i)};
  }
  ADD_FAILURE() << "no vertex at (" << q.x << ", " << q.y << ")";
  return {};
}

// One minimum; the vertices in `pocket` are flagged as pocket vertices, so P~ leaves them out.
FeatureSet minimum_at(const Shape& s, Point at, double concavity, const std::vector<Point>& pocket = {}) {
  FeatureSet f;
  for (std::size_t k = 0; k < s.polygon.boundary_count(); ++k) f.in_pocket.emplace_back(s.polygon.boundary(k).size(), 0);
  for (Point q : pocket) {
    const VertexRef v = vertex_at(s, q);
    f.in_pocket[static_cast<std::size_t>(v.boundary)][static_cast<std::size_t>(v.index)] = 1;
  }
  Feature feature;
  feature.vertex = vertex_at(s, at);
  feature.point = at;
  feature.concavity = concavity;
  f.minima.push_back(feature);
  return f;
}

// An L-shaped band above the line x + y = 7. The reflex corner (5, 5) looks
// down-left at that one long edge: no vertex of P lies inside its cone. With
// the four far corners flagged as pocket vertices, P~ is the triangle at the
// notch: no candidate cut, and no repair (v's P~ neighbours are its own), so
// no vertex-to-vertex cut set resolves (5, 5).
const Ring kBand = {{8, -1}, {9, -1}, {9, 5}, {5, 5}, {5, 9}, {-1, 9}, {-1, 8}};
const std::vector<Point> kFarCorners = {{8, -1}, {9, -1}, {-1, 9}, {-1, 8}};

// The second fallback (hole2.poly's case, where no grid point is in the cone):
// two diagonals of P from the band's corner, one to each end of the long edge,
// split its 270-degree angle into 63, 143 and 63 degrees.
TEST(Steiner, TwoDiagonalsResolveWhenOneCutCannot) {
  const Shape s = normalize(Polygon{kBand, {}});
  const FeatureSet f = minimum_at(s, {5, 5}, 0.2, kFarCorners);
  const VertexRef v = vertex_at(s, {5, 5});
  const std::vector<Cut> set = detail::vertex_cut_set(s, f, v, {});
  ASSERT_EQ(set.size(), 2u);
  std::vector<Point> ends;
  for (const Cut& c : set) ends.push_back(c.from == v ? c.b : c.a);
  std::sort(ends.begin(), ends.end(), [](Point a, Point b) { return a.x < b.x; });
  EXPECT_EQ(ends, (std::vector<Point>{{-1, 8}, {8, -1}}));
  EXPECT_TRUE(resolves(s, v, set));
  EXPECT_FALSE(resolves(s, v, {set[0]}));
  EXPECT_FALSE(resolves(s, v, {set[1]}));
  // An obstacle across the whole band closes every diagonal from the corner.
  const std::vector<detail::Segment> wall = {{to_grid(s.grid, {9, -0.5}), to_grid(s.grid, {-0.5, 9})}};
  EXPECT_TRUE(detail::vertex_cut_set(s, f, v, wall).empty());
}

TEST(Steiner, CutsToTheNearestEdgePointWhenNoVertexIsInTheCone) {
  const Shape s = normalize(Polygon{kBand, {}});
  const FeatureSet f = minimum_at(s, {5, 5}, 0.2, kFarCorners);
  for (Solver solver : {Solver::DynamicProgram, Solver::Exact}) {
    DecomposeOptions o;
    o.solver = solver;
    const Decomposition d = decompose(s, f, o);
    ASSERT_EQ(d.cuts.size(), 1u);
    EXPECT_EQ(d.stats.steiner, 1);
    EXPECT_EQ(d.stats.unresolved, 0);
    EXPECT_EQ(d.components.size(), 2u);
    // The foot of the perpendicular from (5, 5) to x + y = 7.
    const Cut& c = d.cuts[0];
    const bool forward = c.a == Point{5, 5} && c.b == Point{3.5, 3.5};
    const bool backward = c.b == Point{5, 5} && c.a == Point{3.5, 3.5};
    EXPECT_TRUE(forward || backward);
    ASSERT_EQ(d.refined.outer.size(), kBand.size() + 1);
    const Point at_to = d.refined.outer[static_cast<std::size_t>(c.to.index)];
    EXPECT_EQ(at_to, c.b);
    EXPECT_GT(c.score, 0);
    EXPECT_EQ(check(s, f, d, o), "");
  }
}

TEST(Steiner, CheckRejectsARefinedPolygonThatIsNotP) {
  const Shape s = normalize(Polygon{kBand, {}});
  const FeatureSet f = minimum_at(s, {5, 5}, 0.2, kFarCorners);
  Decomposition d = decompose(s, f);
  ASSERT_FALSE(d.refined.outer.empty());
  ASSERT_EQ(check(s, f, d), "");
  Decomposition moved = d;
  for (Point& q : moved.refined.outer)
    if (q == Point{3.5, 3.5}) q = Point{3.5, 3.25};  // off the edge: P would change by a sliver
  EXPECT_NE(check(s, f, moved), "");
  Decomposition dropped = d;
  dropped.refined.outer.erase(dropped.refined.outer.begin());
  EXPECT_NE(check(s, f, dropped), "");
  // Without the refined polygon the cut names a vertex that P does not have.
  Decomposition plain = d;
  plain.refined = {};
  EXPECT_NE(check(s, f, plain), "");
}

TEST(Steiner, AFixedCapacityAddsNoSteinerCut) {
  const Shape s = normalize(Polygon{kBand, {}});
  const FeatureSet f = minimum_at(s, {5, 5}, 0.2, kFarCorners);
  DecomposeOptions o;
  o.max_cuts = 0;
  const Decomposition d = decompose(s, f, o);
  EXPECT_TRUE(d.cuts.empty());
  EXPECT_TRUE(d.refined.outer.empty());
  EXPECT_EQ(d.stats.unresolved, 1);
  EXPECT_EQ(check(s, f, d, o), "");
  o.max_cuts = -1;
  o.tau = 0.3;  // tolerable now
  EXPECT_TRUE(decompose(s, f, o).cuts.empty());
}

TEST(Steiner, AHoleEdgeCanTakeTheSteinerPoint) {
  // The same band as a hole's neighbour: the corner of a square hole looks at
  // the long outer edge below it.
  const Ring outer = {{0, 0}, {20, 0}, {20, 10}, {0, 10}};
  const Ring hole = {{6, 6}, {6, 8}, {14, 8}, {14, 6}};
  const Shape s = normalize(Polygon{outer, {hole}});
  const FeatureSet f = minimum_at(s, {6, 6}, 0.2);
  const Decomposition d = decompose(s, f);
  EXPECT_EQ(d.stats.unresolved, 0);
  EXPECT_EQ(check(s, f, d), "");
}

TEST(Steiner, IsDeterministic) {
  const Shape s = normalize(Polygon{kBand, {}});
  const FeatureSet f = minimum_at(s, {5, 5}, 0.2, kFarCorners);
  const Decomposition a = decompose(s, f);
  const Decomposition b = decompose(s, f);
  ASSERT_EQ(a.cuts.size(), b.cuts.size());
  for (std::size_t i = 0; i < a.cuts.size(); ++i) {
    EXPECT_EQ(a.cuts[i].a, b.cuts[i].a);
    EXPECT_EQ(a.cuts[i].b, b.cuts[i].b);
  }
  EXPECT_EQ(a.refined.outer, b.refined.outer);
}

// Every intolerable pocket minimum is resolved, on every shape of the
// paper's classes (Figs. 11-15), and check() accepts each decomposition.
TEST(SteinerData, PaperClassesResolveEveryIntolerableMinimum) {
  ALPHADECOMP_REQUIRE_DATA("mpeg7");
  int shapes = 0, steiner = 0, backups = 0;
  for (const char* cls : {"octopus", "dog", "horse", "fly", "beetle"}) {
    for (int i = 1;; ++i) {
      const auto file = data_path_ / (std::string(cls) + "-" + std::to_string(i) + ".gif");
      if (!std::filesystem::exists(file)) break;
      SCOPED_TRACE(file.filename().string());
      const Shape s = normalize(trace(read_image(file.string())));
      const FeatureSet f = features(s);
      const Decomposition d = decompose(s, f);
      EXPECT_EQ(d.stats.unresolved, 0);
      EXPECT_EQ(check(s, f, d), "");
      steiner += d.stats.steiner;
      backups += d.stats.backups;
      EXPECT_LE(d.stats.backups, d.stats.steiner + static_cast<int>(d.cuts.size()));
      ++shapes;
    }
  }
  EXPECT_EQ(shapes, 100);
  // Pixel corners make two-cut slivers common; the backup cut replaces some
  // (docs/algorithm.md, "One backup cut instead of a sliver").
  EXPECT_GT(backups, 0);
  RecordProperty("steiner_cuts", steiner);
  RecordProperty("backup_cuts", backups);
}

}  // namespace
}  // namespace alphadecomp
