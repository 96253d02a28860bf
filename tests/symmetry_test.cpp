// Every exact symmetry of the plane leaves the decomposition's component count
// and its pocket minima's concavities unchanged: the 8 symmetries of the square
// applied to the polygon, and translations that keep it on its grid. Ties in
// any stage are settled by geometry, never by the vertex numbering, which a
// mirror reverses (docs/algorithm.md, §Concavity and "Ties in Section 5").
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "alphadecomp/alphadecomp.hpp"
#include "alphadecomp/trace.hpp"
#include "test_util.hpp"

namespace alphadecomp {
namespace {

struct Signature {
  std::size_t components = 0;
  std::vector<double> concavities;  // every pocket minimum, descending
};

Signature signature(const Polygon& p) {
  const Result r = decompose(normalize(p));
  Signature s;
  s.components = r.decomposition.components.size();
  for (const Feature& f : r.features.minima) s.concavities.push_back(f.concavity);
  std::sort(s.concavities.rbegin(), s.concavities.rend());
  return s;
}

// Concavities are fractions of D. A mirrored or rotated shape computes them
// from the same points in another order (a bridge's ends swapped, sums and the
// enclosing circle taken the other way round), so they agree to rounding:
// 5.7e-16 at most over the 1400 MPEG-7 tracings under the 8 symmetries. 1e-12
// is far above that and far below any real difference of concavity (the
// hierarchy counts depths within 1e-7 D as ties).
constexpr double kRounding = 1e-12;

// "" when equal, else the first difference.
std::string difference(const Signature& a, const Signature& b) {
  std::ostringstream out;
  if (a.components != b.components) out << a.components << " vs " << b.components << " components; ";
  if (a.concavities.size() != b.concavities.size()) {
    out << a.concavities.size() << " vs " << b.concavities.size() << " pocket minima";
    return out.str();
  }
  for (std::size_t i = 0; i < a.concavities.size(); ++i)
    if (std::abs(a.concavities[i] - b.concavities[i]) > kRounding) {
      out << "concavity " << i << ": " << a.concavities[i] << " vs " << b.concavities[i];
      break;
    }
  return out.str();
}

Polygon translated(Polygon p, double dx, double dy) {
  for (std::size_t b = 0; b < p.boundary_count(); ++b)
    for (Point& q : b == 0 ? p.outer : p.holes[b - 1]) q = {q.x + dx, q.y + dy};
  return p;
}

// The polygon under each symmetry of the square, then moved by a dyadic
// offset (exact on the grid): one difference per line.
std::string differences_under_symmetries(const Polygon& p) {
  const Signature base = signature(p);
  std::string out;
  for (int k = 1; k < 8; ++k) {
    const std::string d = difference(base, signature(testing::square_symmetry(k, p)));
    if (!d.empty()) out += "symmetry " + std::to_string(k) + ": " + d + "\n";
  }
  const std::string d = difference(base, signature(translated(p, 1024.5, -37.25)));
  if (!d.empty()) out += "translation: " + d + "\n";
  return out;
}

// A seeded blob of pixels: discs, with slots cut into them, so that the
// outline has the flat notch bottoms and cocircular corners of real
// silhouettes.
Image random_blob(unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> centre(14, 46), radius(5, 14);
  std::uniform_int_distribution<int> slot_at(4, 56), slot_width(1, 3), slot_length(4, 14), axis(0, 1);
  Image img;
  img.width = img.height = 60;
  img.foreground.assign(60 * 60, 0);
  for (int d = 0; d < 5; ++d) {
    const double cx = centre(rng), cy = centre(rng), r = radius(rng);
    for (int y = 0; y < 60; ++y)
      for (int x = 0; x < 60; ++x)
        if ((x + 0.5 - cx) * (x + 0.5 - cx) + (y + 0.5 - cy) * (y + 0.5 - cy) < r * r) img.foreground[y * 60 + x] = 1;
  }
  for (int s = 0; s < 4; ++s) {
    const int at = slot_at(rng), w = slot_width(rng), l = slot_length(rng);
    const bool vertical = axis(rng) == 1;
    const int from = axis(rng) == 1 ? 0 : 60 - l;
    for (int i = from; i < from + l; ++i)
      for (int j = at; j < std::min(60, at + w); ++j) img.foreground[vertical ? i * 60 + j : j * 60 + i] = 0;
  }
  return img;
}

TEST(Symmetry, RandomPixelBlobsKeepCountsAndConcavities) {
  for (unsigned seed = 1; seed <= 24; ++seed) {
    const Image img = random_blob(seed);
    if (std::count(img.foreground.begin(), img.foreground.end(), 1) < 100) continue;
    EXPECT_EQ(differences_under_symmetries(trace(img)), "") << "seed " << seed;
  }
}

// The case that showed it: mirrored, apple-1 had 4 components instead of 3 (top
// concavity 0.185558 instead of 0.19023).
TEST(SymmetryData, AppleOneKeepsThreeComponentsInEveryOrientation) {
  ALPHADECOMP_REQUIRE_DATA("mpeg7");
  const Polygon p = trace(read_image((data_path_ / "apple-1.gif").string()));
  for (int k = 0; k < 8; ++k) {
    const Signature s = signature(testing::square_symmetry(k, p));
    EXPECT_EQ(s.components, 3u) << "symmetry " << k;
    ASSERT_FALSE(s.concavities.empty());
    EXPECT_NEAR(s.concavities[0], 0.19023, 1e-5) << "symmetry " << k;
  }
}

// Rotation by 33 degrees is exact only up to the grid that normalize() snaps
// the shape to (about 1e-8 D), so the concavity agrees to that; the stem's
// tied notch corners stay tied, and the count stays 3.
TEST(SymmetryData, AppleOneRotatedBy33DegreesKeepsThreeComponents) {
  ALPHADECOMP_REQUIRE_DATA("mpeg7");
  Polygon p = trace(read_image((data_path_ / "apple-1.gif").string()));
  const double c = std::cos(33 * std::numbers::pi / 180), s = std::sin(33 * std::numbers::pi / 180);
  for (std::size_t b = 0; b < p.boundary_count(); ++b)
    for (Point& q : b == 0 ? p.outer : p.holes[b - 1]) q = {c * q.x - s * q.y, s * q.x + c * q.y};
  const Signature sig = signature(p);
  EXPECT_EQ(sig.components, 3u);
  ASSERT_FALSE(sig.concavities.empty());
  EXPECT_NEAR(sig.concavities[0], 0.19023, 1e-5);
}

TEST(SymmetryData, Mpeg7TracingsKeepCountsAndConcavities) {
  ALPHADECOMP_REQUIRE_DATA("mpeg7-tracings");
  const std::vector<std::filesystem::path> files = testing::files_in(data_path_, ".poly");
  ASSERT_EQ(files.size(), 100u);
  for (const auto& f : files) EXPECT_EQ(differences_under_symmetries(load(f.string()).at(0)), "") << f.filename();
}

}  // namespace
}  // namespace alphadecomp
