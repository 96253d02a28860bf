// Section 5 end to end: P~ -> candidate cuts -> early rejection -> cut sets ->
// selection -> fallback cuts for the minima left reflex -> split into components.
#include <chrono>
#include <cmath>
#include <ctime>

#include "alphadecomp/cuts.hpp"
#include "alphadecomp/decompose.hpp"
#include "alphadecomp/errors.hpp"
#include "alphadecomp/limits.hpp"
#include "alphadecomp/part_cuts.hpp"
#include "decompose/leftovers.hpp"
#include "decompose/stages.hpp"

namespace alphadecomp {
namespace {

// Charges the time since the last lap to one step of a DecomposeClock.
class Laps {
 public:
  explicit Laps(detail::DecomposeClock* clock) : clock_(clock) { reset(); }
  void lap(detail::StageTime detail::DecomposeClock::*step) {
    if (!clock_) return;
    const double cpu = cpu_ms();
    const auto wall = std::chrono::steady_clock::now();
    (clock_->*step).cpu += cpu - cpu_;
    (clock_->*step).wall += std::chrono::duration<double, std::milli>(wall - wall_).count();
    cpu_ = cpu;
    wall_ = wall;
  }

 private:
  static double cpu_ms() {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) * 1e3 + static_cast<double>(t.tv_nsec) * 1e-6;
  }
  void reset() {
    if (!clock_) return;
    cpu_ = cpu_ms();
    wall_ = std::chrono::steady_clock::now();
  }
  detail::DecomposeClock* clock_;
  double cpu_ = 0;
  std::chrono::steady_clock::time_point wall_;
};

}  // namespace

Decomposition decompose(const Shape& shape, const FeatureSet& features, const DecomposeOptions& options) {
  return detail::decompose_timed(shape, features, options, nullptr);
}

Decomposition detail::decompose_timed(const Shape& shape, const FeatureSet& features, const DecomposeOptions& options,
                                      DecomposeClock* clock) {
  if (!std::isfinite(options.tau) || options.tau < 0) throw InputError("tau must be a finite number >= 0");
  if (options.max_cuts < -1 || options.max_cuts > kMaxCuts)
    throw InputError("max_cuts must be -1 (automatic) or from 0 to " + std::to_string(kMaxCuts) + ", got " +
                     std::to_string(options.max_cuts));
  using Clock = DecomposeClock;
  Laps laps(clock);
  Decomposition d;
  if (options.rule == CutRule::PartCuts) {
    PartCutStats part_stats;
    d.cuts = part_cuts(shape, features, options.parts, &part_stats);
    d.components = split(shape.polygon, d.cuts);
    d.stats.candidates = part_stats.candidates;
    for (const Cut& c : d.cuts) d.stats.objective += c.score;
    return d;
  }
  const CandidateCuts candidates = candidate_cuts(shape, features);
  laps.lap(&Clock::candidates);
  const Rejection rejection = early_rejection(shape, features, candidates.cuts, options.tau);
  laps.lap(&Clock::rejection);
  const CutProblem problem = cut_problem(shape, features, rejection.kept, options.tau);
  laps.lap(&Clock::cut_problem);
  const Selection selection = select_cuts(problem, options.solver, options.max_cuts);
  laps.lap(&Clock::selection);
  detail::Leftovers leftovers = detail::resolve_leftovers(shape, features, options, rejection, problem, selection);
  laps.lap(&Clock::leftovers);
  d.components = split(leftovers.refined.outer.empty() ? shape.polygon : leftovers.refined, leftovers.cuts);
  laps.lap(&Clock::split);
  d.cuts = std::move(leftovers.cuts);
  d.refined = std::move(leftovers.refined);
  d.stats.candidates = candidates.candidates;
  d.stats.improper = candidates.improper;
  d.stats.rejected = rejection.rejected;
  d.stats.cut_sets = static_cast<int>(problem.sets.size());
  d.stats.conflicts = static_cast<int>(problem.conflicts.size());
  d.stats.unresolved = leftovers.unresolved;
  d.stats.repaired = leftovers.repaired;
  d.stats.steiner = leftovers.steiner;
  d.stats.backups = leftovers.backups;
  d.stats.objective = leftovers.objective;
  return d;
}

}  // namespace alphadecomp
