// Degenerate geometry through the whole pipeline. Every case
// normalises, decomposes with the default options and insists that check()
// accepts the result; some also compare against a clean copy of the shape.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "../fuzz/pipeline_bytes.hpp"
#include "alphadecomp/alphadecomp.hpp"
#include "alphadecomp/trace.hpp"
#include "test_util.hpp"

namespace alphadecomp {
namespace {

struct Outcome {
  Shape shape;
  Result result;
};

// normalize -> decompose -> check; a failed check fails the calling test.
Outcome run(const Polygon& input, Engine engine = Engine::Medial) {
  Outcome r{normalize(input), {}};
  Options options;
  options.features.engine = engine;
  r.result = decompose(r.shape, options);
  EXPECT_EQ(check(r.shape, r.result.features, r.result.decomposition, options.decompose), "");
  return r;
}

bool same_components(const Outcome& a, const Outcome& b) {
  const auto& x = a.result.decomposition.components;
  const auto& y = b.result.decomposition.components;
  if (x.size() != y.size()) return false;
  for (std::size_t i = 0; i < x.size(); ++i)
    if (x[i].outer != y[i].outer || x[i].holes != y[i].holes) return false;
  return true;
}

std::size_t components(const Outcome& r) { return r.result.decomposition.components.size(); }

Ring rect(double x0, double y0, double x1, double y1) { return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}; }
Ring reversed(Ring r) {
  std::reverse(r.begin(), r.end());
  return r;
}

// A comb: a base 10 high with `teeth` teeth of different widths and heights,
// so no two pockets tie (ties would be broken by the last bit of a
// coordinate, and the scale tests compare shapes whose grids differ).
Polygon comb(int teeth) {
  static constexpr double kWidth[] = {10, 13, 9, 12, 11, 8};
  static constexpr double kHeight[] = {50, 43, 57, 38, 61, 47};
  static constexpr double kGap[] = {10, 14, 9, 12, 11};
  std::vector<double> x0(static_cast<std::size_t>(teeth));
  for (int i = 1; i < teeth; ++i) x0[i] = x0[i - 1] + kWidth[i - 1] + kGap[i - 1];
  const double w = x0[teeth - 1] + kWidth[teeth - 1];
  Polygon p;
  p.outer = {{0, 0}, {w, 0}};
  for (int i = teeth - 1; i >= 0; --i) {
    p.outer.push_back({x0[i] + kWidth[i], kHeight[i]});
    p.outer.push_back({x0[i], kHeight[i]});
    if (i > 0) {
      p.outer.push_back({x0[i], 10});
      p.outer.push_back({x0[i] - kGap[i - 1], 10});
    }
  }
  return p;
}

Polygon comb_with_hole() {
  Polygon p = comb(5);
  p.holes.push_back(reversed(rect(5, 3, 60, 7)));
  return p;
}

// Inserts `extra` evenly spaced points on every edge: collinear runs.
Ring subdivide(const Ring& r, int extra) {
  Ring out;
  for (std::size_t i = 0; i < r.size(); ++i) {
    const Point a = r[i], b = r[(i + 1) % r.size()];
    for (int k = 0; k <= extra; ++k) {
      const double t = static_cast<double>(k) / (extra + 1);
      out.push_back({a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)});
    }
  }
  return out;
}

Polygon transformed(const Polygon& p, double a, double b, double c, double d) {
  auto map = [&](Ring r) {
    for (Point& q : r) q = {a * q.x + b * q.y, c * q.x + d * q.y};
    return r;
  };
  Polygon out{map(p.outer), {}};
  for (const Ring& h : p.holes) out.holes.push_back(map(h));
  return out;
}

TEST(RobustComb, IsAShapeThatNeedsCuts) {
  const Outcome r = run(comb(4));
  EXPECT_GE(components(r), 2u);
}

TEST(RobustCollinear, RunsGiveTheSameDecompositionAsTheCleanShape) {
  const Polygon clean = comb(4);
  const Polygon noisy{subdivide(clean.outer, 7), {}};
  const Outcome a = run(clean), b = run(noisy);
  EXPECT_EQ(b.shape.polygon.outer.size(), a.shape.polygon.outer.size());
  EXPECT_TRUE(same_components(a, b));
}

TEST(RobustRepeated, RepeatedVerticesGiveTheSameDecompositionAsTheCleanShape) {
  const Polygon clean = comb(3);
  Polygon noisy;
  for (const Point& q : clean.outer)
    for (int k = 0; k < 3; ++k) noisy.outer.push_back(q);
  const Outcome a = run(clean), b = run(noisy);
  EXPECT_TRUE(same_components(a, b));
}

TEST(RobustSpike, ZeroWidthSpikesOutAndInAreHandled) {
  Polygon out{{{0, 0}, {100, 0}, {100, 50}, {160, 50}, {100, 50}, {100, 100}, {0, 100}}, {}};
  Polygon in{{{0, 0}, {100, 0}, {100, 50}, {40, 50}, {100, 50}, {100, 100}, {0, 100}}, {}};
  for (const Polygon& p : {out, in}) {
    const Outcome r = run(p);
    EXPECT_DOUBLE_EQ(area(r.shape.polygon), 10000.0);
  }
}

// Clipper's StrictlySimple lets rings touch at a vertex; normalize() opens
// each contact by one grid step so that the medial engine sees a simple P.
TEST(RobustTouch, VertexTouchingAnEdgeIsHandled) {
  // The notch's tip (50, 0) lies on the bottom edge: two lobes joined at a point.
  run(Polygon{{{0, 0}, {100, 0}, {100, 100}, {60, 100}, {50, 0}, {40, 100}, {0, 100}}, {}});
  // The notch's tip (50, 70) lies on the top edge of the hole.
  run(Polygon{{{0, 0}, {100, 0}, {100, 100}, {55, 100}, {50, 70}, {45, 100}, {0, 100}},
              {reversed(rect(30, 30, 70, 70))}});
  // A vertex on the edge of its own ring's neighbourhood: a fold back along an edge.
  run(Polygon{{{0, 0}, {100, 0}, {100, 40}, {40, 40}, {70, 40}, {70, 100}, {0, 100}}, {}});
}

TEST(RobustHoles, HoleTouchingTheOuterBoundaryAtAVertex) {
  Polygon p{rect(0, 0, 100, 100), {reversed({{0, 50}, {30, 40}, {30, 60}})}};
  run(p);
}

TEST(RobustHoles, HoleSharingAnEdgeWithTheOuterBoundary) {
  Polygon p{rect(0, 0, 100, 100), {reversed(rect(0, 40, 30, 60))}};
  const Outcome r = run(p);
  EXPECT_DOUBLE_EQ(area(r.shape.polygon), 10000.0 - 600.0);
}

// Holes sharing an edge are merged; holes touching at a corner are opened.
TEST(RobustHoles, HolesTouchingEachOtherAtAVertexAndAlongAnEdge) {
  Polygon corner{rect(0, 0, 100, 100), {reversed(rect(20, 20, 50, 50)), reversed(rect(50, 50, 80, 80))}};
  Polygon edge{rect(0, 0, 100, 100), {reversed(rect(20, 20, 50, 50)), reversed(rect(50, 20, 80, 50))}};
  // Touching corners are opened by one grid step (2^-27 of the extent).
  EXPECT_NEAR(area(run(corner).shape.polygon), 10000.0 - 1800.0, 1e-3);
  EXPECT_NEAR(area(run(edge).shape.polygon), 10000.0 - 1800.0, 1e-3);
}

TEST(RobustHoles, TinyNoiseHolesAndAHugeHole) {
  Polygon noise{rect(0, 0, 1000, 1000), {}};
  for (int i = 0; i < 20; ++i) {
    const double x = 40 + 47.0 * i, y = 30 + 45.0 * i;
    noise.holes.push_back(reversed(rect(x, y, x + 1, y + 1)));
  }
  const Outcome a = run(noise);
  EXPECT_EQ(a.shape.polygon.holes.size(), 20u);
  // A thin frame: the hole is nearly all of the outer boundary's area.
  Polygon frame{rect(0, 0, 1000, 1000), {reversed(rect(2, 2, 998, 998))}};
  const Outcome b = run(frame);
  EXPECT_DOUBLE_EQ(area(b.shape.polygon), 1000000.0 - 996.0 * 996.0);
}

// The same noise on the rings of holes: runs, repeats and spikes on a hole
// give the decomposition of the clean hole.
TEST(RobustHoles, CollinearRepeatedAndSpikyHolesGiveTheCleanDecomposition) {
  const Polygon clean = comb_with_hole();
  Polygon noisy{clean.outer, {subdivide(clean.holes[0], 5)}};
  Ring repeated;
  for (const Point& q : clean.holes[0])
    for (int k = 0; k < 2; ++k) repeated.push_back(q);
  Polygon doubled{clean.outer, {repeated}};
  // Zero-width spikes from the hole's top edge, into the hole and into P.
  Ring spiky = clean.holes[0];  // (5,7) (60,7) (60,3) (5,3)
  spiky.insert(spiky.begin() + 1, {{30, 7}, {30, 9}, {30, 7}, {40, 7}, {40, 4}, {40, 7}});
  Polygon spiked{clean.outer, {spiky}};
  const Outcome a = run(clean);
  for (const Polygon& p : {noisy, doubled, spiked}) {
    const Outcome b = run(p);
    EXPECT_EQ(b.shape.polygon.holes.at(0).size(), 4u);
    EXPECT_TRUE(same_components(a, b));
  }
}

TEST(RobustHoles, HoleTouchingTheOuterBoundaryAtACornerOfBoth) {
  run(Polygon{rect(0, 0, 100, 100), {reversed(rect(0, 0, 30, 20))}});
  run(Polygon{rect(0, 0, 100, 100), {reversed({{0, 0}, {40, 10}, {10, 40}})}});
}

TEST(RobustParallel, NearlyCoincidentParallelEdges) {
  // A slit 1e-4 wide (relative to D ~ 141) down the middle of a square, and two
  // nearly coincident edges of a thin sliver.
  Polygon slit{{{0, 0}, {100, 0}, {100, 100}, {50.0001, 100}, {50.0001, 10}, {50, 10}, {50, 100}, {0, 100}}, {}};
  run(slit);
  Polygon sliver{{{0, 0}, {100, 0}, {100, 1e-5}, {0, 2e-5}}, {}};
  try {
    run(sliver);
  } catch (const InputError&) {
    // Collapsing to zero area on the grid is a legitimate refusal.
  }
}

TEST(RobustTriangle, TrianglesGiveOneComponentAndFlatOnesAreRefused) {
  const Outcome r = run(Polygon{{{0, 0}, {3, 0}, {0, 4}}, {}});
  ASSERT_EQ(components(r), 1u);
  EXPECT_TRUE(r.result.decomposition.cuts.empty());
  // A triangle with a triangular hole: both rings have 3 vertices.
  const Outcome h = run(Polygon{{{0, 0}, {90, 0}, {0, 90}}, {reversed({{10, 10}, {40, 10}, {10, 40}})}});
  EXPECT_EQ(h.shape.polygon.holes.size(), 1u);
  EXPECT_GE(components(h), 1u);
  // A flat hole (3 collinear vertices) has no area and is dropped.
  EXPECT_TRUE(normalize(Polygon{{{0, 0}, {90, 0}, {0, 90}}, {{{10, 10}, {20, 20}, {30, 30}}}}).polygon.holes.empty());
  EXPECT_THROW(normalize(Polygon{{{0, 0}, {1, 1}, {2, 2}}, {}}), InputError);
  EXPECT_THROW(normalize(Polygon{{{0, 0}, {1, 1}, {0, 0}}, {}}), InputError);
}

// The grid is a power of two per shape, so scaling by a non-power of two
// moves vertices by up to half a grid unit: compare up to that.
void expect_same_up_to_scale(const Outcome& base, const Outcome& scaled, double s) {
  const auto& a = base.result.decomposition.components;
  const auto& b = scaled.result.decomposition.components;
  ASSERT_EQ(a.size(), b.size());
  const double tolerance = 1e-6 * base.shape.diameter;
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a[i].outer.size(), b[i].outer.size()) << "component " << i;
    ASSERT_EQ(a[i].holes.size(), b[i].holes.size()) << "component " << i;
    for (std::size_t j = 0; j < a[i].outer.size(); ++j) {
      EXPECT_NEAR(b[i].outer[j].x / s, a[i].outer[j].x, tolerance);
      EXPECT_NEAR(b[i].outer[j].y / s, a[i].outer[j].y, tolerance);
    }
  }
}

TEST(RobustScale, LargeAndSmallCoordinatesGiveTheSameComponents) {
  const Polygon p = comb_with_hole();
  const Outcome base = run(p);
  ASSERT_GE(components(base), 2u);
  for (double s : {1e6, 1e-6, 3.7e6, 1.3e-6}) {
    SCOPED_TRACE(s);
    expect_same_up_to_scale(base, run(transformed(p, s, 0, 0, s)), s);
  }
  // Translated far from the origin as well as scaled.
  Polygon far = transformed(p, 1e6, 0, 0, 1e6);
  for (Point& q : far.outer) q.x += 5e8;
  for (Ring& h : far.holes)
    for (Point& q : h) q.x += 5e8;
  EXPECT_EQ(components(run(far)), components(base));
}

TEST(RobustRotate, RotatedAndMirroredCopiesGiveTheSameComponentCount) {
  const Polygon p = comb_with_hole();
  const std::size_t n = components(run(p));
  EXPECT_EQ(components(run(transformed(p, 0, -1, 1, 0))), n) << "90 degrees";
  EXPECT_EQ(components(run(transformed(p, -1, 0, 0, -1))), n) << "180 degrees";
  EXPECT_EQ(components(run(transformed(p, -1, 0, 0, 1))), n) << "mirrored in x";
  EXPECT_EQ(components(run(transformed(p, 1, 0, 0, -1))), n) << "mirrored in y";
}

// Snapping rotated vertices to the grid bends a straight angle by up to
// ~1e-7 rad. The cut (47,10)-(56,10) that removes the tallest tooth continues
// the edge (33,10)-(47,10), so it leaves a straight angle at the pocket
// minimum (47,10); at 17 and 123 degrees that angle once read as reflex and
// asked for a second cut (4 components instead of 3). A straight angle up to
// the grid's rounding now counts as straight, in the cut stage and the checker.
TEST(RobustRotate, ArbitraryAnglesGiveTheSameComponentCount) {
  const Polygon p = comb_with_hole();
  const std::size_t n = components(run(p));
  std::vector<double> degrees{17.0, 30.0, 45.0, 123.0};
  std::mt19937 rng(2026);
  for (int i = 0; i < 12; ++i) degrees.push_back(std::uniform_real_distribution<double>(0, 360)(rng));
  for (double deg : degrees) {
    const double t = deg * std::numbers::pi / 180;
    EXPECT_EQ(components(run(transformed(p, std::cos(t), -std::sin(t), std::sin(t), std::cos(t)))), n)
        << deg << " degrees";
    // Mirrored in the line at deg / 2 degrees.
    EXPECT_EQ(components(run(transformed(p, std::cos(t), std::sin(t), std::sin(t), -std::cos(t)))), n)
        << "mirrored at " << deg / 2 << " degrees";
  }
}

// Touching holes once made the cuts stage throw "P~ repeats a vertex" with
// the convolution engine's features; normalize() now separates touching
// rings, and both engines give the same bridges on what it leaves.
TEST(RobustEngines, ConvolutionEngineHandlesTheDegenerateCases) {
  run(Polygon{rect(0, 0, 100, 100), {reversed(rect(0, 40, 30, 60))}}, Engine::Convolution);
  run(Polygon{rect(0, 0, 100, 100), {reversed(rect(20, 20, 50, 50)), reversed(rect(50, 50, 80, 80))}},
      Engine::Convolution);
  run(Polygon{subdivide(comb(3).outer, 3), {}}, Engine::Convolution);
}

// A 2000 x 2000 silhouette: a disk with a ragged rim (teeth of 1-4 pixels)
// and a lattice of 2 x 2 noise holes, like a badly thresholded scan.
Image ragged_disk_with_noise() {
  Image im;
  im.width = im.height = 2000;
  im.foreground.assign(2000u * 2000u, 0);
  std::uint32_t seed = 12345;
  auto next = [&] {
    seed = seed * 1664525u + 1013904223u;
    return seed >> 16;
  };
  std::vector<int> rim(3600);
  for (int& v : rim) v = static_cast<int>(next() % 4);
  for (int row = 0; row < 2000; ++row) {
    for (int col = 0; col < 2000; ++col) {
      const double dx = col - 999.5, dy = row - 999.5;
      const double angle = std::atan2(dy, dx) + std::numbers::pi;
      const int tooth = rim[static_cast<std::size_t>(angle / (2 * std::numbers::pi) * 3599.0)];
      const bool inside = std::hypot(dx, dy) < 950 - 6.0 * tooth;
      const bool noise_hole = row % 11 < 2 && col % 11 < 2;
      im.foreground[static_cast<std::size_t>(row) * 2000 + static_cast<std::size_t>(col)] = inside && !noise_hole;
    }
  }
  return im;
}

TEST(RobustLarge, TracingOf100kVerticesRunsThroughThePipeline) {
  const Polygon traced = trace(ragged_disk_with_noise());
  ASSERT_GE(traced.vertex_count(), 100000u);
  const Outcome r = run(traced);
  EXPECT_GE(components(r), 1u);
}

// Hundreds of intolerable minima with thousands of conflicting cut sets: the
// knapsack and the fallbacks must stay polynomial and small (this took 17 s
// before the bitset knapsack; ctest's timeout is the only clock here).
TEST(RobustSpiky, RandomStarsWithManyMinimaAreDecomposed) {
  for (const int n : {64, 256, 1024}) {
    const Outcome r = run(alphadecomp::testing::random_star(2024u + static_cast<unsigned>(n), n, 38000, 64000));
    EXPECT_GT(components(r), static_cast<std::size_t>(n / 10)) << n;
    EXPECT_EQ(r.result.decomposition.stats.unresolved, 0) << n;
  }
}

TEST(RobustLimits, LoadRefusesMoreVerticesThanTheLimit) {
  const auto path = std::filesystem::temp_directory_path() / "robust_limit_test.wkt";
  {
    std::ofstream out(path);
    out << "POLYGON ((0 0, 10 0, 10 10, 5 12, 0 10))";
  }
  LoadOptions options;
  options.max_vertices = 4;
  try {
    load(path.string(), options);
    ADD_FAILURE() << "no LimitError";
  } catch (const LimitError& e) {
    EXPECT_EQ(e.message(), "too many vertices: 5");
    EXPECT_EQ(e.file(), path.string());
    EXPECT_EQ(std::string(e.what()), path.string() + ": too many vertices: 5 (the limit is 4; --max-vertices raises it)");
  }
  options.max_vertices = 5;
  EXPECT_EQ(load(path.string(), options).front().outer.size(), 5u);
  EXPECT_EQ(LoadOptions{}.max_vertices, 2000000u);
  std::filesystem::remove(path);
}

// fuzz_wkt found a ring of needles a few units wide and up to 1.9e8 long
// whose non-zero fill leaves rings touching in detail of one or two grid
// steps: no nudge opens them, and closing them would need squares far larger
// than the detail. normalize() refuses it with InputError, at the place.
TEST(RobustLimits, ContactsFinerThanTheGridAreRefusedWithTheirPlace) {
  const auto file = testing::test_data() / "regress" / "wkt_needles_finer_than_grid_cannot_separate.wkt";
  const PolygonSet polygons = load(file.string());
  ASSERT_EQ(polygons.size(), 1u);
  try {
    normalize_all(polygons.front());
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_NE(e.message().find("boundaries touch near ("), std::string::npos) << e.message();
    EXPECT_NE(e.message().find("finer than the coordinate grid"), std::string::npos) << e.message();
  }
}

// fuzz_image found a 98-byte P5 file whose header promises 8527 x 8527 pixels:
// decoding padded the raster and tracing it took 12 s. A header that promises
// more pixels than the file can hold is refused before anything is allocated.
TEST(RobustLimits, NetpbmHeadersPromisingMorePixelsThanTheFileHoldsAreRefused) {
  for (const std::string text : {"P1\n30000 30000\n0 1", "P2\n30000 30000\n255\n0 1", "P4\n30000 30000\n  ",
                                 "P5\n8527\n8527\n5\n\x01\x02"}) {
    SCOPED_TRACE(text.substr(0, 2));
    const auto* bytes = reinterpret_cast<const std::uint8_t*>(text.data());
    try {
      decode_image(bytes, text.size(), "truncated", false);
      ADD_FAILURE() << "no InputError";
    } catch (const InputError& e) {
      EXPECT_NE(e.message().find("truncated"), std::string::npos) << e.message();
    }
  }
}

// Every file in tests/data/regress replays a crash or a failed check that the
// fuzzers or this suite found: through the whole pipeline with each engine,
// where refusing the input with InputError (or LimitError, over a resource
// limit) is fine and check() must pass on what is accepted.
void replay(const std::filesystem::path& file) {
  std::vector<Shape> shapes;
  Engine engine = Engine::Medial;
  try {
    PolygonSet polygons;
    if (file.extension() == ".pipeline") {
      std::ifstream in(file, std::ios::binary);
      const std::vector<unsigned char> bytes{std::istreambuf_iterator<char>(in), {}};
      polygons.push_back(fuzz::polygon_from_bytes(bytes.data(), bytes.size()));
      engine = fuzz::engine_from_bytes(bytes.data(), bytes.size());
    } else {
      polygons = load(file.string());
    }
    for (const Polygon& p : polygons) {
      auto s = normalize_all(p);
      shapes.insert(shapes.end(), s.begin(), s.end());
    }
  } catch (const InputError&) {
    return;
  } catch (const LimitError&) {
    return;
  }
  // The engine the fuzzer used first, then the other: both must agree to pass.
  for (const Engine e : {engine, engine == Engine::Medial ? Engine::Convolution : Engine::Medial}) {
    Options options;
    options.features.engine = e;
    for (const Shape& shape : shapes) {
      const Result r = decompose(shape, options);
      EXPECT_EQ(check(shape, r.features, r.decomposition, options.decompose), "")
          << (e == Engine::Medial ? "medial" : "convolution") << " engine";
    }
  }
}

std::vector<std::filesystem::path> regression_files() {
  const auto dir = testing::test_data() / "regress";
  std::vector<std::filesystem::path> files;
  if (std::filesystem::is_directory(dir))
    for (const auto& f : testing::files_in(dir))
      if (f.filename() != "README.md") files.push_back(f);
  return files;
}

// One named test per regression file: the file's name says what it found.
class RobustRegress : public ::testing::TestWithParam<std::filesystem::path> {};

TEST_P(RobustRegress, RunsThroughThePipeline) { replay(GetParam()); }

INSTANTIATE_TEST_SUITE_P(File, RobustRegress, ::testing::ValuesIn(regression_files()),
                         [](const ::testing::TestParamInfo<std::filesystem::path>& info) {
                           std::string name = info.param.stem().string() + "_" + info.param.extension().string().substr(1);
                           for (char& ch : name)
                             if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           return name;
                         });

// Guards the listing above: an empty suite would pass silently.
TEST(RobustRegressFiles, AreFound) { EXPECT_GE(regression_files().size(), 21u) << testing::test_data() / "regress"; }

}  // namespace
}  // namespace alphadecomp
