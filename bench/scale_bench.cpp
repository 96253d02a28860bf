// Every stage of the pipeline on one generated shape, each timed on its own
// (every later stage measured at scale). One run per process, so
// that the peak RSS belongs to that input:
//
//   scale_bench FAMILY N [--seed S] [--normalize] [--verify] [--tau T] [--write FILE [--only-write]]
//
// FAMILY is star, spiral, comb or blob, each also with -holes (bench/scale_shapes.hpp);
// ring (N random points as one self-crossing ring, which needs --normalize);
// or mask, the N x N image of blob-holes, only for --write (a .pgm).
// The shape is made ready by normalize() with --normalize, otherwise by the
// few steps normalize() takes on a polygon that is already simple and on the
// grid (snap, drop collinear vertices, orient, rotate, sort the holes, the
// MEC); --verify checks that the two agree. --write saves the generated
// polygon (.wkt or .poly) for runs of the command-line tool; --only-write
// stops there.
//
// Prints one JSON line: the shape's counts, and per stage the process CPU
// time and wall time in ms and the peak live heap in bytes above what was live
// when the stage began; then the process's peak RSS. scale.sh collects them.
#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "alphadecomp/alphadecomp.hpp"
#include "alphadecomp/cuts.hpp"
#include "alphadecomp/part_cuts.hpp"
#include "decompose/stages.hpp"
#include "geometry/exact.hpp"
#include "heap_counter.hpp"
#include "scale_shapes.hpp"

namespace {

using namespace alphadecomp;
using nlohmann::ordered_json;

double cpu_ms() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) * 1e3 + static_cast<double>(t.tv_nsec) * 1e-6;
}

class Stages {
 public:
  // Runs f as the stage `name` and records its times and heap peak.
  void run(const std::string& name, const std::function<void()>& f) {
    const std::int64_t base = bench::reset_heap_peak();
    const double c0 = cpu_ms();
    const auto w0 = std::chrono::steady_clock::now();
    f();
    const double wall = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - w0).count();
    add(name, cpu_ms() - c0, wall, bench::g_peak_heap.load() - base);
  }
  void add(const std::string& name, double cpu, double wall, std::int64_t heap) {
    out_[name] = {{"cpu_ms", cpu}, {"wall_ms", wall}, {"heap_bytes", heap}};
  }
  [[nodiscard]] const ordered_json& json() const { return out_; }

 private:
  ordered_json out_ = ordered_json::object();
};

// normalize() for a polygon that is already simple with integer (or dyadic)
// coordinates: the same grid, rings and circle, without the repair.
Shape prepared(const Polygon& input) {
  double x0 = input.outer[0].x, y0 = input.outer[0].y, x1 = x0, y1 = y0;
  for (std::size_t k = 0; k < input.boundary_count(); ++k)
    for (const Point& p : input.boundary(k)) {
      x0 = std::min(x0, p.x), x1 = std::max(x1, p.x);
      y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
    }
  Shape s;
  s.grid = grid_for_bounds(x0, y0, x1, y1);
  IPolygon ip = to_grid(s.grid, input);
  using exact::orient;
  auto clean = [&](IRing& r, bool ccw) {
    IRing out;
    for (const IPoint& p : r) {
      while (out.size() >= 2 && orient(out[out.size() - 2], out.back(), p) == 0) out.pop_back();
      if (out.empty() || !(out.back() == p)) out.push_back(p);
    }
    while (out.size() >= 3) {
      const std::size_t n = out.size();
      if (out.back() == out.front() || orient(out[n - 2], out[n - 1], out[0]) == 0) out.pop_back();
      else if (orient(out[n - 1], out[0], out[1]) == 0) out.erase(out.begin());
      else break;
    }
    std::int64_t area2 = 0;
    for (std::size_t i = 0; i < out.size(); ++i) {
      const IPoint& a = out[i];
      const IPoint& b = out[(i + 1) % out.size()];
      area2 += a.x * b.y - b.x * a.y;
    }
    if ((area2 > 0) != ccw) std::reverse(out.begin(), out.end());
    std::rotate(out.begin(), std::min_element(out.begin(), out.end(), [](const IPoint& a, const IPoint& b) {
                  return a.x < b.x || (a.x == b.x && a.y < b.y);
                }), out.end());
    r = std::move(out);
  };
  clean(ip.outer, true);
  for (IRing& h : ip.holes) clean(h, false);
  std::sort(ip.holes.begin(), ip.holes.end(),
            [](const IRing& a, const IRing& b) { return std::tie(a[0].x, a[0].y) < std::tie(b[0].x, b[0].y); });
  s.polygon = from_grid(s.grid, ip);
  for (std::size_t k = 0; k < input.boundary_count(); ++k)
    for (const Point& p : input.boundary(k))
      if (!(from_grid(s.grid, to_grid(s.grid, p)) == p)) throw std::runtime_error("input is not on its grid");
  s.mec = min_enclosing_circle(s.polygon);
  s.diameter = 2 * s.mec.radius;
  return s;
}

bool same_shape(const Shape& a, const Shape& b) {
  return a.polygon.outer == b.polygon.outer && a.polygon.holes == b.polygon.holes &&
         a.grid.scale == b.grid.scale && a.grid.origin_x == b.grid.origin_x && a.grid.origin_y == b.grid.origin_y &&
         a.diameter == b.diameter;
}

// A binary PGM, foreground white on black.
void write_pgm(const std::string& path, const Image& im) {
  std::ofstream out(path, std::ios::binary);
  out << "P5\n" << im.width << " " << im.height << "\n255\n";
  for (const std::uint8_t v : im.foreground) out.put(static_cast<char>(v ? 255 : 0));
  if (!out) throw std::runtime_error("cannot write " + path);
}

long peak_rss_kb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss;
}

int usage() {
  std::fprintf(stderr,
               "usage: scale_bench FAMILY N [--seed S] [--normalize] [--verify] [--tau T] [--write FILE [--only-write]]\n");
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) return usage();
  const std::string family = argv[1];
  const int n = std::atoi(argv[2]);
  unsigned seed = 2024;
  bool use_normalize = false, verify = false, only_write = false;
  double tau = DecomposeOptions{}.tau;
  std::string write_to;
  for (int i = 3; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--seed" && i + 1 < argc) seed = static_cast<unsigned>(std::atol(argv[++i]));
    else if (a == "--normalize") use_normalize = true;
    else if (a == "--verify") verify = true;
    else if (a == "--tau" && i + 1 < argc) tau = std::atof(argv[++i]);
    else if (a == "--write" && i + 1 < argc) write_to = argv[++i];
    else if (a == "--only-write") only_write = true;
    else return usage();
  }
  if (n < 4) return usage();
  try {
    if (family == "mask") {
      if (write_to.empty()) return usage();
      write_pgm(write_to, bench::noisy_blob(n, seed, true));
      return 0;
    }
    if (family == "ring" && !use_normalize && !only_write) {
      std::fprintf(stderr, "scale_bench: ring crosses itself and needs --normalize\n");
      return 2;
    }
    Stages stages;
    Polygon input;
    stages.run("generate", [&] { input = bench::scale_shape(family, n, seed); });
    if (input.outer.empty()) return usage();
    if (!write_to.empty()) save(write_to, {input});
    if (only_write) return 0;
    Shape shape;
    stages.run("normalize", [&] { shape = use_normalize ? normalize(input) : prepared(input); });
    if (verify && !same_shape(shape, use_normalize ? prepared(input) : normalize(input))) {
      std::fprintf(stderr, "scale_bench: the prepared shape differs from normalize()'s\n");
      return 1;
    }
    // Section 4: the medial axis once, the bridges at each sample, then the
    // pockets, their hierarchy and concavity.
    const FeatureOptions feature_options;
    const std::vector<double> alphas = alpha_samples(feature_options);
    MedialAxisPtr axis;
    stages.run("medial", [&] { axis = medial_axis(shape); });
    std::vector<std::vector<AlphaBridge>> bridge_sets;
    stages.run("bridges", [&] {
      for (double a : alphas) bridge_sets.push_back(bridges(*axis, a));
    });
    axis.reset();
    FeatureSet features;
    stages.run("features", [&] { features = pocket_hierarchy(shape, alphas, bridge_sets).features; });
    std::size_t bridge_count = 0;
    for (const auto& b : bridge_sets) bridge_count += b.size();
    bridge_sets.clear();
    bridge_sets.shrink_to_fit();

    // Section 5, first the pieces of candidate_cuts() one by one (decompose()
    // computes them again, as it does in the tool).
    SimplifiedPolygon simplified;
    stages.run("simplify", [&] { simplified = simplified_polygon(shape, features); });
    std::vector<VertexPair> pairs;
    stages.run("cdt", [&] { pairs = cdt_diagonals(shape, simplified); });
    std::vector<char> proper;
    stages.run("proper", [&] { proper = proper_diagonals(shape, pairs); });
    pairs.clear();
    pairs.shrink_to_fit();

    DecomposeOptions options;
    options.tau = tau;
    detail::DecomposeClock clock;
    Decomposition d;
    const std::int64_t base = bench::reset_heap_peak();
    d = detail::decompose_timed(shape, features, options, &clock);
    const std::int64_t decompose_heap = bench::g_peak_heap.load() - base;
    const std::pair<const char*, detail::StageTime> steps[] = {
        {"candidates", clock.candidates}, {"rejection", clock.rejection}, {"cut_sets", clock.cut_problem},
        {"selection", clock.selection},   {"fallback", clock.leftovers},   {"split", clock.split}};
    for (const auto& [name, t] : steps) stages.add(name, t.cpu, t.wall, decompose_heap);

    // The default preset's cut rule (natural) on the same features.
    std::vector<Cut> parts;
    PartCutStats part_stats;
    stages.run("part_cuts", [&] { parts = part_cuts(shape, features, preset_options(Preset::Natural).decompose.parts, &part_stats); });

    std::string problem;
    stages.run("check", [&] { problem = check(shape, features, d, options); });
    if (!problem.empty()) {
      std::fprintf(stderr, "scale_bench: check failed: %s\n", problem.c_str());
      return 1;
    }
    stages.run("write", [&] {
      Options o;
      o.decompose = options;
      const std::string json = decomposition_json(family, shape, features, o, d, Timings{});
      std::ofstream("/dev/null") << json;
    });

    ordered_json j;
    j["family"] = family;
    j["n"] = n;
    j["seed"] = seed;
    j["tau"] = tau;
    j["vertices"] = shape.polygon.vertex_count();
    j["holes"] = shape.polygon.holes.size();
    j["bridges"] = bridge_count;
    j["features"] = features.minima.size();
    j["candidates"] = d.stats.candidates;
    j["cut_sets"] = d.stats.cut_sets;
    j["conflicts"] = d.stats.conflicts;
    j["cuts"] = d.cuts.size();
    j["steiner"] = d.stats.steiner;
    j["backups"] = d.stats.backups;
    j["components"] = d.components.size();
    j["part_cuts"] = parts.size();
    j["part_cut_candidates"] = part_stats.candidates;
    j["stages"] = stages.json();
    j["peak_rss_kb"] = peak_rss_kb();
    std::printf("%s\n", j.dump().c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "scale_bench: %s\n", e.what());
    return 1;
  }
  return 0;
}
