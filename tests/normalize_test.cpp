// Normalisation: the sweeps against brute force, the cases that touch or
// cross themselves, and the property that nothing is lost.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "alphadecomp/alphadecomp.hpp"
#include "geometry/exact.hpp"
#include "geometry/sweep.hpp"
#include "test_util.hpp"

using namespace alphadecomp;

namespace {


// ---------------------------------------------------------------- brute force

struct Edge {
  IPoint a, b;
  EdgeRef ref;
  int n;
};

std::vector<Edge> edges_of(const IPolygon& p) {
  std::vector<Edge> out;
  const auto rings = sweep::rings_of(p);
  for (std::size_t k = 0; k < rings.size(); ++k) {
    const IRing& r = *rings[k];
    const int n = static_cast<int>(r.size());
    for (int i = 0; i < n; ++i)
      out.push_back({r[static_cast<std::size_t>(i)], r[static_cast<std::size_t>((i + 1) % n)], {static_cast<int>(k), i}, n});
  }
  return out;
}

bool brute_meet(const Edge& e, const Edge& f) {
  const int d = (e.ref.index - f.ref.index + e.n) % e.n;
  if (e.ref.boundary == f.ref.boundary && (d == 1 || d == e.n - 1)) {
    const Edge& first = e.b == f.a ? e : f;
    const Edge& second = e.b == f.a ? f : e;
    if (exact::orient(first.a, first.b, second.b) != 0) return false;
    const IPoint& p = first.a;
    const IPoint& q = first.b;
    const IPoint& s = second.b;
    return (s.x - q.x) * (p.x - q.x) + (s.y - q.y) * (p.y - q.y) > 0;
  }
  return exact::segments_meet(e.a, e.b, f.a, f.b);
}

std::vector<std::pair<EdgeRef, EdgeRef>> brute_pairs(const IPolygon& p) {
  const auto edges = edges_of(p);
  std::vector<std::pair<EdgeRef, EdgeRef>> out;
  for (std::size_t i = 0; i < edges.size(); ++i)
    for (std::size_t j = i + 1; j < edges.size(); ++j)
      if (brute_meet(edges[i], edges[j])) out.emplace_back(edges[i].ref, edges[j].ref);
  std::sort(out.begin(), out.end(), [](const auto& x, const auto& y) {
    return std::tie(x.first.boundary, x.first.index, x.second.boundary, x.second.index) <
           std::tie(y.first.boundary, y.first.index, y.second.boundary, y.second.index);
  });
  return out;
}

bool same(const std::vector<std::pair<EdgeRef, EdgeRef>>& a, const std::vector<std::pair<EdgeRef, EdgeRef>>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i].first.boundary != b[i].first.boundary || a[i].first.index != b[i].first.index ||
        a[i].second.boundary != b[i].second.boundary || a[i].second.index != b[i].second.index)
      return false;
  return true;
}

int brute_locate(const IRing& r, const IPoint& q) {
  bool inside = false;
  for (std::size_t i = 0, n = r.size(), j = n - 1; i < n; j = i++) {
    const IPoint& a = r[j];
    const IPoint& b = r[i];
    const auto o = exact::orient(a, b, q);
    if (o == 0 && exact::in_box(a, b, q)) return 0;
    if ((a.y > q.y) != (b.y > q.y) && ((o > 0) == (b.y > a.y))) inside = !inside;
  }
  return inside ? 1 : -1;
}

// Rings of random points on a small grid: they touch, overlap and share
// vertices all the time, the degenerate cases a sweep must get right.
IPolygon random_rings(std::mt19937& rng, int rings, int n, int span) {
  std::uniform_int_distribution<int> coord(0, span);
  IPolygon p;
  for (int k = 0; k < rings; ++k) {
    IRing r;
    for (int i = 0; i < n; ++i) r.push_back({coord(rng), coord(rng)});
    if (k == 0) p.outer = r;
    else p.holes.push_back(r);
  }
  return p;
}

// A simple polygon with holes on a grid: a star with small square holes in
// its core, some of them touching each other or the star when `touching`.
IPolygon star_with_holes(std::mt19937& rng, int n, int holes, bool touching) {
  std::uniform_real_distribution<double> radius(600, 1000);
  IPolygon p;
  for (int i = 0; i < n; ++i) {
    const double t = 2 * M_PI * i / n;
    const double r = radius(rng);
    p.outer.push_back({std::llround(r * std::cos(t)), std::llround(r * std::sin(t))});
  }
  std::uniform_int_distribution<int> cell(-20, 19);
  std::set<std::pair<int, int>> used;
  for (int h = 0; h < holes; ++h) {
    const int cx = cell(rng), cy = cell(rng);
    if (!used.insert({cx, cy}).second) continue;
    const std::int64_t s = touching ? 20 : 15;  // cells are 20 apart: 20 makes neighbours share edges
    const std::int64_t x = cx * 20, y = cy * 20;
    p.holes.push_back({{x, y}, {x, y + s}, {x + s, y + s}, {x + s, y}});
  }
  return p;
}

}  // namespace

// ---------------------------------------------------------------- sweeps

TEST(Sweep, MeetingEdgesMatchBruteForceOnTouchingRings) {
  // Rings that only touch (no proper crossings): every pair must be found.
  std::mt19937 rng(20240611);
  for (int trial = 0; trial < 200; ++trial) {
    const IPolygon p = star_with_holes(rng, 12 + trial % 40, trial % 30, trial % 2 == 1);
    const auto brute = brute_pairs(p);
    const auto swept = sweep::meeting_edges(sweep::rings_of(p), std::numeric_limits<std::size_t>::max());
    EXPECT_TRUE(same(brute, swept)) << "trial " << trial << ": " << brute.size() << " vs " << swept.size();
  }
}

TEST(Sweep, FindsAMeetingWheneverThereIsOne) {
  // Arbitrary rings on a 6 x 6 grid: crossings, overlaps, shared vertices.
  std::mt19937 rng(17);
  for (int trial = 0; trial < 3000; ++trial) {
    const IPolygon p = random_rings(rng, 1 + trial % 3, 3 + trial % 6, 5);
    const auto brute = brute_pairs(p);
    const auto swept = sweep::meeting_edges(sweep::rings_of(p), std::numeric_limits<std::size_t>::max());
    EXPECT_EQ(brute.empty(), swept.empty()) << "trial " << trial;
    // Whatever it reports is a real meeting.
    for (const auto& pair : swept)
      EXPECT_NE(std::find_if(brute.begin(), brute.end(),
                             [&](const auto& b) {
                               return b.first.boundary == pair.first.boundary && b.first.index == pair.first.index &&
                                      b.second.boundary == pair.second.boundary &&
                                      b.second.index == pair.second.index;
                             }),
                brute.end())
          << "trial " << trial;
  }
}

TEST(Sweep, SimpleAndNestedMatchesBruteForce) {
  std::mt19937 rng(5);
  int simple = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    IPolygon p = random_rings(rng, 1 + trial % 3, 3 + trial % 5, 8);
    bool expected = brute_pairs(p).empty();
    for (std::size_t k = 0; k <= p.holes.size() && expected; ++k) {
      const IRing& r = k == 0 ? p.outer : p.holes[k - 1];
      if (r.size() < 3 || exact::twice_area(r) == 0) expected = false;
    }
    for (std::size_t h = 0; h < p.holes.size() && expected; ++h) {
      if (brute_locate(p.outer, p.holes[h][0]) != 1) expected = false;
      for (std::size_t o = 0; o < p.holes.size() && expected; ++o)
        if (o != h && brute_locate(p.holes[o], p.holes[h][0]) == 1) expected = false;
    }
    // A vertex within half a step of an edge is always found; one between
    // half a step and a step may be.
    const auto near = [&](double steps) {
      const auto edges = edges_of(p);
      for (const auto& e : edges)
        for (const auto& f : edges)
          for (const IPoint& v : {f.a, f.b}) {
            const auto o = exact::orient(e.a, e.b, v);
            const double len = std::hypot(double(e.b.x - e.a.x), double(e.b.y - e.a.y));
            const bool inside = (v.x - e.a.x) * (e.b.x - e.a.x) + (v.y - e.a.y) * (e.b.y - e.a.y) >= 0 &&
                                (v.x - e.b.x) * (e.b.x - e.a.x) + (v.y - e.b.y) * (e.b.y - e.a.y) <= 0;
            if (o != 0 && inside && std::abs(double(o)) / len < steps) return true;
          }
      return false;
    };
    const bool swept = sweep::is_simple_and_nested(p);
    if (expected && !near(1.0)) {
      EXPECT_TRUE(swept) << "trial " << trial;
      ++simple;
    } else if (!expected || near(0.5)) {
      EXPECT_FALSE(swept) << "trial " << trial;
    }
  }
  EXPECT_GT(simple, 100);  // the test sees both answers often
}

TEST(Sweep, LocateMatchesBruteForce) {
  std::mt19937 rng(99);
  std::uniform_int_distribution<int> coord(-1100, 1100);
  for (int trial = 0; trial < 100; ++trial) {
    const IPolygon p = star_with_holes(rng, 20 + trial, trial % 20, trial % 2 == 1);
    std::vector<IPoint> queries;
    for (int i = 0; i < 200; ++i) queries.push_back({coord(rng) / (trial % 3 == 0 ? 20 : 1) * (trial % 3 == 0 ? 20 : 1), coord(rng)});
    for (const IPoint& v : p.outer) queries.push_back(v);
    const auto rings = sweep::rings_of(p);
    const auto found = sweep::locate(rings, queries);
    for (std::size_t i = 0; i < queries.size(); ++i) {
      const IPoint& q = queries[i];
      bool on = false;
      for (const IRing* r : rings) on |= brute_locate(*r, q) == 0;
      ASSERT_EQ(found[i].on_boundary, on) << "trial " << trial << " query " << i;
      if (on) continue;
      // The ring whose face holds q: inside the outer ring and no hole, or
      // inside a hole, or outside all.
      const bool in_outer = brute_locate(p.outer, q) == 1;
      int in_hole = -1;
      for (std::size_t h = 0; h < p.holes.size(); ++h)
        if (brute_locate(p.holes[h], q) == 1) in_hole = static_cast<int>(h + 1);
      const sweep::Location& l = found[i];
      const bool in_p = l.ring >= 0 && ((l.ring == 0) == l.inside);
      EXPECT_EQ(in_p, in_outer && in_hole < 0) << "trial " << trial << " query " << i;
      if (in_hole > 0) {
        EXPECT_TRUE(l.ring == in_hole && l.inside) << "trial " << trial << " query " << i;
      }
    }
  }
}

// ---------------------------------------------------------------- nothing lost

TEST(NormalizeIntegrity, ABowtieIsOneShapeJoinedAtItsCrossing) {
  Polygon bowtie;
  bowtie.outer = {{0, 0}, {4, 4}, {4, 0}, {0, 4}};
  const std::vector<Shape> s = normalize_all(bowtie);
  ASSERT_EQ(s.size(), 1u);
  EXPECT_TRUE(crossing_edges(s[0].polygon).empty());
  EXPECT_NEAR(area(s[0].polygon), 8, 1e-6);
}

TEST(NormalizeIntegrity, AFigureEightTouchingAtAVertexIsOneShape) {
  Polygon eight;
  eight.outer = {{0, 0}, {-1, 1}, {-2, 0}, {-1, -1}, {0, 0}, {1, -1}, {2, 0}, {1, 1}};
  const std::vector<Shape> s = normalize_all(eight);
  ASSERT_EQ(s.size(), 1u);
  EXPECT_NEAR(area(s[0].polygon), 4, 1e-6);
  EXPECT_TRUE(crossing_edges(s[0].polygon).empty());
}

TEST(NormalizeIntegrity, ALobeOnAPinchIsKept) {
  // A unit square resting on a 2 x 3 rectangle at one corner.
  Polygon two;
  two.outer = {{0, 0}, {1, 0}, {1, 1}, {3, 1}, {3, 4}, {1, 4}, {1, 1}, {0, 1}};
  const Shape t = normalize(two);
  EXPECT_NEAR(area(t.polygon), 7, 1e-6);
  EXPECT_TRUE(crossing_edges(t.polygon).empty());
}

TEST(NormalizeIntegrity, AnIslandOnItsHolesEdgeIsJoined) {
  // The hole's ring walks around a triangle the other way round, which
  // leaves the triangle as an island resting on the hole's edge at (5, 2).
  Polygon walk;
  walk.outer = {{0, 0}, {10, 0}, {10, 10}, {0, 10}};
  walk.holes = {{{2, 2}, {2, 8}, {8, 8}, {8, 2}, {5, 2}, {6, 4}, {4, 4}, {5, 2}}};
  const std::vector<Shape> s = normalize_all(walk);
  ASSERT_EQ(s.size(), 1u);
  EXPECT_NEAR(area(s[0].polygon), 100 - 36 + 2, 1e-6);
  EXPECT_TRUE(crossing_edges(s[0].polygon).empty());
}

TEST(NormalizeIntegrity, LobesJoinedOnlyByAZeroWidthCorridorStayApart) {
  Polygon corridor;
  corridor.outer = {{0, 0}, {2, 0}, {2, 1}, {5, 1}, {5, 0}, {7, 0}, {7, 3}, {5, 3}, {5, 1}, {2, 1}, {2, 3}, {0, 3}};
  const std::vector<Shape> s = normalize_all(corridor);
  ASSERT_EQ(s.size(), 2u);
  EXPECT_NEAR(area(s[0].polygon) + area(s[1].polygon), 12, 1e-9);
  try {
    normalize(corridor);
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_NE(e.message().find("2 disjoint pieces"), std::string::npos) << e.message();
    EXPECT_NE(e.message().find("normalize_all"), std::string::npos) << e.message();
  }
}

// Random polygons that cross themselves everywhere: normalize_all keeps every
// piece (their area adds up to the non-zero fill's), each piece is simple,
// and both engines decompose each into a tiling the checker accepts.
TEST(NormalizeProperty, RandomSelfIntersectingPolygonsRunThroughBothEngines) {
  std::mt19937 rng(20120466);
  for (int trial = 0; trial < 40; ++trial) {
    std::uniform_real_distribution<double> coord(0, 100);
    Polygon p;
    const int n = 5 + trial % 20;
    for (int i = 0; i < n; ++i) p.outer.push_back({coord(rng), coord(rng)});
    std::vector<Shape> shapes;
    try {
      shapes = normalize_all(p);
    } catch (const InputError& e) {
      ADD_FAILURE() << "trial " << trial << ": " << e.what();
      continue;
    }
    for (const Shape& s : shapes) {
      ASSERT_TRUE(crossing_edges(s.polygon).empty()) << "trial " << trial;
      for (const Engine engine : {Engine::Medial, Engine::Convolution}) {
        Options o;
        o.features.engine = engine;
        try {
          const Result r = decompose(s, o);
          EXPECT_EQ(check(s, r.features, r.decomposition, o.decompose), "") << "trial " << trial;
        } catch (const std::exception& e) {
          ADD_FAILURE() << "trial " << trial << (engine == Engine::Medial ? " medial: " : " convolution: ")
                        << e.what();
        }
      }
    }
  }
}

// One ring of 2000 random points crosses itself about 10^5 times; its repair
// has some 80,000 vertices and as many contacts between its holes. Nudging
// opens nearly all of them: where it leaves one, only that one is closed
// with a square. Closing every contact with a square once doubled the
// vertex count (to 166,684 on such a ring) and took minutes.
TEST(NormalizeProperty, ARandomRingOfTwoThousandPointsKeepsTheSizeOfItsRepair) {
  std::mt19937 rng(2000);
  std::uniform_int_distribution<int> coord(0, 100000);
  Polygon p;
  for (int i = 0; i < 2000; ++i) p.outer.push_back({static_cast<double>(coord(rng)), static_cast<double>(coord(rng))});
  const std::vector<Shape> shapes = normalize_all(p);
  std::size_t vertices = 0;
  for (const Shape& s : shapes) {
    vertices += s.polygon.outer.size();
    for (const Ring& h : s.polygon.holes) vertices += h.size();
    EXPECT_TRUE(crossing_edges(s.polygon).empty());
  }
  EXPECT_GT(vertices, 40000u);
  EXPECT_LT(vertices, 100000u);
}

// The regression files of self-touching outlines: each keeps its whole area,
// as one piece where the outline touches or crosses itself at a point, and as
// separate pieces where its lobes meet only along a zero-width corridor.
TEST(NormalizeIntegrity, SelfTouchingRegressionFilesKeepTheirArea) {
  const struct {
    const char* file;
    std::size_t pieces;
    double area;
  } cases[] = {
      {"wkt_figure_eight_touching_at_a_vertex.wkt", 1, 4},
      {"wkt_ring_crossing_itself_bowtie.wkt", 1, 8},
      {"wkt_lobe_on_a_pinch.wkt", 1, 7},
      {"wkt_island_resting_on_its_holes_edge.wkt", 1, 66},
      {"wkt_lobes_joined_by_a_zero_width_corridor.wkt", 2, 12},
      {"shape_json_lobe_touching_the_body_at_a_vertex.json", 1, 8.75},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.file);
    const PolygonSet polygons = load((alphadecomp::testing::test_data() / "regress" / c.file).string());
    ASSERT_EQ(polygons.size(), 1u);
    const std::vector<Shape> pieces = normalize_all(polygons.front());
    EXPECT_EQ(pieces.size(), c.pieces);
    double a = 0;
    for (const Shape& s : pieces) {
      a += area(s.polygon);
      EXPECT_TRUE(crossing_edges(s.polygon).empty());
    }
    // A neck of a grid step (2^-27 of the extent) at each contact.
    EXPECT_NEAR(a, c.area, c.area * 1e-6);
  }
}

// Coordinates at any scale the doubles of areas and lengths can hold: the
// pipeline is scale-invariant on the grid.
TEST(NormalizeScale, HugeAndTinyTrianglesDecompose) {
  for (const double s : {1e-140, 1e-100, 1e-6, 1e6, 1e100, 1e130, 1e140}) {
    SCOPED_TRACE(s);
    Polygon p;
    p.outer = {{0, 0}, {s, 0}, {0, s}};
    const Shape shape = normalize(p);
    EXPECT_NEAR(shape.diameter / s, std::sqrt(2.0), 1e-6);
    EXPECT_NEAR(area(shape.polygon) / (s * s / 2), 1, 1e-6);
    for (const Engine engine : {Engine::Medial, Engine::Convolution}) {
      Options o;
      o.features.engine = engine;
      const Result r = decompose(shape, o);
      EXPECT_EQ(r.decomposition.components.size(), 1u);
      EXPECT_EQ(check(shape, r.features, r.decomposition), "");
    }
  }
}

// Beyond them, areas and squared lengths overflow or underflow: refused.
TEST(NormalizeScale, CoordinatesBeyondWhatDoublesCanHoldAreRefused) {
  const Polygon cases[] = {
      {{{0, 0}, {1e200, 0}, {0, 1e200}}, {}},
      {{{-1.7e308, -1.7e308}, {1.7e308, -1.7e308}, {0, 1.7e308}}, {}},
      {{{1e308, 1e308}, {1.5e308, 1e308}, {1e308, 1.5e308}}, {}},
      {{{0, 0}, {1e-300, 0}, {0, 1e-300}}, {}},
  };
  for (const Polygon& p : cases) {
    try {
      normalize_all(p);
      ADD_FAILURE() << "no InputError for " << p.outer[1].x;
    } catch (const InputError& e) {
      EXPECT_NE(e.message().find("1e"), std::string::npos) << e.message();
    }
  }
}
