// Private: the alpha-bridges from a Voronoi diagram of only those sites of P
// that bridges at the smallest alpha can touch (proxy.cpp explains why the
// result is the one of the whole of P, bit for bit).
#pragma once
#include <optional>
#include <vector>

#include "alphadecomp/bridges.hpp"

namespace alphadecomp::medial {

// The share of P's sites (vertices and edges) above which the full diagram is
// built instead: a smaller diagram that saves little is not worth its checks.
inline constexpr double kProxyMaxShare = 0.6;

// The bridges at every alpha, as bridges(*medial_axis(shape), alpha) gives
// them, or nullopt when the reduced diagram cannot vouch for every one of them
// (a bridge in a hole, a bridge on the bisector of two edges whose vertex is
// not certainly the full diagram's, more than max_share of P's sites kept,
// invalid input); the caller then builds the full axis.
std::optional<std::vector<std::vector<AlphaBridge>>> proxy_bridges(const Shape& shape,
                                                                   const std::vector<double>& alphas,
                                                                   double max_share = kProxyMaxShare);

}  // namespace alphadecomp::medial
