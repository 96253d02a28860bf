// Point location against one ring for many query points (the holes of a
// polygon against its outer ring, those of a .poly file against their outer
// chains), without the O(n) scan per query: locate() through an index.
#pragma once
#include <cstdint>
#include <vector>

#include "alphadecomp/types.hpp"
#include "geometry/exact.hpp"

namespace alphadecomp::detail {

// The ring's edges bucketed into horizontal slabs; a query only tests the
// edges of its slab. The slab count is chosen so that edges spanning many
// slabs never make the buckets hold more than a few times n entries.
class RingLocator {
 public:
  explicit RingLocator(const Ring& ring);
  // +1 strictly inside, 0 on the boundary, -1 outside (even-odd rule).
  [[nodiscard]] int locate(Point q) const;

 private:
  [[nodiscard]] std::size_t slab_of(double y) const;

  const Ring& ring_;
  exact::Bounds bounds_;
  double slab_height_ = 1;
  std::vector<std::vector<std::uint32_t>> slabs_;  // edge i runs from ring[i] to ring[i+1]
};

}  // namespace alphadecomp::detail
