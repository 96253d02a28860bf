#include "geometry/ring_locator.hpp"

#include <algorithm>
#include <cmath>

namespace alphadecomp::detail {
namespace {

constexpr std::size_t kMaxEntriesPerEdge = 8;

}  // namespace

RingLocator::RingLocator(const Ring& ring) : ring_(ring) {
  if (ring.empty()) return;
  bounds_ = exact::bounds_of(ring);
  const std::size_t n = ring.size();
  auto spans_for = [&](std::size_t slabs) {
    slab_height_ = (bounds_.y1 - bounds_.y0) / static_cast<double>(slabs);
    if (!(slab_height_ > 0)) slab_height_ = 1;
    slabs_.assign(slabs, {});
    std::size_t total = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const Point& a = ring[i];
      const Point& b = ring[(i + 1) % n];
      total += slab_of(std::max(a.y, b.y)) - slab_of(std::min(a.y, b.y)) + 1;
    }
    return total;
  };
  std::size_t slabs = std::max<std::size_t>(1, static_cast<std::size_t>(std::sqrt(static_cast<double>(n))));
  while (slabs > 1 && spans_for(slabs) > kMaxEntriesPerEdge * n) slabs /= 2;
  spans_for(slabs);
  for (std::size_t i = 0; i < n; ++i) {
    const Point& a = ring[i];
    const Point& b = ring[(i + 1) % n];
    for (std::size_t s = slab_of(std::min(a.y, b.y)); s <= slab_of(std::max(a.y, b.y)); ++s)
      slabs_[s].push_back(static_cast<std::uint32_t>(i));
  }
}

std::size_t RingLocator::slab_of(double y) const {
  // Monotone in y even where the subtraction overflows, so an edge's slab
  // range always covers the slab of any y within the edge's extent.
  const double s = std::floor((y - bounds_.y0) / slab_height_);
  if (!(s > 0)) return 0;
  if (s >= static_cast<double>(slabs_.size() - 1)) return slabs_.size() - 1;
  return static_cast<std::size_t>(s);
}

int RingLocator::locate(Point q) const {
  if (ring_.empty() || !bounds_.contains(q)) return -1;
  const std::size_t n = ring_.size();
  bool inside = false;
  for (std::uint32_t i : slabs_[slab_of(q.y)]) {
    const Point& a = ring_[i];
    const Point& b = ring_[(i + 1) % n];
    if (exact::on_segment(a, b, q)) return 0;
    if (exact::crosses_ray(a, b, q)) inside = !inside;
  }
  return inside ? 1 : -1;
}

}  // namespace alphadecomp::detail
