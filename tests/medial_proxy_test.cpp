// The reduced diagram (src/medial/proxy.cpp) against the full one: the same
// bridges, bit for bit, on real silhouettes, the shared tracings, the ACD2D
// polygons, hand-made shapes with holes and seeded random pixel blobs; and it
// is the route taken on pixel outlines.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "alphadecomp/bridges.hpp"
#include "alphadecomp/errors.hpp"
#include "alphadecomp/features.hpp"
#include "alphadecomp/geometry.hpp"
#include "alphadecomp/io.hpp"
#include "alphadecomp/trace.hpp"
#include "medial/proxy.hpp"
#include "test_util.hpp"

namespace alphadecomp {
namespace {

bool same_bits(const Point& p, const Point& q) { return std::memcmp(&p, &q, sizeof(Point)) == 0; }

// "" if the reduced diagram gives exactly the full diagram's bridges at every
// alpha, or if it declines (then medial_bridges() builds the full one); else
// the first difference. `used` counts the shapes it did not decline.
std::string same_as_full(const Shape& s, const std::vector<double>& alphas, double max_share, int* used = nullptr) {
  const auto reduced = medial::proxy_bridges(s, alphas, max_share);
  if (!reduced) return "";
  if (used) ++*used;
  const auto axis = medial_axis(s);
  for (std::size_t k = 0; k < alphas.size(); ++k) {
    const auto full = bridges(*axis, alphas[k]);
    const auto& mine = (*reduced)[k];
    std::ostringstream where;
    where << "alpha " << alphas[k] << ": ";
    if (mine.size() != full.size())
      return where.str() + std::to_string(mine.size()) + " bridges, full diagram " + std::to_string(full.size());
    for (std::size_t i = 0; i < full.size(); ++i) {
      const AlphaBridge& a = mine[i];
      const AlphaBridge& b = full[i];
      if (!same_bits(a.center, b.center) || !same_bits(a.a, b.a) || !same_bits(a.b, b.b) ||
          !(a.source_a == b.source_a) || !(a.source_b == b.source_b) || !(a.pocket == b.pocket))
        return where.str() + "bridge " + std::to_string(i) + " differs";
    }
  }
  return "";
}

std::vector<double> samples(double alpha_min, int steps) {
  FeatureOptions o;
  o.alpha_min = alpha_min;
  o.alpha_steps = steps;
  return alpha_samples(o);
}

std::vector<std::filesystem::path> files_in(const std::filesystem::path& dir, const std::string& ext) {
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir))
    if (e.path().extension() == ext) files.push_back(e.path());
  std::sort(files.begin(), files.end());
  return files;
}

// A random blob of pixels: a union of discs, some of them cut out again, so
// that the tracing has staircases, narrow slits and holes.
Shape random_blob(unsigned seed) {
  std::mt19937 rng(seed);
  const int size = std::uniform_int_distribution<int>(60, 260)(rng);
  Image img;
  img.width = img.height = size;
  img.foreground.assign(static_cast<std::size_t>(size) * size, 0);
  std::uniform_real_distribution<double> at(0.15 * size, 0.85 * size), radius(0.04 * size, 0.25 * size);
  const int discs = std::uniform_int_distribution<int>(3, 12)(rng);
  for (int d = 0; d < discs; ++d) {
    const double cx = at(rng), cy = at(rng), r = radius(rng);
    const bool cut = d > 0 && std::uniform_int_distribution<int>(0, 3)(rng) == 0;
    for (int y = 0; y < size; ++y)
      for (int x = 0; x < size; ++x)
        if (std::hypot(x + 0.5 - cx, y + 0.5 - cy) <= (cut ? r / 2 : r))
          img.foreground[static_cast<std::size_t>(y) * size + x] = cut ? 0 : 1;
  }
  img.foreground[static_cast<std::size_t>(size / 2) * size + size / 2] = 1;
  return normalize(trace(img));
}

TEST(MedialProxy, SameBridgesAsFullDiagramOnMpeg7) {
  ALPHADECOMP_REQUIRE_DATA("mpeg7");
  const auto files = files_in(data_path_, ".gif");
  int used = 0, shapes = 0;
  for (std::size_t i = 0; i < files.size(); i += 7) {
    const Shape s = normalize(trace(read_image(files[i].string())));
    ASSERT_EQ(same_as_full(s, samples(0.05, 8), medial::kProxyMaxShare, &used), "") << files[i];
    ++shapes;
  }
  // Pixel outlines keep about a third of their sites: the reduced diagram
  // is the route taken on nearly all of them.
  EXPECT_GT(used, shapes * 9 / 10);
}

TEST(MedialProxy, SameBridgesAsFullDiagramOnTracings) {
  ALPHADECOMP_REQUIRE_DATA("mpeg7-tracings");
  int used = 0, shapes = 0;
  for (const auto& file : files_in(data_path_, ".poly")) {
    const Shape s = normalize(load(file.string()).front());
    ASSERT_EQ(same_as_full(s, samples(0.05, 8), medial::kProxyMaxShare, &used), "") << file;
    ++shapes;
  }
  EXPECT_EQ(used, shapes);
}

// General polygons keep most of their sites, so the reduced diagram declines
// them; forced, it must still agree (holes, long edges, spikes).
TEST(MedialProxy, SameBridgesAsFullDiagramOnAcd2dPolygonsWhenForced) {
  ALPHADECOMP_REQUIRE_DATA("acd2d");
  int used = 0;
  for (const auto& file : files_in(data_path_, ".poly")) {
    PolygonSet set;
    try {
      set = load(file.string());
    } catch (const std::exception&) {
      continue;
    }
    if (set.empty()) continue;
    const Shape s = normalize(set.front());
    ASSERT_EQ(same_as_full(s, samples(0.05, 8), 2.0, &used), "") << file;
  }
  EXPECT_GT(used, 30);
}

TEST(MedialProxy, SameBridgesOnSeededRandomBlobsAtSeveralAlphaMin) {
  int used = 0;
  for (unsigned seed = 1; seed <= 60; ++seed) {
    const Shape s = random_blob(seed);
    for (double alpha_min : {0.02, 0.05, 0.15})
      ASSERT_EQ(same_as_full(s, samples(alpha_min, 6), 2.0, &used), "") << "seed " << seed << " alpha_min " << alpha_min;
  }
  EXPECT_GT(used, 150);
}

TEST(MedialProxy, SameBridgesOnHandMadeShapesWithHolesWhenForced) {
  const auto rect = [](double x0, double y0, double x1, double y1) {
    return Ring{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
  };
  Polygon frame;
  frame.outer = rect(0, 0, 300, 200);
  frame.holes = {rect(20, 20, 140, 180), rect(160, 20, 280, 90), rect(160, 110, 200, 130)};
  // A comb: teeth 20 wide and 50 tall, 10 apart, on a 100 tall base.
  Polygon comb;
  comb.outer = {{-10, -100}, {300, -100}, {300, 0}};
  for (int i = 9; i >= 0; --i) {
    comb.outer.push_back({i * 30.0 + 20, 0});
    comb.outer.push_back({i * 30.0 + 20, 50});
    comb.outer.push_back({i * 30.0, 50});
    comb.outer.push_back({i * 30.0, 0});
  }
  comb.outer.push_back({-10, 0});
  for (const Polygon& p : {frame, comb}) {
    const Shape s = normalize(p);
    for (double alpha_min : {0.01, 0.05, 0.2}) EXPECT_EQ(same_as_full(s, samples(alpha_min, 5), 2.0), "");
  }
}

TEST(MedialProxy, MedialBridgesMatchesTheFullDiagramOnABlob) {
  const Shape s = random_blob(7);
  const auto alphas = samples(0.05, 8);
  const auto got = medial_bridges(s, alphas);
  const auto axis = medial_axis(s);
  ASSERT_EQ(got.size(), alphas.size());
  for (std::size_t k = 0; k < alphas.size(); ++k) EXPECT_EQ(got[k].size(), bridges(*axis, alphas[k]).size());
}

TEST(MedialProxy, DeclinesTinyAlphaMinAndInvalidAlphas) {
  const Shape s = random_blob(3);
  // Every site is within reach of a disc that small: nothing to leave out.
  EXPECT_FALSE(medial::proxy_bridges(s, {1e-9, 0.5}).has_value());
  EXPECT_FALSE(medial::proxy_bridges(s, {}).has_value());
  EXPECT_FALSE(medial::proxy_bridges(s, {std::nan("")}).has_value());
  EXPECT_FALSE(medial::proxy_bridges(s, {-0.1, 0.5}).has_value());
  // medial_bridges() then reports what bridges() reports.
  EXPECT_THROW(medial_bridges(s, {std::nan("")}), InputError);
  EXPECT_EQ(medial_bridges(s, {1e-9, 0.5}).size(), 2u);
}

}  // namespace
}  // namespace alphadecomp
