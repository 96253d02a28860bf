// ACD, the paper's baseline (Section 6.1, Fig. 10), on the MPEG-7 classes: time
// of acd_decompose() per shape for each concavity measure (sl, sp, hybrid)
// and, before the timings, the mean (min-max) component counts per class and
// measure at tau = 0.05 with weights 0.5/0.5. Skips when
// ../shared/data/mpeg7 is missing. ALPHADECOMP_BENCH_PER_CLASS (default 20)
// sets how many shapes of each class are used.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "alphadecomp/acd.hpp"
#include "alphadecomp/geometry.hpp"
#include "alphadecomp/io.hpp"

namespace {

using namespace alphadecomp;

const std::vector<std::string> kClasses = {"octopus", "dog", "horse", "fly", "beetle"};

std::filesystem::path mpeg7() {
  std::filesystem::path p = ALPHADECOMP_DATA_DIR;
  if (const char* env = std::getenv("ALPHADECOMP_DATA")) p = env;
  return p / "mpeg7";
}

int per_class() {
  if (const char* env = std::getenv("ALPHADECOMP_BENCH_PER_CLASS")) return std::max(1, std::atoi(env));
  return 20;
}

Shape largest(const PolygonSet& polygons) {
  std::vector<Shape> all;
  for (const Polygon& p : polygons) {
    for (Shape& s : normalize_all(p)) all.push_back(std::move(s));
  }
  return *std::max_element(all.begin(), all.end(),
                           [](const Shape& a, const Shape& b) { return area(a.polygon) < area(b.polygon); });
}

std::map<std::string, std::vector<Shape>>& inputs() {
  static std::map<std::string, std::vector<Shape>> all = [] {
    std::map<std::string, std::vector<Shape>> m;
    if (!std::filesystem::is_directory(mpeg7())) return m;
    for (const std::string& c : kClasses) {
      for (int i = 1; i <= per_class(); ++i) {
        const auto file = mpeg7() / (c + "-" + std::to_string(i) + ".gif");
        if (std::filesystem::exists(file)) m[c].push_back(largest(load(file.string())));
      }
    }
    return m;
  }();
  return all;
}

const std::vector<AcdMeasure> kMeasures = {AcdMeasure::StraightLine, AcdMeasure::ShortestPath, AcdMeasure::Hybrid};

AcdOptions with_measure(AcdMeasure m) {
  AcdOptions o;
  o.measure = m;
  return o;
}

void print_counts() {
  std::printf("ACD component counts, tau = 0.05, weights 0.5/0.5 (mean (min-max) over %d per class)\n", per_class());
  for (const AcdMeasure m : kMeasures) {
    for (const std::string& c : kClasses) {
      const auto it = inputs().find(c);
      if (it == inputs().end()) continue;
      std::size_t sum = 0, lo = SIZE_MAX, hi = 0;
      for (const Shape& s : it->second) {
        const std::size_t n = acd_decompose(s, with_measure(m)).components.size();
        sum += n;
        lo = std::min(lo, n);
        hi = std::max(hi, n);
      }
      std::printf("  %-6s %-8s %5.2f (%zu-%zu)\n", to_string(m), c.c_str(),
                  static_cast<double>(sum) / it->second.size(), lo, hi);
    }
  }
  std::fflush(stdout);
}

void BM_Acd(benchmark::State& state, const std::string& cls, AcdMeasure measure) {
  const auto it = inputs().find(cls);
  if (it == inputs().end()) {
    state.SkipWithError("shared data folder 'mpeg7' not found next to the repository");
    return;
  }
  std::size_t components = 0;
  for (auto _ : state) {
    for (const Shape& s : it->second) {
      Decomposition d = acd_decompose(s, with_measure(measure));
      components += d.components.size();
      benchmark::DoNotOptimize(d);
    }
  }
  state.counters["shapes"] = static_cast<double>(it->second.size());
  // CPU seconds per shape (shown with a unit, e.g. "905us").
  state.counters["per_shape"] = benchmark::Counter(
      static_cast<double>(it->second.size()), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  benchmark::DoNotOptimize(components);
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  print_counts();
  for (const AcdMeasure m : kMeasures) {
    for (const std::string& c : kClasses) {
      benchmark::RegisterBenchmark(("BM_Acd/" + std::string(to_string(m)) + "/" + c).c_str(), BM_Acd, c, m)
          ->Unit(benchmark::kMillisecond);
    }
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
