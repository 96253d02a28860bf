// Private: a bounding-volume tree over the edges of one ring for nearest-edge
// and range queries, so the clipping never looks at all pairs.
#pragma once
#include <vector>

#include "convolution/ring.hpp"

namespace alphadecomp::conv {

class EdgeTree {
 public:
  explicit EdgeTree(const LocalRing& ring);

  // Whether some edge comes closer than `radius` to p; stops at the first.
  [[nodiscard]] bool any_within(Point p, double radius) const;
  // Appends to `out` the edges closer than `radius` to p. Returns false (with
  // `out` incomplete) as soon as more than `cap` edges qualify.
  bool within(Point p, double radius, std::size_t cap, std::vector<int>& out) const;

  // A piece of an element lies inside the r-neighbourhood of a single edge
  // when that edge is closer than sqrt(reach2) to every point of a convex
  // polygon holding the piece (its two end points, and for an arc the
  // meeting point of its end tangents; that one last). Far sharper than the
  // Lipschitz test for arcs, whose reach is a large part of r.
  struct Cover {
    Point pts[3];
    int count = 0;  // 0: no polygon, nothing covers
    double reach2 = 0;
    // A piece of a translated edge is the segment chord0-chord1: edges at
    // least sqrt(clear2) from it cannot block it and are not collected. Off
    // when clear2 < 0 (arc pieces use `reach`).
    Point chord0, chord1;
    double clear2 = -1;
    // For an arc piece, its exact r-neighbourhood instead (null: none).
    const ArcReach* reach = nullptr;
    [[nodiscard]] bool by(Point a, Point b) const {
      if (count == 0) return false;
      for (int k = count - 1; k >= 0; --k)
        if (!(segment_distance2(pts[k], a, b) < reach2)) return false;
      return true;
    }
    [[nodiscard]] bool clears(Point a, Point b) const {
      if (reach != nullptr) return !reach->reaches(a, b);
      return clear2 >= 0 && segments_distance2(chord0, chord1, a, b) >= clear2;
    }
  };
  // An edge that covers the piece (closer than `inner` to p, or covering
  // `cover`), or -1.
  [[nodiscard]] int blocker(Point p, double inner, const Cover& cover) const;

  enum class Near { Reject, Complete, Capped };
  // Both queries in one traversal: Reject if some edge comes closer than
  // `reject` to p; otherwise the edges closer than `radius`, leaving out
  // those with skip[j] == stamp, in `out`: Complete with all of them, or
  // Capped with more than `cap` of them.
  // With `cover`, an edge covering it (see Cover) and found before the cap
  // rejects too, and edges that the cover clears (see Cover::clears) are not collected;
  // `rejector` receives the edge that rejected.
  Near near(Point p, double reject, double radius, std::size_t cap, const int* skip, int stamp,
            std::vector<int>& out, const Cover* cover = nullptr, int* rejector = nullptr) const;

 private:
  struct Box {
    double x0, y0, x1, y1;
  };
  struct Node {
    Box box;
    int first;  // leaf: first slot in order_
    int count;  // leaf: number of edges; 0 for an inner node
    int left;   // inner: child nodes
    int right;
  };
  int build(int first, int count);
  static double box_distance2(const Box& b, Point p) {
    // Plain comparisons: std::fmax is a library call here.
    const double ex = b.x0 - p.x > p.x - b.x1 ? b.x0 - p.x : p.x - b.x1;
    const double ey = b.y0 - p.y > p.y - b.y1 ? b.y0 - p.y : p.y - b.y1;
    const double dx = ex > 0 ? ex : 0.0;
    const double dy = ey > 0 ? ey : 0.0;
    return dx * dx + dy * dy;
  }
  // Whether an edge in the box can be closer than the cover's reach to all its points.
  static bool may_cover(const Box& b, const Cover& c) {
    if (c.count == 0) return false;
    for (int k = c.count - 1; k >= 0; --k)
      if (box_distance2(b, c.pts[k]) >= c.reach2) return false;
    return true;
  }
  struct Entry {
    int node;
    double d2;  // squared distance from the query point to the node's box
  };
  void push_children(const Node& node, Point p, double r2, Entry* stack, int& top) const {
    const double dl = box_distance2(nodes_[static_cast<std::size_t>(node.left)].box, p);
    const double dr = box_distance2(nodes_[static_cast<std::size_t>(node.right)].box, p);
    // Nearer child on top: searches that stop early stop sooner.
    const Entry near{dl < dr ? node.left : node.right, dl < dr ? dl : dr};
    const Entry far{dl < dr ? node.right : node.left, dl < dr ? dr : dl};
    if (far.d2 < r2) stack[top++] = far;
    if (near.d2 < r2) stack[top++] = near;
  }

  // Calls leaf(k) for each slot k of the leaves whose boxes come closer than
  // sqrt(r2) to p, nearer boxes first; stops, returning false, when leaf(k)
  // returns false. r2 is read afresh at every box, so leaf may shrink it.
  template <class Leaf>
  bool visit_near(Point p, const double& r2, Leaf&& leaf) const {
    if (nodes_.empty()) return true;
    Entry stack[128];
    int top = 0;
    stack[top++] = {0, box_distance2(nodes_[0].box, p)};
    while (top > 0) {
      const Entry entry = stack[--top];
      if (entry.d2 >= r2) continue;
      const Node& node = nodes_[static_cast<std::size_t>(entry.node)];
      if (node.count > 0) {
        for (int k = node.first; k < node.first + node.count; ++k)
          if (!leaf(k)) return false;
        continue;
      }
      push_children(node, p, r2, stack, top);
    }
    return true;
  }

  const LocalRing& ring_;
  std::vector<int> order_;
  std::vector<Box> edge_box_;
  std::vector<double> key_;  // split keys of edge j: 2j along x, 2j + 1 along y
  std::vector<Node> nodes_;
  using Segment = EdgeSegment;
  std::vector<Segment> segments_;  // the edges in order_'s order
};

}  // namespace alphadecomp::conv
