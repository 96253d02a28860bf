// Section 3: the polygon P and its normalisation onto an exact integer grid.
#include "alphadecomp/geometry.hpp"

#include <polyclipping/clipper.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <tuple>

#include "alphadecomp/errors.hpp"
#include "io/ring_locator.hpp"

namespace alphadecomp {

// ---------------------------------------------------------------- grid

Grid grid_for_bounds(double min_x, double min_y, double max_x, double max_y) {
  Grid g;
  const double extent = std::max(max_x - min_x, max_y - min_y);
  if (!(extent > 0) || !std::isfinite(extent)) {
    g.origin_x = std::isfinite(min_x) ? min_x : 0;
    g.origin_y = std::isfinite(min_y) ? min_y : 0;
    return g;
  }
  // The largest power of two that maps the extent into 2^kGridBits units: a
  // power of two keeps the map exact for dyadic inputs (pixel corners, the
  // tracer's necks), so images and integer files are not moved at all.
  int exp = 0;
  std::frexp(std::ldexp(1.0, kGridBits) / extent, &exp);
  g.scale = std::ldexp(1.0, exp - 1);
  // The origin is itself a grid point, so from_grid(to_grid(x)) is exact.
  g.origin_x = std::round((min_x + max_x) / 2 * g.scale) / g.scale;
  g.origin_y = std::round((min_y + max_y) / 2 * g.scale) / g.scale;
  return g;
}

IPoint to_grid(const Grid& g, Point p) {
  return {std::llround((p.x - g.origin_x) * g.scale), std::llround((p.y - g.origin_y) * g.scale)};
}

Point from_grid(const Grid& g, IPoint p) {
  return {g.origin_x + static_cast<double>(p.x) / g.scale, g.origin_y + static_cast<double>(p.y) / g.scale};
}

namespace {
IRing ring_to_grid(const Grid& g, const Ring& r) {
  IRing out;
  out.reserve(r.size());
  for (const Point& p : r) out.push_back(to_grid(g, p));
  return out;
}
Ring ring_from_grid(const Grid& g, const IRing& r) {
  Ring out;
  out.reserve(r.size());
  for (const IPoint& p : r) out.push_back(from_grid(g, p));
  return out;
}
}  // namespace

IPolygon to_grid(const Grid& g, const Polygon& p) {
  IPolygon out;
  out.outer = ring_to_grid(g, p.outer);
  for (const Ring& h : p.holes) out.holes.push_back(ring_to_grid(g, h));
  return out;
}

Polygon from_grid(const Grid& g, const IPolygon& p) {
  Polygon out;
  out.outer = ring_from_grid(g, p.outer);
  for (const IRing& h : p.holes) out.holes.push_back(ring_from_grid(g, h));
  return out;
}

// ---------------------------------------------------------------- predicates

double signed_area(const Ring& r) {
  double a = 0;
  const std::size_t n = r.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Point& p = r[i];
    const Point& q = r[(i + 1) % n];
    a += p.x * q.y - q.x * p.y;
  }
  return a / 2;
}

double area(const Polygon& p) {
  double a = std::abs(signed_area(p.outer));
  for (const Ring& h : p.holes) a -= std::abs(signed_area(h));
  return a;
}

Point area_centroid(const Polygon& p) {
  if (p.outer.empty()) return {};
  // Summed about the first vertex to keep the products small.
  const Point o = p.outer.front();
  double area2 = 0, cx = 0, cy = 0;
  for (std::size_t k = 0; k < p.boundary_count(); ++k) {
    const Ring& ring = p.boundary(k);
    const double sign = (k == 0) == is_ccw(ring) ? 1.0 : -1.0;  // outer counts positive, holes negative
    for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++) {
      const double x0 = ring[j].x - o.x, y0 = ring[j].y - o.y, x1 = ring[i].x - o.x, y1 = ring[i].y - o.y;
      const double w = sign * (x0 * y1 - x1 * y0);
      area2 += w;
      cx += (x0 + x1) * w;
      cy += (y0 + y1) * w;
    }
  }
  if (area2 == 0) return o;
  return {o.x + cx / (3 * area2), o.y + cy / (3 * area2)};
}

bool is_ccw(const Ring& r) { return signed_area(r) > 0; }

void canonical_start(Ring& r) {
  if (r.empty()) return;
  auto less = [](const Point& a, const Point& b) { return a.x < b.x || (a.x == b.x && a.y < b.y); };
  std::rotate(r.begin(), std::min_element(r.begin(), r.end(), less), r.end());
}

double orient(Point a, Point b, Point c) { return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x); }

double distance(Point a, Point b) { return std::hypot(a.x - b.x, a.y - b.y); }

Point closest_point_on_segment(Point p, Point a, Point b) {
  const double dx = b.x - a.x;
  const double dy = b.y - a.y;
  const double len2 = dx * dx + dy * dy;
  if (len2 == 0) return a;
  const double t = std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / len2, 0.0, 1.0);
  return {a.x + t * dx, a.y + t * dy};
}

double distance_to_segment(Point p, Point a, Point b) { return distance(p, closest_point_on_segment(p, a, b)); }

int locate(const Ring& r, Point q) {
  bool inside = false;
  const std::size_t n = r.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const Point& a = r[j];
    const Point& b = r[i];
    if (orient(a, b, q) == 0 && std::min(a.x, b.x) <= q.x && q.x <= std::max(a.x, b.x) &&
        std::min(a.y, b.y) <= q.y && q.y <= std::max(a.y, b.y)) {
      return 0;
    }
    if ((a.y > q.y) != (b.y > q.y)) {
      const double x = a.x + (q.y - a.y) * (b.x - a.x) / (b.y - a.y);
      if (q.x < x) inside = !inside;
    }
  }
  return inside ? 1 : -1;
}

int locate(const Polygon& p, Point q) {
  const int o = locate(p.outer, q);
  if (o <= 0) return o;
  for (const Ring& h : p.holes) {
    const int l = locate(h, q);
    if (l >= 0) return l == 0 ? 0 : -1;
  }
  return 1;
}

bool is_reflex(const Polygon& p, VertexRef v) {
  const Ring& r = p.boundary(static_cast<std::size_t>(v.boundary));
  const std::size_t n = r.size();
  const std::size_t i = static_cast<std::size_t>(v.index);
  // The interior lies to the left of every normalised boundary, so a right
  // turn is a reflex vertex on the outer ring and on holes alike.
  return orient(r[(i + n - 1) % n], r[i], r[(i + 1) % n]) < 0;
}

int reflex_vertex_count(const Polygon& p) {
  int count = 0;
  for (std::size_t k = 0; k < p.boundary_count(); ++k) {
    for (std::size_t i = 0; i < p.boundary(k).size(); ++i) {
      count += is_reflex(p, {static_cast<int>(k), static_cast<int>(i)}) ? 1 : 0;
    }
  }
  return count;
}

// ---------------------------------------------------------------- crossings

namespace {
using i64 = std::int64_t;
// Exact on the grid: coordinates are below 2^28 in magnitude, so products fit.
i64 iorient(const IPoint& a, const IPoint& b, const IPoint& c) {
  return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}
int sign(i64 v) { return (v > 0) - (v < 0); }
bool on_segment(const IPoint& a, const IPoint& b, const IPoint& p) {
  return std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= p.y &&
         p.y <= std::max(a.y, b.y);
}
bool segments_meet(const IPoint& a, const IPoint& b, const IPoint& c, const IPoint& d) {
  const int d1 = sign(iorient(c, d, a));
  const int d2 = sign(iorient(c, d, b));
  const int d3 = sign(iorient(a, b, c));
  const int d4 = sign(iorient(a, b, d));
  if (d1 * d2 < 0 && d3 * d4 < 0) return true;
  return (d1 == 0 && on_segment(c, d, a)) || (d2 == 0 && on_segment(c, d, b)) ||
         (d3 == 0 && on_segment(a, b, c)) || (d4 == 0 && on_segment(a, b, d));
}

struct GridEdge {
  IPoint a, b;
  EdgeRef ref;
  int ring_size;
};

// Adjacent edges of one ring legitimately share their common vertex; they are
// a violation only when they fold back over each other.
bool adjacent_violation(const GridEdge& e, const GridEdge& f) {
  // Arrange so that e ends where f starts.
  const GridEdge* first = &e;
  const GridEdge* second = &f;
  if (!(e.b == f.a)) std::swap(first, second);
  const IPoint& p = first->a;
  const IPoint& q = first->b;
  const IPoint& s = second->b;
  if (iorient(p, q, s) != 0) return false;
  // Collinear: a violation when the second edge turns back onto the first.
  return (s.x - q.x) * (p.x - q.x) + (s.y - q.y) * (p.y - q.y) > 0;
}

bool adjacent(const GridEdge& e, const GridEdge& f) {
  if (e.ref.boundary != f.ref.boundary) return false;
  const int n = e.ring_size;
  const int d = (e.ref.index - f.ref.index + n) % n;
  return d == 1 || d == n - 1;
}
}  // namespace

std::vector<std::pair<EdgeRef, EdgeRef>> crossing_edges(const IPolygon& p, std::size_t max_report) {
  std::vector<GridEdge> edges;
  i64 min_x = std::numeric_limits<i64>::max(), min_y = min_x;
  i64 max_x = std::numeric_limits<i64>::min(), max_y = max_x;
  auto add_ring = [&](const IRing& r, int k) {
    const int n = static_cast<int>(r.size());
    for (int i = 0; i < n; ++i) {
      edges.push_back({r[i], r[(i + 1) % n], {k, i}, n});
      min_x = std::min(min_x, r[i].x);
      max_x = std::max(max_x, r[i].x);
      min_y = std::min(min_y, r[i].y);
      max_y = std::max(max_y, r[i].y);
    }
  };
  add_ring(p.outer, 0);
  for (std::size_t k = 0; k < p.holes.size(); ++k) add_ring(p.holes[k], static_cast<int>(k + 1));
  std::vector<std::pair<EdgeRef, EdgeRef>> out;
  if (edges.size() < 2) return out;

  // A uniform grid of about one edge per cell keeps this near-linear for the
  // short edges of tracings.
  const int cells = std::clamp(static_cast<int>(std::sqrt(static_cast<double>(edges.size()))), 1, 2048);
  const double wx = static_cast<double>(max_x - min_x) / cells + 1;
  const double wy = static_cast<double>(max_y - min_y) / cells + 1;
  auto cx = [&](i64 x) { return std::min(cells - 1, static_cast<int>(static_cast<double>(x - min_x) / wx)); };
  auto cy = [&](i64 y) { return std::min(cells - 1, static_cast<int>(static_cast<double>(y - min_y) / wy)); };
  std::vector<std::vector<int>> bucket(static_cast<std::size_t>(cells) * cells);
  for (int e = 0; e < static_cast<int>(edges.size()); ++e) {
    const auto& g = edges[e];
    for (int y = cy(std::min(g.a.y, g.b.y)); y <= cy(std::max(g.a.y, g.b.y)); ++y) {
      for (int x = cx(std::min(g.a.x, g.b.x)); x <= cx(std::max(g.a.x, g.b.x)); ++x) {
        bucket[static_cast<std::size_t>(y) * cells + x].push_back(e);
      }
    }
  }
  for (int y = 0; y < cells; ++y) {
    for (int x = 0; x < cells; ++x) {
      const auto& b = bucket[static_cast<std::size_t>(y) * cells + x];
      for (std::size_t i = 0; i < b.size(); ++i) {
        for (std::size_t j = i + 1; j < b.size(); ++j) {
          const GridEdge& e = edges[b[i]];
          const GridEdge& f = edges[b[j]];
          // Test each pair once: in the cell holding the low corner of the
          // overlap of their bounding boxes.
          const i64 ox = std::max(std::min(e.a.x, e.b.x), std::min(f.a.x, f.b.x));
          const i64 oy = std::max(std::min(e.a.y, e.b.y), std::min(f.a.y, f.b.y));
          if (cx(ox) != x || cy(oy) != y) continue;
          const bool bad = adjacent(e, f) ? adjacent_violation(e, f) : segments_meet(e.a, e.b, f.a, f.b);
          if (bad) {
            EdgeRef r1 = e.ref, r2 = f.ref;
            if (std::tie(r2.boundary, r2.index) < std::tie(r1.boundary, r1.index)) std::swap(r1, r2);
            out.emplace_back(r1, r2);
            if (out.size() >= max_report) goto done;
          }
        }
      }
    }
  }
done:
  std::sort(out.begin(), out.end(), [](const auto& u, const auto& v) {
    return std::tie(u.first.boundary, u.first.index, u.second.boundary, u.second.index) <
           std::tie(v.first.boundary, v.first.index, v.second.boundary, v.second.index);
  });
  return out;
}

namespace {
void bounds(const Polygon& p, double& x0, double& y0, double& x1, double& y1) {
  x0 = y0 = std::numeric_limits<double>::infinity();
  x1 = y1 = -std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < p.boundary_count(); ++k) {
    for (const Point& q : p.boundary(k)) {
      x0 = std::min(x0, q.x);
      y0 = std::min(y0, q.y);
      x1 = std::max(x1, q.x);
      y1 = std::max(y1, q.y);
    }
  }
}
}  // namespace

std::vector<std::pair<EdgeRef, EdgeRef>> crossing_edges(const Polygon& p, std::size_t max_report) {
  double x0, y0, x1, y1;
  bounds(p, x0, y0, x1, y1);
  return crossing_edges(to_grid(grid_for_bounds(x0, y0, x1, y1), p), max_report);
}

// ---------------------------------------------------------------- normalisation

void validate_input(const Polygon& input) {
  if (input.outer.empty()) throw InputError("polygon is empty");
  for (std::size_t k = 0; k < input.boundary_count(); ++k) {
    const Ring& r = input.boundary(k);
    for (std::size_t i = 0; i < r.size(); ++i) {
      if (!std::isfinite(r[i].x) || !std::isfinite(r[i].y)) {
        throw InputError((k == 0 ? std::string("outer boundary") : "hole " + std::to_string(k)) +
                             " has a non-finite coordinate",
                         "", 0, static_cast<int>(i));
      }
    }
  }
  auto distinct = [](const Ring& r) {
    std::vector<std::pair<double, double>> v;
    for (const Point& p : r) v.emplace_back(p.x, p.y);
    std::sort(v.begin(), v.end());
    return std::unique(v.begin(), v.end()) - v.begin();
  };
  if (distinct(input.outer) < 3) throw InputError("outer boundary has fewer than 3 distinct vertices");
  // Traced images bring tens of thousands of noise holes: one scan of the
  // outer ring per hole vertex would be quadratic.
  if (input.holes.empty()) return;
  const io_detail::RingLocator outer(input.outer);
  for (std::size_t k = 0; k < input.holes.size(); ++k) {
    const Ring& h = input.holes[k];
    for (std::size_t i = 0; i < h.size(); ++i) {
      if (outer.locate(h[i]) < 0) {
        throw InputError("hole " + std::to_string(k + 1) + " lies outside the outer boundary", "", 0,
                         static_cast<int>(i));
      }
    }
  }
}

namespace {
using ClipperLib::IntPoint;
using ClipperLib::Path;

Path to_clipper(const IRing& r) {
  Path out;
  out.reserve(r.size());
  for (const IPoint& p : r) out.push_back(IntPoint(p.x, p.y));
  return out;
}

// Exact removal of repeated and collinear vertices (which also removes
// zero-width spikes, whose apex is collinear with its neighbours).
IRing clean_ring(const Path& in) {
  IRing s;
  s.reserve(in.size());
  for (const IntPoint& ip : in) {
    const IPoint p{ip.X, ip.Y};
    while (s.size() >= 2 && iorient(s[s.size() - 2], s.back(), p) == 0) s.pop_back();
    if (!s.empty() && s.back() == p) continue;
    s.push_back(p);
  }
  bool changed = true;
  while (changed && s.size() >= 3) {
    changed = false;
    const std::size_t n = s.size();
    if (s.back() == s.front() || iorient(s[n - 2], s[n - 1], s[0]) == 0) {
      s.pop_back();
      changed = true;
    } else if (iorient(s[n - 1], s[0], s[1]) == 0) {
      s.erase(s.begin());
      changed = true;
    }
  }
  if (s.size() < 3) s.clear();
  return s;
}

i64 twice_area(const IRing& r) {
  i64 a = 0;
  for (std::size_t i = 0, n = r.size(); i < n; ++i) a += r[i].x * r[(i + 1) % n].y - r[(i + 1) % n].x * r[i].y;
  return a;
}

void canonical_start(IRing& r) {
  auto less = [](const IPoint& a, const IPoint& b) { return a.x < b.x || (a.x == b.x && a.y < b.y); };
  std::rotate(r.begin(), std::min_element(r.begin(), r.end(), less), r.end());
}

struct Piece {
  IRing outer;
  std::vector<IRing> holes;
  i64 area2 = 0;
};

// Outer rings of the tree, each with its holes; islands inside holes become
// pieces of their own.
void collect(const ClipperLib::PolyNode* node, std::vector<Piece>& out) {
  for (const ClipperLib::PolyNode* child : node->Childs) {
    if (child->IsHole()) continue;
    Piece piece;
    piece.outer = clean_ring(child->Contour);
    for (const ClipperLib::PolyNode* hole : child->Childs) {
      IRing h = clean_ring(hole->Contour);
      if (!h.empty()) piece.holes.push_back(std::move(h));
      collect(hole, out);
    }
    if (piece.outer.empty()) continue;
    if (twice_area(piece.outer) < 0) std::reverse(piece.outer.begin(), piece.outer.end());
    piece.area2 = twice_area(piece.outer);
    for (IRing& h : piece.holes) {
      if (twice_area(h) > 0) std::reverse(h.begin(), h.end());
      piece.area2 += twice_area(h);
      canonical_start(h);
    }
    canonical_start(piece.outer);
    std::sort(piece.holes.begin(), piece.holes.end(), [](const IRing& a, const IRing& b) {
      return std::tie(a[0].x, a[0].y) < std::tie(b[0].x, b[0].y);
    });
    if (piece.area2 > 0) out.push_back(std::move(piece));
  }
}

IRing& ring_of(IPolygon& p, int k) { return k == 0 ? p.outer : p.holes[static_cast<std::size_t>(k - 1)]; }
const IRing& ring_of(const IPolygon& p, int k) {
  return k == 0 ? p.outer : p.holes[static_cast<std::size_t>(k - 1)];
}

// Whether direction d points strictly into P's interior angle at a vertex
// with neighbours p (before) and n (after); the interior is on the left.
bool into_interior(const IPoint& p, const IPoint& v, const IPoint& n, i64 dx, i64 dy) {
  const IPoint d{v.x + dx, v.y + dy};
  const bool left_of_next = iorient(v, n, d) > 0;
  const bool left_of_prev = iorient(p, v, d) > 0;
  return iorient(p, v, n) > 0 ? (left_of_next && left_of_prev) : (left_of_next || left_of_prev);
}

// Exact point location on the grid: +1 strictly inside, 0 on a ring, -1 outside.
int ilocate(const IRing& r, const IPoint& q) {
  bool inside = false;
  for (std::size_t i = 0, n = r.size(), j = n - 1; i < n; j = i++) {
    const IPoint& a = r[j];
    const IPoint& b = r[i];
    const i64 o = iorient(a, b, q);
    if (o == 0 && on_segment(a, b, q)) return 0;
    if ((a.y > q.y) != (b.y > q.y) && ((o > 0) == (b.y > a.y))) inside = !inside;
  }
  return inside ? 1 : -1;
}

int ilocate(const IPolygon& p, const IPoint& q) {
  const int o = ilocate(p.outer, q);
  if (o <= 0) return o;
  for (const IRing& h : p.holes) {
    const int l = ilocate(h, q);
    if (l >= 0) return l == 0 ? 0 : -1;
  }
  return 1;
}

// Where a vertex of a touching contact may move: a grid point next to it that
// lies strictly inside P (into P's interior angle there), or failing that one
// strictly outside P on the vertex's own side (into its own hole, or out of the
// outer ring), which gives P the neck at the contact instead. The second case
// arises where a hole's corner rests in a convex corner of the outer ring and
// leaves P only wedges too thin to hold a neighbouring grid point.
class Nudge {
 public:
  // `near` holds the edges of the contact: the new edges must not meet them.
  Nudge(const IPolygon& whole, int boundary, const IRing& r, std::size_t i,
        const std::vector<std::pair<IPoint, IPoint>>& near)
      : whole_(whole), own_(ring_of(whole, boundary)), outer_(boundary == 0), near_(near) {
    const std::size_t n = r.size();
    p_ = r[(i + n - 1) % n];
    v_ = r[i];
    q_ = r[(i + 1) % n];
    const double ax = static_cast<double>(p_.x - v_.x), ay = static_cast<double>(p_.y - v_.y);
    const double bx = static_cast<double>(q_.x - v_.x), by = static_cast<double>(q_.y - v_.y);
    const double la = std::hypot(ax, ay), lb = std::hypot(bx, by);
    shortest_ = std::min(la, lb);
    mx_ = ax / la + bx / lb;
    my_ = ay / la + by / lb;
    if (iorient(p_, v_, q_) < 0) {  // reflex: the bisector of the interior points away
      mx_ = -mx_;
      my_ = -my_;
    }
    if (mx_ == 0 && my_ == 0) {  // straight angle: the interior is the left normal
      mx_ = -by;
      my_ = bx;
    }
    const double m = std::hypot(mx_, my_);
    mx_ /= m;
    my_ /= m;
  }

  // The step, or v itself when none qualifies.
  IPoint target() const {
    if (const IPoint t = best_neighbour(true); t != v_) return t;
    if (const IPoint t = along_bisector(true); t != v_) return t;
    if (const IPoint t = best_neighbour(false); t != v_) return t;
    return along_bisector(false);
  }

 private:
  // A step strictly into P's interior angle that lands strictly inside P; or
  // strictly into the exterior angle, landing strictly outside P on v's side.
  bool qualifies(i64 dx, i64 dy, bool into_p) const {
    if (dx == 0 && dy == 0) return false;
    const IPoint to{v_.x + dx, v_.y + dy};
    if (into_p) {
      if (!into_interior(p_, v_, q_, dx, dy) || ilocate(whole_, to) != 1) return false;
    } else {
      // The exterior angle at v is the interior angle of the reversed ring.
      if (!into_interior(q_, v_, p_, dx, dy) || ilocate(whole_, to) != -1 ||
          ilocate(own_, to) != (outer_ ? -1 : 1))
        return false;
    }
    // A contact the old edge a-v already has away from v belongs to another
    // move (of a, say, a hair across an edge); only new contacts count.
    auto worse = [&](const IPoint& a, const IPoint& c, const IPoint& d) {
      return meets(a, to, c, d) && !meets(v_, a, c, d);
    };
    return std::none_of(near_.begin(), near_.end(), [&](const auto& e) {
      return worse(p_, e.first, e.second) || worse(q_, e.first, e.second);
    });
  }

  // Whether the new edge a-b (a fixed, b the moved vertex) meets edge c-d
  // anywhere but at a: a contact at the fixed end is its own (a neighbour's,
  // or one that another move of this round opens).
  static bool meets(const IPoint& a, const IPoint& b, const IPoint& c, const IPoint& d) {
    if (!segments_meet(a, b, c, d)) return false;
    if (iorient(c, d, a) != 0 || !on_segment(c, d, a)) return true;
    // a lies on c-d: two segments share more than that point only along a line.
    return iorient(c, d, b) == 0;
  }

  // Of the eight neighbours, the one closest to the bisector of the chosen side.
  IPoint best_neighbour(bool into_p) const {
    const double side = into_p ? 1 : -1;
    double best = -2;
    IPoint chosen = v_;
    for (i64 dx = -1; dx <= 1; ++dx) {
      for (i64 dy = -1; dy <= 1; ++dy) {
        if (!qualifies(dx, dy, into_p)) continue;
        const double c = side * (static_cast<double>(dx) * mx_ + static_cast<double>(dy) * my_) /
                         std::hypot(static_cast<double>(dx), static_cast<double>(dy));
        if (c > best) {
          best = c;
          chosen = {v_.x + dx, v_.y + dy};
        }
      }
    }
    return chosen;
  }

  // A wedge of angle t holds a grid point on its bisector about 1/t steps out:
  // doubling lengths, up to a small fraction of the shorter edge so the new
  // edges stay close to the old ones.
  IPoint along_bisector(bool into_p) const {
    const double side = into_p ? 1 : -1;
    for (double len = 2; len <= std::min(kMaxSteps, shortest_ / 4); len *= 2) {
      const i64 dx = std::llround(side * mx_ * len), dy = std::llround(side * my_ * len);
      if (qualifies(dx, dy, into_p)) return {v_.x + dx, v_.y + dy};
    }
    return v_;
  }

  static constexpr double kMaxSteps = 4096;
  const IPolygon& whole_;
  const IRing& own_;
  bool outer_;
  const std::vector<std::pair<IPoint, IPoint>>& near_;
  IPoint p_, v_, q_;
  double mx_ = 0, my_ = 0, shortest_ = 0;
};

// Of the endpoints f0, f1, e0, e1 (0..3), the one closest to the other
// segment, if it lies within one grid step of it; otherwise -1.
int endpoint_within_a_step(const IPoint& e0, const IPoint& e1, const IPoint& f0, const IPoint& f1) {
  auto distance_to = [](const IPoint& a, const IPoint& b, const IPoint& x) {
    const double dx = static_cast<double>(b.x - a.x), dy = static_cast<double>(b.y - a.y);
    const double len2 = dx * dx + dy * dy;
    double t = len2 > 0 ? (static_cast<double>(x.x - a.x) * dx + static_cast<double>(x.y - a.y) * dy) / len2 : 0;
    t = std::clamp(t, 0.0, 1.0);
    return std::hypot(static_cast<double>(x.x - a.x) - t * dx, static_cast<double>(x.y - a.y) - t * dy);
  };
  const double d[4] = {distance_to(e0, e1, f0), distance_to(e0, e1, f1), distance_to(f0, f1, e0),
                       distance_to(f0, f1, e1)};
  const int best = static_cast<int>(std::min_element(d, d + 4) - d);
  return d[best] <= 1 ? best : -1;
}

// Clipper's strictly simple output may still let rings touch: a hole at a
// vertex of the outer ring, two holes at a corner, a vertex on another ring's
// edge. Later stages need P simple (the medial axis needs the two sides of P
// apart), so each touching vertex moves one grid step (2^-27 of the extent)
// into P's interior angle there, which opens the contact into a neck.
void separate_touching(IPolygon& p) {
  for (int round = 0; round < 8; ++round) {
    const auto pairs = crossing_edges(p, 1u << 20);
    if (pairs.empty()) return;
    std::vector<std::pair<int, int>> moves;  // (boundary, vertex)
    for (const auto& [e, f] : pairs) {
      const IRing& re = ring_of(p, e.boundary);
      const IRing& rf = ring_of(p, f.boundary);
      const IPoint e0 = re[static_cast<std::size_t>(e.index)], e1 = re[(static_cast<std::size_t>(e.index) + 1) % re.size()];
      const IPoint f0 = rf[static_cast<std::size_t>(f.index)], f1 = rf[(static_cast<std::size_t>(f.index) + 1) % rf.size()];
      auto touches = [](const IPoint& a, const IPoint& b, const IPoint& x) {
        return iorient(a, b, x) == 0 && on_segment(a, b, x);
      };
      // Of two coinciding vertices the later one moves; a vertex on an edge moves.
      const int fn = static_cast<int>(rf.size()), en = static_cast<int>(re.size());
      if (touches(e0, e1, f0)) moves.emplace_back(f.boundary, f.index);
      else if (touches(e0, e1, f1)) moves.emplace_back(f.boundary, (f.index + 1) % fn);
      else if (touches(f0, f1, e0)) moves.emplace_back(e.boundary, e.index);
      else if (touches(f0, f1, e1)) moves.emplace_back(e.boundary, (e.index + 1) % en);
      // Clipper rounds the points where edges cross to the grid, so a vertex
      // it makes may end up a fraction of a step across another edge: that
      // vertex moves as if it touched the edge.
      else if (const int near_end = endpoint_within_a_step(e0, e1, f0, f1); near_end >= 0)
        moves.emplace_back(near_end < 2 ? f.boundary : e.boundary,
                           near_end == 0   ? f.index
                           : near_end == 1 ? (f.index + 1) % fn
                           : near_end == 2 ? e.index
                                           : (e.index + 1) % en);
      else
        throw GeometryError("boundary edges cross after repair: (" + std::to_string(e0.x) + "," + std::to_string(e0.y) +
                                ")-(" + std::to_string(e1.x) + "," + std::to_string(e1.y) + ") and (" +
                                std::to_string(f0.x) + "," + std::to_string(f0.y) + ")-(" + std::to_string(f1.x) + "," +
                                std::to_string(f1.y) + ") on boundaries " + std::to_string(f.boundary),
                            e.boundary, e.index);
    }
    std::sort(moves.begin(), moves.end());
    moves.erase(std::unique(moves.begin(), moves.end()), moves.end());
    const IPolygon before = p;
    // The edges each vertex of a contact touches: its moved edges must stay off them.
    std::map<std::pair<int, int>, std::vector<std::pair<IPoint, IPoint>>> near;
    auto segment = [&](const EdgeRef& e) {
      const IRing& r = ring_of(before, e.boundary);
      return std::pair{r[static_cast<std::size_t>(e.index)], r[(static_cast<std::size_t>(e.index) + 1) % r.size()]};
    };
    for (const auto& [e, f] : pairs) {
      for (const auto& [from, to] : {std::pair{e, f}, std::pair{f, e}}) {
        const int n = static_cast<int>(ring_of(before, from.boundary).size());
        near[{from.boundary, from.index}].push_back(segment(to));
        near[{from.boundary, (from.index + 1) % n}].push_back(segment(to));
      }
    }
    // Where several vertices coincide, only the last moves in this round:
    // moving two of them at once can make their edges cross.
    std::set<std::pair<i64, i64>> moved;
    for (auto it = moves.rbegin(); it != moves.rend(); ++it) {
      const auto [k, i] = *it;
      IRing& r = ring_of(p, k);
      const IPoint at = ring_of(before, k)[static_cast<std::size_t>(i)];
      if (!moved.insert({at.x, at.y}).second) continue;
      const IPoint to = Nudge(before, k, ring_of(before, k), static_cast<std::size_t>(i), near[{k, i}]).target();
      if (to == at) throw GeometryError("cannot separate boundaries that touch", k, i);
      r[static_cast<std::size_t>(i)] = to;
    }
  }
  if (!crossing_edges(p, 1).empty()) throw GeometryError("cannot separate boundaries that touch");
}

// Where nudging cannot open every contact (three or more rings meeting near one
// point, or contacts closer than a grid step to each other), Clipper closes them
// instead: P grows by a square of half-side `half` grid steps at each contact,
// which fills the tips that touch and leaves a wall between the rings. Each
// square adds at most (2 half)^2 square grid steps, i.e. about 1e-15 of P's area.
IPolygon close_contacts(const IPolygon& p, i64 half) {
  std::vector<IPoint> at;
  for (const auto& [e, f] : crossing_edges(p, 1u << 20)) {
    const IRing& re = ring_of(p, e.boundary);
    const IRing& rf = ring_of(p, f.boundary);
    const IPoint a = re[static_cast<std::size_t>(e.index)], b = re[(static_cast<std::size_t>(e.index) + 1) % re.size()];
    const IPoint c = rf[static_cast<std::size_t>(f.index)], d = rf[(static_cast<std::size_t>(f.index) + 1) % rf.size()];
    bool found = false;
    for (const auto& [x, y0, y1] : {std::tuple{a, c, d}, std::tuple{b, c, d}, std::tuple{c, a, b}, std::tuple{d, a, b}}) {
      if (iorient(y0, y1, x) == 0 && on_segment(y0, y1, x)) {
        at.push_back(x);
        found = true;
      }
    }
    if (found) continue;
    // A proper crossing (or a near touch Clipper rounded across): the square
    // goes where the lines meet, or at the nearer end when they are parallel.
    const double rx = static_cast<double>(b.x - a.x), ry = static_cast<double>(b.y - a.y);
    const double sx = static_cast<double>(d.x - c.x), sy = static_cast<double>(d.y - c.y);
    const double den = rx * sy - ry * sx;
    if (den != 0) {
      const double t = std::clamp((static_cast<double>(c.x - a.x) * sy - static_cast<double>(c.y - a.y) * sx) / den, 0.0, 1.0);
      at.push_back({static_cast<i64>(std::llround(static_cast<double>(a.x) + t * rx)),
                    static_cast<i64>(std::llround(static_cast<double>(a.y) + t * ry))});
    } else {
      at.push_back(a);
      at.push_back(b);
    }
  }
  ClipperLib::Clipper clipper;
  clipper.StrictlySimple(true);
  clipper.AddPath(to_clipper(p.outer), ClipperLib::ptSubject, true);
  for (const IRing& h : p.holes) clipper.AddPath(to_clipper(h), ClipperLib::ptSubject, true);
  for (const IPoint& q : at) {
    const Path square{IntPoint(q.x - half, q.y - half), IntPoint(q.x + half, q.y - half), IntPoint(q.x + half, q.y + half),
                      IntPoint(q.x - half, q.y + half)};
    clipper.AddPath(square, ClipperLib::ptClip, true);
  }
  ClipperLib::PolyTree tree;
  clipper.Execute(ClipperLib::ctUnion, tree, ClipperLib::pftNonZero, ClipperLib::pftNonZero);
  std::vector<Piece> pieces;
  collect(&tree, pieces);
  if (pieces.empty()) throw GeometryError("cannot separate boundaries that touch");
  const auto largest = std::max_element(pieces.begin(), pieces.end(),
                                        [](const Piece& x, const Piece& y) { return x.area2 < y.area2; });
  return IPolygon{std::move(largest->outer), std::move(largest->holes)};
}

// Moving a vertex of a contact can leave a hole on the wrong side of the outer
// ring where the two share a run of collinear edges (fuzzing found one: a
// sliver hole left outside, so P's area was wrong). Every hole's vertices must
// stay inside the outer ring; a vertex strictly inside a hole's edge chain is
// at least one grid step from the outer ring, far above the locator's rounding.
void require_nested(const IPolygon& p) {
  if (p.holes.empty()) return;
  Ring outer;
  outer.reserve(p.outer.size());
  for (const IPoint& q : p.outer) outer.push_back({static_cast<double>(q.x), static_cast<double>(q.y)});
  const io_detail::RingLocator locator(outer);
  for (std::size_t k = 0; k < p.holes.size(); ++k)
    for (const IPoint& q : p.holes[k])
      if (locator.locate({static_cast<double>(q.x), static_cast<double>(q.y)}) <= 0)
        throw GeometryError("a hole left the outer ring while separating contacts", static_cast<int>(k + 1), 0);
}

// Contacts that neither nudging nor closing with squares of up to 256 grid
// steps can remove: rings that meet in detail finer than the grid (fuzzing
// found a ring of needles a few units wide and 1.9e8 long). Closing with
// larger squares would change P by far more than its own detail, so the
// input is refused, at the place in its own coordinates.
InputError unseparable(const Grid& g, const IPolygon& p, const GeometryError& e) {
  std::string where;
  if (e.boundary() >= 0 && static_cast<std::size_t>(e.boundary()) <= p.holes.size() && e.vertex() >= 0 &&
      static_cast<std::size_t>(e.vertex()) < ring_of(p, e.boundary()).size()) {
    const Point q = from_grid(g, ring_of(p, e.boundary())[static_cast<std::size_t>(e.vertex())]);
    std::ostringstream at;
    at.precision(10);
    at << " near (" << q.x << ", " << q.y << ")";
    where = at.str();
  }
  std::ostringstream step;
  step.precision(3);
  step << 1 / g.scale;
  return InputError("boundaries touch" + where + " in detail finer than the coordinate grid (step " + step.str() +
                    ") can separate");
}

Shape make_shape(const Grid& g, Piece piece) {
  IPolygon ip{std::move(piece.outer), std::move(piece.holes)};
  for (i64 half = 1;; half *= 4) {
    IPolygon opened = ip;
    try {
      separate_touching(opened);
      require_nested(opened);
      ip = std::move(opened);
      break;
    } catch (const GeometryError& e) {
      if (half > 256) throw unseparable(g, opened, e);
      try {
        ip = close_contacts(ip, half);
      } catch (const GeometryError& closing) {
        throw unseparable(g, ip, closing);
      }
    }
  }
  canonical_start(ip.outer);
  for (IRing& h : ip.holes) canonical_start(h);
  std::sort(ip.holes.begin(), ip.holes.end(), [](const IRing& a, const IRing& b) {
    return std::tie(a[0].x, a[0].y) < std::tie(b[0].x, b[0].y);
  });
  Shape s;
  s.grid = g;
  s.polygon = from_grid(g, ip);
  s.mec = min_enclosing_circle(s.polygon);
  s.diameter = 2 * s.mec.radius;
  return s;
}
}  // namespace

std::vector<Shape> normalize_all(const Polygon& input, const NormalizeOptions& options) {
  validate_input(input);
  double x0, y0, x1, y1;
  bounds(input, x0, y0, x1, y1);
  const Grid g = grid_for_bounds(x0, y0, x1, y1);
  const IPolygon snapped = to_grid(g, input);

  // The outer ring is filled by non-zero winding whatever its orientation, so
  // a traced ring that crosses itself keeps every lobe; holes are subtracted.
  Path outer = to_clipper(snapped.outer);
  if (!ClipperLib::Orientation(outer)) ClipperLib::ReversePath(outer);
  ClipperLib::Clipper clipper;
  clipper.StrictlySimple(true);
  clipper.AddPath(outer, ClipperLib::ptSubject, true);
  for (const IRing& h : snapped.holes) {
    Path hole = to_clipper(h);
    if (!ClipperLib::Orientation(hole)) ClipperLib::ReversePath(hole);
    clipper.AddPath(hole, ClipperLib::ptClip, true);
  }
  ClipperLib::PolyTree tree;
  clipper.Execute(ClipperLib::ctDifference, tree, ClipperLib::pftNonZero, ClipperLib::pftNonZero);

  std::vector<Piece> pieces;
  collect(&tree, pieces);
  if (pieces.empty()) throw InputError("polygon has zero area");
  // Largest first; ties by position so that the order is deterministic.
  std::stable_sort(pieces.begin(), pieces.end(), [](const Piece& a, const Piece& b) {
    if (a.area2 != b.area2) return a.area2 > b.area2;
    return std::tie(a.outer[0].x, a.outer[0].y) < std::tie(b.outer[0].x, b.outer[0].y);
  });
  if (!options.keep_all) pieces.resize(1);
  std::vector<Shape> out;
  out.reserve(pieces.size());
  for (Piece& p : pieces) out.push_back(make_shape(g, std::move(p)));
  return out;
}

Shape normalize(const Polygon& input) { return std::move(normalize_all(input).front()); }

}  // namespace alphadecomp
