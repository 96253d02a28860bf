// The routes that make Section 5 scale against the direct routes they
// replace (tests/reference_routes.hpp), on seeded shapes of every kind the
// scale benchmark uses: the same answers, exactly.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <random>
#include <vector>

#include "alphadecomp/cuts.hpp"
#include "alphadecomp/features.hpp"
#include "alphadecomp/geometry.hpp"
#include "geometry/edge_index.hpp"
#include "cuts/internal.hpp"
#include "decompose/steiner.hpp"
#include "geometry/exact.hpp"
#include "reference_routes.hpp"
#include "scale_shapes.hpp"
#include "select/model.hpp"
#include "test_util.hpp"

namespace alphadecomp {
namespace {

// Seeded shapes of a few hundred to a few thousand vertices, with and without holes.
std::vector<Shape> shapes() {
  std::vector<Shape> out;
  for (unsigned seed = 1; seed <= 3; ++seed) {
    for (const char* family : {"star", "spiral", "comb", "comb-holes", "blob", "blob-holes"})
      out.push_back(normalize(bench::scale_shape(family, 600 * static_cast<int>(seed), seed)));
    Polygon p = testing::random_star(seed, 60, 40, 100);
    p.holes.push_back({{-10, -10}, {-10, 10}, {10, 10}, {10, -10}});
    out.push_back(normalize(p));
  }
  return out;
}

std::vector<VertexRef> vertices(const Shape& s) {
  std::vector<VertexRef> out;
  for (std::size_t k = 0; k < s.polygon.boundary_count(); ++k)
    for (std::size_t i = 0; i < s.polygon.boundary(k).size(); ++i) out.push_back({static_cast<int>(k), static_cast<int>(i)});
  return out;
}

// The brute force: every vertex u for which vu is a proper diagonal, ascending.
std::vector<VertexRef> seen_from(const detail::ProperDiagonals& proper, const std::vector<VertexRef>& all, VertexRef v) {
  std::vector<VertexRef> out;
  for (const VertexRef& u : all)
    if (!(u == v) && proper(std::min(u, v), std::max(u, v))) out.push_back(u);
  return out;
}

TEST(VisibleVertices, AreTheVerticesThatEndAProperDiagonal) {
  std::mt19937 rng(5);
  for (const Shape& s : shapes()) {
    const detail::ProperDiagonals proper(s);
    const std::vector<VertexRef> all = vertices(s);
    for (int trial = 0; trial < 12; ++trial) {
      const VertexRef v = all[std::uniform_int_distribution<std::size_t>(0, all.size() - 1)(rng)];
      const std::vector<VertexRef> expected = seen_from(proper, all, v);
      ASSERT_EQ(detail::visible_vertices(s, proper, v), expected) << s.polygon.vertex_count() << " vertices, v " << v.boundary << "," << v.index;
      // Given a budget, the search either gives up or finds the same.
      for (const std::size_t budget : {std::size_t{40}, all.size()}) {
        std::size_t work = 0;
        const auto bounded = detail::visible_vertices(s, proper, v, [](VertexRef) { return true; }, work, budget);
        if (bounded) {
          EXPECT_EQ(*bounded, expected) << "budget " << budget;
        }
      }
    }
  }
}

// The walk over a triangulation of P against the same brute force: every
// vertex, with no limit; within a limit, every vertex that near and none that
// the brute force does not see.
TEST(VisibleVertices, TheTriangulationWalkFindsTheSame) {
  std::mt19937 rng(7);
  auto all_wanted = [](VertexRef) { return true; };
  for (const Shape& s : shapes()) {
    const std::optional<detail::Triangulation> t = detail::triangulate(s);
    ASSERT_TRUE(t.has_value()) << s.polygon.vertex_count() << " vertices";
    const detail::ProperDiagonals proper(s);
    const std::vector<VertexRef> all = vertices(s);
    for (int trial = 0; trial < 16; ++trial) {
      const VertexRef v = all[std::uniform_int_distribution<std::size_t>(0, all.size() - 1)(rng)];
      const std::vector<VertexRef> expected = seen_from(proper, all, v);
      ASSERT_EQ(detail::visible_vertices(*t, v, INFINITY, all_wanted), expected)
          << s.polygon.vertex_count() << " vertices, v " << v.boundary << "," << v.index;
      // A limit at the distance of a seen vertex, so that some lie on it.
      if (expected.empty()) continue;
      const IPoint o = detail::grid_vertex(s, v);
      const IPoint far = detail::grid_vertex(s, expected[std::uniform_int_distribution<std::size_t>(0, expected.size() - 1)(rng)]);
      const double limit = std::hypot(static_cast<double>(far.x - o.x), static_cast<double>(far.y - o.y));
      const std::vector<VertexRef> near = detail::visible_vertices(*t, v, limit, all_wanted);
      EXPECT_TRUE(std::includes(expected.begin(), expected.end(), near.begin(), near.end()));
      for (const VertexRef& u : expected) {
        const IPoint g = detail::grid_vertex(s, u);
        const exact::i64 dx = g.x - o.x, dy = g.y - o.y, fx = far.x - o.x, fy = far.y - o.y;
        if (dx * dx + dy * dy <= fx * fx + fy * fy) {
          EXPECT_TRUE(std::binary_search(near.begin(), near.end(), u)) << "missed " << u.boundary << "," << u.index;
        }
      }
    }
  }
}

// Two vertices on one grid point (a hole touching the outline) leave P with
// no triangulation; the part cuts then take the search.
TEST(Triangulate, RefusesTwoVerticesOnOneGridPoint) {
  Shape s;
  s.polygon.outer = {{0, 0}, {10, 0}, {10, 10}, {0, 10}};
  s.polygon.holes = {{{0, 0}, {4, 6}, {6, 4}}};
  s.diameter = std::hypot(10.0, 10.0);
  EXPECT_FALSE(detail::triangulate(s).has_value());
}

// Random proper diagonals that do not cross one another, as the cuts in the way.
std::vector<detail::Segment> obstacles(const Shape& s, const detail::ProperDiagonals& proper, std::mt19937& rng, int count) {
  const std::vector<VertexRef> all = vertices(s);
  std::vector<detail::Segment> out;
  std::uniform_int_distribution<std::size_t> pick(0, all.size() - 1);
  for (int tries = 0; tries < 40 * count && static_cast<int>(out.size()) < count; ++tries) {
    const VertexRef a = all[pick(rng)], b = all[pick(rng)];
    if (a == b || !proper(std::min(a, b), std::max(a, b))) continue;
    const detail::Segment seg(detail::grid_vertex(s, a), detail::grid_vertex(s, b));
    const bool crosses = std::any_of(out.begin(), out.end(), [&](const detail::Segment& o) {
      const bool shared = o.first == seg.first || o.first == seg.second || o.second == seg.first || o.second == seg.second;
      return !shared && exact::segments_meet(seg.first, seg.second, o.first, o.second);
    });
    if (!crosses) out.push_back(seg);
  }
  return out;
}

// The features of the shape at a tau low enough that many minima count.
FeatureSet features_of(const Shape& s) { return features(s); }

bool same(const std::vector<Cut>& a, const std::vector<Cut>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (!(a[i].from == b[i].from) || !(a[i].to == b[i].to) || a[i].score != b[i].score) return false;
  return true;
}

TEST(VertexCutSet, MatchesTheSearchOverEveryVertex) {
  std::mt19937 rng(11);
  int pairs = 0, singles = 0;
  for (const Shape& s : shapes()) {
    const FeatureSet f = features_of(s);
    const detail::SteinerContext context(s, f);
    std::vector<VertexRef> reflex;
    for (const VertexRef& v : vertices(s))
      if (detail::corner(s, v).reflex()) reflex.push_back(v);
    for (int trial = 0; trial < 16 && !reflex.empty(); ++trial) {
      const VertexRef v = reflex[std::uniform_int_distribution<std::size_t>(0, reflex.size() - 1)(rng)];
      const auto obs = obstacles(s, context.proper, rng, trial % 4 * 6);
      const std::vector<Cut> expected = reference::steiner::vertex_cut_set(s, f, v, obs, context.proper);
      ASSERT_TRUE(same(detail::vertex_cut_set(context, v, obs), expected)) << s.polygon.vertex_count() << " vertices";
      (expected.size() == 2 ? pairs : singles) += expected.empty() ? 0 : 1;
    }
  }
  RecordProperty("pairs", pairs);
  RecordProperty("singles", singles);
  EXPECT_GT(pairs, 0);
  EXPECT_GT(singles, 0);
}

bool same(const std::optional<detail::SteinerCut>& a, const std::optional<detail::SteinerCut>& b) {
  if (a.has_value() != b.has_value()) return false;
  if (!a) return true;
  return a->from == b->from && a->boundary == b->boundary && a->edge == b->edge && a->q == b->q &&
         a->vertex == b->vertex && a->score == b->score;
}

TEST(SteinerCut, MatchesTheScanOverEveryEdge) {
  std::mt19937 rng(17);
  int found = 0;
  for (const Shape& s : shapes()) {
    const FeatureSet f = features_of(s);
    const detail::SteinerContext context(s, f);
    for (const VertexRef& v : vertices(s)) {
      if (!detail::corner(s, v).reflex() || std::uniform_int_distribution<int>(0, 9)(rng) != 0) continue;
      const auto obs = obstacles(s, context.proper, rng, 8);
      const auto expected = reference::steiner::steiner_cut(s, f, v, obs, {});
      ASSERT_TRUE(same(detail::steiner_cut(context, v, obs), expected)) << s.polygon.vertex_count() << " vertices";
      found += expected ? 1 : 0;
    }
  }
  RecordProperty("steiner_cuts", found);
  EXPECT_GT(found, 0);
}

bool same(const Selection& a, const Selection& b) {
  return a.sets == b.sets && a.diagonals == b.diagonals && a.resolved == b.resolved && a.objective == b.objective &&
         a.capacity == b.capacity;
}

// The DP on the problems of real shapes, at several tau (tests/select_test.cpp
// has the random ones).
TEST(DynamicProgram, MatchesTheTableOfWholeStatesOnShapes) {
  // The problems of real shapes, at several tau.
  for (const Shape& s : shapes()) {
    const FeatureSet f = features_of(s);
    const CandidateCuts candidates = candidate_cuts(s, f);
    for (const double tau : {0.005, 0.02, 0.05}) {
      const Rejection r = early_rejection(s, f, candidates.cuts, tau);
      const CutProblem p = cut_problem(s, f, r.kept, tau);
      const detail::SelectionModel model(p);
      ASSERT_TRUE(same(detail::select_dynamic_program(model, -1), reference::dp::select_dynamic_program(model, -1)))
          << s.polygon.vertex_count() << " vertices, tau " << tau;
    }
  }
}

}  // namespace
}  // namespace alphadecomp

namespace alphadecomp {
namespace {

__extension__ typedef __int128 Wide;

// The edge straight below just left of q by a scan over every edge, with
// EdgeIndex::edge_below_left()'s rules; the height at q.x as a fraction.
struct Below {
  int id = -1;
  Wide num = 0, den = 1, rise = 0;
};
Below below_by_scan(const std::vector<detail::BoundaryEdge>& edges, const IPoint& q) {
  Below best;
  for (int i = 0; i < static_cast<int>(edges.size()); ++i) {
    const detail::BoundaryEdge& e = edges[static_cast<std::size_t>(i)];
    if (!(std::min(e.a.x, e.b.x) < q.x && q.x <= std::max(e.a.x, e.b.x))) continue;
    const IPoint& lo = e.a.x < e.b.x ? e.a : e.b;
    const IPoint& hi = e.a.x < e.b.x ? e.b : e.a;
    const Below h{i, Wide{lo.y} * (hi.x - lo.x) + Wide{q.x - lo.x} * (hi.y - lo.y), Wide{hi.x - lo.x}, Wide{hi.y - lo.y}};
    if (h.num >= Wide{q.y} * h.den) continue;
    if (best.id >= 0) {
      const Wide l = h.num * best.den, r = best.num * h.den;
      const Wide sl = h.rise * best.den, sr = best.rise * h.den;
      if (l < r || (l == r && sl > sr)) continue;
      if (l == r && sl == sr) {
        if (e.a.x < e.b.x) best.id = i;
        continue;
      }
    }
    best = h;
  }
  return best;
}

bool on_an_edge(const std::vector<detail::BoundaryEdge>& edges, const IPoint& q) {
  return std::any_of(edges.begin(), edges.end(), [&](const detail::BoundaryEdge& e) { return exact::on_segment(e.a, e.b, q); });
}

// split() and check() find the face around each hole from this edge.
TEST(EdgeBelowLeft, MatchesTheScanOverEveryEdge) {
  std::mt19937 rng(19);
  for (unsigned seed = 1; seed <= 2; ++seed) {
    for (const char* family : {"star-holes", "spiral-holes", "comb-holes", "blob-holes"}) {
      SCOPED_TRACE(family);
      const Shape s = normalize(bench::scale_shape(family, 800 * static_cast<int>(seed), seed));
      const IPolygon g = to_grid(s.grid, s.polygon);
      const detail::EdgeIndex index(g);
      const auto& edges = index.edges();
      std::vector<IPoint> queries;
      for (const IRing& h : g.holes) queries.push_back(*std::min_element(h.begin(), h.end(), exact::lex_less));
      std::int64_t x0 = g.outer[0].x, y0 = g.outer[0].y, x1 = x0, y1 = y0;
      for (const IPoint& q : g.outer) x0 = std::min(x0, q.x), y0 = std::min(y0, q.y), x1 = std::max(x1, q.x), y1 = std::max(y1, q.y);
      std::uniform_int_distribution<std::int64_t> x(x0 - 2, x1 + 2), y(y0 - 2, y1 + 2);
      for (int i = 0; i < 300; ++i) queries.push_back({x(rng), y(rng)});
      // Points on the vertical line of a vertex, where the rules for edges ending there matter.
      for (int i = 0; i < 100; ++i) {
        const IPoint& v = edges[std::uniform_int_distribution<std::size_t>(0, edges.size() - 1)(rng)].a;
        queries.push_back({v.x, y(rng)});
      }
      for (const IPoint& q : queries) {
        if (on_an_edge(edges, q)) continue;
        const int id = index.edge_below_left(q);
        const Below want = below_by_scan(edges, q);
        ASSERT_EQ(id < 0, want.id < 0) << q.x << " " << q.y;
        if (id < 0) continue;
        const detail::BoundaryEdge& got = edges[static_cast<std::size_t>(id)];
        const detail::BoundaryEdge& ref = edges[static_cast<std::size_t>(want.id)];
        // The same segment (coincident edges may differ), directed the same way along x.
        EXPECT_EQ(std::minmax(got.a, got.b, exact::lex_less), std::minmax(ref.a, ref.b, exact::lex_less)) << q.x << " " << q.y;
        EXPECT_EQ(got.a.x < got.b.x, ref.a.x < ref.b.x) << q.x << " " << q.y;
      }
    }
  }
}

}  // namespace
}  // namespace alphadecomp
