// Part cuts: the cut selection of the `natural` preset. It keeps the paper's
// features (pocket minima with their concavity and persistence) and its score
// of a cut (Eq. 3), but judges each cut on its own, in the part it would
// split, instead of resolving every minimum deeper than tau
// (docs/algorithm.md, "Part cuts").
#pragma once
#include <string>
#include <vector>

#include "alphadecomp/decompose.hpp"
#include "alphadecomp/features.hpp"
#include "alphadecomp/geometry.hpp"

namespace alphadecomp {

struct PartCutStats {
  int candidates = 0;  // proper diagonals from a minimum whose strength could reach min_strength
  int made = 0;        // cuts made
};

// The strength of the diagonal from s to t (vertices of P) with the cuts
// `made`: (c(s) + c(t)) / |st| in units of D, where c(v) is v's concavity only
// while the diagonal runs through an angle above pi that P's edges and the
// made cuts at v leave, and 0 otherwise; a vertex that is no pocket minimum,
// or one shallower than min_concavity, has c(v) = 0.
double part_cut_strength(const Shape& shape, const FeatureSet& features, VertexRef s, VertexRef t,
                         const std::vector<Cut>& made, const PartCutOptions& options = {});

// Greedy, strongest first. Candidates: the proper diagonals of P from every
// reflex pocket minimum of at least min_concavity to every other vertex of P.
// The strongest candidate, with the cuts made so far, is made when its
// strength is at least min_strength and it crosses none of them; candidates
// only lose strength as cuts are made. Ties go to canonical (from, to) order,
// so the result is deterministic. Cuts in canonical order, each scored with its
// strength when it was made.
std::vector<Cut> part_cuts(const Shape& shape, const FeatureSet& features, const PartCutOptions& options = {},
                           PartCutStats* stats = nullptr);

// The invariant of part_cuts(): "" when every cut is a proper diagonal from a
// minimum and no proper diagonal from a minimum that crosses none of the cuts
// has strength >= min_strength with them (so no cut was left out); otherwise
// the first problem. check() runs it for CutRule::PartCuts.
std::string check_part_cuts(const Shape& shape, const FeatureSet& features, const std::vector<Cut>& cuts,
                            const PartCutOptions& options = {});

}  // namespace alphadecomp
