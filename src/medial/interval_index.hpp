// Private: a static centred interval tree. A query at x reports every stored
// interval [lo, hi] with lo <= x <= hi in O(log n + k), so an alpha query
// touches only the axis edges whose clearance range contains its radius.
#pragma once
#include <cstddef>
#include <vector>

namespace alphadecomp::medial {

class IntervalIndex {
 public:
  struct Interval {
    double lo = 0;
    double hi = 0;
  };
  void build(const std::vector<Interval>& intervals);
  // Appends the ids (positions in the build input) of the intervals containing x.
  void stab(double x, std::vector<int>& out) const;
  [[nodiscard]] bool empty() const { return nodes_.empty(); }

 private:
  struct Node {
    double center = 0;
    int left = -1;
    int right = -1;
    int begin = 0;  // slice of by_lo_ / by_hi_
    int end = 0;
  };
  // Builds the node for ids_[begin, end) (reordered: the node's own
  // intervals between those left and right of its centre).
  int build_node(std::size_t begin, std::size_t end);

  std::vector<Interval> intervals_;
  std::vector<Node> nodes_;
  std::vector<int> by_lo_;  // per node slice: ids by lo ascending
  std::vector<int> by_hi_;  // per node slice: ids by hi descending
  int root_ = -1;
  // Build scratch, one buffer for every node.
  std::vector<int> ids_, spare_;
  std::vector<double> ends_;
};

}  // namespace alphadecomp::medial
