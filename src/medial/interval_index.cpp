#include "medial/interval_index.hpp"

#include <algorithm>
#include <cmath>

namespace alphadecomp::medial {

void IntervalIndex::build(const std::vector<Interval>& intervals) {
  intervals_ = intervals;
  nodes_.clear();
  by_lo_.clear();
  by_hi_.clear();
  nodes_.reserve(intervals.size());
  by_lo_.reserve(intervals.size());
  by_hi_.reserve(intervals.size());
  ids_.resize(intervals.size());
  spare_.resize(intervals.size());
  for (std::size_t i = 0; i < ids_.size(); ++i) ids_[i] = static_cast<int>(i);
  root_ = build_node(0, ids_.size());
  ids_ = {};
  spare_ = {};
  ends_ = {};
}

int IntervalIndex::build_node(std::size_t begin, std::size_t end) {
  if (begin == end) return -1;
  // The median endpoint splits the set; the interval owning it contains the
  // centre, so every node stores at least one interval and recursion ends.
  ends_.clear();
  for (std::size_t k = begin; k < end; ++k) {
    const Interval& v = intervals_[ids_[k]];
    ends_.push_back(v.lo);
    if (std::isfinite(v.hi)) ends_.push_back(v.hi);
  }
  auto mid = ends_.begin() + static_cast<std::ptrdiff_t>(ends_.size() / 2);
  std::nth_element(ends_.begin(), mid, ends_.end());
  const double center = *mid;

  // Left of the centre, then right, then containing it, each in input order.
  std::size_t left_end = begin, right_end = 0, here = 0;
  for (std::size_t k = begin; k < end; ++k)
    if (intervals_[ids_[k]].hi < center) ids_[left_end++] = ids_[k];
    else spare_[begin + here++] = ids_[k];
  right_end = left_end;
  std::size_t kept = 0;
  for (std::size_t k = 0; k < here; ++k) {
    const int id = spare_[begin + k];
    if (intervals_[id].lo > center) ids_[right_end++] = id;
    else spare_[begin + kept++] = id;
  }
  const auto own_begin = spare_.begin() + static_cast<std::ptrdiff_t>(begin);
  const auto own_end = own_begin + static_cast<std::ptrdiff_t>(kept);

  const int node = static_cast<int>(nodes_.size());
  nodes_.push_back({});
  nodes_[node].center = center;
  nodes_[node].begin = static_cast<int>(by_lo_.size());
  std::sort(own_begin, own_end, [&](int a, int b) { return intervals_[a].lo < intervals_[b].lo; });
  by_lo_.insert(by_lo_.end(), own_begin, own_end);
  std::sort(own_begin, own_end, [&](int a, int b) { return intervals_[a].hi > intervals_[b].hi; });
  by_hi_.insert(by_hi_.end(), own_begin, own_end);
  nodes_[node].end = static_cast<int>(by_lo_.size());
  const int l = build_node(begin, left_end);
  const int r = build_node(left_end, right_end);
  nodes_[node].left = l;
  nodes_[node].right = r;
  return node;
}

void IntervalIndex::stab(double x, std::vector<int>& out) const {
  int node = root_;
  while (node >= 0) {
    const Node& n = nodes_[node];
    if (x < n.center) {
      for (int i = n.begin; i < n.end && intervals_[by_lo_[i]].lo <= x; ++i) out.push_back(by_lo_[i]);
      node = n.left;
    } else if (x > n.center) {
      for (int i = n.begin; i < n.end && intervals_[by_hi_[i]].hi >= x; ++i) out.push_back(by_hi_[i]);
      node = n.right;
    } else {
      for (int i = n.begin; i < n.end; ++i) out.push_back(by_lo_[i]);
      return;
    }
  }
}

}  // namespace alphadecomp::medial
