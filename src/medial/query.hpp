// Private: the pieces of an alpha query shared by the medial axis built on all
// of P (query.cpp) and the one built on a subset of its sites (proxy.cpp).
#pragma once
#include <vector>

#include "alphadecomp/bridges.hpp"
#include "medial/axis.hpp"

namespace alphadecomp::medial {

// The grid-unit radius of the bridges at alpha. Throws InputError unless alpha
// is finite and positive.
double grid_radius(double diameter, const Grid& grid, double alpha);

// A point of the axis at the query clearance: edge, which root of the
// clearance equation (0: the smaller t or the only one, 1: the larger), and t.
struct Crossing {
  int edge = 0;
  int which = 0;
  double t = 0;
};

// A solution of c(t) = r on an edge; `which` tells the two roots of a convex
// clearance apart (0: -tau or the only root of an affine one, 1: +tau).
struct Root {
  double t = 0;
  int which = 0;
};

// Solutions of c(t) = r on the edge, at most two (c is convex or affine in t),
// in ascending t. A solution within a billionth of r of an end vertex counts
// as that vertex: kept at the leaf end, left out at the root end.
int solve(const AxisEdge& e, double r, Root roots[2]);

// What make_bridge() reads besides the edge: P in user and grid coordinates.
struct BridgeContext {
  const Polygon& polygon;
  const Rings& rings;
  const Grid& grid;
};

// The bridge at x(t) on e: centre, tangent points, sources and pocket.
AlphaBridge make_bridge(const BridgeContext& context, const AxisEdge& e, double t);

// The positions in `made` of its non-degenerate bridges (tangent points
// within 1e-8 D in x and y), in canonical order.
std::vector<int> canonical_order(double diameter, std::vector<AlphaBridge>& made);

}  // namespace alphadecomp::medial
