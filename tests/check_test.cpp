// check(): the decomposition invariant checker must accept what split()
// produces and reject every broken decomposition, each with its own reason.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "alphadecomp/decompose.hpp"
#include "alphadecomp/features.hpp"
#include "alphadecomp/io.hpp"
#include "split_helpers.hpp"
#include "test_util.hpp"

using namespace alphadecomp;
using namespace alphadecomp::testing;

namespace {

Shape square() { return shape_of(box(0, 0, 4, 4)); }
Shape ell() { return shape_of({{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}}); }
Shape square_with_hole() { return shape_of(box(0, 0, 6, 6), {box(2, 2, 4, 4)}); }

// A pocket minimum at the L's reflex vertex (1, 1).
FeatureSet ell_minimum(const Shape& s, double concavity) {
  FeatureSet f;
  Feature m;
  m.vertex = vertex_at(s, {1, 1});
  m.point = {1, 1};
  m.concavity = concavity;
  f.minima.push_back(m);
  return f;
}

// Expects check() to fail with a message that contains `reason`.
void expect_rejected(const Shape& s, const Decomposition& d, const std::string& reason, const FeatureSet& f = {},
                     const DecomposeOptions& o = {}) {
  const std::string e = check(s, f, d, o);
  EXPECT_NE(e, "");
  EXPECT_NE(e.find(reason), std::string::npos) << "message: " << e;
}

}  // namespace

TEST(Check, AcceptsSplits) {
  const Shape sq = square();
  EXPECT_EQ(check(sq, {}, split_into(sq, {})), "");
  EXPECT_EQ(check(sq, {}, split_into(sq, {cut_between(sq, {0, 0}, {4, 4})})), "");
  const Shape h = square_with_hole();
  EXPECT_EQ(check(h, {}, split_into(h, {})), "");
  EXPECT_EQ(check(h, {}, split_into(h, {cut_between(h, {0, 0}, {2, 2})})), "");
  const Shape fan = shape_of(octagon());
  EXPECT_EQ(check(fan, {}, split_into(fan, cuts_between(fan, {{{0, 2}, {4, 0}}, {{0, 2}, {6, 4}}, {{0, 2}, {2, 6}}}))),
            "");
}

TEST(Check, RejectsAMissingComponent) {
  const Shape s = square();
  Decomposition d = split_into(s, {cut_between(s, {0, 0}, {4, 4})});
  d.components.pop_back();
  expect_rejected(s, d, "missing component");
}

TEST(Check, RejectsOverlappingComponents) {
  const Shape s = square();
  Decomposition d = split_into(s, {cut_between(s, {0, 0}, {4, 4})});
  d.components[0] = s.polygon;  // the whole square on top of one triangle
  expect_rejected(s, d, "components 0 and 1 overlap");

  // Two triangles on different diagonals: areas add up, but they overlap and
  // leave a gap.
  Decomposition crossed;
  crossed.cuts = {cut_between(s, {0, 0}, {4, 4})};
  crossed.components.resize(2);
  crossed.components[0].outer = {{0, 0}, {4, 0}, {4, 4}};
  crossed.components[1].outer = {{0, 0}, {4, 0}, {0, 4}};
  expect_rejected(s, crossed, "no component covers P");
}

TEST(Check, RejectsACutCrossingTheBoundary) {
  // A U: the cut enters P at both ends but runs through the notch.
  const Shape u = shape_of({{0, 0}, {6, 0}, {6, 4}, {4, 4}, {4, 1}, {2, 1}, {2, 4}, {0, 4}});
  Decomposition d;
  d.components = {u.polygon};
  d.cuts = {cut_between(u, {0, 4}, {6, 0})};
  expect_rejected(u, d, "crosses the boundary of P");
  EXPECT_NE(check_cuts(u, d.cuts), "");

  const Shape l = ell();
  d.components = {l.polygon};
  d.cuts = {cut_between(l, {2, 1}, {1, 2})};  // around the outside of the reflex corner
  expect_rejected(l, d, "leaves P at its end");
}

TEST(Check, RejectsAnUnresolvedIntolerableMinimum) {
  const Shape s = ell();
  const Decomposition whole = split_into(s, {});
  expect_rejected(s, whole, "intolerable pocket minimum (0, 3)", ell_minimum(s, 0.2));
  // Tolerable, or accounted for by the pipeline: accepted.
  DecomposeOptions lenient;
  lenient.tau = 0.3;
  EXPECT_EQ(check(s, ell_minimum(s, 0.2), whole, lenient), "");
  Decomposition admitted = whole;
  admitted.stats.unresolved = 1;
  EXPECT_EQ(check(s, ell_minimum(s, 0.2), admitted), "");
  // Resolved by a cut at the minimum.
  EXPECT_EQ(check(s, ell_minimum(s, 0.2), split_into(s, {cut_between(s, {1, 1}, {0, 0})})), "");
  // A cut elsewhere leaves it unresolved.
  expect_rejected(s, split_into(s, {cut_between(s, {0, 0}, {2, 1})}), "intolerable pocket minimum",
                  ell_minimum(s, 0.2));
}

// A cut that continues an edge of the minimum leaves a straight angle there;
// like resolves() in the cut stage, the checker counts that as resolved (the
// vertex is no longer reflex). A cut that leaves it reflex does not resolve it.
TEST(Check, AStraightAngleAtAMinimumIsResolved) {
  const Shape s = shape_of({{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}, {-1, 1}});
  FeatureSet f;
  Feature m;
  m.vertex = vertex_at(s, {1, 1});
  m.point = {1, 1};
  m.concavity = 0.2;
  f.minima.push_back(m);
  const Decomposition straight = split_into(s, {cut_between(s, {1, 1}, {-1, 1})});
  ASSERT_EQ(straight.components.size(), 2u);
  EXPECT_EQ(check(s, f, straight), "");
  EXPECT_EQ(check(s, f, split_into(s, {cut_between(s, {1, 1}, {0, 0})})), "");
  expect_rejected(s, split_into(s, {cut_between(s, {1, 2}, {-1, 1})}), "stays reflex", f);
}

TEST(Check, RejectsCutsThatCrossOrRepeat) {
  const Shape s = square();
  Decomposition d;
  d.components = {s.polygon};
  d.cuts = {cut_between(s, {0, 0}, {4, 4}), cut_between(s, {4, 0}, {0, 4})};
  expect_rejected(s, d, "cuts 0 and 1 cross");
  d.cuts = {cut_between(s, {0, 0}, {4, 4}), cut_between(s, {4, 4}, {0, 0})};
  expect_rejected(s, d, "same diagonal");
}

TEST(Check, RejectsACutNotBetweenItsVertices) {
  const Shape s = square();
  Decomposition d = split_into(s, {cut_between(s, {0, 0}, {4, 4})});
  d.cuts[0].b = {4, 3.5};
  expect_rejected(s, d, "not between vertices");
  d.cuts[0].b = {4, 4};
  d.cuts[0].to = {0, 9};
  expect_rejected(s, d, "which P does not have");
}

TEST(Check, RejectsANonSimpleComponent) {
  const Shape s = shape_of(octagon());
  Decomposition d;
  d.components.resize(1);
  d.components[0].outer = {{0, 2}, {2, 0}, {6, 2}, {4, 0}, {6, 4}, {4, 6}, {2, 6}, {0, 4}};
  expect_rejected(s, d, "is not simple");
}

// Two triangles of a fan glued at the apex into one ring: the ring touches
// itself there with overlapping angles, which is not one region.
TEST(Check, RejectsARingThatCrossesItselfAtAVertex) {
  const Shape s = shape_of(octagon());
  Decomposition d = split_into(s, cuts_between(s, {{{0, 2}, {4, 0}}, {{0, 2}, {6, 2}}, {{0, 2}, {6, 4}}}));
  ASSERT_EQ(d.components.size(), 4u);
  ASSERT_EQ(d.components[0].outer, (Ring{{0, 2}, {2, 0}, {4, 0}}));
  ASSERT_EQ(d.components[2].outer, (Ring{{0, 2}, {6, 2}, {6, 4}}));
  Polygon glued;
  glued.outer = {{0, 2}, {2, 0}, {4, 0}, {0, 2}, {6, 2}, {6, 4}};
  d.components = {glued, d.components[1], d.components[3]};
  expect_rejected(s, d, "crosses itself at (0, 2)");
}

TEST(Check, RejectsAnEdgeWalkedTwiceThatIsNotACut) {
  const Shape s = square_with_hole();
  Decomposition d = split_into(s, {cut_between(s, {0, 0}, {2, 2})});
  d.cuts.clear();
  expect_rejected(s, d, "twice, and it is not a cut");
}

TEST(Check, RejectsComponentsThatDoNotFollowTheCuts) {
  const Shape s = square();
  Decomposition d = split_into(s, {cut_between(s, {0, 0}, {4, 4})});
  Decomposition no_cuts = d;
  no_cuts.cuts.clear();
  expect_rejected(s, no_cuts, "neither an edge of P nor a cut");
  Decomposition unsplit;
  unsplit.components = {s.polygon};
  unsplit.cuts = d.cuts;
  expect_rejected(s, unsplit, "cut 0 bounds 0 components");
}

TEST(Check, RejectsAComponentOutsideP) {
  const Shape s = ell();
  Decomposition d;
  d.components.resize(1);
  d.components[0].outer = {{0, 0}, {2, 0}, {2, 1}, {1, 2}, {0, 2}};  // skips the reflex corner
  expect_rejected(s, d, "P has area 3");
}

TEST(Check, RejectsAVertexThatIsNotOfP) {
  const Shape s = square();
  Decomposition d;
  d.components.resize(2);
  d.components[0].outer = {{0, 0}, {4, 0}, {2, 2}, {0, 4}};
  d.components[1].outer = {{2, 2}, {4, 0}, {4, 4}, {0, 4}};
  expect_rejected(s, d, "not a vertex of P");
}

TEST(Check, RejectsWrongOrientation) {
  const Shape s = square();
  Decomposition d = split_into(s, {});
  std::reverse(d.components[0].outer.begin(), d.components[0].outer.end());
  expect_rejected(s, d, "not counter-clockwise");
}

// Seeded property test of the exact tiling proof: on random stars (many
// reflex vertices, Steiner cuts) the pipeline's output passes, and every
// decomposition made by removing one vertex of one component, dropping a
// component or repeating one is rejected. Clipper no longer decides
// acceptance, so this guards against the edge count accepting too much.
TEST(CheckProperty, EveryOneVertexMutationOfARandomStarDecompositionIsRejected) {
  int mutations = 0;
  for (unsigned seed = 1; seed <= 12; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const Shape s = normalize(random_star(seed, 40, 500, 1000));
    const FeatureSet f = features(s);
    const Decomposition d = decompose(s, f);
    ASSERT_EQ(check(s, f, d), "");
    ASSERT_GT(d.components.size(), 1u);
    for (std::size_t ci = 0; ci < d.components.size(); ++ci) {
      const Ring& outer = d.components[ci].outer;
      for (std::size_t k = 0; outer.size() > 3 && k < outer.size(); ++k) {
        Decomposition m = d;
        m.components[ci].outer.erase(m.components[ci].outer.begin() + static_cast<std::ptrdiff_t>(k));
        EXPECT_NE(check(s, f, m), "") << "component " << ci << " without vertex " << k;
        ++mutations;
      }
      Decomposition dropped = d;
      dropped.components.erase(dropped.components.begin() + static_cast<std::ptrdiff_t>(ci));
      EXPECT_NE(check(s, f, dropped), "") << "without component " << ci;
      Decomposition twice = d;
      twice.components.push_back(d.components[ci]);
      EXPECT_NE(check(s, f, twice), "") << "component " << ci << " twice";
    }
  }
  EXPECT_GT(mutations, 200);
}

// The whole pipeline on small real polygons: its output passes the checker.
TEST(CheckData, DecompositionsOfAcd2dPolygonsPass) {
  ALPHADECOMP_REQUIRE_DATA("acd2d");
  const auto files = files_in(data_path_, ".poly");
  int checked = 0;
  for (const auto& file : files) {
    const PolygonSet set = load(file.string());
    if (set.empty()) continue;
    const Shape s = normalize(set.front());
    if (s.polygon.vertex_count() > 600) continue;
    SCOPED_TRACE(file.filename().string());
    const FeatureSet f = features(s);
    const Decomposition d = decompose(s, f);
    EXPECT_EQ(check(s, f, d), "");
    ++checked;
  }
  EXPECT_GT(checked, 5);
}
