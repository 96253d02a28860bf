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

// The same star without rounding (seed 2012): normalisation snaps it to its
// own grid, as it does a user's polygon.
inline Polygon unrounded_star(int n) {
  std::mt19937 rng(2012);
  std::uniform_real_distribution<double> radius(600, 1000);
  Polygon p;
  for (int i = 0; i < n; ++i) {
    const double t = 2 * std::numbers::pi * i / n;
    const double r = radius(rng);
    p.outer.push_back({r * std::cos(t), r * std::sin(t)});
  }
  return p;
}

// n random points in [0, 100000]^2 joined in order (seed 7): one ring that
// crosses itself everywhere, the repair's hard case.
inline Polygon random_ring(int n) {
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> coord(0, 100000);
  Polygon p;
  for (int i = 0; i < n; ++i) p.outer.push_back({static_cast<double>(coord(rng)), static_cast<double>(coord(rng))});
  return p;
}

}  // namespace alphadecomp::bench
