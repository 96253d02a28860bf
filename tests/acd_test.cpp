#include <algorithm>
// ACD, the paper's baseline: every result tiles P (check()) and leaves every
// component within tau, on small shapes with known answers and on the real data.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>

#include "acd/internal.hpp"
#include "alphadecomp/acd.hpp"
#include "alphadecomp/alphadecomp.hpp"
#include "alphadecomp/io.hpp"
#include "split_helpers.hpp"
#include "test_util.hpp"

using namespace alphadecomp;
using namespace alphadecomp::testing;

namespace {

Shape ell() { return shape_of({{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}}); }

// A block with a V notch in the bottom (tip (5, 2)) and one in the top (tip (5, 4)).
Shape two_notches() {
  return shape_of({{0, 0}, {4, 0}, {5, 2}, {6, 0}, {10, 0}, {10, 6}, {6, 6}, {5, 4}, {4, 6}, {0, 6}});
}

AcdOptions with_tau(double tau) {
  AcdOptions o;
  o.tau = tau;
  return o;
}

// The largest polygon of a file, normalised, as the CLI and batch take it.
std::optional<Shape> largest_shape(const std::filesystem::path& path) {
  std::optional<Shape> best;
  for (const Polygon& p : load(path.string())) {
    for (Shape& s : normalize_all(p)) {
      if (!best || area(s.polygon) > area(best->polygon)) best = std::move(s);
    }
  }
  return best;
}

void expect_valid_acd(const std::filesystem::path& path, const AcdOptions& options) {
  SCOPED_TRACE(to_string(options.measure));
  SCOPED_TRACE(path.string());
  const std::optional<Shape> s = largest_shape(path);
  ASSERT_TRUE(s.has_value());
  const Decomposition d = acd_decompose(*s, options);
  EXPECT_EQ(check_acd(*s, d, options), "");
  EXPECT_EQ(d.stats.unresolved, 0);
  EXPECT_EQ(d.components.size(), d.cuts.size() + 1 - s->polygon.holes.size());
  for (const Polygon& c : d.components) {
    EXPECT_LE(max_component_concavity(c, options.measure), options.tau * s->diameter * (1 + 1e-9));
  }
}

}  // namespace

TEST(AcdConcavity, MeasuresTheDistanceToTheBridge) {
  Polygon square;
  square.outer = box(0, 0, 4, 4);
  EXPECT_EQ(max_component_concavity(square), 0.0);
  // The L's notch (1, 1) lies sqrt(2)/2 from its bridge (2, 1)-(1, 2).
  EXPECT_NEAR(max_component_concavity(ell().polygon), std::sqrt(0.5), 1e-12);
  EXPECT_DOUBLE_EQ(max_component_concavity(two_notches().polygon), 2.0);
  Polygon holed = square;
  holed.holes.push_back({{1, 1}, {1, 2}, {2, 2}, {2, 1}});
  EXPECT_EQ(max_component_concavity(holed), std::numeric_limits<double>::infinity());
}

TEST(AcdConcavity, PocketWithDeeperVertexAwayFromTheBridgeMidpoint) {
  // A U: the pocket between (1, 3) and (2, 3) reaches down to y = 1; its
  // deepest vertices lie 2 below the bridge.
  const Shape u = shape_of({{0, 0}, {3, 0}, {3, 3}, {2, 3}, {2, 1}, {1, 1}, {1, 3}, {0, 3}});
  EXPECT_DOUBLE_EQ(max_component_concavity(u.polygon), 2.0);
}

namespace {

// A square with a hooked notch: a slot down from the top (x 2..4) that turns
// right under an overhang (y 2..4, x up to 8). Straight lines from the hook's
// far end to the bridge cross the overhang; the shortest path goes round (4, 4).
Shape hook() {
  return shape_of({{0, 0}, {10, 0}, {10, 10}, {4, 10}, {4, 4}, {8, 4}, {8, 2}, {2, 2}, {2, 10}, {0, 10}});
}

}  // namespace

TEST(AcdConcavity, ShortestPathGoesRoundTheOverhang) {
  const Polygon p = hook().polygon;
  // The bridge is the top edge: (8, 2) is 8 below it in a straight line, but
  // 6 + sqrt(20) from it inside the pocket, which meets the top only between
  // x = 2 and 4, by way of (4, 4).
  EXPECT_NEAR(max_component_concavity(p, AcdMeasure::StraightLine), 8.0, 1e-12);
  EXPECT_NEAR(max_component_concavity(p, AcdMeasure::ShortestPath), 6 + std::sqrt(20.0), 1e-9);
  // Not monotone along its bridge, so hybrid measures it by SP too.
  EXPECT_NEAR(max_component_concavity(p, AcdMeasure::Hybrid), 6 + std::sqrt(20.0), 1e-9);
}

TEST(AcdConcavity, ShortestPathEqualsStraightLineWhereTheBridgeIsInSight) {
  const Shape u = shape_of({{0, 0}, {3, 0}, {3, 3}, {2, 3}, {2, 1}, {1, 1}, {1, 3}, {0, 3}});
  for (const AcdMeasure m : {AcdMeasure::ShortestPath, AcdMeasure::Hybrid}) {
    EXPECT_NEAR(max_component_concavity(u.polygon, m), 2.0, 1e-12);
    EXPECT_NEAR(max_component_concavity(two_notches().polygon, m), 2.0, 1e-12);
    EXPECT_NEAR(max_component_concavity(ell().polygon, m), std::sqrt(0.5), 1e-12);
  }
}

TEST(AcdConcavity, ShortestPathIsNeverBelowStraightLineOnRealShapes) {
  ALPHADECOMP_REQUIRE_DATA("mpeg7");
  for (const char* name : {"octopus-1.gif", "dog-1.gif", "spring-1.gif", "device9-1.gif", "beetle-3.gif"}) {
    SCOPED_TRACE(name);
    const std::optional<Shape> s = largest_shape(data_path_ / name);
    ASSERT_TRUE(s.has_value());
    const double sl = max_component_concavity(s->polygon, AcdMeasure::StraightLine);
    const double sp = max_component_concavity(s->polygon, AcdMeasure::ShortestPath);
    EXPECT_GE(sp, sl * (1 - 1e-12));
    // Vertex by vertex, on the grid the algorithm works on: a path inside the
    // pocket is never shorter than the straight line, and never longer than
    // the way along the boundary, which is at most the ring's length.
    std::vector<Point> ring;
    for (const Point& p : s->polygon.outer) {
      const IPoint g = to_grid(s->grid, p);
      ring.push_back({static_cast<double>(g.x), static_cast<double>(g.y)});
    }
    double perimeter = 0;
    for (std::size_t i = 0; i < ring.size(); ++i) perimeter += distance(ring[i], ring[(i + 1) % ring.size()]);
    const std::vector<double> a = acd_detail::ring_concavity(ring, AcdMeasure::StraightLine);
    const std::vector<double> b = acd_detail::ring_concavity(ring, AcdMeasure::ShortestPath);
    ASSERT_EQ(a.size(), b.size());
    std::size_t longer = 0;
    for (std::size_t i = 0; i < a.size(); ++i) {
      EXPECT_GE(b[i], a[i] * (1 - 1e-12) - 1e-9) << i;
      EXPECT_LE(b[i], perimeter / 2) << i;
      longer += b[i] > a[i] * (1 + 1e-9) ? 1 : 0;
    }
    EXPECT_GT(longer, 0u) << "no pocket where the bridge is out of sight";
    EXPECT_NEAR(max_component_concavity(s->polygon, AcdMeasure::Hybrid), sp, 1e-9 * sp);
  }
}

namespace {

// Brute force for the SP-concavity of a pocket: Dijkstra over the
// visibility graph of the pocket polygon (chain + bridge), from the bridge.
// O(m^3), exact on grid integers.
long double grid_orient(Point a, Point b, Point c) {
  return (static_cast<long double>(b.x) - a.x) * (static_cast<long double>(c.y) - a.y) -
         (static_cast<long double>(b.y) - a.y) * (static_cast<long double>(c.x) - a.x);
}
bool on_segment(Point a, Point b, Point q) {
  return grid_orient(a, b, q) == 0 && std::min(a.x, b.x) <= q.x && q.x <= std::max(a.x, b.x) &&
         std::min(a.y, b.y) <= q.y && q.y <= std::max(a.y, b.y);
}
// Inside or on the boundary of the closed polygon.
bool in_closed(const std::vector<Point>& poly, Point q) {
  bool in = false;
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    if (on_segment(poly[i], poly[j], q)) return true;
    if ((poly[i].y > q.y) != (poly[j].y > q.y)) {
      const long double o = grid_orient(poly[j], poly[i], q);
      if ((o > 0) == (poly[i].y > poly[j].y)) in = !in;
    }
  }
  return in;
}
bool sees(const std::vector<Point>& poly, Point u, Point w) {
  std::vector<double> cuts{0.0, 1.0};
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const Point a = poly[j], b = poly[i];
    const long double o1 = grid_orient(u, w, a), o2 = grid_orient(u, w, b), o3 = grid_orient(a, b, u), o4 = grid_orient(a, b, w);
    if (((o1 > 0 && o2 < 0) || (o1 < 0 && o2 > 0)) && ((o3 > 0 && o4 < 0) || (o3 < 0 && o4 > 0))) return false;
    if (on_segment(u, w, b)) {
      const double len = distance(u, w);
      if (len > 0) cuts.push_back(distance(u, b) / len);
    }
  }
  std::sort(cuts.begin(), cuts.end());
  for (std::size_t k = 1; k < cuts.size(); ++k) {
    const double t = (cuts[k - 1] + cuts[k]) / 2;
    if (!in_closed(poly, {u.x + t * (w.x - u.x), u.y + t * (w.y - u.y)})) return false;
  }
  return true;
}
std::vector<double> brute_sp(const std::vector<Point>& chain) {
  const std::size_t n = chain.size();
  const Point p = chain.front(), q = chain.back();
  std::vector<double> d(n, std::numeric_limits<double>::infinity());
  d.front() = d.back() = 0;
  for (std::size_t i = 1; i + 1 < n; ++i) {
    // The foot on the bridge, when the straight way down stays inside.
    const double ex = q.x - p.x, ey = q.y - p.y;
    const double t = ((chain[i].x - p.x) * ex + (chain[i].y - p.y) * ey) / (ex * ex + ey * ey);
    if (t >= 0 && t <= 1) {
      const Point foot{p.x + t * ex, p.y + t * ey};
      const double h = distance(chain[i], foot);
      // Rounding puts the foot a hair off the bridge: test a point just inside.
      const Point inner{chain[i].x + (foot.x - chain[i].x) * (1 - 1e-9), chain[i].y + (foot.y - chain[i].y) * (1 - 1e-9)};
      if (h > 0 && sees(chain, chain[i], inner)) d[i] = h;
    }
  }
  std::vector<bool> done(n, false);
  for (;;) {
    std::size_t u = n;
    for (std::size_t i = 0; i < n; ++i)
      if (!done[i] && std::isfinite(d[i]) && (u == n || d[i] < d[u])) u = i;
    if (u == n) break;
    done[u] = true;
    for (std::size_t w = 0; w < n; ++w) {
      if (done[w] || chain[w] == chain[u]) continue;
      const double via = d[u] + distance(chain[u], chain[w]);
      if (via < d[w] && sees(chain, chain[u], chain[w])) d[w] = via;
    }
  }
  return d;
}

}  // namespace

TEST(AcdConcavity, ShortestPathMatchesBruteForceOnRealPockets) {
  ALPHADECOMP_REQUIRE_DATA("mpeg7");
  std::size_t pockets = 0, hidden = 0;
  for (const char* name : {"octopus-1.gif", "spring-1.gif", "device9-1.gif", "beetle-3.gif", "lizzard-1.gif"}) {
    SCOPED_TRACE(name);
    const std::optional<Shape> s = largest_shape(data_path_ / name);
    ASSERT_TRUE(s.has_value());
    std::vector<Point> ring;
    for (const Point& p : s->polygon.outer) {
      const IPoint g = to_grid(s->grid, p);
      ring.push_back({static_cast<double>(g.x), static_cast<double>(g.y)});
    }
    const std::size_t n = ring.size();
    const std::vector<double> sl = acd_detail::ring_concavity(ring, AcdMeasure::StraightLine);
    // Pockets: runs of positions off the hull, between two on it.
    std::size_t first = 0;
    while (first < n && sl[first] > 0) ++first;
    std::size_t start = first;
    for (std::size_t k = 1; k <= n; ++k) {
      const std::size_t i = (first + k) % n;
      if (sl[i] > 0) continue;
      std::vector<Point> chain;
      for (std::size_t j = start;; j = (j + 1) % n) {
        chain.push_back(ring[j]);
        if (j == i) break;
      }
      // A run between two points on the hull is a pocket: it lies inside,
      // left of the segment joining them.
      for (std::size_t j = 1; j + 1 < chain.size(); ++j) ASSERT_GT(grid_orient(chain.front(), chain.back(), chain[j]), 0);
      if (chain.size() >= 3 && chain.size() <= 200) {
        ++pockets;
        std::vector<double> fast;
        acd_detail::pocket_geodesic(chain, fast);
        const std::vector<double> slow = brute_sp(chain);
        for (std::size_t j = 1; j + 1 < chain.size(); ++j) {
          EXPECT_NEAR(fast[j], slow[j], 1e-7 * std::max(1.0, slow[j])) << "pocket of " << chain.size() << ", vertex " << j;
          hidden += fast[j] > distance_to_segment(chain[j], chain.front(), chain.back()) * (1 + 1e-9) ? 1 : 0;
        }
      }
      start = i;
    }
  }
  EXPECT_GE(pockets, 20u);
  EXPECT_GT(hidden, 0u);
  std::printf("compared %zu pockets, %zu vertices with the bridge out of sight\n", pockets, hidden);
}

TEST(Acd, ShortestPathMeasureLeavesEveryComponentWithinTau) {
  const Shape s = hook();
  AcdOptions o = with_tau(0.05);
  o.measure = AcdMeasure::ShortestPath;
  const Decomposition d = acd_decompose(s, o);
  EXPECT_EQ(check_acd(s, d, o), "");
  EXPECT_GE(d.components.size(), 2u);
  for (const Polygon& c : d.components) {
    EXPECT_LE(max_component_concavity(c, AcdMeasure::ShortestPath), 0.05 * s.diameter * (1 + 1e-9));
  }
  // Between the two: the hook's SP-concavity is above tau while its SL one is not.
  const double sl = 8.0 / s.diameter, sp = (6 + std::sqrt(20.0)) / s.diameter;
  AcdOptions between = with_tau((sl + sp) / 2);
  EXPECT_EQ(acd_decompose(s, between).components.size(), 1u);
  between.measure = AcdMeasure::ShortestPath;
  const Decomposition cut = acd_decompose(s, between);
  EXPECT_GE(cut.components.size(), 2u);
  EXPECT_EQ(check_acd(s, cut, between), "");
}

TEST(Acd, ConvexShapeIsOneComponent) {
  const Shape s = shape_of(box(0, 0, 4, 4));
  const Decomposition d = acd_decompose(s, with_tau(0));
  EXPECT_TRUE(d.cuts.empty());
  ASSERT_EQ(d.components.size(), 1u);
  EXPECT_EQ(check_acd(s, d, with_tau(0)), "");
}

TEST(Acd, CutsTheNotchOnlyAboveTau) {
  const Shape s = ell();
  const double notch = std::sqrt(0.5) / s.diameter;  // 0.25 of D
  const Decomposition loose = acd_decompose(s, with_tau(notch * 1.01));
  EXPECT_TRUE(loose.cuts.empty());
  EXPECT_EQ(loose.components.size(), 1u);
  const Decomposition tight = acd_decompose(s, with_tau(notch * 0.99));
  ASSERT_EQ(tight.cuts.size(), 1u);
  EXPECT_EQ(tight.components.size(), 2u);
  EXPECT_TRUE((tight.cuts[0].a == Point{1, 1}) || (tight.cuts[0].b == Point{1, 1}));
  EXPECT_EQ(check_acd(s, tight, with_tau(notch * 0.99)), "");
  for (const Polygon& c : tight.components) EXPECT_EQ(max_component_concavity(c), 0.0);
}

TEST(Acd, JoinsFacingNotches) {
  // Both weights prefer the short cut between the two tips: it reaches the
  // other notch and is the shortest cut in the notch's cone.
  const Shape s = two_notches();
  for (const AcdWeights w : {AcdWeights{0.5, 0.5}, AcdWeights{1, 0}, AcdWeights{0, 1}}) {
    AcdOptions o = with_tau(0.01);
    o.weights = w;
    const Decomposition d = acd_decompose(s, o);
    ASSERT_EQ(d.cuts.size(), 1u);
    const Cut& c = d.cuts[0];
    EXPECT_TRUE((c.a == Point{5, 2} && c.b == Point{5, 4}) || (c.a == Point{5, 4} && c.b == Point{5, 2}));
    EXPECT_EQ(d.components.size(), 2u);
    EXPECT_EQ(check_acd(s, d, o), "");
  }
}

TEST(Acd, JoinsHolesToTheBoundaryFirst) {
  // Even with a tau that tolerates everything, a hole is always cut open.
  const Shape s = shape_of(box(0, 0, 6, 6), {box(2, 2, 4, 4)});
  const Decomposition d = acd_decompose(s, with_tau(10));
  ASSERT_EQ(d.cuts.size(), 1u);
  ASSERT_EQ(d.components.size(), 1u);
  EXPECT_TRUE(d.components[0].holes.empty());
  EXPECT_EQ(check_acd(s, d, with_tau(10)), "");
  // With tau = 0 every component ends convex.
  const Decomposition fine = acd_decompose(s, with_tau(0));
  EXPECT_EQ(check_acd(s, fine, with_tau(0)), "");
  for (const Polygon& c : fine.components) {
    EXPECT_TRUE(c.holes.empty());
    EXPECT_EQ(max_component_concavity(c), 0.0);
  }
}

TEST(Acd, TwoHolesBothJoined) {
  const Shape s = shape_of(box(0, 0, 12, 6), {box(2, 2, 4, 4), box(7, 1, 10, 5)});
  const AcdOptions o = with_tau(0.05);
  const Decomposition d = acd_decompose(s, o);
  EXPECT_EQ(check_acd(s, d, o), "");
  for (const Polygon& c : d.components) EXPECT_TRUE(c.holes.empty());
}

TEST(Acd, IsDeterministic) {
  const Shape s = shape_of(box(0, 0, 12, 6), {box(2, 2, 4, 4), box(7, 1, 10, 5)});
  const Decomposition a = acd_decompose(s, with_tau(0.01));
  const Decomposition b = acd_decompose(s, with_tau(0.01));
  ASSERT_EQ(a.cuts.size(), b.cuts.size());
  for (std::size_t i = 0; i < a.cuts.size(); ++i) {
    EXPECT_EQ(a.cuts[i].from, b.cuts[i].from);
    EXPECT_EQ(a.cuts[i].to, b.cuts[i].to);
  }
  EXPECT_EQ(a.components.size(), b.components.size());
}

TEST(Acd, RejectsBadOptions) {
  const Shape s = ell();
  EXPECT_THROW(acd_decompose(s, with_tau(-1)), InputError);
  EXPECT_THROW(acd_decompose(s, with_tau(std::nan(""))), InputError);
  AcdOptions o;
  o.weights.distance = -0.5;
  EXPECT_THROW(acd_decompose(s, o), InputError);
  for (const AcdMeasure m : {AcdMeasure::StraightLine, AcdMeasure::ShortestPath, AcdMeasure::Hybrid})
    EXPECT_EQ(parse_acd_measure(to_string(m)), m);
  EXPECT_STREQ(to_string(AcdMeasure::ShortestPath), "sp");
  EXPECT_STREQ(to_string(AcdMeasure::Hybrid), "hybrid");
  EXPECT_THROW(parse_acd_measure("geodesic"), InputError);
}

TEST(Acd, CheckerRejectsAComponentAboveTau) {
  const Shape s = ell();
  const Decomposition whole = acd_decompose(s, with_tau(1));
  const std::string e = check_acd(s, whole, with_tau(0.1));
  EXPECT_NE(e.find("concavity"), std::string::npos) << e;
}

TEST(Acd, PipelineDispatchesOnTheMethod) {
  const Shape s = ell();
  Options o;
  o.method = Method::Acd;
  o.acd.tau = 0.01;
  const Result r = decompose(s, o);
  EXPECT_TRUE(r.features.minima.empty());
  EXPECT_EQ(r.decomposition.components.size(), 2u);
  const auto j = nlohmann::json::parse(decomposition_json("ell", s, r.features, o, r.decomposition, r.timing));
  EXPECT_EQ(j["params"]["method"], "acd");
  EXPECT_EQ(j["params"]["acd_measure"], "sl");
  EXPECT_EQ(j["params"]["acd_weights"], nlohmann::json::array({0.5, 0.5}));
  EXPECT_EQ(j["components"].size(), 2u);
  o.method = Method::Alpha;
  const auto ja = nlohmann::json::parse(decomposition_json("ell", s, r.features, o, r.decomposition, r.timing));
  EXPECT_EQ(ja["params"]["method"], "alpha");
}

TEST(AcdCli, DecomposeWithMethodAcd) {
  const std::filesystem::path cli = ALPHADECOMP_CLI;
  if (!std::filesystem::exists(cli)) GTEST_SKIP() << "CLI not built: " << cli;
  const std::string cmd = cli.string() + " decompose " + (test_data() / "square_hole.geojson").string() +
                          " --method acd --acd-weights 0.7,0.3 --tau 0.02 --check --no-timing";
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(cmd.c_str(), "r"), pclose);
  ASSERT_TRUE(pipe);
  std::string out;
  char buf[4096];
  while (std::size_t n = fread(buf, 1, sizeof buf, pipe.get())) out.append(buf, n);
  const int status = pclose(pipe.release());
  ASSERT_EQ(status, 0) << out;
  const auto j = nlohmann::json::parse(out);
  EXPECT_EQ(j["params"]["method"], "acd");
  EXPECT_EQ(j["params"]["acd_weights"], nlohmann::json::array({0.7, 0.3}));
  EXPECT_DOUBLE_EQ(j["params"]["tau"].get<double>(), 0.02);
  for (const auto& c : j["components"]) EXPECT_TRUE(c["holes"].empty());
}

TEST(AcdData, EveryMpeg7ShapeWithinTau) {
  ALPHADECOMP_REQUIRE_DATA("mpeg7");
  const auto files = files_in(data_path_, ".gif");
  ASSERT_GE(files.size(), 1400u);
  for (const auto& f : files) expect_valid_acd(f, with_tau(0.05));
}

TEST(AcdData, EveryAcd2dPolygonWithinTau) {
  ALPHADECOMP_REQUIRE_DATA("acd2d");
  const std::vector<std::filesystem::path> files = files_under(data_path_, ".poly");
  int holes = 0, neurons = 0;
  for (const auto& f : files) {
    const std::string name = f.filename().string();
    holes += name.rfind("hole", 0) == 0 ? 1 : 0;
    neurons += f.parent_path().filename() == "neuron" ? 1 : 0;
    for (const double tau : {0.05, 0.01}) expect_valid_acd(f, with_tau(tau));
  }
  EXPECT_GE(holes, 5);
  EXPECT_GE(neurons, 1);
}

TEST(AcdData, ShortestPathAndHybridWithinTauOnMpeg7AndAcd2d) {
  // Every 7th MPEG-7 silhouette (200 of 1400) and every ACD2D polygon, holes
  // and neurons included; SL runs on all of them above.
  std::vector<std::filesystem::path> files;
  const std::filesystem::path root = ::alphadecomp::testing::data_dir();
  if (root.empty() || !std::filesystem::is_directory(root / "mpeg7") || !std::filesystem::is_directory(root / "acd2d"))
    GTEST_SKIP() << "shared data (mpeg7, acd2d) not found in " << root;
  const auto gifs = files_in(root / "mpeg7", ".gif");
  for (std::size_t i = 0; i < gifs.size(); i += 7) files.push_back(gifs[i]);
  const auto polys = files_under(root / "acd2d", ".poly");
  files.insert(files.end(), polys.begin(), polys.end());
  ASSERT_GE(files.size(), 250u);
  for (const AcdMeasure m : {AcdMeasure::ShortestPath, AcdMeasure::Hybrid}) {
    AcdOptions o = with_tau(0.05);
    o.measure = m;
    for (const auto& f : files) expect_valid_acd(f, o);
  }
}
