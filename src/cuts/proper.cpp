// Which CDT diagonals of P~ are proper diagonals of P. P~ drops pocket
// vertices, so its diagonals can cross the pockets of P; every candidate is
// tested exactly against P's edges through a uniform grid.
#include <algorithm>
#include <cmath>

#include "alphadecomp/cuts.hpp"
#include "cuts/internal.hpp"

namespace alphadecomp {
namespace {

using detail::operator-;
using detail::i64;
using detail::IVec;

int sign(i64 v) { return (v > 0) - (v < 0); }
i64 orient(const IPoint& a, const IPoint& b, const IPoint& c) { return detail::cross(b - a, c - a); }
bool in_box(const IPoint& a, const IPoint& b, const IPoint& p) {
  return std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= p.y &&
         p.y <= std::max(a.y, b.y);
}
// Closed segments ab and cd share at least one point.
bool segments_meet(const IPoint& a, const IPoint& b, const IPoint& c, const IPoint& d) {
  const int d1 = sign(orient(c, d, a));
  const int d2 = sign(orient(c, d, b));
  const int d3 = sign(orient(a, b, c));
  const int d4 = sign(orient(a, b, d));
  if (d1 * d2 < 0 && d3 * d4 < 0) return true;
  return (d1 == 0 && in_box(c, d, a)) || (d2 == 0 && in_box(c, d, b)) || (d3 == 0 && in_box(a, b, c)) ||
         (d4 == 0 && in_box(a, b, d));
}

struct Edge {
  IPoint a, b;
};

}  // namespace

namespace detail {

struct ProperDiagonals::Grid {
 public:
  explicit Grid(std::vector<Edge> edges) : edges_(std::move(edges)), seen_(edges_.size(), 0) {
    i64 x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    if (!edges_.empty()) {
      x0 = x1 = edges_[0].a.x;
      y0 = y1 = edges_[0].a.y;
    }
    for (const Edge& e : edges_) {
      for (const IPoint& p : {e.a, e.b}) {
        x0 = std::min(x0, p.x), x1 = std::max(x1, p.x);
        y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
      }
    }
    ox_ = static_cast<double>(x0);
    oy_ = static_cast<double>(y0);
    const double extent = static_cast<double>(std::max<i64>({x1 - x0, y1 - y0, 1}));
    // About one edge per cell on average.
    const double per_side = std::max(1.0, std::ceil(std::sqrt(static_cast<double>(edges_.size()))));
    cell_ = extent / per_side;
    nx_ = static_cast<int>(std::floor(static_cast<double>(x1 - x0) / cell_)) + 1;
    ny_ = static_cast<int>(std::floor(static_cast<double>(y1 - y0) / cell_)) + 1;
    cells_.resize(static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_));
    for (std::size_t i = 0; i < edges_.size(); ++i)
      visit(edges_[i].a, edges_[i].b, [&](std::vector<int>& cell) {
        cell.push_back(static_cast<int>(i));
        return false;
      });
  }

  // Whether some edge other than those incident to a or b touches segment ab.
  bool touched(const IPoint& a, const IPoint& b) {
    ++stamp_;
    return visit(a, b, [&](std::vector<int>& cell) {
      for (int i : cell) {
        if (seen_[static_cast<std::size_t>(i)] == stamp_) continue;
        seen_[static_cast<std::size_t>(i)] = stamp_;
        const Edge& e = edges_[static_cast<std::size_t>(i)];
        if (e.a == a || e.b == a || e.a == b || e.b == b) continue;
        if (segments_meet(a, b, e.a, e.b)) return true;
      }
      return false;
    });
  }

 private:
  // Every cell the segment passes through, column by column; the row range of
  // each column is padded so that touching a cell border counts for both sides.
  // Stops, returning true, when f does: most candidates that are not proper
  // are blocked many times over, and the walk need not go on.
  template <class F>
  bool visit(const IPoint& p, const IPoint& q, F&& f) {
    double ax = (static_cast<double>(p.x) - ox_) / cell_, ay = (static_cast<double>(p.y) - oy_) / cell_;
    double bx = (static_cast<double>(q.x) - ox_) / cell_, by = (static_cast<double>(q.y) - oy_) / cell_;
    if (ax > bx) std::swap(ax, bx), std::swap(ay, by);
    const double pad = 1e-7;
    const int c0 = clamp_x(static_cast<int>(std::floor(ax - pad)));
    const int c1 = clamp_x(static_cast<int>(std::floor(bx + pad)));
    for (int c = c0; c <= c1; ++c) {
      const double lo = std::max(ax, static_cast<double>(c));
      const double hi = std::min(bx, static_cast<double>(c + 1));
      double ya = ay, yb = by;
      if (bx > ax) {
        const double slope = (by - ay) / (bx - ax);
        ya = ay + slope * (lo - ax);
        yb = ay + slope * (hi - ax);
      }
      if (ya > yb) std::swap(ya, yb);
      const int r0 = clamp_y(static_cast<int>(std::floor(ya - pad)));
      const int r1 = clamp_y(static_cast<int>(std::floor(yb + pad)));
      for (int r = r0; r <= r1; ++r)
        if (f(cells_[static_cast<std::size_t>(r) * static_cast<std::size_t>(nx_) + static_cast<std::size_t>(c)])) return true;
    }
    return false;
  }
  [[nodiscard]] int clamp_x(int c) const { return std::clamp(c, 0, nx_ - 1); }
  [[nodiscard]] int clamp_y(int r) const { return std::clamp(r, 0, ny_ - 1); }

  std::vector<Edge> edges_;
  std::vector<unsigned> seen_;
  unsigned stamp_ = 0;
  double ox_ = 0, oy_ = 0, cell_ = 1;
  int nx_ = 1, ny_ = 1;
  std::vector<std::vector<int>> cells_;
};

ProperDiagonals::ProperDiagonals(const Shape& shape) : shape_(shape) {
  const IPolygon ip = to_grid(shape.grid, shape.polygon);
  std::vector<Edge> edges;
  for (std::size_t k = 0; k < shape.polygon.boundary_count(); ++k) {
    const IRing& r = k == 0 ? ip.outer : ip.holes[k - 1];
    for (std::size_t i = 0; i < r.size(); ++i) edges.push_back({r[i], r[(i + 1) % r.size()]});
  }
  grid_ = std::make_unique<Grid>(std::move(edges));
}

ProperDiagonals::~ProperDiagonals() = default;

bool ProperDiagonals::operator()(VertexRef s, VertexRef t) {
  if (s == t) return false;
  const Corner cs = corner(shape_, s);
  const Corner ct = corner(shape_, t);
  // Leaving both endpoints into the interior rules out the incident edges
  // and the exterior; then no other edge may be touched.
  if (!cs.inside(ct.apex - cs.apex) || !ct.inside(cs.apex - ct.apex)) return false;
  return !grid_->touched(cs.apex, ct.apex);
}

}  // namespace detail

std::vector<char> proper_diagonals(const Shape& shape, const std::vector<VertexPair>& pairs) {
  detail::ProperDiagonals proper(shape);
  std::vector<char> out(pairs.size(), 0);
  for (std::size_t i = 0; i < pairs.size(); ++i) out[i] = proper(pairs[i].first, pairs[i].second) ? 1 : 0;
  return out;
}

}  // namespace alphadecomp
