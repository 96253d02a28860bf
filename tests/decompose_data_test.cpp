// The decomposition checker on every shape the project has: the built-in
// samples, every ACD2D polygon and every MPEG-7 image, each with every
// intolerable pocket minimum resolved.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "alphadecomp/alphadecomp.hpp"
#include "alphadecomp/demo.hpp"
#include "test_util.hpp"

using namespace alphadecomp;
namespace fs = std::filesystem;

namespace {
// Decomposes, checks, and returns the number of components. `unresolved`
// is how many intolerable minima the shape is known to leave (see below).
std::size_t decompose_and_check(const Shape& shape, const std::string& name, int unresolved = 0) {
  const Result r = decompose(shape);
  EXPECT_EQ(check(shape, r.features, r.decomposition), "") << name;
  EXPECT_EQ(r.decomposition.stats.unresolved, unresolved) << name;
  return r.decomposition.components.size();
}

using ::alphadecomp::testing::files_under;
}  // namespace

TEST(DecomposeData, EveryBuiltInShape) {
  for (const DemoShape& d : demo_shapes()) decompose_and_check(normalize(d.polygon), d.name);
}

TEST(DecomposeData, EveryAcd2dPolygon) {
  ALPHADECOMP_REQUIRE_DATA("acd2d");
  int n = 0;
  for (const fs::path& f : files_under(data_path_, ".poly")) {
    // hole2.poly needs the two-diagonal fallback: the reflex cone of one hole
    // corner holds no grid point of P's float edges (docs/algorithm.md).
    for (const Polygon& p : load(f.string())) {
      decompose_and_check(normalize(p), f.string());
      ++n;
    }
  }
  EXPECT_GE(n, 50);
}

TEST(DecomposeData, EveryMpeg7Image) {
  ALPHADECOMP_REQUIRE_DATA("mpeg7");
  const auto files = files_under(data_path_, ".gif");
  ASSERT_EQ(files.size(), 1400u);
  for (const fs::path& f : files) {
    const std::size_t components = decompose_and_check(normalize(load(f.string()).front()), f.string());
    EXPECT_GE(components, 1u) << f;
  }
}
