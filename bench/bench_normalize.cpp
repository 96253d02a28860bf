// The load path at scale: normalize_all() alone, on inputs that need no
// repair (stars, a traced mask with thousands of holes) and on one that does
// (random points as one self-crossing ring), at 10k, 100k and 1M vertices.
//   BM_NormalizeStar/N      a simple star of N vertices (float coordinates)
//   BM_NormalizeMask/N      an N x N mask: a disk with N^2/500 small square holes, traced
//   BM_NormalizeRandomRing/N  N random points as one ring (crossing itself ~N^2/10 times)
//   BM_SimplicitySweep/N    the sweep alone on the star
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>

#include "alphadecomp/geometry.hpp"
#include "bench_shapes.hpp"
#include "alphadecomp/trace.hpp"
#include "geometry/sweep.hpp"

namespace {
using namespace alphadecomp;
using bench::random_ring;
using bench::unrounded_star;

Polygon mask(int side) {
  Image img;
  img.width = img.height = side;
  img.foreground.assign(static_cast<std::size_t>(side) * side, 0);
  const double c = side / 2.0, r = 0.45 * side;
  for (int y = 0; y < side; ++y)
    for (int x = 0; x < side; ++x)
      img.foreground[static_cast<std::size_t>(y) * side + x] = std::hypot(x - c, y - c) < r ? 1 : 0;
  std::mt19937 rng(11);
  std::uniform_int_distribution<int> at(0, side - 1), size(1, 3);
  for (int h = 0; h < side * side / 500; ++h) {
    const int x = at(rng), y = at(rng), w = size(rng);
    if (std::hypot(x - c, y - c) > r - 10) continue;
    for (int j = 0; j < w; ++j)
      for (int i = 0; i < w; ++i) img.foreground[static_cast<std::size_t>(y + j) * side + x + i] = 0;
  }
  return trace(img);
}

void run(benchmark::State& state, const Polygon& p) {
  for (auto _ : state) benchmark::DoNotOptimize(normalize_all(p));
  state.counters["vertices"] = static_cast<double>(p.vertex_count());
  state.SetComplexityN(static_cast<std::int64_t>(p.vertex_count()));
}

void BM_NormalizeStar(benchmark::State& state) { run(state, unrounded_star(static_cast<int>(state.range(0)))); }
void BM_NormalizeMask(benchmark::State& state) { run(state, mask(static_cast<int>(state.range(0)))); }
void BM_NormalizeRandomRing(benchmark::State& state) { run(state, random_ring(static_cast<int>(state.range(0)))); }

void BM_SimplicitySweep(benchmark::State& state) {
  const Polygon p = unrounded_star(static_cast<int>(state.range(0)));
  const IPolygon g = to_grid(grid_for_bounds(-1000, -1000, 1000, 1000), p);
  for (auto _ : state) benchmark::DoNotOptimize(sweep::is_simple_and_nested(g));
  state.SetComplexityN(static_cast<std::int64_t>(p.vertex_count()));
}

}  // namespace

BENCHMARK(BM_NormalizeStar)->Arg(10000)->Arg(100000)->Arg(1000000)->Unit(benchmark::kMillisecond)->Complexity();
BENCHMARK(BM_NormalizeMask)->Arg(500)->Arg(1000)->Arg(2000)->Unit(benchmark::kMillisecond)->Complexity();
BENCHMARK(BM_NormalizeRandomRing)->Arg(500)->Arg(1000)->Arg(2000)->Unit(benchmark::kMillisecond)->Complexity();
BENCHMARK(BM_SimplicitySweep)->Arg(10000)->Arg(100000)->Arg(1000000)->Unit(benchmark::kMillisecond)->Complexity();

BENCHMARK_MAIN();
