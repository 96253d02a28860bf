// Section 5.3, Eqs. 4-5: cut selection as a multiply constrained knapsack.
// V(n, m) is the best value with at most n cuts from the first m cut sets;
// adding cut set C_m to S(n-k, m-1) first removes the sets that conflict with
// it (the complement), so the table is swept again until it is stable.
//
// A state S(n, m) is a bitset over the cut sets, shared between the columns
// that hold the same state: a column usually repeats its left neighbour, and
// C_m added to a state does not depend on n, so it is computed once per
// distinct state of the previous row. Conflicts are bitsets too, so removing
// the complement of C_m costs a few words instead of a search per member.
//
// Each state also carries the union of its sets' diagonals and owners, so
// that adding C_m only looks at the sets it removes; and a running sum of its
// diagonals' scores with a bound on its error. The value that the table
// compares is the score summed in ascending diagonal order, as evaluate()
// sums it; the running sum decides a comparison whenever its error bound
// cannot change the outcome (every exact tie among them, since the
// comparison's tolerance is far above the bound), and the ordered sums are
// computed for the rare comparison it cannot decide. So every comparison, and
// the table, is the same as with the ordered sums throughout, at a cost per
// state that no longer grows with its size.
#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>

#include "select/model.hpp"

namespace alphadecomp::detail {
namespace {

using Word = std::uint64_t;
constexpr int kWordBits = 64;

std::size_t words_for(std::size_t bits) { return (bits + kWordBits - 1) / kWordBits; }
bool test(const Word* b, int i) {
  return (b[static_cast<std::size_t>(i) / kWordBits] >> (static_cast<unsigned>(i) % kWordBits)) & 1U;
}
void set(Word* b, int i) { b[static_cast<std::size_t>(i) / kWordBits] |= Word{1} << (static_cast<unsigned>(i) % kWordBits); }
void clear(Word* b, int i) {
  b[static_cast<std::size_t>(i) / kWordBits] &= ~(Word{1} << (static_cast<unsigned>(i) % kWordBits));
}
bool intersects(const Word* a, const std::vector<Word>& b) {
  for (std::size_t w = 0; w < b.size(); ++w)
    if (a[w] & b[w]) return true;
  return false;
}
// Calls f(i) for every set bit i of the first `words` words, ascending.
template <class F>
void for_each_bit(const Word* b, std::size_t words, F f) {
  for (std::size_t w = 0; w < words; ++w) {
    for (Word x = b[w]; x != 0; x &= x - 1) f(static_cast<int>(w * kWordBits + static_cast<std::size_t>(std::countr_zero(x))));
  }
}

// One state: its bits (cut sets, then diagonals, then owners) and its value.
struct State {
  int refs = 0;
  int resolved = 0;
  int size = 0;      // |union of the sets' diagonals|
  double sum = 0;    // the diagonals' scores, summed in any order
  double error = 0;  // |sum - exact sum| is at most this
  // The ordered sum lies in [low, high]; the threshold that another state's
  // ordered sum must pass to be better (model.hpp's better()) in [over_low, over_high].
  double low = 0, high = 0, over_low = 0, over_high = 0;
  State* next_free = nullptr;
  std::vector<Word> bits;
};

// States are recycled through a free list: the table makes and drops one per
// distinct state per row. References are counted without atomics (the
// selection runs on one thread).
class Pool {
 public:
  explicit Pool(std::size_t words) : words_(words) {}
  Pool(const Pool&) = delete;
  Pool& operator=(const Pool&) = delete;
  State* make() {
    if (!free_) {
      owned_.push_back(std::make_unique<State>());
      owned_.back()->bits.assign(words_, 0);
      return owned_.back().get();
    }
    State* s = free_;
    free_ = s->next_free;
    return s;
  }
  void drop(State* s) {
    s->next_free = free_;
    free_ = s;
  }

 private:
  std::size_t words_;
  std::vector<std::unique_ptr<State>> owned_;
  State* free_ = nullptr;
};

class Ref {
 public:
  Ref() = default;
  Ref(State* s, Pool* pool) : s_(s), pool_(pool) { ++s_->refs; }
  Ref(const Ref& o) : s_(o.s_), pool_(o.pool_) {
    if (s_) ++s_->refs;
  }
  Ref(Ref&& o) noexcept : s_(o.s_), pool_(o.pool_) { o.s_ = nullptr; }
  Ref& operator=(Ref o) noexcept {
    std::swap(s_, o.s_);
    std::swap(pool_, o.pool_);
    return *this;
  }
  ~Ref() {
    if (s_ && --s_->refs == 0) pool_->drop(s_);
  }
  const State* operator->() const { return s_; }
  const State& operator*() const { return *s_; }
  friend bool operator==(const Ref& a, const Ref& b) { return a.s_ == b.s_; }

 private:
  State* s_ = nullptr;
  Pool* pool_ = nullptr;
};

constexpr double kUnit = std::numeric_limits<double>::epsilon() / 2;

// Cut sets that share something (a diagonal): whether a state holds any of
// them, by scanning a short list or by one bitset for a long one.
struct Holders {
  std::vector<int> ids;
  std::vector<Word> bits;
  void index(std::size_t words) {
    if (ids.size() <= 2 * words) return;
    bits.assign(words, 0);
    for (int j : ids) set(bits.data(), j);
  }
  [[nodiscard]] bool any_in(const Word* sets) const {
    if (!bits.empty()) return intersects(sets, bits);
    return std::any_of(ids.begin(), ids.end(), [&](int j) { return test(sets, j); });
  }
};

class Knapsack {
 public:
  explicit Knapsack(const SelectionModel& model)
      : model_(model), problem_(*model.problem), set_words_(words_for(problem_.sets.size())),
        diagonal_words_(words_for(problem_.diagonals.size())), owner_words_(words_for(problem_.intolerable.size())),
        pool_(set_words_ + diagonal_words_ + owner_words_),
        conflicts_(problem_.sets.size(), std::vector<Word>(set_words_, 0)), endpoint_owner_(problem_.diagonals.size()),
        sets_with_(problem_.diagonals.size()), mark_(problem_.diagonals.size(), 0), owner_mark_(problem_.intolerable.size(), 0) {
    for (std::size_t i = 0; i < problem_.sets.size(); ++i) {
      for (int j : model_.conflicts[i]) set(conflicts_[i].data(), j);
      for (int d : problem_.sets[i].diagonals) sets_with_[static_cast<std::size_t>(d)].ids.push_back(static_cast<int>(i));
    }
    for (Holders& h : sets_with_) h.index(set_words_);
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

  Ref empty() {
    State* s = pool_.make();
    std::fill(s->bits.begin(), s->bits.end(), 0);
    s->resolved = s->size = 0;
    s->sum = s->error = 0;
    settle(*s);
    return {s, &pool_};
  }

  // (S \ complement(C_m)) + C_m, plus the cut sets of other vertices that the
  // new diagonals already form (so a cut shared by two minima resolves both).
  Ref add(const Ref& s, int m) {
    if (test(sets(*s), m)) return s;
    State* o = pool_.make();
    o->bits = s->bits;
    o->sum = s->sum;
    o->error = s->error;
    o->size = s->size;
    o->resolved = s->resolved;
    Word* out_sets = o->bits.data();
    Word* diagonals = out_sets + set_words_;
    Word* owners = diagonals + diagonal_words_;
    const std::vector<Word>& complement = conflicts_[static_cast<std::size_t>(m)];
    // The removed sets' diagonals and owners stay only where a remaining set has them too.
    touched_.clear();
    touched_owners_.clear();
    for (std::size_t w = 0; w < set_words_; ++w) {
      for (Word x = out_sets[w] & complement[w]; x != 0; x &= x - 1) {
        const int r = static_cast<int>(w * kWordBits + static_cast<std::size_t>(std::countr_zero(x)));
        for (int d : problem_.sets[static_cast<std::size_t>(r)].diagonals) touch(d);
        touch_owner(model_.owner[static_cast<std::size_t>(r)]);
      }
      out_sets[w] &= ~complement[w];
    }
    set(out_sets, m);
    for (int d : problem_.sets[static_cast<std::size_t>(m)].diagonals) {
      if (!test(diagonals, d)) {
        set(diagonals, d);
        ++o->size;
        change_sum(*o, problem_.diagonals[static_cast<std::size_t>(d)].score);
      }
    }
    if (!test(owners, model_.owner[static_cast<std::size_t>(m)])) {
      set(owners, model_.owner[static_cast<std::size_t>(m)]);
      ++o->resolved;
    }
    for (int d : touched_) {
      mark_[static_cast<std::size_t>(d)] = 0;
      if (!sets_with_[static_cast<std::size_t>(d)].any_in(out_sets)) {
        clear(diagonals, d);
        --o->size;
        change_sum(*o, -problem_.diagonals[static_cast<std::size_t>(d)].score);
      }
    }
    for (int v : touched_owners_) {
      owner_mark_[static_cast<std::size_t>(v)] = 0;
      const auto& of = model_.sets_of[static_cast<std::size_t>(v)];
      if (std::none_of(of.begin(), of.end(), [&](int j) { return test(out_sets, j); })) {
        clear(owners, v);
        --o->resolved;
      }
    }
    for (int d : problem_.sets[static_cast<std::size_t>(m)].diagonals) {
      for (int owner : endpoint_owner_[static_cast<std::size_t>(d)]) {
        if (owner < 0 || test(owners, owner)) continue;
        for (int j : model_.sets_of[static_cast<std::size_t>(owner)]) {
          if (!formed(j, diagonals) || intersects(out_sets, conflicts_[static_cast<std::size_t>(j)])) continue;
          set(out_sets, j);
          set(owners, owner);  // j's diagonals are all in already
          ++o->resolved;
          break;
        }
      }
    }
    settle(*o);
    return {o, &pool_};
  }

  // The comparison of model.hpp's better() on the scores summed in ascending
  // diagonal order: decided by the running sums when their error bounds
  // allow, otherwise by the ordered sums themselves.
  bool better(const State& a, const State& b) const {
    if (&a == &b) return false;
    if (a.resolved != b.resolved) return a.resolved > b.resolved;
    if (a.low > b.over_high) return true;
    if (a.high < b.over_low) return false;
    return detail::better(Value{a.resolved, ordered_sum(a)}, Value{b.resolved, ordered_sum(b)});
  }

  std::vector<int> members(const State& s) const {
    std::vector<int> out;
    for_each_bit(sets(s), set_words_, [&](int i) { out.push_back(i); });
    return out;
  }

 private:
  static const Word* sets(const State& s) { return s.bits.data(); }
  [[nodiscard]] const Word* diagonals_of(const State& s) const { return s.bits.data() + set_words_; }

  void touch(int d) {
    if (mark_[static_cast<std::size_t>(d)]) return;
    mark_[static_cast<std::size_t>(d)] = 1;
    touched_.push_back(d);
  }
  void touch_owner(int v) {
    if (owner_mark_[static_cast<std::size_t>(v)]) return;
    owner_mark_[static_cast<std::size_t>(v)] = 1;
    touched_owners_.push_back(v);
  }
  static void change_sum(State& s, double score) {
    s.sum += score;
    s.error += 2 * kUnit * std::abs(s.sum);
  }
  // The ordered double sum of s's k scores is within the running sum's own
  // error plus (k - 1) u times the sum of the (non-negative) scores of s.sum;
  // twice that leaves room for the rounding of these bounds. Then the
  // threshold b.score + 1e-9 * (1 + |b.score|), which grows with b.score,
  // at both ends, with room for its rounding.
  static void settle(State& s) {
    const double exact = std::abs(s.sum) + s.error;
    const double bound = 2 * (s.error + static_cast<double>(s.size) * kUnit * exact) * 1.01 + 1e-300;
    s.low = s.sum - bound;
    s.high = s.sum + bound;
    const double over_low = s.low + 1e-9 * (1 + s.low), over_high = s.high + 1e-9 * (1 + s.high);
    s.over_low = over_low - 1e-12 * std::abs(over_low);
    s.over_high = over_high + 1e-12 * std::abs(over_high);
  }
  double ordered_sum(const State& s) const {
    double score = 0;
    for_each_bit(diagonals_of(s), diagonal_words_,
                 [&](int d) { score += problem_.diagonals[static_cast<std::size_t>(d)].score; });
    return score;
  }
  bool formed(int j, const Word* diagonals) const {
    const auto& d = problem_.sets[static_cast<std::size_t>(j)].diagonals;
    return std::all_of(d.begin(), d.end(), [&](int x) { return test(diagonals, x); });
  }

  const SelectionModel& model_;
  const CutProblem& problem_;
  std::size_t set_words_, diagonal_words_, owner_words_;
  Pool pool_;
  std::vector<std::vector<Word>> conflicts_;       // per cut set: its complement
  std::vector<std::array<int, 2>> endpoint_owner_;  // per diagonal end: intolerable index or -1
  std::vector<Holders> sets_with_;                  // per diagonal: the cut sets that hold it
  std::vector<char> mark_, owner_mark_;
  std::vector<int> touched_, touched_owners_;
};

constexpr int kMaxSweeps = 16;

}  // namespace

Selection select_dynamic_program(const SelectionModel& model, int capacity) {
  const CutProblem& problem = *model.problem;
  const int top = capacity >= 0 ? capacity : model.max_useful_capacity();
  const auto columns = static_cast<std::size_t>(top) + 1;
  Knapsack knapsack(model);
  const Ref none = knapsack.empty();
  std::vector<Ref> prev(columns, none);
  std::vector<Ref> cur(columns), added(columns);
  std::vector<Ref> settled(columns, none);
  for (int sweep = 0; sweep < kMaxSweeps; ++sweep) {
    for (std::size_t m = 0; m < problem.sets.size(); ++m) {
      const int k_max = static_cast<int>(problem.sets[m].diagonals.size());
      for (std::size_t j = 0; j < columns; ++j)
        added[j] = (j > 0 && prev[j] == prev[j - 1]) ? added[j - 1] : knapsack.add(prev[j], static_cast<int>(m));
      for (int n = 0; n <= top; ++n) {
        const Ref* best = &prev[static_cast<std::size_t>(n)];
        for (int k = 0; k <= std::min(k_max, n); ++k) {
          // f = 0 when the cut set does not fit in n after the complement is removed.
          const Ref& candidate = added[static_cast<std::size_t>(n - k)];
          if (candidate->size <= n && knapsack.better(*candidate, **best)) best = &candidate;
        }
        // Fewer cuts than n is a valid choice for n too.
        if (n > 0 && knapsack.better(*cur[static_cast<std::size_t>(n - 1)], **best))
          best = &cur[static_cast<std::size_t>(n - 1)];
        cur[static_cast<std::size_t>(n)] = *best;
      }
      std::swap(prev, cur);
    }
    bool improved = false;
    for (std::size_t n = 0; n < columns; ++n) {
      if (knapsack.better(*prev[n], *settled[n])) improved = true;
      settled[n] = prev[n];
    }
    if (!improved) break;
  }
  std::size_t chosen = columns - 1;
  if (capacity < 0) {
    while (chosen > 0 && prev[chosen - 1]->resolved == prev[columns - 1]->resolved) --chosen;
  }
  return evaluate(problem, knapsack.members(*prev[chosen]), static_cast<int>(chosen));
}

}  // namespace alphadecomp::detail
