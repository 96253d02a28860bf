// Section 5.3 solved exactly: the same selection as a 0/1 integer program in
// GLPK, with a binary per cut set (x), per diagonal (z) and per intolerable
// minimum (y, resolved). Lexicographic goals are solved as successive programs.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>

#include "alphadecomp/errors.hpp"
#include "select/glpk.hpp"
#include "select/model.hpp"

namespace alphadecomp::detail {
namespace {

class Program {
 public:
  Program(const SelectionModel& model, int time_limit_ms)
      : problem_(*model.problem), glp_(glpk()), lp_(glp_.create_prob()), time_limit_ms_(time_limit_ms) {
    sets_ = static_cast<int>(problem_.sets.size());
    diagonals_ = static_cast<int>(problem_.diagonals.size());
    vertices_ = static_cast<int>(problem_.intolerable.size());
    glp_.add_cols(lp_, sets_ + diagonals_ + vertices_);
    for (int j = 1; j <= sets_ + diagonals_ + vertices_; ++j) glp_.set_col_kind(lp_, j, GLP_BV);

    std::vector<std::vector<int>> containing(static_cast<std::size_t>(diagonals_));
    for (int i = 0; i < sets_; ++i) {
      for (int d : problem_.sets[static_cast<std::size_t>(i)].diagonals) {
        containing[static_cast<std::size_t>(d)].push_back(i);
        row({{x(i), 1.0}, {z(d), -1.0}}, GLP_UP, 0);  // a chosen set's cuts are cut
      }
    }
    for (int d = 0; d < diagonals_; ++d) {  // a cut needs a chosen set
      std::vector<std::pair<int, double>> terms = {{z(d), 1.0}};
      for (int i : containing[static_cast<std::size_t>(d)]) terms.emplace_back(x(i), -1.0);
      row(terms, GLP_UP, 0);
    }
    for (int v = 0; v < vertices_; ++v) {  // resolved needs a chosen set of v
      std::vector<std::pair<int, double>> terms = {{y(v), 1.0}};
      for (int i : model.sets_of[static_cast<std::size_t>(v)]) terms.emplace_back(x(i), -1.0);
      row(terms, GLP_UP, 0);
    }
    for (const auto& [i, j] : problem_.conflicts) row({{x(i), 1.0}, {x(j), 1.0}}, GLP_UP, 1);
    std::vector<std::pair<int, double>> cuts, resolved;
    for (int d = 0; d < diagonals_; ++d) cuts.emplace_back(z(d), 1.0);
    for (int v = 0; v < vertices_; ++v) resolved.emplace_back(y(v), 1.0);
    capacity_row_ = row(cuts, GLP_FR, 0);
    resolved_row_ = row(resolved, GLP_FR, 0);
  }
  // GLPK keeps an environment per thread that outlives every problem; a batch
  // worker thread that exits without glp_free_env() leaks it (LeakSanitizer
  // found this). One Program lives at a time in a thread, so freeing the
  // environment with it is safe; the next solve makes a new one.
  ~Program() {
    glp_.delete_prob(lp_);
    glp_.free_env();
  }
  Program(const Program&) = delete;
  Program& operator=(const Program&) = delete;

  void limit_cuts(int n) { glp_.set_row_bnds(lp_, capacity_row_, GLP_UP, 0, n); }
  void require_resolved(int r) { glp_.set_row_bnds(lp_, resolved_row_, GLP_LO, r, 0); }

  int max_resolved() {
    objective(GLP_MAX, [&](int j) { return j > sets_ + diagonals_ ? 1.0 : 0.0; });
    return static_cast<int>(std::lround(solve()));
  }
  int min_cuts() {
    objective(GLP_MIN, [&](int j) { return j > sets_ && j <= sets_ + diagonals_ ? 1.0 : 0.0; });
    return static_cast<int>(std::lround(solve()));
  }
  void max_score() {
    objective(GLP_MAX, [&](int j) {
      return j > sets_ && j <= sets_ + diagonals_ ? problem_.diagonals[static_cast<std::size_t>(j - sets_ - 1)].score
                                                  : 0.0;
    });
    solve();
  }
  std::vector<int> chosen_sets() const {
    std::vector<int> out;
    for (int i = 0; i < sets_; ++i)
      if (glp_.mip_col_val(lp_, x(i)) > 0.5) out.push_back(i);
    return out;
  }

 private:
  int x(int i) const { return 1 + i; }
  int z(int d) const { return 1 + sets_ + d; }
  int y(int v) const { return 1 + sets_ + diagonals_ + v; }

  int row(const std::vector<std::pair<int, double>>& terms, int type, double bound) {
    const int r = glp_.add_rows(lp_, 1);
    std::vector<int> ind = {0};
    std::vector<double> val = {0};
    for (const auto& [j, a] : terms) ind.push_back(j), val.push_back(a);
    glp_.set_mat_row(lp_, r, static_cast<int>(terms.size()), ind.data(), val.data());
    glp_.set_row_bnds(lp_, r, type, type == GLP_LO ? bound : 0, type == GLP_UP ? bound : 0);
    return r;
  }

  template <class F>
  void objective(int direction, F coefficient) {
    glp_.set_obj_dir(lp_, direction);
    for (int j = 1; j <= sets_ + diagonals_ + vertices_; ++j) glp_.set_obj_coef(lp_, j, coefficient(j));
  }

  double solve() {
    glp_iocp parm;
    glp_.init_iocp(&parm);
    parm.presolve = GLP_ON;
    parm.msg_lev = GLP_MSG_OFF;
    if (time_limit_ms_ > 0) parm.tm_lim = time_limit_ms_;
    const int previous = glp_.term_out(GLP_OFF);  // the library never prints
    const int ret = glp_.intopt(lp_, &parm);
    glp_.term_out(previous);
    if (ret == GLP_ETMLIM)
      throw LimitError("GLPK time limit of " + std::to_string(time_limit_ms_) + " ms reached in the cut selection", "",
                       static_cast<std::uint64_t>(time_limit_ms_));
    if (ret != 0 || glp_.mip_status(lp_) != GLP_OPT)
      throw GeometryError("GLPK could not solve the cut selection (code " + std::to_string(ret) + ")");
    return glp_.mip_obj_val(lp_);
  }

  const CutProblem& problem_;
  const Glpk& glp_;
  glp_prob* lp_;
  int sets_ = 0, diagonals_ = 0, vertices_ = 0;
  int capacity_row_ = 0, resolved_row_ = 0;
  int time_limit_ms_ = 0;
};

}  // namespace

Selection select_exact(const SelectionModel& model, int capacity, int time_limit_ms) {
  const CutProblem& problem = *model.problem;
  if (problem.sets.empty()) return evaluate(problem, {}, std::max(capacity, 0));
  Program program(model, time_limit_ms);
  int n = capacity;
  if (capacity >= 0) program.limit_cuts(capacity);
  const int resolved = program.max_resolved();
  program.require_resolved(resolved);
  if (capacity < 0) {
    n = program.min_cuts();
    program.limit_cuts(n);
  }
  program.max_score();
  return evaluate(problem, program.chosen_sets(), n);
}

}  // namespace alphadecomp::detail
