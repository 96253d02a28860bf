// features() on MPEG-7 silhouettes: the 10th shape of each of the paper's five
// classes (octopus, dog, horse, fly, beetle). BM_Features is the whole call
// (medial axis once, bridges per sample, hierarchy) at K = 8 and 32 samples
// and in the continuous mode; BM_Hierarchy is pocket_hierarchy() alone on
// bridges computed beforehand, the part this stage adds.
// Skips (exit 0, message on stderr) when the data folder is absent.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "alphadecomp/bridges.hpp"
#include "alphadecomp/features.hpp"
#include "alphadecomp/geometry.hpp"
#include "alphadecomp/trace.hpp"

namespace {

using namespace alphadecomp;

struct Sample {
  std::string name;
  Shape shape;
  std::vector<double> alphas;
  std::vector<std::vector<AlphaBridge>> bridges;
};

void BM_Features(benchmark::State& state, const Shape* s, int steps) {
  FeatureOptions o;
  o.alpha_steps = steps;
  std::size_t n = 0;
  for (auto _ : state) {
    FeatureSet fs = features(*s, o);
    n = fs.minima.size();
    benchmark::DoNotOptimize(fs);
  }
  state.counters["vertices"] = static_cast<double>(s->polygon.vertex_count());
  state.counters["features"] = static_cast<double>(n);
}

void BM_Hierarchy(benchmark::State& state, const Sample* s) {
  for (auto _ : state) {
    PocketHierarchy h = pocket_hierarchy(s->shape, s->alphas, s->bridges);
    benchmark::DoNotOptimize(h);
  }
  std::size_t pockets = 0;
  for (const auto& b : s->bridges) pockets += b.size();
  state.counters["pockets"] = static_cast<double>(pockets);
}

std::filesystem::path mpeg7_dir() {
  std::filesystem::path p = ALPHADECOMP_DATA_DIR;
  if (const char* env = std::getenv("ALPHADECOMP_DATA")) p = env;
  return p / "mpeg7";
}

}  // namespace

int main(int argc, char** argv) {
  const auto dir = mpeg7_dir();
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) {
    std::fprintf(stderr, "bench_features: %s not found (set ALPHADECOMP_DATA); skipping\n", dir.string().c_str());
    return 0;
  }
  std::vector<Sample> samples;
  for (const char* cls : {"octopus", "dog", "horse", "fly", "beetle"}) {
    const std::string name = std::string(cls) + "-10";
    Sample s{name, normalize(trace(read_image((dir / (name + ".gif")).string()))), {}, {}};
    s.alphas = alpha_samples(FeatureOptions{});
    const auto axis = medial_axis(s.shape);
    for (double a : s.alphas) s.bridges.push_back(bridges(*axis, a));
    samples.push_back(std::move(s));
  }
  for (const Sample& s : samples) {
    for (int steps : {8, 32, 0}) {
      const std::string tag = s.name + (steps == 0 ? "/continuous" : "/K" + std::to_string(steps));
      benchmark::RegisterBenchmark(("BM_Features/" + tag).c_str(), BM_Features, &s.shape, steps)
          ->Unit(benchmark::kMillisecond);
    }
    benchmark::RegisterBenchmark(("BM_Hierarchy/" + s.name + "/K8").c_str(), BM_Hierarchy, &s)
        ->Unit(benchmark::kMicrosecond);
  }
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
