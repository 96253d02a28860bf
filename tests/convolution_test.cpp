// The convolution engine on hand-made shapes whose bridges are known in closed
// form, against the paper's naive route (all element pairs), and the checker.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include "alphadecomp/bridges.hpp"
#include "alphadecomp/convolution.hpp"
#include "alphadecomp/errors.hpp"
#include "alphadecomp/geometry.hpp"
#include "convolution/edge_grid.hpp"
#include "convolution/edge_tree.hpp"
#include "convolution/elements.hpp"
#include "convolution/ring.hpp"

using namespace alphadecomp;

namespace {

Shape shape_of(Ring outer, std::vector<Ring> holes = {}) {
  Polygon p;
  p.outer = std::move(outer);
  p.holes = std::move(holes);
  return normalize(p);
}

int index_of(const Shape& s, int boundary, Point p) {
  const Ring& r = s.polygon.boundary(static_cast<std::size_t>(boundary));
  const auto it = std::find(r.begin(), r.end(), p);
  EXPECT_NE(it, r.end()) << "no vertex at (" << p.x << ", " << p.y << ")";
  return static_cast<int>(it - r.begin());
}

// Alpha for a given radius r = alpha * D / 2.
double alpha_for_radius(const Shape& s, double r) { return 2 * r / s.diameter; }

std::vector<AlphaBridge> checked_bridges(const Shape& s, double alpha) {
  auto b = convolution_bridges(s, alpha);
  EXPECT_EQ(check_bridges(s, alpha, b), "") << "alpha " << alpha;
  return b;
}

void expect_point(Point p, Point q, double tol = 1e-9) {
  EXPECT_NEAR(p.x, q.x, tol);
  EXPECT_NEAR(p.y, q.y, tol);
}

// Rectangle 10 x 4 with a slot of width 2 and depth 3 cut into its top.
Shape notch() { return shape_of({{0, 0}, {10, 0}, {10, 4}, {6, 4}, {6, 1}, {4, 1}, {4, 4}, {0, 4}}); }

// A cavity with a 2-wide neck opening upwards into a 10 x 10 body.
Shape bottle() {
  return shape_of({{0, 0}, {20, 0}, {20, 20}, {11, 20}, {11, 16}, {15, 16}, {15, 6}, {5, 6}, {5, 16}, {9, 16},
                   {9, 20}, {0, 20}});
}

bool pocket_contains(const Pocket& outer, const Pocket& inner, int n) {
  auto offset = [&](int v) { return (v - outer.first + n) % n; };
  return outer.boundary == inner.boundary && offset(inner.first) <= offset(inner.last) &&
         offset(inner.last) <= offset(outer.last);
}

}  // namespace

TEST(Convolution, ConvexShapesHaveNoBridges) {
  std::vector<Ring> shapes = {{{0, 0}, {3, 0}, {3, 1}, {0, 1}}};
  Ring hexagon;
  for (int i = 0; i < 6; ++i) hexagon.push_back({std::round(1000 * std::cos(i * std::numbers::pi / 3)),
                                                 std::round(1000 * std::sin(i * std::numbers::pi / 3))});
  shapes.push_back(hexagon);
  for (const Ring& r : shapes) {
    const Shape s = shape_of(r);
    for (double alpha : {0.01, 0.05, 0.3, 1.0, 3.0}) EXPECT_TRUE(checked_bridges(s, alpha).empty()) << alpha;
  }
}

TEST(Convolution, ElbowHasOneBridgeAtEveryAlpha) {
  const Shape s = shape_of({{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}});
  const int reflex = index_of(s, 0, {1, 1});
  ASSERT_NEAR(s.diameter, 2 * std::sqrt(2.0), 1e-12);
  for (double r : {0.01, 0.3, 0.99, 1.01, 2.0, 10.0}) {
    const auto b = checked_bridges(s, alpha_for_radius(s, r));
    ASSERT_EQ(b.size(), 1u) << "r = " << r;
    if (r < 1) {
      // On the reflex vertex's bisector, touching both incident edges.
      expect_point(b[0].center, {1 + r, 1 + r});
      expect_point(b[0].a, {1 + r, 1});
      expect_point(b[0].b, {1, 1 + r});
      EXPECT_EQ(b[0].source_a.kind, Source::Kind::Edge);
      EXPECT_EQ(b[0].pocket, (Pocket{0, reflex, reflex}));
    } else {
      // The feet have left the short edges: the circle rests on their ends.
      const double t = (1 + std::sqrt(2 * r * r - 1)) / 2;
      expect_point(b[0].center, {1 + t, 1 + t}, 1e-9);
      expect_point(b[0].a, {2, 1});
      expect_point(b[0].b, {1, 2});
      EXPECT_EQ(b[0].source_a, (Source{Source::Kind::Vertex, 0, index_of(s, 0, {2, 1})}));
      EXPECT_EQ(b[0].pocket, (Pocket{0, index_of(s, 0, {2, 1}), index_of(s, 0, {1, 2})}));
    }
  }
}

TEST(Convolution, NotchCornersCloseExactlyWhileTheCircleFitsInTheSlot) {
  const Shape s = notch();
  const double w = 2;
  const int left = index_of(s, 0, {4, 1});
  const int right = index_of(s, 0, {6, 1});
  for (double frac : {0.02, 0.3, 0.7, 0.99}) {
    const double alpha = frac * w / s.diameter;
    const auto b = checked_bridges(s, alpha);
    ASSERT_EQ(b.size(), 2u) << "alphaD/w = " << frac;
    EXPECT_EQ(b[0].pocket, (Pocket{0, right, right}));
    EXPECT_EQ(b[1].pocket, (Pocket{0, left, left}));
    const double r = alpha * s.diameter / 2;
    expect_point(b[0].center, {6 - r, 1 + r});
    expect_point(b[1].center, {4 + r, 1 + r});
  }
  // Wider than the slot: only the bridge across the mouth is left, and with
  // it the pocket is the whole slot.
  for (double frac : {1.01, 1.5, 4.0, 20.0}) {
    const double alpha = frac * w / s.diameter;
    const auto b = checked_bridges(s, alpha);
    ASSERT_EQ(b.size(), 1u) << "alphaD/w = " << frac;
    EXPECT_EQ(b[0].a, (Point{6, 4}));
    EXPECT_EQ(b[0].b, (Point{4, 4}));
    EXPECT_EQ(b[0].pocket, (Pocket{0, index_of(s, 0, {6, 4}), index_of(s, 0, {4, 4})}));
    const double r = alpha * s.diameter / 2;
    expect_point(b[0].center, {5, 4 + std::sqrt(r * r - 1)});
  }
}

TEST(Convolution, HoleBridgesExistExactlyWhileTheCircleFitsInTheHole) {
  const double h = 2;  // the square hole's largest circle has diameter h
  const Shape s = shape_of({{0, 0}, {10, 0}, {10, 10}, {0, 10}}, {{{4, 4}, {4, 6}, {6, 6}, {6, 4}}});
  for (double frac : {0.05, 0.5, 0.95}) {
    const double alpha = frac * h / s.diameter;
    const auto b = checked_bridges(s, alpha);
    ASSERT_EQ(b.size(), 4u) << frac;
    const double r = alpha * s.diameter / 2;
    for (const AlphaBridge& x : b) {
      EXPECT_EQ(x.pocket.boundary, 1);
      EXPECT_EQ(x.pocket.first, x.pocket.last);  // one corner, never the side with the root
      const Point corner = s.polygon.holes[0][static_cast<std::size_t>(x.pocket.first)];
      EXPECT_NEAR(distance(x.center, corner), r * std::sqrt(2.0), 1e-9);
      EXPECT_NEAR(distance(x.center, {5, 5}), (1 - r) * std::sqrt(2.0), 1e-9);
    }
  }
  for (double frac : {1.05, 2.0}) EXPECT_TRUE(checked_bridges(s, frac * h / s.diameter).empty()) << frac;
}

TEST(Convolution, HolePocketIsTheSideWithoutTheRoot) {
  // A hole with a big chamber (the root) and a narrow dead end to its right.
  const Shape s = shape_of({{0, 0}, {40, 0}, {40, 20}, {0, 20}},
                           {{{2, 2}, {2, 18}, {18, 18}, {18, 11}, {30, 11}, {30, 9}, {18, 9}, {18, 2}}});
  const double alpha = alpha_for_radius(s, 2.0);  // fits the chamber, not the 2-wide corridor
  const auto b = checked_bridges(s, alpha);
  const AlphaBridge* mouth = nullptr;
  for (const AlphaBridge& x : b) {
    if (x.a == Point{18, 9} || x.a == Point{18, 11}) mouth = &x;
  }
  ASSERT_NE(mouth, nullptr);
  // The corridor's vertices are the pocket; the chamber is not.
  const Ring& hole = s.polygon.holes[0];
  const int n = static_cast<int>(hole.size());
  for (Point p : {Point{30, 11}, Point{30, 9}}) {
    EXPECT_TRUE(pocket_contains(mouth->pocket, {1, index_of(s, 1, p), index_of(s, 1, p)}, n));
  }
  EXPECT_FALSE(pocket_contains(mouth->pocket, {1, index_of(s, 1, {2, 2}), index_of(s, 1, {2, 2})}, n));
}

TEST(Convolution, BottlePocketsNest) {
  const Shape s = bottle();
  const int n = static_cast<int>(s.polygon.outer.size());
  // Narrower than the neck: the four reflex corners of the body.
  EXPECT_EQ(checked_bridges(s, alpha_for_radius(s, 0.5)).size(), 4u);
  // Wider than the neck, narrower than the body: corners, the neck seen from
  // the body, and the mouth seen from outside.
  const auto mid = checked_bridges(s, alpha_for_radius(s, 3));
  ASSERT_EQ(mid.size(), 6u);
  const Pocket body{0, index_of(s, 0, {11, 16}), index_of(s, 0, {9, 16})};
  const Pocket bottle_pocket{0, index_of(s, 0, {11, 20}), index_of(s, 0, {9, 20})};
  int corners = 0;
  bool saw_body = false;
  bool saw_mouth = false;
  for (const AlphaBridge& b : mid) {
    saw_body |= b.pocket == body;
    saw_mouth |= b.pocket == bottle_pocket;
    if (b.pocket.first == b.pocket.last) {
      ++corners;
      EXPECT_TRUE(pocket_contains(body, b.pocket, n));
    }
  }
  EXPECT_EQ(corners, 4);
  EXPECT_TRUE(saw_body);
  EXPECT_TRUE(saw_mouth);
  EXPECT_TRUE(pocket_contains(bottle_pocket, body, n));
  // Wider than the body: only the mouth remains.
  const auto wide = checked_bridges(s, alpha_for_radius(s, 6));
  ASSERT_EQ(wide.size(), 1u);
  EXPECT_EQ(wide[0].pocket, bottle_pocket);
}

TEST(Convolution, CanonicalOrderAndDeterminism) {
  const Shape s = bottle();
  const double alpha = alpha_for_radius(s, 3);
  const auto b1 = convolution_bridges(s, alpha);
  const auto b2 = convolution_bridges(s, alpha);
  ASSERT_EQ(b1.size(), b2.size());
  for (std::size_t i = 0; i < b1.size(); ++i) {
    EXPECT_EQ(b1[i].center, b2[i].center);
    EXPECT_EQ(b1[i].pocket, b2[i].pocket);
    if (i == 0) continue;
    const Pocket& p = b1[i - 1].pocket;
    const Pocket& q = b1[i].pocket;
    EXPECT_TRUE(std::tie(p.boundary, p.first, p.last) <= std::tie(q.boundary, q.first, q.last));
  }
}

// The engine keeps the last shape's alpha-independent structures; a shape
// changed in place, or another shape in between, must not see stale ones.
TEST(Convolution, ShapeCacheNeverGivesStaleResults) {
  auto same = [](const std::vector<AlphaBridge>& x, const std::vector<AlphaBridge>& y) {
    if (x.size() != y.size()) return false;
    for (std::size_t i = 0; i < x.size(); ++i) {
      if (!(x[i].center == y[i].center) || !(x[i].a == y[i].a) || !(x[i].b == y[i].b)) return false;
      if (!(x[i].pocket == y[i].pocket)) return false;
    }
    return true;
  };
  const Shape a = bottle();
  const Shape b = notch();
  const double alpha = 0.2;
  const auto first = convolution_bridges(a, alpha);
  const auto other = convolution_bridges(b, alpha);
  EXPECT_TRUE(same(convolution_bridges(a, alpha), first));
  EXPECT_TRUE(same(convolution_bridges(Shape(a), alpha), first));
  EXPECT_TRUE(same(convolution_bridges(b, alpha), other));
  // The slot widened in place from 2 to 2.5, so the alpha-circle (r = 1.08)
  // now fits in it; D and the grid stay as they were.
  Shape wider = b;
  const std::vector<AlphaBridge> before = convolution_bridges(wider, alpha);
  for (Point& p : wider.polygon.outer) {
    if (p.x == 6) p.x = 6.5;
  }
  const Shape fresh = wider;
  const auto moved = convolution_bridges(wider, alpha);
  EXPECT_FALSE(same(moved, before));
  EXPECT_EQ(check_bridges(wider, alpha, moved), "");
  static_cast<void>(convolution_bridges(a, alpha));
  EXPECT_TRUE(same(convolution_bridges(fresh, alpha), moved));
}

TEST(Convolution, RejectsBadAlpha) {
  const Shape s = notch();
  EXPECT_THROW(convolution_bridges(s, 0), InputError);
  EXPECT_THROW(convolution_bridges(s, -1), InputError);
  EXPECT_THROW(convolution_bridges(s, std::nan("")), InputError);
  EXPECT_THROW(convolution(s, 0), InputError);
}

TEST(Convolution, CurveIsClosedAndOffsetByR) {
  const Shape s = bottle();
  const double alpha = 0.1;
  const double r = alpha * s.diameter / 2;
  const auto elements = convolution(s, alpha);
  const Ring& ring = s.polygon.outer;
  ASSERT_EQ(elements.size(), 2 * ring.size());
  for (std::size_t i = 0; i < elements.size(); ++i) {
    const ConvolutionElement& e = elements[i];
    const ConvolutionElement& next = elements[(i + 1) % elements.size()];
    expect_point(e.q, next.p, 1e-9);
    if (e.kind == ConvolutionElement::Kind::Arc) {
      const bool convex = !is_reflex(s.polygon, {0, e.index});
      EXPECT_EQ(e.angle_to > e.angle_from, convex) << e.index;
      EXPECT_NEAR(distance(e.p, e.center), r, 1e-9);
      EXPECT_NEAR(distance(e.q, e.center), r, 1e-9);
    } else {
      const Point a = ring[static_cast<std::size_t>(e.index)];
      const Point b = ring[(static_cast<std::size_t>(e.index) + 1) % ring.size()];
      EXPECT_NEAR(distance_to_segment(e.p, a, b), r, 1e-9);
      EXPECT_NEAR(distance_to_segment(e.q, a, b), r, 1e-9);
      EXPECT_LT(orient(a, b, e.p), 0);  // outward: right of the direction of travel
      EXPECT_LT(orient(a, b, e.q), 0);
    }
  }
}

TEST(CheckBridges, ReportsBrokenBridges) {
  const Shape s = notch();
  const double alpha = 0.05;
  auto good = convolution_bridges(s, alpha);
  ASSERT_EQ(good.size(), 2u);
  ASSERT_EQ(check_bridges(s, alpha, good), "");

  auto moved = good;
  moved[0].center.x -= 0.3;  // into the slot wall's neighbourhood
  EXPECT_NE(check_bridges(s, alpha, moved), "");

  auto off_circle = good;
  off_circle[0].a.y += 0.01;
  EXPECT_NE(check_bridges(s, alpha, off_circle), "");

  auto flipped = good;  // the complement chain is not a pocket
  std::swap(flipped[0].a, flipped[0].b);
  std::swap(flipped[0].source_a, flipped[0].source_b);
  flipped[0].pocket.first = (flipped[0].source_a.index + 1) % static_cast<int>(s.polygon.outer.size());
  flipped[0].pocket.last = flipped[0].source_b.index;
  EXPECT_NE(check_bridges(s, alpha, flipped), "");

  auto wrong_pocket = good;
  wrong_pocket[0].pocket.last += 1;
  EXPECT_NE(check_bridges(s, alpha, wrong_pocket), "");

  // An alpha too large for these circles: they now overlap the slot walls.
  EXPECT_NE(check_bridges(s, 3 * alpha, good), "");
}

namespace {

// The paper's naive route (Section 4.2.1): intersect every pair of
// non-adjacent convolution elements and keep the intersections whose
// alpha-circle is empty. Quadratic; only for small polygons.
struct Naive {
  const Shape& s;
  double r;
  std::vector<Point> centers;

  bool on_arc(const ConvolutionElement& e, Point x) const {
    const double two_pi = 2 * std::numbers::pi;
    const double phi = std::atan2(x.y - e.center.y, x.x - e.center.x);
    const double span = e.angle_to - e.angle_from;
    double off = span >= 0 ? phi - e.angle_from : e.angle_from - phi;
    off = std::fmod(std::fmod(off, two_pi) + two_pi, two_pi);
    if (off > two_pi - 1e-12) off -= two_pi;
    return off >= -1e-12 && off <= std::fabs(span) + 1e-12;
  }

  static std::vector<Point> line_circle(Point p, Point q, Point c, double r) {
    const double dx = q.x - p.x, dy = q.y - p.y;
    const double fx = p.x - c.x, fy = p.y - c.y;
    const double A = dx * dx + dy * dy, B = 2 * (fx * dx + fy * dy), C = fx * fx + fy * fy - r * r;
    const double disc = B * B - 4 * A * C;
    std::vector<Point> out;
    if (disc < 0) return out;
    for (double t : {(-B - std::sqrt(disc)) / (2 * A), (-B + std::sqrt(disc)) / (2 * A)}) {
      if (t >= 0 && t <= 1) out.push_back({p.x + t * dx, p.y + t * dy});
    }
    return out;
  }

  std::vector<Point> intersect(const ConvolutionElement& e, const ConvolutionElement& f) const {
    using K = ConvolutionElement::Kind;
    std::vector<Point> out;
    if (e.kind == K::Segment && f.kind == K::Segment) {
      const double rx = e.q.x - e.p.x, ry = e.q.y - e.p.y, sx = f.q.x - f.p.x, sy = f.q.y - f.p.y;
      const double den = rx * sy - ry * sx;
      if (den == 0) return out;
      const double qx = f.p.x - e.p.x, qy = f.p.y - e.p.y;
      const double t = (qx * sy - qy * sx) / den, u = (qx * ry - qy * rx) / den;
      if (t >= 0 && t <= 1 && u >= 0 && u <= 1) out.push_back({e.p.x + t * rx, e.p.y + t * ry});
    } else if (e.kind == K::Segment || f.kind == K::Segment) {
      const ConvolutionElement& seg = e.kind == K::Segment ? e : f;
      const ConvolutionElement& arc = e.kind == K::Segment ? f : e;
      for (Point x : line_circle(seg.p, seg.q, arc.center, r)) {
        if (on_arc(arc, x)) out.push_back(x);
      }
    } else {
      const double dx = f.center.x - e.center.x, dy = f.center.y - e.center.y;
      const double l = std::hypot(dx, dy);
      if (l == 0 || l >= 2 * r) return out;
      const double h = std::sqrt(r * r - l * l / 4);
      for (double sign : {-1.0, 1.0}) {
        const Point x{e.center.x + dx / 2 - sign * h * dy / l, e.center.y + dy / 2 + sign * h * dx / l};
        if (on_arc(e, x) && on_arc(f, x)) out.push_back(x);
      }
    }
    return out;
  }

  bool empty_circle(Point x) const {
    const Ring& ring = s.polygon.outer;
    for (std::size_t j = 0; j < ring.size(); ++j) {
      if (distance_to_segment(x, ring[j], ring[(j + 1) % ring.size()]) < r * (1 - 1e-9)) return false;
    }
    return true;
  }

  void run(double alpha) {
    const auto el = convolution(s, alpha);
    const std::size_t m = el.size();
    for (std::size_t i = 0; i < m; ++i) {
      for (std::size_t j = i + 2; j < m; ++j) {
        if (i == 0 && j == m - 1) continue;  // adjacent across the cycle's start
        for (Point x : intersect(el[i], el[j])) {
          if (!empty_circle(x)) continue;
          const bool seen = std::any_of(centers.begin(), centers.end(), [&](Point c) {
            return distance(c, x) < 1e-7 * s.diameter;
          });
          if (!seen) centers.push_back(x);
        }
      }
    }
  }
};

Shape random_star(std::mt19937& rng, int n) {
  std::uniform_real_distribution<double> radius(300, 1000);
  std::uniform_real_distribution<double> jitter(-0.4, 0.4);
  Ring ring;
  for (int i = 0; i < n; ++i) {
    const double phi = (i + jitter(rng)) * 2 * std::numbers::pi / n;
    const double rho = radius(rng);
    ring.push_back({std::round(rho * std::cos(phi)), std::round(rho * std::sin(phi))});
  }
  return shape_of(ring);
}

}  // namespace

TEST(Convolution, MatchesThePapersNaiveAllPairsRouteOnRandomStars) {
  std::mt19937 rng(20120301);
  int compared = 0;
  for (int t = 0; t < 60; ++t) {
    const Shape s = random_star(rng, 5 + t % 30);
    for (double alpha : {0.02, 0.05, 0.1, 0.2, 0.5, 1.0}) {
      const auto fast = checked_bridges(s, alpha);
      Naive naive{s, alpha * s.diameter / 2, {}};
      naive.run(alpha);
      // Every empty-circle intersection is one bridge; distinct bridges never
      // share a centre in general position.
      ASSERT_EQ(fast.size(), naive.centers.size()) << "star " << t << " alpha " << alpha;
      for (const AlphaBridge& b : fast) {
        const bool found = std::any_of(naive.centers.begin(), naive.centers.end(),
                                       [&](Point c) { return distance(c, b.center) < 1e-7 * s.diameter; });
        EXPECT_TRUE(found) << "star " << t << " alpha " << alpha << " centre " << b.center.x << ", " << b.center.y;
      }
      compared += static_cast<int>(fast.size());
    }
  }
  EXPECT_GT(compared, 200);
}

TEST(Convolution, MedialVertexAtClearanceRGivesOnlyTheParentBridge) {
  // The circle of radius 5 at the origin rests on three spikes D, F, H: a
  // vertex of the exterior medial axis at clearance exactly 5.
  const Shape s = shape_of({{-10, -20}, {10, -20}, {10, -6}, {4, -3}, {2, -8}, {0, -5}, {-2, -8}, {-4, -3}, {-10, -6}});
  const int d = index_of(s, 0, {4, -3});
  const int f = index_of(s, 0, {0, -5});
  const int h = index_of(s, 0, {-4, -3});
  const auto below = checked_bridges(s, alpha_for_radius(s, 4.9));
  ASSERT_EQ(below.size(), 2u);
  EXPECT_EQ(below[0].pocket, (Pocket{0, d, f}));
  EXPECT_EQ(below[1].pocket, (Pocket{0, f, h}));
  // At the vertex the two children and the parent are all empty circles;
  // only the parent, the bridge that persists above, is reported.
  const auto at = checked_bridges(s, alpha_for_radius(s, 5));
  ASSERT_EQ(at.size(), 1u);
  EXPECT_EQ(at[0].pocket, (Pocket{0, d, h}));
  expect_point(at[0].center, {0, 0});
  const auto above = checked_bridges(s, alpha_for_radius(s, 5.1));
  ASSERT_EQ(above.size(), 1u);
  EXPECT_EQ(above[0].pocket, (Pocket{0, d, h}));
}

namespace {

// The pixel outline of a digital disc (pixel edges only): every convex
// corner's arc is a quarter turn, the case the covers and arc bounds are for.
Shape staircase_disc(int radius) {
  Ring ring;
  auto height = [&](int x) {
    const double c = x + 0.5;
    return std::floor(std::sqrt(radius * radius - c * c));
  };
  for (int x = -radius; x < radius; ++x) {
    ring.push_back({static_cast<double>(x), -height(x)});
    ring.push_back({static_cast<double>(x + 1), -height(x)});
  }
  for (int x = radius - 1; x >= -radius; --x) {
    ring.push_back({static_cast<double>(x + 1), height(x)});
    ring.push_back({static_cast<double>(x), height(x)});
  }
  return shape_of(ring);
}

// A staircase disc with a staircase bay cut into one side: concave stretches
// where whole arcs lie in the stadium of an edge across the bay.
Shape staircase_bay() {
  Ring ring;
  for (int k = 0; k < 30; ++k) {  // down a staircase, then up one
    ring.push_back({static_cast<double>(k), static_cast<double>(-k)});
    ring.push_back({static_cast<double>(k + 1), static_cast<double>(-k)});
  }
  for (int k = 30; k > 0; --k) {
    ring.push_back({static_cast<double>(90 - k), static_cast<double>(-k)});
    ring.push_back({static_cast<double>(90 - k), static_cast<double>(-k + 1)});
  }
  ring.push_back({90, 20});
  ring.push_back({0, 20});
  return shape_of(ring);
}

bool same_bits(const std::vector<AlphaBridge>& x, const std::vector<AlphaBridge>& y) {
  if (x.size() != y.size()) return false;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!(x[i].center == y[i].center) || !(x[i].a == y[i].a) || !(x[i].b == y[i].b)) return false;
    if (!(x[i].source_a == y[i].source_a) || !(x[i].source_b == y[i].source_b) || !(x[i].pocket == y[i].pocket)) {
      return false;
    }
  }
  return true;
}

}  // namespace

TEST(ConvolutionGeometry, SegmentsDistanceMatchesSampling) {
  std::mt19937 rng(31337);
  std::uniform_real_distribution<double> coord(-10, 10);
  int crossing = 0;
  for (int t = 0; t < 2000; ++t) {
    const Point a{coord(rng), coord(rng)};
    const Point b = t % 10 == 0 ? a : Point{coord(rng), coord(rng)};  // some are points
    const Point c{coord(rng), coord(rng)};
    const Point d{coord(rng), coord(rng)};
    const double got = std::sqrt(conv::segments_distance2(a, b, c, d));
    constexpr int kSamples = 4000;
    double sampled = std::numeric_limits<double>::infinity();
    for (int k = 0; k <= kSamples; ++k) {
      const double u = static_cast<double>(k) / kSamples;
      const Point p{a.x + u * (b.x - a.x), a.y + u * (b.y - a.y)};
      sampled = std::min(sampled, conv::segment_distance(p, c, d));
    }
    // The samples are at most half a step from the nearest point of ab.
    EXPECT_LE(got, sampled + 1e-12) << t;
    EXPECT_GE(got, sampled - 0.5 * distance(a, b) / kSamples - 1e-12) << t;
    if (got == 0) ++crossing;
  }
  EXPECT_GT(crossing, 100);
}

// The engine drops a piece some edge covers and skips the exact clip by an
// edge the chord screen clears (translated-edge pieces); both must be
// conservative.
TEST(ConvolutionGeometry, CoversAndChordScreensAreConservative) {
  std::mt19937 rng(4711);
  std::uniform_real_distribution<double> unit(0, 1);
  std::uniform_real_distribution<double> coord(-3, 3);
  int covers = 0;
  int clears = 0;
  for (int t = 0; t < 3000; ++t) {
    const double r = 0.5 + 2 * unit(rng);
    conv::Element e;
    e.arc = t % 3 != 0;
    e.origin = {coord(rng), coord(rng)};
    const double phi = 2 * std::numbers::pi * unit(rng);
    e.dir = {std::cos(phi), std::sin(phi)};
    e.radius = r;
    e.length = e.arc ? 1 - std::cos(0.95 * std::numbers::pi * unit(rng)) : 4 * unit(rng);
    if (e.arc) e.origin = {0, 0};
    // Whole elements, short pieces (slivers) and pieces in between.
    const double span = t % 4 == 0 ? e.length : e.length * std::pow(10.0, -4 * unit(rng));
    const double lo = (e.length - span) * unit(rng);
    const double hi = lo + span;
    conv::EdgeTree::Cover cover;
    if (!conv::cover_piece(e, lo, hi, r, cover)) continue;
    for (int k = 0; k < 20; ++k) {
      const Point a{coord(rng) * r, coord(rng) * r};
      const Point b{a.x + coord(rng), a.y + coord(rng)};
      const bool by = cover.by(a, b);
      const bool clear = cover.clears(a, b);
      if (!by && !clear) continue;
      covers += by ? 1 : 0;
      clears += clear ? 1 : 0;
      for (int m = 0; m <= 200; ++m) {
        const Point p = e.at(lo + (hi - lo) * m / 200);
        const double d = conv::segment_distance(p, a, b);
        if (by) {
          EXPECT_LT(d, r) << t << " " << k << " " << m;
        }
        if (clear) {
          EXPECT_GE(d, r) << t << " " << k << " " << m;
        }
      }
    }
  }
  EXPECT_GT(covers, 1000);
  EXPECT_GT(clears, 1000);
}

// The grid's queries against brute force over all edges, on staircases and
// random stars (long diagonal edges crossing many cells), at cell sizes from
// a fraction of an edge to most of the shape, with query points on and off
// the grid.
TEST(ConvolutionGeometry, EdgeGridQueriesMatchBruteForce) {
  std::mt19937 rng(2468);
  std::vector<Shape> shapes{staircase_disc(30), staircase_bay()};
  for (int t = 0; t < 6; ++t) shapes.push_back(random_star(rng, 10 + 15 * t));
  int hits = 0;
  int rejects = 0;
  for (const Shape& s : shapes) {
    const conv::LocalRing ring = conv::make_local_ring(s.polygon, 0, s.mec.center);
    const int n = ring.size();
    const double m = ring.mean_length;
    for (const double cell : {0.3 * m, m, 2.5 * m, 0.2 * s.diameter, s.diameter}) {
      const conv::EdgeGrid grid(ring, cell, 1u << 20);
      ASSERT_TRUE(grid.usable());
      std::uniform_real_distribution<double> coord(-0.7 * s.diameter, 0.7 * s.diameter);
      std::uniform_real_distribution<double> radius(0.01, 1.5 * cell);
      std::vector<int> skip(static_cast<std::size_t>(n), 0);
      for (int q = 0; q < 300; ++q) {
        // Half the queries at a vertex, where edges crowd.
        const Point v = ring.v[static_cast<std::size_t>(q % n)];
        const Point p = q % 2 == 0 ? Point{coord(rng), coord(rng)} : Point{v.x + 0.1 * coord(rng) / s.diameter, v.y};
        const double rad = radius(rng);
        const double reject = q % 3 == 0 ? 0.3 * rad : -1.0;
        for (int j = 0; j < n; ++j) skip[static_cast<std::size_t>(j)] = (j + q) % 5 == 0 ? q + 1 : 0;
        std::vector<int> within_brute;
        std::vector<int> near_brute;
        bool any = false;
        bool rejected = false;
        for (int j = 0; j < n; ++j) {
          const double d2 = ring.edge_distance2(p, j);
          if (d2 < rad * rad) {
            within_brute.push_back(j);
            any = true;
            if (skip[static_cast<std::size_t>(j)] != q + 1) near_brute.push_back(j);
          }
          if (reject > 0 && d2 < reject * reject) rejected = true;
        }
        EXPECT_EQ(grid.any_within(p, rad), any);
        std::vector<int> got;
        grid.within(p, rad, got);
        std::sort(got.begin(), got.end());
        EXPECT_EQ(got, within_brute);
        got.assign(1, -7);  // appends after what is there
        const bool rej = grid.near(p, reject, rad, skip.data(), q + 1, got);
        ASSERT_EQ(rej, rejected);
        ASSERT_FALSE(got.empty());
        EXPECT_EQ(got.front(), -7);
        if (rej) {
          EXPECT_EQ(got.size(), 1u);
          ++rejects;
          continue;
        }
        std::sort(got.begin() + 1, got.end());
        EXPECT_EQ(std::vector<int>(got.begin() + 1, got.end()), near_brute);
        hits += static_cast<int>(near_brute.size());
      }
    }
  }
  EXPECT_GT(hits, 1000);
  EXPECT_GT(rejects, 50);
}

// Too fine a grid is refused; the engine then stays with the tree.
TEST(ConvolutionGeometry, EdgeGridRefusesTooManyCells) {
  const Shape s = staircase_disc(20);
  const conv::LocalRing ring = conv::make_local_ring(s.polygon, 0, s.mec.center);
  EXPECT_FALSE(conv::EdgeGrid(ring, 0.01, 1000).usable());
  EXPECT_FALSE(conv::EdgeGrid(ring, 0, 1000).usable());
  EXPECT_TRUE(conv::EdgeGrid(ring, 5, 1000).usable());
}

// ArcReach rules an edge out before the exact clip: it must never rule out
// an edge closer than r to the arc piece, and (being exact up to its 2e-9
// margin) it keeps no edge clearly farther. Arcs of every width up to just
// short of a half turn, slivers included; the distance is sampled by angle,
// so a sample is within r * step / 2 of the true nearest point.
TEST(ConvolutionGeometry, ArcReachIsTheArcPiecesNeighbourhood) {
  std::mt19937 rng(8642);
  std::uniform_real_distribution<double> unit(0, 1);
  constexpr int kSamples = 2000;
  int out = 0;
  int in = 0;
  for (int t = 0; t < 4000; ++t) {
    const double r = 0.5 + 3 * unit(rng);
    const Point c{4 * unit(rng) - 2, 4 * unit(rng) - 2};
    const double theta0 = 2 * std::numbers::pi * unit(rng);
    const double width = t % 5 == 0 ? 1e-6 * unit(rng) : 0.998 * std::numbers::pi * unit(rng);
    auto on = [&](double theta) { return Point{c.x + r * std::cos(theta), c.y + r * std::sin(theta)}; };
    const conv::ArcReach reach(c, on(theta0), on(theta0 + width), r);
    for (int k = 0; k < 10; ++k) {
      const double rho = 3 * r * unit(rng);
      const double phi = 2 * std::numbers::pi * unit(rng);
      const Point a{c.x + rho * std::cos(phi), c.y + rho * std::sin(phi)};
      const double len = (k % 3 == 0 ? 0.05 : 2.0) * r * unit(rng) + 1e-3;
      const double psi = 2 * std::numbers::pi * unit(rng);
      const Point b{a.x + len * std::cos(psi), a.y + len * std::sin(psi)};
      double sampled = std::numeric_limits<double>::infinity();
      for (int m = 0; m <= kSamples; ++m) {
        sampled = std::min(sampled, conv::segment_distance(on(theta0 + width * m / kSamples), a, b));
      }
      if (!reach.reaches(a, b)) {
        ++out;
        EXPECT_GE(sampled, r) << t << " " << k;
      } else {
        ++in;
        EXPECT_LT(sampled, r * (1 + 1e-8) + 0.5 * r * width / kSamples) << t << " " << k;
      }
    }
  }
  EXPECT_GT(out, 10000);
  EXPECT_GT(in, 10000);
}

// The grid's capped query with a cover (the one the clipping uses where
// covers are on) against brute force: Reject exactly when some edge is
// closer than `reject` or covers the piece within the radius; otherwise the
// edges in reach (not skipped, not cleared), all of them or the cap + 1
// nearest.
TEST(ConvolutionGeometry, EdgeGridCappedQueryMatchesBruteForce) {
  std::mt19937 rng(1357);
  std::uniform_real_distribution<double> unit(0, 1);
  std::vector<Shape> shapes{staircase_disc(30), staircase_bay()};
  for (int t = 0; t < 4; ++t) shapes.push_back(random_star(rng, 20 + 30 * t));
  int rejects = 0;
  int capped = 0;
  int complete = 0;
  for (const Shape& s : shapes) {
    const conv::LocalRing ring = conv::make_local_ring(s.polygon, 0, s.mec.center);
    const int n = ring.size();
    for (const double r : {2 * ring.mean_length, 6 * ring.mean_length}) {
      const conv::EdgeGrid grid(ring, r, 1u << 20);
      ASSERT_TRUE(grid.usable());
      std::vector<int> skip(static_cast<std::size_t>(n), 0);
      for (int q = 0; q < 300; ++q) {
        const int i = q % n;
        if (!ring.convex[static_cast<std::size_t>(i)]) continue;
        const conv::Element e = conv::arc_element(ring, i, r);
        const double lo = e.length * unit(rng) * 0.5;
        const double hi = lo + (e.length - lo) * unit(rng);
        conv::EdgeTree::Cover cover;
        conv::cover_piece(e, lo, hi, r, cover);
        const conv::ArcReach reach(e.origin, e.at(lo), e.at(hi), r);
        if (q % 2 == 0) cover.reach = &reach;
        const Point m = e.at(0.5 * (lo + hi));
        const double h = e.reach(lo, hi, m);
        const double reject = r - h;
        for (int j = 0; j < n; ++j) skip[static_cast<std::size_t>(j)] = (j + q) % 4 == 0 ? q + 1 : 0;
        bool rejected = false;
        std::vector<std::pair<double, int>> found;
        for (int j = 0; j < n; ++j) {
          const Point a = ring.v[static_cast<std::size_t>(j)];
          const Point b = ring.v[static_cast<std::size_t>(ring.next(j))];
          const double d2 = ring.edge_distance2(m, j);
          if (d2 >= (r + h) * (r + h)) continue;
          if ((reject > 0 && d2 < reject * reject) || cover.by(a, b)) rejected = true;
          if (skip[static_cast<std::size_t>(j)] != q + 1 && !cover.clears(a, b)) found.emplace_back(d2, j);
        }
        std::vector<int> got{-7};  // appends after what is there
        int rejector = -1;
        const auto kind = grid.near(m, reject, r + h, 8, skip.data(), q + 1, got, &cover, &rejector);
        ASSERT_EQ(got.front(), -7);
        if (rejected) {
          ASSERT_EQ(kind, conv::EdgeTree::Near::Reject) << q;
          ASSERT_GE(rejector, 0);
          const Point a = ring.v[static_cast<std::size_t>(rejector)];
          const Point b = ring.v[static_cast<std::size_t>(ring.next(rejector))];
          EXPECT_TRUE((reject > 0 && ring.edge_distance2(m, rejector) < reject * reject) || cover.by(a, b));
          ++rejects;
          continue;
        }
        std::sort(found.begin(), found.end());
        if (found.size() > 8) {
          ASSERT_EQ(kind, conv::EdgeTree::Near::Capped) << q;
          found.resize(9);
          ++capped;
        } else {
          ASSERT_EQ(kind, conv::EdgeTree::Near::Complete) << q;
          ++complete;
        }
        std::vector<int> want;
        for (const auto& f : found) want.push_back(f.second);
        std::sort(want.begin(), want.end());
        std::vector<int> mine(got.begin() + 1, got.end());
        std::sort(mine.begin(), mine.end());
        EXPECT_EQ(mine, want) << q;
      }
    }
  }
  EXPECT_GT(rejects, 50);
  EXPECT_GT(capped, 20);
  EXPECT_GT(complete, 50);
}

// The dead radii learnt from earlier calls (an element wholly blocked at r
// is wholly blocked at every larger r) must not change any bridge: alpha
// swept up, down and repeated on one cached shape against a fresh cache for
// every call.
TEST(Convolution, SameBridgesWithAndWithoutDeadRadii) {
  std::mt19937 rng(2024);
  std::vector<Shape> shapes{staircase_disc(50), staircase_bay()};
  for (int t = 0; t < 6; ++t) shapes.push_back(random_star(rng, 40 + 30 * t));
  const Shape other = shape_of({{0, 0}, {4, 0}, {4, 4}, {0, 4}});
  const std::vector<double> up{0.01, 0.02, 0.05, 0.05, 0.0500001, 0.077, 0.118, 0.181, 0.277, 0.425, 0.652, 1.0};
  std::vector<double> sweep = up;
  sweep.insert(sweep.end(), up.rbegin(), up.rend());
  int bridges = 0;
  for (const Shape& s : shapes) {
    std::vector<std::vector<AlphaBridge>> fresh;
    for (const double alpha : sweep) {
      static_cast<void>(convolution_bridges(other, alpha));  // a fresh cache for s
      fresh.push_back(convolution_bridges(s, alpha));
    }
    static_cast<void>(convolution_bridges(other, 0.1));
    for (std::size_t k = 0; k < sweep.size(); ++k) {
      const auto cached = convolution_bridges(s, sweep[k]);
      EXPECT_TRUE(same_bits(cached, fresh[k])) << "alpha " << sweep[k];
      bridges += static_cast<int>(cached.size());
    }
  }
  EXPECT_GT(bridges, 1000);
}
