// Seeded shape families of any size for the scale benchmark (bench/scale_bench.cpp).
// Each generator takes the number of vertices it aims at and a seed, and gives
// a simple polygon with integer coordinates whose extent stays far below the
// grid's 2^27 units, so normalize() keeps every vertex where it is. The image
// families are traced with the project's tracer; their vertex counts land
// near the target, not on it.
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "alphadecomp/trace.hpp"
#include "alphadecomp/types.hpp"

namespace alphadecomp::bench {

// A power of two at least x (and at least 1).
inline double pow2_at_least(double x) { return std::exp2(std::ceil(std::log2(std::max(1.0, x)))); }

// n vertices at random radii in [600, 1000] * s, equally spaced in angle, s
// large enough that neighbours stay tens of units apart after rounding:
// about half of the vertices are reflex, and pockets nest at every scale.
inline Polygon scale_star(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> radius(600, 1000);
  const double s = pow2_at_least(64.0 * n / 4096);
  Polygon p;
  p.outer.reserve(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const double phi = i * 2 * std::numbers::pi / n;
    const double rho = radius(rng) * s;
    p.outer.push_back({std::round(rho * std::cos(phi)), std::round(rho * std::sin(phi))});
  }
  return p;
}

// A band along an Archimedean spiral of pitch 1000 and width 500, sampled
// every 50 units along its two sides (n / 2 vertices each) with a seeded
// jitter of up to 10 units across the band: about sqrt(n / 125) turns, so the
// corridor between the turns, the one deep pocket, grows with n.
inline Polygon scale_spiral(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> jitter(-10, 10);
  const double pitch = 1000, half_width = 250, step = 50;
  const double a = pitch / (2 * std::numbers::pi);
  const int side = std::max(8, n / 2);
  // Centre line r = a * theta from theta0; arc length ~ a theta^2 / 2.
  const double theta0 = 2 * std::numbers::pi;
  std::vector<double> theta(static_cast<std::size_t>(side));
  double t = theta0;
  for (int i = 0; i < side; ++i) {
    theta[static_cast<std::size_t>(i)] = t;
    t += step / (a * t);  // ds = r dtheta
  }
  auto at = [&](double th, double offset) {
    const double r = a * th + offset;
    return Point{std::round(r * std::cos(th)), std::round(r * std::sin(th))};
  };
  Polygon p;
  p.outer.reserve(static_cast<std::size_t>(2 * side));
  // Counter-clockwise: out along the outer side, back along the inner one.
  for (int i = 0; i < side; ++i) p.outer.push_back(at(theta[static_cast<std::size_t>(i)], half_width + jitter(rng)));
  for (int i = side - 1; i >= 0; --i)
    p.outer.push_back(at(theta[static_cast<std::size_t>(i)], -half_width + jitter(rng)));
  return p;
}

// A comb of n / 4 teeth on a bar: teeth 8 units wide every 16 units, of
// seeded lengths between a quarter and a half of the comb's width, so every
// gap is a pocket deeper than the default tau and its two bottom corners are
// intolerable minima.
inline Polygon scale_comb(int n, unsigned seed) {
  std::mt19937 rng(seed);
  const int teeth = std::max(2, n / 4);
  const double pitch = 16, width = 8, bar = 64;
  const double comb = teeth * pitch;
  std::uniform_real_distribution<double> length(comb / 4, comb / 2);
  std::vector<double> tip(static_cast<std::size_t>(teeth));
  for (double& y : tip) y = bar + std::round(length(rng));
  Polygon p;
  p.outer.reserve(static_cast<std::size_t>(4 * teeth));
  const double right = (teeth - 1) * pitch + width;
  p.outer.push_back({0, 0});
  p.outer.push_back({right, 0});
  for (int i = teeth - 1; i >= 0; --i) {
    const double x = i * pitch;
    const double y = tip[static_cast<std::size_t>(i)];
    if (i < teeth - 1) p.outer.push_back({x + width, bar});
    p.outer.push_back({x + width, y});
    p.outer.push_back({x, y});
    if (i > 0) p.outer.push_back({x, bar});
  }
  return p;
}

// A noisy blob at S x S pixels: a disk whose radius varies with seeded
// sinusoids up to a frequency that grows with S (long thin spikes, so the
// outline's length grows like S^2 and not like S), plus pixel noise on the rim;
// with `holes`, seeded specks of background inside (1 to 3 pixels wide).
inline Image noisy_blob(int size, unsigned seed, bool holes) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0, 1);
  Image im;
  im.width = im.height = size;
  im.foreground.assign(static_cast<std::size_t>(size) * static_cast<std::size_t>(size), 0);
  struct Wave {
    double frequency, amplitude, phase;
  };
  std::vector<Wave> waves;
  const int top = std::max(8, size / 6);
  for (int f = 3; f <= top; f = f * 5 / 4 + 1)
    waves.push_back({static_cast<double>(f), 1.0 / std::sqrt(static_cast<double>(f)), 2 * std::numbers::pi * unit(rng)});
  double norm = 0;
  for (const Wave& w : waves) norm += w.amplitude;
  // The radius per angle, tabulated finer than a pixel at the rim.
  const std::size_t steps = 16 * static_cast<std::size_t>(size);
  std::vector<double> table(steps);
  const double c = size / 2.0, base = 0.46 * size;
  for (std::size_t i = 0; i < steps; ++i) {
    const double phi = -std::numbers::pi + 2 * std::numbers::pi * static_cast<double>(i) / static_cast<double>(steps);
    double wobble = 0;
    for (const Wave& w : waves) wobble += w.amplitude * std::sin(w.frequency * phi + w.phase);
    table[i] = base * (1 - 0.45 * (0.5 + 0.5 * wobble / norm));
  }
  for (int row = 0; row < size; ++row) {
    for (int col = 0; col < size; ++col) {
      const double dx = col + 0.5 - c, dy = row + 0.5 - c;
      const double u = (std::atan2(dy, dx) + std::numbers::pi) / (2 * std::numbers::pi);
      const auto i = std::min(steps - 1, static_cast<std::size_t>(u * static_cast<double>(steps)));
      const double radius = table[i] + 2 * unit(rng);
      im.foreground[static_cast<std::size_t>(row) * static_cast<std::size_t>(size) + static_cast<std::size_t>(col)] =
          std::hypot(dx, dy) < radius;
    }
  }
  if (holes) {
    // About one speck per 150 pixels of the disk, away from the rim.
    const auto specks = static_cast<std::size_t>(0.5 * size * size / 150.0);
    std::uniform_int_distribution<int> pos(0, size - 1), side(1, 3);
    for (std::size_t s = 0; s < specks; ++s) {
      const int row = pos(rng), col = pos(rng), w = side(rng), h = side(rng);
      const double dx = col - c, dy = row - c;
      if (std::hypot(dx, dy) > 0.25 * size) continue;
      for (int r = row; r < std::min(size, row + h); ++r)
        for (int q = col; q < std::min(size, col + w); ++q)
          im.foreground[static_cast<std::size_t>(r) * static_cast<std::size_t>(size) + static_cast<std::size_t>(q)] = 0;
    }
  }
  return im;
}

// The traced blob with about n vertices: the image side is found by a few
// rounds of scaling (the vertex count grows like the side squared). Without
// holes the outline alone is kept, as if the holes were filled.
inline Polygon scale_blob(int n, unsigned seed, bool holes) {
  auto make = [&](int size) {
    Polygon p = trace(noisy_blob(size, seed, holes));
    if (!holes) p.holes.clear();
    return p;
  };
  // Secant steps on log(vertices) against log(side), from a slope of 1.5.
  int size = std::max(64, static_cast<int>(std::sqrt(static_cast<double>(n)) * 4));
  Polygon p = make(size);
  double slope = 1.5, last_size = size, last_got = static_cast<double>(p.vertex_count());
  for (int round = 0; round < 4 && std::abs(last_got - n) > 0.03 * n; ++round) {
    size = std::max(64, static_cast<int>(std::round(last_size * std::pow(n / last_got, 1 / slope))));
    if (size == static_cast<int>(last_size)) break;
    p = make(size);
    const double got = static_cast<double>(p.vertex_count());
    const double s = std::log(got / last_got) / std::log(size / last_size);
    if (std::isfinite(s) && s > 0.5 && s < 3) slope = s;
    last_size = size;
    last_got = got;
  }
  return p;
}

// n random points in a square, joined in random order into one ring that
// crosses itself everywhere: normalize() has to repair it.
inline Polygon scale_ring(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> coordinate(0, 1 << 20);
  Polygon p;
  for (int i = 0; i < n; ++i) p.outer.push_back({static_cast<double>(coordinate(rng)), static_cast<double>(coordinate(rng))});
  return p;
}

// A clockwise axis-aligned square hole of side h with its low corner at (x, y).
inline Ring square_hole(double x, double y, double h) { return {{x, y}, {x, y + h}, {x + h, y + h}, {x + h, y}}; }

// The star, the spiral or the comb with square holes where they cannot touch
// the outline, about a fifth of the vertices in all: on a grid inside the
// star's inner disk, along the spiral's centre line every 400 units, and in
// the comb's bar under every fourth gap.
inline Polygon with_holes(const std::string& family, int n, unsigned seed) {
  const int outer = std::max(16, n * 4 / 5);
  const int holes = std::max(1, (n - outer) / 4);
  Polygon p;
  if (family == "star") {
    p = scale_star(outer, seed);
    const double s = pow2_at_least(64.0 * outer / 4096), r = 500 * s;
    const double cell = std::floor(std::sqrt(std::numbers::pi * r * r / holes));
    const double h = std::max(2.0, std::floor(cell / 4));
    for (double y = -r; y + cell <= r; y += cell)
      for (double x = -r; x + cell <= r; x += cell)
        if (std::hypot(x + cell / 2, y + cell / 2) + cell < r) p.holes.push_back(square_hole(x, y, h));
  } else if (family == "spiral") {
    p = scale_spiral(outer, seed);
    // Mid-points of the band's two sides, sample by sample (see scale_spiral()).
    const std::size_t side = p.outer.size() / 2;
    for (std::size_t i = 4; i + 4 < side; i += 8) {
      const Point& a = p.outer[i];
      const Point& b = p.outer[p.outer.size() - 1 - i];
      p.holes.push_back(square_hole(std::round((a.x + b.x) / 2) - 50, std::round((a.y + b.y) / 2) - 50, 100));
    }
  } else if (family == "comb") {
    p = scale_comb(outer, seed);
    const int teeth = std::max(2, outer / 4);
    for (int i = 0; i + 1 < teeth; i += 4) p.holes.push_back(square_hole(i * 16 + 4, 24, 16));
  }
  return p;
}

inline const std::vector<std::string>& scale_families() {
  static const std::vector<std::string> names = {"star",  "star-holes", "spiral",    "spiral-holes",
                                                 "comb",  "comb-holes", "blob",      "blob-holes"};
  return names;
}

// The family by name; an empty polygon for an unknown name.
inline Polygon scale_shape(const std::string& family, int n, unsigned seed) {
  if (family == "star") return scale_star(n, seed);
  if (family == "spiral") return scale_spiral(n, seed);
  if (family == "comb") return scale_comb(n, seed);
  if (family == "blob") return scale_blob(n, seed, false);
  if (family == "blob-holes") return scale_blob(n, seed, true);
  if (family == "ring") return scale_ring(n, seed);
  const std::string suffix = "-holes";
  if (family.size() > suffix.size() && family.ends_with(suffix))
    return with_holes(family.substr(0, family.size() - suffix.size()), n, seed);
  return {};
}

}  // namespace alphadecomp::bench
