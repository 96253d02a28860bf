// Tracing a binary image along pixel edges (crack following). Foreground is
// 8-connected, background 4-connected; see docs/algorithm.md §Tracing for the rule at
// diagonal pinches that keeps every polygon simple with its area exact.
#include <algorithm>
#include <bit>
#include <cstring>
#include <cstdint>
#include <numeric>
#include <string>
#include <vector>

#include "alphadecomp/errors.hpp"
#include "alphadecomp/geometry.hpp"
#include "alphadecomp/trace.hpp"

namespace alphadecomp {
namespace {

// Directions: 0 = +x, 1 = +y, 2 = -x, 3 = -y (y up). A left turn is +1.
constexpr int kDx[4] = {1, 0, -1, 0};
constexpr int kDy[4] = {0, 1, 0, -1};
// Lower-left corner of the pixel in quadrant q around a corner (x, y):
// q = 0 NE, 1 NW, 2 SW, 3 SE. Travelling in direction d, the pixel ahead on the
// left is quadrant d and the pixel ahead on the right is quadrant d + 3.
constexpr int kQx[4] = {0, -1, -1, 0};
constexpr int kQy[4] = {0, 0, -1, -1};

// Size of the neck at a diagonal pinch, in pixels. Dyadic, so every vertex is
// exact in double and on the normalisation grid; small enough that the
// changes at the four corners of one pixel never meet (each stays within 2 eps).
constexpr double kNeck = 1.0 / 16.0;

struct Run {
  int y = 0;   // pixel row, y up
  int x0 = 0;  // first and last pixel column, inclusive
  int x1 = 0;
};

constexpr std::uint8_t kForeground = 1;
constexpr std::uint8_t kWestDone = 2;
constexpr std::uint8_t kEastDone = 4;

// The image with a one-pixel background frame, stored y up, so the tracer
// never tests bounds. Each cell also records which of its vertical sides the
// tracer has followed, which saves a second image-sized buffer.
class Raster {
 public:
  // Eight spare bytes let the run scanner read whole words past the frame.
  static constexpr std::size_t kSlack = 8;

  explicit Raster(const Image& image)
      : width_(image.width), height_(image.height), stride_(image.width + 2),
        cells_(static_cast<std::size_t>(image.width + 2) * static_cast<std::size_t>(image.height + 2) + kSlack, 0) {
    const auto w = static_cast<std::size_t>(width_);
    for (int row = 0; row < height_; ++row) {
      const std::uint8_t* src = image.foreground.data() + static_cast<std::size_t>(row) * w;
      std::uint8_t* dst = cells_.data() + index(0, height_ - 1 - row);
      for (std::size_t i = 0; i < w; ++i) dst[i] = src[i] != 0 ? kForeground : 0;
    }
  }
  [[nodiscard]] int width() const { return width_; }
  [[nodiscard]] int height() const { return height_; }
  [[nodiscard]] std::size_t index(int x, int y) const {
    return static_cast<std::size_t>(y + 1) * static_cast<std::size_t>(stride_) + static_cast<std::size_t>(x + 1);
  }
  [[nodiscard]] bool at(int x, int y) const { return (cells_[index(x, y)] & kForeground) != 0; }
  [[nodiscard]] bool has(int x, int y, std::uint8_t flag) const { return (cells_[index(x, y)] & flag) != 0; }
  void set(int x, int y, std::uint8_t flag) { cells_[index(x, y)] |= flag; }
  // Row y from column 0; valid up to column width (the frame) plus kSlack bytes.
  [[nodiscard]] const std::uint8_t* row(int y) const { return cells_.data() + index(0, y); }

 private:
  int width_;
  int height_;
  int stride_;
  std::vector<std::uint8_t> cells_;
};

std::uint64_t load_word(const std::uint8_t* p) {
  std::uint64_t w = 0;
  std::memcpy(&w, p, sizeof w);
  return w;
}

// Word-at-a-time search for the next foreground cell before `end` (or end):
// silhouettes are mostly long runs, and testing bytes one by one dominated.
int next_foreground(const std::uint8_t* cells, int x, int end) {
  if constexpr (std::endian::native == std::endian::little) {
    while (x < end) {
      const std::uint64_t w = load_word(cells + x);
      if (w != 0) return std::min(end, x + std::countr_zero(w) / 8);
      x += 8;
    }
    return end;
  } else {
    while (x < end && cells[x] == 0) ++x;
    return x;
  }
}

// The next background cell; the frame guarantees one at column width. Cells
// hold only 0 or 1 before tracing, so XOR with all-ones marks background bytes.
int next_background(const std::uint8_t* cells, int x) {
  if constexpr (std::endian::native == std::endian::little) {
    constexpr std::uint64_t kOnes = 0x0101010101010101ULL;
    while (true) {
      const std::uint64_t w = load_word(cells + x) ^ kOnes;
      if (w != 0) return x + std::countr_zero(w) / 8;
      x += 8;
    }
  } else {
    while (cells[x] != 0) ++x;
    return x;
  }
}

// 8-connected components as unions of horizontal runs. Components are
// numbered in the order of their first pixel in row-major order, top row first.
struct Components {
  std::vector<Run> runs;
  std::vector<int> run_component;
  std::vector<std::size_t> pixels;  // per component
};

int find_root(std::vector<int>& parent, int i) {
  while (parent[static_cast<std::size_t>(i)] != i) {
    parent[static_cast<std::size_t>(i)] = parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(i)])];
    i = parent[static_cast<std::size_t>(i)];
  }
  return i;
}

void unite(std::vector<int>& parent, int a, int b) {
  a = find_root(parent, a);
  b = find_root(parent, b);
  if (a != b) parent[static_cast<std::size_t>(std::max(a, b))] = std::min(a, b);
}

// Runs in scan order: top row first, left to right.
std::vector<std::size_t> collect_runs(const Raster& raster, std::vector<Run>& runs) {
  std::vector<std::size_t> row_start;
  row_start.reserve(static_cast<std::size_t>(raster.height()) + 1);
  for (int y = raster.height() - 1; y >= 0; --y) {
    row_start.push_back(runs.size());
    const std::uint8_t* cells = raster.row(y);
    int x = next_foreground(cells, 0, raster.width());
    while (x < raster.width()) {
      const int end = next_background(cells, x);
      runs.push_back({y, x, end - 1});
      x = next_foreground(cells, end, raster.width());
    }
  }
  row_start.push_back(runs.size());
  return row_start;
}

Components label_components(const Raster& raster) {
  Components c;
  const std::vector<std::size_t> row_start = collect_runs(raster, c.runs);
  std::vector<int> parent(c.runs.size());
  std::iota(parent.begin(), parent.end(), 0);
  // Runs of consecutive rows touch (8-connected) when their column ranges,
  // widened by one, overlap.
  for (std::size_t r = 1; r + 1 < row_start.size(); ++r) {
    std::size_t a = row_start[r - 1];
    std::size_t b = row_start[r];
    const std::size_t a_end = row_start[r];
    const std::size_t b_end = row_start[r + 1];
    while (a < a_end && b < b_end) {
      const Run& above = c.runs[a];
      const Run& below = c.runs[b];
      if (above.x0 <= below.x1 + 1 && below.x0 <= above.x1 + 1) {
        unite(parent, static_cast<int>(a), static_cast<int>(b));
      }
      if (above.x1 < below.x1) {
        ++a;
      } else {
        ++b;
      }
    }
  }
  c.run_component.assign(c.runs.size(), -1);
  std::vector<int> root_component(c.runs.size(), -1);
  for (std::size_t i = 0; i < c.runs.size(); ++i) {
    const auto root = static_cast<std::size_t>(find_root(parent, static_cast<int>(i)));
    if (root_component[root] < 0) {
      root_component[root] = static_cast<int>(c.pixels.size());
      c.pixels.push_back(0);
    }
    const int k = root_component[root];
    c.run_component[i] = k;
    c.pixels[static_cast<std::size_t>(k)] += static_cast<std::size_t>(c.runs[i].x1 - c.runs[i].x0 + 1);
  }
  return c;
}

// The pinch vertices lie on a 1/32 grid; normalize() keeps them exactly
// when the extent times 32 fits its 2^27-unit grid.
constexpr int kMaxSide = 1 << (kGridBits - 5);

void check_image(const Image& image) {
  if (image.width > kMaxSide || image.height > kMaxSide) {
    throw InputError("image is larger than " + std::to_string(kMaxSide) + " pixels on a side");
  }
  if (image.width < 0 || image.height < 0 ||
      image.foreground.size() != static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height)) {
    throw InputError("image size " + std::to_string(image.width) + "x" + std::to_string(image.height) +
                     " does not match its " + std::to_string(image.foreground.size()) + " pixels");
  }
}

// Follows one boundary cycle, foreground on the left, emitting a vertex only
// where the direction changes, so each straight run is one edge.
class CycleTracer {
 public:
  // Throws LimitError once more than `max_vertices` vertices were emitted in
  // all, before a hostile image (a checkerboard) fills memory with rings.
  CycleTracer(Raster& raster, std::size_t max_vertices) : raster_(raster), max_vertices_(max_vertices) {}

  [[nodiscard]] bool west_done(int x, int y) const { return raster_.has(x, y, kWestDone); }
  [[nodiscard]] bool east_done(int x, int y) const { return raster_.has(x, y, kEastDone); }

  // The cycle through the west side of pixel (x, y) (travelling down) or its
  // east side (travelling up).
  Ring trace_from(int x, int y, bool west) {
    const int start_d = west ? 3 : 1;
    const int sx = west ? x : x + 1;
    const int sy = west ? y + 1 : y;
    Ring ring;
    mark(sx, sy, start_d);
    int cx = sx + kDx[start_d];
    int cy = sy + kDy[start_d];
    int d = start_d;
    while (true) {
      const bool ahead_left = raster_.at(cx + kQx[d], cy + kQy[d]);
      const bool ahead_right = raster_.at(cx + kQx[(d + 3) & 3], cy + kQy[(d + 3) & 3]);
      // Turning right whenever the pixel ahead on the right is foreground is
      // what makes diagonal neighbours one (8-connected) component.
      const int next = ahead_right ? (d + 3) & 3 : ahead_left ? d : (d + 1) & 3;
      if (next != d) {
        emit(ring, cx, cy, d, next, ahead_right && !ahead_left);
        if (emitted_ + ring.size() > max_vertices_)
          throw LimitError("too many vertices in the traced image", "max-vertices", max_vertices_);
      }
      if (cx == sx && cy == sy && next == start_d) break;
      mark(cx, cy, next);
      cx += kDx[next];
      cy += kDy[next];
      d = next;
    }
    emitted_ += ring.size();
    return ring;
  }

 private:
  // Only vertical edges are recorded: every cycle has one, and the search
  // for unvisited cycles starts from run ends, which are vertical edges.
  void mark(int x, int y, int d) {
    if (d == 1) raster_.set(x - 1, y, kEastDone);
    if (d == 3) raster_.set(x, y - 1, kWestDone);
  }

  // At a pinch corner c the boundary passes twice, once turning right from
  // +x or +y ("first pass") and once from -x or -y ("second pass"). The first
  // pass cuts the corner of the background pixel it wraps, adding the
  // triangle c, c - e*u, c + e*v (area e^2/2) as a neck; the second runs on
  // past c by e/2 and then cuts the foreground pixel ahead back to c + 2e*v,
  // removing e^2/2. The neck keeps the passes e/(2*sqrt 2) apart and the
  // area is unchanged.
  static void emit(Ring& ring, int x, int y, int d, int next, bool pinch) {
    const double cx = x;
    const double cy = y;
    if (!pinch) {
      ring.push_back({cx, cy});
    } else if (d == 0 || d == 1) {
      ring.push_back({cx - kNeck * kDx[d], cy - kNeck * kDy[d]});
      ring.push_back({cx + kNeck * kDx[next], cy + kNeck * kDy[next]});
    } else {
      ring.push_back({cx + kNeck / 2 * kDx[d], cy + kNeck / 2 * kDy[d]});
      ring.push_back({cx + 2 * kNeck * kDx[next], cy + 2 * kNeck * kDy[next]});
    }
  }

  Raster& raster_;
  std::size_t max_vertices_;
  std::size_t emitted_ = 0;
};

bool lexicographically_less(const Ring& a, const Ring& b) {
  const Point& p = a.front();
  const Point& q = b.front();
  return p.x < q.x || (p.x == q.x && p.y < q.y);
}

// Traces the boundaries of the wanted components (wanted[k] is the slot in
// the result, or -1), in scan order of their run ends, so output is
// deterministic.
std::vector<Polygon> trace_components(Raster& raster, const Components& comps, const std::vector<int>& wanted,
                                      std::size_t slots, std::size_t max_vertices) {
  std::vector<Polygon> out(slots);
  CycleTracer tracer(raster, max_vertices);
  auto take = [&](Ring ring, int slot) {
    canonical_start(ring);
    Polygon& p = out[static_cast<std::size_t>(slot)];
    if (signed_area(ring) > 0) {
      if (!p.outer.empty()) throw GeometryError("traced component has two outer boundaries");
      p.outer = std::move(ring);
    } else {
      p.holes.push_back(std::move(ring));
    }
  };
  for (std::size_t i = 0; i < comps.runs.size(); ++i) {
    const int slot = wanted[static_cast<std::size_t>(comps.run_component[i])];
    if (slot < 0) continue;
    const Run& run = comps.runs[i];
    if (!tracer.west_done(run.x0, run.y)) take(tracer.trace_from(run.x0, run.y, true), slot);
    if (!tracer.east_done(run.x1, run.y)) take(tracer.trace_from(run.x1, run.y, false), slot);
  }
  for (Polygon& p : out) std::sort(p.holes.begin(), p.holes.end(), lexicographically_less);
  return out;
}

// Component indices, largest first; equal sizes keep scan order.
std::vector<int> by_size(const Components& comps) {
  std::vector<int> order(comps.pixels.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    return comps.pixels[static_cast<std::size_t>(a)] > comps.pixels[static_cast<std::size_t>(b)];
  });
  return order;
}

}  // namespace

std::vector<Polygon> trace_all(const Image& image, std::size_t max_vertices) {
  check_image(image);
  Raster raster(image);
  const Components comps = label_components(raster);
  if (comps.pixels.empty()) throw InputError("no foreground");
  const std::vector<int> order = by_size(comps);
  std::vector<int> wanted(order.size());
  for (std::size_t slot = 0; slot < order.size(); ++slot) wanted[static_cast<std::size_t>(order[slot])] = static_cast<int>(slot);
  return trace_components(raster, comps, wanted, order.size(), max_vertices);
}

Polygon trace(const Image& image, std::size_t& components_left_out, std::size_t& pixels_left_out,
              std::size_t max_vertices) {
  check_image(image);
  Raster raster(image);
  const Components comps = label_components(raster);
  if (comps.pixels.empty()) throw InputError("no foreground");
  std::vector<int> wanted(comps.pixels.size(), -1);
  const int largest = by_size(comps).front();
  wanted[static_cast<std::size_t>(largest)] = 0;
  components_left_out = comps.pixels.size() - 1;
  pixels_left_out = std::accumulate(comps.pixels.begin(), comps.pixels.end(), std::size_t{0}) -
                    comps.pixels[static_cast<std::size_t>(largest)];
  return std::move(trace_components(raster, comps, wanted, 1, max_vertices).front());
}

Polygon trace(const Image& image, std::size_t max_vertices) {
  std::size_t components = 0, pixels = 0;
  return trace(image, components, pixels, max_vertices);
}

std::size_t largest_component_pixels(const Image& image) {
  check_image(image);
  const Components comps = label_components(Raster(image));
  return comps.pixels.empty() ? 0 : *std::max_element(comps.pixels.begin(), comps.pixels.end());
}

}  // namespace alphadecomp
