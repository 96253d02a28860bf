// Part cuts (the cut rule of the natural preset): strength, the greedy, its
// invariant checker, and the natural preset end to end on real data.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <utility>
#include <filesystem>
#include <initializer_list>
#include <string>
#include <vector>

#include "alphadecomp/alphadecomp.hpp"
#include "alphadecomp/part_cuts.hpp"
#include "test_util.hpp"

namespace alphadecomp {
namespace {

namespace fs = std::filesystem;
using testing::files_in;

Shape shape_of(Ring outer) { return normalize(Polygon{std::move(outer), {}}); }

VertexRef vertex_at(const Shape& s, Point q) {
  for (std::size_t k = 0; k < s.polygon.boundary_count(); ++k) {
    const Ring& r = s.polygon.boundary(k);
    for (std::size_t i = 0; i < r.size(); ++i)
      if (r[i] == q) return {static_cast<int>(k), static_cast<int>(i)};
  }
  ADD_FAILURE() << "no vertex at (" << q.x << ", " << q.y << ")";
  return {};
}

// A hand-made feature set: the listed minima with their concavities.
FeatureSet minima(const Shape& s, const std::vector<std::pair<Point, double>>& list) {
  FeatureSet f;
  for (std::size_t k = 0; k < s.polygon.boundary_count(); ++k) f.in_pocket.emplace_back(s.polygon.boundary(k).size(), 0);
  for (const auto& [at, c] : list) {
    Feature feature;
    feature.vertex = vertex_at(s, at);
    feature.point = at;
    feature.concavity = c;
    f.minima.push_back(feature);
  }
  std::sort(f.minima.begin(), f.minima.end(),
            [](const Feature& a, const Feature& b) { return a.concavity > b.concavity; });
  return f;
}

// The diagonal between two vertices of s, as part_cuts() writes it.
Cut make_cut(const Shape& s, const FeatureSet&, VertexRef from, VertexRef to) {
  if (to < from) std::swap(from, to);
  Cut c;
  c.from = from;
  c.to = to;
  c.a = s.polygon.boundary(static_cast<std::size_t>(from.boundary))[static_cast<std::size_t>(from.index)];
  c.b = s.polygon.boundary(static_cast<std::size_t>(to.boundary))[static_cast<std::size_t>(to.index)];
  return c;
}

bool has_cut(const std::vector<Cut>& cuts, Point a, Point b) {
  return std::any_of(cuts.begin(), cuts.end(),
                     [&](const Cut& c) { return (c.a == a && c.b == b) || (c.a == b && c.b == a); });
}

Decomposition by_part_cuts(const Shape& s, const FeatureSet& f, const PartCutOptions& o = {}) {
  DecomposeOptions d;
  d.rule = CutRule::PartCuts;
  d.parts = o;
  return decompose(s, f, d);
}

// A body 10 x 6 with a limb 2 wide and 6 long on top: the limb's base corners
// are the two minima, and the cut between them (length 2) is the limb cut.
const Ring kBodyWithLimb = {{0, 0}, {10, 0}, {10, 6}, {6, 6}, {6, 12}, {4, 12}, {4, 6}, {0, 6}};
// A rectangle bent into a U: the one reflex corner inside the bend at (2, 2).
const Ring kElbow = {{0, 0}, {6, 0}, {6, 2}, {2, 2}, {2, 6}, {0, 6}};

TEST(PartCutStrength, CountsTheConcavitiesOfReflexEndsOverTheLength) {
  const Shape s = shape_of(kBodyWithLimb);
  const FeatureSet f = minima(s, {{{4, 6}, 0.3}, {{6, 6}, 0.2}});
  const double d = s.diameter;
  const VertexRef a = vertex_at(s, {4, 6}), b = vertex_at(s, {6, 6}), corner = vertex_at(s, {10, 0});
  EXPECT_NEAR(part_cut_strength(s, f, a, b, {}), (0.3 + 0.2) / (2 / d), 1e-12);
  // A vertex that is no minimum adds nothing.
  EXPECT_NEAR(part_cut_strength(s, f, b, corner, {}), 0.2 / (std::hypot(4.0, 6.0) / d), 1e-12);
  // Below the noise floor a minimum counts as no concavity.
  PartCutOptions o;
  o.min_concavity = 0.25;
  EXPECT_NEAR(part_cut_strength(s, f, a, b, {}, o), 0.3 / (2 / d), 1e-12);
}

TEST(PartCutStrength, AnEndResolvedByAMadeCutNoLongerCounts) {
  const Shape s = shape_of(kBodyWithLimb);
  const FeatureSet f = minima(s, {{{4, 6}, 0.3}, {{6, 6}, 0.2}});
  const VertexRef a = vertex_at(s, {4, 6}), b = vertex_at(s, {6, 6});
  const VertexRef below = vertex_at(s, {10, 0});
  const std::vector<Cut> made = {make_cut(s, f, a, b)};
  // The limb cut continues both corners' edges: each is left with 90 and 180
  // degrees, so no angle above pi remains at either end.
  EXPECT_EQ(part_cut_strength(s, f, b, below, made), 0.0);
  EXPECT_EQ(part_cut_strength(s, f, a, vertex_at(s, {0, 0}), made), 0.0);
}

TEST(PartCutStrength, CountsOnlyInsideTheAngleAboveThePiThatIsLeft) {
  // The elbow's reflex corner (2, 2) is 270 degrees. A made cut to (0, 0)
  // splits it into 135 + 135: resolved. A made cut to (6, 0) instead leaves
  // an angle above pi only on the side of (0, 6).
  const Shape s = shape_of(kElbow);
  const FeatureSet f = minima(s, {{{2, 2}, 0.2}});
  const VertexRef v = vertex_at(s, {2, 2});
  EXPECT_EQ(part_cut_strength(s, f, v, vertex_at(s, {0, 6}), {make_cut(s, f, v, vertex_at(s, {0, 0}))}), 0.0);
  const std::vector<Cut> made = {make_cut(s, f, v, vertex_at(s, {6, 0}))};
  EXPECT_GT(part_cut_strength(s, f, v, vertex_at(s, {0, 0}), made), 0.0);
  EXPECT_GT(part_cut_strength(s, f, v, vertex_at(s, {0, 6}), made), 0.0);
}

TEST(PartCutStrength, WithResolveEndsCountsAnEndOnlyWhenTheCutResolvesIt) {
  // From the elbow's 270-degree corner, the cut to (0, 0) leaves 135 + 135
  // (resolved); the cut to (6, 0) leaves about 243 degrees on one side.
  const Shape s = shape_of(kElbow);
  const FeatureSet f = minima(s, {{{2, 2}, 0.2}});
  const VertexRef v = vertex_at(s, {2, 2});
  PartCutOptions o;
  o.resolve_ends = true;
  EXPECT_NEAR(part_cut_strength(s, f, v, vertex_at(s, {0, 0}), {}, o), 0.2 / (std::hypot(2.0, 2.0) / s.diameter),
              1e-12);
  EXPECT_EQ(part_cut_strength(s, f, v, vertex_at(s, {6, 0}), {}, o), 0.0);
  EXPECT_GT(part_cut_strength(s, f, v, vertex_at(s, {6, 0}), {}), 0.0);
  // Once resolved, the corner counts for no further cut.
  EXPECT_EQ(part_cut_strength(s, f, v, vertex_at(s, {0, 6}), {make_cut(s, f, v, vertex_at(s, {0, 0}))}, o), 0.0);
}

TEST(PartCuts, CutsTheLimbOffAtItsBaseAndNothingElse) {
  const Shape s = shape_of(kBodyWithLimb);
  const FeatureSet f = minima(s, {{{4, 6}, 0.3}, {{6, 6}, 0.3}});
  PartCutStats stats;
  const std::vector<Cut> cuts = part_cuts(s, f, {}, &stats);
  ASSERT_EQ(cuts.size(), 1u);
  EXPECT_TRUE(has_cut(cuts, {4, 6}, {6, 6}));
  EXPECT_EQ(stats.made, 1);
  EXPECT_GE(stats.candidates, 1);
  const Decomposition d = by_part_cuts(s, f);
  EXPECT_EQ(d.components.size(), 2u);
  DecomposeOptions o;
  o.rule = CutRule::PartCuts;
  EXPECT_EQ(check(s, f, d, o), "");
}

TEST(PartCuts, MakesNoCutBelowTheLeastStrength) {
  const Shape s = shape_of(kBodyWithLimb);
  const FeatureSet f = minima(s, {{{4, 6}, 0.3}, {{6, 6}, 0.3}});
  PartCutOptions o;
  o.min_strength = 1.01 * part_cut_strength(s, f, vertex_at(s, {4, 6}), vertex_at(s, {6, 6}), {});
  EXPECT_TRUE(part_cuts(s, f, o).empty());
  o.min_strength *= 0.98;
  EXPECT_EQ(part_cuts(s, f, o).size(), 1u);
  // Too short to be made.
  o.min_length = 2.5 / s.diameter;
  EXPECT_TRUE(part_cuts(s, f, o).empty());
}

TEST(PartCuts, MakesNoCutThatLeavesAPartBelowTheLeastArea) {
  // The limb is 12 of the shape's 72: one sixth.
  const Shape s = shape_of(kBodyWithLimb);
  const FeatureSet f = minima(s, {{{4, 6}, 0.3}, {{6, 6}, 0.3}});
  PartCutOptions o;
  // Strong enough for the limb cut alone.
  o.min_strength = 0.9 * part_cut_strength(s, f, vertex_at(s, {4, 6}), vertex_at(s, {6, 6}), {});
  o.min_part_area = 0.17;
  EXPECT_TRUE(part_cuts(s, f, o).empty());
  EXPECT_EQ(check_part_cuts(s, f, {}, o), "");
  o.min_part_area = 0.16;
  const std::vector<Cut> cuts = part_cuts(s, f, o);
  ASSERT_EQ(cuts.size(), 1u);
  EXPECT_TRUE(has_cut(cuts, {4, 6}, {6, 6}));
  EXPECT_NE(check_part_cuts(s, f, {}, o).find("left out"), std::string::npos);
  // On random stars every part keeps the least area, and check() agrees.
  DecomposeOptions d;
  d.rule = CutRule::PartCuts;
  d.parts.min_part_area = 0.05;
  for (unsigned seed = 1; seed <= 20; ++seed) {
    const Shape star = normalize(testing::random_star(seed, 32, 40, 100));
    const FeatureSet sf = features(star);
    const Decomposition dec = decompose(star, sf, d);
    EXPECT_EQ(check(star, sf, dec, d), "") << "seed " << seed;
    for (const Polygon& c : dec.components) EXPECT_GE(area(c), 0.05 * area(star.polygon) * (1 - 1e-9)) << "seed " << seed;
  }
}

TEST(PartCuts, NoMinimaNoCuts) {
  const Shape s = shape_of(kBodyWithLimb);
  EXPECT_TRUE(part_cuts(s, minima(s, {})).empty());
  EXPECT_EQ(by_part_cuts(s, minima(s, {})).components.size(), 1u);
}

TEST(PartCuts, RejectsInvalidOptions) {
  const Shape s = shape_of(kBodyWithLimb);
  const FeatureSet f = minima(s, {});
  for (double bad : {0.0, -1.0, std::nan("")}) {
    PartCutOptions o;
    o.min_strength = bad;
    EXPECT_THROW(part_cuts(s, f, o), InputError);
  }
  PartCutOptions o;
  o.min_concavity = -0.1;
  EXPECT_THROW(part_cuts(s, f, o), InputError);
  o = {};
  o.min_length = -0.1;
  EXPECT_THROW(part_cuts(s, f, o), InputError);
  for (double bad : {-0.1, 0.6, std::nan("")}) {
    o = {};
    o.min_part_area = bad;
    EXPECT_THROW(part_cuts(s, f, o), InputError);
  }
}

TEST(CheckPartCuts, FindsACutThatWasLeftOutAndACutBetweenNonMinima) {
  const Shape s = shape_of(kBodyWithLimb);
  const FeatureSet f = minima(s, {{{4, 6}, 0.3}, {{6, 6}, 0.3}});
  EXPECT_EQ(check_part_cuts(s, f, part_cuts(s, f)), "");
  EXPECT_NE(check_part_cuts(s, f, {}).find("left out"), std::string::npos);
  const std::vector<Cut> odd = {make_cut(s, f, vertex_at(s, {0, 0}), vertex_at(s, {10, 6}))};
  EXPECT_NE(check_part_cuts(s, f, odd).find("no pocket minima"), std::string::npos);
  // check() runs it for the part-cut rule.
  Decomposition d = by_part_cuts(s, f);
  d.cuts.clear();
  d.components = split(s.polygon, d.cuts);
  DecomposeOptions o;
  o.rule = CutRule::PartCuts;
  EXPECT_NE(check(s, f, d, o).find("left out"), std::string::npos);
}

// Seeded property test on random stars with their real features: the result
// passes check() with the part-cut rule, and it does not depend on the order
// of the features.
TEST(PartCuts, RandomStarsPassTheCheckerAndAreDeterministic) {
  DecomposeOptions o;
  o.rule = CutRule::PartCuts;
  for (unsigned seed = 1; seed <= 40; ++seed) {
    const Shape s = normalize(testing::random_star(seed, 24 + static_cast<int>(seed % 5) * 8, 40, 100));
    const FeatureSet f = features(s);
    const Decomposition d = decompose(s, f, o);
    EXPECT_EQ(check(s, f, d, o), "") << "seed " << seed;
    FeatureSet reversed = f;
    std::reverse(reversed.minima.begin(), reversed.minima.end());
    const Decomposition again = decompose(s, reversed, o);
    ASSERT_EQ(again.cuts.size(), d.cuts.size()) << "seed " << seed;
    for (std::size_t i = 0; i < d.cuts.size(); ++i) {
      EXPECT_EQ(again.cuts[i].from, d.cuts[i].from) << "seed " << seed;
      EXPECT_EQ(again.cuts[i].to, d.cuts[i].to) << "seed " << seed;
    }
  }
}

// The natural preset on every shape of the human-decomposition data and on
// every MPEG-7 image: the checker passes and the area is kept.
void natural_on(const std::vector<fs::path>& files) {
  const Options o = preset_options(Preset::Natural);
  for (const fs::path& f : files) {
    const Shape s = normalize(load(f.string()).front());
    const Result r = decompose(s, o);
    EXPECT_EQ(check(s, r.features, r.decomposition, o.decompose), "") << f;
    double total = 0;
    for (const Polygon& c : r.decomposition.components) total += area(c);
    EXPECT_NEAR(total, area(s.polygon), 1e-9 * area(s.polygon)) << f;
  }
}

TEST(NaturalPresetData, EveryShapeOfTheHumanDecompositionSplit) {
  const fs::path dir = testing::data_dir();
  if (dir.empty() || !fs::is_directory(dir / "shape-structure" / "Shapes"))
    GTEST_SKIP() << "../shared/data/shape-structure not found";
  const auto files = files_in(dir / "shape-structure" / "Shapes", ".json");
  ASSERT_GE(files.size(), 500u);
  natural_on(files);
}

TEST(NaturalPresetData, EveryMpeg7Image) {
  const fs::path dir = testing::data_dir();
  if (dir.empty() || !fs::is_directory(dir / "mpeg7")) GTEST_SKIP() << "../shared/data/mpeg7 not found";
  const auto files = files_in(dir / "mpeg7", ".gif");
  ASSERT_EQ(files.size(), 1400u);
  natural_on(files);
}

TEST(Presets, PaperIsTheDefaultOptionsAndNaturalUsesPartCuts) {
  const Options paper = preset_options(Preset::Paper);
  const Options defaults;
  EXPECT_EQ(paper.decompose.rule, defaults.decompose.rule);
  EXPECT_EQ(paper.decompose.tau, defaults.decompose.tau);
  EXPECT_EQ(paper.features.alpha_steps, defaults.features.alpha_steps);
  const Options natural = preset_options(Preset::Natural);
  EXPECT_EQ(natural.decompose.rule, CutRule::PartCuts);
  EXPECT_EQ(natural.decompose.parts.min_strength, 0.3);
  EXPECT_EQ(natural.decompose.parts.min_part_area, 0.01);
  EXPECT_FALSE(natural.decompose.parts.resolve_ends);
  EXPECT_EQ(natural.preset, Preset::Natural);
  EXPECT_EQ(natural.method, Method::Alpha);
}

// Every option enum round-trips through its name, and an unknown name is
// refused naming the option and its choices.
template <class E>
void expect_names(E (*parse)(const std::string&), std::initializer_list<std::pair<E, const char*>> names) {
  for (const auto& [value, name] : names) {
    EXPECT_STREQ(to_string(value), name);
    EXPECT_EQ(parse(name), value) << name;
  }
  EXPECT_THROW(parse("Medial"), InputError);
  EXPECT_THROW(parse(""), InputError);
}

TEST(OptionNames, EachEnumRoundTripsThroughTheNamesOfTheCommandLine) {
  expect_names(parse_preset, {{Preset::Paper, "paper"}, {Preset::Natural, "natural"}});
  expect_names(parse_method, {{Method::Alpha, "alpha"}, {Method::Acd, "acd"}});
  expect_names(parse_engine, {{Engine::Medial, "medial"}, {Engine::Convolution, "convolution"}});
  expect_names(parse_solver, {{Solver::DynamicProgram, "dp"}, {Solver::Exact, "exact"}});
  expect_names(parse_cut_rule, {{CutRule::Paper, "paper"}, {CutRule::PartCuts, "parts"}});
  expect_names(parse_acd_measure,
               {{AcdMeasure::StraightLine, "sl"}, {AcdMeasure::ShortestPath, "sp"}, {AcdMeasure::Hybrid, "hybrid"}});
  try {
    parse_solver("glpk");
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "solver: 'glpk' is not one of dp, exact");
  }
}

}  // namespace
}  // namespace alphadecomp
