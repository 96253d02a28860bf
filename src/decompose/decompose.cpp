// Section 5 end to end: P~ -> candidate cuts -> early rejection -> cut sets ->
// selection -> Steiner cuts for the minima still reflex -> split into components.
#include <algorithm>
#include <cmath>
#include <optional>

#include "alphadecomp/cuts.hpp"
#include "alphadecomp/decompose.hpp"
#include "alphadecomp/errors.hpp"
#include "alphadecomp/part_cuts.hpp"
#include "decompose/split_exact.hpp"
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
void add_fallback(const Shape& shape, const FeatureSet& features, const std::vector<VertexRef>& minima,
                  const std::vector<Cut>& cuts, Fallback& fb) {
  std::vector<detail::Segment> obstacles = fb.segments;
  for (const Cut& c : cuts) obstacles.emplace_back(to_grid(shape.grid, c.a), to_grid(shape.grid, c.b));
  std::vector<Cut> vertex_cuts = cuts;
  vertex_cuts.insert(vertex_cuts.end(), fb.to_vertices.begin(), fb.to_vertices.end());
  std::optional<detail::ProperDiagonals> proper;  // built for the first minimum that needs it
  for (VertexRef v : minima) {
    const bool by_steiner = std::any_of(fb.steiner.begin(), fb.steiner.end(), [&](const auto& s) { return s.from == v; });
    if (by_steiner || resolves(shape, v, vertex_cuts)) continue;
    const auto c = detail::steiner_cut(shape, features, v, obstacles, vertex_cuts);
    if (!c) {
      // No grid point in the cone (float input): two diagonals of P may still do.
      if (!proper) proper.emplace(shape);
      const std::vector<Cut> set = detail::vertex_cut_set(shape, features, v, obstacles, *proper);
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
      fb.to_vertices.push_back(make_cut(shape, features, v, *c->vertex));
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
    if (split_detail::segments_meet(a, b, p, q)) return true;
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
int single_backups(const Shape& shape, const FeatureSet& features, const CutProblem& problem,
                   const Selection& chosen, std::vector<Cut>& cuts, Fallback& fb) {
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
    const auto c = detail::steiner_cut(shape, features, set.vertex, obstacles);
    if (!c) continue;
    cuts = std::move(others);
    const IPoint from = to_grid(shape.grid, shape.polygon.boundary(static_cast<std::size_t>(set.vertex.boundary))[static_cast<std::size_t>(set.vertex.index)]);
    fb.segments.emplace_back(from, c->q);
    if (c->vertex)
      fb.to_vertices.push_back(make_cut(shape, features, set.vertex, *c->vertex));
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

}  // namespace

Decomposition decompose(const Shape& shape, const FeatureSet& features, const DecomposeOptions& options) {
  if (!std::isfinite(options.tau) || options.tau < 0) throw InputError("tau must be a finite number >= 0");
  if (options.max_cuts < -1) throw InputError("max_cuts must be -1 (automatic) or >= 0");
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
  const Rejection rejection = early_rejection(shape, features, candidates.cuts, options.tau);
  const CutProblem problem = cut_problem(shape, features, rejection.kept, options.tau);
  const Selection selection = select_cuts(problem, options.solver, options.max_cuts);

  std::vector<Cut> cuts;
  for (int i : selection.diagonals) cuts.push_back(problem.diagonals[static_cast<std::size_t>(i)]);
  d.stats.unresolved = static_cast<int>(still_reflex(shape, features, problem, cuts).size());
  d.stats.objective = selection.objective;
  d.stats.repaired = problem.repaired;
  // A fixed capacity n is the user's cut budget: the fallback adds no cuts to it.
  if (options.max_cuts < 0) {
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
      for (int round = 0;; ++round) {
        fb = Fallback{};
        add_fallback(shape, features, forced, {}, fb);
        fb.unresolved = 0;
        fb.failed.clear();
        open = problem;
        chosen = selection;
        if (!fb.segments.empty()) {
          std::vector<Cut> kept;
          for (const Cut& c : rejection.kept)
            if (!blocked(shape, c, fb.segments)) kept.push_back(c);
          open = cut_problem(shape, features, kept, options.tau);
          chosen = select_cuts(open, options.solver, options.max_cuts);
        }
        cuts.clear();
        for (int i : chosen.diagonals) {
          const Cut& c = open.diagonals[static_cast<std::size_t>(i)];
          if (!blocked(shape, c, fb.segments)) cuts.push_back(c);  // a repair cut may still cross one
        }
        add_fallback(shape, features, still_reflex(shape, features, problem, {}), cuts, fb);
        const std::size_t before = forced.size();
        for (VertexRef v : fb.failed)
          if (std::find(forced.begin(), forced.end(), v) == forced.end()) forced.push_back(v);
        if (fb.unresolved == 0 || forced.size() == before || round == 3) break;
      }
    }
    d.stats.backups = single_backups(shape, features, open, chosen, cuts, fb);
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
  d.components = split(d.refined.outer.empty() ? shape.polygon : d.refined, d.cuts);
  d.stats.candidates = candidates.candidates;
  d.stats.improper = candidates.improper;
  d.stats.rejected = rejection.rejected;
  d.stats.cut_sets = static_cast<int>(problem.sets.size());
  d.stats.conflicts = static_cast<int>(problem.conflicts.size());
  return d;
}

}  // namespace alphadecomp
