// Plane sweeps over the edges of rings on the integer grid (Shamos-Hoey),
// exact and O((n + k) log n) for n edges and k reported pairs: the simplicity
// test that lets normalisation skip its repair, and the contact finder that
// its repair and the checker use.
#pragma once
#include <cstddef>
#include <utility>
#include <vector>

#include "alphadecomp/geometry.hpp"

namespace alphadecomp::sweep {

// The rings a sweep looks at: EdgeRef::boundary k names rings[k].
using Rings = std::vector<const IRing*>;
Rings rings_of(const IPolygon& p);

// Pairs of edges that meet other than consecutive edges of one ring at their
// common vertex (and without folding back over each other), each pair once
// with the smaller EdgeRef first, sorted; at most max_report of them. While no
// two edges cross at a point interior to both, every such pair is found: at a
// point where rings touch, all edges through it pair up. Past the first proper
// crossing in sweep order the report is no longer complete, but it always
// holds at least one pair when any edges meet.
std::vector<std::pair<EdgeRef, EdgeRef>> meeting_edges(const Rings& rings, std::size_t max_report);

// Pairs of edges of which one ends at a vertex lying within a grid step of
// the other without touching it, each pair once with the smaller EdgeRef
// first, sorted; at most max_report of them. While no two edges meet, every
// vertex closer than half a step to an edge is in a pair. The medial
// engine's Voronoi diagram cannot tell the sides of a gap narrower than a
// step apart (it failed on such gaps with "Voronoi edge of unknown side" and
// "Voronoi edges on both sides of P meet"): normalisation opens them like
// contacts.
std::vector<std::pair<EdgeRef, EdgeRef>> close_pairs(const Rings& rings, std::size_t max_report);

// Both at once, in two sweeps instead of three: meeting_edges and
// close_pairs with every pair reported. When both are empty, `nested` is
// is_simple_and_nested() of the rings (taken as a polygon, the outer ring
// first), found in the same sweeps.
struct Contacts {
  std::vector<std::pair<EdgeRef, EdgeRef>> meeting, close;
  bool nested = false;
};
Contacts contacts(const Rings& rings);

// Whether no two edges of p meet (as above), close_pairs finds no vertex
// near an edge, no edge has zero length, every ring has nonzero area, and every hole lies inside the outer ring and outside
// every other hole: the polygon is already what normalisation makes of it, up
// to orientation, collinear vertices and vertex order. Stops at the first fault.
bool is_simple_and_nested(const IPolygon& p);

// Where a point lies among rings that do not cross: on an edge, or in the
// face just above the edge directly below it, that is, inside `ring` (its
// interior lies above that edge) or just outside it. ring = -1: no edge lies
// below, the point is outside every ring.
struct Location {
  bool on_boundary = false;
  int ring = -1;
  bool inside = false;
};
// Every query at once, in O((n + q) log n). With `uncrossed`, the caller's
// word that no two edges cross at a point interior to both (as when no pair
// meeting_edges() or contacts() reports crosses: the first crossing in sweep
// order would be among them), a few points are each tested against every
// edge instead, in O(q n), with the sweep's answers.
std::vector<Location> locate(const Rings& rings, const std::vector<IPoint>& queries, bool uncrossed = false);

}  // namespace alphadecomp::sweep
