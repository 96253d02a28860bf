// Section 4.2: alpha-bridges and their pockets, from two engines.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "alphadecomp/geometry.hpp"
#include "alphadecomp/types.hpp"

namespace alphadecomp {

// One side of a bridge's source pair (Lemma 4.5): a vertex or an edge of P.
// Edge (boundary, index) runs from vertex index to index+1 of that boundary.
struct Source {
  enum class Kind { Vertex, Edge };
  Kind kind = Kind::Vertex;
  int boundary = 0;
  int index = 0;
  friend bool operator==(const Source&, const Source&) = default;
};

// The boundary interval closed off by a bridge (Definition 4.2). Its vertices
// are first, first+1, ..., last of `boundary`, in the ring's stored order and
// wrapping around; `a` (start) lies on the pocket's first edge or vertex and
// `b` (end) on its last. The region enclosed by the pocket and the bridge lies
// in the complement of P. For a hole, the pocket is the side that does not
// contain the hole's root, the centre of its largest empty circle.
// Indices: first = source_a's vertex, or (source_a's edge + 1) mod n;
// last = source_b's vertex, or source_b's edge. A bridge from the reflex
// vertex v alone (a and b on the two edges at v) has first == last == v.
struct Pocket {
  int boundary = 0;
  int first = 0;
  int last = 0;
  friend bool operator==(const Pocket&, const Pocket&) = default;
};

struct AlphaBridge {
  Point center;   // the convolution intersection x, on the exterior medial axis
  Point a;        // tangent point at the start of the pocket
  Point b;        // tangent point at the end of the pocket
  Source source_a;
  Source source_b;
  Pocket pocket;
};

// The canonical order of bridges, the order both engines return: by pocket
// (boundary, first, last), then by centre.
inline bool canonical_less(const AlphaBridge& p, const AlphaBridge& q) {
  if (p.pocket.boundary != q.pocket.boundary) return p.pocket.boundary < q.pocket.boundary;
  if (p.pocket.first != q.pocket.first) return p.pocket.first < q.pocket.first;
  if (p.pocket.last != q.pocket.last) return p.pocket.last < q.pocket.last;
  if (p.center.x != q.center.x) return p.center.x < q.center.x;
  return p.center.y < q.center.y;
}

enum class Engine { Medial, Convolution };

// "medial", "convolution": the names on the command line, in Python and in
// reports (preset.cpp holds the names of every option enum).
const char* to_string(Engine engine);
// Inverse of to_string, case-sensitive. Throws InputError naming the choices.
Engine parse_engine(const std::string& name);

// The exterior medial axis of P (outside the outer boundary and inside the
// holes), built once from Boost.Polygon's segment Voronoi diagram. It answers
// bridge queries for every alpha. Opaque: build with medial_axis().
class MedialAxis;
struct MedialAxisDeleter {
  void operator()(MedialAxis* m) const;
};
using MedialAxisPtr = std::unique_ptr<MedialAxis, MedialAxisDeleter>;

MedialAxisPtr medial_axis(const Shape& shape);
// The bridges at alpha (radius r = alpha * D / 2), in canonical order:
// by pocket (boundary, first, last), then by centre. Both engines leave out a
// bridge whose a and b coincide to 1e-8 * D in x and in y (at a nearly flat
// reflex vertex); it closes off no measurable pocket.
std::vector<AlphaBridge> bridges(const MedialAxis& axis, double alpha);
// The alpha values (2 * clearance / D) in [lo, hi] where the set of bridges
// changes combinatorially: the clearances of the axis's vertices (Voronoi
// vertices and the turning points of its curved and point-point edges),
// sorted, unique. Between two consecutive values every bridge moves
// continuously and none appears or vanishes.
std::vector<double> critical_alphas(const MedialAxis& axis, double lo, double hi);
// The D the axis was built with (shape.diameter).
double axis_diameter(const MedialAxis& axis);
// Lemma 4.8 across alpha: for each bridge of bridges(axis, alpha), in that
// canonical order, the indices into bridges(axis, alpha2) (alpha2 > alpha) of
// the bridges whose pockets contain its pocket, innermost first. They are the
// points of clearance alpha2 * D / 2 on the axis between its centre and the
// root. Empty only for a bridge in a hole whose largest empty circle is
// smaller than alpha2 * D / 2 (the hole no longer yields bridges).
std::vector<std::vector<int>> enclosing_bridges(const MedialAxis& axis, double alpha, double alpha2);

// The paper's own route: intersections of non-adjacent elements of the
// alpha-convolution whose alpha-circle is empty. Same canonical order.
std::vector<AlphaBridge> convolution_bridges(const Shape& shape, double alpha);

// The bridges at each of `alphas` from the medial engine: bit for bit those of
// bridges(*medial_axis(shape), alpha) for each alpha, from a Voronoi diagram
// of only the sites of P that bridges at the smallest alpha can touch when
// that is safe, of all of P otherwise (docs/algorithm.md, "The reduced
// diagram"). Throws as medial_axis() and bridges() do.
std::vector<std::vector<AlphaBridge>> medial_bridges(const Shape& shape, const std::vector<double>& alphas);

// Either engine behind one call.
std::vector<AlphaBridge> bridges(const Shape& shape, double alpha, Engine engine = Engine::Medial);

// Invariant checker: every bridge's circle of radius r at `center` is empty of
// P (up to tol * D), touches P at a and b, and its pocket encloses a region
// outside P. Returns a description of the first violation, or "" if none.
std::string check_bridges(const Shape& shape, double alpha, const std::vector<AlphaBridge>& bridges,
                          double tol = 1e-9);

}  // namespace alphadecomp
