// The pocket hierarchy within one alpha and across alpha samples, concavity by
// Eq. 1 / Eq. 2 and the survival of pocket minima (Sections 4.1 and 4.3).
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "alphadecomp/errors.hpp"
#include "alphadecomp/features.hpp"

namespace alphadecomp {
namespace {

// Tolerance on boundary parameters (vertex index units). Tangent points are
// computed in floating point, so a tangent exactly at a vertex can land a hair
// off it; 1e-9 of an edge is far below any real feature.
constexpr double kParamEps = 1e-9;
constexpr double kInf = std::numeric_limits<double>::infinity();

int ring_size(const Shape& shape, int k) { return static_cast<int>(shape.polygon.boundary(k).size()); }

// Forward (ring order) parameter distance from `from` to `to`, in [0, n).
double forward(double from, double to, int n) {
  double d = to - from;
  if (d < 0) d += n;
  if (d >= n) d -= n;
  return d;
}

double parameter_on(const Ring& ring, const Source& s, Point p) {
  const int n = static_cast<int>(ring.size());
  if (s.kind == Source::Kind::Vertex) return s.index;
  const Point u = ring[s.index];
  const Point v = ring[(s.index + 1) % n];
  const double dx = v.x - u.x;
  const double dy = v.y - u.y;
  const double len2 = dx * dx + dy * dy;
  double t = len2 > 0 ? ((p.x - u.x) * dx + (p.y - u.y) * dy) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  const double r = s.index + t;
  return r >= n ? r - n : r;
}

double distance_to_source(const Ring& ring, const Source& s, Point p) {
  const int n = static_cast<int>(ring.size());
  if (s.kind == Source::Kind::Vertex) return distance(p, ring[s.index]);
  return distance_to_segment(p, ring[s.index], ring[(s.index + 1) % n]);
}

void check_source(const Shape& shape, const Source& s, int boundary) {
  if (s.boundary != boundary || s.index < 0 || s.index >= ring_size(shape, boundary))
    throw GeometryError("bridge source (boundary " + std::to_string(s.boundary) + ", index " +
                            std::to_string(s.index) + ") is not on its pocket's boundary",
                        boundary, s.index);
}

bool is_reflex_vertex(const Ring& ring, int i) {
  const int n = static_cast<int>(ring.size());
  return orient(ring[(i + n - 1) % n], ring[i], ring[(i + 1) % n]) < 0;
}

// Calls f(offset from the pocket's start, vertex index, strictly inside) for
// every vertex from a to b.
template <class F>
void for_each_pocket_vertex(const PocketNode& node, int n, F&& f) {
  const auto lo = static_cast<long long>(std::ceil(node.start - kParamEps));
  const auto hi = static_cast<long long>(std::floor(node.start + node.span + kParamEps));
  for (long long j = lo; j <= hi; ++j) {
    const double off = static_cast<double>(j) - node.start;
    const bool strict = off > kParamEps && off < node.span - kParamEps;
    f(off, static_cast<int>(((j % n) + n) % n), strict);
  }
}

bool has_inner_vertex(const PocketNode& node, int n) {
  bool any = false;
  for_each_pocket_vertex(node, n, [&](double, int, bool strict) { any = any || strict; });
  return any;
}

// Places the bridge's tangent points on its boundary. The sources are matched
// to a and b by proximity so that an engine's naming of source_a/source_b does
// not matter; the pocket runs from a to b in ring order (Definition 4.2).
bool make_node(const Shape& shape, const AlphaBridge& bridge, PocketNode& node) {
  const int k = bridge.pocket.boundary;
  if (k < 0 || k >= static_cast<int>(shape.polygon.boundary_count()))
    throw GeometryError("bridge pocket on a boundary that does not exist", k);
  check_source(shape, bridge.source_a, k);
  check_source(shape, bridge.source_b, k);
  const Ring& ring = shape.polygon.boundary(k);
  const int n = static_cast<int>(ring.size());
  Source sa = bridge.source_a;
  Source sb = bridge.source_b;
  const double kept = distance_to_source(ring, sa, bridge.a) + distance_to_source(ring, sb, bridge.b);
  const double swapped = distance_to_source(ring, sb, bridge.a) + distance_to_source(ring, sa, bridge.b);
  if (swapped < kept) std::swap(sa, sb);
  node = PocketNode{};
  node.bridge = bridge;
  node.start = parameter_on(ring, sa, bridge.a);
  node.span = forward(node.start, parameter_on(ring, sb, bridge.b), n);
  return node.span > kParamEps && has_inner_vertex(node, n);
}

// What containment reads of a pocket, packed: the scans below are quadratic
// in the pockets of a sample, and PocketNode is large.
struct Interval {
  int boundary;
  int n;  // vertices on the boundary
  double start;
  double span;
};

Interval interval_of(const PocketNode& node, const Shape& shape) {
  const int k = node.bridge.pocket.boundary;
  return {k, ring_size(shape, k), node.start, node.span};
}

std::vector<Interval> intervals_in(const std::vector<PocketNode>& nodes, const std::vector<int>& order,
                                   const Shape& shape) {
  std::vector<Interval> out;
  out.reserve(order.size());
  for (int i : order) out.push_back(interval_of(nodes[i], shape));
  return out;
}

// X inside Y: same boundary and X's parameter interval within Y's.
bool contains(const Interval& y, const Interval& x) {
  if (x.boundary != y.boundary) return false;
  double off = forward(y.start, x.start, x.n);
  if (off > x.n - kParamEps) off = 0;
  return off + x.span <= y.span + kParamEps;
}

// Ascending span; equal spans by descending index so that of two identical
// pockets the earlier one becomes the parent.
std::vector<int> by_span(const std::vector<PocketNode>& nodes) {
  std::vector<int> order(nodes.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
  std::sort(order.begin(), order.end(), [&](int l, int r) {
    if (nodes[l].span != nodes[r].span) return nodes[l].span < nodes[r].span;
    return l > r;
  });
  return order;
}

// The intervals of one sample by the vertex slots [j, j + 1) they reach, so
// that the first container of a pocket is looked for among the few
// intervals over its start instead of all of them. contains(y, x) needs
// x.start within [y.start - kParamEps, y.start + y.span + kParamEps] (mod n),
// and floor() keeps that order, so every container is in x.start's slot; the
// margin covers the rounding in forward().
class ContainerIndex {
 public:
  ContainerIndex(const std::vector<Interval>& iv, const Shape& shape) : iv_(iv) {
    base_.push_back(0);
    for (std::size_t k = 0; k < shape.polygon.boundary_count(); ++k)
      base_.push_back(base_.back() + shape.polygon.boundary(k).size());
    std::vector<std::size_t> count(base_.back() + 1, 0);
    for_each_slot([&](std::size_t slot, std::size_t) { ++count[slot + 1]; });
    for (std::size_t i = 1; i < count.size(); ++i) count[i] += count[i - 1];
    first_ = count;
    items_.resize(count.back());
    for_each_slot([&](std::size_t slot, std::size_t q) { items_[count[slot]++] = q; });
  }

  // The first position q >= from with contains(iv[q], x), or -1.
  int first(const Interval& x, std::size_t from) const {
    const auto slot = base_[x.boundary] + static_cast<std::size_t>(std::clamp(std::floor(x.start), 0.0, x.n - 1.0));
    const auto end = items_.begin() + static_cast<std::ptrdiff_t>(first_[slot + 1]);
    for (auto it = std::lower_bound(items_.begin() + static_cast<std::ptrdiff_t>(first_[slot]), end, from); it != end;
         ++it)
      if (contains(iv_[*it], x)) return static_cast<int>(*it);
    return -1;
  }

 private:
  static constexpr double kMargin = 1e-6;

  // Calls f(slot, q) for every slot interval q reaches, q ascending.
  template <class F>
  void for_each_slot(F&& f) const {
    for (std::size_t q = 0; q < iv_.size(); ++q) {
      const Interval& y = iv_[q];
      const auto lo = static_cast<long long>(std::floor(y.start - kParamEps - kMargin));
      auto hi = static_cast<long long>(std::floor(y.start + y.span + kParamEps + kMargin));
      if (hi - lo >= y.n) hi = lo + y.n - 1;
      const auto n = static_cast<long long>(y.n);
      auto j = static_cast<std::size_t>(((lo % n) + n) % n);
      for (long long left = hi - lo; left >= 0; --left) {
        f(base_[y.boundary] + j, q);
        if (++j == static_cast<std::size_t>(n)) j = 0;
      }
    }
  }

  const std::vector<Interval>& iv_;
  std::vector<std::size_t> base_;   // per boundary: its first slot
  std::vector<std::size_t> first_;  // per slot: its first entry in items_
  std::vector<std::size_t> items_;
};

void link_within(std::vector<PocketNode>& nodes, const std::vector<int>& order, const Shape& shape) {
  const std::vector<Interval> iv = intervals_in(nodes, order, shape);
  const ContainerIndex index(iv, shape);
  for (std::size_t p = 0; p < order.size(); ++p) {
    const int q = index.first(iv[p], p + 1);
    if (q >= 0) nodes[order[p]].parent = order[q];
  }
}

void link_across(std::vector<PocketNode>& previous, const std::vector<PocketNode>& current,
                 const std::vector<int>& order, const Shape& shape) {
  const std::vector<Interval> iv = intervals_in(current, order, shape);
  const ContainerIndex index(iv, shape);
  for (PocketNode& x : previous) {
    const int q = index.first(interval_of(x, shape), 0);
    if (q >= 0) x.next = order[q];
  }
}

// Candidates for a pocket minimum whose depths differ by less than this
// fraction of D are equally deep. Exact ties are common on pixel outlines (the
// two corners of a flat notch bottom facing an axis-parallel bridge), and a
// mirrored shape computes the same depths with its bridges' ends swapped, which
// moves them by a few ulps. A shape rotated by any other angle is exact only
// up to its grid: normalize() snaps it to units of at most 2^-26 D, which moves
// a depth by up to about 1e-8 D (MPEG-7 apple-1 turned by 33 degrees). 1e-7 D
// is above both and far below any real difference of depth (on a pixel
// outline of diameter 1000, 1e-4 pixel).
constexpr double kTieFraction = 1e-7;

// A pocket's deepest vertices: every Eq. 1 / Eq. 2 candidate within the tie
// tolerance of the largest value.
struct Deepest {
  double value = -1;
  std::vector<VertexRef> vertices;  // ascending, no duplicates
};

// What Eq. 2 needs of a child: its bridge, deepest vertices and concavity.
struct Child {
  const PocketNode* node;
  const std::vector<VertexRef>* deepest;
  double concavity;  // absolute
};

// Eq. 2's dist(b', b) for the child's deepest vertex m: from the point of b'
// nearest m to the parent's bridge, so that the sum follows the path
// m -> b' -> b.
double bridge_step(const Shape& shape, const PocketNode& child, VertexRef m, const PocketNode& parent) {
  const Point p = shape.polygon.boundary(m.boundary)[m.index];
  const Point q = closest_point_on_segment(p, child.bridge.a, child.bridge.b);
  return distance_to_segment(q, parent.bridge.a, parent.bridge.b);
}

// Child intervals as offsets from the parent's start, merged; a vertex is
// covered when it lies strictly inside one of them.
std::vector<std::pair<double, double>> covered_intervals(const PocketNode& parent, const std::vector<Child>& children,
                                                         int n) {
  std::vector<std::pair<double, double>> iv;
  for (const Child& c : children) {
    double off = forward(parent.start, c.node->start, n);
    if (off > n - kParamEps) off = 0;
    iv.emplace_back(off, off + c.node->span);
  }
  std::sort(iv.begin(), iv.end());
  std::vector<std::pair<double, double>> merged;
  for (const auto& v : iv) {
    if (!merged.empty() && v.first < merged.back().second)
      merged.back().second = std::max(merged.back().second, v.second);
    else
      merged.push_back(v);
  }
  return merged;
}

// All offered (depth, vertex) pairs; deepest() keeps those tied with the largest.
class Candidates {
 public:
  void offer(double v, VertexRef r) { all_.emplace_back(v, r); }
  [[nodiscard]] bool empty() const { return all_.empty(); }
  [[nodiscard]] Deepest deepest(double tie) const {
    Deepest d;
    for (const auto& c : all_) d.value = std::max(d.value, c.first);
    for (const auto& c : all_)
      if (c.first >= d.value - tie) d.vertices.push_back(c.second);
    std::sort(d.vertices.begin(), d.vertices.end());
    d.vertices.erase(std::unique(d.vertices.begin(), d.vertices.end()), d.vertices.end());
    return d;
  }

 private:
  std::vector<std::pair<double, VertexRef>> all_;
};

// Eq. 1 over the vertices outside every child (reflex ones; any vertex when
// none is reflex and there is no child), Eq. 2 over the children. A child with
// several deepest vertices offers each with its own dist(b', b): which of them
// is the minimum must not depend on the ring's orientation or numbering, so
// the parent takes the largest (the minimum itself is chosen later,
// resolve_minima()).
Deepest evaluate(const Shape& shape, const PocketNode& node, const std::vector<Child>& children) {
  const int k = node.bridge.pocket.boundary;
  const Ring& ring = shape.polygon.boundary(k);
  const int n = static_cast<int>(ring.size());
  const auto covered = covered_intervals(node, children, n);
  Candidates reflex;
  Candidates any;
  std::size_t c = 0;
  for_each_pocket_vertex(node, n, [&](double off, int i, bool strict) {
    if (!strict) return;
    while (c < covered.size() && covered[c].second - kParamEps <= off) ++c;
    if (c < covered.size() && covered[c].first + kParamEps < off) return;
    const double d = distance_to_segment(ring[i], node.bridge.a, node.bridge.b);
    any.offer(d, VertexRef{k, i});
    if (is_reflex_vertex(ring, i)) reflex.offer(d, VertexRef{k, i});
  });
  for (const Child& ch : children)
    for (VertexRef m : *ch.deepest) reflex.offer(ch.concavity + bridge_step(shape, *ch.node, m, node), m);
  const double tie = kTieFraction * shape.diameter;
  if (!reflex.empty()) return reflex.deepest(tie);
  if (!any.empty()) return any.deepest(tie);
  throw GeometryError("pocket without a vertex", k, static_cast<int>(node.start));
}

// One sample's pockets evaluated: absolute concavity and deepest vertices per node.
struct Evaluated {
  std::vector<double> concavity;
  std::vector<std::vector<VertexRef>> deepest;
};

// Fills concavity and deepest vertices of every node, children first.
Evaluated evaluate_sample(const Shape& shape, const std::vector<PocketNode>& nodes, const std::vector<int>& order,
                          const std::vector<PocketNode>& previous, const Evaluated& before) {
  std::vector<std::vector<Child>> children(nodes.size());
  Evaluated out;
  out.concavity.assign(nodes.size(), 0.0);
  out.deepest.resize(nodes.size());
  for (std::size_t j = 0; j < previous.size(); ++j)
    if (previous[j].next >= 0)
      children[previous[j].next].push_back({&previous[j], &before.deepest[j], before.concavity[j]});
  for (int x : order) {
    Deepest d = evaluate(shape, nodes[x], children[x]);
    out.concavity[x] = d.value;
    out.deepest[x] = std::move(d.vertices);
    if (nodes[x].parent >= 0) children[nodes[x].parent].push_back({&nodes[x], &out.deepest[x], out.concavity[x]});
  }
  return out;
}

// Keeps the vertices whose key is within `tie` of the smallest.
template <class Key>
void keep_least(std::vector<VertexRef>& vs, double tie, Key key) {
  double least = kInf;
  for (VertexRef v : vs) least = std::min(least, key(v));
  std::erase_if(vs, [&](VertexRef v) { return key(v) > least + tie; });
}

// The minimum of a pocket with several deepest vertices, chosen so that it
// does not depend on orientation or numbering: the one its containers chose
// (the next sample's first, the sample's own parent second), so that a
// minimum is not born from a tie and then lost to its twin; otherwise the one
// whose foot on the bridge is nearest the bridge's midpoint, then the one
// farthest from P's centroid (both invariant under every isometry; the
// centroid rather than the enclosing circle's centre, which often lies on an
// axis of symmetry of a pixel notch); only a symmetric shape leaves the lower
// VertexRef to decide.
VertexRef choose_minimum(const Shape& shape, const PocketNode& node, std::vector<VertexRef> deepest,
                         const VertexRef* from_next, const VertexRef* from_parent, const Point& centroid) {
  if (deepest.size() == 1) return deepest.front();
  for (const VertexRef* v : {from_next, from_parent})
    if (v && std::binary_search(deepest.begin(), deepest.end(), *v)) return *v;
  const Point a = node.bridge.a;
  const Point b = node.bridge.b;
  const Point mid{(a.x + b.x) / 2, (a.y + b.y) / 2};
  const auto point = [&](VertexRef v) { return shape.polygon.boundary(v.boundary)[v.index]; };
  const double tie = kTieFraction * shape.diameter;
  keep_least(deepest, tie, [&](VertexRef v) { return distance(closest_point_on_segment(point(v), a, b), mid); });
  keep_least(deepest, tie, [&](VertexRef v) { return -distance(point(v), centroid); });
  return deepest.front();
}

// Sets every node's minimum, from the last sample down and, within a sample,
// from the longest pocket down, so that a node's containers are decided first.
void resolve_minima(const Shape& shape, std::vector<std::vector<PocketNode>>& pockets,
                    const std::vector<std::vector<int>>& orders, const std::vector<Evaluated>& evaluated) {
  const Point centroid = area_centroid(shape.polygon);
  for (std::size_t i = pockets.size(); i-- > 0;) {
    std::vector<PocketNode>& nodes = pockets[i];
    for (auto it = orders[i].rbegin(); it != orders[i].rend(); ++it) {
      PocketNode& node = nodes[*it];
      const VertexRef* from_next = node.next >= 0 ? &pockets[i + 1][node.next].minimum : nullptr;
      const VertexRef* from_parent = node.parent >= 0 ? &nodes[node.parent].minimum : nullptr;
      node.minimum = choose_minimum(shape, node, evaluated[i].deepest[*it], from_next, from_parent, centroid);
    }
  }
}

// One pocket minimum's life (Section 4.3); `main` is its deepest pocket at the
// current sample, the one whose containing pocket at the next sample decides
// whether it survives.
struct Record {
  VertexRef vertex;
  double concavity = 0;  // absolute
  double birth = 0;
  double death = kInf;
  int parent = -1;
  int main = -1;
};

class Tracker {
 public:
  explicit Tracker(const Shape& shape) {
    for (std::size_t k = 0; k < shape.polygon.boundary_count(); ++k)
      record_of_.emplace_back(shape.polygon.boundary(k).size(), -1);
  }

  void step(double alpha, const std::vector<PocketNode>& previous, std::vector<PocketNode>& current,
            const std::vector<double>& conc) {
    const auto dying = deaths(alpha, previous, current);
    assign(alpha, current, conc);
    for (const auto& [r, absorber] : dying) {
      const int p = absorber.boundary < 0 ? -1 : record_of_[absorber.boundary][absorber.index];
      records_[r].parent = (p >= 0 && records_[p].death == kInf) ? p : -1;
    }
    choose_main(current, conc);
  }

  [[nodiscard]] const std::vector<Record>& records() const { return records_; }

 private:
  // A minimum survives when the pocket that contains its deepest pocket at the
  // next sample still has it as minimum; otherwise it dies into that pocket's
  // minimum, or with no parent when nothing contains it any more.
  std::vector<std::pair<int, VertexRef>> deaths(double alpha, const std::vector<PocketNode>& previous,
                                                const std::vector<PocketNode>& current) {
    std::vector<std::pair<int, VertexRef>> dying;
    for (std::size_t r = 0; r < records_.size(); ++r) {
      Record& rec = records_[r];
      if (rec.death != kInf) continue;
      const int q = previous[rec.main].next;
      if (q >= 0 && current[q].minimum == rec.vertex) continue;
      rec.death = alpha;
      dying.emplace_back(static_cast<int>(r), q >= 0 ? current[q].minimum : VertexRef{-1, -1});
    }
    return dying;
  }

  // A dead minimum comes back when a pocket has it as minimum again at least
  // as deep as when it died: the two minima of a bottle's chamber can take
  // turns as the deepest, and without this the chamber's chain of pockets
  // would carry no live feature. Shallower, it stays dead (Lemma 4.9).
  void assign(double alpha, std::vector<PocketNode>& current, const std::vector<double>& conc) {
    for (std::size_t j = 0; j < current.size(); ++j) {
      const VertexRef v = current[j].minimum;
      int& r = record_of_[v.boundary][v.index];
      if (r < 0) {
        r = static_cast<int>(records_.size());
        records_.push_back(Record{v, 0, alpha, kInf, -1, -1});
      } else if (records_[r].death < alpha && conc[j] >= records_[r].concavity) {
        records_[r].death = kInf;
        records_[r].parent = -1;
      }
    }
    for (PocketNode& node : current) {
      const int r = record_of_[node.minimum.boundary][node.minimum.index];
      node.feature = records_[r].death == kInf ? r : -1;
    }
  }

  void choose_main(const std::vector<PocketNode>& current, const std::vector<double>& conc) {
    for (Record& rec : records_)
      if (rec.death == kInf) rec.main = -1;
    for (std::size_t j = 0; j < current.size(); ++j) {
      const int f = current[j].feature;
      if (f < 0) continue;
      Record& rec = records_[f];
      const bool deeper = rec.main < 0 || conc[j] > conc[rec.main] ||
                          (conc[j] == conc[rec.main] && current[j].span > current[rec.main].span);
      if (deeper) rec.main = static_cast<int>(j);
    }
    for (Record& rec : records_)
      if (rec.death == kInf) rec.concavity = conc[rec.main];
  }

  std::vector<std::vector<int>> record_of_;
  std::vector<Record> records_;
};

void mark_in_pocket(const Shape& shape, const std::vector<PocketNode>& nodes, std::vector<std::vector<char>>& in_pocket) {
  for (const PocketNode& node : nodes) {
    const int k = node.bridge.pocket.boundary;
    auto& marks = in_pocket[k];
    for_each_pocket_vertex(node, ring_size(shape, k), [&](double, int i, bool strict) {
      if (strict) marks[i] = 1;
    });
  }
}

void check_inputs(const Shape& shape, const std::vector<double>& alphas,
                  const std::vector<std::vector<AlphaBridge>>& bridges) {
  if (alphas.size() != bridges.size())
    throw InputError("pocket_hierarchy: " + std::to_string(alphas.size()) + " alpha samples but " +
                     std::to_string(bridges.size()) + " bridge lists");
  for (std::size_t i = 0; i < alphas.size(); ++i) {
    if (!std::isfinite(alphas[i]) || alphas[i] <= 0) throw InputError("alpha samples must be finite and positive");
    if (i > 0 && alphas[i] <= alphas[i - 1]) throw InputError("alpha samples must be strictly ascending");
  }
  if (!(shape.diameter > 0) || !std::isfinite(shape.diameter))
    throw GeometryError("shape diameter must be positive (normalize() the polygon first)");
}

// Features by concavity descending, ties by vertex; ids remapped everywhere.
void publish(const Shape& shape, const std::vector<Record>& records, PocketHierarchy& out) {
  // Sorted on the published fractions: dividing by D can make two distinct
  // absolute values equal.
  std::vector<double> fraction(records.size());
  for (std::size_t i = 0; i < records.size(); ++i) fraction[i] = records[i].concavity / shape.diameter;
  std::vector<int> order(records.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
  std::sort(order.begin(), order.end(), [&](int l, int r) {
    if (fraction[l] != fraction[r]) return fraction[l] > fraction[r];
    return records[l].vertex < records[r].vertex;
  });
  std::vector<int> id(records.size());
  for (std::size_t i = 0; i < order.size(); ++i) id[order[i]] = static_cast<int>(i);
  auto& features = out.features.minima;
  for (int r : order) {
    const Record& rec = records[r];
    Feature f;
    f.vertex = rec.vertex;
    f.point = shape.polygon.boundary(rec.vertex.boundary)[rec.vertex.index];
    f.concavity = fraction[r];
    f.alpha_birth = rec.birth;
    f.alpha_death = rec.death;
    f.parent = rec.parent < 0 ? -1 : id[rec.parent];
    features.push_back(f);
  }
  for (auto& sample : out.pockets)
    for (PocketNode& node : sample)
      if (node.feature >= 0) node.feature = id[node.feature];
}

}  // namespace

PocketHierarchy pocket_hierarchy(const Shape& shape, const std::vector<double>& alphas,
                                 const std::vector<std::vector<AlphaBridge>>& bridges) {
  check_inputs(shape, alphas, bridges);
  PocketHierarchy out;
  out.features.alphas = alphas;
  for (std::size_t k = 0; k < shape.polygon.boundary_count(); ++k)
    out.features.in_pocket.emplace_back(shape.polygon.boundary(k).size(), 0);
  // Concavities first, over all samples; then the minima, which look ahead to
  // the containing pockets; then the minima's lives.
  const std::vector<PocketNode> none;
  const Evaluated nothing;
  std::vector<std::vector<int>> orders;
  std::vector<Evaluated> evaluated;
  for (std::size_t i = 0; i < alphas.size(); ++i) {
    std::vector<PocketNode> nodes;
    for (const AlphaBridge& b : bridges[i]) {
      PocketNode node;
      if (make_node(shape, b, node)) nodes.push_back(node);
    }
    auto order = by_span(nodes);
    link_within(nodes, order, shape);
    if (i > 0) link_across(out.pockets[i - 1], nodes, order, shape);
    const std::vector<PocketNode>& previous = i > 0 ? out.pockets[i - 1] : none;
    Evaluated e = evaluate_sample(shape, nodes, order, previous, i > 0 ? evaluated.back() : nothing);
    evaluated.push_back(std::move(e));
    out.pockets.push_back(std::move(nodes));
    orders.push_back(std::move(order));
  }
  resolve_minima(shape, out.pockets, orders, evaluated);
  Tracker tracker(shape);
  for (std::size_t i = 0; i < alphas.size(); ++i) {
    std::vector<PocketNode>& nodes = out.pockets[i];
    const std::vector<double>& conc = evaluated[i].concavity;
    tracker.step(alphas[i], i > 0 ? out.pockets[i - 1] : none, nodes, conc);
    mark_in_pocket(shape, nodes, out.features.in_pocket);
    for (std::size_t j = 0; j < nodes.size(); ++j) nodes[j].concavity = conc[j] / shape.diameter;
  }
  publish(shape, tracker.records(), out);
  return out;
}

}  // namespace alphadecomp
