// The alpha-bridges at every alpha >= alpha_min from the segment Voronoi
// diagram of a subset S of P's sites, which on pixel outlines holds about a
// third of them (a vertex per pixel of staircase, while the bridges only see
// the staircase's outer corners and its long runs).
//
// Why the bridges are those of the full diagram, bit for bit. Let
// r_min = alpha_min D / 2, w = r_min / 3 and rho = r_min - w. S holds
//  (R1) every site of P (vertex or open edge) that some empty disc of radius
//       >= rho outside P touches; a disc of radius rho then touches it too.
//       Tested conservatively: a reflex vertex is never touched; an edge is
//       left out only when a vertex near it along the ring lies strictly
//       inside every disc of radius rho tangent to the edge from outside
//       (the discs centred on the segment [a + rho n, b + rho n] all contain
//       a point exactly when the two end discs do); every other site stays.
//  (R2) some site within w of every point of the boundary.
// Let x lie outside P at clearance s >= r_min from S. By (R2) its clearance
// c from P is at least s - w >= rho, so by (R1) all its nearest sites of P
// are in S, and s = c with the same nearest sites. So outside P, at
// clearances >= r_min, both diagrams have the same edges and vertices, formed
// by the same sites; closed_forms.cpp turns them into the same numbers, and
// Boost's predicates see the same coordinates in the same frame. A point
// inside P at clearance s >= r_min from S lies at depth >= s - w >= rho, so a
// raster of P with cells far smaller than rho tells the two kinds apart.
//
// What S lacks is the tree that orients each edge away from its root: it runs
// through clearances below r_min. For the outer boundary the orientation
// follows from the pocket itself. Closed by the bridge, the pocket's chain
// encloses a bounded region outside P, of signed area -R < 0, and the other
// chain encloses P and that region, of signed area A + R, where A is P's
// outer area: "area < A / 2" names the pocket with a margin of A / 2 whatever
// its size. On each side of an edge's turning point its clearance is
// monotone, so the part at clearance >= r_min lies on one edge of the full
// diagram and has one orientation.
//
// The rest is checked, and any doubt builds the full diagram instead
// (proxy_bridges() returns nullopt): a bridge in a hole (there the root is
// the hole's largest empty circle); a bridge on the bisector of two edges
// (the only closed form that reads the Voronoi vertices) unless both its
// vertices lie outside P at clearance >= r_min; a point on a raster cell that
// the boundary crosses; an infinite edge at a segment site; S with more than
// kProxyMaxShare of P's sites.
#include "medial/proxy.hpp"

#include <boost/polygon/voronoi.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <deque>
#include <exception>
#include <limits>
#include <memory>
#include <vector>

#include "alphadecomp/errors.hpp"
#include "alphadecomp/limits.hpp"
#include "geometry/exact.hpp"
#include "medial/axis.hpp"
#include "medial/circle_events.hpp"
#include "medial/interval_index.hpp"
#include "medial/query.hpp"

namespace alphadecomp::medial {

namespace {

namespace bp = boost::polygon;
using CoordinateTraits = bp::detail::voronoi_ctype_traits<int>;
using VoronoiBuilder = bp::voronoi_builder<int, CoordinateTraits, LocalFramePredicates<CoordinateTraits>>;
using Diagram = bp::voronoi_diagram<double>;

// Thrown inside this file when the reduced diagram cannot vouch for a bridge.
struct Unsure {};
// A limit of limits.hpp was reached: the full diagram would reach it too.
struct Refused {
  InputError error;
};

double dist(const IPoint& a, const IPoint& b) {
  return std::hypot(static_cast<double>(a.x - b.x), static_cast<double>(a.y - b.y));
}

// ------------------------------------------------------------ the sites of S

struct Selection {
  // Per boundary: edge i (vertex i to i+1) is a segment site; vertex i is a
  // site (on its own, or as the end of a segment site).
  std::vector<std::vector<char>> segment;
  std::vector<std::vector<char>> point;
  std::size_t sites = 0;
};

// (R1) for edge i of ring g: true unless a vertex near it lies strictly
// inside both discs of radius rho tangent to it at its ends from outside
// (the right-hand side: P's interior is to the left of every boundary).
bool edge_may_be_touched(const std::vector<IPoint>& g, int i, double rho) {
  const int n = static_cast<int>(g.size());
  const IPoint& a = g[i];
  const IPoint& b = g[(i + 1) % n];
  const double dx = static_cast<double>(b.x - a.x), dy = static_cast<double>(b.y - a.y);
  const double len = std::hypot(dx, dy);
  // u lies strictly inside the disc of radius rho tangent at p iff
  // |u - p|^2 < 2 rho n.(u - p); the factor keeps rounding on the safe side.
  auto inside = [&](const IPoint& u, const IPoint& p) {
    const double vx = static_cast<double>(u.x - p.x), vy = static_cast<double>(u.y - p.y);
    return (vx * vx + vy * vy) * len * (1 + 1e-9) < 2 * rho * (vx * dy - vy * dx);
  };
  for (int k : {-1, 2, -2, 3}) {
    if (n <= 4 && (k == -2 || k == 3)) continue;
    const IPoint& u = g[((i + k) % n + n) % n];
    if (inside(u, a) && inside(u, b)) return false;
  }
  return true;
}

// (R2) for the stretch of ring g from kept vertex s to kept vertex t (t
// after s, wrapping): a bound on the distance from its points to {g[s], g[t]}.
// A point at arc length l from edge end p is within d_p + l of the set.
double stretch_reach(const std::vector<IPoint>& g, int s, int t) {
  const int n = static_cast<int>(g.size());
  auto d = [&](int m) {
    if (m % n == s || m % n == t) return 0.0;
    return std::min(dist(g[m % n], g[s]), dist(g[m % n], g[t]));
  };
  double worst = 0;
  double here = d(s);
  for (int k = s; k != (t < s ? t + n : t); ++k) {
    const double len = dist(g[k % n], g[(k + 1) % n]);
    const double next = d(k + 1);
    worst = std::max(worst, (here + next + len) / 2);
    here = next;
  }
  return worst;
}

Selection select_sites(const Rings& rings, double rho, double w) {
  Selection sel;
  sel.segment.resize(rings.size());
  sel.point.resize(rings.size());
  for (std::size_t k = 0; k < rings.size(); ++k) {
    const auto& g = rings[k];
    const int n = static_cast<int>(g.size());
    auto& seg = sel.segment[k];
    auto& pt = sel.point[k];
    seg.assign(n, 0);
    pt.assign(n, 0);
    for (int i = 0; i < n; ++i) {
      // Convex and flat vertices may be touched; reflex ones never.
      pt[i] = exact::orient(g[(i + n - 1) % n], g[i], g[(i + 1) % n]) >= 0;
      seg[i] = edge_may_be_touched(g, i, rho);
    }
    for (int i = 0; i < n; ++i)
      if (seg[i]) pt[i] = pt[(i + 1) % n] = 1;
    int first = -1;
    for (int i = 0; i < n && first < 0; ++i)
      if (pt[i]) first = i;
    if (first < 0) {
      // No vertex of this boundary qualifies (a small hole): keep all of it.
      seg.assign(n, 1);
      pt.assign(n, 1);
      continue;
    }
    // (R2): a stretch between kept vertices that reaches too far keeps all
    // its vertices, and its edges longer than 2w.
    int s = first;
    do {
      int t = (s + 1) % n;
      while (!pt[t]) t = (t + 1) % n;
      if (stretch_reach(g, s, t) > w) {
        for (int m = s; m % n != t; ++m) {
          pt[m % n] = 1;
          if (dist(g[m % n], g[(m + 1) % n]) > 2 * w) seg[m % n] = 1;
        }
      }
      s = t;
    } while (s != first);
    for (int i = 0; i < n; ++i) sel.sites += static_cast<std::size_t>(pt[i]) + static_cast<std::size_t>(seg[i]);
  }
  return sel;
}

// ------------------------------------------------------------ inside or outside P

// P on a raster of cells of side h: a cell the boundary may cross is
// unknown, every other cell lies wholly inside or outside P.
class Raster {
 public:
  enum Cell : std::uint8_t { kOutside = 0, kInside = 1, kUnknown = 2 };

  Raster(const Rings& rings, double h) : h_(h) {
    std::int64_t min_x = std::numeric_limits<std::int64_t>::max(), min_y = min_x;
    std::int64_t max_x = std::numeric_limits<std::int64_t>::min(), max_y = max_x;
    for (const auto& g : rings)
      for (const IPoint& p : g) {
        min_x = std::min(min_x, p.x);
        min_y = std::min(min_y, p.y);
        max_x = std::max(max_x, p.x);
        max_y = std::max(max_y, p.y);
      }
    ox_ = static_cast<double>(min_x) - h;
    oy_ = static_cast<double>(min_y) - h;
    // Capped before the conversion; run() refuses a raster this large.
    const double cap = static_cast<double>(std::int64_t{1} << 40);
    nx_ = static_cast<std::int64_t>(std::min(cap, static_cast<double>(max_x - min_x) / h)) + 3;
    ny_ = static_cast<std::int64_t>(std::min(cap, static_cast<double>(max_y - min_y) / h)) + 3;
  }

  [[nodiscard]] double cells() const { return static_cast<double>(nx_) * static_cast<double>(ny_); }

  void fill(const Rings& rings) {
    cell_.assign(static_cast<std::size_t>(nx_ * ny_), kOutside);
    std::vector<std::pair<std::int64_t, double>> hits;  // (row, x) where an edge crosses a row's centre line
    for (const auto& g : rings) {
      const std::size_t n = g.size();
      for (std::size_t i = 0; i < n; ++i) {
        const IPoint& p = g[i];
        const IPoint& q = g[(i + 1) % n];
        mark(p, q);
        if (p.y == q.y) continue;
        const double py = static_cast<double>(p.y), qy = static_cast<double>(q.y);
        const std::int64_t j0 = std::max<std::int64_t>(0, row(std::min(py, qy)) - 1);
        const std::int64_t j1 = std::min(ny_ - 1, row(std::max(py, qy)) + 1);
        for (std::int64_t j = j0; j <= j1; ++j) {
          const double yc = oy_ + (static_cast<double>(j) + 0.5) * h_;
          if ((py > yc) == (qy > yc)) continue;
          const double px = static_cast<double>(p.x), qx = static_cast<double>(q.x);
          hits.emplace_back(j, px + (yc - py) * (qx - px) / (qy - py));
        }
      }
    }
    std::sort(hits.begin(), hits.end());
    // Each row: a cell centre is inside iff an odd number of crossings lie to
    // its right. Crossings never fall in a cell that is not unknown.
    // Each row has an even number of crossings (half-open in y), so a centre
    // left of the first or right of the last is outside: only the cells
    // from just before the first to just after the last are visited.
    std::size_t k = 0;
    while (k < hits.size()) {
      const std::int64_t j = hits[k].first;
      std::size_t end = k;
      while (end < hits.size() && hits[end].first == j) ++end;
      std::size_t left = k;  // crossings left of the current centre
      const std::int64_t i0 = std::max<std::int64_t>(0, col(hits[k].second) - 1);
      const std::int64_t i1 = std::min(nx_, col(hits[end - 1].second) + 2);
      for (std::int64_t i = i0; i < i1; ++i) {
        const double xc = ox_ + (static_cast<double>(i) + 0.5) * h_;
        while (left < end && hits[left].second <= xc) ++left;
        std::uint8_t& c = cell_[static_cast<std::size_t>(j * nx_ + i)];
        if (c != kUnknown && (end - left) % 2 == 1) c = kInside;
      }
      k = end;
    }
  }

  [[nodiscard]] Cell at(double x, double y) const {
    const double fx = std::floor((x - ox_) / h_), fy = std::floor((y - oy_) / h_);
    if (!(fx >= 0 && fy >= 0 && fx < static_cast<double>(nx_) && fy < static_cast<double>(ny_))) return kOutside;
    return static_cast<Cell>(cell_[static_cast<std::size_t>(static_cast<std::int64_t>(fy) * nx_ +
                                                            static_cast<std::int64_t>(fx))]);
  }

 private:
  std::int64_t col(double x) const { return static_cast<std::int64_t>(std::floor((x - ox_) / h_)); }
  std::int64_t row(double y) const { return static_cast<std::int64_t>(std::floor((y - oy_) / h_)); }

  // Every cell that the edge's pieces of length <= h / 4 (one piece if the
  // edge is axis-parallel) may touch, by the pieces' bounding boxes.
  void mark(const IPoint& p, const IPoint& q) {
    const double px = static_cast<double>(p.x), py = static_cast<double>(p.y);
    const double dx = static_cast<double>(q.x) - px, dy = static_cast<double>(q.y) - py;
    const std::int64_t pieces =
        (dx == 0 || dy == 0) ? 1 : std::max<std::int64_t>(1, static_cast<std::int64_t>(std::ceil(4 * std::hypot(dx, dy) / h_)));
    for (std::int64_t s = 0; s < pieces; ++s) {
      const double t0 = static_cast<double>(s) / static_cast<double>(pieces);
      const double t1 = static_cast<double>(s + 1) / static_cast<double>(pieces);
      const double ax = px + t0 * dx, ay = py + t0 * dy, bx = px + t1 * dx, by = py + t1 * dy;
      const std::int64_t i0 = std::max<std::int64_t>(0, col(std::min(ax, bx)));
      const std::int64_t i1 = std::min(nx_ - 1, col(std::max(ax, bx)));
      const std::int64_t j0 = std::max<std::int64_t>(0, row(std::min(ay, by)));
      const std::int64_t j1 = std::min(ny_ - 1, row(std::max(ay, by)));
      for (std::int64_t j = j0; j <= j1; ++j)
        for (std::int64_t i = i0; i <= i1; ++i) cell_[static_cast<std::size_t>(j * nx_ + i)] = kUnknown;
    }
  }

  double h_;
  double ox_ = 0, oy_ = 0;
  std::int64_t nx_ = 0, ny_ = 0;
  std::vector<std::uint8_t> cell_;
};

// P's edges bucketed by the cells of a square grid that their bounding boxes meet.
class EdgeGrid {
 public:
  EdgeGrid(const Rings& rings, double h) : h_(h) {
    min_x_ = min_y_ = std::numeric_limits<double>::infinity();
    double max_x = -min_x_, max_y = -min_y_;
    for (const auto& g : rings)
      for (const IPoint& p : g) {
        min_x_ = std::min(min_x_, static_cast<double>(p.x));
        min_y_ = std::min(min_y_, static_cast<double>(p.y));
        max_x = std::max(max_x, static_cast<double>(p.x));
        max_y = std::max(max_y, static_cast<double>(p.y));
      }
    nx_ = static_cast<std::int64_t>((max_x - min_x_) / h_) + 1;
    ny_ = static_cast<std::int64_t>((max_y - min_y_) / h_) + 1;
    // Long diagonal edges meet many cells: past a few per edge, build the
    // full diagram instead.
    double count = 0, edges = 0;
    for (const auto& g : rings) {
      for (std::size_t i = 0; i < g.size(); ++i) {
        const IPoint& p = g[i];
        const IPoint& q = g[(i + 1) % g.size()];
        count += static_cast<double>(col(static_cast<double>(std::max(p.x, q.x))) -
                                     col(static_cast<double>(std::min(p.x, q.x))) + 1) *
                 static_cast<double>(row(static_cast<double>(std::max(p.y, q.y))) -
                                     row(static_cast<double>(std::min(p.y, q.y))) + 1);
        edges += 1;
      }
    }
    if (count > 16 * edges + 65536) throw Unsure{};
    std::vector<std::pair<std::int64_t, std::pair<int, int>>> entries;
    for (std::size_t k = 0; k < rings.size(); ++k) {
      const auto& g = rings[k];
      for (std::size_t i = 0; i < g.size(); ++i) {
        const IPoint& p = g[i];
        const IPoint& q = g[(i + 1) % g.size()];
        for (std::int64_t j = row(static_cast<double>(std::min(p.y, q.y))); j <= row(static_cast<double>(std::max(p.y, q.y))); ++j)
          for (std::int64_t c = col(static_cast<double>(std::min(p.x, q.x))); c <= col(static_cast<double>(std::max(p.x, q.x))); ++c)
            entries.push_back({j * nx_ + c, {static_cast<int>(k), static_cast<int>(i)}});
      }
    }
    std::sort(entries.begin(), entries.end());
    start_.assign(static_cast<std::size_t>(nx_ * ny_ + 1), 0);
    for (const auto& e : entries) ++start_[static_cast<std::size_t>(e.first) + 1];
    for (std::size_t c = 1; c < start_.size(); ++c) start_[c] += start_[c - 1];
    ids_.reserve(entries.size());
    for (const auto& e : entries) ids_.push_back(e.second);
  }

  // Calls f(boundary, edge) for every edge whose bounding box meets the
  // square of half-side `radius` around (x, y); an edge may come more than once.
  template <typename F>
  void near(double x, double y, double radius, F&& f) const {
    const std::int64_t i0 = std::max<std::int64_t>(0, col(x - radius)), i1 = std::min(nx_ - 1, col(x + radius));
    const std::int64_t j0 = std::max<std::int64_t>(0, row(y - radius)), j1 = std::min(ny_ - 1, row(y + radius));
    for (std::int64_t j = j0; j <= j1; ++j)
      for (std::int64_t i = i0; i <= i1; ++i)
        for (std::size_t k = start_[static_cast<std::size_t>(j * nx_ + i)]; k < start_[static_cast<std::size_t>(j * nx_ + i) + 1]; ++k)
          f(ids_[k].first, ids_[k].second);
  }

 private:
  std::int64_t col(double x) const {
    return std::clamp<std::int64_t>(static_cast<std::int64_t>(std::floor((x - min_x_) / h_)), 0, nx_ - 1);
  }
  std::int64_t row(double y) const {
    return std::clamp<std::int64_t>(static_cast<std::int64_t>(std::floor((y - min_y_) / h_)), 0, ny_ - 1);
  }

  double h_;
  double min_x_, min_y_;
  std::int64_t nx_ = 0, ny_ = 0;
  std::vector<std::size_t> start_;
  std::vector<std::pair<int, int>> ids_;
};

// ------------------------------------------------------------ the reduced diagram

struct HoleRoot {
  bool found = false;
  double c = 0, runner_up = 0;
  double x = 0, y = 0;    // grid units
  double bx = 0, by = 0;  // Boost's coordinates, for the tie-break
  std::vector<int> crossings;
};

// An edge of S's diagram between two sites of one boundary, none of them a
// reflex vertex, filled in the direction of one of its half-edges (stored).
struct ProxyEdge {
  EdgeEnds ends;
  AxisEdge stored;
  int flipped = -1;  // the same edge filled from its twin, in Proxy::flipped_, once needed
  bool infinite_at_segment = false;
  // Per side of t = 0 in the stored direction (0: t < 0, 1: t >= 0; an edge
  // between two edges has one side): -1 unknown, 0 as stored, 1 flipped.
  std::int8_t orientation[2] = {-1, -1};
};

class Proxy {
 public:
  Proxy(const Shape& shape, const std::vector<double>& alphas, double max_share)
      : shape_(shape), alphas_(alphas), max_share_(max_share) {}

  std::vector<std::vector<AlphaBridge>> run() {
    frame_ = load_rings(shape_, rings_);
    double alpha_min = std::numeric_limits<double>::infinity();
    for (double a : alphas_) {
      if (!std::isfinite(a) || a <= 0) throw Unsure{};
      alpha_min = std::min(alpha_min, a);
    }
    r_min_ = grid_radius(shape_.diameter, shape_.grid, alpha_min);
    const double w = r_min_ / 3, rho = r_min_ - w;
    sel_ = select_sites(rings_, rho, w);
    std::size_t all = 0;
    for (const auto& g : rings_) all += 2 * g.size();
    if (static_cast<double>(sel_.sites) > max_share_ * static_cast<double>(all)) throw Unsure{};
    // Points of the axis at clearance >= r_min lie at least rho from the
    // boundary; a raster cell of side h = rho / 2 that the boundary may touch
    // lies within sqrt(2) (h + h / 4) < rho of it.
    raster_ = std::make_unique<Raster>(rings_, rho / 2);
    if (!(raster_->cells() <= 4194304.0)) throw Unsure{};
    raster_->fill(rings_);
    build_diagram(sel_);
    outer_area_prefix();

    std::vector<std::vector<AlphaBridge>> out;
    out.reserve(alphas_.size());
    std::uint64_t kept = 0;
    for (double a : alphas_) {
      out.push_back(bridges_at(a));
      kept += out.back().size();
      try {
        check_bridge_count(kept, alphas_.size());
      } catch (const InputError& e) {
        throw Refused{e};
      }
    }
    return out;
  }

 private:
  // ------------------------------------------------------------ diagram
  void build_diagram(const Selection& sel) {
    VoronoiBuilder builder;
    std::vector<SiteRef> source;  // per Boost source index
    for (std::size_t k = 0; k < rings_.size(); ++k) {
      const auto& g = rings_[k];
      const int n = static_cast<int>(g.size());
      for (int i = 0; i < n; ++i) {
        if (!sel.segment[k][i]) continue;
        const IPoint& a = g[i];
        const IPoint& b = g[(i + 1) % n];
        builder.insert_segment(frame_.boost_x(a), frame_.boost_y(a), frame_.boost_x(b), frame_.boost_y(b));
        source.push_back({static_cast<int>(k), i, false});
      }
      for (int i = 0; i < n; ++i) {
        if (!sel.point[k][i] || sel.segment[k][i] || sel.segment[k][(i + n - 1) % n]) continue;
        builder.insert_point(frame_.boost_x(g[i]), frame_.boost_y(g[i]));
        source.push_back({static_cast<int>(k), i, true});
      }
    }
    Diagram vd;
    builder.construct(&vd);

    std::vector<SiteRef> cell_site(vd.cells().size());
    std::vector<char> reflex_point(vd.cells().size(), 0);
    for (std::size_t c = 0; c < vd.cells().size(); ++c) {
      const auto& cell = vd.cells()[c];
      SiteRef s = source[cell.source_index()];
      if (cell.contains_point() && !s.point) {
        s.point = true;
        if (cell.source_category() == bp::SOURCE_CATEGORY_SEGMENT_END_POINT)
          s.index = (s.index + 1) % static_cast<int>(rings_[s.boundary].size());
      }
      cell_site[c] = s;
      if (s.point) {
        const auto& g = rings_[s.boundary];
        const int n = static_cast<int>(g.size());
        reflex_point[c] = exact::orient(g[(s.index + n - 1) % n], g[s.index], g[(s.index + 1) % n]) < 0;
      }
    }
    auto cell_id = [&](const Diagram::cell_type* c) { return static_cast<std::size_t>(c - vd.cells().data()); };
    if (rings_.size() > 1) find_hole_roots(vd, cell_site);

    const auto& edges = vd.edges();
    // Reserved, not grown: a run's fresh pages cost more than its arithmetic.
    edges_.reserve(edges.size() / 2);
    for (std::size_t i = 0; i < edges.size(); i += 2) {
      const auto& e = edges[i];
      if (!e.is_primary()) continue;
      const std::size_t ca = cell_id(e.cell()), cb = cell_id(e.twin()->cell());
      // A reflex vertex is never a nearest site outside P, and no edge of the
      // exterior axis joins two boundaries.
      if (reflex_point[ca] || reflex_point[cb]) continue;
      if (cell_site[ca].boundary != cell_site[cb].boundary) continue;
      ProxyEdge pe;
      pe.ends.left = cell_site[ca];
      pe.ends.right = cell_site[cb];
      if (e.vertex0()) {
        pe.ends.has_start = true;
        pe.ends.x0 = frame_.grid_x(e.vertex0()->x());
        pe.ends.y0 = frame_.grid_y(e.vertex0()->y());
      }
      if (e.vertex1()) {
        pe.ends.has_end = true;
        pe.ends.x1 = frame_.grid_x(e.vertex1()->x());
        pe.ends.y1 = frame_.grid_y(e.vertex1()->y());
      }
      // An edge whose two ends lie inside P leaves P, if at all, between two
      // points of the boundary, of clearance <= w from S; its clearance is
      // convex or affine along it, so no point in between reaches r_min.
      if (pe.ends.has_start && pe.ends.has_end && raster_->at(pe.ends.x0, pe.ends.y0) == Raster::kInside &&
          raster_->at(pe.ends.x1, pe.ends.y1) == Raster::kInside)
        continue;
      const bool both_points = pe.ends.left.point && pe.ends.right.point;
      if (!both_points && !(pe.ends.has_start && pe.ends.has_end)) {
        pe.infinite_at_segment = true;
        pe.stored.cmin = -std::numeric_limits<double>::infinity();
        pe.stored.cmax = std::numeric_limits<double>::infinity();
      } else {
        fill_edge(rings_, pe.ends, pe.stored);
      }
      // Bridges at alpha >= alpha_min have clearance >= r_min.
      if (pe.stored.cmax * (1 + 1e-9) < r_min_) continue;
      edges_.push_back(pe);
    }
    std::vector<IntervalIndex::Interval> ranges;
    ranges.reserve(edges_.size());
    for (const ProxyEdge& pe : edges_) {
      const AxisEdge& e = pe.stored;
      const double slack = 1e-12 * (1 + std::abs(e.cmax == std::numeric_limits<double>::infinity() ? e.cmin : e.cmax));
      ranges.push_back({e.cmin - slack, e.cmax + slack});
    }
    index_.build(ranges);
  }

  // ------------------------------------------------------------ hole roots
  // The full axis roots each hole at its vertex of largest clearance (ties:
  // smallest x, then y). Where that clearance is >= r_min the vertex is one of
  // S's outside P; where it is smaller the hole has no bridges at alpha >=
  // alpha_min, and needs no root. Clearances within a relative 1e-9 of the
  // largest leave the root in doubt: their last bits may differ from the
  // full diagram's, whose vertex names a different site.
  void find_hole_roots(const Diagram& vd, const std::vector<SiteRef>& cell_site) {
    holes_.assign(rings_.size(), {});
    auto cell_id = [&](const Diagram::cell_type* c) { return static_cast<std::size_t>(c - vd.cells().data()); };
    for (const auto& v : vd.vertices()) {
      const SiteRef& s = cell_site[cell_id(v.incident_edge()->cell())];
      if (s.boundary == 0) continue;
      const double x = frame_.grid_x(v.x()), y = frame_.grid_y(v.y());
      const double c = site_distance(rings_, s, x, y);
      if (!(c >= r_min_ * (1 - 1e-9)) || raster_->at(x, y) != Raster::kOutside) continue;
      HoleRoot& h = holes_[static_cast<std::size_t>(s.boundary)];
      if (!h.found || c > h.c || (c == h.c && (v.x() < h.bx || (v.x() == h.bx && v.y() < h.by)))) {
        if (h.found) h.runner_up = std::max(h.runner_up, h.c);
        h.found = true;
        h.c = c;
        h.x = x;
        h.y = y;
        h.bx = v.x();
        h.by = v.y();
      } else {
        h.runner_up = std::max(h.runner_up, c);
      }
    }
  }

  // The root of hole k, with the ring's crossings of the ray from it to +x
  // counted along the ring (prefix sums) for pocket_side_in_hole().
  const HoleRoot& hole_root(int k) {
    HoleRoot& h = holes_[static_cast<std::size_t>(k)];
    if (!h.found || h.runner_up >= h.c * (1 - 1e-9)) throw Unsure{};
    if (h.crossings.empty()) {
      const auto& ring = rings_[static_cast<std::size_t>(k)];
      h.crossings.assign(ring.size() + 1, 0);
      for (std::size_t i = 0; i < ring.size(); ++i) {
        const IPoint& p = ring[i];
        const IPoint& q = ring[(i + 1) % ring.size()];
        h.crossings[i + 1] = h.crossings[i] + (ray_crosses(h, static_cast<double>(p.x), static_cast<double>(p.y),
                                                           static_cast<double>(q.x), static_cast<double>(q.y))
                                                   ? 1
                                                   : 0);
      }
    }
    return h;
  }

  // Whether segment pq crosses the ray from the root to +x (half-open in y).
  static bool ray_crosses(const HoleRoot& h, double px, double py, double qx, double qy) {
    return exact::crosses_ray(Point{px, py}, Point{qx, qy}, Point{h.x, h.y});
  }

  // True if the bridge's chain from pocket.first to pocket.last, closed by
  // the bridge, leaves out the hole's root. Every piece of the closed curve
  // but the bridge lies on the hole at clearance >= r_min from the root; the
  // bridge must not come near it either.
  bool pocket_side_in_hole(const AlphaBridge& b, const BridgeContext& context) {
    const int k = b.pocket.boundary;
    const HoleRoot& h = hole_root(k);
    const auto& ring = rings_[static_cast<std::size_t>(k)];
    const std::size_t n = ring.size();
    // In grid units, as the root is.
    const auto to_grid_x = [&](double x) { return (x - context.grid.origin_x) * context.grid.scale; };
    const auto to_grid_y = [&](double y) { return (y - context.grid.origin_y) * context.grid.scale; };
    const double ax = to_grid_x(b.a.x), ay = to_grid_y(b.a.y), bx = to_grid_x(b.b.x), by = to_grid_y(b.b.y);
    const double ex = bx - ax, ey = by - ay;
    const double l = std::clamp(((h.x - ax) * ex + (h.y - ay) * ey) / (ex * ex + ey * ey), 0.0, 1.0);
    if (!(std::hypot(h.x - (ax + l * ex), h.y - (ay + l * ey)) > 1e-6 * r_min_)) throw Unsure{};
    const auto first = static_cast<std::size_t>(b.pocket.first), last = static_cast<std::size_t>(b.pocket.last);
    int count = first <= last ? h.crossings[last] - h.crossings[first]
                              : h.crossings[n] - h.crossings[first] + h.crossings[last];
    const IPoint& f = ring[first];
    const IPoint& t = ring[last];
    count += ray_crosses(h, ax, ay, static_cast<double>(f.x), static_cast<double>(f.y)) ? 1 : 0;
    count += ray_crosses(h, static_cast<double>(t.x), static_cast<double>(t.y), bx, by) ? 1 : 0;
    count += ray_crosses(h, bx, by, ax, ay) ? 1 : 0;
    return count % 2 == 0;
  }

  // ------------------------------------------------------------ orientation
  void outer_area_prefix() {
    const auto& ring = shape_.polygon.outer;
    const std::size_t n = ring.size();
    prefix_.assign(n + 1, 0);
    for (std::size_t i = 0; i < n; ++i) prefix_[i + 1] = prefix_[i] + cross(ring[i], ring[(i + 1) % n]);
  }

  // Twice the signed area, relative to the outer ring's first vertex.
  double cross(const Point& p, const Point& q) const {
    const Point& o = shape_.polygon.outer[0];
    return (p.x - o.x) * (q.y - o.y) - (p.y - o.y) * (q.x - o.x);
  }

  // True if the bridge's chain from pocket.first to pocket.last, closed by
  // the bridge, encloses a region outside P (see the top of the file).
  bool pocket_side(const AlphaBridge& b) const {
    const auto& ring = shape_.polygon.outer;
    const std::size_t n = ring.size();
    const auto first = static_cast<std::size_t>(b.pocket.first), last = static_cast<std::size_t>(b.pocket.last);
    double area = first <= last ? prefix_[last] - prefix_[first] : prefix_[n] - prefix_[first] + prefix_[last];
    area += cross(b.a, ring[first]) + cross(ring[last], b.b) + cross(b.b, b.a);
    return area < prefix_[n] / 2;
  }

  const AxisEdge& flipped(ProxyEdge& pe) {
    if (pe.flipped < 0) {
      EdgeEnds twin;
      twin.left = pe.ends.right;
      twin.right = pe.ends.left;
      twin.has_start = pe.ends.has_end;
      twin.has_end = pe.ends.has_start;
      twin.x0 = pe.ends.x1;
      twin.y0 = pe.ends.y1;
      twin.x1 = pe.ends.x0;
      twin.y1 = pe.ends.y0;
      pe.flipped = static_cast<int>(flipped_.size());
      flipped_.emplace_back();
      fill_edge(rings_, twin, flipped_.back());
    }
    return flipped_[static_cast<std::size_t>(pe.flipped)];
  }

  // ------------------------------------------------------------ queries
  // Outside P (the raster), or throws when the raster cannot tell.
  bool outside(double x, double y) const {
    const Raster::Cell c = raster_->at(x, y);
    if (c == Raster::kUnknown) throw Unsure{};
    return c == Raster::kOutside;
  }

  // The stored-direction parameter of a parameter on the oriented edge.
  static double stored_t(const ProxyEdge& pe, bool flip, double t) {
    return flip && pe.stored.arc == Arc::PointPoint ? -t : t;
  }
  static int side_of(const AxisEdge& e, double t) { return e.arc == Arc::SegmentSegment ? 0 : (t < 0 ? 0 : 1); }

  // Learns the orientation of side `side` of the edge from a point of it at
  // clearance r, if one lies outside P (then the edge must be on the outer
  // boundary). Returns false if that side has no point outside P at r.
  bool orient(ProxyEdge& pe, int side, double r) {
    if (pe.orientation[side] >= 0) return true;
    const AxisEdge& e = pe.stored;
    double ts[2];
    int n = 0;
    switch (e.arc) {
      case Arc::PointPoint:
      case Arc::PointSegment: {
        const double disc = e.arc == Arc::PointPoint ? r * r - e.h * e.h : 2 * e.h * r - e.h * e.h;
        if (disc < 0) return false;
        ts[n++] = side == 0 ? -std::sqrt(disc) : std::sqrt(disc);
        break;
      }
      case Arc::SegmentSegment:
        if (e.slope == 0) return false;
        ts[n++] = (r - e.c0) / e.slope;
        break;
    }
    const double tol = 1e-9 * r;
    const double lo = std::min(e.t_root, e.t_leaf) - tol, hi = std::max(e.t_root, e.t_leaf) + tol;
    for (int k = 0; k < n; ++k) {
      const double t = ts[k];
      if (!(t >= lo && t <= hi)) continue;
      double x = 0, y = 0;
      position_at(e, t, x, y);
      if (!outside(x, y)) continue;
      const BridgeContext context{shape_.polygon, rings_, shape_.grid};
      const AlphaBridge b = make_bridge(context, e, t);
      const bool as_stored = pe.ends.left.boundary == 0 ? pocket_side(b) : pocket_side_in_hole(b, context);
      pe.orientation[side] = as_stored ? 0 : 1;
      return true;
    }
    return false;
  }

  // Both Voronoi vertices of a bisector of two edges are the full diagram's:
  // each lies outside P, and every site of P as near to it as its clearance
  // c from S (and a little more, for rounding) is a site of S. Then its
  // nearest sites, hence the circle event that made it, are the same in both.
  // A vertex at c >= r_min outside P passes by the argument at the top.
  void check_segment_segment(const ProxyEdge& pe) {
    for (int end = 0; end < 2; ++end) {
      const double x = end == 0 ? pe.ends.x0 : pe.ends.x1, y = end == 0 ? pe.ends.y0 : pe.ends.y1;
      const double c = site_distance(rings_, pe.ends.left, x, y);
      if (c >= r_min_ * (1 + 1e-9) && raster_->at(x, y) == Raster::kOutside) continue;
      if (!nearby_sites_in_s(x, y, c * (1 + 1e-9) + 1e-9)) throw Unsure{};
      // At clearance 0 the vertex is the common end of the two edges. Else
      // the disc of radius c is empty of P, so x lies on the side of the
      // left site's segment that the segment faces it from.
      if (c == 0) continue;
      const auto& g = rings_[pe.ends.left.boundary];
      const IPoint& a = g[pe.ends.left.index];
      const IPoint& b = g[(pe.ends.left.index + 1) % g.size()];
      const double side = static_cast<double>(b.x - a.x) * (y - static_cast<double>(a.y)) -
                          static_cast<double>(b.y - a.y) * (x - static_cast<double>(a.x));
      if (!(side < 0)) throw Unsure{};
    }
  }

  // Every site of P within `radius` of (x, y) is a site of S.
  bool nearby_sites_in_s(double x, double y, double radius) {
    if (!edge_grid_) edge_grid_ = std::make_unique<EdgeGrid>(rings_, r_min_ / 2);
    bool ok = true;
    edge_grid_->near(x, y, radius, [&](int k, int i) {
      const auto& g = rings_[k];
      const int n = static_cast<int>(g.size());
      const IPoint& a = g[i];
      const IPoint& b = g[(i + 1) % n];
      const double ax = static_cast<double>(a.x), ay = static_cast<double>(a.y);
      const double dx = static_cast<double>(b.x) - ax, dy = static_cast<double>(b.y) - ay;
      const double t = ((x - ax) * dx + (y - ay) * dy) / (dx * dx + dy * dy);
      const double tc = std::clamp(t, 0.0, 1.0);
      if (std::hypot(x - (ax + tc * dx), y - (ay + tc * dy)) > radius) return;
      // The edge comes within reach: its interior, and the end vertices
      // within reach, must be sites of S.
      if (t > 0 && t < 1 && !sel_.segment[k][i]) ok = false;
      if (std::hypot(x - ax, y - ay) <= radius && !sel_.point[k][i]) ok = false;
      if (std::hypot(x - static_cast<double>(b.x), y - static_cast<double>(b.y)) <= radius &&
          !sel_.point[k][(i + 1) % n])
        ok = false;
    });
    return ok;
  }

  std::vector<AlphaBridge> bridges_at(double alpha) {
    const double r = grid_radius(shape_.diameter, shape_.grid, alpha);
    hits_.clear();
    index_.stab(r, hits_);
    std::sort(hits_.begin(), hits_.end());
    const BridgeContext context{shape_.polygon, rings_, shape_.grid};
    std::vector<AlphaBridge> made;
    for (int id : hits_) {
      ProxyEdge& pe = edges_[static_cast<std::size_t>(id)];
      if (pe.infinite_at_segment) throw Unsure{};
      const int sides = pe.stored.arc == Arc::SegmentSegment ? 1 : 2;
      for (int side = 0; side < sides; ++side) {
        if (!orient(pe, side, r)) continue;
        const bool flip = pe.orientation[side] == 1;
        const AxisEdge& e = flip ? flipped(pe) : pe.stored;
        Root roots[2];
        const int n = solve(e, r, roots);
        for (int k = 0; k < n; ++k) {
          if (side_of(pe.stored, stored_t(pe, flip, roots[k].t)) != side) continue;
          double x = 0, y = 0;
          position_at(e, roots[k].t, x, y);
          if (!outside(x, y)) continue;
          if (e.arc == Arc::SegmentSegment) check_segment_segment(pe);
          made.push_back(make_bridge(context, e, roots[k].t));
        }
      }
    }
    std::vector<AlphaBridge> out;
    out.reserve(made.size());
    for (int i : canonical_order(shape_.diameter, made)) out.push_back(made[static_cast<std::size_t>(i)]);
    return out;
  }

  const Shape& shape_;
  const std::vector<double>& alphas_;
  double max_share_;
  Rings rings_;
  Frame frame_;
  double r_min_ = 0;
  Selection sel_;
  std::unique_ptr<Raster> raster_;
  std::unique_ptr<EdgeGrid> edge_grid_;
  std::vector<ProxyEdge> edges_;
  std::deque<AxisEdge> flipped_;  // stable references
  IntervalIndex index_;
  std::vector<double> prefix_;
  std::vector<HoleRoot> holes_;
  std::vector<int> hits_;
};

}  // namespace

std::optional<std::vector<std::vector<AlphaBridge>>> proxy_bridges(const Shape& shape,
                                                                   const std::vector<double>& alphas,
                                                                   double max_share) {
  if (shape.polygon.outer.size() < 3 || !(shape.diameter > 0) || alphas.empty()) return std::nullopt;
  try {
    return Proxy(shape, alphas, max_share).run();
  } catch (const Unsure&) {
    return std::nullopt;
  } catch (const Refused& r) {
    throw r.error;
  } catch (const std::exception&) {
    // The full diagram reports the error, if it is one.
    return std::nullopt;
  }
}

}  // namespace alphadecomp::medial
