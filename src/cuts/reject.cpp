// Section 5.1's early rejection: drop the potential cuts that cannot help to
// resolve a pocket minimum, keeping enough that every minimum still can be.
#include <algorithm>
#include <map>

#include "alphadecomp/cuts.hpp"
#include "cuts/internal.hpp"

namespace alphadecomp {
namespace {

// One of the two features lies on the other's parent chain, i.e. both minima
// sit in one subtree of the pocket hierarchy.
bool same_subtree(const FeatureSet& features, int a, int b) {
  const int n = static_cast<int>(features.minima.size());
  auto on_chain = [&](int from, int target) {
    for (int f = from, steps = 0; f >= 0 && steps <= n; f = features.minima[static_cast<std::size_t>(f)].parent, ++steps)
      if (f == target) return true;
    return false;
  };
  return on_chain(a, b) || on_chain(b, a);
}

// Cut sets ordered for a backup: fewest diagonals, then the highest score
// (equal up to rounding counts as equal), then InvariantOrder.
bool better_backup(const std::vector<Cut>& cuts, const detail::InvariantOrder& order, const CutSet& a,
                   const CutSet& b) {
  if (a.diagonals.size() != b.diagonals.size()) return a.diagonals.size() < b.diagonals.size();
  auto score = [&](const CutSet& s) {
    double t = 0;
    for (int d : s.diagonals) t += cuts[static_cast<std::size_t>(d)].score;
    return t;
  };
  const double sa = score(a), sb = score(b);
  if (!detail::equal_up_to_rounding(sa, sb)) return sa > sb;
  return order.rank(a, cuts) < order.rank(b, cuts);
}

// For minimum v with its diagonals to other minima (`to_minima`) and to
// vertices outside pockets (`outside`): the outside diagonals worth keeping.
// They are v's best backup cut set made of outside diagonals only, and for each
// diagonal to a minimum that cannot resolve v alone, the best outside partner
// that resolves v together with it.
std::vector<int> outside_keepers(const Shape& shape, const detail::InvariantOrder& order, VertexRef v,
                                 const std::vector<Cut>& cuts, const std::vector<int>& to_minima,
                                 const std::vector<int>& outside) {
  std::vector<int> local = to_minima;
  local.insert(local.end(), outside.begin(), outside.end());
  std::sort(local.begin(), local.end());
  std::vector<Cut> sub;
  for (int i : local) sub.push_back(cuts[static_cast<std::size_t>(i)]);
  std::vector<char> is_outside(local.size(), 0);
  for (std::size_t j = 0; j < local.size(); ++j)
    is_outside[j] = std::binary_search(outside.begin(), outside.end(), local[j]) ? 1 : 0;

  const std::vector<CutSet> sets = minimum_cut_sets(shape, v, sub);
  const CutSet* backup = nullptr;
  std::map<int, const CutSet*> partner;  // minimum diagonal -> best pair
  for (const CutSet& s : sets) {
    const bool all_outside = std::all_of(s.diagonals.begin(), s.diagonals.end(),
                                         [&](int d) { return is_outside[static_cast<std::size_t>(d)] != 0; });
    if (all_outside) {
      if (!backup || better_backup(sub, order, s, *backup)) backup = &s;
      continue;
    }
    if (s.diagonals.size() != 2) continue;
    const int d0 = s.diagonals[0], d1 = s.diagonals[1];
    if (is_outside[static_cast<std::size_t>(d0)] == is_outside[static_cast<std::size_t>(d1)]) continue;
    const int minimum = is_outside[static_cast<std::size_t>(d0)] ? d1 : d0;
    auto it = partner.find(minimum);
    if (it == partner.end() || better_backup(sub, order, s, *it->second)) partner[minimum] = &s;
  }
  std::vector<int> keep;
  auto keep_outside = [&](const CutSet& s) {
    for (int d : s.diagonals)
      if (is_outside[static_cast<std::size_t>(d)]) keep.push_back(local[static_cast<std::size_t>(d)]);
  };
  if (backup) keep_outside(*backup);
  for (const auto& [minimum, s] : partner) keep_outside(*s);
  std::sort(keep.begin(), keep.end());
  keep.erase(std::unique(keep.begin(), keep.end()), keep.end());
  return keep;
}

}  // namespace

Rejection early_rejection(const Shape& shape, const FeatureSet& features, const std::vector<Cut>& cuts,
                          double tau) {
  const detail::FeatureIndex index(features);
  const detail::InvariantOrder order(shape);
  auto intolerable = [&](int f) { return f >= 0 && features.minima[static_cast<std::size_t>(f)].concavity > tau; };
  Rejection r;
  std::vector<char> keep(cuts.size(), 0);
  // Per minimum: its surviving diagonals to minima and to outside vertices.
  std::map<VertexRef, std::pair<std::vector<int>, std::vector<int>>> at;
  for (std::size_t i = 0; i < cuts.size(); ++i) {
    const int fs = index.at(cuts[i].from);
    const int ft = index.at(cuts[i].to);
    const int d = static_cast<int>(i);
    if (fs < 0 && ft < 0) {
      ++r.outside;
      continue;
    }
    if (fs >= 0 && ft >= 0 && same_subtree(features, fs, ft)) {
      ++r.subtree;
      continue;
    }
    if (!intolerable(fs) && !intolerable(ft)) {
      ++r.tolerable;
      continue;
    }
    if (fs >= 0 && ft >= 0) {
      keep[i] = 1;
      at[cuts[i].from].first.push_back(d);
      at[cuts[i].to].first.push_back(d);
    } else {
      at[fs >= 0 ? cuts[i].from : cuts[i].to].second.push_back(d);
    }
  }
  for (const auto& [v, lists] : at) {
    if (lists.second.empty()) continue;
    for (int d : outside_keepers(shape, order, v, cuts, lists.first, lists.second)) keep[static_cast<std::size_t>(d)] = 1;
  }
  const int decided = r.outside + r.subtree + r.tolerable;
  for (std::size_t i = 0; i < cuts.size(); ++i) {
    if (keep[i])
      r.kept.push_back(cuts[i]);
    else
      ++r.rejected;
  }
  r.pruned = r.rejected - decided;
  return r;
}

}  // namespace alphadecomp
