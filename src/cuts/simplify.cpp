// Section 5.1: the simplified polygon P~ and its scored candidate cuts.
#include <algorithm>
#include <cmath>
#include <string>

#include "alphadecomp/cuts.hpp"
#include "alphadecomp/errors.hpp"
#include "cuts/internal.hpp"

namespace alphadecomp {
namespace {

void check_feature_set(const Polygon& p, const FeatureSet& features) {
  const auto& in_pocket = features.in_pocket;
  if (!in_pocket.empty() && in_pocket.size() != p.boundary_count())
    throw InputError("feature set has pocket flags for " + std::to_string(in_pocket.size()) +
                     " boundaries, P has " + std::to_string(p.boundary_count()));
  for (std::size_t k = 0; k < in_pocket.size(); ++k) {
    if (in_pocket[k].size() != p.boundary(k).size())
      throw InputError("feature set pocket flags of boundary " + std::to_string(k) + " do not match its size");
  }
  for (const Feature& f : features.minima) {
    const bool ok = f.vertex.boundary >= 0 && static_cast<std::size_t>(f.vertex.boundary) < p.boundary_count() &&
                    f.vertex.index >= 0 &&
                    static_cast<std::size_t>(f.vertex.index) < p.boundary(static_cast<std::size_t>(f.vertex.boundary)).size();
    if (!ok) throw InputError("pocket minimum outside P", {}, 0, f.vertex.index);
    if (!std::isfinite(f.concavity) || f.concavity < 0) throw InputError("pocket minimum with invalid concavity");
    if (f.parent < -1 || f.parent >= static_cast<int>(features.minima.size()))
      throw InputError("pocket minimum with a parent that does not exist");
  }
}

}  // namespace

namespace detail {

Point grid_centroid(const Shape& shape) {
  const Point c = area_centroid(shape.polygon);
  return {(c.x - shape.grid.origin_x) * shape.grid.scale, (c.y - shape.grid.origin_y) * shape.grid.scale};
}

InvariantOrder::InvariantOrder(const Shape& shape) {
  const Point c = area_centroid(shape.polygon);
  std::vector<std::pair<double, VertexRef>> by_radius;
  for (std::size_t k = 0; k < shape.polygon.boundary_count(); ++k) {
    const Ring& ring = shape.polygon.boundary(k);
    rank_.emplace_back(ring.size(), 0);
    for (std::size_t i = 0; i < ring.size(); ++i)
      by_radius.emplace_back(distance(ring[i], c), VertexRef{static_cast<int>(k), static_cast<int>(i)});
  }
  std::sort(by_radius.begin(), by_radius.end());
  for (std::size_t r = 0; r < by_radius.size(); ++r) {
    const VertexRef v = by_radius[r].second;
    rank_[static_cast<std::size_t>(v.boundary)][static_cast<std::size_t>(v.index)] = static_cast<int>(r);
  }
}

int InvariantOrder::rank(VertexRef v) const {
  return rank_[static_cast<std::size_t>(v.boundary)][static_cast<std::size_t>(v.index)];
}

std::pair<int, int> InvariantOrder::rank(const Cut& c) const { return std::minmax(rank(c.from), rank(c.to)); }

std::vector<std::pair<int, int>> InvariantOrder::rank(const CutSet& s, const std::vector<Cut>& diagonals) const {
  std::vector<std::pair<int, int>> out;
  for (int d : s.diagonals) out.push_back(rank(diagonals[static_cast<std::size_t>(d)]));
  std::sort(out.begin(), out.end());
  return out;
}

Cut scored_cut(const Shape& shape, const FeatureIndex& index, VertexRef s, VertexRef t) {
  if (t < s) std::swap(s, t);
  Cut c;
  c.from = s;
  c.to = t;
  c.a = shape.polygon.boundary(static_cast<std::size_t>(s.boundary))[static_cast<std::size_t>(s.index)];
  c.b = shape.polygon.boundary(static_cast<std::size_t>(t.boundary))[static_cast<std::size_t>(t.index)];
  const double length = distance(c.a, c.b) / shape.diameter;
  c.score = (index.concavity(s) + index.concavity(t)) / length;
  return c;
}

}  // namespace detail

SimplifiedPolygon simplified_polygon(const Shape& shape, const FeatureSet& features) {
  const Polygon& p = shape.polygon;
  check_feature_set(p, features);
  std::vector<std::vector<char>> keep(p.boundary_count());
  for (std::size_t k = 0; k < p.boundary_count(); ++k) {
    keep[k].assign(p.boundary(k).size(), 1);
    if (!features.in_pocket.empty())
      for (std::size_t i = 0; i < keep[k].size(); ++i) keep[k][i] = features.in_pocket[k][i] ? 0 : 1;
  }
  for (const Feature& f : features.minima)
    keep[static_cast<std::size_t>(f.vertex.boundary)][static_cast<std::size_t>(f.vertex.index)] = 1;
  SimplifiedPolygon s;
  s.rings.resize(p.boundary_count());
  for (std::size_t k = 0; k < keep.size(); ++k) {
    for (std::size_t i = 0; i < keep[k].size(); ++i)
      if (keep[k][i]) s.rings[k].push_back(static_cast<int>(i));
    if (s.rings[k].size() < 3) s.rings[k].clear();
  }
  return s;
}

Cut make_cut(const Shape& shape, const FeatureSet& features, VertexRef s, VertexRef t) {
  detail::grid_vertex(shape, s);
  detail::grid_vertex(shape, t);
  return detail::scored_cut(shape, detail::FeatureIndex(features), s, t);
}

CandidateCuts candidate_cuts(const Shape& shape, const FeatureSet& features) {
  if (!(shape.diameter > 0)) throw InputError("shape has no diameter; normalise it first");
  const SimplifiedPolygon simplified = simplified_polygon(shape, features);
  const std::vector<VertexPair> pairs = cdt_diagonals(shape, simplified);
  const std::vector<char> proper = proper_diagonals(shape, pairs);
  const detail::FeatureIndex index(features);
  CandidateCuts out;
  out.candidates = static_cast<int>(pairs.size());
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    if (proper[i])
      out.cuts.push_back(detail::scored_cut(shape, index, pairs[i].first, pairs[i].second));
    else
      ++out.improper;
  }
  return out;
}

}  // namespace alphadecomp
