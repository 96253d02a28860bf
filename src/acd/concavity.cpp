// ACD's concavity measure: bridges and pockets from the convex hull.
#include <algorithm>
#include <limits>

#include "acd/internal.hpp"
#include "alphadecomp/acd.hpp"

namespace alphadecomp {
namespace acd_detail {
namespace {

// long double holds the products of two 30-bit integers exactly, so the hull
// does not depend on rounding for grid coordinates.
long double cross(Point o, Point a, Point b) {
  return (static_cast<long double>(a.x) - o.x) * (static_cast<long double>(b.y) - o.y) -
         (static_cast<long double>(a.y) - o.y) * (static_cast<long double>(b.x) - o.x);
}

bool less_xy(Point a, Point b) { return a.x < b.x || (a.x == b.x && a.y < b.y); }

// Strict corners of the convex hull (collinear points left out), sorted by (x, y).
std::vector<Point> hull_corners(std::vector<Point> pts) {
  std::sort(pts.begin(), pts.end(), less_xy);
  pts.erase(std::unique(pts.begin(), pts.end()), pts.end());
  if (pts.size() < 3) return pts;
  std::vector<Point> h(2 * pts.size());
  std::size_t k = 0;
  for (const Point& p : pts) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], p) <= 0) --k;
    h[k++] = p;
  }
  for (std::size_t i = pts.size() - 1, t = k + 1; i-- > 0;) {
    while (k >= t && cross(h[k - 2], h[k - 1], pts[i]) <= 0) --k;
    h[k++] = pts[i];
  }
  h.resize(k - 1);
  std::sort(h.begin(), h.end(), less_xy);
  return h;
}

// Projections onto the bridge never go back along the chain: then every
// vertex drops straight onto the bridge inside the pocket, and SL equals SP.
bool monotone(const std::vector<Point>& ring, std::size_t p, std::size_t gap) {
  const std::size_t n = ring.size();
  const Point a = ring[p], b = ring[(p + gap) % n];
  if (a == b) return false;
  const auto along = [&](Point x) {
    return (static_cast<long double>(x.x) - a.x) * (static_cast<long double>(b.x) - a.x) +
           (static_cast<long double>(x.y) - a.y) * (static_cast<long double>(b.y) - a.y);
  };
  for (std::size_t s = 1; s <= gap; ++s) {
    if (along(ring[(p + s) % n]) < along(ring[(p + s - 1) % n])) return false;
  }
  return true;
}

}  // namespace

std::vector<double> ring_concavity(const std::vector<Point>& ring, AcdMeasure measure) {
  const std::size_t n = ring.size();
  std::vector<double> conc(n, 0.0);
  const std::vector<Point> corners = hull_corners(ring);
  std::vector<std::size_t> marked;
  for (std::size_t i = 0; i < n; ++i) {
    if (std::binary_search(corners.begin(), corners.end(), ring[i], less_xy)) marked.push_back(i);
  }
  if (marked.empty()) return conc;
  for (std::size_t m = 0; m < marked.size(); ++m) {
    const std::size_t p = marked[m];
    const std::size_t q = marked[(m + 1) % marked.size()];
    const std::size_t gap = (q + n - p) % n;
    if (gap == 1) continue;  // a hull edge that is an edge of the ring
    const std::size_t span = gap == 0 ? n : gap;
    const bool sl = measure == AcdMeasure::StraightLine ||
                    (measure == AcdMeasure::Hybrid && monotone(ring, p, span));
    if (sl) {
      for (std::size_t s = 1; s < span; ++s) {
        const std::size_t i = (p + s) % n;
        conc[i] = distance_to_segment(ring[i], ring[p], ring[q]);
      }
      continue;
    }
    std::vector<Point> chain;
    for (std::size_t s = 0; s <= span; ++s) chain.push_back(ring[(p + s) % n]);
    std::vector<double> d;
    pocket_geodesic(chain, d);
    for (std::size_t s = 1; s < span; ++s) conc[(p + s) % n] = d[s];
  }
  return conc;
}

}  // namespace acd_detail

double max_component_concavity(const Polygon& component, AcdMeasure measure) {
  if (!component.holes.empty()) return std::numeric_limits<double>::infinity();
  const std::vector<double> c = acd_detail::ring_concavity(component.outer, measure);
  return c.empty() ? 0.0 : *std::max_element(c.begin(), c.end());
}

}  // namespace alphadecomp

namespace alphadecomp {

std::string check_acd(const Shape& shape, const Decomposition& d, const AcdOptions& options) {
  DecomposeOptions tolerance;
  tolerance.tau = options.tau;
  std::string problem = check(shape, FeatureSet{}, d, tolerance);
  if (!problem.empty()) return problem;
  const double limit = options.tau * shape.diameter * (1 + 1e-9);
  for (std::size_t i = 0; i < d.components.size(); ++i) {
    const double c = max_component_concavity(d.components[i], options.measure);
    if (c > limit) {
      return "component " + std::to_string(i) + " has concavity " + std::to_string(c / shape.diameter) +
             " D > tau = " + std::to_string(options.tau);
    }
  }
  return {};
}

}  // namespace alphadecomp
