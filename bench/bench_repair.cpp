// The repair candidates of the load path side by side, each on the grid
// coordinates normalize() works in:
//   BM_Repair/<route>/<input>
//   route: ClipperUnion (the one normalize() uses: one union, non-zero fill),
//          ClipperStrictlySimple (the earlier route: union, then StrictlySimple),
//          GeosMakeValid (GEOS's C API, GEOSMakeValid_r; only when libgeos_c is found),
//          Sweep (the exact simplicity sweep, which proves a simple input needs no repair)
//   input: RandomRing2000 (2000 random points as one ring), Star100k (a simple star of 100k vertices)
// and BM_NormalizeAll/<input>, the whole stage. docs/performance.md, "Load path".
#include <benchmark/benchmark.h>
#include <polyclipping/clipper.hpp>

#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>

#ifdef ALPHADECOMP_HAVE_GEOS
#include <geos_c.h>
#endif

#include "alphadecomp/geometry.hpp"
#include "bench_shapes.hpp"
#include "geometry/sweep.hpp"

namespace {
using namespace alphadecomp;
using bench::random_ring;
using bench::unrounded_star;

Polygon input(int which) { return which == 0 ? random_ring(2000) : unrounded_star(100000); }

IPolygon on_grid(const Polygon& p) {
  double x0 = INFINITY, y0 = INFINITY, x1 = -INFINITY, y1 = -INFINITY;
  for (const Point& q : p.outer) {
    x0 = std::min(x0, q.x), y0 = std::min(y0, q.y), x1 = std::max(x1, q.x), y1 = std::max(y1, q.y);
  }
  return to_grid(grid_for_bounds(x0, y0, x1, y1), p);
}

ClipperLib::Path path_of(const IRing& r) {
  ClipperLib::Path out;
  out.reserve(r.size());
  for (const IPoint& q : r) out.push_back({q.x, q.y});
  return out;
}

void label(benchmark::State& state, const IPolygon& g) {
  state.counters["vertices"] = static_cast<double>(g.outer.size());
  state.SetLabel(state.range(0) == 0 ? "random ring, 2000" : "star, 100k");
}

void BM_RepairClipperUnion(benchmark::State& state) {
  const IPolygon g = on_grid(input(static_cast<int>(state.range(0))));
  std::size_t out = 0;
  for (auto _ : state) {
    ClipperLib::Clipper c;
    c.AddPath(path_of(g.outer), ClipperLib::ptSubject, true);
    ClipperLib::PolyTree tree;
    c.Execute(ClipperLib::ctUnion, tree, ClipperLib::pftNonZero, ClipperLib::pftNonZero);
    out = static_cast<std::size_t>(tree.Total());
  }
  label(state, g);
  state.counters["rings_out"] = static_cast<double>(out);
}

void BM_RepairClipperStrictlySimple(benchmark::State& state) {
  const IPolygon g = on_grid(input(static_cast<int>(state.range(0))));
  std::size_t out = 0;
  for (auto _ : state) {
    ClipperLib::Clipper c;
    c.StrictlySimple(true);
    c.AddPath(path_of(g.outer), ClipperLib::ptSubject, true);
    ClipperLib::PolyTree tree;
    c.Execute(ClipperLib::ctUnion, tree, ClipperLib::pftNonZero, ClipperLib::pftNonZero);
    out = static_cast<std::size_t>(tree.Total());
  }
  label(state, g);
  state.counters["rings_out"] = static_cast<double>(out);
}

#ifdef ALPHADECOMP_HAVE_GEOS
void BM_RepairGeosMakeValid(benchmark::State& state) {
  const IPolygon g = on_grid(input(static_cast<int>(state.range(0))));
  GEOSContextHandle_t h = GEOS_init_r();
  std::size_t out = 0;
  for (auto _ : state) {
    GEOSCoordSequence* seq = GEOSCoordSeq_create_r(h, static_cast<unsigned>(g.outer.size() + 1), 2);
    for (std::size_t i = 0; i <= g.outer.size(); ++i) {
      const IPoint& q = g.outer[i % g.outer.size()];
      GEOSCoordSeq_setXY_r(h, seq, static_cast<unsigned>(i), static_cast<double>(q.x), static_cast<double>(q.y));
    }
    GEOSGeometry* poly = GEOSGeom_createPolygon_r(h, GEOSGeom_createLinearRing_r(h, seq), nullptr, 0);
    GEOSGeometry* valid = GEOSMakeValid_r(h, poly);
    if (valid == nullptr) throw std::runtime_error("GEOSMakeValid failed");
    out = static_cast<std::size_t>(GEOSGetNumGeometries_r(h, valid));
    GEOSGeom_destroy_r(h, valid);
    GEOSGeom_destroy_r(h, poly);
  }
  GEOS_finish_r(h);
  label(state, g);
  state.counters["parts_out"] = static_cast<double>(out);
}
BENCHMARK(BM_RepairGeosMakeValid)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
#endif

void BM_RepairSweep(benchmark::State& state) {
  const IPolygon g = on_grid(input(static_cast<int>(state.range(0))));
  bool simple = false;
  for (auto _ : state) benchmark::DoNotOptimize(simple = sweep::is_simple_and_nested(g));
  label(state, g);
  state.counters["simple"] = simple;
}

void BM_NormalizeAll(benchmark::State& state) {
  const Polygon p = input(static_cast<int>(state.range(0)));
  std::size_t pieces = 0;
  for (auto _ : state) pieces = normalize_all(p).size();
  label(state, on_grid(p));
  state.counters["pieces"] = static_cast<double>(pieces);
}

}  // namespace

BENCHMARK(BM_RepairClipperUnion)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
// Quadratic: 100 s on the star; the ring only.
BENCHMARK(BM_RepairClipperStrictlySimple)->Arg(0)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RepairSweep)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_NormalizeAll)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
