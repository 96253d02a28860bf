// ACD (Lien and Amato 2006) on the integer grid of the shape: holes are joined
// to the outer boundary first, then every component is cut at its most
// concave notch until its concavity is at most tau * D. Components are rings
// of P's vertex ids, so every cut is a diagonal between two vertices of P.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>

#include "acd/internal.hpp"
#include "alphadecomp/acd.hpp"
#include "alphadecomp/errors.hpp"
#include "geometry/exact.hpp"

namespace alphadecomp {
namespace {

struct Vertex {
  IPoint g;
  VertexRef ref;
};

using IdRing = std::vector<int>;

using exact::cross;
using exact::operator-;
using exact::on_open_segment;

// The direction t - v points strictly into the interior angle at v, which
// runs counter-clockwise from the edge to `next` to the edge to `prev`.
bool in_wedge(IPoint prev, IPoint v, IPoint next, IPoint t) {
  const exact::Vec a = next - v, b = prev - v, d = t - v;
  if (cross(a, b) > 0) return cross(a, d) > 0 && cross(d, b) > 0;
  return !(cross(b, d) >= 0 && cross(d, a) >= 0);
}

// Whether the edge (a, b) meets the segment (s, t) anywhere but at a shared end.
bool blocks(IPoint s, IPoint t, IPoint a, IPoint b) {
  if (on_open_segment(s, t, a) || on_open_segment(s, t, b)) return true;
  if (on_open_segment(a, b, s) || on_open_segment(a, b, t)) return true;
  return exact::segments_cross(s, t, a, b);
}

class Acd {
 public:
  Acd(const Shape& shape, const AcdOptions& options) : shape_(shape), options_(options) {
    const Polygon& p = shape.polygon;
    for (std::size_t k = 0; k < p.boundary_count(); ++k) {
      IdRing ring;
      const Ring& r = p.boundary(k);
      for (std::size_t i = 0; i < r.size(); ++i) {
        ring.push_back(static_cast<int>(vertices_.size()));
        vertices_.push_back({to_grid(shape.grid, r[i]), {static_cast<int>(k), static_cast<int>(i)}});
      }
      rings_.push_back(std::move(ring));
    }
    unit_ = shape.grid.scale * shape.diameter;  // grid units per D
  }

  Decomposition run() {
    IdRing outer = join_holes();
    std::vector<IdRing> work{std::move(outer)};
    while (!work.empty()) {
      IdRing ring = std::move(work.back());
      work.pop_back();
      IdRing a, b;
      if (resolve(ring, a, b)) {
        work.push_back(std::move(b));
        work.push_back(std::move(a));
      }
    }
    Decomposition d;
    std::sort(cuts_.begin(), cuts_.end(), [](const Cut& x, const Cut& y) {
      return std::tie(x.from, x.to) < std::tie(y.from, y.to);
    });
    d.cuts = cuts_;
    d.components = split(shape_.polygon, d.cuts);
    d.stats = stats_;
    return d;
  }

 private:
  IPoint at(const IdRing& r, std::size_t i) const { return vertices_[static_cast<std::size_t>(r[i])].g; }
  static std::size_t next(const IdRing& r, std::size_t i) { return i + 1 == r.size() ? 0 : i + 1; }
  static std::size_t prev(const IdRing& r, std::size_t i) { return i == 0 ? r.size() - 1 : i - 1; }

  bool wedge_ok(const IdRing& r, std::size_t i, IPoint t) const {
    return in_wedge(at(r, prev(r, i)), at(r, i), at(r, next(r, i)), t);
  }

  bool ring_blocks(const IdRing& r, IPoint s, IPoint t) const {
    const std::int64_t x0 = std::min(s.x, t.x), x1 = std::max(s.x, t.x);
    const std::int64_t y0 = std::min(s.y, t.y), y1 = std::max(s.y, t.y);
    for (std::size_t i = 0; i < r.size(); ++i) {
      const IPoint a = at(r, i), b = at(r, next(r, i));
      if (std::max(a.x, b.x) < x0 || std::min(a.x, b.x) > x1 || std::max(a.y, b.y) < y0 ||
          std::min(a.y, b.y) > y1)
        continue;
      if (blocks(s, t, a, b)) return true;
    }
    return false;
  }

  std::vector<double> concavity(const IdRing& r) const {
    std::vector<Point> pts;
    pts.reserve(r.size());
    for (std::size_t i = 0; i < r.size(); ++i) {
      const IPoint g = at(r, i);
      pts.push_back({static_cast<double>(g.x), static_cast<double>(g.y)});
    }
    return acd_detail::ring_concavity(pts, options_.measure);
  }

  double length(IPoint a, IPoint b) const {
    return std::hypot(static_cast<double>(a.x - b.x), static_cast<double>(a.y - b.y));
  }

  double score(double conc_x, double conc_ref, double len) const {
    const double c = conc_ref > 0 ? std::min(1.0, conc_x / conc_ref) : 0.0;
    return options_.weights.concavity * c - options_.weights.distance * len / unit_;
  }

  void add_cut(int u, int v, double s) {
    const Vertex& a = vertices_[static_cast<std::size_t>(u)];
    const Vertex& b = vertices_[static_cast<std::size_t>(v)];
    Cut c;
    c.from = a.ref;
    c.to = b.ref;
    c.a = from_grid(shape_.grid, a.g);
    c.b = from_grid(shape_.grid, b.g);
    if (c.to < c.from) {
      std::swap(c.from, c.to);
      std::swap(c.a, c.b);
    }
    c.score = s;
    cuts_.push_back(c);
    stats_.objective += s;
  }

  // Holes first (the paper's order of importance: a component with a hole is
  // never convex): largest hole first, each joined by the best-scoring cut
  // from one of its hull corners (or, failing that, any of its vertices) to
  // the outer ring as joined so far. A hole that no cut reaches yet, because
  // other holes hide it, waits for a later pass.
  IdRing join_holes() {
    IdRing outer = rings_[0];
    std::vector<std::size_t> pending(rings_.size() - 1);
    std::iota(pending.begin(), pending.end(), std::size_t{1});
    std::vector<double> hole_area(rings_.size(), 0.0);
    for (std::size_t k = 1; k < rings_.size(); ++k) hole_area[k] = std::abs(signed_area(shape_.polygon.boundary(k)));
    std::stable_sort(pending.begin(), pending.end(),
                     [&](std::size_t a, std::size_t b) { return hole_area[a] > hole_area[b]; });
    while (!pending.empty()) {
      bool joined = false;
      for (std::size_t n = 0; n < pending.size(); ++n) {
        if (join_hole(outer, pending[n], pending)) {
          pending.erase(pending.begin() + static_cast<std::ptrdiff_t>(n));
          joined = true;
          break;
        }
      }
      if (!joined) throw GeometryError("acd: no cut joins the hole to the boundary", static_cast<int>(pending[0]));
    }
    return outer;
  }

  bool join_hole(IdRing& outer, std::size_t hole, const std::vector<std::size_t>& pending) {
    const IdRing& h = rings_[hole];
    const std::vector<double> conc = concavity(outer);
    const double conc_ref = std::max(1.0, *std::max_element(conc.begin(), conc.end()));
    std::vector<Point> hp;
    for (std::size_t i = 0; i < h.size(); ++i) hp.push_back({static_cast<double>(at(h, i).x), static_cast<double>(at(h, i).y)});
    const std::vector<double> hole_conc = acd_detail::ring_concavity(hp);
    for (const bool corners_only : {true, false}) {
      struct Candidate {
        double score;
        std::size_t hi, oi;
      };
      std::vector<Candidate> cand;
      for (std::size_t hi = 0; hi < h.size(); ++hi) {
        if ((hole_conc[hi] == 0) != corners_only) continue;
        for (std::size_t oi = 0; oi < outer.size(); ++oi)
          cand.push_back({score(conc[oi], conc_ref, length(at(h, hi), at(outer, oi))), hi, oi});
      }
      std::stable_sort(cand.begin(), cand.end(), [](const Candidate& a, const Candidate& b) { return a.score > b.score; });
      for (const Candidate& c : cand) {
        ++stats_.candidates;
        const IPoint s = at(h, c.hi), t = at(outer, c.oi);
        if (!wedge_ok(h, c.hi, t) || !wedge_ok(outer, c.oi, s) || ring_blocks(outer, s, t) ||
            std::any_of(pending.begin(), pending.end(), [&](std::size_t k) { return ring_blocks(rings_[k], s, t); })) {
          ++stats_.rejected;
          continue;
        }
        add_cut(h[c.hi], outer[c.oi], c.score);
        IdRing merged(outer.begin(), outer.begin() + static_cast<std::ptrdiff_t>(c.oi) + 1);
        for (std::size_t s2 = 0; s2 <= h.size(); ++s2) merged.push_back(h[(c.hi + s2) % h.size()]);
        merged.insert(merged.end(), outer.begin() + static_cast<std::ptrdiff_t>(c.oi), outer.end());
        outer = std::move(merged);
        return true;
      }
    }
    return false;
  }

  bool reflex(const IdRing& r, std::size_t i) const { return exact::orient(at(r, prev(r, i)), at(r, i), at(r, next(r, i))) < 0; }

  // Cuts the ring at its most concave notch into a and b; false when the ring
  // is within tau (or, exceptionally, no notch above tau has a diagonal).
  bool resolve(const IdRing& r, IdRing& a, IdRing& b) {
    const std::vector<double> conc = concavity(r);
    std::vector<std::size_t> notches;
    for (std::size_t i = 0; i < r.size(); ++i) {
      if (conc[i] > options_.tau * unit_ && reflex(r, i)) notches.push_back(i);
    }
    std::stable_sort(notches.begin(), notches.end(), [&](std::size_t x, std::size_t y) { return conc[x] > conc[y]; });
    for (const std::size_t i : notches) {
      if (cut_at(r, i, conc, a, b)) return true;
    }
    if (!notches.empty()) ++stats_.unresolved;
    return false;
  }

  bool cut_at(const IdRing& r, std::size_t i, const std::vector<double>& conc, IdRing& a, IdRing& b) {
    const IPoint v = at(r, i), p = at(r, prev(r, i)), n = at(r, next(r, i));
    struct Candidate {
      double score;
      std::size_t j;
    };
    // Cuts inside the cone between the extensions of the notch's edges leave
    // no reflex angle at it; others are a fallback that still makes progress.
    std::vector<Candidate> in_cone, others;
    for (std::size_t j = 0; j < r.size(); ++j) {
      const IPoint t = at(r, j);
      if (t == v || j == prev(r, i) || j == next(r, i)) continue;
      const exact::Vec d = t - v;
      const bool cone = cross(n - v, d) >= 0 && cross(d, p - v) >= 0;
      (cone ? in_cone : others).push_back({score(conc[j], conc[i], length(v, t)), j});
    }
    for (auto* list : {&in_cone, &others}) {
      std::stable_sort(list->begin(), list->end(), [](const Candidate& x, const Candidate& y) { return x.score > y.score; });
      for (const Candidate& c : *list) {
        ++stats_.candidates;
        const IPoint t = at(r, c.j);
        if (!wedge_ok(r, i, t) || !wedge_ok(r, c.j, v) || ring_blocks(r, v, t)) {
          ++stats_.rejected;
          continue;
        }
        add_cut(r[i], r[c.j], c.score);
        const std::size_t lo = std::min(i, c.j), hi = std::max(i, c.j);
        a.assign(r.begin() + static_cast<std::ptrdiff_t>(lo), r.begin() + static_cast<std::ptrdiff_t>(hi) + 1);
        b.assign(r.begin() + static_cast<std::ptrdiff_t>(hi), r.end());
        b.insert(b.end(), r.begin(), r.begin() + static_cast<std::ptrdiff_t>(lo) + 1);
        return true;
      }
    }
    return false;
  }

  const Shape& shape_;
  AcdOptions options_;
  std::vector<Vertex> vertices_;
  std::vector<IdRing> rings_;
  double unit_ = 1;
  std::vector<Cut> cuts_;
  CutStats stats_;
};

void validate(const AcdOptions& o) {
  const auto bad = [](double x) { return !std::isfinite(x) || x < 0; };
  if (bad(o.tau)) throw InputError("acd: tau must be a finite number >= 0");
  if (bad(o.weights.concavity) || bad(o.weights.distance))
    throw InputError("acd: the weights must be finite numbers >= 0");
}

}  // namespace

Decomposition acd_decompose(const Shape& shape, const AcdOptions& options) {
  validate(options);
  return Acd(shape, options).run();
}

}  // namespace alphadecomp
