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

// Opens a ring at each cut it walks both ways (a -> b, later b -> a) into
// the two loops on either side, each opened again, until no ring walks an
// edge twice. Loops of fewer than three vertices (a spike) are dropped.
void open_slits(const Ring& r, std::vector<Ring>& out) {
  const std::size_t n = r.size();
  std::map<Ends, std::size_t> forward;  // directed edge (from, to) -> its index
  for (std::size_t i = 0; i < n; ++i) {
    const Point a = r[i], b = r[(i + 1) % n];
    const auto back = forward.find({b.x, b.y, a.x, a.y});
    if (back == forward.end()) {
      forward.emplace(Ends{a.x, a.y, b.x, b.y}, i);
      continue;
    }
    // Edge back->second runs b -> a; edge i runs a -> b.
    const std::size_t j = back->second;
    Ring inner(r.begin() + static_cast<long>(j + 1), r.begin() + static_cast<long>(i + 1));  // from a round to a
    Ring rest(r.begin() + static_cast<long>(i + 1), r.end());                                // from b round to b
    rest.insert(rest.end(), r.begin(), r.begin() + static_cast<long>(j + 1));
    inner.pop_back();
    rest.pop_back();
    if (inner.size() >= 3) open_slits(inner, out);
    if (rest.size() >= 3) open_slits(rest, out);
    return;
  }
  out.push_back(r);
}

Polygon without_slits(const Polygon& p) {
  std::vector<Ring> loops;
  open_slits(p.outer, loops);
  Polygon out;
  for (Ring& loop : loops) {
    if (signed_area(loop) > 0 && (out.outer.empty() || signed_area(loop) > signed_area(out.outer))) {
      if (!out.outer.empty()) out.holes.push_back(std::move(out.outer));
      out.outer = std::move(loop);
    } else {
      out.holes.push_back(std::move(loop));
    }
  }
  // A cut can also join a hole to another missing region: the hole's ring
  // walks it both ways, and each loop on either side is a hole of its own.
  for (const Ring& h : p.holes) {
    std::vector<Ring> hole_loops;
    open_slits(h, hole_loops);
    for (Ring& loop : hole_loops) out.holes.push_back(std::move(loop));
  }
  return out;
}

// The shoelace sum about `centre`: far from the origin (projected or
// geographic coordinates) the products of raw coordinates would cancel away
// most of the digits.
double area_about(const Polygon& p, Point centre) {
  double sum = 0;
  for (std::size_t k = 0; k < p.boundary_count(); ++k) {
    const Ring& r = p.boundary(k);
    for (std::size_t i = 0; i < r.size(); ++i) {
      const Point a = r[i], b = r[(i + 1) % r.size()];
      sum += (a.x - centre.x) * (b.y - centre.y) - (b.x - centre.x) * (a.y - centre.y);
    }
  }
  return sum / 2;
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
    part.simple = without_slits(component);
    part.area = area_about(part.simple, {shape.grid.origin_x, shape.grid.origin_y});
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
    for (Polygon* p : {&part.polygon, &part.simple}) {
      for (std::size_t k = 0; k < p->boundary_count(); ++k) restore(p->boundary(k));
    }
    part.area = area_about(part.simple, {grid.origin_x, grid.origin_y});
  }
}

}  // namespace alphadecomp
