#include "convolution/edge_tree.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace alphadecomp::conv {

namespace {
constexpr int kLeafSize = 4;
}

EdgeTree::EdgeTree(const LocalRing& ring) : ring_(ring) {
  const int n = ring.size();
  edge_box_.resize(static_cast<std::size_t>(n));
  for (int j = 0; j < n; ++j) {
    const Point a = ring.v[j];
    const Point b = ring.v[ring.next(j)];
    edge_box_[j] = {std::min(a.x, b.x), std::min(a.y, b.y), std::max(a.x, b.x), std::max(a.y, b.y)};
  }
  key_.resize(static_cast<std::size_t>(2 * n));
  for (int j = 0; j < n; ++j) {
    key_[2 * j] = edge_box_[j].x0 + edge_box_[j].x1;
    key_[2 * j + 1] = edge_box_[j].y0 + edge_box_[j].y1;
  }
  order_.resize(static_cast<std::size_t>(n));
  std::iota(order_.begin(), order_.end(), 0);
  nodes_.reserve(static_cast<std::size_t>(2 * n / kLeafSize + 2));
  if (n > 0) build(0, n);
  segments_.resize(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) {
    const int j = order_[static_cast<std::size_t>(k)];
    const Point a = ring.v[j];
    const Point b = ring.v[ring.next(j)];
    const Point d = b - a;
    segments_[static_cast<std::size_t>(k)] = {a, b, d, dot(d, d), 1 / dot(d, d)};
  }
}

int EdgeTree::build(int first, int count) {
  Box box{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
          -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
  for (int k = first; k < first + count; ++k) {
    const Box& e = edge_box_[order_[k]];
    box = {std::min(box.x0, e.x0), std::min(box.y0, e.y0), std::max(box.x1, e.x1), std::max(box.y1, e.y1)};
  }
  const int id = static_cast<int>(nodes_.size());
  nodes_.push_back({box, first, count, -1, -1});
  if (count <= kLeafSize) return id;

  // Median split along the longer side keeps the tree balanced.
  const bool by_x = box.x1 - box.x0 >= box.y1 - box.y0;
  const double* key = key_.data() + (by_x ? 0 : 1);
  const int half = count / 2;
  std::nth_element(order_.begin() + first, order_.begin() + first + half, order_.begin() + first + count,
                   [key](int a, int b) {
                     const double ka = key[2 * a];
                     const double kb = key[2 * b];
                     return ka < kb || (ka == kb && a < b);
                   });
  const int left = build(first, half);
  const int right = build(first + half, count - half);
  nodes_[id].count = 0;
  nodes_[id].left = left;
  nodes_[id].right = right;
  return id;
}


bool EdgeTree::any_within(Point p, double radius) const {
  if (!(radius > 0)) return false;
  const double r2 = radius * radius;
  return !visit_near(p, r2, [&](int k) { return !(segments_[static_cast<std::size_t>(k)].distance2(p) < r2); });
}

int EdgeTree::blocker(Point p, double inner, const Cover& cover) const {
  if (nodes_.empty() || cover.count == 0) return -1;
  const double inner2 = inner > 0 ? inner * inner : -1.0;
  const Point q = cover.pts[cover.count - 1];
  Entry stack[128];
  int top = 0;
  stack[top++] = {0, 0.0};
  while (top > 0) {
    const Node& node = nodes_[static_cast<std::size_t>(stack[--top].node)];
    if (box_distance2(node.box, p) >= inner2 && !may_cover(node.box, cover)) continue;
    if (node.count > 0) {
      for (int k = node.first; k < node.first + node.count; ++k) {
        const Segment& e = segments_[static_cast<std::size_t>(k)];
        if (e.distance2(p) < inner2 || cover.by(e.a, e.b)) return order_[static_cast<std::size_t>(k)];
      }
      continue;
    }
    // Nearer child (to the point every cover must reach) on top.
    const Node& l = nodes_[static_cast<std::size_t>(node.left)];
    const Node& r = nodes_[static_cast<std::size_t>(node.right)];
    const bool left_first = box_distance2(l.box, q) < box_distance2(r.box, q);
    stack[top++] = {left_first ? node.right : node.left, 0.0};
    stack[top++] = {left_first ? node.left : node.right, 0.0};
  }
  return -1;
}

bool EdgeTree::within(Point p, double radius, std::size_t cap, std::vector<int>& out) const {
  const double r2 = radius * radius;
  const std::size_t start = out.size();
  // When the cap is hit, the edges found are the near ones.
  return visit_near(p, r2, [&](int k) {
    if (segments_[static_cast<std::size_t>(k)].distance2(p) >= r2) return true;
    out.push_back(order_[static_cast<std::size_t>(k)]);
    return out.size() - start <= cap;
  });
}

EdgeTree::Near EdgeTree::near(Point p, double reject, double radius, std::size_t cap, const int* skip, int stamp,
                              std::vector<int>& out, const Cover* cover, int* rejector) const {
  const double reject2 = reject > 0 ? reject * reject : -1.0;
  double r2 = radius * radius;
  const double collect2 = r2;
  bool capped = false;
  const std::size_t start = out.size();
  const bool rejected = !visit_near(p, r2, [&](int k) {
    const Segment& e = segments_[static_cast<std::size_t>(k)];
    const double d2 = e.distance2(p);
    const int j = order_[static_cast<std::size_t>(k)];
    if (d2 < reject2 || (!capped && cover != nullptr && d2 < collect2 && cover->by(e.a, e.b))) {
      if (rejector != nullptr) *rejector = j;
      return false;
    }
    if (capped || d2 >= r2 || skip[j] == stamp || (cover != nullptr && cover->clears(e.a, e.b))) return true;
    out.push_back(j);
    if (out.size() - start > cap) {
      // Enough edges to clip by; the rest of the search only looks
      // for a reason to reject (by distance alone: a cover would keep
      // the whole radius in the search).
      capped = true;
      r2 = reject2 > 0 ? reject2 : 0;
    }
    return true;
  });
  if (rejected) return Near::Reject;
  return capped ? Near::Capped : Near::Complete;
}

}  // namespace alphadecomp::conv
