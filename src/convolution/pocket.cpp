#include "convolution/pocket.hpp"

#include "geometry/exact.hpp"

namespace alphadecomp::conv {

namespace {

// Calls f(p, q) for each edge of the loop a, v[first..last], b, a.
template <typename F>
void for_loop_edges(const std::vector<Point>& v, Point a, int first, int last, Point b, F&& f) {
  const int n = static_cast<int>(v.size());
  f(a, v[first]);
  for (int m = first; m != last; m = (m + 1) % n) f(v[m], v[(m + 1) % n]);
  f(v[last], b);
  f(b, a);
}
}  // namespace

LoopSums::LoopSums(const std::vector<Point>& v, Point probe) : v_(v), probe_(probe) {
  const std::size_t n = v.size();
  area_.assign(n + 1, 0.0);
  parity_.assign(n + 1, 0);
  for (std::size_t m = 0; m < n; ++m) {
    const Point p = v[m];
    const Point q = v[(m + 1) % n];
    area_[m + 1] = area_[m] + cross(p, q);
    parity_[m + 1] = parity_[m] + (exact::crosses_ray(p, q, probe) ? 1 : 0);
  }
}

bool LoopSums::crosses(Point p, Point q) const { return exact::crosses_ray(p, q, probe_); }

double LoopSums::twice_area(Point a, int first, int last, Point b) const {
  const double chain = last >= first ? area_[last] - area_[first] : area_.back() - area_[first] + area_[last];
  return cross(a, v_[first]) + chain + cross(v_[last], b) + cross(b, a);
}

bool LoopSums::contains_probe(Point a, int first, int last, Point b) const {
  const int chain = last >= first ? parity_[last] - parity_[first] : parity_.back() - parity_[first] + parity_[last];
  const int ends = (crosses(a, v_[first]) ? 1 : 0) + (crosses(v_[last], b) ? 1 : 0) + (crosses(b, a) ? 1 : 0);
  return (chain + ends) % 2 == 1;
}

double loop_twice_area(const std::vector<Point>& v, Point a, int first, int last, Point b) {
  double sum = 0;
  for_loop_edges(v, a, first, last, b, [&](Point p, Point q) { sum += cross(p, q); });
  return sum;
}

bool loop_contains(const std::vector<Point>& v, Point a, int first, int last, Point b, Point probe) {
  int count = 0;
  for_loop_edges(v, a, first, last, b, [&](Point p, Point q) { count += exact::crosses_ray(p, q, probe) ? 1 : 0; });
  return count % 2 == 1;
}

}  // namespace alphadecomp::conv
