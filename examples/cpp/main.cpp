// Decomposes an L-shaped "elbow" (the paper's Fig. 1(a)) and, when given a
// file, that file too: prints each shape's component count and cuts.
#include <alphadecomp/alphadecomp.hpp>

#include <iostream>

int main(int argc, char** argv) {
  try {
    alphadecomp::Polygon elbow;
    elbow.outer = {{0, 0}, {10, 0}, {10, 3}, {3, 3}, {3, 10}, {0, 10}};
    std::vector<std::pair<std::string, alphadecomp::Polygon>> inputs{{"elbow", elbow}};
    for (int i = 1; i < argc; ++i) {
      for (auto& p : alphadecomp::load(argv[i])) inputs.emplace_back(argv[i], p);
    }
    for (const auto& [name, polygon] : inputs) {
      const alphadecomp::Shape shape = alphadecomp::normalize(polygon);
      const alphadecomp::Result r = alphadecomp::decompose(shape);
      std::cout << name << ": " << r.decomposition.components.size() << " components\n";
      for (const auto& c : r.decomposition.cuts) {
        std::cout << "  cut (" << c.a.x << ", " << c.a.y << ") - (" << c.b.x << ", " << c.b.y << ")\n";
      }
    }
  } catch (const alphadecomp::Error& e) {
    // InputError, GeometryError or LimitError: this input cannot be decomposed.
    std::cerr << e.what() << "\n";
    return 2;
  }
  return 0;
}
