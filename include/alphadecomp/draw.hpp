// Pictures of each stage, in the style of the paper's figures. Pure: each
// returns an <svg> element as text. Part of alphadecomp::tools.
#pragma once
#include <string>
#include <vector>

#include "alphadecomp/bridges.hpp"
#include "alphadecomp/decompose.hpp"
#include "alphadecomp/features.hpp"
#include "alphadecomp/report.hpp"

namespace alphadecomp {

// A quick single picture of a polygon: light fill, dark outline, holes visible.
std::string polygon_svg(const Polygon& p, double width_px = 480, const std::string& title = "");

// Figs. 4-5: the polygon, the alpha-convolution curve, the empty alpha-circles
// and the bridges.
std::string bridges_svg(const Shape& shape, double alpha, const std::vector<AlphaBridge>& bridges,
                        double width_px = 520);

// Fig. 2(a-c): pocket minima as red dots whose radius grows with concavity;
// intolerable minima (concavity > tau) are filled, the others hollow.
std::string features_svg(const Shape& shape, const FeatureSet& features, double tau, double width_px = 520);

// A persistence barcode: one bar per feature from its birth alpha to its
// death alpha (to the last sample for survivors), sorted by concavity, on a
// logarithmic alpha axis.
std::string persistence_svg(const FeatureSet& features, double tau, double width_px = 520);

// Figs. 9, 11-15: components in distinct colours, the cuts, and the pocket
// minima as dots sized by concavity.
std::string decomposition_svg(const Shape& shape, const FeatureSet& features, const Decomposition& d, double tau,
                              double width_px = 520);

// The same for an input of several pieces (normalize_all), drawn together;
// for one piece each is exactly the single-shape picture above.
std::string bridges_svg(const std::vector<Shape>& pieces, const std::vector<std::vector<AlphaBridge>>& bridges,
                        double alpha, double width_px = 520);
std::string features_svg(const std::vector<Shape>& pieces, const std::vector<FeatureSet>& features, double tau,
                         double width_px = 520);
std::string decomposition_svg(const std::vector<PieceResult>& pieces, double tau, double width_px = 520);

}  // namespace alphadecomp
