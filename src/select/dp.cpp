// Section 5.3, Eqs. 4-5: cut selection as a multiply constrained knapsack.
// V(n, m) is the best value with at most n cuts from the first m cut sets;
// adding cut set C_m to S(n-k, m-1) first removes the sets that conflict with
// it (the complement), so the table is swept again until it is stable.
//
// A state S(n, m) is a bitset over the cut sets, shared between the columns
// that hold the same state: a column usually repeats its left neighbour, and
// C_m added to a state does not depend on n, so it is computed once per
// distinct state of the previous row. Conflicts are bitsets too, so removing
// the complement of C_m costs a few words instead of a search per member. On a
// 1024-vertex random star (488 cut sets, 61 166 conflicts) this is what keeps
// the selection in milliseconds rather than seconds.
#include <algorithm>
#include <array>
#include <bit>
#include <cstdint>
#include <memory>

#include "select/model.hpp"

namespace alphadecomp::detail {
namespace {

using Word = std::uint64_t;
constexpr int kWordBits = 64;

std::size_t words_for(std::size_t bits) { return (bits + kWordBits - 1) / kWordBits; }
bool test(const std::vector<Word>& b, int i) {
  return (b[static_cast<std::size_t>(i) / kWordBits] >> (static_cast<unsigned>(i) % kWordBits)) & 1U;
}
void set(std::vector<Word>& b, int i) {
  b[static_cast<std::size_t>(i) / kWordBits] |= Word{1} << (static_cast<unsigned>(i) % kWordBits);
}
bool intersects(const std::vector<Word>& a, const std::vector<Word>& b) {
  for (std::size_t w = 0; w < a.size(); ++w)
    if (a[w] & b[w]) return true;
  return false;
}
// Calls f(i) for every set bit i, ascending.
template <class F>
void for_each_bit(const std::vector<Word>& b, F f) {
  for (std::size_t w = 0; w < b.size(); ++w) {
    for (Word x = b[w]; x != 0; x &= x - 1) f(static_cast<int>(w * kWordBits + static_cast<std::size_t>(std::countr_zero(x))));
  }
}

struct State {
  std::vector<Word> sets;  // the chosen cut sets
  Value value;
  int size = 0;  // |union of the sets' diagonals|
};
using StatePtr = std::shared_ptr<const State>;

class Knapsack {
 public:
  explicit Knapsack(const SelectionModel& model)
      : model_(model), problem_(*model.problem), set_words_(words_for(problem_.sets.size())),
        diagonal_words_(words_for(problem_.diagonals.size())), owner_words_(words_for(problem_.intolerable.size())),
        conflicts_(problem_.sets.size(), std::vector<Word>(set_words_, 0)), endpoint_owner_(problem_.diagonals.size()) {
    for (std::size_t i = 0; i < problem_.sets.size(); ++i)
      for (int j : model_.conflicts[i]) set(conflicts_[i], j);
    for (std::size_t d = 0; d < problem_.diagonals.size(); ++d) {
      const Cut& c = problem_.diagonals[d];
      const VertexRef ends[2] = {c.from, c.to};
      for (int e = 0; e < 2; ++e) {
        const auto it = std::lower_bound(problem_.intolerable.begin(), problem_.intolerable.end(), ends[e]);
        endpoint_owner_[d][e] = (it != problem_.intolerable.end() && *it == ends[e])
                                    ? static_cast<int>(it - problem_.intolerable.begin())
                                    : -1;
      }
    }
  }

  StatePtr empty() const {
    auto s = std::make_shared<State>();
    s->sets.assign(set_words_, 0);
    return s;
  }

  // (S \ complement(C_m)) + C_m, plus the cut sets of other vertices that the
  // new diagonals already form (so a cut shared by two minima resolves both).
  StatePtr add(const StatePtr& s, int m) {
    if (test(s->sets, m)) return s;
    auto out = std::make_shared<State>();
    out->sets = s->sets;
    const std::vector<Word>& complement = conflicts_[static_cast<std::size_t>(m)];
    for (std::size_t w = 0; w < set_words_; ++w) out->sets[w] &= ~complement[w];
    set(out->sets, m);
    std::vector<Word> diagonals(diagonal_words_, 0), owners(owner_words_, 0);
    for_each_bit(out->sets, [&](int i) { take(i, diagonals, owners); });
    for (int d : problem_.sets[static_cast<std::size_t>(m)].diagonals) {
      for (int owner : endpoint_owner_[static_cast<std::size_t>(d)]) {
        if (owner < 0 || test(owners, owner)) continue;
        for (int j : model_.sets_of[static_cast<std::size_t>(owner)]) {
          if (!formed(j, diagonals) || intersects(out->sets, conflicts_[static_cast<std::size_t>(j)])) continue;
          set(out->sets, j);
          take(j, diagonals, owners);
          break;
        }
      }
    }
    // Summed in ascending diagonal order, so equal unions give equal scores.
    for_each_bit(diagonals, [&](int d) {
      out->value.score += problem_.diagonals[static_cast<std::size_t>(d)].score;
      ++out->size;
    });
    for (Word w : owners) out->value.resolved += std::popcount(w);
    return out;
  }

  std::vector<int> members(const State& s) const {
    std::vector<int> out;
    for_each_bit(s.sets, [&](int i) { out.push_back(i); });
    return out;
  }

 private:
  void take(int i, std::vector<Word>& diagonals, std::vector<Word>& owners) const {
    for (int d : problem_.sets[static_cast<std::size_t>(i)].diagonals) set(diagonals, d);
    set(owners, model_.owner[static_cast<std::size_t>(i)]);
  }
  bool formed(int j, const std::vector<Word>& diagonals) const {
    const auto& d = problem_.sets[static_cast<std::size_t>(j)].diagonals;
    return std::all_of(d.begin(), d.end(), [&](int x) { return test(diagonals, x); });
  }

  const SelectionModel& model_;
  const CutProblem& problem_;
  std::size_t set_words_, diagonal_words_, owner_words_;
  std::vector<std::vector<Word>> conflicts_;       // per cut set: its complement
  std::vector<std::array<int, 2>> endpoint_owner_;  // per diagonal end: intolerable index or -1
};

constexpr int kMaxSweeps = 16;

}  // namespace

Selection select_dynamic_program(const SelectionModel& model, int capacity) {
  const CutProblem& problem = *model.problem;
  const int top = capacity >= 0 ? capacity : model.max_useful_capacity();
  const auto columns = static_cast<std::size_t>(top) + 1;
  Knapsack knapsack(model);
  std::vector<StatePtr> prev(columns, knapsack.empty());
  std::vector<StatePtr> cur(columns), added(columns);
  std::vector<Value> settled(columns);
  for (int sweep = 0; sweep < kMaxSweeps; ++sweep) {
    for (std::size_t m = 0; m < problem.sets.size(); ++m) {
      const int k_max = static_cast<int>(problem.sets[m].diagonals.size());
      for (std::size_t j = 0; j < columns; ++j)
        added[j] = (j > 0 && prev[j] == prev[j - 1]) ? added[j - 1] : knapsack.add(prev[j], static_cast<int>(m));
      for (int n = 0; n <= top; ++n) {
        StatePtr best = prev[static_cast<std::size_t>(n)];
        for (int k = 0; k <= std::min(k_max, n); ++k) {
          // f = 0 when the cut set does not fit in n after the complement is removed.
          const StatePtr& candidate = added[static_cast<std::size_t>(n - k)];
          if (candidate->size <= n && better(candidate->value, best->value)) best = candidate;
        }
        // Fewer cuts than n is a valid choice for n too.
        if (n > 0 && better(cur[static_cast<std::size_t>(n - 1)]->value, best->value))
          best = cur[static_cast<std::size_t>(n - 1)];
        cur[static_cast<std::size_t>(n)] = std::move(best);
      }
      std::swap(prev, cur);
    }
    bool improved = false;
    for (std::size_t n = 0; n < columns; ++n) {
      if (better(prev[n]->value, settled[n])) improved = true;
      settled[n] = prev[n]->value;
    }
    if (!improved) break;
  }
  std::size_t chosen = columns - 1;
  if (capacity < 0) {
    while (chosen > 0 && prev[chosen - 1]->value.resolved == prev[columns - 1]->value.resolved) --chosen;
  }
  return evaluate(problem, knapsack.members(*prev[chosen]), static_cast<int>(chosen));
}

}  // namespace alphadecomp::detail
