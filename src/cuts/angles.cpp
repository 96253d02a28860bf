// Section 5.2: when diagonals at a vertex leave it no reflex angle, and the
// minimum cut sets that do so.
#include <algorithm>
#include <optional>

#include "alphadecomp/cuts.hpp"
#include "alphadecomp/errors.hpp"
#include "cuts/internal.hpp"

namespace alphadecomp {
namespace detail {

IPoint grid_vertex(const Shape& shape, VertexRef v) {
  const Polygon& p = shape.polygon;
  if (v.boundary < 0 || static_cast<std::size_t>(v.boundary) >= p.boundary_count())
    throw InputError("vertex refers to a boundary that P does not have", {}, 0, v.index);
  const Ring& r = p.boundary(static_cast<std::size_t>(v.boundary));
  if (v.index < 0 || static_cast<std::size_t>(v.index) >= r.size())
    throw InputError("vertex index outside its boundary", {}, 0, v.index);
  return to_grid(shape.grid, r[static_cast<std::size_t>(v.index)]);
}

Corner corner(const Shape& shape, VertexRef v) {
  const int n = static_cast<int>(shape.polygon.boundary(static_cast<std::size_t>(std::max(0, v.boundary))).size());
  const IPoint apex = grid_vertex(shape, v);
  const IPoint next = grid_vertex(shape, {v.boundary, (v.index + 1) % n});
  const IPoint prev = grid_vertex(shape, {v.boundary, (v.index + n - 1) % n});
  return {apex, next - apex, prev - apex};
}

bool Corner::inside(IVec d) const {
  if (!reflex()) return below_pi(out, d) && below_pi(d, in);
  // The complement, from `in` round to `out`, is then a convex closed wedge.
  return !(cross(in, d) >= 0 && cross(d, out) >= 0);
}

bool Corner::before(IVec a, IVec b) const {
  // Half 0 is [0, pi) from `out`, half 1 is [pi, 2 pi).
  auto half = [&](IVec d) { return (cross(out, d) > 0 || (cross(out, d) == 0 && dot(out, d) > 0)) ? 0 : 1; };
  const int ha = half(a);
  const int hb = half(b);
  if (ha != hb) return ha < hb;
  return cross(a, b) > 0;
}

bool splits_into_non_reflex(const Corner& c, const std::vector<IVec>& sorted_directions) {
  IVec from = c.out;
  for (const IVec& d : sorted_directions) {
    if (!at_most_pi(from, d)) return false;
    from = d;
  }
  return at_most_pi(from, c.in);
}

FeatureIndex::FeatureIndex(const FeatureSet& features) : features_(&features) {
  for (std::size_t i = 0; i < features.minima.size(); ++i)
    index_.emplace(features.minima[i].vertex, static_cast<int>(i));
}

int FeatureIndex::at(VertexRef v) const {
  const auto it = index_.find(v);
  return it == index_.end() ? -1 : it->second;
}

double FeatureIndex::concavity(VertexRef v) const {
  const int i = at(v);
  return i < 0 ? 0.0 : features_->minima[static_cast<std::size_t>(i)].concavity;
}

}  // namespace detail

namespace {

using detail::operator-;
struct Ray {
  int diagonal;
  detail::IVec direction;
};

// The diagonals incident to v, as rays in the corner's counter-clockwise order.
std::vector<Ray> incident_rays(const Shape& shape, const detail::Corner& c, VertexRef v,
                               const std::vector<Cut>& diagonals) {
  std::vector<Ray> rays;
  for (std::size_t i = 0; i < diagonals.size(); ++i) {
    const Cut& d = diagonals[i];
    if (!(d.from == v) && !(d.to == v)) continue;
    const VertexRef other = d.from == v ? d.to : d.from;
    rays.push_back({static_cast<int>(i), detail::grid_vertex(shape, other) - c.apex});
  }
  std::sort(rays.begin(), rays.end(), [&](const Ray& a, const Ray& b) {
    if (c.before(a.direction, b.direction)) return true;
    if (c.before(b.direction, a.direction)) return false;
    return a.diagonal < b.diagonal;
  });
  return rays;
}

}  // namespace

bool resolves(const Shape& shape, VertexRef v, const std::vector<Cut>& cuts) {
  const detail::Corner c = detail::corner(shape, v);
  if (!c.reflex()) return true;
  std::vector<detail::IVec> directions;
  for (const Ray& r : incident_rays(shape, c, v, cuts)) directions.push_back(r.direction);
  return detail::splits_into_non_reflex(c, directions);
}

namespace detail {

std::optional<Corner> reflex_wedge(const Shape& shape, VertexRef v, const std::vector<Cut>& cuts) {
  const Corner c = corner(shape, v);
  if (!c.reflex()) return std::nullopt;
  IVec from = c.out;
  for (const Ray& r : incident_rays(shape, c, v, cuts)) {
    if (!c.inside(r.direction)) continue;
    if (!at_most_pi(from, r.direction)) return Corner{c.apex, from, r.direction};
    from = r.direction;
  }
  if (!at_most_pi(from, c.in)) return Corner{c.apex, from, c.in};
  return std::nullopt;
}

}  // namespace detail

std::vector<CutSet> minimum_cut_sets(const Shape& shape, VertexRef v, const std::vector<Cut>& diagonals) {
  const detail::Corner c = detail::corner(shape, v);
  std::vector<CutSet> sets;
  if (!c.reflex()) return sets;
  const std::vector<Ray> rays = incident_rays(shape, c, v, diagonals);
  std::vector<char> alone(rays.size(), 0);
  for (std::size_t i = 0; i < rays.size(); ++i) {
    alone[i] = detail::splits_into_non_reflex(c, {rays[i].direction}) ? 1 : 0;
    if (alone[i]) sets.push_back({v, {rays[i].diagonal}});
  }
  // A pair is minimum only when neither of its diagonals resolves v alone.
  for (std::size_t i = 0; i < rays.size(); ++i) {
    if (alone[i] || !detail::at_most_pi(c.out, rays[i].direction)) continue;
    for (std::size_t j = i + 1; j < rays.size(); ++j) {
      if (alone[j]) continue;
      if (!detail::at_most_pi(rays[i].direction, rays[j].direction)) break;
      if (!detail::at_most_pi(rays[j].direction, c.in)) continue;
      std::vector<int> pair = {rays[i].diagonal, rays[j].diagonal};
      std::sort(pair.begin(), pair.end());
      sets.push_back({v, pair});
    }
  }
  std::sort(sets.begin(), sets.end(), [](const CutSet& a, const CutSet& b) { return a.diagonals < b.diagonals; });
  return sets;
}

}  // namespace alphadecomp
