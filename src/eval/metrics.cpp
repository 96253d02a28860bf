// The per-shape stages of the evaluation. Each follows gt_eval.py step by
// step (the same formulas in the same order of operations where a tie or a
// boundary case could depend on rounding), so that both give the same figures.
#include <algorithm>
#include <array>
#include <limits>
#include <cmath>
#include <map>
#include <numeric>

#include "eval/eval.hpp"
#include "geometry/exact.hpp"

namespace alphadecomp {

namespace {

__extension__ typedef unsigned __int128 u128;

// numpy.random.SeedSequence(seed).generate_state(4, uint64): the 256 bits
// that seed PCG64 (numpy/random/bit_generator.pyx).
std::array<std::uint64_t, 4> seed_sequence_state(std::uint64_t seed) {
  constexpr std::uint32_t kInitA = 0x43b0d7e5, kMultA = 0x931e8875, kInitB = 0x8b51f9dd, kMultB = 0x58f38ded;
  constexpr std::uint32_t kMixL = 0xca01f9dd, kMixR = 0x4973f715;
  constexpr int kShift = 16;
  std::vector<std::uint32_t> entropy{static_cast<std::uint32_t>(seed)};
  if (seed >> 32) entropy.push_back(static_cast<std::uint32_t>(seed >> 32));
  std::uint32_t hash = kInitA;
  auto hashmix = [&hash](std::uint32_t v) {
    v ^= hash;
    hash *= kMultA;
    v *= hash;
    v ^= v >> kShift;
    return v;
  };
  auto mix = [](std::uint32_t x, std::uint32_t y) {
    std::uint32_t r = kMixL * x - kMixR * y;
    r ^= r >> kShift;
    return r;
  };
  std::array<std::uint32_t, 4> pool{};
  for (std::size_t i = 0; i < pool.size(); ++i) pool[i] = hashmix(i < entropy.size() ? entropy[i] : 0);
  for (std::size_t s = 0; s < pool.size(); ++s)
    for (std::size_t d = 0; d < pool.size(); ++d)
      if (s != d) pool[d] = mix(pool[d], hashmix(pool[s]));
  for (std::size_t s = pool.size(); s < entropy.size(); ++s)
    for (std::size_t d = 0; d < pool.size(); ++d) pool[d] = mix(pool[d], hashmix(entropy[s]));
  std::uint32_t hash_b = kInitB;
  std::array<std::uint32_t, 8> words{};
  for (std::size_t i = 0; i < words.size(); ++i) {
    std::uint32_t v = pool[i % pool.size()];
    v ^= hash_b;
    hash_b *= kMultB;
    v *= hash_b;
    v ^= v >> kShift;
    words[i] = v;
  }
  std::array<std::uint64_t, 4> out{};
  for (std::size_t k = 0; k < out.size(); ++k) out[k] = words[2 * k] | (std::uint64_t{words[2 * k + 1]} << 32);
  return out;
}

// numpy's Generator(PCG64(seed)): the XSL-RR 128/64 generator, 32-bit draws
// taken low half first, and Lemire's bounded integers as in
// numpy/random/src/distributions/distributions.c.
class NumpyGenerator {
 public:
  explicit NumpyGenerator(std::uint64_t seed) {
    const auto s = seed_sequence_state(seed);
    const u128 init = (u128{s[0]} << 64) | s[1];
    const u128 seq = (u128{s[2]} << 64) | s[3];
    inc_ = (seq << 1) | 1;
    step();
    state_ += init;
    step();
  }
  std::uint64_t next64() {
    step();
    const auto hi = static_cast<std::uint64_t>(state_ >> 64), lo = static_cast<std::uint64_t>(state_);
    const auto rot = static_cast<unsigned>(state_ >> 122);
    const std::uint64_t x = hi ^ lo;
    return (x >> rot) | (x << ((64 - rot) & 63));
  }
  std::uint32_t next32() {
    if (has32_) {
      has32_ = false;
      return high_;
    }
    const std::uint64_t v = next64();
    has32_ = true;
    high_ = static_cast<std::uint32_t>(v >> 32);
    return static_cast<std::uint32_t>(v);
  }
  // integers(low, high) for a range of fewer than 2^32 - 1 values.
  std::int64_t integer(std::int64_t low, std::int64_t high) {
    const auto rng = static_cast<std::uint32_t>(high - low - 1);
    if (rng == 0) return low;
    const std::uint32_t excl = rng + 1;
    std::uint64_t m = std::uint64_t{next32()} * excl;
    auto left = static_cast<std::uint32_t>(m);
    if (left < excl) {
      const std::uint32_t threshold = (UINT32_MAX - rng) % excl;
      while (left < threshold) {
        m = std::uint64_t{next32()} * excl;
        left = static_cast<std::uint32_t>(m);
      }
    }
    return low + static_cast<std::int64_t>(m >> 32);
  }

 private:
  void step() {
    static const u128 kMult = (u128{0x2360ED051FC65DA4ULL} << 64) | 0x4385DF649FCCF645ULL;
    state_ = state_ * kMult + inc_;
  }
  u128 state_ = 0, inc_ = 0;
  bool has32_ = false;
  std::uint32_t high_ = 0;
};

// Summed as numpy sums it (the two dot products apart, then subtracted), not
// as the shoelace's usual cross products: area_ratio is compared with
// gt_eval's to 1e-6, and the order of operations moves its last bits.
double ring_area(const Ring& r) {
  // numpy: 0.5 * |x . roll(y, -1) - y . roll(x, -1)|
  double a = 0, b = 0;
  for (std::size_t i = 0; i < r.size(); ++i) {
    const Point& p = r[i];
    const Point& q = r[(i + 1) % r.size()];
    a += p.x * q.y;
    b += p.y * q.x;
  }
  return 0.5 * std::abs(a - b);
}

// Even-odd point in ring, with gt_eval's crossing formula.
bool inside_ring(Point p, const Ring& r) {
  bool in = false;
  for (std::size_t i = 0; i < r.size(); ++i) {
    const Point& a = r[i];
    const Point& b = r[(i + 1) % r.size()];
    if (exact::crosses_ray(a, b, p)) in = !in;
  }
  return in;
}

// Where a triangle's centroid lies in no component (a sliver at a cut), it
// goes to the nearest one by distance to the boundary, as gt_eval assigns it;
// the tiny floor on l2 keeps a repeated vertex from dividing by zero.
double distance_to_ring(Point p, const Ring& r) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < r.size(); ++i) {
    const Point& a = r[i];
    const Point& b = r[(i + 1) % r.size()];
    const double abx = b.x - a.x, aby = b.y - a.y;
    const double l2 = std::max(abx * abx + aby * aby, 1e-300);
    const double t = std::clamp(((p.x - a.x) * abx + (p.y - a.y) * aby) / l2, 0.0, 1.0);
    const double dx = p.x - (a.x + t * abx), dy = p.y - (a.y + t * aby);
    best = std::min(best, std::sqrt(dx * dx + dy * dy));
  }
  return best;
}

// A candidate ring as gt_eval reads it: a repeated closing point dropped.
Ring open_ring(const Ring& r) {
  Ring out = r;
  if (out.size() > 1 && out.front() == out.back()) out.pop_back();
  return out;
}

// numpy's median: the mean of the two middle values for an even count.
double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  if (n == 0) return 0;
  return n % 2 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2;
}

// The sums over the contingency table of two partitions that the metrics need.
class Contingency {
 public:
  PartitionScores score(const std::vector<int>& a, const std::vector<int>& b, const std::vector<double>& w) {
    const int ka = region_count(a), kb = region_count(b);
    row_.assign(static_cast<std::size_t>(ka), 0.0);
    col_.assign(static_cast<std::size_t>(kb), 0.0);
    cells_.clear();
    for (std::size_t t = 0; t < a.size(); ++t) {
      row_[static_cast<std::size_t>(a[t])] += w[t];
      col_[static_cast<std::size_t>(b[t])] += w[t];
      cells_.push_back({static_cast<std::int64_t>(a[t]) * kb + b[t], w[t]});
    }
    std::sort(cells_.begin(), cells_.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
    double sa = 0, sb = 0, n2 = 0, n2a = 0, n2b = 0, n2max = 0;
    for (double v : row_) sa += v * v;
    for (double v : col_) sb += v * v;
    for (std::size_t s = 0; s < cells_.size();) {
      std::size_t e = s;
      double n = 0;
      for (; e < cells_.size() && cells_[e].first == cells_[s].first; ++e) n += cells_[e].second;
      const double ai = row_[static_cast<std::size_t>(cells_[s].first / kb)];
      const double bj = col_[static_cast<std::size_t>(cells_[s].first % kb)];
      const double ia = ai > 0 ? 1 / ai : 0, ib = bj > 0 ? 1 / bj : 0;
      n2 += n * n;
      n2a += n * n * ia;
      n2b += n * n * ib;
      n2max += n * n * std::max(ia, ib);
      s = e;
    }
    auto clip = [](double v) { return std::clamp(v, 0.0, 1.0); };
    return {clip(1 - sa - sb + 2 * n2), clip(std::min(1 - n2a, 1 - n2b)), clip(1 - n2max)};
  }

 private:
  std::vector<double> row_, col_;
  std::vector<std::pair<std::int64_t, double>> cells_;
};

}  // namespace

std::vector<TriangleEdge> triangle_adjacency(const std::vector<Point>& points, const std::vector<Triangle>& triangles) {
  // Vertices matched by coordinates: each gets the index of its first occurrence.
  std::vector<int> canon(points.size());
  std::map<std::pair<double, double>, int> seen;
  for (std::size_t i = 0; i < points.size(); ++i)
    canon[i] = seen.emplace(std::make_pair(points[i].x, points[i].y), static_cast<int>(i)).first->second;
  // Edge slot k of triangle t is number k*T + t, as in gt_eval; a stable sort
  // by edge keeps that order among the triangles on one edge.
  const std::size_t nt = triangles.size();
  const auto np = static_cast<std::int64_t>(points.size());
  std::vector<std::pair<std::int64_t, int>> edges;
  for (int k = 0; k < 3; ++k)
    for (std::size_t t = 0; t < nt; ++t) {
      int u = canon[static_cast<std::size_t>(triangles[t].p[k])];
      int v = canon[static_cast<std::size_t>(triangles[t].p[(k + 1) % 3])];
      if (u == v) continue;
      if (u > v) std::swap(u, v);
      edges.push_back({u * (np + 1) + v, static_cast<int>(t)});
    }
  std::stable_sort(edges.begin(), edges.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
  std::vector<TriangleEdge> out;
  for (std::size_t i = 1; i < edges.size(); ++i)
    if (edges[i].first == edges[i - 1].first && edges[i].second != edges[i - 1].second)
      out.push_back({edges[i - 1].second, edges[i].second});
  return out;
}

std::vector<int> label_regions(const std::vector<std::int64_t>& labels, const std::vector<TriangleEdge>& adjacency) {
  const std::size_t n = labels.size();
  std::vector<int> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&parent](int x) {
    while (parent[static_cast<std::size_t>(x)] != x) {
      parent[static_cast<std::size_t>(x)] = parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(x)])];
      x = parent[static_cast<std::size_t>(x)];
    }
    return x;
  };
  for (const auto& [u, v] : adjacency) {
    if (u < 0 || v < 0 || static_cast<std::size_t>(u) >= n || static_cast<std::size_t>(v) >= n)
      throw InputError("triangle adjacency names a triangle out of range");
    if (labels[static_cast<std::size_t>(u)] != labels[static_cast<std::size_t>(v)]) continue;
    const int a = find(u), b = find(v);
    // The root is the region's smallest triangle, so ids follow first appearance.
    if (a != b) parent[static_cast<std::size_t>(std::max(a, b))] = std::min(a, b);
  }
  std::vector<int> id(n, -1), out(n);
  int next = 0;
  for (std::size_t t = 0; t < n; ++t) {
    const auto r = static_cast<std::size_t>(find(static_cast<int>(t)));
    if (id[r] < 0) id[r] = next++;
    out[t] = id[r];
  }
  return out;
}

int region_count(const std::vector<int>& regions) {
  return regions.empty() ? 0 : *std::max_element(regions.begin(), regions.end()) + 1;
}

PartitionScores compare_partitions(const std::vector<int>& a, const std::vector<int>& b,
                                   const std::vector<double>& weight) {
  if (a.size() != b.size() || a.size() != weight.size()) throw InputError("partitions of different sizes");
  Contingency c;
  return c.score(a, b, weight);
}

// Parts of at least `fraction` of the area: the part count that tiny
// slivers, which no annotator draws, cannot inflate.
int big_parts(const std::vector<int>& parts, const std::vector<double>& weight, double fraction) {
  std::vector<double> area(static_cast<std::size_t>(region_count(parts)), 0.0);
  for (std::size_t t = 0; t < parts.size(); ++t) area[static_cast<std::size_t>(parts[t])] += weight[t];
  return static_cast<int>(std::count_if(area.begin(), area.end(), [fraction](double v) { return v >= fraction; }));
}

TriangleAssignment assign_triangles(const std::vector<Point>& centroids, const std::vector<double>& weight,
                                    double area, const std::vector<Polygon>& components) {
  std::vector<Polygon> comps;
  for (const Polygon& c : components) {
    Polygon p;
    p.outer = open_ring(c.outer);
    if (p.outer.size() < 3) continue;
    for (const Ring& h : c.holes) {
      Ring r = open_ring(h);
      if (r.size() >= 3) p.holes.push_back(std::move(r));
    }
    comps.push_back(std::move(p));
  }
  if (comps.empty()) throw InputError("no component with >= 3 vertices");
  TriangleAssignment out;
  out.components = static_cast<int>(comps.size());
  out.parts.assign(centroids.size(), 0);
  std::vector<char> hit(comps.size(), 0);
  for (std::size_t t = 0; t < centroids.size(); ++t) {
    const Point c = centroids[t];
    int first = -1, inside = 0;
    for (std::size_t k = 0; k < comps.size(); ++k) {
      bool in = inside_ring(c, comps[k].outer);
      for (const Ring& h : comps[k].holes) in = in && !inside_ring(c, h);
      if (!in) continue;
      if (first < 0) first = static_cast<int>(k);
      ++inside;
    }
    if (first < 0) {
      double best = std::numeric_limits<double>::infinity();
      for (std::size_t k = 0; k < comps.size(); ++k) {
        double d = distance_to_ring(c, comps[k].outer);
        for (const Ring& h : comps[k].holes) d = std::min(d, distance_to_ring(c, h));
        if (d < best || first < 0) {
          best = d;
          first = static_cast<int>(k);
        }
      }
      ++out.misses;
      out.miss_area += weight[t];
    }
    if (inside > 1) ++out.overlaps;
    out.parts[t] = first;
    hit[static_cast<std::size_t>(first)] = 1;
  }
  double cand = 0;
  for (const Polygon& p : comps) {
    double a = ring_area(p.outer);
    for (const Ring& h : p.holes) a -= ring_area(h);
    cand += a;
  }
  out.area_ratio = cand / area;
  out.parts_hit = static_cast<int>(std::count(hit.begin(), hit.end(), 1));
  return out;
}

AnnotatorPairs annotator_pairs(int annotators, int max_pairs, std::uint64_t seed) {
  AnnotatorPairs out;
  const auto n = static_cast<std::int64_t>(annotators);
  out.sampled = max_pairs > 0 && n * (n - 1) / 2 > max_pairs;
  if (!out.sampled) {
    for (int i = 0; i < annotators; ++i)
      for (int j = i + 1; j < annotators; ++j) out.pairs.push_back({i, j});
    return out;
  }
  NumpyGenerator rng(seed);
  std::vector<std::int64_t> first(static_cast<std::size_t>(max_pairs));
  for (auto& i : first) i = rng.integer(0, n);
  for (const std::int64_t i : first) {
    const std::int64_t j = (i + rng.integer(1, n)) % n;
    out.pairs.push_back({static_cast<int>(i), static_cast<int>(j)});
  }
  return out;
}

namespace {
void human_counts(const std::vector<std::vector<int>>& annotations, const std::vector<double>& weight,
                  std::vector<double>& counts, double& big_mean) {
  counts.clear();
  big_mean = 0;
  for (const auto& h : annotations) {
    counts.push_back(region_count(h));
    big_mean += big_parts(h, weight);
  }
  big_mean /= static_cast<double>(std::max<std::size_t>(1, annotations.size()));
}

double mean_of(const std::vector<double>& v) {
  return v.empty() ? 0 : std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
}
}  // namespace

ShapeFigures score_against(const std::vector<int>& parts, int n_parts, const std::vector<std::vector<int>>& annotations,
                           const std::vector<double>& weight) {
  ShapeFigures f;
  Contingency c;
  std::vector<double> counts;
  human_counts(annotations, weight, counts, f.human_parts_big);
  double abs_diff = 0;
  for (std::size_t k = 0; k < annotations.size(); ++k) {
    if (annotations[k].size() != parts.size()) throw InputError("partitions of different sizes");
    const PartitionScores s = c.score(parts, annotations[k], weight);
    f.ri += s.ri;
    f.gce += s.gce;
    f.lce += s.lce;
    abs_diff += std::abs(n_parts - counts[k]);
  }
  const auto n = static_cast<double>(std::max<std::size_t>(1, annotations.size()));
  f.ri /= n;
  f.gce /= n;
  f.lce /= n;
  f.parts = n_parts;
  f.human_parts = mean_of(counts);
  f.part_diff = n_parts - f.human_parts;
  f.abs_part_diff = abs_diff / n;
  f.human_parts_median = median(counts);
  f.parts_big = big_parts(parts, weight);
  return f;
}

ShapeFigures score_human(const std::vector<std::vector<int>>& annotations, const std::vector<double>& weight,
                         const AnnotatorPairs& pairs) {
  ShapeFigures f;
  Contingency c;
  std::vector<double> counts;
  human_counts(annotations, weight, counts, f.human_parts_big);
  double abs_diff = 0;
  for (const auto& [i, j] : pairs.pairs) {
    const PartitionScores s =
        c.score(annotations[static_cast<std::size_t>(i)], annotations[static_cast<std::size_t>(j)], weight);
    f.ri += s.ri;
    f.gce += s.gce;
    f.lce += s.lce;
    abs_diff += std::abs(counts[static_cast<std::size_t>(i)] - counts[static_cast<std::size_t>(j)]);
  }
  const auto n = static_cast<double>(std::max<std::size_t>(1, pairs.pairs.size()));
  f.ri /= n;
  f.gce /= n;
  f.lce /= n;
  f.human_parts = f.parts = mean_of(counts);
  f.part_diff = 0;
  f.abs_part_diff = abs_diff / n;
  f.human_parts_median = median(counts);
  f.parts_big = f.human_parts_big;
  return f;
}

std::string shape_class(const std::string& name) {
  // gt_eval: re.match(r"^(.*)-(\d+)$"); '.' does not match a newline.
  // '$' also matches before a final newline.
  const std::size_t end = !name.empty() && name.back() == '\n' ? name.size() - 1 : name.size();
  const auto dash = name.rfind('-', end == 0 ? 0 : end - 1);
  if (dash == std::string::npos || dash + 1 >= end) return "extra";
  for (std::size_t i = dash + 1; i < end; ++i)
    if (name[i] < '0' || name[i] > '9') return "extra";
  if (name.find('\n') < dash) return "extra";
  return name.substr(0, dash);
}

}  // namespace alphadecomp
