// Concavity (Eq. 1, Eq. 2), the pocket hierarchy and persistence across alpha.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "alphadecomp/errors.hpp"
#include "alphadecomp/features.hpp"
#include "alphadecomp/geometry.hpp"
#include "alphadecomp/trace.hpp"
#include "test_util.hpp"

namespace alphadecomp {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

Shape make_shape(const Ring& outer) {
  Polygon p;
  p.outer = outer;
  Shape s = normalize(p);
  EXPECT_EQ(s.polygon.outer, outer) << "test polygon must already be normalised";
  return s;
}

Point vertex(const Shape& s, int i) { return s.polygon.outer[i]; }

// A bridge resting on two vertices of the outer boundary, pocket i..j.
AlphaBridge vertex_bridge(const Shape& s, int i, int j) {
  AlphaBridge b;
  b.a = vertex(s, i);
  b.b = vertex(s, j);
  b.center = Point{(b.a.x + b.b.x) / 2, (b.a.y + b.b.y) / 2};
  b.source_a = Source{Source::Kind::Vertex, 0, i};
  b.source_b = Source{Source::Kind::Vertex, 0, j};
  b.pocket = Pocket{0, i, j};
  return b;
}

Point along(const Shape& s, int edge, double t) {
  const Ring& r = s.polygon.outer;
  const Point u = r[edge];
  const Point v = r[(edge + 1) % r.size()];
  return Point{u.x + t * (v.x - u.x), u.y + t * (v.y - u.y)};
}

// A bridge tangent to two edges of the outer boundary.
AlphaBridge edge_bridge(const Shape& s, int ea, double ta, int eb, double tb) {
  AlphaBridge b;
  b.a = along(s, ea, ta);
  b.b = along(s, eb, tb);
  b.center = Point{(b.a.x + b.b.x) / 2, (b.a.y + b.b.y) / 2};
  b.source_a = Source{Source::Kind::Edge, 0, ea};
  b.source_b = Source{Source::Kind::Edge, 0, eb};
  const int n = static_cast<int>(s.polygon.outer.size());
  b.pocket = Pocket{0, (ea + 1) % n, eb};
  return b;
}

const Feature* feature_at(const FeatureSet& fs, VertexRef v) {
  for (const Feature& f : fs.minima)
    if (f.vertex == v) return &f;
  return nullptr;
}

int feature_id(const FeatureSet& fs, VertexRef v) {
  for (std::size_t i = 0; i < fs.minima.size(); ++i)
    if (fs.minima[i].vertex == v) return static_cast<int>(i);
  return -1;
}

bool alive_at(const Feature& f, double alpha) { return f.alpha_birth <= alpha && alpha < f.alpha_death; }

// The invariants every hierarchy must satisfy; "" or the first violation.
std::string check_hierarchy(const Shape& shape, const PocketHierarchy& h, double tol = 1e-12) {
  std::ostringstream err;
  const auto& fs = h.features;
  const double D = shape.diameter;
  for (std::size_t i = 1; i < fs.minima.size(); ++i) {
    const Feature& l = fs.minima[i - 1];
    const Feature& r = fs.minima[i];
    if (l.concavity < r.concavity || (l.concavity == r.concavity && !(l.vertex < r.vertex)))
      return "features out of order at " + std::to_string(i);
  }
  // Per-sample concavity of each alive feature: its deepest pocket.
  std::vector<std::map<int, double>> per_sample(h.pockets.size());
  for (std::size_t s = 0; s < h.pockets.size(); ++s) {
    const auto& nodes = h.pockets[s];
    for (std::size_t j = 0; j < nodes.size(); ++j) {
      const PocketNode& n = nodes[j];
      const Point m = shape.polygon.boundary(n.minimum.boundary)[n.minimum.index];
      if (n.concavity + tol < distance_to_segment(m, n.bridge.a, n.bridge.b) / D)
        err << "sample " << s << " node " << j << ": concavity below its minimum's distance\n";
      if (n.parent >= 0 && nodes[n.parent].concavity + tol < n.concavity)
        err << "sample " << s << " node " << j << ": parent shallower than child\n";
      if (n.next >= 0 && h.pockets[s + 1][n.next].concavity + tol < n.concavity)
        err << "sample " << s << " node " << j << ": next-alpha parent shallower (Eq. 2)\n";
      if (n.feature >= 0) {
        if (fs.minima[n.feature].vertex != n.minimum) err << "node feature vertex mismatch\n";
        if (!alive_at(fs.minima[n.feature], fs.alphas[s])) err << "node points to a dead feature\n";
        auto& v = per_sample[s][n.feature];
        v = std::max(v, n.concavity);
      }
    }
    if (!err.str().empty()) return err.str();
  }
  for (std::size_t f = 0; f < fs.minima.size(); ++f) {
    const Feature& feat = fs.minima[f];
    double last = -1;
    for (std::size_t s = 0; s < h.pockets.size(); ++s) {
      if (!alive_at(feat, fs.alphas[s])) continue;
      // A revived minimum has samples between its death and its return with no pocket.
      auto it = per_sample[s].find(static_cast<int>(f));
      if (it == per_sample[s].end()) continue;
      if (it->second + tol < last)
        return "Lemma 4.9 violated: feature " + std::to_string(f) + " at alpha " + std::to_string(fs.alphas[s]) +
               " has concavity " + std::to_string(it->second) + " < " + std::to_string(last);
      last = it->second;
    }
    if (std::abs(last - feat.concavity) > tol) return "feature " + std::to_string(f) + " concavity is not its last";
    if (feat.parent >= 0 && !alive_at(fs.minima[feat.parent], feat.alpha_death))
      return "feature " + std::to_string(f) + " has a parent that is not alive at its death";
    if (feat.survives() && feat.parent != -1) return "survivor with a parent";
  }
  return "";
}

// Square with a V notch in its top edge, depth 4; vertex 4 is the notch bottom.
Ring notch_ring() { return {{0, 0}, {10, 0}, {10, 10}, {6, 10}, {5, 6}, {4, 10}, {0, 10}}; }

// Three slots of depth 6 (vertices 4, 5), 8 (8, 9) and 4 (12, 13).
Ring comb_ring() {
  return {{0, 0},  {14, 0}, {14, 10}, {12, 10}, {12, 4}, {10, 4}, {10, 10}, {8, 10},
          {8, 2},  {6, 2},  {6, 10},  {4, 10},  {4, 6},  {2, 6},  {2, 10},  {0, 10}};
}

// A bay (floor at y = 4) with a slanted notch (bottom (8, 1)) in its floor.
Ring bay_ring() {
  return {{0, 0}, {20, 0}, {20, 10}, {16, 10}, {16, 4}, {12, 4}, {8, 1}, {10, 4}, {4, 4}, {4, 10}, {0, 10}};
}

TEST(Features, NotchInSquareHasOneFeatureAtNotchDepth) {
  const Shape s = make_shape(notch_ring());
  const auto h = pocket_hierarchy(s, {0.5}, {{vertex_bridge(s, 3, 5)}});
  EXPECT_EQ(check_hierarchy(s, h), "");
  ASSERT_EQ(h.features.minima.size(), 1u);
  const Feature& f = h.features.minima[0];
  EXPECT_EQ(f.vertex, (VertexRef{0, 4}));
  EXPECT_EQ(f.point, (Point{5, 6}));
  EXPECT_NEAR(f.concavity, 4.0 / s.diameter, 1e-12);
  EXPECT_NEAR(s.diameter, 10 * std::sqrt(2.0), 1e-9);
  EXPECT_TRUE(f.survives());
  EXPECT_EQ(f.alpha_birth, 0.5);
  EXPECT_EQ(h.features.in_pocket[0], (std::vector<char>{0, 0, 0, 0, 1, 0, 0}));
}

TEST(Features, NotchBridgeMovingOutwardDeepensOneSurvivor) {
  const Shape s = make_shape(notch_ring());
  // Edge 3 runs (6,10) -> (5,6), edge 4 runs (5,6) -> (4,10).
  const std::vector<std::vector<AlphaBridge>> b = {
      {edge_bridge(s, 3, 0.75, 4, 0.25)}, {edge_bridge(s, 3, 0.5, 4, 0.5)}, {vertex_bridge(s, 3, 5)}};
  const auto h = pocket_hierarchy(s, {0.1, 0.2, 0.4}, b);
  EXPECT_EQ(check_hierarchy(s, h), "");
  ASSERT_EQ(h.features.minima.size(), 1u);
  EXPECT_NEAR(h.pockets[0][0].concavity * s.diameter, 1.0, 1e-12);
  EXPECT_NEAR(h.pockets[1][0].concavity * s.diameter, 2.0, 1e-12);
  EXPECT_NEAR(h.pockets[2][0].concavity * s.diameter, 4.0, 1e-12);
  EXPECT_EQ(h.pockets[0][0].next, 0);
  EXPECT_EQ(h.pockets[1][0].next, 0);
  EXPECT_EQ(h.pockets[2][0].next, -1);
  const Feature& f = h.features.minima[0];
  EXPECT_EQ(f.vertex, (VertexRef{0, 4}));
  EXPECT_TRUE(f.survives());
  EXPECT_EQ(f.alpha_birth, 0.1);
  EXPECT_NEAR(f.concavity, 4.0 / s.diameter, 1e-12);
}

TEST(Features, SourceNamesMayBeSwapped) {
  const Shape s = make_shape(notch_ring());
  AlphaBridge b = edge_bridge(s, 3, 0.5, 4, 0.5);
  std::swap(b.source_a, b.source_b);
  const auto h = pocket_hierarchy(s, {0.2}, {{b}});
  ASSERT_EQ(h.pockets[0].size(), 1u);
  EXPECT_NEAR(h.pockets[0][0].start, 3.5, 1e-12);
  EXPECT_NEAR(h.pockets[0][0].span, 1.0, 1e-12);
  EXPECT_NEAR(h.features.minima.at(0).concavity * s.diameter, 2.0, 1e-12);
}

TEST(Features, ElbowReflexVertexIsTheMinimumAtEveryAlpha) {
  // Reflex vertex 3 at (4, 4); edges 2 (10,4)->(4,4) and 3 (4,4)->(4,10).
  const Shape s = make_shape({{0, 0}, {10, 0}, {10, 4}, {4, 4}, {4, 10}, {0, 10}});
  const std::vector<double> alphas = {0.05, 0.1, 0.3, 1.0};
  const std::vector<std::vector<AlphaBridge>> b = {{edge_bridge(s, 2, 0.9, 3, 0.1)},
                                                   {edge_bridge(s, 2, 0.8, 3, 0.2)},
                                                   {edge_bridge(s, 2, 0.4, 3, 0.6)},
                                                   {vertex_bridge(s, 2, 4)}};
  const auto h = pocket_hierarchy(s, alphas, b);
  EXPECT_EQ(check_hierarchy(s, h), "");
  for (const auto& sample : h.pockets) {
    ASSERT_EQ(sample.size(), 1u);
    EXPECT_EQ(sample[0].minimum, (VertexRef{0, 3}));
    EXPECT_EQ(sample[0].feature, 0);
  }
  ASSERT_EQ(h.features.minima.size(), 1u);
  EXPECT_TRUE(h.features.minima[0].survives());
  // At alpha = 1 the bridge is the hull edge (10,4)-(4,10): depth 6 / sqrt(2).
  EXPECT_NEAR(h.features.minima[0].concavity * s.diameter, 6 / std::sqrt(2.0), 1e-12);
}

TEST(Features, CombSlotsDieIntoTheDeepestSlot) {
  const Shape s = make_shape(comb_ring());
  const std::vector<std::vector<AlphaBridge>> b = {
      {vertex_bridge(s, 3, 6), vertex_bridge(s, 7, 10), vertex_bridge(s, 11, 14)}, {vertex_bridge(s, 2, 15)}};
  const auto h = pocket_hierarchy(s, {0.1, 0.5}, b);
  EXPECT_EQ(check_hierarchy(s, h), "");
  const auto& fs = h.features;
  ASSERT_EQ(fs.minima.size(), 3u);
  // Equal depths inside a slot, feet symmetric on its bridge: the corner
  // farther from P's centroid (6.85, 4.38) is the minimum.
  EXPECT_EQ(fs.minima[0].vertex, (VertexRef{0, 8}));
  EXPECT_EQ(fs.minima[1].vertex, (VertexRef{0, 4}));
  EXPECT_EQ(fs.minima[2].vertex, (VertexRef{0, 13}));
  EXPECT_NEAR(fs.minima[0].concavity * s.diameter, 8, 1e-12);
  EXPECT_NEAR(fs.minima[1].concavity * s.diameter, 6, 1e-12);
  EXPECT_NEAR(fs.minima[2].concavity * s.diameter, 4, 1e-12);
  EXPECT_TRUE(fs.minima[0].survives());
  for (int i : {1, 2}) {
    EXPECT_EQ(fs.minima[i].alpha_death, 0.5);
    EXPECT_EQ(fs.minima[i].parent, feature_id(fs, {0, 8}));
    EXPECT_EQ(fs.minima[i].alpha_birth, 0.1);
  }
  for (const PocketNode& n : h.pockets[0]) EXPECT_EQ(n.next, 0);
  EXPECT_EQ(h.pockets[1][0].minimum, (VertexRef{0, 8}));
  // The whole comb top is inside the alpha = 0.5 pocket; the hull corners are not.
  std::vector<char> expect(16, 1);
  expect[0] = expect[1] = expect[2] = expect[15] = 0;
  EXPECT_EQ(fs.in_pocket[0], expect);
}

TEST(Features, NestedPocketsWithinOneAlpha) {
  const Shape s = make_shape(comb_ring());
  const auto h = pocket_hierarchy(
      s, {0.3},
      {{vertex_bridge(s, 2, 15), vertex_bridge(s, 3, 6), vertex_bridge(s, 7, 10), vertex_bridge(s, 11, 14)}});
  EXPECT_EQ(check_hierarchy(s, h), "");
  const auto& nodes = h.pockets[0];
  ASSERT_EQ(nodes.size(), 4u);
  EXPECT_EQ(nodes[0].parent, -1);
  for (int i : {1, 2, 3}) EXPECT_EQ(nodes[i].parent, 0);
  EXPECT_EQ(nodes[0].minimum, (VertexRef{0, 8}));
  EXPECT_EQ(nodes[0].feature, nodes[2].feature);
  // Every slot minimum is a pocket minimum at the last sample.
  EXPECT_EQ(h.features.minima.size(), 3u);
  for (const Feature& f : h.features.minima) EXPECT_TRUE(f.survives());
}

TEST(Features, PocketContainedInNothingDiesWithoutParent) {
  const Shape s = make_shape(comb_ring());
  const std::vector<std::vector<AlphaBridge>> b = {
      {vertex_bridge(s, 3, 6), vertex_bridge(s, 7, 10), vertex_bridge(s, 11, 14)}, {vertex_bridge(s, 7, 10)}};
  const auto h = pocket_hierarchy(s, {0.1, 0.5}, b);
  EXPECT_EQ(check_hierarchy(s, h), "");
  const auto& fs = h.features;
  ASSERT_EQ(fs.minima.size(), 3u);
  EXPECT_TRUE(feature_at(fs, {0, 8})->survives());
  for (VertexRef v : {VertexRef{0, 4}, VertexRef{0, 13}}) {
    const Feature* f = feature_at(fs, v);
    ASSERT_NE(f, nullptr);
    EXPECT_EQ(f->alpha_death, 0.5);
    EXPECT_EQ(f->parent, -1);
  }
  EXPECT_EQ(h.pockets[0][0].next, -1);
  EXPECT_EQ(h.pockets[0][1].next, 0);
}

// Hand computation: the notch's minimum (8, 1) is sqrt(13) from the notch
// bridge (12,4)-(10,4), nearest at its end (10, 4), which is 6 from the bay
// bridge (16,10)-(4,10): Eq. 2 gives 6 + sqrt(13) = 9.606, above the straight
// distance 9 and above the bay floor's reflex corners (6).
TEST(Features, EquationTwoByHand) {
  const Shape s = make_shape(bay_ring());
  const double expect = (6 + std::sqrt(13.0)) / s.diameter;
  // Both bridges at one alpha, and the notch at the smaller alpha only.
  const auto within = pocket_hierarchy(s, {0.3}, {{vertex_bridge(s, 3, 9), vertex_bridge(s, 5, 7)}});
  const auto across = pocket_hierarchy(s, {0.1, 0.3}, {{vertex_bridge(s, 5, 7)}, {vertex_bridge(s, 3, 9)}});
  for (const auto* h : {&within, &across}) {
    EXPECT_EQ(check_hierarchy(s, *h), "");
    const PocketNode& bay = h->pockets.back()[0];
    EXPECT_EQ(bay.minimum, (VertexRef{0, 6}));
    EXPECT_NEAR(bay.concavity, expect, 1e-12);
    ASSERT_EQ(h->features.minima.size(), 1u);
    EXPECT_NEAR(h->features.minima[0].concavity, expect, 1e-12);
    EXPECT_TRUE(h->features.minima[0].survives());
  }
  EXPECT_NEAR(within.pockets[0][1].concavity * s.diameter, std::sqrt(13.0), 1e-12);
  EXPECT_EQ(within.pockets[0][1].parent, 0);
  EXPECT_EQ(across.features.minima[0].alpha_birth, 0.1);
  // Without the notch bridge the bay is measured by Eq. 1: straight distance 9.
  const auto alone = pocket_hierarchy(s, {0.3}, {{vertex_bridge(s, 3, 9)}});
  EXPECT_NEAR(alone.pockets[0][0].concavity * s.diameter, 9.0, 1e-12);
  EXPECT_EQ(alone.pockets[0][0].minimum, (VertexRef{0, 6}));
}

// A bay under the slanted bridge (16,10)-(4,7) with a flat-bottomed notch in
// its floor: the notch's corners (12,1) and (10,1) are both 3 below the notch
// bridge (12,4)-(10,4). Eq. 2 continues from each tied corner's foot; the bay
// takes the longer path, through (12,4), 60 / sqrt(153) from its bridge. The
// mirror image numbers the corners the other way round and must give the same
// concavity at the mirrored corner.
TEST(Features, TiedMinimaContinueByTheLongerPath) {
  const Ring bay{{0, 0}, {20, 0}, {20, 10}, {16, 10}, {16, 4}, {12, 4},
                 {12, 1}, {10, 1}, {10, 4}, {4, 4},  {4, 7},  {0, 7}};
  const Ring mirrored{{0, 0}, {20, 0}, {20, 7}, {16, 7}, {16, 4}, {10, 4},
                      {10, 1}, {8, 1}, {8, 4},  {4, 4},  {4, 10}, {0, 10}};
  struct Case {
    const Ring* ring;
    Point deepest;
  };
  for (const Case& c : {Case{&bay, {12, 1}}, Case{&mirrored, {8, 1}}}) {
    const Shape s = make_shape(*c.ring);
    const double expect = (3 + 60 / std::sqrt(153.0)) / s.diameter;
    const auto within = pocket_hierarchy(s, {0.3}, {{vertex_bridge(s, 3, 10), vertex_bridge(s, 5, 8)}});
    const auto across = pocket_hierarchy(s, {0.1, 0.3}, {{vertex_bridge(s, 5, 8)}, {vertex_bridge(s, 3, 10)}});
    for (const auto* h : {&within, &across}) {
      EXPECT_EQ(check_hierarchy(s, *h), "");
      ASSERT_EQ(h->features.minima.size(), 1u);
      const Feature& f = h->features.minima[0];
      EXPECT_EQ(f.point, c.deepest);
      EXPECT_NEAR(f.concavity, expect, 1e-12);
      EXPECT_TRUE(f.survives());
      EXPECT_EQ(f.alpha_birth, h->features.alphas[0]);  // the notch already chose the corner the bay continues
    }
  }
}

TEST(Features, MinimumIsRestrictedToReflexVertices) {
  const Shape s = make_shape(notch_ring());
  // Over vertices 2 (10,10) and 3 (6,10), both convex and farther from the
  // segment (10,0)-(4,10) than the reflex notch bottom 4.
  const auto h = pocket_hierarchy(s, {0.2}, {{vertex_bridge(s, 1, 5)}});
  EXPECT_EQ(h.pockets[0][0].minimum, (VertexRef{0, 4}));
  EXPECT_NEAR(h.pockets[0][0].concavity * s.diameter, distance_to_segment({5, 6}, {10, 0}, {4, 10}), 1e-12);
  // No reflex vertex inside at all: any vertex, the farthest; (10,0) is
  // 100 / sqrt(136) from the segment (0,0)-(6,10), (10,10) only 40 / sqrt(136).
  const auto g = pocket_hierarchy(s, {0.2}, {{vertex_bridge(s, 0, 3)}});
  EXPECT_EQ(g.pockets[0][0].minimum, (VertexRef{0, 1}));
  EXPECT_NEAR(g.pockets[0][0].concavity * s.diameter, 100 / std::sqrt(136.0), 1e-12);
}

TEST(Features, EqualConcavitiesAreOrderedByVertex) {
  // Two identical notches.
  const Shape s = make_shape({{0, 0}, {20, 0}, {20, 10}, {16, 10}, {15, 6}, {14, 10}, {6, 10}, {5, 6}, {4, 10}, {0, 10}});
  const auto fs = pocket_hierarchy(s, {0.2}, {{vertex_bridge(s, 6, 8), vertex_bridge(s, 3, 5)}}).features;
  ASSERT_EQ(fs.minima.size(), 2u);
  EXPECT_EQ(fs.minima[0].vertex, (VertexRef{0, 4}));
  EXPECT_EQ(fs.minima[1].vertex, (VertexRef{0, 7}));
  EXPECT_EQ(fs.minima[0].concavity, fs.minima[1].concavity);
}

TEST(Features, DegenerateBridgesAreLeftOut) {
  const Shape s = make_shape(notch_ring());
  AlphaBridge flat = edge_bridge(s, 0, 0.2, 0, 0.6);  // both tangents on one edge
  const auto h = pocket_hierarchy(s, {0.2}, {{flat, vertex_bridge(s, 3, 5)}});
  ASSERT_EQ(h.pockets[0].size(), 1u);
  EXPECT_EQ(h.pockets[0][0].minimum, (VertexRef{0, 4}));
}

TEST(Features, HierarchyInputsAreChecked) {
  const Shape s = make_shape(notch_ring());
  EXPECT_THROW(pocket_hierarchy(s, {0.1, 0.2}, {{}}), InputError);
  EXPECT_THROW(pocket_hierarchy(s, {0.2, 0.1}, {{}, {}}), InputError);
  EXPECT_THROW(pocket_hierarchy(s, {0.0}, {{}}), InputError);
  AlphaBridge off = vertex_bridge(s, 3, 5);
  off.source_b.index = 99;
  EXPECT_THROW(pocket_hierarchy(s, {0.1}, {{off}}), GeometryError);
  off = vertex_bridge(s, 3, 5);
  off.pocket.boundary = 1;
  EXPECT_THROW(pocket_hierarchy(s, {0.1}, {{off}}), GeometryError);
  const auto empty = pocket_hierarchy(s, {0.1}, {{}});
  EXPECT_TRUE(empty.features.minima.empty());
  EXPECT_EQ(empty.features.in_pocket[0], std::vector<char>(7, 0));
}

TEST(AlphaSamples, ExplicitListIsSortedAndDeduplicated) {
  FeatureOptions o;
  o.alphas = {0.5, 0.1, 0.5, 1.0};
  EXPECT_EQ(alpha_samples(o), (std::vector<double>{0.1, 0.5, 1.0}));
  for (double bad : {0.0, -0.1, std::nan(""), kInf}) {
    o.alphas = {0.2, bad};
    EXPECT_THROW(alpha_samples(o), InputError) << bad;
  }
}

TEST(AlphaSamples, GeometricFromMinToMax) {
  FeatureOptions o;
  const auto a = alpha_samples(o);
  ASSERT_EQ(a.size(), 8u);
  EXPECT_EQ(a.front(), 0.05);
  EXPECT_EQ(a.back(), 1.0);
  for (std::size_t i = 2; i < a.size(); ++i) EXPECT_NEAR(a[i] / a[i - 1], a[1] / a[0], 1e-12);
  EXPECT_NEAR(a[1] / a[0], std::pow(20.0, 1.0 / 7), 1e-12);
  o.alpha_steps = 1;
  EXPECT_EQ(alpha_samples(o), (std::vector<double>{0.05}));
  o.alpha_steps = 0;
  EXPECT_EQ(alpha_samples(o), (std::vector<double>{0.05, 1.0}));
  o.alpha_steps = 3;
  o.alpha_min = o.alpha_max = 0.3;
  EXPECT_EQ(alpha_samples(o), (std::vector<double>{0.3}));
}

TEST(AlphaSamples, InvalidRangesThrow) {
  FeatureOptions o;
  o.alpha_min = 0;
  EXPECT_THROW(alpha_samples(o), InputError);
  o = {};
  o.alpha_max = 0.01;
  EXPECT_THROW(alpha_samples(o), InputError);
  o = {};
  o.alpha_steps = -1;
  EXPECT_THROW(alpha_samples(o), InputError);
  o = {};
  o.alpha_max = kInf;
  EXPECT_THROW(alpha_samples(o), InputError);
}


// --- With the bridge engines -------------------------------------------------

TEST(FeaturesEngine, NotchInSquare) {
  const Shape s = make_shape(notch_ring());
  for (Engine e : {Engine::Medial, Engine::Convolution}) {
    FeatureOptions o;
    o.engine = e;
    const auto h = pocket_hierarchy(s, o);
    EXPECT_EQ(check_hierarchy(s, h), "");
    const FeatureSet& fs = h.features;
    ASSERT_EQ(fs.minima.size(), 1u);
    EXPECT_EQ(fs.minima[0].vertex, (VertexRef{0, 4}));
    EXPECT_TRUE(fs.minima[0].survives());
    // At alpha = 1 the circle rests on the notch's lips.
    EXPECT_NEAR(fs.minima[0].concavity, 4.0 / s.diameter, 1e-9);
    EXPECT_EQ(fs.in_pocket[0], (std::vector<char>{0, 0, 0, 0, 1, 0, 0}));
  }
}

TEST(FeaturesEngine, ElbowReflexVertexSurvivesAtEveryAlpha) {
  const Shape s = make_shape({{0, 0}, {10, 0}, {10, 4}, {4, 4}, {4, 10}, {0, 10}});
  FeatureOptions o;
  o.alpha_steps = 12;
  const auto h = pocket_hierarchy(s, o);
  EXPECT_EQ(check_hierarchy(s, h), "");
  for (const auto& sample : h.pockets) {
    ASSERT_EQ(sample.size(), 1u);
    EXPECT_EQ(sample[0].minimum, (VertexRef{0, 3}));
  }
  ASSERT_EQ(h.features.minima.size(), 1u);
  EXPECT_TRUE(h.features.minima[0].survives());
  EXPECT_EQ(h.features.minima[0].alpha_birth, 0.05);
  EXPECT_NEAR(h.features.minima[0].concavity * s.diameter, 6 / std::sqrt(2.0), 1e-9);
}

TEST(FeaturesEngine, ContinuousModeSamplesEveryCriticalInterval) {
  const Shape s = make_shape(comb_ring());
  FeatureOptions o;
  o.alpha_steps = 0;
  const auto h = pocket_hierarchy(s, o);
  EXPECT_EQ(check_hierarchy(s, h), "");
  const auto& alphas = h.features.alphas;
  EXPECT_EQ(alphas.front(), o.alpha_min);
  EXPECT_EQ(alphas.back(), o.alpha_max);
  const auto critical = critical_alphas(*medial_axis(s), o.alpha_min, o.alpha_max);
  ASSERT_FALSE(critical.empty());
  for (double c : critical) EXPECT_EQ(std::count(alphas.begin(), alphas.end(), c), 0) << c;
  for (std::size_t i = 0; i + 1 < critical.size(); ++i) {
    const auto inside = std::count_if(alphas.begin(), alphas.end(),
                                      [&](double a) { return critical[i] < a && a < critical[i + 1]; });
    EXPECT_EQ(inside, 1) << critical[i];
  }
  // Each slot's two reflex corners start as separate pockets. The teeth end
  // on one line, so every slot keeps its own lip-to-lip bridge up to alpha_max
  // and one corner per slot survives; the deepest slot's is at least 8 deep.
  EXPECT_EQ(h.features.minima.size(), 6u);
  const Feature& top = h.features.minima.at(0);
  EXPECT_TRUE(top.vertex == (VertexRef{0, 8}) || top.vertex == (VertexRef{0, 9}));
  EXPECT_TRUE(top.survives());
  EXPECT_GE(top.concavity * s.diameter, 8 - 1e-9);
  EXPECT_EQ(std::count_if(h.features.minima.begin(), h.features.minima.end(),
                          [](const Feature& f) { return f.survives(); }),
            3);
}

// A square hole's four reflex corners are pocket minima until the hole's
// largest empty circle (radius 2, alpha = 4 / D = 0.141) is too small for the
// alpha-circle; then nothing contains their pockets and they die unparented.
TEST(FeaturesEngine, HoleMinimaDieWhenTheHoleFills) {
  Polygon p;
  p.outer = {{0, 0}, {20, 0}, {20, 20}, {0, 20}};
  p.holes = {{{8, 8}, {8, 12}, {12, 12}, {12, 8}}};
  const Shape s = normalize(p);
  FeatureOptions o;
  o.alphas = {0.05, 0.1, 0.2, 0.5};
  const auto h = pocket_hierarchy(s, o);
  EXPECT_EQ(check_hierarchy(s, h), "");
  const auto& fs = h.features;
  ASSERT_EQ(fs.minima.size(), 4u);
  for (const Feature& f : fs.minima) {
    EXPECT_EQ(f.vertex.boundary, 1);
    EXPECT_EQ(f.alpha_birth, 0.05);
    EXPECT_EQ(f.alpha_death, 0.2);
    EXPECT_EQ(f.parent, -1);
    EXPECT_GT(f.concavity, 0);
    EXPECT_LT(f.concavity * s.diameter, 2 * std::sqrt(2.0));
  }
  EXPECT_TRUE(h.pockets[2].empty());
  EXPECT_EQ(fs.in_pocket[1], std::vector<char>(4, 1));
  EXPECT_EQ(fs.in_pocket[0], std::vector<char>(4, 0));
}

std::vector<std::filesystem::path> mpeg7_sample(const std::filesystem::path& dir, int every) {
  const auto files = testing::files_in(dir, ".gif");
  std::vector<std::filesystem::path> out;
  for (std::size_t i = 0; i < files.size(); i += every) out.push_back(files[i]);
  return out;
}

Shape mpeg7_shape(const std::filesystem::path& p) { return normalize(trace(read_image(p.string()))); }

// Lemma 4.9 as a property, with the other hierarchy invariants, on every
// MPEG-7 silhouette.
TEST(FeaturesMpeg7, SurvivorConcavityNeverDecreases) {
  ALPHADECOMP_REQUIRE_DATA("mpeg7");
  const auto files = mpeg7_sample(data_path_, 1);
  ASSERT_EQ(files.size(), 1400u);
  for (const auto& f : files) {
    const Shape s = mpeg7_shape(f);
    const auto h = pocket_hierarchy(s, FeatureOptions{});
    ASSERT_EQ(check_hierarchy(s, h, 1e-12), "") << f;
    ASSERT_FALSE(h.features.minima.empty()) << f;
    EXPECT_TRUE(std::any_of(h.features.minima.begin(), h.features.minima.end(),
                            [](const Feature& x) { return x.survives(); }))
        << f;
  }
}

// Lemma 4.8 across alpha, cross-checked against the medial axis's own answer.
TEST(FeaturesMpeg7, NextAlphaParentsAgreeWithTheMedialAxis) {
  ALPHADECOMP_REQUIRE_DATA("mpeg7");
  for (const auto& f : mpeg7_sample(data_path_, 70)) {
    const Shape s = mpeg7_shape(f);
    const auto alphas = alpha_samples(FeatureOptions{});
    const auto axis = medial_axis(s);
    std::vector<std::vector<AlphaBridge>> b;
    for (double a : alphas) b.push_back(bridges(*axis, a));
    const auto h = pocket_hierarchy(s, alphas, b);
    for (std::size_t i = 0; i + 1 < alphas.size(); ++i) {
      ASSERT_EQ(h.pockets[i].size(), b[i].size()) << f;
      const auto enclosing = enclosing_bridges(*axis, alphas[i], alphas[i + 1]);
      for (std::size_t j = 0; j < b[i].size(); ++j)
        EXPECT_EQ(h.pockets[i][j].next, enclosing[j].empty() ? -1 : enclosing[j][0]) << f << " sample " << i;
    }
  }
}

std::set<VertexRef> survivors(const FeatureSet& fs) {
  std::set<VertexRef> out;
  for (const Feature& f : fs.minima)
    if (f.survives()) out.insert(f.vertex);
  return out;
}

// The continuous mode samples once between consecutive critical alphas; a
// dense geometric sampling must end with the same surviving minima.
TEST(FeaturesMpeg7, ContinuousSurvivorsMatchDenseSampling) {
  ALPHADECOMP_REQUIRE_DATA("mpeg7");
  for (const char* name : {"octopus-1.gif", "dog-2.gif", "beetle-1.gif", "fly-2.gif", "horse-1.gif"}) {
    const Shape s = mpeg7_shape(data_path_ / name);
    FeatureOptions continuous;
    continuous.alpha_steps = 0;
    FeatureOptions dense;
    dense.alpha_steps = 256;
    const auto c = pocket_hierarchy(s, continuous);
    EXPECT_EQ(check_hierarchy(s, c), "") << name;
    EXPECT_EQ(survivors(c.features), survivors(features(s, dense))) << name;
  }
}

}  // namespace
}  // namespace alphadecomp
