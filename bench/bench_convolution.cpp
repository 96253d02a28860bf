// The convolution engine (convolution_bridges) per alpha, on synthetic shapes
// that need no data: a 2000-vertex star with random radii, and a pixel
// staircase disc of about 2000 vertices (the boundary shape of traced MPEG-7
// silhouettes: every step of a slanted side is a reflex vertex and a bridge).
// BM_Check is the brute-force checker on the same bridges, for scale.
#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "alphadecomp/bridges.hpp"
#include "alphadecomp/geometry.hpp"
#include "bench_shapes.hpp"

namespace {

using namespace alphadecomp;

Shape star(int n) { return normalize(bench::random_star(n, 2012)); }

// The pixel outline of a digital disc of radius `radius` (pixel edges only).
Shape staircase_disc(int radius) {
  Polygon p;
  auto height = [&](int x) {  // half-height of column [x, x+1]
    const double c = x + 0.5;
    return static_cast<int>(std::floor(std::sqrt(radius * radius - c * c)));
  };
  for (int x = -radius; x < radius; ++x) {  // bottom, left to right
    p.outer.push_back({static_cast<double>(x), -static_cast<double>(height(x))});
    p.outer.push_back({static_cast<double>(x + 1), -static_cast<double>(height(x))});
  }
  for (int x = radius - 1; x >= -radius; --x) {  // top, right to left
    p.outer.push_back({static_cast<double>(x + 1), static_cast<double>(height(x))});
    p.outer.push_back({static_cast<double>(x), static_cast<double>(height(x))});
  }
  return normalize(p);
}

const Shape& star_shape() {
  static const Shape s = star(2000);
  return s;
}
const Shape& disc_shape() {
  static const Shape s = staircase_disc(420);
  return s;
}

void run(benchmark::State& state, const Shape& s) {
  const double alpha = static_cast<double>(state.range(0)) / 100;
  std::size_t count = 0;
  for (auto _ : state) {
    const auto b = convolution_bridges(s, alpha);
    count = b.size();
    benchmark::DoNotOptimize(b.data());
  }
  state.counters["vertices"] = static_cast<double>(s.polygon.vertex_count());
  state.counters["bridges"] = static_cast<double>(count);
}

void BM_ConvolutionStar(benchmark::State& state) { run(state, star_shape()); }
void BM_ConvolutionStaircase(benchmark::State& state) { run(state, disc_shape()); }

void BM_CheckStaircase(benchmark::State& state) {
  const double alpha = static_cast<double>(state.range(0)) / 100;
  const auto b = convolution_bridges(disc_shape(), alpha);
  for (auto _ : state) benchmark::DoNotOptimize(check_bridges(disc_shape(), alpha, b));
  state.counters["bridges"] = static_cast<double>(b.size());
}

#define ALPHAS Arg(1)->Arg(2)->Arg(5)->Arg(10)->Arg(20)->Arg(50)->Arg(100)->Unit(benchmark::kMillisecond)
BENCHMARK(BM_ConvolutionStar)->ALPHAS;
BENCHMARK(BM_ConvolutionStaircase)->ALPHAS;
BENCHMARK(BM_CheckStaircase)->ALPHAS;

}  // namespace

BENCHMARK_MAIN();
