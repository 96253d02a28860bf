#include "geometry/edge_index.hpp"

#include <algorithm>

#include "geometry/exact.hpp"

namespace alphadecomp::detail {
namespace {

// Interleaves the low 32 bits of x and y.
std::uint64_t morton(std::uint64_t x, std::uint64_t y) {
  auto spread = [](std::uint64_t v) {
    v &= 0xffffffffULL;
    v = (v | (v << 16)) & 0x0000ffff0000ffffULL;
    v = (v | (v << 8)) & 0x00ff00ff00ff00ffULL;
    v = (v | (v << 4)) & 0x0f0f0f0f0f0f0f0fULL;
    v = (v | (v << 2)) & 0x3333333333333333ULL;
    v = (v | (v << 1)) & 0x5555555555555555ULL;
    return v;
  };
  return spread(x) | (spread(y) << 1);
}

constexpr int kLeafEdges = 8;

}  // namespace

int EdgeIndex::edge_below_left(const IPoint& q) const {
  using exact::i128;
  // An edge spanning x = q.x from lo to hi (lo.x < hi.x): its height at q.x is
  // num / den, and its slope rise / den.
  struct Height {
    i128 num, den, rise;
  };
  auto height = [&](const BoundaryEdge& e) {
    const IPoint& lo = e.a.x < e.b.x ? e.a : e.b;
    const IPoint& hi = e.a.x < e.b.x ? e.b : e.a;
    const i128 den = hi.x - lo.x, rise = hi.y - lo.y;
    return Height{static_cast<i128>(lo.y) * den + static_cast<i128>(q.x - lo.x) * rise, den, rise};
  };
  // Whether a lies above b just left of q.x: higher at q.x, or as high with
  // the smaller slope.
  auto above = [](const Height& a, const Height& b) {
    const i128 l = a.num * b.den, r = b.num * a.den;
    if (l != r) return l > r;
    return a.rise * b.den < b.rise * a.den;
  };
  auto same = [](const Height& a, const Height& b) {
    return a.num * b.den == b.num * a.den && a.rise * b.den == b.rise * a.den;
  };
  int best = -1;
  Height top{};
  double gap = INFINITY;  // q.y minus the best edge's height at q.x
  Nearest near(*this, q);
  int first = 0, count = 0;
  double d = 0;
  auto keep = [&](const Box& b) { return b.x0 < q.x && q.x <= b.x1 && b.y0 < q.y; };
  while (near.next(keep, first, count, d)) {
    // A leaf farther than the best edge's height below q holds no higher one.
    if (d > gap * (1 + 1e-9) + 1) break;
    for (int i = first; i < first + count; ++i) {
      const BoundaryEdge& e = edges_[static_cast<std::size_t>(i)];
      if (!(std::min(e.a.x, e.b.x) < q.x && q.x <= std::max(e.a.x, e.b.x))) continue;
      const Height h = height(e);
      if (h.num >= static_cast<i128>(q.y) * h.den) continue;  // not below q
      if (best >= 0) {
        if (same(h, top)) {
          if (e.a.x < e.b.x) best = i;
          continue;
        }
        if (!above(h, top)) continue;
      }
      best = i;
      top = h;
      gap = static_cast<double>(q.y) - static_cast<double>(h.num) / static_cast<double>(h.den);
    }
  }
  return best;
}

EdgeIndex::EdgeIndex(const Shape& shape) : EdgeIndex(to_grid(shape.grid, shape.polygon)) {}

EdgeIndex::EdgeIndex(const IPolygon& p) {
  for (std::size_t k = 0; k < 1 + p.holes.size(); ++k) {
    const IRing& r = k == 0 ? p.outer : p.holes[k - 1];
    for (std::size_t i = 0; i < r.size(); ++i)
      edges_.push_back({static_cast<int>(k), static_cast<int>(i), r[i], r[(i + 1) % r.size()]});
  }
  build();
}

EdgeIndex::EdgeIndex(std::vector<BoundaryEdge> edges) : edges_(std::move(edges)) { build(); }

void EdgeIndex::build() {
  if (edges_.empty()) return;
  // Leaves: runs of consecutive edges of one boundary.
  std::int64_t gx = edges_[0].a.x, gy = edges_[0].a.y;
  for (std::size_t i = 0; i < edges_.size();) {
    std::size_t j = i;
    Box b{edges_[i].a.x, edges_[i].a.y, edges_[i].a.x, edges_[i].a.y};
    while (j < edges_.size() && j - i < kLeafEdges && edges_[j].boundary == edges_[i].boundary) {
      for (const IPoint& q : {edges_[j].a, edges_[j].b}) {
        b.x0 = std::min(b.x0, q.x), b.y0 = std::min(b.y0, q.y);
        b.x1 = std::max(b.x1, q.x), b.y1 = std::max(b.y1, q.y);
      }
      ++j;
    }
    gx = std::min(gx, b.x0), gy = std::min(gy, b.y0);
    nodes_.push_back({b, static_cast<int>(i), static_cast<int>(j - i), -1, -1});
    i = j;
  }
  // Morton order of the leaf centres (on a grid coarse enough for 32 bits).
  std::int64_t extent = 1;
  for (const Node& n : nodes_) extent = std::max({extent, n.box.x1 - gx, n.box.y1 - gy});
  int shift = 0;
  while ((extent >> shift) >= (std::int64_t{1} << 31)) ++shift;
  std::vector<std::pair<std::uint64_t, int>> order;
  order.reserve(nodes_.size());
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    const Box& b = nodes_[i].box;
    const auto cx = static_cast<std::uint64_t>(((b.x0 + b.x1) / 2 - gx) >> shift);
    const auto cy = static_cast<std::uint64_t>(((b.y0 + b.y1) / 2 - gy) >> shift);
    order.emplace_back(morton(cx, cy), static_cast<int>(i));
  }
  std::sort(order.begin(), order.end());
  std::vector<int> level;
  level.reserve(order.size());
  for (const auto& [code, id] : order) level.push_back(id);
  // Pair neighbours level by level: the depth stays log2 of the leaf count.
  while (level.size() > 1) {
    std::vector<int> up;
    up.reserve((level.size() + 1) / 2);
    for (std::size_t i = 0; i + 1 < level.size(); i += 2) {
      const Box& l = nodes_[static_cast<std::size_t>(level[i])].box;
      const Box& r = nodes_[static_cast<std::size_t>(level[i + 1])].box;
      const Box b{std::min(l.x0, r.x0), std::min(l.y0, r.y0), std::max(l.x1, r.x1), std::max(l.y1, r.y1)};
      nodes_.push_back({b, 0, 0, level[i], level[i + 1]});
      up.push_back(static_cast<int>(nodes_.size() - 1));
    }
    if (level.size() % 2 == 1) up.push_back(level.back());
    level = std::move(up);
  }
  root_ = level.front();
}

}  // namespace alphadecomp::detail
