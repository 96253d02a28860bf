// Section 5 end to end: P~ -> candidate cuts -> early rejection -> cut sets ->
// selection -> Steiner cuts for the minima still reflex -> split into components.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <optional>

#include "alphadecomp/cuts.hpp"
#include "alphadecomp/decompose.hpp"
#include "alphadecomp/errors.hpp"
#include "alphadecomp/limits.hpp"
#include "alphadecomp/part_cuts.hpp"
#include "geometry/exact.hpp"
#include "decompose/stages.hpp"
#include "decompose/steiner.hpp"

namespace alphadecomp {
namespace {

bool canonical(const Cut& a, const Cut& b) { return std::pair(a.from, a.to) < std::pair(b.from, b.to); }

Cut oriented(Cut c) {
  if (c.to < c.from) {
    std::swap(c.from, c.to);
    std::swap(c.a, c.b);
  }
  return c;
}

// The intolerable minima that the cuts leave reflex, most concave first (the
// order of FeatureSet), so the deepest get the first pick of Steiner points.
std::vector<VertexRef> still_reflex(const Shape& shape, const FeatureSet& features, const CutProblem& problem,
                                    const std::vector<Cut>& cuts) {
  std::vector<VertexRef> out;
  for (const Feature& f : features.features) {
    const VertexRef v = f.vertex;
    if (!std::binary_search(problem.intolerable.begin(), problem.intolerable.end(), v)) continue;
    if (std::find(out.begin(), out.end(), v) != out.end() || resolves(shape, v, cuts)) continue;
    out.push_back(v);
  }
  return out;
}

struct Fallback {
  std::vector<detail::SteinerCut> steiner;  // end at a point inside an edge of P
  std::vector<Cut> to_vertices;             // the cone's nearest point happened to be a vertex of P
  std::vector<detail::Segment> segments;    // both kinds, on the grid
  int unresolved = 0;
  std::vector<VertexRef> failed;            // minima no fallback cut could reach
};

// Each minimum in `minima` that `cuts` (and the fallback cuts found so far)
// leave reflex gets one cut to the nearest boundary point in its reflex cone;
// `cuts` and the earlier fallback cuts are obstacles.
void add_fallback(const detail::SteinerContext& context, const std::vector<VertexRef>& minima,
                  const std::vector<Cut>& cuts, Fallback& fb) {
  const Shape& shape = context.shape;
  std::vector<detail::Segment> obstacles = fb.segments;
  for (const Cut& c : cuts) obstacles.emplace_back(to_grid(shape.grid, c.a), to_grid(shape.grid, c.b));
  std::vector<Cut> vertex_cuts = cuts;
  vertex_cuts.insert(vertex_cuts.end(), fb.to_vertices.begin(), fb.to_vertices.end());
  for (VertexRef v : minima) {
    const bool by_steiner = std::any_of(fb.steiner.begin(), fb.steiner.end(), [&](const auto& s) { return s.from == v; });
    if (by_steiner || resolves(shape, v, vertex_cuts)) continue;
    const auto c = detail::steiner_cut(context, v, obstacles, vertex_cuts);
    if (!c) {
      // No grid point in the cone (float input): two diagonals of P may still do.
      const std::vector<Cut> set = detail::vertex_cut_set(context, v, obstacles);
      if (set.empty()) {
        ++fb.unresolved;
        fb.failed.push_back(v);
        continue;
      }
      for (const Cut& s : set) {
        const detail::Segment seg(to_grid(shape.grid, s.a), to_grid(shape.grid, s.b));
        obstacles.push_back(seg);
        fb.segments.push_back(seg);
        fb.to_vertices.push_back(s);
        vertex_cuts.push_back(s);
      }
      continue;
    }
    const IPoint from = to_grid(shape.grid, shape.polygon.boundary(static_cast<std::size_t>(v.boundary))[static_cast<std::size_t>(v.index)]);
    obstacles.emplace_back(from, c->q);
    fb.segments.emplace_back(from, c->q);
    if (c->vertex) {
      fb.to_vertices.push_back(detail::scored_cut(shape, context.features, v, *c->vertex));
      vertex_cuts.push_back(fb.to_vertices.back());
    } else {
      fb.steiner.push_back(*c);
    }
  }
}

// Whether cut c meets a fallback segment other than at a shared end.
bool blocked(const Shape& shape, const Cut& c, const std::vector<detail::Segment>& segments) {
  const IPoint a = to_grid(shape.grid, c.a), b = to_grid(shape.grid, c.b);
  for (const auto& [p, q] : segments) {
    if (a == p || a == q || b == p || b == q) {
      if ((a == p && b == q) || (a == q && b == p)) return true;
      continue;  // a fallback cut ends at a vertex of P strictly inside its angle, so only collinear overlap could meet
    }
    if (exact::segments_meet(a, b, p, q)) return true;
  }
  return false;
}

// Section 5.1's backup cut is one diagonal that resolves v alone. On pixel
// boundaries every minimum is a 270-degree corner whose one-cut window is 90
// degrees wide, often with no vertex of P~ in it, so the selection resolves v
// with two cuts to vertices that are no intolerable minima: a sliver between
// them becomes a component of its own. Each such chosen pair that no other
// chosen cut set shares is replaced by the one cut to the nearest boundary
// point in v's cone (the Steiner cut), when that cut is clear of the other
// cuts. This lowers n by one per pair, the selection's first goal after
// resolving every minimum. Returns the number of pairs replaced.
int single_backups(const detail::SteinerContext& context, const CutProblem& problem, const Selection& chosen,
                   std::vector<Cut>& cuts, Fallback& fb) {
  const Shape& shape = context.shape;
  auto intolerable = [&](VertexRef v) {
    return std::binary_search(problem.intolerable.begin(), problem.intolerable.end(), v);
  };
  std::vector<int> uses(problem.diagonals.size(), 0);
  for (int s : chosen.sets)
    for (int d : problem.sets[static_cast<std::size_t>(s)].diagonals) ++uses[static_cast<std::size_t>(d)];
  auto same = [](const Cut& a, const Cut& b) { return a.from == b.from && a.to == b.to; };
  int replaced = 0;
  for (int s : chosen.sets) {
    const CutSet& set = problem.sets[static_cast<std::size_t>(s)];
    if (set.diagonals.size() != 2) continue;
    const bool lone = std::all_of(set.diagonals.begin(), set.diagonals.end(), [&](int d) {
      const Cut& c = problem.diagonals[static_cast<std::size_t>(d)];
      return uses[static_cast<std::size_t>(d)] == 1 && !intolerable(c.from == set.vertex ? c.to : c.from);
    });
    if (!lone) continue;
    std::vector<Cut> others;
    for (const Cut& c : cuts)
      if (std::none_of(set.diagonals.begin(), set.diagonals.end(),
                       [&](int d) { return same(c, problem.diagonals[static_cast<std::size_t>(d)]); }))
        others.push_back(c);
    if (others.size() + 2 != cuts.size()) continue;  // a fallback cut blocked one of them
    std::vector<detail::Segment> obstacles = fb.segments;
    for (const Cut& c : others) obstacles.emplace_back(to_grid(shape.grid, c.a), to_grid(shape.grid, c.b));
    const auto c = detail::steiner_cut(context, set.vertex, obstacles);
    if (!c) continue;
    cuts = std::move(others);
    const IPoint from = to_grid(shape.grid, shape.polygon.boundary(static_cast<std::size_t>(set.vertex.boundary))[static_cast<std::size_t>(set.vertex.index)]);
    fb.segments.emplace_back(from, c->q);
    if (c->vertex)
      fb.to_vertices.push_back(detail::scored_cut(shape, context.features, set.vertex, *c->vertex));
    else
      fb.steiner.push_back(*c);
    ++replaced;
  }
  return replaced;
}

// The cuts re-indexed to P with the Steiner points inserted.
std::vector<Cut> refined_cuts(const Shape& shape, const detail::Refinement& r, const std::vector<Cut>& cuts,
                              const std::vector<detail::SteinerCut>& steiner) {
  auto remap = [&](VertexRef v) {
    return VertexRef{v.boundary, r.index[static_cast<std::size_t>(v.boundary)][static_cast<std::size_t>(v.index)]};
  };
  std::vector<Cut> out;
  for (Cut c : cuts) {
    c.from = remap(c.from);
    c.to = remap(c.to);
    out.push_back(oriented(c));
  }
  for (std::size_t i = 0; i < steiner.size(); ++i) {
    Cut c;
    c.from = remap(steiner[i].from);
    c.to = r.targets[i];
    c.a = shape.polygon.boundary(static_cast<std::size_t>(steiner[i].from.boundary))[static_cast<std::size_t>(steiner[i].from.index)];
    c.b = from_grid(shape.grid, steiner[i].q);
    c.score = steiner[i].score;
    out.push_back(oriented(c));
  }
  return out;
}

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

  std::vector<Cut> cuts;
  for (int i : selection.diagonals) cuts.push_back(problem.diagonals[static_cast<std::size_t>(i)]);
  d.stats.unresolved = static_cast<int>(still_reflex(shape, features, problem, cuts).size());
  d.stats.objective = selection.objective;
  d.stats.repaired = problem.repaired;
  // A fixed capacity n is the user's cut budget: the fallback adds no cuts to it.
  if (options.max_cuts < 0) {
    const detail::SteinerContext context(shape, features);
    Fallback fb;
    CutProblem open = problem;
    Selection chosen = selection;
    if (d.stats.unresolved > 0) {
      // Minima without any cut set get their fallback cut first, and the
      // candidates it blocks leave the problem, so the selection works around it;
      // minima that lose out in the selection get theirs afterwards.
      std::vector<VertexRef> forced;
      for (VertexRef v : still_reflex(shape, features, problem, {}))
        if (std::none_of(problem.sets.begin(), problem.sets.end(), [&](const CutSet& c) { return c.vertex == v; }))
          forced.push_back(v);
      // A minimum that loses out in the selection can find its whole cone
      // closed off by the chosen cuts (fly-1). It then joins the minima whose
      // fallback cut is placed before the selection, and the selection is run
      // again around it; each round can only add minima, so a few suffice.
      std::vector<std::size_t> last_kept;
      CutProblem last_open;
      Selection last_chosen;
      for (int round = 0;; ++round) {
        fb = Fallback{};
        add_fallback(context, forced, {}, fb);
        fb.unresolved = 0;
        fb.failed.clear();
        open = problem;
        chosen = selection;
        if (!fb.segments.empty()) {
          std::vector<Cut> kept;
          std::vector<std::size_t> which;
          for (std::size_t i = 0; i < rejection.kept.size(); ++i)
            if (!blocked(shape, rejection.kept[i], fb.segments)) {
              kept.push_back(rejection.kept[i]);
              which.push_back(i);
            }
          // The problem and its selection depend only on the candidates
          // kept: a round that blocks the same ones as an earlier round (or
          // none) has them already.
          if (which.size() == rejection.kept.size()) {
            open = problem;
            chosen = selection;
          } else if (which == last_kept) {
            open = last_open;
            chosen = last_chosen;
          } else {
            open = cut_problem(shape, features, kept, options.tau);
            chosen = select_cuts(open, options.solver, options.max_cuts);
            last_kept = std::move(which);
            last_open = open;
            last_chosen = chosen;
          }
        }
        cuts.clear();
        for (int i : chosen.diagonals) {
          const Cut& c = open.diagonals[static_cast<std::size_t>(i)];
          if (!blocked(shape, c, fb.segments)) cuts.push_back(c);  // a repair cut may still cross one
        }
        add_fallback(context, still_reflex(shape, features, problem, {}), cuts, fb);
        const std::size_t before = forced.size();
        for (VertexRef v : fb.failed)
          if (std::find(forced.begin(), forced.end(), v) == forced.end()) forced.push_back(v);
        if (fb.unresolved == 0 || forced.size() == before || round == 3) break;
      }
    }
    d.stats.backups = single_backups(context, open, chosen, cuts, fb);
    d.stats.unresolved = fb.unresolved;
    d.stats.steiner = static_cast<int>(fb.steiner.size());
    d.stats.repaired = open.repaired;
    cuts.insert(cuts.end(), fb.to_vertices.begin(), fb.to_vertices.end());
    d.stats.objective = 0;
    for (const Cut& c : cuts) d.stats.objective += c.score;
    for (const auto& st : fb.steiner) d.stats.objective += st.score;
    if (!fb.steiner.empty()) {
      const detail::Refinement r = detail::refine(shape, fb.steiner);
      cuts = refined_cuts(shape, r, cuts, fb.steiner);
      d.refined = r.polygon;
    }
  }
  std::sort(cuts.begin(), cuts.end(), canonical);
  d.cuts = std::move(cuts);
  laps.lap(&Clock::fallback);
  d.components = split(d.refined.outer.empty() ? shape.polygon : d.refined, d.cuts);
  laps.lap(&Clock::split);
  d.stats.candidates = candidates.candidates;
  d.stats.improper = candidates.improper;
  d.stats.rejected = rejection.rejected;
  d.stats.cut_sets = static_cast<int>(problem.sets.size());
  d.stats.conflicts = static_cast<int>(problem.conflicts.size());
  return d;
}

}  // namespace alphadecomp
