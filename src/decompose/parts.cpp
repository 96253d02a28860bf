#include "alphadecomp/parts.hpp"

#include <algorithm>
#include <array>
#include <limits>
#include <map>
#include <set>
#include <utility>

#include "alphadecomp/acd.hpp"

namespace alphadecomp {
namespace {

using Ends = std::array<double, 4>;

// The unordered pair of a segment's end points, as one key.
Ends ends(Point a, Point b) {
  if (std::make_pair(b.x, b.y) < std::make_pair(a.x, a.y)) std::swap(a, b);
  return {a.x, a.y, b.x, b.y};
}

}  // namespace

std::vector<Part> describe_parts(const Shape& shape, const Decomposition& d) {
  // Split leaves every cut as an edge of the components on either side (a cut
  // that joins a hole is walked twice by one component), and both its ends are
  // the very points the cut names.
  std::map<Ends, std::vector<std::size_t>> cuts_at;
  for (std::size_t i = 0; i < d.cuts.size(); ++i) cuts_at[ends(d.cuts[i].a, d.cuts[i].b)].push_back(i);
  std::vector<Part> out;
  out.reserve(d.components.size());
  for (const Polygon& component : d.components) {
    Part part;
    part.polygon = component;
    part.area = area(component);
    part.concavity = component.holes.empty()
                         ? max_component_concavity(component, AcdMeasure::StraightLine) / shape.diameter
                         : std::numeric_limits<double>::infinity();
    std::set<std::size_t> on_boundary;
    for (std::size_t k = 0; k < component.boundary_count(); ++k) {
      const Ring& r = component.boundary(k);
      for (std::size_t i = 0; i < r.size(); ++i) {
        const auto it = cuts_at.find(ends(r[i], r[(i + 1) % r.size()]));
        if (it != cuts_at.end()) on_boundary.insert(it->second.begin(), it->second.end());
      }
    }
    part.cuts.assign(on_boundary.begin(), on_boundary.end());
    out.push_back(std::move(part));
  }
  return out;
}

void restore_input_vertices(std::vector<Part>& parts, const Grid& grid, const PolygonSet& input) {
  std::map<std::pair<double, double>, Point> original;
  for (const Polygon& p : input) {
    for (std::size_t k = 0; k < p.boundary_count(); ++k) {
      for (const Point& v : p.boundary(k)) {
        const Point snapped = from_grid(grid, to_grid(grid, v));
        original.try_emplace({snapped.x, snapped.y}, v);
      }
    }
  }
  for (Part& part : parts) {
    auto restore = [&](Ring& r) {
      for (Point& v : r) {
        const auto it = original.find({v.x, v.y});
        if (it != original.end()) v = it->second;
      }
    };
    restore(part.polygon.outer);
    for (Ring& h : part.polygon.holes) restore(h);
  }
}

}  // namespace alphadecomp
