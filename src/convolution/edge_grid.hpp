// Private: a uniform grid over the edges of one ring, for the range queries of
// the clipping when r is only a few edges long. There a query disc covers a
// handful of cells, where the edge tree walks a dozen nodes to reach them.
#pragma once
#include <cstddef>
#include <limits>
#include <utility>
#include <vector>

#include "convolution/edge_tree.hpp"
#include "convolution/ring.hpp"

namespace alphadecomp::conv {

class EdgeGrid {
 public:
  // Cells of side `cell`. Empty (usable() false) when that would take more
  // than `max_cells` cells, or when its non-empty cells hold more than
  // `max_fill` edges on average (then the cells are too coarse for the edges
  // and every query scans many). Queries stamp edges, so one grid serves one
  // thread at a time.
  EdgeGrid(const LocalRing& ring, double cell, std::size_t max_cells,
           double max_fill = std::numeric_limits<double>::infinity());

  [[nodiscard]] bool usable() const { return !start_.empty(); }

  // Whether some edge comes closer than `radius` to p (EdgeTree::any_within).
  [[nodiscard]] bool any_within(Point p, double radius) const;
  // Appends to `out` every edge closer than `radius` to p, each once.
  void within(Point p, double radius, std::vector<int>& out) const;
  // EdgeTree::near without a cover or a cap: true (reject) if some edge comes
  // closer than `reject` to p; otherwise appends to `out` every edge closer
  // than `radius` with skip[j] != stamp.
  bool near(Point p, double reject, double radius, const int* skip, int stamp, std::vector<int>& out) const;
  // EdgeTree::near with a cover and a cap: the same answers, except that a
  // Capped query returns the cap + 1 nearest edges (the tree returns the
  // first cap + 1 it meets, near ones first) and that the cover rejects past
  // the cap too.
  EdgeTree::Near near(Point p, double reject, double radius, std::size_t cap, const int* skip, int stamp,
                      std::vector<int>& out, const EdgeTree::Cover* cover, int* rejector) const;

 private:
  // The cells a disc of `radius` around p overlaps, clamped to the grid.
  struct Span {
    int x0, y0, x1, y1;
  };
  // Inline: every query starts here.
  [[nodiscard]] Span span(Point p, double radius) const {
    // Widened by far more than rounding, so no cell the disc touches is missed.
    const double w = radius * (1 + 1e-9) + 1e-9 * cell_;
    Span s{index(p.x - w - x0_, nx_), index(p.y - w - y0_, ny_), index(p.x + w - x0_, nx_),
           index(p.y + w - y0_, ny_)};
    // A disc wholly off the grid: an empty span.
    if (p.x + w < x0_ || p.y + w < y0_ || p.x - w > x0_ + nx_ * cell_ || p.y - w > y0_ + ny_ * cell_) s.x1 = s.x0 - 1;
    return s;
  }
  // The cell holding an offset from the grid's corner along an axis of
  // `count` cells, clamped. Truncation is the floor here (negative offsets
  // clamp to 0), and no library call.
  [[nodiscard]] int index(double offset, int count) const {
    const double f = offset * inv_cell_;
    return f < 1 ? 0 : f >= count - 1 ? count - 1 : static_cast<int>(f);
  }
  // An edge lies in several cells; it is reported once per query by stamping it.
  [[nodiscard]] bool first_visit(int j) const {
    if (seen_[static_cast<std::size_t>(j)] == epoch_) return false;
    seen_[static_cast<std::size_t>(j)] = epoch_;
    return true;
  }
  void next_epoch() const;
  // Calls f(edge, its squared distance to p) for every edge listed in the
  // cells of the span, until f returns true; returns whether it did.
  template <class F>
  bool scan(Point p, const Span& s, F f) const {
    for (int cy = s.y0; cy <= s.y1; ++cy) {
      for (int cx = s.x0; cx <= s.x1; ++cx) {
        const auto c = static_cast<std::size_t>(cy * nx_ + cx);
        for (int k = start_[c]; k < start_[c + 1]; ++k) {
          const int j = slots_[static_cast<std::size_t>(k)];
          if (f(j, segments_[static_cast<std::size_t>(j)].distance2(p))) return true;
        }
      }
    }
    return false;
  }

  using Segment = EdgeSegment;

  double x0_ = 0, y0_ = 0, inv_cell_ = 0, cell_ = 0;
  int nx_ = 0, ny_ = 0;
  std::vector<int> start_;  // cell c's edges: slots start_[c] .. start_[c + 1]
  std::vector<int> slots_;  // edge indices
  std::vector<Segment> segments_;  // by edge
  // Per-query stamps: a grid serves one thread (it lives in the per-call clipper state).
  mutable std::vector<unsigned> seen_;
  mutable std::vector<std::pair<double, int>> found_;  // near()'s candidates with their distances
  mutable unsigned epoch_ = 0;
};

}  // namespace alphadecomp::conv
