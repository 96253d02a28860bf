// The minimum enclosing circle, from CGAL. Kept in its own translation unit so
// that CGAL's templates are compiled once.
// CGAL's Min_circle_2 internals trip GCC 12's -Wmaybe-uninitialized (a false
// positive inside the library, not in this file).
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Min_circle_2.h>
#include <CGAL/Min_circle_2_traits_2.h>
#include <CGAL/convex_hull_2.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "alphadecomp/errors.hpp"
#include "alphadecomp/geometry.hpp"
#include "geometry/exact.hpp"

namespace alphadecomp {
namespace {
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Traits = CGAL::Min_circle_2_traits_2<K>;
using MinCircle = CGAL::Min_circle_2<Traits>;
}  // namespace

Circle min_enclosing_circle(const Polygon& p) {
  if (p.outer.empty()) throw GeometryError("minimum enclosing circle of an empty polygon");
  // Computed in coordinates scaled by the grid's power of two, which is
  // exact and so gives the same bits as the input's own coordinates, but
  // keeps squares and products of coordinates finite and normal whatever the
  // input's scale (1e-200 or 1e200). Only a shape far from the origin for its
  // size (|x| beyond 2^900 of its extent) is also moved to the grid's origin.
  const auto [x0, y0, x1, y1] = exact::bounds_of(p.outer);
  const Grid g = grid_for_bounds(x0, y0, x1, y1);
  const double s = g.scale;
  const double far = std::max({std::abs(x0), std::abs(x1), std::abs(y0), std::abs(y1)}) * s;
  const double ox = far < 0x1p900 ? 0 : g.origin_x, oy = far < 0x1p900 ? 0 : g.origin_y;
  // Holes lie inside the outer ring, so the outer ring's hull decides. Working
  // on the hull keeps Min_circle_2's expected-linear run short and its
  // arithmetic on few, well-separated points.
  std::vector<K::Point_2> pts;
  pts.reserve(p.outer.size());
  for (const Point& q : p.outer) pts.emplace_back((q.x - ox) * s, (q.y - oy) * s);
  std::vector<K::Point_2> hull;
  CGAL::convex_hull_2(pts.begin(), pts.end(), std::back_inserter(hull));
  // Min_circle_2 randomises its input order; a fixed seed keeps D, and so
  // every later stage, deterministic.
  CGAL::Random random(20120466);
  MinCircle mc(hull.begin(), hull.end(), true, random);
  const auto& c = mc.circle();
  const Point centre{CGAL::to_double(c.center().x()), CGAL::to_double(c.center().y())};
  double radius = std::sqrt(CGAL::to_double(c.squared_radius()));
  // The circle from inexact constructions may miss a hull point by an ulp;
  // widen it so that it truly encloses every vertex.
  for (const auto& h : hull) radius = std::max(radius, distance(centre, {h.x(), h.y()}));
  return {{ox + centre.x / s, oy + centre.y / s}, radius / s};
}

double diameter(const Polygon& p) { return 2 * min_enclosing_circle(p).radius; }

}  // namespace alphadecomp
