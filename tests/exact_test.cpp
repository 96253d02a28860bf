// The geometric predicates of src/geometry/exact.hpp and the ring locator of
// src/geometry/ring_locator.hpp: one named test per case, then seeded property
// tests against references computed another way (long double products, which
// are exact at grid magnitudes, and a parametric intersection in 128 bits).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "alphadecomp/geometry.hpp"
#include "geometry/exact.hpp"
#include "geometry/ring_locator.hpp"

namespace alphadecomp {
namespace {

using namespace exact;

// The largest grid coordinate (geometry.hpp, kGridBits).
constexpr i64 kEdge = (i64{1} << (kGridBits - 1)) - 1;

IPoint P(i64 x, i64 y) { return {x, y}; }

// ---------------------------------------------------------------- orient

TEST(ExactOrient, LeftRightAndOnTheLine) {
  EXPECT_GT(orient(P(0, 0), P(10, 0), P(3, 1)), 0);
  EXPECT_LT(orient(P(0, 0), P(10, 0), P(3, -1)), 0);
  EXPECT_EQ(orient(P(0, 0), P(10, 0), P(-7, 0)), 0);
  EXPECT_EQ(orient(P(0, 0), P(10, 0), P(3, 1)), 10);  // twice the triangle's area
}

TEST(ExactOrient, ExactAtTheGridsCorners) {
  // Products near 2^56 that a double would round: one unit off the diagonal
  // of the whole grid still has a sign.
  const IPoint a = P(-kEdge, -kEdge), b = P(kEdge, kEdge - 1);
  EXPECT_EQ(orient(a, b, P(kEdge - 2, kEdge - 3)), -2);  // just right of a->b
  EXPECT_LT(orient(a, b, P(kEdge, kEdge - 2)), 0);
  EXPECT_GT(orient(a, b, P(-kEdge, -kEdge + 1)), 0);
  EXPECT_EQ(orient(P(-kEdge, -kEdge), P(0, 0), P(kEdge, kEdge)), 0);
}

TEST(ExactOrient, CyclicAndAntisymmetric) {
  const IPoint a = P(3, -8), b = P(-5, 11), c = P(17, 2);
  EXPECT_EQ(orient(a, b, c), orient(b, c, a));
  EXPECT_EQ(orient(a, b, c), -orient(b, a, c));
  EXPECT_EQ(orient(a, b, c), cross(b - a, c - a));
}

TEST(ExactLexLess, XThenY) {
  EXPECT_TRUE(lex_less(P(0, 5), P(1, -5)));
  EXPECT_TRUE(lex_less(P(1, -5), P(1, 0)));
  EXPECT_FALSE(lex_less(P(1, 0), P(1, 0)));
}

// ---------------------------------------------------------------- directions

TEST(ExactDirections, HalfTurnClasses) {
  const Vec ref{1, 0};
  EXPECT_EQ(half_turn_class(ref, {5, 0}), 0);
  EXPECT_EQ(half_turn_class(ref, {1, 1}), 1);
  EXPECT_EQ(half_turn_class(ref, {-3, 0}), 2);
  EXPECT_EQ(half_turn_class(ref, {0, -1}), 3);
}

TEST(ExactDirections, CounterClockwiseOrderFromRef) {
  const Vec ref{1, 0};
  EXPECT_TRUE(ccw_before(ref, {1, 1}, {-1, 1}));
  EXPECT_TRUE(ccw_before(ref, {-1, 1}, {-1, -1}));
  EXPECT_TRUE(ccw_before(ref, {2, 0}, {0, -1}));  // ref's own ray comes first
  EXPECT_FALSE(ccw_before(ref, {0, -1}, {0, 1}));
  EXPECT_FALSE(ccw_before(ref, {1, 1}, {2, 2}));  // one direction: neither first
}

TEST(ExactDirections, OpenWedgeExcludesItsSides) {
  const Vec from{1, 0}, to{0, 1};
  EXPECT_TRUE(in_open_wedge(from, to, {1, 1}));
  EXPECT_FALSE(in_open_wedge(from, to, {1, 0}));
  EXPECT_FALSE(in_open_wedge(from, to, {0, 1}));
  EXPECT_FALSE(in_open_wedge(from, to, {-1, -1}));
  // A reflex wedge: from (0, 1) counter-clockwise round to (1, 0).
  EXPECT_TRUE(in_open_wedge(to, from, {-1, -1}));
  EXPECT_FALSE(in_open_wedge(to, from, {1, 1}));
}

TEST(ExactDirections, ParallelUpToSnapping) {
  EXPECT_TRUE(parallel_up_to_snapping({1000, 0}, {-1000, 1}));   // one unit of rounding
  EXPECT_FALSE(parallel_up_to_snapping({1000, 0}, {-1000, 100}));
  EXPECT_TRUE(parallel_up_to_snapping({3, 4}, {6, 8}));
}

// ---------------------------------------------------------------- segments

TEST(ExactOnSegment, ClosedSegmentHoldsItsEnds) {
  EXPECT_TRUE(on_segment(P(0, 0), P(4, 2), P(2, 1)));
  EXPECT_TRUE(on_segment(P(0, 0), P(4, 2), P(0, 0)));
  EXPECT_TRUE(on_segment(P(0, 0), P(4, 2), P(4, 2)));
  EXPECT_FALSE(on_segment(P(0, 0), P(4, 2), P(6, 3)));  // on the line, beyond the end
  EXPECT_FALSE(on_segment(P(0, 0), P(4, 2), P(2, 2)));
}

TEST(ExactOnSegment, OpenSegmentLeavesOutItsEnds) {
  EXPECT_TRUE(on_open_segment(P(0, 0), P(4, 2), P(2, 1)));
  EXPECT_FALSE(on_open_segment(P(0, 0), P(4, 2), P(0, 0)));
  EXPECT_FALSE(on_open_segment(P(0, 0), P(4, 2), P(4, 2)));
  EXPECT_FALSE(on_open_segment(P(0, 0), P(4, 2), P(-2, -1)));
}

TEST(ExactSameRay, SharedEndOverlap) {
  EXPECT_TRUE(same_ray(P(0, 0), P(4, 2), P(2, 1)));
  EXPECT_TRUE(same_ray(P(0, 0), P(2, 1), P(40, 20)));
  EXPECT_FALSE(same_ray(P(0, 0), P(4, 2), P(-2, -1)));  // opposite rays: a straight angle
  EXPECT_FALSE(same_ray(P(0, 0), P(4, 2), P(2, 2)));
}

TEST(ExactSegmentsMeet, ProperCrossing) {
  EXPECT_TRUE(segments_meet(P(0, 0), P(4, 4), P(0, 4), P(4, 0)));
  EXPECT_TRUE(segments_cross(P(0, 0), P(4, 4), P(0, 4), P(4, 0)));
}

TEST(ExactSegmentsMeet, TouchAtAnInteriorPoint) {
  EXPECT_TRUE(segments_meet(P(0, 0), P(4, 0), P(2, 0), P(2, 5)));
  EXPECT_FALSE(segments_cross(P(0, 0), P(4, 0), P(2, 0), P(2, 5)));
}

TEST(ExactSegmentsMeet, SharedEnd) {
  EXPECT_TRUE(segments_meet(P(0, 0), P(4, 0), P(4, 0), P(9, 3)));
  EXPECT_FALSE(segments_cross(P(0, 0), P(4, 0), P(4, 0), P(9, 3)));
}

TEST(ExactSegmentsMeet, CollinearOverlapAndGap) {
  EXPECT_TRUE(segments_meet(P(0, 0), P(4, 0), P(2, 0), P(9, 0)));
  EXPECT_FALSE(segments_meet(P(0, 0), P(4, 0), P(5, 0), P(9, 0)));
  EXPECT_FALSE(segments_cross(P(0, 0), P(4, 0), P(2, 0), P(9, 0)));
}

TEST(ExactSegmentsMeet, ParallelApartAndNearMiss) {
  EXPECT_FALSE(segments_meet(P(0, 0), P(4, 0), P(0, 1), P(4, 1)));
  EXPECT_FALSE(segments_meet(P(0, 0), P(4, 4), P(3, 2), P(9, -4)));
  EXPECT_FALSE(segments_meet(P(0, 0), P(kEdge, kEdge - 1), P(kEdge - 1, kEdge - 1), P(kEdge - 1, kEdge)));
}

TEST(ExactWithinAStep, OnlyStrictlyNearTheInterior) {
  EXPECT_TRUE(within_a_step(P(0, 0), P(10, 3), P(5, 2)));    // 0.48 steps off the line
  EXPECT_FALSE(within_a_step(P(0, 0), P(10, 0), P(5, 0)));   // on it
  EXPECT_FALSE(within_a_step(P(0, 0), P(10, 0), P(5, 1)));   // exactly one step
  EXPECT_FALSE(within_a_step(P(0, 0), P(10, 3), P(-1, 0)));  // beyond an end
}

// ---------------------------------------------------------------- rings

const IRing kSquare{P(0, 0), P(10, 0), P(10, 10), P(0, 10)};

// +1 strictly inside, 0 on the ring, -1 outside, as locate() answers.
int locate_ring(const IRing& r, const IPoint& q) {
  for (std::size_t i = 0; i < r.size(); ++i)
    if (on_segment(r[i], r[(i + 1) % r.size()], q)) return 0;
  return inside_ring(r, q) ? 1 : -1;
}

TEST(ExactRing, InsideOnAndOutside) {
  EXPECT_EQ(locate_ring(kSquare, P(5, 5)), 1);
  EXPECT_EQ(locate_ring(kSquare, P(10, 5)), 0);
  EXPECT_EQ(locate_ring(kSquare, P(0, 0)), 0);
  EXPECT_EQ(locate_ring(kSquare, P(11, 5)), -1);
  EXPECT_EQ(locate_ring(kSquare, P(-1, 10)), -1);
}

TEST(ExactRing, RayThroughAVertexCountsOnce) {
  const IRing diamond{P(0, -5), P(5, 0), P(0, 5), P(-5, 0)};
  EXPECT_TRUE(inside_ring(diamond, P(0, 0)));    // the ray passes through (5, 0)
  EXPECT_FALSE(inside_ring(diamond, P(-6, 0)));  // through both side vertices
  EXPECT_FALSE(inside_ring(diamond, P(6, 0)));
}

TEST(ExactRing, EdgeWalkedBothWaysCancels) {
  // A square with a slit walked up and back down along x = 5.
  const IRing slit{P(0, 0), P(5, 0), P(5, 6), P(5, 0), P(10, 0), P(10, 10), P(0, 10)};
  EXPECT_TRUE(inside_ring(slit, P(2, 3)));  // the ray crosses the slit twice
  EXPECT_TRUE(inside_ring(slit, P(7, 3)));
  EXPECT_FALSE(inside_ring(slit, P(12, 3)));
}

TEST(ExactRing, CrossesRayIsHalfOpenInY) {
  EXPECT_TRUE(crosses_ray(P(5, -1), P(5, 1), P(0, 0)));
  EXPECT_FALSE(crosses_ray(P(5, -1), P(5, 1), P(6, 0)));  // left of q
  EXPECT_TRUE(crosses_ray(P(5, 0), P(5, 1), P(0, 0)));    // the lower end counts
  EXPECT_FALSE(crosses_ray(P(5, -1), P(5, 0), P(0, 0)));  // the upper end does not
  EXPECT_FALSE(crosses_ray(P(1, 0), P(9, 0), P(0, 0)));   // a horizontal edge never
}

TEST(ExactRing, TwiceAreaIsSignedAndWide) {
  EXPECT_EQ(twice_area(kSquare), 200);
  const IRing cw(kSquare.rbegin(), kSquare.rend());
  EXPECT_EQ(twice_area(cw), -200);
  // The grid's own square, twice its area just below 2^(2 kGridBits + 1),
  // walked round often enough that the sum passes 2^63.
  constexpr int kLoops = 1 << (64 - 2 * kGridBits);
  IRing round;
  for (int k = 0; k < kLoops; ++k)
    for (const IPoint& q : {P(-kEdge, -kEdge), P(kEdge, -kEdge), P(kEdge, kEdge), P(-kEdge, kEdge)}) round.push_back(q);
  const i128 once = static_cast<i128>(2 * kEdge) * (2 * kEdge) * 2;
  EXPECT_TRUE(twice_area(round) == kLoops * once);
  EXPECT_TRUE(twice_area(round) > std::numeric_limits<i64>::max());
}

TEST(ExactBox, ContainsAndOverlaps) {
  const Box b = box_of(IRing{P(3, 1), P(-2, 7), P(5, 4)});
  EXPECT_EQ(b.x0, -2);
  EXPECT_EQ(b.y0, 1);
  EXPECT_EQ(b.x1, 5);
  EXPECT_EQ(b.y1, 7);
  EXPECT_TRUE(b.contains(P(5, 7)));
  EXPECT_FALSE(b.contains(P(6, 7)));
  EXPECT_TRUE(b.overlaps(Box{4, 6, 9, 9}));
  EXPECT_FALSE(b.overlaps(Box{5, 0, 9, 9}));  // touching only
}

TEST(ExactBounds, EmptyUntilAPointIsAdded) {
  Bounds b;
  EXPECT_FALSE(b.contains(Point{0, 0}));
  b.add({1.5, -2});
  b.add({-3, 4});
  EXPECT_EQ(b.x0, -3);
  EXPECT_EQ(b.y0, -2);
  EXPECT_EQ(b.x1, 1.5);
  EXPECT_EQ(b.y1, 4);
  EXPECT_TRUE(b.contains(Point{0, 0}));
  const Polygon p{{{0, 0}, {10, 0}, {10, 10}}, {{{2, 1}, {3, 1}, {3, 2}}}};
  const Bounds all = bounds_of(p);
  EXPECT_EQ(all.x1, 10);
  EXPECT_EQ(bounds_of(p.outer).y1, 10);
}

TEST(ExactUserCoordinates, OnSegmentAndRayAsOnTheGrid) {
  EXPECT_TRUE(on_segment(Point{0, 0}, Point{4, 2}, Point{2, 1}));
  EXPECT_FALSE(on_segment(Point{0, 0}, Point{4, 2}, Point{6, 3}));
  EXPECT_TRUE(crosses_ray(Point{5, -1}, Point{5, 1}, Point{0, 0}));
  EXPECT_FALSE(crosses_ray(Point{5, -1}, Point{5, 0}, Point{0, 0}));
}

// ---------------------------------------------------------------- ring locator

TEST(ExactRingLocator, AgreesWithLocateEverywhere) {
  // A spiky ring on even integers, so edge midpoints are exactly on edges,
  // plus one long edge that crosses every slab.
  std::mt19937 rng(99);
  Ring ring;
  const int n = 2000;
  for (int i = 0; i < n; ++i) {
    const double t = 2 * M_PI * i / n;
    const double r = (i % 2 == 0 ? 4000 : 2500) + 2.0 * static_cast<double>(rng() % 500);
    ring.push_back({2 * std::round(r * std::cos(t) / 2), 2 * std::round(r * std::sin(t) / 2)});
  }
  ring.push_back({0, 6000});
  ring.push_back({0, -6000});
  const detail::RingLocator locator(ring);
  std::vector<Point> queries;
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const Point a = ring[i];
    const Point b = ring[(i + 1) % ring.size()];
    queries.push_back(a);
    queries.push_back({(a.x + b.x) / 2, (a.y + b.y) / 2});
  }
  for (int i = 0; i < 20000; ++i)
    queries.push_back({static_cast<double>(rng() % 14000) - 7000, static_cast<double>(rng() % 14000) - 7000});
  int inside = 0;
  for (const Point& q : queries) {
    ASSERT_EQ(locator.locate(q), locate(ring, q)) << q.x << " " << q.y;
    inside += locator.locate(q) > 0 ? 1 : 0;
  }
  EXPECT_GT(inside, 1000);  // the test covers all three outcomes
}

TEST(ExactRingLocator, DegenerateRingsAreSafe) {
  const Ring flat{{0, 0}, {5, 0}, {10, 0}};
  const detail::RingLocator locator(flat);
  EXPECT_EQ(locator.locate({5, 0}), 0);
  EXPECT_EQ(locator.locate({5, 1}), -1);
  const Ring huge{{-1e308, -1.7e308}, {1e308, -1.7e308}, {0, 1.7e308}};
  const detail::RingLocator wide(huge);
  EXPECT_EQ(wide.locate({0, 0}), locate(huge, Point{0, 0}));
  EXPECT_EQ(wide.locate({0, 1e308}), locate(huge, Point{0, 1e308}));
}

// ---------------------------------------------------------------- properties

// Points that are often collinear and often shared: a small lattice, scaled
// and shifted to any magnitude of the grid, so that degenerate cases come up
// at 2^27 as often as at 1.
struct Sampler {
  std::mt19937_64 rng;
  i64 scale, dx, dy;
  explicit Sampler(unsigned seed) : rng(seed) {
    const int bits = static_cast<int>(rng() % 24);
    scale = i64{1} << bits;
    const i64 room = kEdge - 8 * scale;
    dx = static_cast<i64>(rng() % static_cast<std::uint64_t>(2 * room + 1)) - room;
    dy = static_cast<i64>(rng() % static_cast<std::uint64_t>(2 * room + 1)) - room;
  }
  IPoint operator()() {
    auto c = [&] { return static_cast<i64>(rng() % 17) - 8; };
    return {dx + scale * c(), dy + scale * c()};
  }
};

// Long double holds 64 bits of mantissa: each product of two grid
// differences (below 2^58) and their difference (below 2^59) is exact.
int ref_orient(const IPoint& a, const IPoint& b, const IPoint& c) {
  const long double v = static_cast<long double>(b.x - a.x) * static_cast<long double>(c.y - a.y) -
                        static_cast<long double>(b.y - a.y) * static_cast<long double>(c.x - a.x);
  return (v > 0) - (v < 0);
}

// Whether the closed segments meet, by solving a + t (b - a) = c + u (d - c)
// for t and u in [0, 1] (fractions compared in 128 bits), or for parallel
// segments by overlapping the ranges of their parameters on a's line.
bool ref_meet(const IPoint& a, const IPoint& b, const IPoint& c, const IPoint& d) {
  const i128 rx = b.x - a.x, ry = b.y - a.y, sx = d.x - c.x, sy = d.y - c.y;
  const i128 qx = c.x - a.x, qy = c.y - a.y;
  const i128 den = rx * sy - ry * sx;
  if (den != 0) {
    i128 tn = qx * sy - qy * sx, un = qx * ry - qy * rx, dd = den;
    if (dd < 0) {
      dd = -dd;
      tn = -tn;
      un = -un;
    }
    return 0 <= tn && tn <= dd && 0 <= un && un <= dd;
  }
  if (qx * ry - qy * rx != 0) return false;  // parallel lines apart
  if (rx == 0 && ry == 0 && sx == 0 && sy == 0) return a == c;
  if (rx == 0 && ry == 0) return ref_meet(c, d, a, b);
  // Parameters of c and d along a->b, times |r|^2.
  const i128 rr = rx * rx + ry * ry;
  const i128 tc = qx * rx + qy * ry;
  const i128 td = (d.x - a.x) * rx + (d.y - a.y) * ry;
  return std::max<i128>(0, std::min(tc, td)) <= std::min<i128>(rr, std::max(tc, td));
}

TEST(ExactProperties, OrientMatchesLongDouble) {
  for (unsigned seed = 1; seed <= 200; ++seed) {
    Sampler s(seed);
    for (int i = 0; i < 200; ++i) {
      const IPoint a = s(), b = s(), c = s();
      ASSERT_EQ(sign(orient(a, b, c)), ref_orient(a, b, c)) << "seed " << seed;
    }
  }
}

TEST(ExactProperties, SegmentsMeetMatchesParametricIntersection) {
  int met = 0, degenerate = 0;
  for (unsigned seed = 1; seed <= 200; ++seed) {
    Sampler s(seed);
    for (int i = 0; i < 200; ++i) {
      const IPoint a = s(), b = s(), c = s(), d = s();
      const bool meet = segments_meet(a, b, c, d);
      ASSERT_EQ(meet, ref_meet(a, b, c, d)) << "seed " << seed << " case " << i;
      ASSERT_EQ(meet, segments_meet(c, d, a, b));
      ASSERT_EQ(meet, segments_meet(b, a, d, c));
      if (segments_cross(a, b, c, d)) {
        ASSERT_TRUE(meet);
        ASSERT_FALSE(on_segment(a, b, c) || on_segment(a, b, d) || on_segment(c, d, a) || on_segment(c, d, b));
      }
      met += meet;
      degenerate += meet && !segments_cross(a, b, c, d);
    }
  }
  EXPECT_GT(met, 1000);
  EXPECT_GT(degenerate, 100);  // touching and overlapping cases are exercised
}

TEST(ExactProperties, OnSegmentMatchesMeetingAPoint) {
  for (unsigned seed = 1; seed <= 100; ++seed) {
    Sampler s(seed);
    for (int i = 0; i < 300; ++i) {
      const IPoint a = s(), b = s(), p = s();
      ASSERT_EQ(on_segment(a, b, p), ref_meet(a, b, p, p)) << "seed " << seed;
      ASSERT_EQ(on_open_segment(a, b, p), on_segment(a, b, p) && !(p == a) && !(p == b) && !(a == b));
    }
  }
}

TEST(ExactProperties, LocateRingMatchesUserCoordinateLocate) {
  // Stars on a small lattice, where doubles are exact: the grid's predicates
  // and the user-coordinate locate() (its on-segment test and its rounded
  // crossing) must agree on every lattice point.
  for (unsigned seed = 1; seed <= 40; ++seed) {
    std::mt19937 rng(seed);
    IRing r;
    Ring u;
    const int n = 5 + static_cast<int>(rng() % 20);
    for (int i = 0; i < n; ++i) {
      const double t = 2 * M_PI * i / n;
      const double rad = 3 + static_cast<double>(rng() % 12);
      const IPoint q{std::llround(rad * std::cos(t)), std::llround(rad * std::sin(t))};
      if (!r.empty() && r.back() == q) continue;
      r.push_back(q);
      u.push_back({static_cast<double>(q.x), static_cast<double>(q.y)});
    }
    for (i64 x = -16; x <= 16; ++x)
      for (i64 y = -16; y <= 16; ++y)
        ASSERT_EQ(locate_ring(r, P(x, y)), locate(u, Point{static_cast<double>(x), static_cast<double>(y)}))
            << "seed " << seed << " at " << x << " " << y;
  }
}

}  // namespace
}  // namespace alphadecomp
