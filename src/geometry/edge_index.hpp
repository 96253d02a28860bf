// A bounding-volume tree over the edges of P on its grid, for the exact
// segment and nearest-edge questions of normalisation, Section 5 and its fallbacks (is a
// diagonal proper, which edges are nearest a vertex, does a cut meet an edge).
// Leaves hold runs of consecutive edges of one boundary, whose boxes stay
// small whatever the shape (a uniform grid fills up with the long edges of a
// star or a comb); the leaves are ordered along a Morton curve and paired up
// level by level. Built in O(n log n); a query visits the leaves whose boxes it
// reaches.
#pragma once
#include <algorithm>
#include <cmath>
#include <functional>
#include <cstdint>
#include <queue>
#include <utility>
#include <vector>

#include "alphadecomp/geometry.hpp"

namespace alphadecomp::detail {

struct BoundaryEdge {
  int boundary = 0;
  int index = 0;  // from vertex `index` to the next of its boundary
  IPoint a, b;
};

class EdgeIndex {
 public:
  explicit EdgeIndex(const IPolygon& p);
  explicit EdgeIndex(const Shape& shape);
  // Any segments; a leaf holds a run of consecutive ones with one `boundary`.
  explicit EdgeIndex(std::vector<BoundaryEdge> edges);

  // Every edge, boundary by boundary in order: an edge's id is its place here.
  [[nodiscard]] const std::vector<BoundaryEdge>& edges() const { return edges_; }

  // Calls f(id) for every edge that may meet the horizontal ray from q to
  // the right (all that do, and maybe others).
  template <class F>
  void along_ray(const IPoint& q, F&& f) const {
    if (nodes_.empty()) return;
    const IPoint far{std::max(q.x, nodes_[static_cast<std::size_t>(root_)].box.x1) + 1, q.y};
    any_near_segment(q, far, [&](int id) {
      f(id);
      return false;
    });
  }

  // The edge a ray straight down from just left of q meets first: of the
  // edges with x0 < q.x <= x1 that pass below q there, the highest; of
  // coincident ones, one directed towards +x (whose left side is above) when
  // there is one. -1 when no edge lies below. No edge may pass through q.
  // With the interior of every ring on its left, the region just left of q
  // lies on the left of the returned edge exactly when it is directed +x.
  // A nearest-first search: O(log n) for the edges near q, not the ray's length.
  [[nodiscard]] int edge_below_left(const IPoint& q) const;

  // Calls f(id) for every edge whose box the closed segment pq meets (and
  // maybe others), until f returns true; returns whether it did.
  template <class F>
  bool any_near_segment(const IPoint& p, const IPoint& q, F&& f) const {
    if (nodes_.empty()) return false;
    const Box s{std::min(p.x, q.x), std::min(p.y, q.y), std::max(p.x, q.x), std::max(p.y, q.y)};
    int stack[kMaxDepth];
    int top = 0;
    stack[top++] = root_;
    while (top > 0) {
      const Node& n = nodes_[static_cast<std::size_t>(stack[--top])];
      if (!n.box.meets(s) || !line_meets(p, q, n.box)) continue;
      if (n.count > 0) {
        for (int i = n.first; i < n.first + n.count; ++i)
          if (f(i)) return true;
        continue;
      }
      stack[top++] = n.right;
      stack[top++] = n.left;
    }
    return false;
  }

  // A node's box, closed, in grid units.
  struct Box {
    std::int64_t x0, y0, x1, y1;
    [[nodiscard]] bool meets(const Box& o) const { return x0 <= o.x1 && o.x0 <= x1 && y0 <= o.y1 && o.y0 <= y1; }
  };

  // The leaves in the order of their boxes' distance from p (in grid units),
  // nearest first, skipping every box (and all below it) for which keep(box)
  // is false. A cursor, so that a search can stop and go on as it likes.
  class Nearest {
   public:
    Nearest(const EdgeIndex& index, const IPoint& p) : index_(index), p_(p) {
      if (!index.nodes_.empty()) open_.emplace(box_distance(index.nodes_[static_cast<std::size_t>(index.root_)].box, p), index.root_);
    }
    // The next leaf's edges [first, first + count) and a distance from p that
    // none of them, nor of any leaf after it, is nearer than (below the
    // boxes' distance by far more than its rounding); false when none is left.
    template <class K>
    bool next(K&& keep, int& first, int& count, double& distance) {
      while (!open_.empty()) {
        const auto [d, id] = open_.top();
        open_.pop();
        const Node& n = index_.nodes_[static_cast<std::size_t>(id)];
        if (!keep(n.box)) continue;
        if (n.count > 0) {
          first = n.first;
          count = n.count;
          distance = d * (1 - 1e-12);
          return true;
        }
        for (int c : {n.left, n.right})
          open_.emplace(box_distance(index_.nodes_[static_cast<std::size_t>(c)].box, p_), c);
      }
      return false;
    }
   private:
    using Item = std::pair<double, int>;
    const EdgeIndex& index_;
    IPoint p_;
    std::priority_queue<Item, std::vector<Item>, std::greater<>> open_;
  };

  // Calls f(id) for the edges of each leaf, in Nearest's order; before each
  // leaf, bound(d) with its distance from Nearest::next(), stopping when it
  // returns false; bound(+inf) at the end.
  template <class K, class F, class G>
  void by_distance(const IPoint& p, K&& keep, F&& f, G&& bound) const {
    Nearest near(*this, p);
    int first = 0, count = 0;
    double d = 0;
    while (near.next(keep, first, count, d)) {
      if (!bound(d)) return;
      for (int i = first; i < first + count; ++i) f(i);
    }
    bound(INFINITY);
  }

 private:
  struct Node {
    Box box;
    int first = 0;  // leaf: first edge id
    int count = 0;  // leaf: number of edges; 0 for an inner node
    int left = -1;
    int right = -1;
  };
  static constexpr int kMaxDepth = 128;

  // Whether the line through p and q passes through the closed box (exact).
  static bool line_meets(const IPoint& p, const IPoint& q, const Box& b) {
    const std::int64_t dx = q.x - p.x, dy = q.y - p.y;
    auto side = [&](std::int64_t x, std::int64_t y) { return dx * (y - p.y) - dy * (x - p.x); };
    const std::int64_t s0 = side(b.x0, b.y0), s1 = side(b.x1, b.y0), s2 = side(b.x0, b.y1), s3 = side(b.x1, b.y1);
    return !((s0 > 0 && s1 > 0 && s2 > 0 && s3 > 0) || (s0 < 0 && s1 < 0 && s2 < 0 && s3 < 0));
  }
  static double box_distance(const Box& b, const IPoint& p) {
    const double ex = static_cast<double>(std::max({b.x0 - p.x, p.x - b.x1, std::int64_t{0}}));
    const double ey = static_cast<double>(std::max({b.y0 - p.y, p.y - b.y1, std::int64_t{0}}));
    return std::hypot(ex, ey);
  }
  void build();

  std::vector<BoundaryEdge> edges_;
  std::vector<Node> nodes_;
  int root_ = -1;
};

}  // namespace alphadecomp::detail
