// Peak heap of the whole pipeline against the size of the input: memory
// stays linear in the size of the input. Two families that need no
// data folder:
//   BM_StarMemory/N   a star polygon of N vertices with random radii (outer
//                     boundary only: every vertex can be a pocket vertex);
//   BM_DiskMemory/S   the robustness suite's ragged disk with 2x2 noise holes,
//                     drawn at S x S pixels and traced (S = 2000 gives >100k
//                     vertices, most of them on the noise holes).
// Each run reports vertices, peak_bytes (the largest amount of live heap
// during normalize + decompose, counted by this program's operator new) and
// bytes_per_vertex. Linear memory shows as a flat bytes_per_vertex column.
// The heap is counted by bench/heap_counter.hpp.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>
#include <numbers>
#include <vector>

#include "alphadecomp/alphadecomp.hpp"
#include "alphadecomp/trace.hpp"
#include "bench_shapes.hpp"
#include "heap_counter.hpp"

namespace {
using namespace alphadecomp;


// The image of RobustLarge.TracingOf100kVerticesRunsThroughThePipeline, at any size.
Image ragged_disk(int size) {
  Image im;
  im.width = im.height = size;
  im.foreground.assign(static_cast<std::size_t>(size) * static_cast<std::size_t>(size), 0);
  std::uint32_t seed = 12345;
  auto next = [&] {
    seed = seed * 1664525u + 1013904223u;
    return seed >> 16;
  };
  const double scale = size / 2000.0;
  std::vector<int> rim(static_cast<std::size_t>(std::max(36.0, 3600 * scale)));
  for (int& v : rim) v = static_cast<int>(next() % 4);
  const double c = size / 2.0 - 0.5;
  for (int row = 0; row < size; ++row) {
    for (int col = 0; col < size; ++col) {
      const double dx = col - c, dy = row - c;
      const double angle = std::atan2(dy, dx) + std::numbers::pi;
      const auto k = static_cast<std::size_t>(angle / (2 * std::numbers::pi) * static_cast<double>(rim.size() - 1));
      const bool inside = std::hypot(dx, dy) < (950 - 6.0 * rim[k]) * scale;
      const bool noise_hole = row % 11 < 2 && col % 11 < 2;
      im.foreground[static_cast<std::size_t>(row) * static_cast<std::size_t>(size) + static_cast<std::size_t>(col)] =
          inside && !noise_hole;
    }
  }
  return im;
}

void measure(benchmark::State& state, const Polygon& input) {
  std::size_t vertices = 0;
  std::int64_t peak = 0;
  for (auto _ : state) {
    const std::int64_t base = bench::reset_heap_peak();
    Shape shape = normalize(input);
    Result r = decompose(shape, Options{});
    benchmark::DoNotOptimize(r);
    peak = bench::g_peak_heap.load() - base;
    vertices = shape.polygon.vertex_count();
  }
  state.counters["vertices"] = static_cast<double>(vertices);
  state.counters["peak_bytes"] = static_cast<double>(peak);
  state.counters["bytes_per_vertex"] = static_cast<double>(peak) / static_cast<double>(std::max<std::size_t>(vertices, 1));
}

void BM_StarMemory(benchmark::State& state) { measure(state, bench::random_star(static_cast<int>(state.range(0)), 2024, 64)); }

void BM_DiskMemory(benchmark::State& state) { measure(state, trace(ragged_disk(static_cast<int>(state.range(0))))); }

}  // namespace

BENCHMARK(BM_StarMemory)->RangeMultiplier(4)->Range(1 << 8, 1 << 14)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_DiskMemory)->Arg(250)->Arg(500)->Arg(1000)->Arg(2000)->Unit(benchmark::kMillisecond)->Iterations(1);

BENCHMARK_MAIN();
