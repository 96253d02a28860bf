// split() and canonicalize(): P cut along diagonals into polygons with holes.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <random>

#include "alphadecomp/decompose.hpp"
#include "alphadecomp/errors.hpp"
#include "alphadecomp/io.hpp"
#include "split_helpers.hpp"
#include "test_util.hpp"

using namespace alphadecomp;
using namespace alphadecomp::testing;

namespace {

double total_area(const std::vector<Polygon>& comps) {
  double a = 0;
  for (const Polygon& c : comps) a += area(c);
  return a;
}

bool convex_at(const Ring& r, Point v) {
  const std::size_t n = r.size();
  for (std::size_t i = 0; i < n; ++i) {
    if (r[i] == v && orient(r[(i + n - 1) % n], v, r[(i + 1) % n]) <= 0) return false;
  }
  return true;
}

}  // namespace

TEST(Split, NoCutsGivesP) {
  const Shape s = shape_of(box(0, 0, 6, 6), {box(2, 2, 4, 4)});
  const auto comps = split(s.polygon, {});
  ASSERT_EQ(comps.size(), 1u);
  EXPECT_EQ(comps[0].outer, s.polygon.outer);
  EXPECT_EQ(comps[0].holes, s.polygon.holes);
}

TEST(Split, SquareByOneDiagonal) {
  const Shape s = shape_of(box(0, 0, 4, 4));
  const auto comps = split(s.polygon, {cut_between(s, {4, 0}, {0, 4})});
  ASSERT_EQ(comps.size(), 2u);
  EXPECT_EQ(comps[0].outer, (Ring{{0, 0}, {4, 0}, {0, 4}}));
  EXPECT_EQ(comps[1].outer, (Ring{{0, 4}, {4, 0}, {4, 4}}));
  EXPECT_TRUE(comps[0].holes.empty());
  EXPECT_TRUE(comps[1].holes.empty());
  EXPECT_EQ(check(s, {}, split_into(s, {cut_between(s, {4, 0}, {0, 4})})), "");
}

TEST(Split, LAtItsReflexVertex) {
  const Shape s = shape_of({{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}});
  const Decomposition d = split_into(s, {cut_between(s, {1, 1}, {0, 0})});
  ASSERT_EQ(d.components.size(), 2u);
  EXPECT_EQ(d.components[0].outer, (Ring{{0, 0}, {1, 1}, {1, 2}, {0, 2}}));
  EXPECT_EQ(d.components[1].outer, (Ring{{0, 0}, {2, 0}, {2, 1}, {1, 1}}));
  for (const Polygon& c : d.components) EXPECT_TRUE(convex_at(c.outer, {1, 1}));
  EXPECT_DOUBLE_EQ(total_area(d.components), area(s.polygon));
  EXPECT_EQ(check(s, {}, d), "");
}

// One cut joins the hole to the outer boundary without closing a loop: the
// single component's ring walks the cut out, around the hole and back.
TEST(Split, HoleJoinedByOneCutWalksTheCutTwice) {
  const Shape s = shape_of(box(0, 0, 6, 6), {box(2, 2, 4, 4)});
  const Decomposition d = split_into(s, {cut_between(s, {0, 0}, {2, 2})});
  ASSERT_EQ(d.components.size(), 1u);
  const Polygon& c = d.components[0];
  EXPECT_TRUE(c.holes.empty());
  ASSERT_EQ(c.outer.size(), 10u);
  EXPECT_EQ(c.outer, (Ring{{0, 0}, {2, 2}, {2, 4}, {4, 4}, {4, 2}, {2, 2}, {0, 0}, {6, 0}, {6, 6}, {0, 6}}));
  EXPECT_EQ(edge_count(c.outer, {0, 0}, {2, 2}), 1);
  EXPECT_EQ(edge_count(c.outer, {2, 2}, {0, 0}), 1);
  EXPECT_NEAR(area(c), area(s.polygon), 1e-12);
  EXPECT_EQ(check(s, {}, d), "");
}

TEST(Split, HoleJoinedByTwoCutsGivesTwoComponents) {
  const Shape s = shape_of(box(0, 0, 6, 6), {box(2, 2, 4, 4)});
  const Decomposition d = split_into(s, cuts_between(s, {{{0, 0}, {2, 2}}, {{6, 6}, {4, 4}}}));
  ASSERT_EQ(d.components.size(), 2u);
  EXPECT_EQ(d.components[0].outer, (Ring{{0, 0}, {2, 2}, {2, 4}, {4, 4}, {6, 6}, {0, 6}}));
  EXPECT_EQ(d.components[1].outer, (Ring{{0, 0}, {6, 0}, {6, 6}, {4, 4}, {4, 2}, {2, 2}}));
  EXPECT_TRUE(d.components[0].holes.empty() && d.components[1].holes.empty());
  EXPECT_EQ(check(s, {}, d), "");
}

// Two cuts from one vertex of the outer boundary to the hole: the large
// component touches itself at that vertex but stays one region.
TEST(Split, TwoCutsFromOneVertexToAHole) {
  const Shape s = shape_of(box(0, 0, 6, 6), {box(2, 2, 4, 4)});
  const Decomposition d = split_into(s, cuts_between(s, {{{0, 0}, {2, 4}}, {{0, 0}, {4, 2}}}));
  ASSERT_EQ(d.components.size(), 2u);
  EXPECT_EQ(d.components[0].outer, (Ring{{0, 0}, {2, 4}, {4, 4}, {4, 2}, {0, 0}, {6, 0}, {6, 6}, {0, 6}}));
  EXPECT_EQ(d.components[1].outer, (Ring{{0, 0}, {4, 2}, {2, 2}, {2, 4}}));
  EXPECT_EQ(check(s, {}, d), "");
}

// Holes joined only to each other stay a hole, now one weakly simple ring
// that walks the joining cut in both directions.
TEST(Split, TwoHolesJoinedToEachOther) {
  const Shape s = shape_of(box(0, 0, 10, 4), {box(2, 1, 4, 3), box(6, 1, 8, 3)});
  for (const auto& ends : {std::pair<Point, Point>{{4, 3}, {6, 1}}, std::pair<Point, Point>{{4, 1}, {6, 1}}}) {
    const Decomposition d = split_into(s, {cut_between(s, ends.first, ends.second)});
    ASSERT_EQ(d.components.size(), 1u);
    const Polygon& c = d.components[0];
    EXPECT_EQ(c.outer, s.polygon.outer);
    ASSERT_EQ(c.holes.size(), 1u);
    EXPECT_EQ(c.holes[0].size(), 10u);
    EXPECT_EQ(edge_count(c.holes[0], ends.first, ends.second), 1);
    EXPECT_EQ(edge_count(c.holes[0], ends.second, ends.first), 1);
    EXPECT_LT(signed_area(c.holes[0]), 0);
    EXPECT_NEAR(area(c), area(s.polygon), 1e-12);
    EXPECT_EQ(check(s, {}, d), "");
  }
}

// A hole untouched by any cut stays in the component that contains it, even
// when that component is enclosed by a group of holes joined to each other.
TEST(Split, UntouchedHolesGoToTheComponentAroundThem) {
  const Shape s = shape_of(box(0, 0, 20, 20), {box(2, 2, 4, 18), box(16, 2, 18, 18), box(9, 9, 11, 11)});
  const Decomposition d = split_into(s, cuts_between(s, {{{4, 2}, {16, 2}}, {{4, 18}, {16, 18}}}));
  ASSERT_EQ(d.components.size(), 2u);
  const Polygon& outer = d.components[0];
  const Polygon& middle = d.components[1];
  EXPECT_EQ(outer.outer, s.polygon.outer);
  ASSERT_EQ(outer.holes.size(), 1u);
  EXPECT_EQ(outer.holes[0], (Ring{{2, 2}, {2, 18}, {4, 18}, {16, 18}, {18, 18}, {18, 2}, {16, 2}, {4, 2}}));
  EXPECT_EQ(middle.outer, (Ring{{4, 2}, {16, 2}, {16, 18}, {4, 18}}));
  ASSERT_EQ(middle.holes.size(), 1u);
  EXPECT_EQ(middle.holes[0], (Ring{{9, 9}, {9, 11}, {11, 11}, {11, 9}}));
  EXPECT_EQ(check(s, {}, d), "");

  const Shape t = shape_of({{0, 0}, {6, -1}, {12, 0}, {12, 4}, {6, 5}, {0, 4}}, {box(2, 1, 4, 3), box(8, 1, 10, 3)});
  const auto halves = split(t.polygon, {cut_between(t, {6, -1}, {6, 5})});
  ASSERT_EQ(halves.size(), 2u);
  ASSERT_EQ(halves[0].holes.size(), 1u);
  ASSERT_EQ(halves[1].holes.size(), 1u);
  EXPECT_EQ(halves[0].holes[0][0], (Point{2, 1}));
  EXPECT_EQ(halves[1].holes[0][0], (Point{8, 1}));
}

TEST(Split, StarFanFromOneVertex) {
  const Shape s = shape_of(octagon());
  const Point apex{0, 2};
  std::vector<Cut> cuts;
  for (const Point& q : s.polygon.outer) {
    if (q == apex || q == Point{2, 0} || q == Point{0, 4}) continue;
    cuts.push_back(cut_between(s, apex, q));
  }
  ASSERT_EQ(cuts.size(), 5u);
  const Decomposition d = split_into(s, cuts);
  ASSERT_EQ(d.components.size(), 6u);
  // Every triangle starts at the apex, so they are ordered by their second vertex.
  const std::vector<Point> second = {{2, 0}, {2, 6}, {4, 0}, {4, 6}, {6, 2}, {6, 4}};
  for (std::size_t i = 0; i < d.components.size(); ++i) {
    ASSERT_EQ(d.components[i].outer.size(), 3u);
    EXPECT_EQ(d.components[i].outer[0], apex);
    EXPECT_EQ(d.components[i].outer[1], second[i]);
    EXPECT_GT(signed_area(d.components[i].outer), 0);
  }
  EXPECT_DOUBLE_EQ(total_area(d.components), area(s.polygon));
  EXPECT_EQ(check(s, {}, d), "");
}

TEST(Split, OutputDoesNotDependOnCutOrderOrDirection) {
  const Shape s = shape_of(box(0, 0, 20, 20), {box(2, 2, 4, 18), box(16, 2, 18, 18), box(9, 9, 11, 11)});
  std::vector<Cut> cuts = cuts_between(s, {{{4, 2}, {16, 2}}, {{4, 18}, {16, 18}}, {{0, 0}, {2, 2}}, {{11, 11}, {16, 18}}});
  const auto reference = split(s.polygon, cuts);
  std::mt19937 rng(7);
  for (int trial = 0; trial < 10; ++trial) {
    std::shuffle(cuts.begin(), cuts.end(), rng);
    for (Cut& c : cuts) {
      if (rng() % 2) {
        std::swap(c.from, c.to);
        std::swap(c.a, c.b);
      }
    }
    EXPECT_TRUE(same_polygons(split(s.polygon, cuts), reference));
  }
}

TEST(Split, CanonicalizeFixesOrientationStartAndOrder) {
  std::vector<Polygon> comps(2);
  comps[0].outer = {{4, 4}, {4, 0}, {0, 4}};  // clockwise, not at its smallest vertex
  comps[1].outer = {{4, 0}, {0, 4}, {0, 0}};
  comps[1].holes = {{{2, 1}, {1, 2}, {1, 1}}, {{0.5, 0.5}, {0.5, 1}, {0.6, 0.5}}};  // the first counter-clockwise
  canonicalize(comps);
  ASSERT_EQ(comps.size(), 2u);
  EXPECT_EQ(comps[0].outer, (Ring{{0, 0}, {4, 0}, {0, 4}}));
  EXPECT_EQ(comps[1].outer, (Ring{{0, 4}, {4, 0}, {4, 4}}));
  ASSERT_EQ(comps[0].holes.size(), 2u);
  EXPECT_EQ(comps[0].holes[0][0], (Point{0.5, 0.5}));
  EXPECT_EQ(comps[0].holes[1], (Ring{{1, 1}, {1, 2}, {2, 1}}));
  for (const Ring& h : comps[0].holes) EXPECT_LT(signed_area(h), 0);

  // A weakly simple ring that visits its smallest vertex twice starts at the
  // visit whose rotation is smallest.
  std::vector<Polygon> joined(1);
  joined[0].outer = {{6, 0}, {6, 6}, {0, 6}, {0, 0}, {2, 2}, {2, 4}, {4, 4}, {4, 2}, {2, 2}, {0, 0}};
  canonicalize(joined);
  EXPECT_EQ(joined[0].outer,
            (Ring{{0, 0}, {2, 2}, {2, 4}, {4, 4}, {4, 2}, {2, 2}, {0, 0}, {6, 0}, {6, 6}, {0, 6}}));
}

TEST(Split, RejectsCutsThatAreNotProperDiagonals) {
  const Shape s = shape_of({{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}});
  auto error_of = [&](const std::vector<Cut>& cuts) {
    try {
      split(s.polygon, cuts);
    } catch (const GeometryError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  Cut missing = cut_between(s, {0, 0}, {1, 1});
  missing.to = {0, 17};
  EXPECT_NE(error_of({missing}).find("does not have"), std::string::npos);
  EXPECT_NE(error_of({cut_between(s, {1, 1}, {1, 1})}).find("to itself"), std::string::npos);
  EXPECT_NE(error_of({cut_between(s, {2, 1}, {1, 2})}).find("not a proper diagonal"), std::string::npos);
  EXPECT_NE(error_of({cut_between(s, {0, 0}, {2, 0})}).find("not a proper diagonal"), std::string::npos);
  EXPECT_NE(error_of({cut_between(s, {0, 0}, {1, 1}), cut_between(s, {1, 1}, {0, 0})}).find("overlap"),
            std::string::npos);
}

// Random non-crossing proper diagonals of real polygons, holes included: the
// split always passes the checker, and loses the tiling without a component.
TEST(SplitData, RandomCutsOnAcd2dPolygonsPassTheChecker) {
  ALPHADECOMP_REQUIRE_DATA("acd2d");
  const auto files = files_in(data_path_, ".poly");
  ASSERT_FALSE(files.empty());
  std::mt19937 rng(2012);
  int shapes = 0, joined_holes = 0, total_cuts = 0, split_apart = 0;
  for (const auto& file : files) {
    SCOPED_TRACE(file.filename().string());
    const PolygonSet set = load(file.string());
    if (set.empty()) continue;
    const Shape s = normalize(set.front());
    std::vector<VertexRef> vertices;
    for (std::size_t k = 0; k < s.polygon.boundary_count(); ++k) {
      for (std::size_t i = 0; i < s.polygon.boundary(k).size(); ++i) {
        vertices.push_back({static_cast<int>(k), static_cast<int>(i)});
      }
    }
    std::vector<Cut> cuts;
    for (int attempt = 0; attempt < 60 && cuts.size() < 12; ++attempt) {
      const VertexRef a = vertices[rng() % vertices.size()];
      const VertexRef b = vertices[rng() % vertices.size()];
      Cut c{a, b, s.polygon.boundary(a.boundary)[a.index], s.polygon.boundary(b.boundary)[b.index]};
      if (a == b || !check_cuts(s, {c}).empty()) continue;
      cuts.push_back(c);
      if (!check_cuts(s, cuts).empty()) cuts.pop_back();
    }
    for (const Cut& c : cuts) joined_holes += c.from.boundary != c.to.boundary ? 1 : 0;
    total_cuts += static_cast<int>(cuts.size());
    const Decomposition d = split_into(s, cuts);
    EXPECT_EQ(check(s, {}, d), "");
    EXPECT_NEAR(total_area(d.components), area(s.polygon), 1e-9 * area(s.polygon));
    if (d.components.size() > 1) {
      ++split_apart;
      Decomposition missing = d;
      missing.components.pop_back();
      EXPECT_NE(check(s, {}, missing), "");
    }
    ++shapes;
  }
  EXPECT_GT(shapes, 20);
  EXPECT_GT(joined_holes, 0);
  EXPECT_GT(total_cuts, 3 * shapes);
  EXPECT_GT(split_apart, shapes / 2);
}
