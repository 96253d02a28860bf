#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "alphadecomp/errors.hpp"
#include "alphadecomp/geometry.hpp"

using namespace alphadecomp;

namespace {
Ring square(double x, double y, double s) { return {{x, y}, {x + s, y}, {x + s, y + s}, {x, y + s}}; }

std::string input_error(const Polygon& p) {
  try {
    normalize(p);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(Geometry, NormalizeOrientsAndStartsCanonically) {
  Polygon p;
  p.outer = {{1, 1}, {1, 0}, {0, 0}, {0, 1}};  // clockwise, not starting at the minimum
  p.holes = {{{0.25, 0.25}, {0.75, 0.25}, {0.75, 0.75}, {0.25, 0.75}}};  // counter-clockwise
  const Shape s = normalize(p);
  EXPECT_TRUE(is_ccw(s.polygon.outer));
  ASSERT_EQ(s.polygon.holes.size(), 1u);
  EXPECT_FALSE(is_ccw(s.polygon.holes[0]));
  EXPECT_EQ(s.polygon.outer[0], (Point{0, 0}));
  EXPECT_EQ(s.polygon.holes[0][0], (Point{0.25, 0.25}));
  EXPECT_DOUBLE_EQ(area(s.polygon), 0.75);
  EXPECT_NEAR(s.diameter, std::sqrt(2.0), 1e-12);
}

TEST(Geometry, RemovesRepeatedCollinearVerticesAndSpikes) {
  Polygon p;
  p.outer = {{0, 0}, {1, 0}, {1, 0}, {2, 0}, {2, 2}, {2, 3}, {2, 2}, {0, 2}};
  const Shape s = normalize(p);
  EXPECT_EQ(s.polygon.outer.size(), 4u);
  EXPECT_DOUBLE_EQ(area(s.polygon), 4);
}

TEST(Geometry, RepairsSelfIntersectionKeepingEveryLobe) {
  Polygon bowtie;
  bowtie.outer = {{0, 0}, {4, 4}, {4, 0}, {0, 4}};
  const Shape s = normalize(bowtie);
  EXPECT_TRUE(crossing_edges(s.polygon).empty());
  EXPECT_NEAR(area(s.polygon), 8, 1e-6);  // both triangles, joined where they cross

  Polygon two;
  two.outer = {{0, 0}, {1, 0}, {1, 1}, {3, 1}, {3, 4}, {1, 4}, {1, 1}, {0, 1}};  // touching pieces
  const Shape t = normalize(two);
  EXPECT_NEAR(area(t.polygon), 7, 1e-6);
  EXPECT_TRUE(crossing_edges(t.polygon).empty());
}

TEST(Geometry, RejectsBadInput) {
  EXPECT_NE(input_error(Polygon{}).find("empty"), std::string::npos);
  Polygon line;
  line.outer = {{0, 0}, {1, 1}, {2, 2}};
  EXPECT_NE(input_error(line).find("zero area"), std::string::npos);
  Polygon two;
  two.outer = {{0, 0}, {1, 1}, {0, 0}};
  EXPECT_NE(input_error(two).find("fewer than 3"), std::string::npos);
  Polygon nan;
  nan.outer = {{0, 0}, {1, 0}, {NAN, 1}};
  EXPECT_NE(input_error(nan).find("non-finite coordinate (vertex 2)"), std::string::npos);
  Polygon outside;
  outside.outer = square(0, 0, 1);
  outside.holes = {square(5, 5, 1)};
  EXPECT_NE(input_error(outside).find("hole 1 lies outside"), std::string::npos);
}

TEST(Geometry, GridIsExactForDyadicInputAndBoundedForAny) {
  Polygon p;
  p.outer = square(-1000, 7, 1116);
  const Shape s = normalize(p);
  EXPECT_EQ(s.polygon.outer[0], (Point{-1000, 7}));
  for (const Point& q : s.polygon.outer) {
    const IPoint g = to_grid(s.grid, q);
    EXPECT_LE(std::abs(g.x), std::int64_t{1} << kGridBits);
    EXPECT_LE(std::abs(g.y), std::int64_t{1} << kGridBits);
    EXPECT_EQ(from_grid(s.grid, g), q);
  }
}

// to_grid rounds as std::llround does (halves away from zero), on halves,
// their neighbours one ulp away, and random values of every magnitude.
TEST(Geometry, GridSnapRoundsAsLlround) {
  Grid g;
  g.scale = 1;
  std::vector<double> values;
  for (double h = -6.5; h <= 6.5; h += 0.5)
    values.insert(values.end(), {h, std::nextafter(h, -100.0), std::nextafter(h, 100.0)});
  for (double big : {0x1p51, 0x1p52, 0x1p53, 0x1p62})
    values.insert(values.end(), {big, -big, big + 0.5 * (big < 0x1p52), std::nextafter(big, 0.0)});
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> unit(-1, 1);
  std::uniform_int_distribution<int> exponent(-4, 60);
  for (int i = 0; i < 20000; ++i) values.push_back(std::ldexp(unit(rng), exponent(rng)));
  for (const double v : values) {
    const IPoint p = to_grid(g, {v, -v});
    EXPECT_EQ(p.x, std::llround(v)) << v;
    EXPECT_EQ(p.y, std::llround(-v)) << v;
  }
}

TEST(Geometry, SnappedRandomPolygonsHaveNoCrossings) {
  // Star-shaped polygons at awkward scales: after snapping, no segments cross.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> radius(0.2, 1.0);
  for (double scale : {1e-6, 1.0, 1e6}) {
    for (int trial = 0; trial < 20; ++trial) {
      Polygon p;
      const int n = 50 + trial * 10;
      for (int i = 0; i < n; ++i) {
        const double t = 2 * M_PI * i / n;
        const double r = radius(rng) * scale;
        p.outer.push_back({3.3 * scale + r * std::cos(t), -1.7 * scale + r * std::sin(t)});
      }
      const Shape s = normalize(p);
      EXPECT_TRUE(crossing_edges(s.polygon).empty());
      EXPECT_TRUE(crossing_edges(to_grid(s.grid, s.polygon)).empty());
      EXPECT_NEAR(area(s.polygon) / std::abs(signed_area(p.outer)), 1.0, 1e-6);
    }
  }
}

TEST(Geometry, CrossingEdgesFindsTouchAndCross) {
  Polygon p;
  p.outer = {{0, 0}, {4, 0}, {4, 4}, {2, 0}, {0, 4}};  // vertex 3 touches edge 0
  EXPECT_FALSE(crossing_edges(p).empty());
  Polygon q;
  q.outer = square(0, 0, 4);
  q.holes = {{{1, 1}, {1, 3}, {3, 3}, {3, 1}}};
  EXPECT_TRUE(crossing_edges(q).empty());
}

// The elbow of three unit squares has its centroid at (5/6, 5/6); a hole
// subtracts, and neither orientation nor the starting vertex matters.
TEST(Geometry, AreaCentroidOfElbowAndHole) {
  Polygon elbow;
  elbow.outer = {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};
  const Point c = area_centroid(elbow);
  EXPECT_NEAR(c.x, 5.0 / 6, 1e-15);
  EXPECT_NEAR(c.y, 5.0 / 6, 1e-15);
  std::reverse(elbow.outer.begin(), elbow.outer.end());
  std::rotate(elbow.outer.begin(), elbow.outer.begin() + 2, elbow.outer.end());
  EXPECT_NEAR(area_centroid(elbow).x, 5.0 / 6, 1e-15);
  // A 4 x 4 square without the unit square [2, 3]^2: (16 * 2 - 1 * 2.5) / 15 in x and y.
  Polygon holed;
  holed.outer = {{0, 0}, {4, 0}, {4, 4}, {0, 4}};
  holed.holes = {{{2, 2}, {2, 3}, {3, 3}, {3, 2}}};
  EXPECT_NEAR(area_centroid(holed).x, 29.5 / 15, 1e-12);
  EXPECT_NEAR(area_centroid(holed).y, 29.5 / 15, 1e-12);
}

TEST(Geometry, PredicatesAndReflexVertices) {
  Polygon elbow;
  elbow.outer = {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};
  const Shape s = normalize(elbow);
  EXPECT_EQ(reflex_vertex_count(s.polygon), 1);
  EXPECT_EQ(locate(s.polygon, {0.5, 0.5}), 1);
  EXPECT_EQ(locate(s.polygon, {1.5, 1.5}), -1);
  EXPECT_EQ(locate(s.polygon, {1, 1.5}), 0);
  EXPECT_DOUBLE_EQ(distance_to_segment({0, 1}, {1, 0}, {2, 0}), std::sqrt(2.0));
  EXPECT_NEAR(s.diameter, std::sqrt(8.0), 1e-12);
}
