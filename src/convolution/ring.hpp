// Private: one boundary of a normalised shape in local coordinates, with the
// per-edge data every convolution step needs.
#pragma once
#include <algorithm>
#include <cmath>
#include <vector>

#include "alphadecomp/geometry.hpp"

namespace alphadecomp::conv {

inline Point operator+(Point a, Point b) { return {a.x + b.x, a.y + b.y}; }
inline Point operator-(Point a, Point b) { return {a.x - b.x, a.y - b.y}; }
inline Point operator*(double s, Point a) { return {s * a.x, s * a.y}; }
inline double dot(Point a, Point b) { return a.x * b.x + a.y * b.y; }
inline double cross(Point a, Point b) { return a.x * b.y - a.y * b.x; }
inline double norm(Point a) { return std::sqrt(a.x * a.x + a.y * a.y); }

// Squared distance from p to segment ab, for segments of positive length.
inline double segment_distance2(Point p, Point a, Point b) {
  const Point d = b - a;
  const Point f = p - a;
  const double t = dot(f, d);
  if (t <= 0) return dot(f, f);
  const double dd = dot(d, d);
  if (t >= dd) {
    const Point g = p - b;
    return dot(g, g);
  }
  const double c = cross(d, f);
  return c * c / dd;
}
// Squared distance between segments ab and cd (either may be a point).
inline double segments_distance2(Point a, Point b, Point c, Point d) {
  const double o1 = cross(b - a, c - a);
  const double o2 = cross(b - a, d - a);
  const double o3 = cross(d - c, a - c);
  const double o4 = cross(d - c, b - c);
  if (((o1 > 0 && o2 < 0) || (o1 < 0 && o2 > 0)) && ((o3 > 0 && o4 < 0) || (o3 < 0 && o4 > 0))) return 0;
  const double x = std::min(segment_distance2(a, c, d), segment_distance2(b, c, d));
  const double y = std::min(segment_distance2(c, a, b), segment_distance2(d, a, b));
  return std::min(x, y);
}
inline double segment_distance(Point p, Point a, Point b) { return std::sqrt(segment_distance2(p, a, b)); }

// The r-neighbourhood of a piece of an arc of radius r around `center`
// (counterclockwise from p0 to p1, less than a half turn), for ruling out
// edges before the exact clip: the discs of radius r at its two ends and the
// sector of radius 2r over its angle (a point whose direction from the centre
// lies in the piece's angle is nearest to the arc point in that direction;
// any other is nearest to an end). Widened by a relative 2e-9, so that an
// edge it rules out is farther than r from the piece by far more than
// rounding.
struct ArcReach {
  Point center;
  Point p0, p1;  // the piece's ends
  double end2 = 0;     // squared radius of the end discs
  double sector2 = 0;  // squared radius of the sector
  bool wide = true;    // within 1e-3 of a half turn (or unset), where the wedge test is not safe: no test
  ArcReach() = default;
  ArcReach(Point c, Point a, Point b, double r)
      : center(c), p0(a), p1(b), end2(r * r * (1 + 4e-9)), sector2(4 * r * r * (1 + 4e-9)) {
    const Point w0 = p0 - center;
    const Point w1 = p1 - center;
    wide = !(dot(w0, w1) > 0 || cross(w0, w1) > 1e-3 * r * r);
  }
  // Whether segment ab may come closer than r to the piece.
  [[nodiscard]] bool reaches(Point a, Point b) const {
    if (wide) return true;
    if (segment_distance2(p0, a, b) < end2 || segment_distance2(p1, a, b) < end2) return true;
    // The part of ab inside the piece's wedge (the meet of two half-planes,
    // the angle being less than a half turn), then its distance to the centre.
    const Point w0 = p0 - center;
    const Point w1 = p1 - center;
    const Point fa = a - center;
    const Point fb = b - center;
    double t0 = 0;
    double t1 = 1;
    const double va[2] = {cross(w0, fa), cross(fa, w1)};
    const double vb[2] = {cross(w0, fb), cross(fb, w1)};
    for (int k = 0; k < 2; ++k) {
      if (va[k] < 0 && vb[k] < 0) return false;
      if (va[k] < 0) t0 = std::max(t0, va[k] / (va[k] - vb[k]));
      if (vb[k] < 0) t1 = std::min(t1, va[k] / (va[k] - vb[k]));
    }
    if (!(t0 <= t1)) return false;
    const Point d = b - a;
    return segment_distance2(center, a + t0 * d, a + t1 * d) < sector2;
  }
};

// Boundary `k` shifted by -origin. Coordinates near the origin keep the
// intersection arithmetic accurate for shapes far from (0, 0).
struct LocalRing {
  int boundary = 0;
  std::vector<Point> v;       // vertices
  std::vector<Point> dir;     // unit direction of edge i (v[i] -> v[i+1])
  std::vector<Point> normal;  // outward (right) unit normal of edge i
  std::vector<double> length; // length of edge i
  std::vector<char> convex;   // vertex i is a left turn (interior angle < pi)
  double mean_length = 0;     // of the edges

  [[nodiscard]] int size() const { return static_cast<int>(v.size()); }
  [[nodiscard]] int next(int i) const { return i + 1 == size() ? 0 : i + 1; }
  [[nodiscard]] int prev(int i) const { return i == 0 ? size() - 1 : i - 1; }
  [[nodiscard]] double edge_distance2(Point p, int j) const { return segment_distance2(p, v[j], v[next(j)]); }
};

LocalRing make_local_ring(const Polygon& polygon, int k, Point origin);

// An edge with what its distance test needs, so no division is left (shared
// by the edge tree and the edge grid).
struct EdgeSegment {
  Point a, b;
  Point d;        // b - a
  double dd;      // |d|^2
  double inv_dd;  // 1 / |d|^2
  [[nodiscard]] double distance2(Point p) const {
    const Point f = p - a;
    const double t = dot(f, d);
    if (t <= 0) return dot(f, f);
    if (t >= dd) {
      const Point g = p - b;
      return dot(g, g);
    }
    const double c = cross(d, f);
    return c * c * inv_dd;
  }
};

}  // namespace alphadecomp::conv
