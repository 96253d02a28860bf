// Private to the medial engine: circle events (Voronoi vertices) of Boost's
// segment Voronoi builder, computed in a frame translated to the event's
// point site, with a forward bound on the absolute error.
//
// Why: Boost evaluates each circle event in double with a running relative
// error bound and redoes it in multi-precision arithmetic when the bound on x,
// y or lower_x exceeds 64 ulps. In absolute coordinates the terms that cancel
// are as large as the coordinates, so on MPEG-7 pixel staircases almost every
// point-segment-segment event failed the check, and the multi-precision
// fallback was most of the diagram's time. Here the sites are translated by
// an integer vector (exact), the circle is computed from small local values,
// and the absolute error of each local result is carried to the global value
// o + local. build.cpp puts every coordinate in [O, 1.25 O], so the global
// values are large and a small absolute error meets the same 64-ulp bound
// Boost requires of its lazy values. When it does not (near-parallel lines,
// huge circles, cases not handled here), Boost's own lazy functor runs on the
// original sites and falls back to exact arithmetic as before.
//
// Each formula is derived in the comment above its function (notes in
// docs/algorithm.md §Circle events). Of the two candidate circles, the one meant follows
// Boost's conventions: the three sites are consecutive arcs of the beach
// line, segment_index / point_index say where the segment(s) or the point
// stood in that order (index 2 flips the choice), and a segment site's
// region lies to the right of point0 -> point1. The choices were checked
// against Boost's exact functor on every circle event of the 1400 MPEG-7
// silhouettes (tests/medial_test.cpp repeats this on 50 and on random
// polygons). Segment-segment-segment events are left to Boost.
#pragma once
#include <boost/polygon/voronoi.hpp>

#include <algorithm>
#include <bit>
#include <cstdint>
#include <cmath>
#include <limits>

namespace alphadecomp::medial {

namespace circle_events_detail {

namespace bd = boost::polygon::detail;

// A double with a bound on its absolute error: |v - exact| <= e.
struct Approx {
  double v = 0;
  double e = 0;
};

// Unit roundoff of round-to-nearest double arithmetic.
constexpr double kU = std::numeric_limits<double>::epsilon() / 2;

[[gnu::always_inline]] inline Approx exact(double v) { return {v, 0}; }
[[gnu::always_inline]] inline Approx operator+(Approx a, Approx b) {
  const double s = a.v + b.v;
  return {s, a.e + b.e + kU * std::abs(s)};
}
[[gnu::always_inline]] inline Approx operator-(Approx a, Approx b) {
  const double s = a.v - b.v;
  return {s, a.e + b.e + kU * std::abs(s)};
}
[[gnu::always_inline]] inline Approx operator-(Approx a) { return {-a.v, a.e}; }
[[gnu::always_inline]] inline Approx operator*(Approx a, Approx b) {
  const double p = a.v * b.v;
  return {p, std::abs(a.v) * b.e + std::abs(b.v) * a.e + a.e * b.e + kU * std::abs(p)};
}
// A divisor whose sign is uncertain (|b.v| <= b.e) gives an unbounded error,
// which no result then passes.
[[gnu::always_inline]] inline Approx operator/(Approx a, Approx b) {
  const double q = a.v / b.v;
  const double margin = std::abs(b.v) - b.e;
  if (!(margin > 0)) return {q, std::numeric_limits<double>::infinity()};
  return {q, (a.e + std::abs(q) * b.e) / margin + kU * std::abs(q)};
}
// The exact argument is known to be >= 0; a computed negative value is
// rounding noise and is clamped.
[[gnu::always_inline]] inline Approx sqrt(Approx a) {
  const double x = std::max(a.v, 0.0);
  const double s = std::sqrt(x);
  const double root_e = std::sqrt(a.e);
  const double e = s > 0 ? std::min(a.e / s, root_e) : root_e;
  return {s, e + kU * s};
}
[[gnu::always_inline]] inline bool sign_certain(Approx a) { return std::abs(a.v) > a.e; }

template <typename CTT>
struct LocalFramePredicates : bd::voronoi_predicates<CTT> {
  using base = bd::voronoi_predicates<CTT>;
  using fpt_type = typename base::fpt_type;

  template <typename Site, typename Circle>
  class circle_formation_functor {
   public:
    using site_type = Site;
    using circle_type = Circle;
    using fallback_type = typename base::template lazy_circle_formation_functor<Site, Circle>;

    // A circle the local frame cannot vouch for comes from Boost's functor;
    // its lower_x is still ordered against the sites (after_sites_below())
    // when the local value, though not accurate enough to keep, tells the
    // side of the nearest integer.
    void ppp(const site_type& s1, const site_type& s2, const site_type& s3, circle_type& c) {
      rejected_.set = false;
      if (local_ppp(s1, s2, s3, c)) return;
      fallback_.ppp(s1, s2, s3, c);
      order_rejected(c);
    }
    void pps(const site_type& s1, const site_type& s2, const site_type& s3, int segment_index, circle_type& c) {
      rejected_.set = false;
      if (local_pps(s1, s2, s3, segment_index, c)) return;
      fallback_.pps(s1, s2, s3, segment_index, c);
      order_rejected(c);
    }
    void pss(const site_type& s1, const site_type& s2, const site_type& s3, int point_index, circle_type& c) {
      rejected_.set = false;
      if (local_pss(s1, s2, s3, point_index, c)) return;
      fallback_.pss(s1, s2, s3, point_index, c);
      order_rejected(c);
    }
    void sss(const site_type& s1, const site_type& s2, const site_type& s3, circle_type& c) {
      fallback_.sss(s1, s2, s3, c);
    }

    // The local_* functions below compute one case in the local frame and
    // return false when the result is not certainly within tolerance
    // (public for the tests).
    template <typename P>
    static Approx dx(const P& a, const P& o) {
      return exact(static_cast<double>(a.x()) - static_cast<double>(o.x()));
    }
    template <typename P>
    static Approx dy(const P& a, const P& o) {
      return exact(static_cast<double>(a.y()) - static_cast<double>(o.y()));
    }

    // Adds the integer origin back and accepts the circle only if x, y and
    // lower_x are each within Boost's lazy tolerance of the exact value.
    template <typename P>
    bool to_global(const P& o, Approx x, Approx y, Approx lower_x, circle_type& c) const {
      const Approx ox = exact(static_cast<double>(o.x())), oy = exact(static_cast<double>(o.y()));
      const Approx gx = ox + x, gy = oy + y, gl = ox + lower_x;
      if (!(accurate(gx) && accurate(gy) && accurate(gl))) {
        rejected_ = {true, ox.v, lower_x};
        return false;
      }
      c = circle_type(gx.v, gy.v, after_sites_below(ox.v, lower_x, gl.v));
      return true;
    }

    // Boost takes a site event before a circle event only when the site's x
    // is more than 64 ulps below the circle's lower_x (event_comparison_
    // predicate); within 64 ulps the circle goes first, right for a tie. Site
    // x are integers, and a circle whose exact lower_x lies just above an
    // integer k, within those 64 ulps, was taken before the sites at x = k,
    // though one of them may lie inside it and end it. Near-vertical edges
    // make this common: a circle tangent to such an edge at its end p has
    // its rightmost point r s^2 / 2 beyond p (radius r, slope s), 2e-6 at
    // r = 226, s = 1.3e-4, or 17 ulps at 6e8. The local lower_x tells the
    // side of k with an absolute error near kU times the radius, so when it
    // is certainly above k the stored value is moved just past the window
    // (at most 65 ulps, about Boost's own tolerance for lazy values), and
    // the sites at k come first. A tie, or a gap below the local error
    // bound, keeps Boost's order.
    // ox: the local frame's integer origin; lower_x: local, with its bound.
    static double after_sites_below(double ox, Approx lower_x, double global) {
      // Far from every integer (nearly always): nothing to move. Global
      // values below 2^31 put 65 ulps under 2^-14, and the error of a kept
      // or Boost's value under that.
      if (global > 0 && global < 0x1p31) {
        const double frac = global - static_cast<double>(static_cast<std::int64_t>(global));
        if (frac >= 0x1p-10 && frac <= 1 - 0x1p-10) return global;
      }
      if (!std::isfinite(lower_x.v) || !std::isfinite(lower_x.e)) return global;
      const double n = std::round(lower_x.v);
      const double above = lower_x.v - n;  // exact: x - round(x) is a double
      if (!(above > lower_x.e * (1 + 0x1p-30))) return global;
      const double k = ox + n;  // an integer, exact
      if (!(k > 0)) return global;  // the frame keeps every coordinate positive
      const double past = std::bit_cast<double>(std::bit_cast<std::uint64_t>(k) + (base::ULPS + 1));
      return std::max(global, past);
    }
    // 64 half-ulps (stricter than Boost's 64 ulps). The bound is itself
    // computed in double, each operation rounding it by at most kU
    // relatively; the factor 1 + 2^-30 covers far more operations than any
    // formula here has.
    static bool accurate(Approx g) {
      constexpr double kTolerance = 64 * kU;
      return std::isfinite(g.v) && g.e * (1 + 0x1p-30) <= kTolerance * std::abs(g.v);
    }

    // Circumcentre of three points, origin at s1: b = s2 - s1, c = s3 - s1,
    // centre (c_y |b|^2 - b_y |c|^2, b_x |c|^2 - c_x |b|^2) / (2 b x c),
    // radius |b| |c| |b - c| / |2 b x c|.
    bool local_ppp(const site_type& s1, const site_type& s2, const site_type& s3, circle_type& c) const {
      const auto& o = s1.point0();
      const Approx bx = dx(s2.point0(), o), by = dy(s2.point0(), o);
      const Approx cx = dx(s3.point0(), o), cy = dy(s3.point0(), o);
      const Approx d = (bx * cy - by * cx) * exact(2);
      if (!sign_certain(d)) return false;
      const Approx b2 = bx * bx + by * by, c2 = cx * cx + cy * cy;
      const Approx ex = bx - cx, ey = by - cy;
      const Approx x = (cy * b2 - by * c2) / d;
      const Approx y = (bx * c2 - cx * b2) / d;
      const Approx r = sqrt(b2 * c2 * (ex * ex + ey * ey)) / Approx{std::abs(d.v), d.e};
      if (!to_global(o, x, y, x + r, c)) return false;
      return true;
    }

    // Circle through the points s1, s2 tangent to the line of the segment s3.
    // Origin at s1, v = s2 - s1, w = perp(v) = (-v_y, v_x). With N a normal
    // of the line (not unit), D(p) = N . (p - point0), D_1, D_2 its values
    // at s1, s2 and D_M = (D_1 + D_2) / 2, the centre v / 2 + t w is as far
    // from s1 as from the line when
    //   a^2 t^2 - 2 b D_M t + ((a^2 + b^2) / 4 - D_M^2) = 0,
    // a = N . v, b = N . w, whose roots are
    //   t = (b D_M +- sqrt(Q)) / a^2 = (b^2 / 4 - D_1 D_2) / (b D_M -+ sqrt(Q)),
    // Q = (a^2 + b^2) D_1 D_2. Each root is evaluated in the form whose sum
    // does not cancel. Radius |v| sqrt(1/4 + t^2).
    bool local_pps(const site_type& s1, const site_type& s2, const site_type& s3, int segment_index,
                   circle_type& c) const {
      using i64 = typename base::int_x2_type;
      const auto& o = s1.point0();
      const auto& p2 = s2.point0();
      const auto& a0 = s3.point0();
      const auto& a1 = s3.point1();
      const i64 lx = static_cast<i64>(a1.x()) - a0.x(), ly = static_cast<i64>(a1.y()) - a0.y();
      const i64 vx = static_cast<i64>(p2.x()) - o.x(), vy = static_cast<i64>(p2.y()) - o.y();
      // N = (l_y, -l_x); D(p) = l_y (p_x - a0_x) - l_x (p_y - a0_y).
      const double d1v = base::robust_cross_product(ly, lx, static_cast<i64>(o.y()) - a0.y(),
                                                    static_cast<i64>(o.x()) - a0.x());
      const double d2v = base::robust_cross_product(ly, lx, static_cast<i64>(p2.y()) - a0.y(),
                                                    static_cast<i64>(p2.x()) - a0.x());
      const double av = base::robust_cross_product(ly, lx, vy, vx);   // N . v
      const double bv = -base::robust_cross_product(lx, -ly, vy, vx);  // N . w = -(l_x v_x + l_y v_y)
      const Approx d1{d1v, 2 * kU * std::abs(d1v)}, d2{d2v, 2 * kU * std::abs(d2v)};
      const Approx a{av, 2 * kU * std::abs(av)}, b{bv, 2 * kU * std::abs(bv)};
      const Approx dm = (d1 + d2) * exact(0.5);
      const Approx prod = d1 * d2;
      const Approx q = sqrt((a * a + b * b) * prod);
      const Approx bd = b * dm;
      // Boost's choice of circle: the smaller t except for segment_index 2.
      const double sigma = segment_index == 2 ? 1.0 : -1.0;
      Approx t;
      if (sigma * bd.v >= 0) {
        const Approx a2 = a * a;
        if (!sign_certain(a2)) return false;
        t = (sigma > 0 ? bd + q : bd - q) / a2;
      } else {
        const Approx den = sigma > 0 ? bd - q : bd + q;
        if (!sign_certain(den)) return false;
        t = (b * b * exact(0.25) - prod) / den;
      }
      const Approx fx = exact(static_cast<double>(vx)), fy = exact(static_cast<double>(vy));
      const Approx x = fx * exact(0.5) - t * fy;
      const Approx y = fy * exact(0.5) + t * fx;
      const Approx r = sqrt((fx * fx + fy * fy) * (exact(0.25) + t * t));
      if (!to_global(o, x, y, x + r, c)) return false;
      return true;
    }

    // Circle through the point s1 tangent to the lines of the segments s2, s3.
    // Origin at s1. With n_i the unit normal of line i towards the centre
    // and e_i >= 0 the distance of s1 from line i, the centre q satisfies
    // n_i . q + e_i = r (i = 1, 2) and |q| = r. The first two give
    // q = ((r - e_2) perp(n_1) - (r - e_1) perp(n_2)) / D, D = n_1 x n_2,
    // perp(x, y) = (-y, x); then |q| = r reduces to
    //   h r^2 - 2 (e_1 + e_2) r + ((e_1 - e_2)^2 / h + 2 e_1 e_2) = 0,
    // h = 1 - n_1 . n_2 = |n_1 - n_2|^2 / 2, with roots
    //   r = (e_1 + e_2 +- |n_1 + n_2| sqrt(e_1 e_2)) / h,
    // the smaller one evaluated as ((e_1 - e_2)^2 + 2 h e_1 e_2) /
    // (h (e_1 + e_2 + |n_1 + n_2| sqrt(e_1 e_2))): no term cancels, and a
    // double root (s1 on a line, e_i = 0) costs no accuracy.
    bool local_pss(const site_type& s1, const site_type& s2, const site_type& s3, int point_index,
                   circle_type& c) const {
      const auto& o = s1.point0();
      Approx n1x, n1y, e1, n2x, n2y, e2;
      if (!line(s2, o, n1x, n1y, e1) || !line(s3, o, n2x, n2y, e2)) return false;
      if (parallel(s2, s3)) return local_pss_parallel(o, n1x, n1y, e1, n2x, n2y, e2, point_index, c);
      const Approx det = n1x * n2y - n1y * n2x;
      if (!sign_certain(det)) return false;
      const Approx mx = n1x - n2x, my = n1y - n2y, px = n1x + n2x, py = n1y + n2y;
      const Approx h = (mx * mx + my * my) * exact(0.5);
      if (!sign_certain(h)) return false;
      const Approx s = sqrt(px * px + py * py);
      const Approx sum = e1 + e2, de = e1 - e2, prod = e1 * e2;
      const Approx far = sum + s * sqrt(prod);
      // Which root: see docs/algorithm.md §Circle events (checked against Boost's exact
      // functor on every event of the MPEG-7 set).
      const bool larger = (point_index == 2) == (det.v < 0);
      // s1 on both lines (e_1 = e_2 = 0): the circle of radius 0 at s1.
      const bool point = e1.v == 0 && e2.v == 0;
      const Approx r = point ? exact(0) : larger ? far / h : (de * de + exact(2) * h * prod) / (h * far);
      const Approx u1 = r - e2, u2 = r - e1;
      const Approx x = (u2 * n2y - u1 * n1y) / det;
      const Approx y = (u1 * n1x - u2 * n2x) / det;
      if (!to_global(o, x, y, x + r, c)) return false;
      return true;
    }

    static bool parallel(const site_type& s2, const site_type& s3) {
      using i64 = typename base::int_x2_type;
      return base::robust_cross_product(static_cast<i64>(s2.x1()) - s2.x0(), static_cast<i64>(s2.y1()) - s2.y0(),
                                        static_cast<i64>(s3.x1()) - s3.x0(),
                                        static_cast<i64>(s3.y1()) - s3.y0()) == 0;
    }

    // Parallel lines: the circle fits between them only when they face each
    // other (n_2 = -n_1); then r = (e_1 + e_2) / 2 and the centre is
    // n_1 (e_2 - e_1) / 2 + tau perp(n_1), tau = +- sqrt(e_1 e_2).
    template <typename P>
    bool local_pss_parallel(const P& o, Approx n1x, Approx n1y, Approx e1, Approx n2x, Approx n2y, Approx e2,
                            int point_index, circle_type& c) const {
      if (n1x.v * n2x.v + n1y.v * n2y.v >= 0) return false;
      const Approx r = (e1 + e2) * exact(0.5);
      const Approx m = (e2 - e1) * exact(0.5);
      Approx tau = sqrt(e1 * e2);
      // Which side: see docs/algorithm.md §Circle events.
      if (point_index == 2) tau = -tau;
      const Approx x = n1x * m - tau * n1y;
      const Approx y = n1y * m + tau * n1x;
      if (!to_global(o, x, y, x + r, c)) return false;
      return true;
    }

    // Unit normal (nx, ny) to the right of the segment site's point0 ->
    // point1, the side of its Voronoi region in Boost's convention, and the
    // distance e of the origin o from its line along that normal. False when
    // o is not certainly on that side or on the line.
    template <typename P>
    static bool line(const site_type& seg, const P& o, Approx& nx, Approx& ny, Approx& e) {
      using i64 = typename base::int_x2_type;
      const P& p = seg.point0();
      const P& q = seg.point1();
      const i64 ax = static_cast<i64>(q.x()) - p.x(), ay = static_cast<i64>(q.y()) - p.y();
      const i64 ox = static_cast<i64>(o.x()) - p.x(), oy = static_cast<i64>(o.y()) - p.y();
      // ay * ox - ax * oy, within one epsilon of the exact value (Boost).
      const double cr = base::robust_cross_product(ay, ax, oy, ox);
      if (cr < 0) return false;
      const double fx = static_cast<double>(ax), fy = static_cast<double>(ay);
      const Approx len = sqrt(exact(fx) * exact(fx) + exact(fy) * exact(fy));
      nx = exact(fy) / len;
      ny = exact(-fx) / len;
      e = Approx{cr, 4 * kU * cr} / len;
      return true;
    }

    void order_rejected(circle_type& c) const {
      if (rejected_.set) c.lower_x(after_sites_below(rejected_.ox, rejected_.lower_x, c.lower_x()));
    }

   private:
    // The local lower_x of the last circle to_global() turned down.
    struct Rejected {
      bool set = false;
      double ox = 0;
      Approx lower_x;
    };
    mutable Rejected rejected_;
    fallback_type fallback_;
  };

  template <typename Site, typename Circle>
  using circle_formation_predicate =
      typename base::template circle_formation_predicate<Site, Circle,
                                                         typename base::template circle_existence_predicate<Site>,
                                                         circle_formation_functor<Site, Circle>>;
};

}  // namespace circle_events_detail

// Boost.Polygon's predicates with local-frame circle events; the third
// template argument of boost::polygon::voronoi_builder.
using circle_events_detail::LocalFramePredicates;

}  // namespace alphadecomp::medial
