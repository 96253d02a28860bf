// Section 5.3: the knapsack DP (Eqs. 4-5) and the exact GLPK program on
// hand-made problems (Fig. 6) and on seeded random ones against brute force,
// and the DP against its former route (tests/reference_routes.hpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>
#include <vector>

#include "alphadecomp/cuts.hpp"
#include "alphadecomp/errors.hpp"
#include "reference_routes.hpp"
#include "select/model.hpp"

namespace alphadecomp {
namespace {

Cut diagonal(VertexRef s, VertexRef t, double score) {
  Cut c;
  c.from = std::min(s, t);
  c.to = std::max(s, t);
  c.score = score;
  return c;
}

struct Best {
  int resolved = -1;
  double score = 0;
};

// Every subset of the cut sets: the lexicographic optimum (resolved, score).
Best brute_force(const CutProblem& p, int capacity) {
  Best best;
  const std::size_t m = p.sets.size();
  for (std::size_t mask = 0; mask < (std::size_t{1} << m); ++mask) {
    bool ok = true;
    for (const auto& [i, j] : p.conflicts)
      if ((mask >> i & 1) && (mask >> j & 1)) ok = false;
    if (!ok) continue;
    std::set<int> diagonals;
    std::set<VertexRef> owners;
    for (std::size_t i = 0; i < m; ++i) {
      if (!(mask >> i & 1)) continue;
      diagonals.insert(p.sets[i].diagonals.begin(), p.sets[i].diagonals.end());
      owners.insert(p.sets[i].vertex);
    }
    if (capacity >= 0 && static_cast<int>(diagonals.size()) > capacity) continue;
    double score = 0;
    for (int d : diagonals) score += p.diagonals[static_cast<std::size_t>(d)].score;
    const int resolved = static_cast<int>(owners.size());
    if (resolved > best.resolved || (resolved == best.resolved && score > best.score + 1e-9)) best = {resolved, score};
  }
  return best;
}

// Fig. 6 with scores: vx 3, vy 1, vz 2, xa 2, xb 2, xc 3.
CutProblem figure_six() {
  const VertexRef v{0, 0}, x{0, 1}, y{1, 0}, z{1, 1}, a{1, 2}, b{1, 3}, c{1, 4};
  CutProblem p;
  p.diagonals = {diagonal(v, x, 3), diagonal(v, y, 1), diagonal(v, z, 2),
                 diagonal(x, a, 2), diagonal(x, b, 2), diagonal(x, c, 3)};  // 0 vx 1 vy 2 vz 3 xa 4 xb 5 xc
  p.intolerable = {v, x};
  p.sets = {{v, {0, 2}}, {v, {1}}, {x, {0}}, {x, {3, 4}}, {x, {4, 5}}};
  p.conflicts = conflicting_cut_sets(p.diagonals, p.sets);
  return p;
}

// A random problem: `vertices` intolerable minima on boundary 0, outside
// vertices on boundary 1, random incident diagonals grouped into cut sets of
// one or two, conflicts by the Fig. 6 rule plus a few crossing-like extras.
// Scores come from `score`; at most `max_sets` cut sets (for brute force).
template <class Score>
CutProblem random_problem(std::mt19937& rng, int vertices, Score&& score, std::size_t max_sets = 14) {
  std::uniform_int_distribution<int> coin(0, 99);
  CutProblem p;
  for (int i = 0; i < vertices; ++i) p.intolerable.push_back({0, i});
  std::set<std::pair<VertexRef, VertexRef>> seen;
  for (int i = 0; i < vertices; ++i) {
    const int count = 1 + coin(rng) % 3;
    for (int k = 0; k < count; ++k) {
      const VertexRef other = coin(rng) < 40 ? VertexRef{0, coin(rng) % vertices} : VertexRef{1, coin(rng) % 6};
      const VertexRef self{0, i};
      if (other == self || !seen.insert({std::min(self, other), std::max(self, other)}).second) continue;
      p.diagonals.push_back(diagonal(self, other, score(rng)));
    }
  }
  std::sort(p.diagonals.begin(), p.diagonals.end(),
            [](const Cut& a, const Cut& b) { return std::pair(a.from, a.to) < std::pair(b.from, b.to); });
  for (const VertexRef& v : p.intolerable) {
    std::vector<int> incident;
    for (std::size_t d = 0; d < p.diagonals.size(); ++d)
      if (p.diagonals[d].from == v || p.diagonals[d].to == v) incident.push_back(static_cast<int>(d));
    for (std::size_t a = 0; a < incident.size(); ++a) {
      if (coin(rng) < 50) p.sets.push_back({v, {incident[a]}});
      for (std::size_t b = a + 1; b < incident.size(); ++b)
        if (coin(rng) < 30) p.sets.push_back({v, {incident[a], incident[b]}});
    }
  }
  if (p.sets.size() > max_sets) p.sets.resize(max_sets);
  p.conflicts = conflicting_cut_sets(p.diagonals, p.sets);
  for (std::size_t i = 0; i < p.sets.size(); ++i)
    for (std::size_t j = i + 1; j < p.sets.size(); ++j)
      if (coin(rng) < 5) p.conflicts.emplace_back(static_cast<int>(i), static_cast<int>(j));
  std::sort(p.conflicts.begin(), p.conflicts.end());
  p.conflicts.erase(std::unique(p.conflicts.begin(), p.conflicts.end()), p.conflicts.end());
  return p;
}

CutProblem random_problem(std::mt19937& rng, int vertices) {
  std::uniform_real_distribution<double> uniform(0.1, 5.0);
  return random_problem(rng, vertices, [&](std::mt19937& r) { return uniform(r); });
}

bool at_least(const Selection& a, const Selection& b) {
  if (a.resolved != b.resolved) return a.resolved > b.resolved;
  return a.objective >= b.objective - 1e-9;
}

TEST(SelectCuts, FigureSixAtEveryCapacity) {
  const CutProblem p = figure_six();
  for (Solver solver : {Solver::DynamicProgram, Solver::Exact}) {
    SCOPED_TRACE(solver == Solver::Exact ? "exact" : "dp");
    // Automatic: two cuts already resolve v and x; {vx,vz} with {xv} scores 5.
    const Selection automatic = select_cuts(p, solver);
    EXPECT_EQ(check_selection(p, automatic, automatic.capacity), "");
    EXPECT_EQ(automatic.capacity, 2);
    EXPECT_EQ(automatic.resolved, 2);
    EXPECT_EQ(automatic.sets, (std::vector<int>{0, 2}));
    EXPECT_EQ(automatic.diagonals, (std::vector<int>{0, 2}));
    EXPECT_DOUBLE_EQ(automatic.objective, 5);
    // One cut resolves only one vertex: vx (for x) beats vy (for v).
    const Selection one = select_cuts(p, solver, 1);
    EXPECT_EQ(check_selection(p, one, 1), "");
    EXPECT_EQ(one.resolved, 1);
    EXPECT_EQ(one.sets, (std::vector<int>{2}));
    // Three cuts: {vy} with {xc,xb} scores 6. The DP misses it: every
    // column of one cut prefers {xv} (3) to {vy} (1), so no partial solution
    // holds {vy} alone when {xc,xb} comes; it keeps {vx,vz} with {xv} (5).
    const Selection three = select_cuts(p, solver, 3);
    EXPECT_EQ(check_selection(p, three, 3), "");
    const std::vector<int> expected = solver == Solver::Exact ? std::vector<int>{1, 4} : std::vector<int>{0, 2};
    EXPECT_EQ(three.sets, expected);
    EXPECT_DOUBLE_EQ(three.objective, solver == Solver::Exact ? 6 : 5);
    const Selection none = select_cuts(p, solver, 0);
    EXPECT_TRUE(none.sets.empty());
    EXPECT_EQ(none.resolved, 0);
  }
}

TEST(SelectCuts, EmptyProblem) {
  const CutProblem p;
  for (Solver solver : {Solver::DynamicProgram, Solver::Exact}) {
    const Selection s = select_cuts(p, solver);
    EXPECT_TRUE(s.sets.empty());
    EXPECT_TRUE(s.diagonals.empty());
    EXPECT_EQ(s.objective, 0);
    EXPECT_EQ(check_selection(p, s, 0), "");
  }
}

TEST(SelectCuts, RejectsMalformedProblems) {
  CutProblem p = figure_six();
  p.sets[0].diagonals = {99};
  EXPECT_THROW(select_cuts(p, Solver::DynamicProgram), InputError);
  p = figure_six();
  p.sets[0].vertex = {5, 5};
  EXPECT_THROW(select_cuts(p, Solver::Exact), InputError);
}

TEST(CheckSelection, FindsEachKindOfViolation) {
  const CutProblem p = figure_six();
  Selection s = select_cuts(p, Solver::Exact, 3);
  ASSERT_EQ(check_selection(p, s, 3), "");
  EXPECT_NE(check_selection(p, s, 2), "");  // over capacity
  Selection bad = s;
  bad.objective += 1;
  EXPECT_NE(check_selection(p, bad, 3), "");
  bad = s;
  bad.sets = {0, 1};  // two cut sets of v, which conflict
  bad.diagonals = {0, 1, 2};
  bad.resolved = 1;
  bad.objective = 6;
  EXPECT_NE(check_selection(p, bad, 3), "");
  bad = s;
  bad.diagonals.pop_back();
  EXPECT_NE(check_selection(p, bad, 3), "");
}

TEST(SelectCuts, ExactMatchesBruteForceAndDominatesTheDynamicProgram) {
  std::mt19937 rng(20120501);
  int agree = 0, total = 0;
  for (int trial = 0; trial < 150; ++trial) {
    const CutProblem p = random_problem(rng, 2 + trial % 5);
    const int capacity = trial % 7;
    SCOPED_TRACE("trial " + std::to_string(trial));
    const Selection dp = select_cuts(p, Solver::DynamicProgram, capacity);
    const Selection exact = select_cuts(p, Solver::Exact, capacity);
    EXPECT_EQ(check_selection(p, dp, capacity), "");
    EXPECT_EQ(check_selection(p, exact, capacity), "");
    const Best best = brute_force(p, capacity);
    EXPECT_EQ(exact.resolved, best.resolved);
    EXPECT_NEAR(exact.objective, best.score, 1e-9);
    EXPECT_TRUE(at_least(exact, dp)) << "dp " << dp.resolved << "/" << dp.objective << " exact " << exact.resolved
                                     << "/" << exact.objective;
    ++total;
    if (dp.resolved == exact.resolved && dp.objective >= exact.objective - 1e-9) ++agree;
  }
  RecordProperty("dp_optimal", agree);
  RecordProperty("instances", total);
  // The DP is a heuristic for this problem, but on small instances it should
  // almost always reach the optimum.
  EXPECT_GE(agree * 100, total * 85) << agree << " of " << total;
}

TEST(SelectCuts, AutomaticCapacityIsTheSmallestThatResolvesTheMost) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 60; ++trial) {
    const CutProblem p = random_problem(rng, 2 + trial % 4);
    SCOPED_TRACE("trial " + std::to_string(trial));
    const Selection exact = select_cuts(p, Solver::Exact);
    EXPECT_EQ(check_selection(p, exact, exact.capacity), "");
    const Best unlimited = brute_force(p, -1);
    EXPECT_EQ(exact.resolved, unlimited.resolved);
    if (exact.capacity > 0) {
      EXPECT_LT(brute_force(p, exact.capacity - 1).resolved, unlimited.resolved);
    }
    EXPECT_NEAR(exact.objective, brute_force(p, exact.capacity).score, 1e-9);

    const Selection dp = select_cuts(p, Solver::DynamicProgram);
    EXPECT_EQ(check_selection(p, dp, dp.capacity), "");
    if (dp.capacity > 0) {
      EXPECT_LT(select_cuts(p, Solver::DynamicProgram, dp.capacity - 1).resolved, dp.resolved);
    }
  }
}

TEST(SelectCuts, IsDeterministic) {
  std::mt19937 rng(99);
  const CutProblem p = random_problem(rng, 6);
  for (Solver solver : {Solver::DynamicProgram, Solver::Exact}) {
    const Selection a = select_cuts(p, solver);
    const Selection b = select_cuts(p, solver);
    EXPECT_EQ(a.sets, b.sets);
    EXPECT_EQ(a.capacity, b.capacity);
  }
}

bool same(const Selection& a, const Selection& b) {
  return a.sets == b.sets && a.diagonals == b.diagonals && a.resolved == b.resolved && a.objective == b.objective &&
         a.capacity == b.capacity;
}

// The DP's states keep running sums; the table of whole states (each summed
// afresh in diagonal order) must come out the same, also where scores tie or
// differ by less than the comparison's tolerance.
TEST(DynamicProgram, MatchesTheTableOfWholeStates) {
  const double values[] = {0.5, 1.0, 1.0 + 4e-10, 1.0 + 1.2e-9, 2.0, 3.0 - 1e-9};
  std::mt19937 rng(23);
  for (int trial = 0; trial < 60; ++trial) {
    const CutProblem p = random_problem(
        rng, 4 + trial, [&](std::mt19937& r) { return values[std::uniform_int_distribution<int>(0, 5)(r)]; }, 400);
    const detail::SelectionModel model(p);
    for (const int capacity : {-1, 0, 1, 3, 7}) {
      ASSERT_TRUE(same(detail::select_dynamic_program(model, capacity), reference::dp::select_dynamic_program(model, capacity)))
          << "trial " << trial << ", capacity " << capacity;
    }
  }
}

}  // namespace
}  // namespace alphadecomp
