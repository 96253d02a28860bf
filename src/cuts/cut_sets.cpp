// Section 5.2: minimum cut sets of the intolerable pocket minima and the
// conflicts between them.
#include <algorithm>
#include <map>
#include <memory>

#include "alphadecomp/cuts.hpp"
#include "alphadecomp/errors.hpp"
#include "cuts/internal.hpp"

namespace alphadecomp {

std::vector<std::pair<int, int>> conflicting_cut_sets(const std::vector<Cut>& diagonals,
                                                      const std::vector<CutSet>& sets) {
  std::map<VertexRef, std::vector<int>> by_vertex;
  for (std::size_t i = 0; i < sets.size(); ++i) by_vertex[sets[i].vertex].push_back(static_cast<int>(i));
  std::vector<std::pair<int, int>> out;
  auto add = [&](int i, int j) {
    if (i != j) out.emplace_back(std::min(i, j), std::max(i, j));
  };
  // The cut sets of one vertex exclude each other: any one resolves it.
  for (const auto& [v, ids] : by_vertex)
    for (std::size_t a = 0; a < ids.size(); ++a)
      for (std::size_t b = a + 1; b < ids.size(); ++b) add(ids[a], ids[b]);
  // A cut set that already resolves another vertex w (it contains a diagonal
  // that alone is a cut set of w) excludes w's other cut sets.
  for (std::size_t i = 0; i < sets.size(); ++i) {
    for (int d : sets[i].diagonals) {
      const Cut& c = diagonals[static_cast<std::size_t>(d)];
      const VertexRef w = c.from == sets[i].vertex ? c.to : c.from;
      const auto it = by_vertex.find(w);
      if (it == by_vertex.end() || w == sets[i].vertex) continue;
      const bool resolves_w = std::any_of(it->second.begin(), it->second.end(), [&](int j) {
        return sets[static_cast<std::size_t>(j)].diagonals == std::vector<int>{d};
      });
      if (!resolves_w) continue;
      for (int j : it->second)
        if (sets[static_cast<std::size_t>(j)].diagonals != std::vector<int>{d}) add(static_cast<int>(i), j);
    }
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

CutProblem cut_problem(const Shape& shape, const FeatureSet& features, const std::vector<Cut>& kept, double tau) {
  CutProblem problem;
  for (const Feature& f : features.minima)
    if (f.concavity > tau && detail::corner(shape, f.vertex).reflex()) problem.intolerable.push_back(f.vertex);
  std::sort(problem.intolerable.begin(), problem.intolerable.end());
  problem.intolerable.erase(std::unique(problem.intolerable.begin(), problem.intolerable.end()),
                            problem.intolerable.end());

  // The minima and, below, their cut sets in an order that no symmetry of the
  // plane changes: repairs accumulate and the selection's sweep is greedy,
  // so the order they are visited in decides ties.
  const detail::InvariantOrder order(shape);
  const detail::FeatureIndex depth(features);
  std::vector<VertexRef> by_depth = problem.intolerable;
  detail::sort_descending_with_ties(
      by_depth.begin(), by_depth.end(), [&](VertexRef v) { return depth.concavity(v); },
      [&](VertexRef a, VertexRef b) { return order.rank(a) < order.rank(b); });

  // C: the kept cuts incident to an intolerable minimum.
  auto intolerable = [&](VertexRef v) {
    return std::binary_search(problem.intolerable.begin(), problem.intolerable.end(), v);
  };
  for (const Cut& c : kept)
    if (intolerable(c.from) || intolerable(c.to)) problem.diagonals.push_back(c);
  const std::size_t from_cdt = problem.diagonals.size();
  // Built on the first minimum that needs a repair; most shapes have none.
  struct Repair {
    detail::FeatureIndex index;
    SimplifiedPolygon simplified;
    detail::ProperDiagonals proper;
  };
  std::unique_ptr<Repair> repair;
  for (VertexRef v : by_depth) {
    if (!minimum_cut_sets(shape, v, problem.diagonals).empty()) continue;
    if (!repair) repair.reset(new Repair{detail::FeatureIndex(features), simplified_polygon(shape, features), detail::ProperDiagonals(shape)});
    const std::vector<Cut> repairs =
        detail::repair_cuts(shape, repair->index, order, repair->simplified, repair->proper, v, kRepairCuts);
    if (!repairs.empty()) ++problem.repaired;
    problem.diagonals.insert(problem.diagonals.end(), repairs.begin(), repairs.end());
  }
  auto canonical = [](const Cut& a, const Cut& b) { return std::pair(a.from, a.to) < std::pair(b.from, b.to); };
  std::vector<char> repair_flags(problem.diagonals.size(), 0);
  if (problem.diagonals.size() > from_cdt) {
    // Keep each diagonal once, remembering which came from the repair.
    std::vector<std::pair<Cut, char>> tagged;
    for (std::size_t i = 0; i < problem.diagonals.size(); ++i) tagged.emplace_back(problem.diagonals[i], i >= from_cdt ? 1 : 0);
    std::stable_sort(tagged.begin(), tagged.end(), [&](const auto& x, const auto& y) { return canonical(x.first, y.first); });
    problem.diagonals.clear();
    repair_flags.clear();
    for (const auto& [c, flag] : tagged) {
      if (!problem.diagonals.empty() && problem.diagonals.back().from == c.from && problem.diagonals.back().to == c.to) continue;
      problem.diagonals.push_back(c);
      repair_flags.push_back(flag);
    }
  }
  // Per minimum: singles before pairs, each by score, highest first.
  auto score = [&](const CutSet& c) {
    double t = 0;
    for (int d : c.diagonals) t += problem.diagonals[static_cast<std::size_t>(d)].score;
    return t;
  };
  for (VertexRef v : by_depth) {
    std::vector<CutSet> sets = minimum_cut_sets(shape, v, problem.diagonals);
    const auto pairs = std::stable_partition(sets.begin(), sets.end(), [](const CutSet& c) { return c.diagonals.size() == 1; });
    for (auto [from, to] : {std::pair(sets.begin(), pairs), std::pair(pairs, sets.end())})
      detail::sort_descending_with_ties(from, to, score, [&](const CutSet& a, const CutSet& b) {
        return order.rank(a, problem.diagonals) < order.rank(b, problem.diagonals);
      });
    for (CutSet& c : sets) problem.sets.push_back(std::move(c));
  }
  problem.conflicts = conflicting_cut_sets(problem.diagonals, problem.sets);

  // Repair cuts are not CDT edges: cut sets with crossing diagonals conflict.
  std::vector<std::vector<int>> sets_with(problem.diagonals.size());
  for (std::size_t i = 0; i < problem.sets.size(); ++i)
    for (int d : problem.sets[i].diagonals) sets_with[static_cast<std::size_t>(d)].push_back(static_cast<int>(i));
  for (std::size_t a = 0; a < problem.diagonals.size(); ++a) {
    if (!repair_flags[a]) continue;
    for (std::size_t b = 0; b < problem.diagonals.size(); ++b) {
      if ((repair_flags[b] && b <= a) || !diagonals_cross(shape, problem.diagonals[a], problem.diagonals[b])) continue;
      for (int i : sets_with[a])
        for (int j : sets_with[b])
          if (i != j) problem.conflicts.emplace_back(std::min(i, j), std::max(i, j));
    }
  }
  std::sort(problem.conflicts.begin(), problem.conflicts.end());
  problem.conflicts.erase(std::unique(problem.conflicts.begin(), problem.conflicts.end()), problem.conflicts.end());
  return problem;
}

}  // namespace alphadecomp
