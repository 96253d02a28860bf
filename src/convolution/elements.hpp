// Private: the alpha-convolution elements that can carry a bridge centre, and
// the clipping of each one against the r-neighbourhoods of the other edges.
#pragma once
#include <vector>

#include "convolution/edge_grid.hpp"
#include "convolution/edge_tree.hpp"
#include "convolution/ring.hpp"

namespace alphadecomp::conv {

// A translated edge (arc == false) or the arc at a convex vertex. Reverse
// arcs at reflex vertices are left out: every point on them is closer than r
// to an incident edge. A segment is parametrised by arc length s; an arc
// (always shorter than a half circle) by s = 1 - cos(theta), theta the angle
// from its start, which is monotone and needs no trigonometry.
struct Element {
  bool arc = false;
  int index = 0;      // edge index, or vertex index for an arc
  Point origin;       // segment start, or arc centre
  Point dir;          // segment direction, or the arc's unit start direction
  double radius = 0;  // arc radius r
  double length = 0;  // the parameter at the end

  // Inline: the clipping evaluates it at every interval it classifies.
  [[nodiscard]] Point at(double s) const {
    if (!arc) return origin + s * dir;
    const double c = 1 - s;
    const double t = s * (2 - s);
    const double sn = t > 0 ? std::sqrt(t) : 0.0;
    return {origin.x + radius * (c * dir.x - sn * dir.y), origin.y + radius * (c * dir.y + sn * dir.x)};
  }
  // The largest distance from at(mid) to a point of the piece [lo, hi].
  // Inline: every piece needs it.
  [[nodiscard]] double reach(double lo, double hi, Point mid) const {
    if (!arc) return 0.5 * (hi - lo);
    // On a circle the distance grows with the angle up to a half turn, so
    // the far end of the piece is the farthest point.
    const double a = norm(at(lo) - mid);
    const double b = norm(at(hi) - mid);
    return a > b ? a : b;
  }
};

Element edge_element(const LocalRing& ring, int i, double r);
Element arc_element(const LocalRing& ring, int i, double r);

// The cover of the piece [lo, hi] of e at radius r (see EdgeTree::Cover):
// its ends, and for an arc the meeting point of the tangents at the ends;
// and its chord screen. False (and no polygon) for an arc piece wider than
// 120 degrees, where that point runs off; covers are only an early out.
bool cover_piece(const Element& e, double lo, double hi, double r, EdgeTree::Cover& cover);

// An element found wholly blocked at radius `dead` is wholly blocked at r
// too: the same radius, or a larger one by more than any rounding could blur
// (the discs tangent at a point of P with centres on one ray are nested, so
// an element's free part only shrinks as r grows).
inline bool dead_at(double dead, double r) { return r == dead || r >= dead * (1 + 1e-6); }

// What bounds a free interval: nothing (the element's own end), or the
// r-neighbourhood of an edge interior or of a vertex, which is the other
// source of the bridge centred there.
struct Cause {
  enum class Kind { None, Edge, Vertex };
  Kind kind = Kind::None;
  int index = 0;
};

struct FreeInterval {
  double s0 = 0;
  double s1 = 0;
  Cause left;
  Cause right;
};

// Whether the clipping at radius r tests covers (see EdgeTree::Cover).
bool uses_covers(const LocalRing& ring, double r);
// The grid for the clipping and the bridges' touch queries at radius r, where
// r spans at most a few edges (not usable above that, or when the grid
// would be too fine or too crowded).
EdgeGrid clip_grid(const LocalRing& ring, double r);

struct Blocked;
struct Root;
struct Roots;

// Clips the elements of one ring at one radius. Holds the scratch space, so
// one clipper serves every element of the ring without allocating per piece.
class ElementClipper {
 public:
  // arc_bound (may be null): arc_bounds() of the ring. grid (may be null or
  // not usable): clip_grid() of the ring at r, used instead of the tree.
  // dead (may be null): per element, 2 per vertex (edge i at 2i, the arc at
  // vertex i at 2i + 1), the smallest radius at which it was found wholly
  // blocked (infinity if never); read and lowered by free_intervals.
  ElementClipper(const LocalRing& ring, const EdgeTree& tree, double r, const EdgeGrid* grid = nullptr,
                 double* dead = nullptr);
  ~ElementClipper();
  ElementClipper(const ElementClipper&) = delete;
  ElementClipper& operator=(const ElementClipper&) = delete;

  // The parts of `e` at distance >= r from every edge of the ring: the part
  // of the convolution on the boundary of P (+) r-disc. Their interior end
  // points are the alpha-bridge centres on `e`. Valid until the next call.
  const std::vector<FreeInterval>& free_intervals(const Element& e);

 private:
  void clip(double lo, double hi, Cause left, Cause right, const std::vector<int>& near,
            const EdgeTree::Cover& cover, std::vector<FreeInterval>& free);
  void clip_element(const Element& e);
  void emit(const FreeInterval& f);
  void circle_roots(int w, Roots& roots);
  void blocked_by_edge(int j, double lo, double hi);
  void piece(double lo, double hi, Cause left, Cause right, int depth);
  bool cover_of(double lo, double hi, EdgeTree::Cover& cover) const;
  bool recently_blocked(Point m, double inner2, const EdgeTree::Cover* cover);
  void blocked_recently(int j);

  const LocalRing& ring_;
  double* dead_;
  const EdgeTree& tree_;
  const EdgeGrid* grid_;  // null unless usable
  double r_;
  const Element* e_ = nullptr;
  bool covers_;  // whether pieces are tested against covers (see EdgeTree::Cover)
  int skip_[3] = {-1, -1, -1};  // edges that cannot come closer than r to e
  // The edges that last rejected a whole piece, most recent first: along a
  // ring the next element's pieces usually lie in the same edge's stadium.
  static constexpr int kRecent = 2;
  int recent_[kRecent] = {-1, -1};
  std::vector<int> near_;
  std::vector<int> locals_;
  std::vector<Blocked> blocked_;
  std::vector<std::vector<FreeInterval>> free_;  // one per recursion depth
  std::vector<FreeInterval> out_;
  // Edge j is already clipped off the current piece when applied_[j] ==
  // stamp_ (a new stamp per element); undo_ lists the marks to take back.
  int stamp_ = 0;
  std::vector<int> applied_;
  std::vector<int> undo_;
  struct CircleRoots {
    int stamp = 0;
    int count = 0;
    double s[2] = {0, 0};
  };
  std::vector<CircleRoots> circles_;
};

}  // namespace alphadecomp::conv
