// Nothing lost, on real data: the components of every shape add up to the
// shape: normalisation loses no lobe. Skips without the shared data.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "alphadecomp/alphadecomp.hpp"
#include "alphadecomp/trace.hpp"
#include "test_util.hpp"

using namespace alphadecomp;
namespace fs = std::filesystem;
using alphadecomp::testing::files_under;

namespace {

// The components' area over every piece of every polygon of the file.
double components_area(const PolygonSet& polygons) {
  double a = 0;
  for (const Polygon& p : polygons)
    for (const Shape& s : normalize_all(p))
      for (const Polygon& c : decompose(s).decomposition.components) a += area(c);
  return a;
}

double input_area(const PolygonSet& polygons) {
  double a = 0;
  for (const Polygon& p : polygons) a += area(p);
  return a;
}

// The area of a shape-structure file's own triangulation of its shape.
double triangulation_area(const fs::path& file) {
  std::ifstream in(file);
  const nlohmann::json doc = nlohmann::json::parse(in);
  const auto& pts = doc.at("points");
  double a = 0;
  for (const auto& t : doc.at("triangles")) {
    const auto& p = pts.at(t.at("p1").get<std::size_t>());
    const auto& q = pts.at(t.at("p2").get<std::size_t>());
    const auto& r = pts.at(t.at("p3").get<std::size_t>());
    const double px = p.at("x"), py = p.at("y"), qx = q.at("x"), qy = q.at("y"), rx = r.at("x"), ry = r.at("y");
    a += std::abs((qx - px) * (ry - py) - (qy - py) * (rx - px)) / 2;
  }
  return a;
}

}  // namespace

// The triangulation is an independent reference; it differs from the
// outline's shoelace area by up to 0.2% on a few butterflies.
TEST(IntegrityData, ShapeStructureComponentsCoverTheTriangulation) {
  ALPHADECOMP_REQUIRE_DATA("shape-structure/Shapes");
  double worst = 0;
  std::string worst_name;
  int n = 0;
  for (const fs::path& f : files_under(data_path_, ".json")) {
    const double reference = triangulation_area(f);
    const double got = components_area(load(f.string()));
    const double rel = std::abs(got - reference) / reference;
    EXPECT_LE(rel, 0.003) << f << ": components " << got << ", triangulation " << reference;
    if (rel > worst) {
      worst = rel;
      worst_name = f.stem().string();
    }
    ++n;
  }
  EXPECT_EQ(n, 564);
  std::cout << "shape-structure: worst |components - triangulation| / triangulation = " << worst << " ("
            << worst_name << ")\n";
}

TEST(IntegrityData, Acd2dComponentsAddUpToTheInput) {
  ALPHADECOMP_REQUIRE_DATA("acd2d");
  double worst = 0;
  int n = 0;
  for (const fs::path& f : files_under(data_path_, ".poly")) {
    const PolygonSet polygons = load(f.string());
    const double reference = input_area(polygons);
    const double got = components_area(polygons);
    const double rel = std::abs(got - reference) / reference;
    // Snapping moves vertices by at most 2^-28 of the extent.
    EXPECT_LE(rel, 1e-6) << f << ": components " << got << ", input " << reference;
    worst = std::max(worst, rel);
    ++n;
  }
  EXPECT_GE(n, 50);
  std::cout << "acd2d: worst |components - input| / input = " << worst << "\n";
}

// The traced polygon's area is the exact pixel count of the component
// traced; the components must add up to it.
TEST(IntegrityData, Mpeg7ComponentsAddUpToThePixelsTraced) {
  ALPHADECOMP_REQUIRE_DATA("mpeg7");
  double worst = 0;
  std::string worst_name;
  for (const fs::path& f : files_under(data_path_, ".gif")) {
    const Image image = read_image(f.string());
    const double pixels = static_cast<double>(largest_component_pixels(image));
    const double got = components_area({trace(image)});
    const double rel = std::abs(got - pixels) / pixels;
    EXPECT_LE(rel, 1e-12) << f << ": components " << got << ", pixels " << pixels;
    if (rel >= worst) {
      worst = rel;
      worst_name = f.stem().string();
    }
  }
  std::cout << "mpeg7: worst |components - pixels| / pixels = " << worst << " (" << worst_name << ")\n";
}
