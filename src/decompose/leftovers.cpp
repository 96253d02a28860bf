// The minima the selection leaves reflex (leftovers.hpp): fallback cuts placed
// before the selection for the minima that have no cut set, the selection
// run again around them, fallback cuts for the minima that lose out, and
// backup cuts in place of lone two-cut sets.
#include "decompose/leftovers.hpp"

#include <algorithm>

#include "alphadecomp/part_cuts.hpp"
#include "decompose/steiner.hpp"
#include "geometry/exact.hpp"

namespace alphadecomp::detail {
namespace {

// A minimum that loses out in the selection can find its whole cone closed
// off by the chosen cuts (fly-1). It then joins the minima whose fallback cut
// is placed before the selection, and the selection is run again around it;
// each round can only add minima, so a few suffice.
constexpr int kRounds = 4;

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
  for (const Feature& f : features.minima) {
    const VertexRef v = f.vertex;
    if (!std::binary_search(problem.intolerable.begin(), problem.intolerable.end(), v)) continue;
    if (std::find(out.begin(), out.end(), v) != out.end() || resolves(shape, v, cuts)) continue;
    out.push_back(v);
  }
  return out;
}

struct Fallback {
  std::vector<SteinerCut> steiner;  // end at a point inside an edge of P
  std::vector<Cut> to_vertices;             // the cone's nearest point happened to be a vertex of P
  std::vector<Segment> segments;    // both kinds, on the grid
  int unresolved = 0;
  std::vector<VertexRef> failed;            // minima no fallback cut could reach
};

// Each minimum in `minima` that `cuts` (and the fallback cuts found so far)
// leave reflex gets one cut to the nearest boundary point in its reflex cone;
// `cuts` and the earlier fallback cuts are obstacles.
void add_fallback(const SteinerContext& context, const std::vector<VertexRef>& minima,
                  const std::vector<Cut>& cuts, Fallback& fb) {
  const Shape& shape = context.shape;
  std::vector<Segment> obstacles = fb.segments;
  for (const Cut& c : cuts) obstacles.emplace_back(to_grid(shape.grid, c.a), to_grid(shape.grid, c.b));
  std::vector<Cut> vertex_cuts = cuts;
  vertex_cuts.insert(vertex_cuts.end(), fb.to_vertices.begin(), fb.to_vertices.end());
  for (VertexRef v : minima) {
    const bool by_steiner = std::any_of(fb.steiner.begin(), fb.steiner.end(), [&](const auto& s) { return s.from == v; });
    if (by_steiner || resolves(shape, v, vertex_cuts)) continue;
    const auto c = steiner_cut(context, v, obstacles, vertex_cuts);
    if (!c) {
      // No grid point in the cone (float input): two diagonals of P may still do.
      const std::vector<Cut> set = vertex_cut_set(context, v, obstacles);
      if (set.empty()) {
        ++fb.unresolved;
        fb.failed.push_back(v);
        continue;
      }
      for (const Cut& s : set) {
        const Segment seg(to_grid(shape.grid, s.a), to_grid(shape.grid, s.b));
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
      fb.to_vertices.push_back(scored_cut(shape, context.features, v, *c->vertex));
      vertex_cuts.push_back(fb.to_vertices.back());
    } else {
      fb.steiner.push_back(*c);
    }
  }
}

// Whether cut c meets a fallback segment other than at a shared end.
bool blocked(const Shape& shape, const Cut& c, const std::vector<Segment>& segments) {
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
int single_backups(const SteinerContext& context, const CutProblem& problem, const Selection& chosen,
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
    std::vector<Segment> obstacles = fb.segments;
    for (const Cut& c : others) obstacles.emplace_back(to_grid(shape.grid, c.a), to_grid(shape.grid, c.b));
    const auto c = steiner_cut(context, set.vertex, obstacles);
    if (!c) continue;
    cuts = std::move(others);
    const IPoint from = to_grid(shape.grid, shape.polygon.boundary(static_cast<std::size_t>(set.vertex.boundary))[static_cast<std::size_t>(set.vertex.index)]);
    fb.segments.emplace_back(from, c->q);
    if (c->vertex)
      fb.to_vertices.push_back(scored_cut(shape, context.features, set.vertex, *c->vertex));
    else
      fb.steiner.push_back(*c);
    ++replaced;
  }
  return replaced;
}

// The cuts re-indexed to P with the Steiner points inserted.
std::vector<Cut> refined_cuts(const Shape& shape, const Refinement& r, const std::vector<Cut>& cuts,
                              const std::vector<SteinerCut>& steiner) {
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

std::vector<Cut> selected_cuts(const CutProblem& problem, const Selection& selection) {
  std::vector<Cut> cuts;
  for (int i : selection.diagonals) cuts.push_back(problem.diagonals[static_cast<std::size_t>(i)]);
  return cuts;
}

// A cut problem with its selection.
struct Chosen {
  CutProblem problem;
  Selection selection;
};

// The problem and its selection once the candidates that fallback segments
// block have left it. They depend only on the candidates kept: a round that
// blocks the same ones as the round before (or none) has them already.
class Reselection {
 public:
  Reselection(const Shape& shape, const FeatureSet& features, const DecomposeOptions& options,
              const Rejection& rejection, const CutProblem& problem, const Selection& selection)
      : shape_(shape), features_(features), options_(options), rejection_(rejection), first_{problem, selection} {}

  Chosen around(const std::vector<Segment>& segments) {
    if (segments.empty()) return first_;
    std::vector<Cut> kept;
    std::vector<std::size_t> which;
    for (std::size_t i = 0; i < rejection_.kept.size(); ++i)
      if (!blocked(shape_, rejection_.kept[i], segments)) {
        kept.push_back(rejection_.kept[i]);
        which.push_back(i);
      }
    if (which.size() == rejection_.kept.size()) return first_;
    if (which == last_kept_) return last_;
    last_.problem = cut_problem(shape_, features_, kept, options_.tau);
    last_.selection = select_cuts(last_.problem, options_.solver, options_.max_cuts);
    last_kept_ = std::move(which);
    return last_;
  }

 private:
  const Shape& shape_;
  const FeatureSet& features_;
  const DecomposeOptions& options_;
  const Rejection& rejection_;
  const Chosen first_;
  std::vector<std::size_t> last_kept_;
  Chosen last_;
};

// Minima without any cut set get their fallback cut first, and the
// candidates it blocks leave the problem, so the selection works around it;
// minima that lose out in the selection get theirs afterwards. `cuts` and
// `chosen` become the selection's cuts that no fallback cut blocks and the
// selection they come from.
Fallback place_fallbacks(const SteinerContext& context, const FeatureSet& features, const CutProblem& problem,
                         Reselection& reselection, std::vector<Cut>& cuts, Chosen& chosen) {
  const Shape& shape = context.shape;
  std::vector<VertexRef> forced;
  for (VertexRef v : still_reflex(shape, features, problem, {}))
    if (std::none_of(problem.sets.begin(), problem.sets.end(), [&](const CutSet& c) { return c.vertex == v; }))
      forced.push_back(v);
  for (int round = 1;; ++round) {
    Fallback fb;
    add_fallback(context, forced, {}, fb);
    fb.unresolved = 0;
    fb.failed.clear();
    chosen = reselection.around(fb.segments);
    cuts.clear();
    for (int i : chosen.selection.diagonals) {
      const Cut& c = chosen.problem.diagonals[static_cast<std::size_t>(i)];
      if (!blocked(shape, c, fb.segments)) cuts.push_back(c);  // a repair cut may still cross one
    }
    add_fallback(context, still_reflex(shape, features, problem, {}), cuts, fb);
    const std::size_t before = forced.size();
    for (VertexRef v : fb.failed)
      if (std::find(forced.begin(), forced.end(), v) == forced.end()) forced.push_back(v);
    if (fb.unresolved == 0 || forced.size() == before || round == kRounds) return fb;
  }
}

}  // namespace

Leftovers resolve_leftovers(const Shape& shape, const FeatureSet& features, const DecomposeOptions& options,
                            const Rejection& rejection, const CutProblem& problem, const Selection& selection) {
  Leftovers out;
  std::vector<Cut> cuts = selected_cuts(problem, selection);
  if (options.max_cuts >= 0) {
    out.unresolved = static_cast<int>(still_reflex(shape, features, problem, cuts).size());
    out.objective = selection.objective;
    out.repaired = problem.repaired;
  } else {
    const SteinerContext context(shape, features);
    Fallback fb;
    Chosen chosen{problem, selection};
    if (!still_reflex(shape, features, problem, cuts).empty()) {
      Reselection reselection(shape, features, options, rejection, problem, selection);
      fb = place_fallbacks(context, features, problem, reselection, cuts, chosen);
    }
    out.backups = single_backups(context, chosen.problem, chosen.selection, cuts, fb);
    out.unresolved = fb.unresolved;
    out.steiner = static_cast<int>(fb.steiner.size());
    out.repaired = chosen.problem.repaired;
    cuts.insert(cuts.end(), fb.to_vertices.begin(), fb.to_vertices.end());
    for (const Cut& c : cuts) out.objective += c.score;
    for (const auto& st : fb.steiner) out.objective += st.score;
    if (!fb.steiner.empty()) {
      const Refinement r = refine(shape, fb.steiner);
      cuts = refined_cuts(shape, r, cuts, fb.steiner);
      out.refined = r.polygon;
    }
  }
  std::sort(cuts.begin(), cuts.end(), canonical);
  out.cuts = std::move(cuts);
  return out;
}

}  // namespace alphadecomp::detail
