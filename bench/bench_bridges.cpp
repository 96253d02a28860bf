// Bridge engines on MPEG-7 silhouettes. BM_VoronoiLocalFrame is the floor:
// Boost's segment Voronoi diagram alone, built the way medial_axis() builds it
// (translated input, circle events in a local frame: src/medial/circle_events.hpp).
// BM_Voronoi is stock construct_voronoi on the grid input, what medial_axis()
// used before. BM_MedialBuild is the whole exterior medial axis,
// BM_MedialQuery one alpha query on a built axis, BM_Convolution one alpha with
// the convolution engine, BM_ConvolutionSweep the default alphas on a fresh shape. Shapes: of the first 200 files by name, those whose
// vertex counts are nearest 250, 500, 1000 and 2000, plus the largest.
// Skips (exit 0, message on stderr) when the data folder is absent.
#include <benchmark/benchmark.h>

#include <boost/polygon/point_data.hpp>
#include <boost/polygon/segment_data.hpp>
#include <boost/polygon/voronoi.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "alphadecomp/bridges.hpp"
#include "alphadecomp/geometry.hpp"
#include "alphadecomp/trace.hpp"
// The builder medial_axis() uses (src/medial/build.cpp).
#include "medial/circle_events.hpp"

namespace {

using namespace alphadecomp;
namespace bp = boost::polygon;

struct Sample {
  std::string name;
  Shape shape;
};

std::vector<bp::segment_data<int>> grid_segments(const Shape& s) {
  std::vector<bp::segment_data<int>> segs;
  for (std::size_t k = 0; k < s.polygon.boundary_count(); ++k) {
    const Ring& r = s.polygon.boundary(k);
    for (std::size_t i = 0; i < r.size(); ++i) {
      const IPoint a = to_grid(s.grid, r[i]), b = to_grid(s.grid, r[(i + 1) % r.size()]);
      segs.emplace_back(bp::point_data<int>(static_cast<int>(a.x), static_cast<int>(a.y)),
                        bp::point_data<int>(static_cast<int>(b.x), static_cast<int>(b.y)));
    }
  }
  return segs;
}

void BM_Voronoi(benchmark::State& state, const Shape* s) {
  for (auto _ : state) {
    bp::voronoi_diagram<double> vd;
    const auto segs = grid_segments(*s);
    bp::construct_voronoi(segs.begin(), segs.end(), &vd);
    benchmark::DoNotOptimize(vd.num_edges());
  }
  state.counters["vertices"] = static_cast<double>(s->polygon.vertex_count());
}

// The same translation as medial_axis(): x - min_x + O, O a power of two >= 4 * extent.
void BM_VoronoiLocalFrame(benchmark::State& state, const Shape* s) {
  using Traits = bp::detail::voronoi_ctype_traits<int>;
  using Builder = bp::voronoi_builder<int, Traits, medial::LocalFramePredicates<Traits>>;
  std::int64_t min_x = INT64_MAX, min_y = INT64_MAX, max_x = INT64_MIN, max_y = INT64_MIN;
  for (const auto& seg : grid_segments(*s)) {
    for (const auto& p : {seg.low(), seg.high()}) {
      min_x = std::min<std::int64_t>(min_x, p.x());
      min_y = std::min<std::int64_t>(min_y, p.y());
      max_x = std::max<std::int64_t>(max_x, p.x());
      max_y = std::max<std::int64_t>(max_y, p.y());
    }
  }
  std::int64_t offset = 1;
  while (offset < 4 * std::max(max_x - min_x, max_y - min_y)) offset *= 2;
  const int dx = static_cast<int>(offset - min_x), dy = static_cast<int>(offset - min_y);
  for (auto _ : state) {
    bp::voronoi_diagram<double> vd;
    Builder builder;
    for (const auto& seg : grid_segments(*s))
      builder.insert_segment(seg.low().x() + dx, seg.low().y() + dy, seg.high().x() + dx, seg.high().y() + dy);
    builder.construct(&vd);
    benchmark::DoNotOptimize(vd.num_edges());
  }
  state.counters["vertices"] = static_cast<double>(s->polygon.vertex_count());
}

void BM_MedialBuild(benchmark::State& state, const Shape* s) {
  for (auto _ : state) {
    auto axis = medial_axis(*s);
    benchmark::DoNotOptimize(axis.get());
  }
  state.counters["vertices"] = static_cast<double>(s->polygon.vertex_count());
}

void BM_MedialQuery(benchmark::State& state, const Shape* s, double alpha) {
  const auto axis = medial_axis(*s);
  std::size_t count = 0;
  for (auto _ : state) {
    const auto b = bridges(*axis, alpha);
    count = b.size();
    benchmark::DoNotOptimize(b.data());
  }
  state.counters["vertices"] = static_cast<double>(s->polygon.vertex_count());
  state.counters["bridges"] = static_cast<double>(count);
}

void BM_Convolution(benchmark::State& state, const Shape* s, double alpha) {
  std::size_t count = 0;
  for (auto _ : state) {
    const auto b = convolution_bridges(*s, alpha);
    count = b.size();
    benchmark::DoNotOptimize(b.data());
  }
  state.counters["vertices"] = static_cast<double>(s->polygon.vertex_count());
  state.counters["bridges"] = static_cast<double>(count);
}

// The convolution engine as features() calls it: a shape it has not seen
// (its per-shape cache evicted by another shape, untimed), then every alpha
// sample once, upwards. BM_Convolution repeats one alpha, so the engine's
// dead radii are those of that very alpha; here each alpha only knows the
// smaller ones. per_alpha is the sweep's time over its alpha count.
void BM_ConvolutionSweep(benchmark::State& state, const Shape* s, const std::vector<double>* alphas) {
  static const Shape other = normalize(Polygon{{{0, 0}, {1, 0}, {1, 1}, {0, 1}}, {}});
  for (auto _ : state) {
    state.PauseTiming();
    benchmark::DoNotOptimize(convolution_bridges(other, 0.5).size());
    state.ResumeTiming();
    for (double a : *alphas) benchmark::DoNotOptimize(convolution_bridges(*s, a).data());
  }
  state.counters["vertices"] = static_cast<double>(s->polygon.vertex_count());
  state.counters["per_alpha"] = benchmark::Counter(static_cast<double>(alphas->size() * state.iterations()),
                                                   benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

std::filesystem::path data_dir() {
  std::filesystem::path p = ALPHADECOMP_DATA_DIR;
  if (const char* env = std::getenv("ALPHADECOMP_DATA")) p = env;
  return p / "mpeg7";
}

std::vector<Sample> load_samples(const std::filesystem::path& dir) {
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    if (e.path().extension() == ".gif") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  if (files.size() > 200) files.resize(200);
  std::vector<Sample> all;
  for (const auto& f : files) all.push_back({f.stem().string(), normalize(trace(read_image(f.string())))});
  std::vector<Sample> picked;
  auto pick = [&](std::size_t target) {
    auto best = std::min_element(all.begin(), all.end(), [&](const Sample& a, const Sample& b) {
      const auto da = std::llabs(static_cast<long long>(a.shape.polygon.vertex_count()) - static_cast<long long>(target));
      const auto db = std::llabs(static_cast<long long>(b.shape.polygon.vertex_count()) - static_cast<long long>(target));
      return da < db;
    });
    if (best == all.end()) return;
    for (const Sample& p : picked)
      if (p.name == best->name) return;
    picked.push_back(*best);
  };
  for (std::size_t target : {250u, 500u, 1000u, 2000u, 1000000u}) pick(target);
  return picked;
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  const auto dir = data_dir();
  if (!std::filesystem::is_directory(dir)) {
    std::fprintf(stderr, "bench_bridges: %s not found (set ALPHADECOMP_DATA); skipping\n", dir.string().c_str());
    return 0;
  }
  static const std::vector<Sample> samples = load_samples(dir);
  static std::vector<double> alphas;
  for (int i = 0; i < 8; ++i) alphas.push_back(0.05 * std::pow(1.0 / 0.05, i / 7.0));
  for (const Sample& s : samples) {
    const std::string tag = s.name + "/n:" + std::to_string(s.shape.polygon.vertex_count());
    benchmark::RegisterBenchmark(("BM_Voronoi/" + tag).c_str(), BM_Voronoi, &s.shape)->Unit(benchmark::kMicrosecond);
    benchmark::RegisterBenchmark(("BM_VoronoiLocalFrame/" + tag).c_str(), BM_VoronoiLocalFrame, &s.shape)
        ->Unit(benchmark::kMicrosecond);
    benchmark::RegisterBenchmark(("BM_MedialBuild/" + tag).c_str(), BM_MedialBuild, &s.shape)
        ->Unit(benchmark::kMicrosecond);
    benchmark::RegisterBenchmark(("BM_ConvolutionSweep/" + tag).c_str(), BM_ConvolutionSweep, &s.shape, &alphas)
        ->Unit(benchmark::kMicrosecond);
    for (double a : alphas) {
      char at[32];
      std::snprintf(at, sizeof at, "/alpha:%.3f", a);
      benchmark::RegisterBenchmark(("BM_MedialQuery/" + tag + at).c_str(), BM_MedialQuery, &s.shape, a)
          ->Unit(benchmark::kMicrosecond);
      benchmark::RegisterBenchmark(("BM_Convolution/" + tag + at).c_str(), BM_Convolution, &s.shape, a)
          ->Unit(benchmark::kMicrosecond);
    }
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
