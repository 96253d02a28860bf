// Synthetic shapes shared by the benchmarks that need no data folder.
#pragma once
#include <cmath>
#include <numbers>
#include <random>

#include "alphadecomp/geometry.hpp"

namespace alphadecomp::bench {

// n vertices at random radii in [600, 1000] times `scale`, rounded: a simple
// polygon with about half of its vertices reflex.
inline Polygon random_star(int n, unsigned seed, double scale = 1) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> radius(600, 1000);
  Polygon p;
  for (int i = 0; i < n; ++i) {
    const double phi = i * 2 * std::numbers::pi / n;
    const double rho = radius(rng);
    p.outer.push_back({std::round(rho * std::cos(phi) * scale), std::round(rho * std::sin(phi) * scale)});
  }
  return p;
}

}  // namespace alphadecomp::bench
