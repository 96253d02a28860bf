// The two bridge engines must agree. The medial-axis engine (Boost
// Voronoi) and the convolution engine (the paper's route) share no code
// beyond normalize(), so agreement on real silhouettes and on random polygons
// is strong evidence that both are right.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <random>
#include <sstream>

#include "alphadecomp/alphadecomp.hpp"
#include "alphadecomp/bridges.hpp"
#include "alphadecomp/geometry.hpp"
#include "alphadecomp/trace.hpp"
#include "test_util.hpp"

using namespace alphadecomp;

namespace {

const double kAlphas[] = {0.05, 0.1, 0.2, 0.5, 1.0};

std::string describe(const AlphaBridge& b) {
  std::ostringstream s;
  s.precision(12);
  s << "centre (" << b.center.x << ", " << b.center.y << ") a (" << b.a.x << ", " << b.a.y << ") b (" << b.b.x
    << ", " << b.b.y << ") pocket " << b.pocket.boundary << ":" << b.pocket.first << "-" << b.pocket.last;
  return s.str();
}

bool same_endpoints(const AlphaBridge& x, const AlphaBridge& y, double tol) {
  return distance(x.a, y.a) <= tol && distance(x.b, y.b) <= tol && x.pocket.boundary == y.pocket.boundary;
}

// Compares the two engines at one alpha; returns "" or what differs. Each
// medial bridge must pair with a distinct convolution bridge whose tangent
// points agree within 1e-6 D.
std::string compare(const Shape& s, double alpha, const std::vector<AlphaBridge>& medial,
                    const std::vector<AlphaBridge>& conv) {
  const double tol = 1e-6 * s.diameter;
  std::ostringstream out;
  std::vector<char> used(conv.size(), 0);
  std::vector<const AlphaBridge*> unmatched;
  for (const AlphaBridge& m : medial) {
    std::size_t hit = conv.size();
    for (std::size_t j = 0; j < conv.size() && hit == conv.size(); ++j) {
      if (!used[j] && same_endpoints(m, conv[j], tol)) hit = j;
    }
    if (hit == conv.size()) {
      unmatched.push_back(&m);
    } else {
      used[hit] = 1;
    }
  }
  if (unmatched.empty() && medial.size() == conv.size()) return {};
  out << "alpha " << alpha << ": medial " << medial.size() << " bridges, convolution " << conv.size() << "\n";
  for (const AlphaBridge* m : unmatched) out << "  only medial: " << describe(*m) << "\n";
  for (std::size_t j = 0; j < conv.size(); ++j) {
    if (!used[j]) out << "  only convolution: " << describe(conv[j]) << "\n";
  }
  return out.str();
}

// Runs both engines and the checker at every alpha; returns "" or the problems.
std::string cross_check(const Shape& s) {
  const MedialAxisPtr axis = medial_axis(s);
  std::string problems;
  for (const double alpha : kAlphas) {
    const auto medial = bridges(*axis, alpha);
    const auto conv = convolution_bridges(s, alpha);
    problems += compare(s, alpha, medial, conv);
    for (const auto& [name, list] : {std::pair{"medial", &medial}, std::pair{"convolution", &conv}}) {
      const std::string bad = check_bridges(s, alpha, *list);
      if (!bad.empty()) problems += std::string(name) + " alpha " + std::to_string(alpha) + ": " + bad + "\n";
    }
  }
  return problems;
}

Ring star(std::mt19937& rng, int n, double r0, double r1) {
  std::uniform_real_distribution<double> radius(r0, r1);
  std::uniform_real_distribution<double> jitter(-0.4, 0.4);
  Ring ring;
  for (int i = 0; i < n; ++i) {
    const double phi = (i + jitter(rng)) * 2 * std::numbers::pi / n;
    const double rho = radius(rng);
    ring.push_back({std::round(rho * std::cos(phi)), std::round(rho * std::sin(phi))});
  }
  return ring;
}

}  // namespace

TEST(BridgesCrossCheck, First200Mpeg7Silhouettes) {
  ALPHADECOMP_REQUIRE_DATA("mpeg7");
  auto files = ::alphadecomp::testing::files_in(data_path_, ".gif");
  ASSERT_GE(files.size(), 200u);
  files.resize(200);
  int failures = 0;
  for (const auto& file : files) {
    const Shape s = normalize(trace(read_image(file.string())));
    const std::string problems = cross_check(s);
    if (!problems.empty()) {
      ++failures;
      ADD_FAILURE() << file.filename().string() << " (" << s.polygon.vertex_count() << " vertices)\n" << problems;
    }
    if (failures >= 5) break;  // enough to diagnose; the rest would repeat it
  }
  EXPECT_EQ(failures, 0);
}

TEST(BridgesCrossCheck, SeededRandomStarPolygons) {
  std::mt19937 rng(4242);
  for (int t = 0; t < 150; ++t) {
    Polygon p;
    p.outer = star(rng, 5 + t % 40, 300, 1000);
    const Shape s = normalize(p);
    const std::string problems = cross_check(s);
    EXPECT_EQ(problems, "") << "star " << t << " with " << s.polygon.vertex_count() << " vertices";
  }
}

TEST(BridgesCrossCheck, SeededRandomStarsWithStarHoles) {
  std::mt19937 rng(777);
  for (int t = 0; t < 80; ++t) {
    Polygon p;
    p.outer = star(rng, 12 + t % 20, 800, 1000);
    Ring hole = star(rng, 5 + t % 25, 150, 450);
    std::reverse(hole.begin(), hole.end());
    p.holes.push_back(hole);
    const Shape s = normalize(p);
    ASSERT_EQ(s.polygon.holes.size(), 1u);
    const std::string problems = cross_check(s);
    EXPECT_EQ(problems, "") << "star " << t << " with a hole, " << s.polygon.vertex_count() << " vertices";
  }
}

// Random rings of 15 vertices on a 21 x 21 lattice cross and touch themselves
// everywhere, and leave vertices a fraction of a grid step from edges (two
// such rings once failed the medial engine: "Voronoi edges on both sides of P
// meet"). Whatever normalize_all() hands on must be valid for both engines:
// both succeed, pass the checker and give as many components. (Where a nudge
// leaves a wedge one grid step wide and 10^7 steps long, the engines' bridges
// at alpha <= 0.1 can differ inside it, so bridges are not compared here.)
TEST(BridgesCrossCheck, SeededRandomSelfCrossingRings) {
  std::mt19937 rng(2012);
  std::uniform_int_distribution<int> coordinate(0, 20);
  int pieces = 0;
  for (int t = 0; t < 300; ++t) {
    Polygon p;
    for (int i = 0; i < 15; ++i) p.outer.push_back({double(coordinate(rng)), double(coordinate(rng))});
    std::vector<Shape> shapes;
    try {
      shapes = normalize_all(p);
    } catch (const InputError&) {
      continue;  // zero area, or contacts finer than the grid: refused with their place
    }
    std::ostringstream wkt;
    wkt << "POLYGON ((";
    for (const Point& q : p.outer) wkt << q.x << " " << q.y << ", ";
    wkt << p.outer.front().x << " " << p.outer.front().y << "))";
    SCOPED_TRACE("ring " + std::to_string(t) + ": " + wkt.str());
    for (const Shape& s : shapes) {
      ++pieces;
      try {
        std::vector<Polygon> components[2];
        for (const Engine e : {Engine::Medial, Engine::Convolution}) {
          Options options;
          options.features.engine = e;
          const Result r = decompose(s, options);
          EXPECT_EQ(check(s, r.features, r.decomposition, options.decompose), "");
          components[e == Engine::Medial ? 0 : 1] = r.decomposition.components;
        }
        EXPECT_EQ(components[0].size(), components[1].size());
      } catch (const std::exception& e) {
        ADD_FAILURE() << e.what();
      }
    }
  }
  EXPECT_GE(pieces, 250);
}
