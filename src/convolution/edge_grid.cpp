#include "convolution/edge_grid.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace alphadecomp::conv {

EdgeGrid::EdgeGrid(const LocalRing& ring, double cell, std::size_t max_cells, double max_fill) {
  const int n = ring.size();
  if (n == 0 || !(cell > 0)) return;
  double x1 = ring.v[0].x, y1 = ring.v[0].y;
  x0_ = x1;
  y0_ = y1;
  for (const Point& p : ring.v) {
    x0_ = std::min(x0_, p.x);
    y0_ = std::min(y0_, p.y);
    x1 = std::max(x1, p.x);
    y1 = std::max(y1, p.y);
  }
  const double nxf = std::floor((x1 - x0_) / cell) + 1;
  const double nyf = std::floor((y1 - y0_) / cell) + 1;
  if (!(nxf * nyf <= static_cast<double>(max_cells))) return;
  cell_ = cell;
  inv_cell_ = 1 / cell;
  nx_ = static_cast<int>(nxf);
  ny_ = static_cast<int>(nyf);
  segments_.resize(static_cast<std::size_t>(n));
  for (int j = 0; j < n; ++j) {
    const Point a = ring.v[j];
    const Point b = ring.v[ring.next(j)];
    const Point d = b - a;
    segments_[static_cast<std::size_t>(j)] = {a, b, d, dot(d, d), 1 / dot(d, d)};
  }
  // An edge goes into every cell of its box whose centre is within 0.75 of a
  // cell side of it: a superset (by a margin far above rounding) of the
  // cells it passes through, the half diagonal being 0.707 sides.
  const double keep2 = 0.5625 * cell * cell;
  std::vector<std::pair<int, int>> entries;  // (cell, edge)
  entries.reserve(static_cast<std::size_t>(2 * n));
  start_.assign(static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_) + 1, 0);
  for (int j = 0; j < n; ++j) {
    const Segment& s = segments_[static_cast<std::size_t>(j)];
    const int cx0 = index(std::min(s.a.x, s.b.x) - x0_, nx_);
    const int cx1 = index(std::max(s.a.x, s.b.x) - x0_, nx_);
    const int cy0 = index(std::min(s.a.y, s.b.y) - y0_, ny_);
    const int cy1 = index(std::max(s.a.y, s.b.y) - y0_, ny_);
    const bool straight = cx0 == cx1 || cy0 == cy1;  // then every cell of the box
    for (int cy = cy0; cy <= cy1; ++cy) {
      for (int cx = cx0; cx <= cx1; ++cx) {
        const Point c{x0_ + (cx + 0.5) * cell_, y0_ + (cy + 0.5) * cell_};
        if (straight || s.distance2(c) <= keep2) {
          entries.emplace_back(cy * nx_ + cx, j);
          ++start_[static_cast<std::size_t>(cy * nx_ + cx) + 1];
        }
      }
    }
  }
  for (std::size_t c = 1; c < start_.size(); ++c) start_[c] += start_[c - 1];
  slots_.resize(entries.size());
  std::vector<int> fill(start_.begin(), start_.end() - 1);
  for (const auto& [c, j] : entries) slots_[static_cast<std::size_t>(fill[static_cast<std::size_t>(c)]++)] = j;
  std::size_t filled = 0;
  for (std::size_t c = 0; c + 1 < start_.size(); ++c) filled += start_[c + 1] > start_[c] ? 1 : 0;
  if (static_cast<double>(slots_.size()) > max_fill * static_cast<double>(filled)) {
    start_.clear();
    slots_.clear();
    segments_.clear();
    return;
  }
  seen_.assign(static_cast<std::size_t>(n), 0);
}

void EdgeGrid::next_epoch() const {
  if (++epoch_ == 0) {
    std::fill(seen_.begin(), seen_.end(), 0u);
    epoch_ = 1;
  }
}

bool EdgeGrid::any_within(Point p, double radius) const {
  if (!(radius > 0)) return false;
  const double r2 = radius * radius;
  return scan(p, span(p, radius), [&](int, double d2) { return d2 < r2; });
}

void EdgeGrid::within(Point p, double radius, std::vector<int>& out) const {
  const double r2 = radius * radius;
  next_epoch();
  scan(p, span(p, radius), [&](int j, double d2) {
    if (d2 < r2 && first_visit(j)) out.push_back(j);
    return false;
  });
}

bool EdgeGrid::near(Point p, double reject, double radius, const int* skip, int stamp, std::vector<int>& out) const {
  const double reject2 = reject > 0 ? reject * reject : -1.0;
  const double r2 = radius * radius;
  next_epoch();
  const std::size_t start = out.size();
  const bool rejected = scan(p, span(p, std::max(radius, reject)), [&](int j, double d2) {
    if (d2 < reject2) return true;
    if (d2 < r2 && skip[j] != stamp && first_visit(j)) out.push_back(j);
    return false;
  });
  if (rejected) out.resize(start);
  return rejected;
}

EdgeTree::Near EdgeGrid::near(Point p, double reject, double radius, std::size_t cap, const int* skip, int stamp,
                              std::vector<int>& out, const EdgeTree::Cover* cover, int* rejector) const {
  const double reject2 = reject > 0 ? reject * reject : -1.0;
  const double r2 = radius * radius;
  next_epoch();
  found_.clear();
  int by = -1;
  scan(p, span(p, std::max(radius, reject)), [&](int j, double d2) {
    if (d2 >= r2 && d2 >= reject2) return false;
    if (!first_visit(j)) return false;
    const Segment& e = segments_[static_cast<std::size_t>(j)];
    if (d2 < reject2 || (cover != nullptr && cover->by(e.a, e.b))) {
      by = j;
      return true;
    }
    if (skip[j] != stamp && !(cover != nullptr && cover->clears(e.a, e.b))) found_.emplace_back(d2, j);
    return false;
  });
  if (by >= 0) {
    if (rejector != nullptr) *rejector = by;
    return EdgeTree::Near::Reject;
  }
  const bool capped = found_.size() > cap;
  if (capped) {
    // The nearest ones clip most, so the refinement that follows has least left to do.
    std::nth_element(found_.begin(), found_.begin() + static_cast<std::ptrdiff_t>(cap), found_.end());
    found_.resize(cap + 1);
  }
  for (const auto& f : found_) out.push_back(f.second);
  return capped ? EdgeTree::Near::Capped : EdgeTree::Near::Complete;
}

}  // namespace alphadecomp::conv
