// Section 5.1-5.2 stage by stage (P~, CDT diagonals, proper diagonals, scores,
// early rejection, cut sets, conflicts) and decompose() end to end.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <string>
#include <vector>

#include "alphadecomp/cuts.hpp"
#include "alphadecomp/decompose.hpp"
#include "alphadecomp/errors.hpp"
#include "alphadecomp/features.hpp"
#include "alphadecomp/geometry.hpp"
#include "alphadecomp/trace.hpp"
#include "test_util.hpp"

namespace alphadecomp {
namespace {

Shape shape_of(Ring outer, std::vector<Ring> holes = {}) { return normalize(Polygon{std::move(outer), std::move(holes)}); }

VertexRef vertex_at(const Shape& s, Point q) {
  for (std::size_t k = 0; k < s.polygon.boundary_count(); ++k) {
    const Ring& r = s.polygon.boundary(k);
    for (std::size_t i = 0; i < r.size(); ++i)
      if (r[i] == q) return {static_cast<int>(k), static_cast<int>(i)};
  }
  ADD_FAILURE() << "no vertex at (" << q.x << ", " << q.y << ")";
  return {};
}

struct Minimum {
  Point at;
  double concavity;
  int parent = -1;
};

// A hand-made feature set: the listed minima, nothing flagged as in a pocket.
FeatureSet minima(const Shape& s, const std::vector<Minimum>& list) {
  FeatureSet f;
  for (std::size_t k = 0; k < s.polygon.boundary_count(); ++k) f.in_pocket.emplace_back(s.polygon.boundary(k).size(), 0);
  for (const Minimum& m : list) {
    Feature feature;
    feature.vertex = vertex_at(s, m.at);
    feature.point = m.at;
    feature.concavity = m.concavity;
    feature.parent = m.parent;
    f.minima.push_back(feature);
  }
  return f;
}

bool has_cut(const std::vector<Cut>& cuts, Point a, Point b) {
  return std::any_of(cuts.begin(), cuts.end(),
                     [&](const Cut& c) { return (c.a == a && c.b == b) || (c.a == b && c.b == a); });
}

const Ring kElbow = {{0, 0}, {4, 0}, {4, 2}, {2, 2}, {2, 4}, {0, 4}};
const Ring kSquare = {{0, 0}, {4, 0}, {4, 4}, {0, 4}};
const Ring kPlus = {{-1, -3}, {1, -3}, {1, -1}, {3, -1}, {3, 1}, {1, 1},
                    {1, 3},   {-1, 3}, {-1, 1}, {-3, 1}, {-3, -1}, {-1, -1}};
const Ring kDumbbell = {{0, 0}, {4, 0}, {4, 1.5}, {8, 1.5}, {8, 0}, {12, 0},
                        {12, 4}, {8, 4}, {8, 2.5}, {4, 2.5}, {4, 4}, {0, 4}};
// A square with a narrow slit from the top down to (5, 3): the reflex angle
// there is almost 2 pi, so it takes two cuts to resolve.
const Ring kSlit = {{0, 0}, {10, 0}, {10, 10}, {5.5, 10}, {5, 3}, {4.5, 10}, {0, 10}};

// ---------------------------------------------------------------- P~

TEST(SimplifiedPolygon, DropsPocketVerticesButKeepsMinimaOnEveryBoundary) {
  const Shape s = shape_of({{0, 0}, {10, 0}, {10, 10}, {6, 10}, {5, 6}, {4, 10}, {0, 10}},
                           {{{2, 2}, {2, 4}, {4, 4}, {4, 2}}});
  FeatureSet f = minima(s, {{{5, 6}, 0.4}});
  f.in_pocket[0][static_cast<std::size_t>(vertex_at(s, {6, 10}).index)] = 1;
  f.in_pocket[0][static_cast<std::size_t>(vertex_at(s, {5, 6}).index)] = 1;  // the minimum itself stays
  f.in_pocket[1][static_cast<std::size_t>(vertex_at(s, {2, 4}).index)] = 1;
  const SimplifiedPolygon p = simplified_polygon(s, f);
  ASSERT_EQ(p.rings.size(), 2u);
  EXPECT_EQ(p.rings[0].size(), s.polygon.outer.size() - 1);
  EXPECT_EQ(std::count(p.rings[0].begin(), p.rings[0].end(), vertex_at(s, {6, 10}).index), 0);
  EXPECT_EQ(std::count(p.rings[0].begin(), p.rings[0].end(), vertex_at(s, {5, 6}).index), 1);
  EXPECT_TRUE(std::is_sorted(p.rings[0].begin(), p.rings[0].end()));
  EXPECT_EQ(p.rings[1].size(), 3u);
  // A hole left with fewer than three vertices disappears from P~.
  f.in_pocket[1][static_cast<std::size_t>(vertex_at(s, {4, 4}).index)] = 1;
  EXPECT_TRUE(simplified_polygon(s, f).rings[1].empty());
}

TEST(SimplifiedPolygon, RejectsFeatureSetsThatDoNotMatchTheShape) {
  const Shape s = shape_of(kElbow);
  FeatureSet f = minima(s, {{{2, 2}, 0.2}});
  f.in_pocket[0].pop_back();
  EXPECT_THROW(simplified_polygon(s, f), InputError);
  f = minima(s, {{{2, 2}, 0.2}});
  f.minima[0].vertex.index = 99;
  EXPECT_THROW(simplified_polygon(s, f), InputError);
}

// ---------------------------------------------------------------- CDT and proper diagonals

TEST(CdtDiagonals, CountsMatchTriangulationsOfConvexPolygonsAndOfAPolygonWithAHole) {
  const Shape pentagon = shape_of({{0, 0}, {4, 0}, {5, 3}, {2, 5}, {-1, 3}});
  EXPECT_EQ(cdt_diagonals(pentagon, simplified_polygon(pentagon, minima(pentagon, {}))).size(), 2u);
  // n vertices and h holes: n + 3h - 3 diagonals.
  const Shape ring = shape_of({{0, 0}, {9, 0}, {9, 9}, {0, 9}}, {{{3, 3}, {3, 6}, {6, 6}, {6, 3}}});
  const auto d = cdt_diagonals(ring, simplified_polygon(ring, minima(ring, {})));
  EXPECT_EQ(d.size(), 8u);
  for (const auto& [a, b] : d) EXPECT_TRUE(a < b);
  EXPECT_TRUE(std::is_sorted(d.begin(), d.end()));
  const std::vector<char> proper = proper_diagonals(ring, d);
  EXPECT_EQ(std::count(proper.begin(), proper.end(), 1), 8);
}

// The CDT's diagonals as point pairs, mapped back by the inverse of symmetry k.
std::set<std::pair<std::pair<double, double>, std::pair<double, double>>> cdt_segments(const Shape& s, int k) {
  std::set<std::pair<std::pair<double, double>, std::pair<double, double>>> out;
  for (const auto& [u, w] : cdt_diagonals(s, simplified_polygon(s, minima(s, {})))) {
    const Point a = testing::square_symmetry_inverse(k, s.polygon.boundary(u.boundary)[u.index]);
    const Point b = testing::square_symmetry_inverse(k, s.polygon.boundary(w.boundary)[w.index]);
    out.insert(std::minmax(std::pair(a.x, a.y), std::pair(b.x, b.y)));
  }
  return out;
}

// (0,0), (4,0), (4,2), (0,2) lie on one circle, so both diagonals of that
// rectangle are Delaunay; CGAL's pick follows insertion order. The tie is
// settled by geometry: equal lengths, so the chord with the end nearest P's
// centroid (2.14, 1.86), which is (4,2). Every symmetry of the square gives
// the image of the same triangulation, also for concentric squares, where the
// faces are cocircular trapezoids (a bump on the outer square makes the
// shape asymmetric; a symmetric shape may get any image of its own).
TEST(CdtDiagonals, CocircularTiesAreSettledByGeometry) {
  const Polygon pentagon{{{0, 0}, {4, 0}, {4, 2}, {3, 5}, {0, 2}}, {}};
  const Polygon ring{{{0, 0}, {9, 0}, {9, 9}, {2, 9}, {1, 11}, {0, 9}}, {{{3, 3}, {3, 6}, {6, 6}, {6, 3}}}};
  const auto expect = cdt_segments(normalize(pentagon), 0);
  EXPECT_EQ(expect, (decltype(expect){{{0, 0}, {4, 2}}, {{0, 2}, {4, 2}}}));
  for (const Polygon* p : {&pentagon, &ring}) {
    const auto first = cdt_segments(normalize(*p), 0);
    for (int k = 1; k < 8; ++k) EXPECT_EQ(cdt_segments(normalize(testing::square_symmetry(k, *p)), k), first) << k;
  }
}

TEST(ProperDiagonals, RejectsSegmentsOutsideThroughHolesAlongEdgesAndThroughVertices) {
  const Shape s = shape_of({{0, 0}, {10, 0}, {10, 10}, {6, 10}, {5, 6}, {4, 10}, {0, 10}},
                           {{{2, 2}, {2, 4}, {4, 4}, {4, 2}}});
  auto pair = [&](Point a, Point b) {
    VertexRef u = vertex_at(s, a), w = vertex_at(s, b);
    if (w < u) std::swap(u, w);
    return VertexPair{u, w};
  };
  const std::vector<VertexPair> pairs = {
      pair({4, 10}, {6, 10}),  // across the notch, outside P
      pair({0, 0}, {10, 10}),  // through the hole
      pair({0, 0}, {4, 4}),    // runs into the hole's vertex (2, 2)
      pair({0, 0}, {10, 0}),   // an edge of P
      pair({0, 10}, {5, 6}),   // inside
      pair({2, 2}, {10, 0}),   // from the hole to the outer boundary, inside
      pair({2, 4}, {4, 2}),    // a chord of the hole: inside the hole, not P
  };
  const std::vector<char> expected = {0, 0, 0, 0, 1, 1, 0};
  EXPECT_EQ(proper_diagonals(s, pairs), expected);
}

// Seeded property test against a brute force written independently of the
// edge grid (and its early exit): a pair is a proper diagonal exactly when its
// midpoint lies strictly inside P, no edge not incident to its ends meets the
// closed segment, and no incident edge runs along it. All pairs of random
// stars, with and without a hole.
TEST(ProperDiagonals, MatchBruteForceOnRandomStars) {
  auto orient = [](Point a, Point b, Point c) { return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x); };
  auto on = [&](Point a, Point b, Point p) {
    return orient(a, b, p) == 0 && std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) &&
           std::min(a.y, b.y) <= p.y && p.y <= std::max(a.y, b.y);
  };
  auto meet = [&](Point a, Point b, Point c, Point d) {
    const double d1 = orient(c, d, a), d2 = orient(c, d, b), d3 = orient(a, b, c), d4 = orient(a, b, d);
    if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) return true;
    return on(c, d, a) || on(c, d, b) || on(a, b, c) || on(a, b, d);
  };
  int proper_count = 0;
  for (unsigned seed = 1; seed <= 6; ++seed) {
    Polygon p = alphadecomp::testing::random_star(seed, 36, 40, 100);
    if (seed % 2 == 0) p.holes.push_back({{-10, -10}, {-10, 10}, {10, 10}, {10, -10}});
    const Shape s = normalize(p);
    std::vector<VertexPair> pairs;
    std::vector<char> expected;
    for (std::size_t k = 0; k < s.polygon.boundary_count(); ++k) {
      for (std::size_t i = 0; i < s.polygon.boundary(k).size(); ++i) {
        for (std::size_t l = k; l < s.polygon.boundary_count(); ++l) {
          for (std::size_t j = l == k ? i + 1 : 0; j < s.polygon.boundary(l).size(); ++j) {
            const VertexRef u{static_cast<int>(k), static_cast<int>(i)}, w{static_cast<int>(l), static_cast<int>(j)};
            const Point a = s.polygon.boundary(k)[i], b = s.polygon.boundary(l)[j];
            bool ok = locate(s.polygon, {(a.x + b.x) / 2, (a.y + b.y) / 2}) > 0;
            for (std::size_t m = 0; ok && m < s.polygon.boundary_count(); ++m) {
              const Ring& r = s.polygon.boundary(m);
              for (std::size_t e = 0; ok && e < r.size(); ++e) {
                const Point c = r[e], d = r[(e + 1) % r.size()];
                const bool at_a = c == a || d == a, at_b = c == b || d == b;
                if (!at_a && !at_b) {
                  ok = !meet(a, b, c, d);
                } else {
                  const Point end = at_a ? a : b, far = at_a ? b : a, x = c == end ? d : c;
                  ok = !(orient(end, far, x) == 0 && (x.x - end.x) * (far.x - end.x) + (x.y - end.y) * (far.y - end.y) > 0);
                }
              }
            }
            pairs.emplace_back(u, w);
            expected.push_back(ok ? 1 : 0);
            proper_count += ok ? 1 : 0;
          }
        }
      }
    }
    EXPECT_EQ(proper_diagonals(s, pairs), expected) << "seed " << seed;
  }
  EXPECT_GT(proper_count, 100);
}

TEST(CandidateCuts, DiagonalsOfPTildeThatCrossAPocketAreImproper) {
  // With the notch vertices flagged as pocket vertices (and no minimum), P~ is
  // the square and its CDT diagonal runs straight through the notch.
  const Shape s = shape_of({{0, 0}, {10, 0}, {10, 10}, {6, 10}, {5, 2}, {4, 10}, {0, 10}});
  FeatureSet f = minima(s, {});
  for (Point q : {Point{6, 10}, Point{5, 2}, Point{4, 10}}) f.in_pocket[0][static_cast<std::size_t>(vertex_at(s, q).index)] = 1;
  const CandidateCuts c = candidate_cuts(s, f);
  EXPECT_EQ(c.candidates, 1);
  EXPECT_EQ(c.improper, 1);
  EXPECT_TRUE(c.cuts.empty());
}

TEST(CandidateCuts, ScoreIsEquationThree) {
  const Shape s = shape_of(kElbow);
  const FeatureSet f = minima(s, {{{2, 2}, 0.2}});
  const Cut c = make_cut(s, f, vertex_at(s, {2, 2}), vertex_at(s, {0, 0}));
  EXPECT_TRUE(c.from < c.to);
  const double l = std::sqrt(8.0) / s.diameter;
  EXPECT_NEAR(c.score, 0.2 / l, 1e-12);
  const Cut none = make_cut(s, f, vertex_at(s, {4, 0}), vertex_at(s, {0, 4}));
  EXPECT_EQ(none.score, 0);
  const CandidateCuts all = candidate_cuts(s, f);
  EXPECT_EQ(all.candidates, 3);
  EXPECT_EQ(all.improper, 0);
  EXPECT_TRUE(std::is_sorted(all.cuts.begin(), all.cuts.end(), [](const Cut& a, const Cut& b) {
    return std::pair(a.from, a.to) < std::pair(b.from, b.to);
  }));
}

// ---------------------------------------------------------------- angles and cut sets

TEST(Resolves, ElbowNeedsACutInsideItsReflexAngle) {
  const Shape s = shape_of(kElbow);
  const FeatureSet f = minima(s, {{{2, 2}, 0.2}});
  const VertexRef v = vertex_at(s, {2, 2});
  EXPECT_FALSE(resolves(s, v, {}));
  EXPECT_TRUE(resolves(s, v, {make_cut(s, f, v, vertex_at(s, {0, 0}))}));
  EXPECT_FALSE(resolves(s, v, {make_cut(s, f, v, vertex_at(s, {4, 0}))}));
  // Two cuts on one line through v leave straight angles: no longer reflex.
  EXPECT_TRUE(resolves(s, v, {make_cut(s, f, v, vertex_at(s, {4, 0})), make_cut(s, f, v, vertex_at(s, {0, 4}))}));
  EXPECT_TRUE(resolves(s, vertex_at(s, {4, 0}), {}));  // convex: nothing to resolve
}

TEST(MinimumCutSets, ASlitNeedsAPairAndSetsAreMinimum) {
  const Shape s = shape_of(kSlit);
  const FeatureSet f = minima(s, {{{5, 3}, 0.3}});
  const VertexRef v = vertex_at(s, {5, 3});
  std::vector<Cut> d;
  for (Point q : {Point{0, 0}, Point{10, 0}, Point{0, 10}, Point{10, 10}}) d.push_back(make_cut(s, f, v, vertex_at(s, q)));
  const std::vector<CutSet> sets = minimum_cut_sets(s, v, d);
  ASSERT_EQ(sets.size(), 1u);
  EXPECT_EQ(sets[0].vertex, v);
  EXPECT_EQ(sets[0].diagonals, (std::vector<int>{0, 1}));
  EXPECT_FALSE(resolves(s, v, {d[0]}));
  EXPECT_TRUE(resolves(s, v, {d[0], d[1]}));
}

TEST(MinimumCutSets, ElbowHasSinglesAndPairsButNoPairWithASingle) {
  const Shape s = shape_of(kElbow);
  const FeatureSet f = minima(s, {{{2, 2}, 0.2}});
  const VertexRef v = vertex_at(s, {2, 2});
  std::vector<Cut> d;
  for (Point q : {Point{0, 0}, Point{4, 0}, Point{0, 4}}) d.push_back(make_cut(s, f, v, vertex_at(s, q)));
  const std::vector<CutSet> sets = minimum_cut_sets(s, v, d);
  // {v(0,0)} alone; {v(4,0), v(0,4)} together (straight angles); never a pair
  // that contains v(0,0), which would not be minimum.
  ASSERT_EQ(sets.size(), 2u);
  EXPECT_EQ(sets[0].diagonals, (std::vector<int>{0}));
  EXPECT_EQ(sets[1].diagonals, (std::vector<int>{1, 2}));
  EXPECT_TRUE(minimum_cut_sets(s, vertex_at(s, {4, 0}), d).empty());
}

// Fig. 6: cut sets {vx, vz} and {vy} for v; {xv}, {xa, xb} and {xc, xb} for x.
struct Fig6 {
  VertexRef v{0, 0}, x{0, 1}, y{0, 2}, z{0, 3}, a{0, 4}, b{0, 5}, c{0, 6};
  std::vector<Cut> diagonals;
  std::vector<CutSet> sets;
  Fig6() {
    auto cut = [](VertexRef s, VertexRef t) {
      Cut k;
      k.from = std::min(s, t);
      k.to = std::max(s, t);
      return k;
    };
    diagonals = {cut(v, x), cut(v, y), cut(v, z), cut(x, a), cut(x, b), cut(x, c)};  // 0 vx 1 vy 2 vz 3 xa 4 xb 5 xc
    sets = {{v, {0, 2}}, {v, {1}}, {x, {0}}, {x, {3, 4}}, {x, {4, 5}}};
  }
};

TEST(ConflictingCutSets, FigureSix) {
  const Fig6 g;
  const auto conflicts = conflicting_cut_sets(g.diagonals, g.sets);
  // Same vertex: {vx,vz}-{vy}; {xv}-{xa,xb}, {xv}-{xc,xb}, {xa,xb}-{xc,xb}.
  // {vx,vz} resolves x through vx, so it excludes {xa,xb} and {xc,xb}; {xv}
  // does not resolve v, so it does not exclude {vy}.
  const std::vector<std::pair<int, int>> expected = {{0, 1}, {0, 3}, {0, 4}, {2, 3}, {2, 4}, {3, 4}};
  EXPECT_EQ(conflicts, expected);
}

TEST(ConflictingCutSets, ACutSetCanConflictWithThreeVertices) {
  const VertexRef v{0, 0}, a{0, 1}, b{0, 2}, c{0, 3}, e{0, 4};
  auto cut = [](VertexRef s, VertexRef t) {
    Cut k;
    k.from = std::min(s, t);
    k.to = std::max(s, t);
    return k;
  };
  const std::vector<Cut> d = {cut(v, a), cut(v, b), cut(a, c), cut(b, e), cut(v, c)};  // 0 va 1 vb 2 ac 3 be 4 vc
  const std::vector<CutSet> sets = {{v, {0, 1}}, {v, {4}}, {a, {0}}, {a, {2}}, {b, {1}}, {b, {3}}};
  const auto conflicts = conflicting_cut_sets(d, sets);
  const std::vector<std::pair<int, int>> expected = {{0, 1}, {0, 3}, {0, 5}, {2, 3}, {4, 5}};
  EXPECT_EQ(conflicts, expected);
}

TEST(CutProblem, OnlyReflexMinimaAboveTauAreIntolerable) {
  const Shape s = shape_of(kDumbbell);
  const FeatureSet f = minima(s, {{{4, 1.5}, 0.2}, {{8, 1.5}, 0.04}, {{8, 2.5}, 0.2}, {{12, 0}, 0.3}});
  const CandidateCuts c = candidate_cuts(s, f);
  const CutProblem p = cut_problem(s, f, c.cuts, 0.05);
  EXPECT_EQ(p.intolerable, (std::vector<VertexRef>{vertex_at(s, {4, 1.5}), vertex_at(s, {8, 2.5})}));
  for (const Cut& d : p.diagonals) {
    const bool incident = std::any_of(p.intolerable.begin(), p.intolerable.end(),
                                      [&](VertexRef v) { return d.from == v || d.to == v; });
    EXPECT_TRUE(incident);
  }
  for (const CutSet& set : p.sets) {
    std::vector<Cut> chosen;
    for (int i : set.diagonals) chosen.push_back(p.diagonals[static_cast<std::size_t>(i)]);
    EXPECT_TRUE(resolves(s, set.vertex, chosen));
  }
  EXPECT_EQ(p.conflicts, conflicting_cut_sets(p.diagonals, p.sets));
}

TEST(RepairCuts, OffersProperDiagonalsThatResolveTheMinimumAlone) {
  const Shape s = shape_of(kElbow);
  const FeatureSet f = minima(s, {{{2, 2}, 0.2}});
  const std::vector<Cut> repairs = repair_cuts(s, f, vertex_at(s, {2, 2}), kRepairCuts);
  ASSERT_EQ(repairs.size(), 1u);  // only (0, 0) lies inside the 90-degree window
  EXPECT_TRUE(has_cut(repairs, {2, 2}, {0, 0}));
  EXPECT_TRUE(repair_cuts(s, f, vertex_at(s, {4, 0}), kRepairCuts).empty());  // convex
  EXPECT_TRUE(repair_cuts(s, f, vertex_at(s, {2, 2}), 0).empty());
}

TEST(DiagonalsCross, OnlyInteriorCrossingsCount) {
  const Shape s = shape_of(kPlus);
  const FeatureSet f = minima(s, {});
  auto cut = [&](Point a, Point b) { return make_cut(s, f, vertex_at(s, a), vertex_at(s, b)); };
  EXPECT_TRUE(diagonals_cross(s, cut({1, 1}, {-1, -1}), cut({-1, 1}, {1, -1})));
  EXPECT_FALSE(diagonals_cross(s, cut({1, 1}, {1, -1}), cut({-1, 1}, {-1, -1})));
  EXPECT_FALSE(diagonals_cross(s, cut({1, 1}, {-1, -1}), cut({1, 1}, {1, -1})));
}

// ---------------------------------------------------------------- early rejection

TEST(EarlyRejection, DropsCutsBetweenNonMinimaAndWithinOneSubtree) {
  const Shape s = shape_of(kSlit);
  const VertexRef v = vertex_at(s, {5, 3});
  auto run = [&](int parent_of_corner) {
    const FeatureSet f = minima(s, {{{5, 3}, 0.3}, {{10, 0}, 0.1, parent_of_corner}});
    std::vector<Cut> cuts;
    for (Point q : {Point{0, 0}, Point{10, 0}, Point{0, 10}, Point{10, 10}}) cuts.push_back(make_cut(s, f, v, vertex_at(s, q)));
    cuts.push_back(make_cut(s, f, vertex_at(s, {0, 0}), vertex_at(s, {10, 10})));
    std::sort(cuts.begin(), cuts.end(), [](const Cut& a, const Cut& b) { return std::pair(a.from, a.to) < std::pair(b.from, b.to); });
    return early_rejection(s, f, cuts, 0.05);
  };
  // The corner (10, 0) is an unrelated minimum: v(10,0) stays, and so does its
  // partner v(0,0) that completes v's only cut set; v(0,10), v(10,10) and the
  // cut between two non-minima go.
  const Rejection unrelated = run(-1);
  EXPECT_EQ(unrelated.rejected, 3);
  EXPECT_TRUE(has_cut(unrelated.kept, {5, 3}, {10, 0}));
  EXPECT_TRUE(has_cut(unrelated.kept, {5, 3}, {0, 0}));
  // In one subtree (the corner's parent is v) the cut between them goes too,
  // and without it no outside pair resolves v.
  const Rejection subtree = run(0);
  EXPECT_FALSE(has_cut(subtree.kept, {5, 3}, {10, 0}));
  EXPECT_TRUE(subtree.kept.empty());
}

TEST(EarlyRejection, KeepsOneBackupCutToTheOutside) {
  const Shape s = shape_of(kElbow);
  const FeatureSet f = minima(s, {{{2, 2}, 0.2}});
  const VertexRef v = vertex_at(s, {2, 2});
  std::vector<Cut> cuts;
  for (Point q : {Point{0, 0}, Point{4, 0}, Point{0, 4}}) cuts.push_back(make_cut(s, f, v, vertex_at(s, q)));
  std::sort(cuts.begin(), cuts.end(), [](const Cut& a, const Cut& b) { return std::pair(a.from, a.to) < std::pair(b.from, b.to); });
  const Rejection r = early_rejection(s, f, cuts, 0.05);
  // The single cut v(0,0) beats the pair {v(4,0), v(0,4)} as a backup.
  ASSERT_EQ(r.kept.size(), 1u);
  EXPECT_EQ(r.rejected, 2);
  EXPECT_TRUE(has_cut(r.kept, {2, 2}, {0, 0}));
}

// ---------------------------------------------------------------- decompose()

void expect_valid(const Shape& s, const FeatureSet& f, const Decomposition& d, const DecomposeOptions& o = {}) {
  EXPECT_EQ(check(s, f, d, o), "");
  EXPECT_EQ(d.components.size(), d.cuts.size() + 1);  // simply connected inputs
  for (std::size_t i = 1; i < d.cuts.size(); ++i)
    EXPECT_TRUE(std::pair(d.cuts[i - 1].from, d.cuts[i - 1].to) < std::pair(d.cuts[i].from, d.cuts[i].to));
  for (const Cut& c : d.cuts) EXPECT_TRUE(c.from < c.to);
}

TEST(Decompose, ElbowGivesOneCutAndTwoComponents) {
  const Shape s = shape_of(kElbow);
  const FeatureSet f = minima(s, {{{2, 2}, 0.2}});
  for (Solver solver : {Solver::DynamicProgram, Solver::Exact}) {
    DecomposeOptions o;
    o.solver = solver;
    const Decomposition d = decompose(s, f, o);
    EXPECT_EQ(d.cuts.size(), 1u);
    EXPECT_EQ(d.components.size(), 2u);
    EXPECT_EQ(d.stats.unresolved, 0);
    EXPECT_EQ(d.stats.candidates, 3);
    EXPECT_GT(d.stats.objective, 0);
    expect_valid(s, f, d, o);
  }
}

TEST(Decompose, ConvexGivesNoCuts) {
  const Shape s = shape_of({{0, 0}, {4, 0}, {5, 3}, {2, 5}, {-1, 3}});
  const FeatureSet f = minima(s, {});
  const Decomposition d = decompose(s, f);
  EXPECT_TRUE(d.cuts.empty());
  ASSERT_EQ(d.components.size(), 1u);
  EXPECT_NEAR(area(d.components[0]), area(s.polygon), 1e-9);
  expect_valid(s, f, d);
}

TEST(Decompose, ToleratedMinimaAreNotCut) {
  const Shape s = shape_of(kElbow);
  const FeatureSet f = minima(s, {{{2, 2}, 0.04}});
  EXPECT_TRUE(decompose(s, f).cuts.empty());
  DecomposeOptions o;
  o.tau = 0.01;
  EXPECT_EQ(decompose(s, f, o).cuts.size(), 1u);
}

TEST(Decompose, PlusSignGivesAtMostFiveComponents) {
  const Shape s = shape_of(kPlus);
  const FeatureSet f = minima(s, {{{1, 1}, 0.2}, {{-1, 1}, 0.2}, {{-1, -1}, 0.2}, {{1, -1}, 0.2}});
  for (Solver solver : {Solver::DynamicProgram, Solver::Exact}) {
    DecomposeOptions o;
    o.solver = solver;
    const Decomposition d = decompose(s, f, o);
    // A cut joining two reflex corners continues an edge at both and so
    // resolves both: at most four cuts, at most five components.
    EXPECT_LE(d.components.size(), 5u);
    EXPECT_GE(d.cuts.size(), 2u);
    EXPECT_EQ(d.stats.unresolved, 0);
    expect_valid(s, f, d, o);
  }
}

TEST(Decompose, DumbbellGivesThreeComponents) {
  const Shape s = shape_of(kDumbbell);
  const FeatureSet f = minima(s, {{{4, 1.5}, 0.2}, {{8, 1.5}, 0.2}, {{8, 2.5}, 0.2}, {{4, 2.5}, 0.2}});
  const Decomposition d = decompose(s, f);
  // Both ends of the bar hold two intolerable corners; one cut per end
  // resolves both, so the bar becomes a part of its own.
  EXPECT_EQ(d.components.size(), 3u);
  EXPECT_TRUE(has_cut(d.cuts, {4, 1.5}, {4, 2.5}));
  EXPECT_TRUE(has_cut(d.cuts, {8, 1.5}, {8, 2.5}));
  expect_valid(s, f, d);
}

TEST(Decompose, MaxCutsCapsTheCutsAndCountsTheUnresolved) {
  const Shape s = shape_of(kDumbbell);
  const FeatureSet f = minima(s, {{{4, 1.5}, 0.2}, {{8, 1.5}, 0.2}, {{8, 2.5}, 0.2}, {{4, 2.5}, 0.2}});
  DecomposeOptions o;
  o.max_cuts = 1;
  const Decomposition one = decompose(s, f, o);
  EXPECT_EQ(one.cuts.size(), 1u);
  EXPECT_EQ(one.stats.unresolved, 2);
  o.max_cuts = 0;
  const Decomposition none = decompose(s, f, o);
  EXPECT_TRUE(none.cuts.empty());
  EXPECT_EQ(none.stats.unresolved, 4);
  o.max_cuts = -2;
  EXPECT_THROW(decompose(s, f, o), InputError);
  o.max_cuts = -1;
  o.tau = std::nan("");
  EXPECT_THROW(decompose(s, f, o), InputError);
}

TEST(Decompose, HoleStaysAHoleWithoutMinimaOnIt) {
  const Shape s = shape_of(kElbow, {{{0.5, 0.5}, {0.5, 1}, {1, 1}, {1, 0.5}}});
  const FeatureSet f = minima(s, {{{2, 2}, 0.2}});
  const Decomposition d = decompose(s, f);
  EXPECT_EQ(d.stats.unresolved, 0);
  EXPECT_EQ(check(s, f, d), "");
  double total = 0;
  for (const Polygon& c : d.components) total += area(c);
  EXPECT_NEAR(total, area(s.polygon), 1e-9);
}

TEST(Decompose, IsDeterministic) {
  const Shape s = shape_of(kPlus);
  const FeatureSet f = minima(s, {{{1, 1}, 0.2}, {{-1, 1}, 0.3}, {{-1, -1}, 0.2}, {{1, -1}, 0.25}});
  const Decomposition a = decompose(s, f);
  const Decomposition b = decompose(s, f);
  ASSERT_EQ(a.cuts.size(), b.cuts.size());
  for (std::size_t i = 0; i < a.cuts.size(); ++i) {
    EXPECT_EQ(a.cuts[i].from, b.cuts[i].from);
    EXPECT_EQ(a.cuts[i].to, b.cuts[i].to);
  }
}

// Real silhouettes end to end: every stage's invariants on the paper's data.
TEST(DecomposeData, MpegSilhouettesDecomposeValidly) {
  ALPHADECOMP_REQUIRE_DATA("mpeg7");
  for (const char* name : {"octopus-1", "dog-1", "beetle-1", "fly-1"}) {
    SCOPED_TRACE(name);
    const Shape s = normalize(trace(read_image((data_path_ / (std::string(name) + ".gif")).string())));
    const FeatureSet f = features(s);
    const Decomposition d = decompose(s, f);
    EXPECT_EQ(check(s, f, d), "");
    // A few minima have no diagonal of P~ inside their reflex angle at all.
    EXPECT_LE(d.stats.unresolved, 2);
    EXPECT_GE(d.components.size(), 4u);
    EXPECT_LE(d.components.size(), 25u);
    EXPECT_GT(d.stats.rejected, 0);
    EXPECT_LE(d.stats.improper + d.stats.rejected, d.stats.candidates);
  }
}

}  // namespace
}  // namespace alphadecomp
