// The medial engine for alpha-bridges (Section 4.2): hand-made shapes whose
// bridges are known, Lemma 4.8 on real silhouettes, and the local-frame
// circle events (src/medial/circle_events.hpp) against stock Boost.
#include <gtest/gtest.h>

#include <boost/polygon/voronoi.hpp>

#include <algorithm>
#include <array>
#include <cstdint>
#include <cmath>
#include <filesystem>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "alphadecomp/bridges.hpp"
#include "alphadecomp/errors.hpp"
#include "alphadecomp/geometry.hpp"
#include "alphadecomp/trace.hpp"
#include "medial/circle_events.hpp"
#include "test_util.hpp"

namespace alphadecomp {
namespace {

Shape shape_of(Ring outer, std::vector<Ring> holes = {}) {
  Polygon p;
  p.outer = std::move(outer);
  p.holes = std::move(holes);
  return normalize(p);
}

Ring rect(double x0, double y0, double x1, double y1) { return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}; }

// A square 0..100 with a notch w wide and d deep cut down from the middle of its top.
Shape notched_square(double w, double d) {
  const double a = 50 - w / 2, b = 50 + w / 2;
  return shape_of({{0, 0}, {100, 0}, {100, 100}, {b, 100}, {b, 100 - d}, {a, 100 - d}, {a, 100}, {0, 100}});
}

// A 200 x 200 block with a bottle-shaped cavity opening at the top: a neck
// 20 wide and 50 deep above a 100 x 100 chamber.
Shape bottle() {
  return shape_of({{0, 0},
                   {200, 0},
                   {200, 200},
                   {110, 200},
                   {110, 150},
                   {150, 150},
                   {150, 50},
                   {50, 50},
                   {50, 150},
                   {90, 150},
                   {90, 200},
                   {0, 200}});
}

Shape elbow() { return shape_of({{0, 0}, {20, 0}, {20, 10}, {10, 10}, {10, 20}, {0, 20}}); }

std::vector<double> default_alphas() {
  std::vector<double> a;
  for (int i = 0; i < 8; ++i) a.push_back(0.05 * std::pow(1.0 / 0.05, i / 7.0));
  return a;
}

int vertex_index(const Ring& r, Point p) {
  for (std::size_t i = 0; i < r.size(); ++i)
    if (r[i] == p) return static_cast<int>(i);
  return -1;
}

// Where a tangent point sits along its ring: vertex i is i, a point on edge i
// is i plus its fraction of the edge.
double ring_position(const Polygon& p, const Source& s, Point at) {
  const Ring& r = p.boundary(static_cast<std::size_t>(s.boundary));
  if (s.kind == Source::Kind::Vertex) return s.index;
  const Point u = r[s.index], v = r[(s.index + 1) % r.size()];
  return s.index + distance(u, at) / distance(u, v);
}

// The pocket as an arc [start, start + length] of its ring, in vertex units.
struct Arc {
  int boundary = 0;
  double start = 0;
  double length = 0;
  double n = 0;
};

Arc pocket_arc(const Polygon& p, const AlphaBridge& b) {
  Arc a;
  a.boundary = b.pocket.boundary;
  a.n = static_cast<double>(p.boundary(static_cast<std::size_t>(a.boundary)).size());
  a.start = ring_position(p, b.source_a, b.a);
  a.length = std::fmod(ring_position(p, b.source_b, b.b) - a.start + a.n, a.n);
  return a;
}

double forward(double from, double to, double n) {
  double d = std::fmod(to - from + 2 * n, n);
  if (d > n - 1e-9) d = 0;
  return d;
}

bool contains(const Arc& outer, const Arc& inner, double eps = 1e-7) {
  if (outer.boundary != inner.boundary) return false;
  const double d = forward(outer.start, inner.start, outer.n);
  return d + inner.length <= outer.length + eps;
}

bool disjoint(const Arc& p, const Arc& q, double eps = 1e-7) {
  if (p.boundary != q.boundary) return true;
  return forward(p.start, q.start, p.n) >= p.length - eps && forward(q.start, p.start, p.n) >= q.length - eps;
}

double loop_area(const Polygon& p, const AlphaBridge& b) {
  const Ring& r = p.boundary(static_cast<std::size_t>(b.pocket.boundary));
  std::vector<Point> loop{b.a};
  const int n = static_cast<int>(r.size());
  const bool empty_chain = b.source_a.kind == Source::Kind::Edge && b.source_b.kind == Source::Kind::Edge &&
                           b.source_a.index == b.source_b.index;
  if (!empty_chain)
    for (int i = b.pocket.first;; i = (i + 1) % n) {
      loop.push_back(r[i]);
      if (i == b.pocket.last) break;
    }
  loop.push_back(b.b);
  return signed_area(loop);
}

// Every bridge: its alpha-circle touches P at a and b on the named sources,
// its pocket indices follow the convention in bridges.hpp and the pocket with
// the bridge bounds a region outside P (a clockwise loop); check_bridges()
// adds that the circle is empty of P.
std::string validate(const Shape& s, double alpha, const std::vector<AlphaBridge>& bs) {
  const double r = alpha * s.diameter / 2, tol = 1e-9 * s.diameter;
  std::ostringstream why;
  for (std::size_t i = 0; i < bs.size(); ++i) {
    const AlphaBridge& b = bs[i];
    why << "bridge " << i << " at alpha " << alpha << ": ";
    if (std::abs(distance(b.center, b.a) - r) > tol || std::abs(distance(b.center, b.b) - r) > tol)
      return why.str() + "tangent point not on the circle";
    for (const auto& [src, at] : {std::pair{b.source_a, b.a}, std::pair{b.source_b, b.b}}) {
      const Ring& ring = s.polygon.boundary(static_cast<std::size_t>(src.boundary));
      if (src.kind == Source::Kind::Vertex && !(ring[src.index] == at)) return why.str() + "vertex source mismatch";
      if (src.kind == Source::Kind::Edge &&
          distance_to_segment(at, ring[src.index], ring[(src.index + 1) % ring.size()]) > tol)
        return why.str() + "edge source mismatch";
    }
    const int n = static_cast<int>(s.polygon.boundary(static_cast<std::size_t>(b.pocket.boundary)).size());
    const int first = b.source_a.kind == Source::Kind::Vertex ? b.source_a.index : (b.source_a.index + 1) % n;
    if (b.pocket.first != first || b.pocket.last != b.source_b.index || b.source_a.boundary != b.pocket.boundary ||
        b.source_b.boundary != b.pocket.boundary)
      return why.str() + "pocket indices";
    if (!(loop_area(s.polygon, b) < 0)) return why.str() + "pocket loop is not clockwise";
  }
  for (std::size_t i = 1; i < bs.size(); ++i) {
    const auto& p = bs[i - 1].pocket;
    const auto& q = bs[i].pocket;
    if (std::tie(p.boundary, p.first, p.last) > std::tie(q.boundary, q.first, q.last))
      return "bridges not in canonical order";
  }
  if (std::string c = check_bridges(s, alpha, bs); !c.empty()) return "check_bridges: " + c;
  return "";
}

// Lemma 4.8 at one alpha.
std::string nest_or_disjoint(const Shape& s, const std::vector<AlphaBridge>& bs) {
  std::vector<Arc> arcs;
  for (const AlphaBridge& b : bs) arcs.push_back(pocket_arc(s.polygon, b));
  for (std::size_t i = 0; i < bs.size(); ++i)
    for (std::size_t j = i + 1; j < bs.size(); ++j) {
      const Arc& p = arcs[i];
      const Arc& q = arcs[j];
      if (!contains(p, q) && !contains(q, p) && !disjoint(p, q))
        return "pockets " + std::to_string(i) + " and " + std::to_string(j) + " overlap";
    }
  return "";
}

TEST(Medial, ConvexPolygonHasNoBridges) {
  const Shape s = shape_of({{0, 0}, {4, -1}, {9, 1}, {10, 6}, {5, 9}, {-1, 5}});
  const auto axis = medial_axis(s);
  EXPECT_DOUBLE_EQ(axis_diameter(*axis), s.diameter);
  for (double a : default_alphas()) EXPECT_TRUE(bridges(*axis, a).empty()) << a;
  EXPECT_TRUE(critical_alphas(*axis, 0, 10).empty());
}

TEST(Medial, ElbowHasOneBridgeFromItsReflexVertexAtEveryAlpha) {
  const Shape s = elbow();
  const auto axis = medial_axis(s);
  const int reflex = vertex_index(s.polygon.outer, {10, 10});
  ASSERT_GE(reflex, 0);
  for (double a : default_alphas()) {
    const auto bs = bridges(*axis, a);
    ASSERT_EQ(bs.size(), 1u) << "alpha " << a;
    EXPECT_EQ(validate(s, a, bs), "");
    const Arc arc = pocket_arc(s.polygon, bs[0]);
    EXPECT_TRUE(contains(arc, Arc{0, static_cast<double>(reflex), 0, arc.n})) << "alpha " << a;
  }
  // Small circles fit in the corner: the pocket is the reflex vertex alone.
  const auto small = bridges(*axis, 0.05);
  EXPECT_EQ(small[0].source_a.kind, Source::Kind::Edge);
  EXPECT_EQ(small[0].source_b.kind, Source::Kind::Edge);
  EXPECT_EQ(small[0].pocket, (Pocket{0, reflex, reflex}));
  // Large ones rest on the arm tips: the bridge is the hull edge.
  const auto large = bridges(*axis, 1.0);
  EXPECT_EQ(large[0].source_a.kind, Source::Kind::Vertex);
  EXPECT_EQ(large[0].source_b.kind, Source::Kind::Vertex);
  EXPECT_EQ(large[0].a, (Point{20, 10}));
  EXPECT_EQ(large[0].b, (Point{10, 20}));
}

TEST(Medial, ElbowBridgeIsOnTheBisector) {
  const Shape s = elbow();
  const double alpha = 0.1;
  const auto bs = bridges(*medial_axis(s), alpha);
  ASSERT_EQ(bs.size(), 1u);
  const double r = alpha * s.diameter / 2;
  EXPECT_NEAR(bs[0].center.x, 10 + r, 1e-9);
  EXPECT_NEAR(bs[0].center.y, 10 + r, 1e-9);
  EXPECT_NEAR(bs[0].a.x, 10 + r, 1e-9);
  EXPECT_NEAR(bs[0].a.y, 10, 1e-9);
  EXPECT_NEAR(bs[0].b.x, 10, 1e-9);
  EXPECT_NEAR(bs[0].b.y, 10 + r, 1e-9);
}

// Below alphaD = w the circles reach the notch's floor corners; above it they
// no longer fit and the only bridge closes the notch's mouth.
TEST(Medial, NotchChangesAtItsWidth) {
  const double w = 20;
  const Shape s = notched_square(w, 30);
  const auto axis = medial_axis(s);
  const double critical = w / s.diameter;
  const Ring& r = s.polygon.outer;
  const int floor_a = vertex_index(r, {40, 70}), floor_b = vertex_index(r, {60, 70});
  const int mouth_a = vertex_index(r, {60, 100}), mouth_b = vertex_index(r, {40, 100});
  ASSERT_TRUE(floor_a >= 0 && floor_b >= 0 && mouth_a >= 0 && mouth_b >= 0);

  const double below = critical * 0.98, above = critical * 1.02;
  const auto in = bridges(*axis, below);
  ASSERT_EQ(in.size(), 2u);
  EXPECT_EQ(validate(s, below, in), "");
  std::vector<int> corners;
  for (const auto& b : in) {
    EXPECT_EQ(b.pocket.first, b.pocket.last);
    corners.push_back(b.pocket.first);
  }
  std::sort(corners.begin(), corners.end());
  EXPECT_EQ(corners, (std::vector<int>{std::min(floor_a, floor_b), std::max(floor_a, floor_b)}));

  const auto out = bridges(*axis, above);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(validate(s, above, out), "");
  EXPECT_EQ(out[0].source_a, (Source{Source::Kind::Vertex, 0, mouth_a}));
  EXPECT_EQ(out[0].source_b, (Source{Source::Kind::Vertex, 0, mouth_b}));
  EXPECT_EQ(out[0].pocket, (Pocket{0, mouth_a, mouth_b}));

  // The change is one of the critical values.
  const auto crit = critical_alphas(*axis, below, above);
  ASSERT_FALSE(crit.empty());
  EXPECT_NEAR(crit.front(), critical, 1e-12);
}

TEST(Medial, HoleGivesBridgesOnlyWhileItsLargestCircleFits) {
  const double h = 20;
  const Shape s = shape_of(rect(0, 0, 100, 100), {rect(40, 40, 40 + h, 40 + h)});
  const auto axis = medial_axis(s);
  const double critical = h / s.diameter;
  const auto in = bridges(*axis, critical * 0.98);
  ASSERT_EQ(in.size(), 4u);
  EXPECT_EQ(validate(s, critical * 0.98, in), "");
  for (std::size_t i = 0; i < in.size(); ++i) {
    EXPECT_EQ(in[i].pocket.boundary, 1);
    EXPECT_EQ(in[i].pocket.first, static_cast<int>(i));  // one per hole corner
    EXPECT_EQ(in[i].pocket.last, static_cast<int>(i));
  }
  EXPECT_TRUE(bridges(*axis, critical * 1.02).empty());
  EXPECT_TRUE(bridges(*axis, 0.5).empty());
}

TEST(Medial, BottlePocketsNest) {
  const Shape s = bottle();
  const auto axis = medial_axis(s);
  // Circles of radius 25: too big for the neck (half-width 10), small enough
  // for the chamber (half-width 50).
  const double alpha = 50 / s.diameter;
  const auto bs = bridges(*axis, alpha);
  EXPECT_EQ(validate(s, alpha, bs), "");
  EXPECT_EQ(nest_or_disjoint(s, bs), "");
  // Four chamber corners, one across the chamber below the neck, one across the mouth.
  ASSERT_EQ(bs.size(), 6u);
  int mouth = -1, chamber = -1;
  for (std::size_t i = 0; i < bs.size(); ++i) {
    if (bs[i].center.y > 200) mouth = static_cast<int>(i);
    if (bs[i].center.y > 100 && bs[i].center.y < 150 && std::abs(bs[i].center.x - 100) < 1e-9)
      chamber = static_cast<int>(i);
  }
  ASSERT_GE(mouth, 0);
  ASSERT_GE(chamber, 0);
  const Arc m = pocket_arc(s.polygon, bs[mouth]), c = pocket_arc(s.polygon, bs[chamber]);
  EXPECT_TRUE(contains(m, c));
  EXPECT_GT(m.length, c.length);
  int inside_chamber = 0;
  for (std::size_t i = 0; i < bs.size(); ++i) {
    if (static_cast<int>(i) == mouth || static_cast<int>(i) == chamber) continue;
    const Arc corner = pocket_arc(s.polygon, bs[i]);
    inside_chamber += contains(c, corner) && c.length > corner.length;
  }
  EXPECT_EQ(inside_chamber, 4);

  // Across alpha: the corner bridges at a smaller alpha lie in these pockets.
  const double small = 10 / s.diameter;
  const auto low = bridges(*axis, small);
  const auto up = enclosing_bridges(*axis, small, alpha);
  ASSERT_EQ(up.size(), low.size());
  for (std::size_t i = 0; i < low.size(); ++i) {
    ASSERT_FALSE(up[i].empty()) << i;
    for (int j : up[i]) EXPECT_TRUE(contains(pocket_arc(s.polygon, bs[j]), pocket_arc(s.polygon, low[i])));
    EXPECT_EQ(up[i].back(), mouth);  // the outermost is the mouth
  }
}

TEST(Medial, EnclosingBridgesOfHoleVanishWithTheHole) {
  const Shape s = shape_of(rect(0, 0, 100, 100), {rect(40, 40, 60, 60)});
  const auto axis = medial_axis(s);
  const double critical = 20 / s.diameter;
  const auto up = enclosing_bridges(*axis, critical / 4, critical / 2);
  ASSERT_EQ(up.size(), 4u);
  for (const auto& u : up) EXPECT_EQ(u.size(), 1u);
  for (const auto& u : enclosing_bridges(*axis, critical / 4, critical * 1.5)) EXPECT_TRUE(u.empty());
  EXPECT_THROW(enclosing_bridges(*axis, 0.2, 0.1), InputError);
}

TEST(Medial, CriticalAlphasAreSortedAndBracketChanges) {
  const Shape s = bottle();
  const auto axis = medial_axis(s);
  const auto crit = critical_alphas(*axis, 0.01, 2);
  ASSERT_GE(crit.size(), 2u);
  EXPECT_TRUE(std::is_sorted(crit.begin(), crit.end()));
  EXPECT_EQ(std::adjacent_find(crit.begin(), crit.end()), crit.end());
  // Between consecutive critical values the sources stay the same.
  for (std::size_t i = 0; i + 1 < crit.size(); ++i) {
    const double lo = crit[i] + (crit[i + 1] - crit[i]) * 0.25, hi = crit[i] + (crit[i + 1] - crit[i]) * 0.75;
    const auto p = bridges(*axis, lo), q = bridges(*axis, hi);
    ASSERT_EQ(p.size(), q.size()) << "between " << crit[i] << " and " << crit[i + 1];
    for (std::size_t j = 0; j < p.size(); ++j) {
      EXPECT_EQ(p[j].source_a, q[j].source_a);
      EXPECT_EQ(p[j].source_b, q[j].source_b);
    }
  }
}

TEST(Medial, RejectsBadAlpha) {
  const auto axis = medial_axis(elbow());
  EXPECT_THROW(bridges(*axis, 0), InputError);
  EXPECT_THROW(bridges(*axis, -1), InputError);
  EXPECT_THROW(bridges(*axis, NAN), InputError);
}

TEST(Medial, IsDeterministic) {
  const Shape s = bottle();
  const auto p = bridges(*medial_axis(s), 0.15), q = bridges(*medial_axis(s), 0.15);
  ASSERT_EQ(p.size(), q.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    EXPECT_EQ(p[i].center, q[i].center);
    EXPECT_EQ(p[i].pocket, q[i].pocket);
  }
}

// Both engines give the same bridges: count, pockets, sources, and points
// within 1e-6 D.
std::string same_bridges(const Shape& s, double alpha) {
  const auto m = bridges(s, alpha, Engine::Medial);
  const auto c = bridges(s, alpha, Engine::Convolution);
  std::ostringstream why;
  why << "alpha " << alpha << ": ";
  if (m.size() != c.size()) {
    why << m.size() << " medial vs " << c.size() << " convolution bridges";
    return why.str();
  }
  const double tol = 1e-6 * s.diameter;
  for (std::size_t i = 0; i < m.size(); ++i) {
    if (!(m[i].pocket == c[i].pocket) || !(m[i].source_a == c[i].source_a) || !(m[i].source_b == c[i].source_b) ||
        distance(m[i].center, c[i].center) > tol || distance(m[i].a, c[i].a) > tol || distance(m[i].b, c[i].b) > tol) {
      why << "bridge " << i << " differs";
      return why.str();
    }
  }
  return "";
}

TEST(Medial, MatchesConvolutionEngineOnHandMadeShapes) {
  const std::vector<Shape> shapes{elbow(), notched_square(20, 30), bottle(),
                                  shape_of(rect(0, 0, 100, 100), {rect(40, 40, 60, 60), rect(10, 10, 25, 18)})};
  for (const Shape& s : shapes)
    for (double a : default_alphas()) EXPECT_EQ(same_bridges(s, a), "");
}

// A shape on the grid as given (scale 1): the coordinates Boost sees are
// exactly these, moved by the frame.
Shape on_unit_grid(Ring outer) {
  Shape s;
  s.polygon.outer = std::move(outer);
  s.grid = Grid{0, 0, 1};
  s.diameter = 1;
  for (const Point& p : s.polygon.outer)
    for (const Point& q : s.polygon.outer) s.diameter = std::max(s.diameter, distance(p, q));
  return s;
}

// Five vertices of the 1,000,000-vertex random star (bench/scale_shapes.hpp),
// closed at its centre: near-vertical spikes at 2^28 in Boost's frame. A
// circle tangent to the edge before the reflex vertex (-13628, 52580362) has
// its rightmost point 2e-6 (33 ulps there) beyond that vertex, which lies
// inside it; taken before the vertex's site event, it made an exterior
// Voronoi vertex of the vertex's (interior) cell, and medial_axis() refused
// the polygon.
TEST(MedialCircleEvents, SiteJustInsideALaterCircleIsTakenFirst) {
  const Shape s = on_unit_grid({{-10820, 42812270},
                                {-14096, 56111558},
                                {-13628, 52580362},
                                {-13256, 49646794},
                                {-15700, 58338274},
                                {0, 0}});
  EXPECT_NO_THROW(medial_axis(s));
}

// Seeded skylines of thin near-vertical spikes, 300-500 units apart and tens
// of millions high, as the random star has at its top and bottom: every one
// was refused before site events were ordered exactly against circle events
// within Boost's 64-ulp window. Through normalize() (the grid scaled to 2^27)
// and on the unit grid; the two engines agree on the normalised ones.
Ring spike_skyline(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> step(300, 500), height(39000000, 65000000);
  std::vector<Point> top;
  double x = 0;
  for (int i = 0; i < n; ++i) {
    x += step(rng);
    top.push_back({x, static_cast<double>(height(rng))});
  }
  Ring r{{top.front().x, 0}, {top.back().x, 0}};
  r.insert(r.end(), top.rbegin(), top.rend());
  return r;
}

TEST(MedialCircleEvents, NearVerticalSpikesAtLargeCoordinates) {
  for (unsigned seed = 1; seed <= 20; ++seed) {
    const Ring r = spike_skyline(30 + static_cast<int>(seed) * 10, seed);
    EXPECT_NO_THROW(medial_axis(on_unit_grid(r))) << "seed " << seed;
    const Shape s = shape_of(r);
    EXPECT_NO_THROW(medial_axis(s)) << "seed " << seed;
    if (seed > 3) continue;
    for (double a : default_alphas()) EXPECT_EQ(same_bridges(s, a), "") << "seed " << seed;
  }
}

std::vector<std::filesystem::path> first_mpeg7(const std::filesystem::path& dir, std::size_t count) {
  auto files = testing::files_in(dir, ".gif");
  if (files.size() > count) files.resize(count);
  return files;
}

TEST(Medial, MatchesConvolutionEngineOnMpeg7) {
  ALPHADECOMP_REQUIRE_DATA("mpeg7");
  for (const auto& file : first_mpeg7(data_path_, 5)) {
    const Shape s = normalize(trace(read_image(file.string())));
    for (double a : default_alphas()) EXPECT_EQ(same_bridges(s, a), "") << file;
  }
}

// Lemma 4.8 on real silhouettes: at one alpha the pockets nest or are
// disjoint; going up in alpha, every pocket lies in the pockets of the bridges
// the axis names for it, and only a closed hole has none.
TEST(Medial, Mpeg7PocketsNestWithinAndAcrossAlpha) {
  ALPHADECOMP_REQUIRE_DATA("mpeg7");
  const auto alphas = default_alphas();
  int shapes = 0, checked = 0;
  for (const auto& file : first_mpeg7(data_path_, 200)) {
    const Shape s = normalize(trace(read_image(file.string())));
    const auto axis = medial_axis(s);
    std::vector<std::vector<AlphaBridge>> per_alpha;
    for (double a : alphas) {
      per_alpha.push_back(bridges(*axis, a));
      ASSERT_EQ(validate(s, a, per_alpha.back()), "") << file;
      ASSERT_EQ(nest_or_disjoint(s, per_alpha.back()), "") << file << " alpha " << a;
    }
    for (std::size_t i = 0; i + 1 < alphas.size(); ++i) {
      const auto up = enclosing_bridges(*axis, alphas[i], alphas[i + 1]);
      ASSERT_EQ(up.size(), per_alpha[i].size());
      for (std::size_t j = 0; j < up.size(); ++j) {
        const AlphaBridge& b = per_alpha[i][j];
        if (b.pocket.boundary == 0) {
          ASSERT_FALSE(up[j].empty()) << file << " alpha " << alphas[i] << " bridge " << j;
        }
        for (int k : up[j]) {
          ASSERT_TRUE(contains(pocket_arc(s.polygon, per_alpha[i + 1][k]), pocket_arc(s.polygon, b)))
              << file << " alpha " << alphas[i] << " bridge " << j;
          ++checked;
        }
      }
    }
    ++shapes;
  }
  EXPECT_EQ(shapes, 200);
  EXPECT_GT(checked, 1000);
}

// ------------------------------------------------------------ circle events
namespace bp = boost::polygon;
using Traits = bp::detail::voronoi_ctype_traits<int>;
using Segments = std::vector<std::array<int, 4>>;
using Stock = bp::detail::voronoi_predicates<Traits>;
using Local = medial::LocalFramePredicates<Traits>;

// The boundary on the grid, translated as build.cpp does: x - min_x + O,
// O a power of two >= 4 * extent.
Segments boost_segments(const Shape& s) {
  std::vector<std::array<IPoint, 2>> g;
  std::int64_t min_x = INT64_MAX, min_y = INT64_MAX, max_x = INT64_MIN, max_y = INT64_MIN;
  for (std::size_t k = 0; k < s.polygon.boundary_count(); ++k) {
    const Ring& r = s.polygon.boundary(k);
    for (std::size_t i = 0; i < r.size(); ++i) {
      const IPoint a = to_grid(s.grid, r[i]), b = to_grid(s.grid, r[(i + 1) % r.size()]);
      g.push_back({a, b});
      min_x = std::min({min_x, a.x, b.x});
      min_y = std::min({min_y, a.y, b.y});
      max_x = std::max({max_x, a.x, b.x});
      max_y = std::max({max_y, a.y, b.y});
    }
  }
  std::int64_t o = 1;
  while (o < 4 * std::max(max_x - min_x, max_y - min_y)) o *= 2;
  Segments out;
  for (const auto& [a, b] : g)
    out.push_back({static_cast<int>(a.x - min_x + o), static_cast<int>(a.y - min_y + o), static_cast<int>(b.x - min_x + o),
                   static_cast<int>(b.y - min_y + o)});
  return out;
}

template <typename Predicates>
void diagram(const Segments& segs, bp::voronoi_diagram<double>& vd) {
  bp::voronoi_builder<int, Traits, Predicates> builder;
  for (const auto& s : segs) builder.insert_segment(s[0], s[1], s[2], s[3]);
  builder.construct(&vd);
}

// "" when stock Boost and the local-frame predicates give the same diagram:
// the same edges (by the sites of their two cells) and vertices matched one
// to one within `tolerance`. Vertex order may differ: circle events with equal
// lower_x are processed in an order that depends on their rounding.
template <typename PredicatesA, typename PredicatesB>
std::string same_diagram(const Segments& segs, double tolerance) {
  bp::voronoi_diagram<double> a, b;
  diagram<PredicatesA>(segs, a);
  diagram<PredicatesB>(segs, b);
  if (a.num_vertices() != b.num_vertices() || a.num_edges() != b.num_edges() || a.num_cells() != b.num_cells())
    return "sizes differ";
  auto edges = [](const bp::voronoi_diagram<double>& vd) {
    std::vector<std::array<std::size_t, 5>> r;
    for (const auto& e : vd.edges())
      r.push_back({e.cell()->source_index(), static_cast<std::size_t>(e.cell()->source_category()),
                   e.twin()->cell()->source_index(), static_cast<std::size_t>(e.twin()->cell()->source_category()),
                   static_cast<std::size_t>(e.is_finite())});
    std::sort(r.begin(), r.end());
    return r;
  };
  if (edges(a) != edges(b)) return "edges differ";
  auto points = [](const bp::voronoi_diagram<double>& vd) {
    std::vector<std::pair<double, double>> p;
    for (const auto& v : vd.vertices()) p.emplace_back(v.x(), v.y());
    std::sort(p.begin(), p.end());
    return p;
  };
  const auto pa = points(a), pb = points(b);
  std::vector<bool> used(pa.size(), false);
  for (const auto& q : pb) {
    auto it = std::lower_bound(pa.begin(), pa.end(), std::make_pair(q.first - tolerance, -HUGE_VAL));
    std::size_t best = pa.size();
    for (; it != pa.end() && it->first <= q.first + tolerance; ++it) {
      const auto k = static_cast<std::size_t>(it - pa.begin());
      if (!used[k] && std::abs(it->second - q.second) <= tolerance) {
        best = k;
        break;
      }
    }
    if (best == pa.size()) {
      std::ostringstream why;
      why.precision(17);
      why << "vertex (" << q.first << ", " << q.second << ") has no match";
      return why.str();
    }
    used[best] = true;
  }
  return "";
}

// Every circle event the local frame accepts, against Boost's exact functor
// on the same sites; the rest go to Boost's lazy functor and are not ours.
struct EventTally {
  long local = 0;
  long delegated = 0;
  long off = 0;
};
EventTally tally_;

template <typename Site, typename Circle>
class CheckingFunctor {
 public:
  void ppp(const Site& a, const Site& b, const Site& c, Circle& out) {
    Circle exact;
    exact_.ppp(a, b, c, exact);
    count(local_.local_ppp(a, b, c, out), out, exact);
  }
  void pps(const Site& a, const Site& b, const Site& c, int i, Circle& out) {
    Circle exact;
    exact_.pps(a, b, c, i, exact);
    count(local_.local_pps(a, b, c, i, out), out, exact);
  }
  void pss(const Site& a, const Site& b, const Site& c, int i, Circle& out) {
    Circle exact;
    exact_.pss(a, b, c, i, exact);
    count(local_.local_pss(a, b, c, i, out), out, exact);
  }
  void sss(const Site& a, const Site& b, const Site& c, Circle& out) {
    exact_.sss(a, b, c, out);
    ++tally_.delegated;
  }

 private:
  // 64 ulps from the multi-precision value, Boost's own tolerance for lazy values.
  static bool near(double x, double exact) { return std::abs(x - exact) <= 64 * 0x1p-52 * std::abs(exact); }
  void count(bool accepted, Circle& out, const Circle& exact) {
    if (!accepted) {
      ++tally_.delegated;
    } else {
      ++tally_.local;
      if (!near(out.x(), exact.x()) || !near(out.y(), exact.y()) || !near(out.lower_x(), exact.lower_x())) ++tally_.off;
    }
    out = exact;
  }
  typename medial::LocalFramePredicates<Traits>::template circle_formation_functor<Site, Circle> local_;
  typename bp::detail::voronoi_predicates<Traits>::template mp_circle_formation_functor<Site, Circle> exact_;
};

struct CheckingPredicates : bp::detail::voronoi_predicates<Traits> {
  using base = bp::detail::voronoi_predicates<Traits>;
  template <typename Site, typename Circle>
  using circle_formation_predicate =
      typename base::template circle_formation_predicate<Site, Circle, typename base::template circle_existence_predicate<Site>,
                                                         CheckingFunctor<Site, Circle>>;
};

// Random polygons: star-shaped ones (any slopes) and rectilinear skylines
// scaled like normalize() output (pixel staircases: parallel segments).
std::vector<Shape> random_shapes(unsigned seed, int count) {
  std::mt19937 rng(seed);
  std::vector<Shape> out;
  for (int k = 0; k < count; ++k) {
    Ring r;
    if (k % 2 == 0) {
      const int n = 5 + static_cast<int>(rng() % 200);
      std::uniform_real_distribution<double> radius(20, 100);
      for (int i = 0; i < n; ++i) {
        const double t = 2 * M_PI * i / n;
        const double q = radius(rng);
        r.push_back({std::round(q * std::cos(t) * 1000) / 1000, std::round(q * std::sin(t) * 1000) / 1000});
      }
    } else {
      const int n = 3 + static_cast<int>(rng() % 60);
      r.push_back({0, 0});
      r.push_back({static_cast<double>(n), 0});
      int last = -1;
      for (int x = n; x > 0; --x) {
        int h = 1 + static_cast<int>(rng() % 12);
        if (h == last) ++h;
        r.push_back({static_cast<double>(x), static_cast<double>(h)});
        r.push_back({static_cast<double>(x - 1), static_cast<double>(h)});
        last = h;
      }
    }
    out.push_back(shape_of(std::move(r)));
  }
  return out;
}

TEST(MedialCircleEvents, LocalFrameEventsWithinToleranceOfExact) {
  tally_ = {};
  for (const Shape& s : random_shapes(7, 60)) {
    bp::voronoi_diagram<double> vd;
    diagram<CheckingPredicates>(boost_segments(s), vd);
  }
  EXPECT_EQ(tally_.off, 0);
  EXPECT_GT(tally_.local, 10 * tally_.delegated);
}

// Boost's lazy values are only within 64 ulps of exact, 7.6e-6 grid units
// at coordinates near 2^30, and ours within 32: on random polygons stock and
// local vertices can differ by more than 1e-6 (on a few, the local ones are
// the nearer to exact), so this compares within the sum of the two bounds.
TEST(MedialCircleEvents, SameDiagramAsStockBoostOnRandomPolygons) {
  const double tolerance = 96 * 0x1p-52 * 0x1p31;
  for (const Shape& s : random_shapes(11, 60)) EXPECT_EQ((same_diagram<Stock, Local>)(boost_segments(s), tolerance), "");
}

TEST(MedialCircleEvents, SameDiagramAsStockBoostOnMpeg7) {
  ALPHADECOMP_REQUIRE_DATA("mpeg7");
  tally_ = {};
  for (const auto& file : first_mpeg7(data_path_, 50)) {
    const Shape s = normalize(trace(read_image(file.string())));
    const Segments segs = boost_segments(s);
    EXPECT_EQ((same_diagram<Stock, Local>)(segs, 1e-6), "") << file;
    bp::voronoi_diagram<double> vd;
    diagram<CheckingPredicates>(segs, vd);
  }
  EXPECT_EQ(tally_.off, 0);
  EXPECT_GT(tally_.local, 10 * tally_.delegated);
}

}  // namespace
}  // namespace alphadecomp
