// Shamos-Hoey on the integer grid. The sweep line moves through the points in
// lexicographic (x, then y) order, which turns vertical edges into edges that
// lean infinitesimally and so needs no special case. The status holds the
// edges the line crosses, ordered bottom to top; two edges only ever compare
// while both are active, by the side of the later-starting edge's end points
// against the earlier edge's line, which is exact and consistent as long as no
// two edges have crossed to the left of the line. Every pair that becomes
// adjacent in the status is tested, so the leftmost meeting is always found.
#include "geometry/sweep.hpp"

#include <algorithm>
#include <cstdint>
#include <iterator>
#include <cstddef>
#include <memory>
#include <memory_resource>
#include <new>
#include <set>
#include <type_traits>

#include "geometry/exact.hpp"

namespace alphadecomp::sweep {
namespace {

using exact::i64;
using exact::lex_less;
using exact::orient;

struct Seg {
  IPoint a, b;    // in ring order: vertex index, then index + 1
  IPoint lo, hi;  // in sweep order
  int ring = 0;
  int index = 0;
  int ring_size = 0;
  bool forward = true;  // a == lo
};

// Consecutive edges of one ring share their common vertex; they are a fault
// only when the second turns straight back along the first.
bool folds_back(const Seg& e, const Seg& f) {
  const Seg* first = &e;
  const Seg* second = &f;
  if (!(e.b == f.a)) std::swap(first, second);
  return exact::same_ray(first->b, first->a, second->b);
}

bool consecutive(const Seg& e, const Seg& f) {
  if (e.ring != f.ring) return false;
  const int d = e.index - f.index;  // without a division: this runs for every pair tested
  return d == 1 || d == -1 || d == e.ring_size - 1 || d == 1 - e.ring_size;
}

bool meet(const Seg& e, const Seg& f) {
  return consecutive(e, f) ? folds_back(e, f) : exact::segments_meet(e.a, e.b, f.a, f.b);
}

// Status order: u below v. Both are active, so the later-starting edge's start
// lies within the other's extent in sweep order.
struct Below {
  using is_transparent = void;
  const std::vector<Seg>* segs;

  // Whether t lies above s, for t starting no earlier than s; edges on one
  // line (which overlap, a fault reported elsewhere) are ordered by `tie`.
  static bool under(const Seg& s, const Seg& t, bool tie) {
    i64 o = orient(s.lo, s.hi, t.lo);
    if (o == 0) o = orient(s.lo, s.hi, t.hi);
    return o != 0 ? o > 0 : tie;
  }
  bool operator()(int u, int v) const {
    if (u == v) return false;
    const Seg& s = (*segs)[static_cast<std::size_t>(u)];
    const Seg& t = (*segs)[static_cast<std::size_t>(v)];
    if (!lex_less(t.lo, s.lo)) return under(s, t, u < v);
    return !under(t, s, v < u);
  }
  bool operator()(int u, const IPoint& p) const {
    const Seg& s = (*segs)[static_cast<std::size_t>(u)];
    return orient(s.lo, s.hi, p) > 0;
  }
  bool operator()(const IPoint& p, int u) const {
    const Seg& s = (*segs)[static_cast<std::size_t>(u)];
    return orient(s.lo, s.hi, p) < 0;
  }
};

// An event as two words, in sweep order: the point (x, then y; grid
// coordinates fit 31 bits), then queries first, ends, starts, zero lengths,
// by edge. Sorting these small records is what a sweep costs most.
struct Event {
  std::uint64_t key = 0;
  std::uint64_t order = 0;
  Event(IPoint p, int s, int k)
      : key(static_cast<std::uint64_t>(p.x + (std::int64_t{1} << 31)) << 32 |
            static_cast<std::uint64_t>(p.y + (std::int64_t{1} << 31))),
        order(static_cast<std::uint64_t>((k + 1) % 4) << 32 | static_cast<std::uint32_t>(s)) {}
  [[nodiscard]] IPoint at() const {
    return {static_cast<std::int64_t>(key >> 32) - (std::int64_t{1} << 31),
            static_cast<std::int64_t>(key & 0xffffffffULL) - (std::int64_t{1} << 31)};
  }
  [[nodiscard]] int seg() const { return static_cast<int>(static_cast<std::uint32_t>(order)); }
  // 0 the edge ends here, 1 it starts here, 2 it has zero length, 3 a query point
  [[nodiscard]] int kind() const { return static_cast<int>(((order >> 32) + 3) % 4); }
  bool operator<(const Event& o) const { return key < o.key || (key == o.key && order < o.order); }
};

// The edges of the rings, ring by ring: an edge's id is its place here.
std::vector<Seg> segments(const Rings& rings) {
  std::size_t n = 0;
  for (const IRing* r : rings) n += r->size();
  std::vector<Seg> segs;
  segs.reserve(n);
  for (std::size_t k = 0; k < rings.size(); ++k) {
    const IRing& r = *rings[k];
    const int m = static_cast<int>(r.size());
    for (int i = 0; i < m; ++i) {
      Seg s;
      s.a = r[static_cast<std::size_t>(i)];
      s.b = r[static_cast<std::size_t>(i + 1 == m ? 0 : i + 1)];
      s.forward = !lex_less(s.b, s.a);
      s.lo = s.forward ? s.a : s.b;
      s.hi = s.forward ? s.b : s.a;
      s.ring = static_cast<int>(k);
      s.index = i;
      s.ring_size = m;
      segs.push_back(s);
    }
  }
  return segs;
}

// The status's nodes, all of one size: a free list over blocks that grow,
// a few instructions per node where the general pool takes a hundred.
class Nodes : public std::pmr::memory_resource {
 private:
  void* do_allocate(std::size_t bytes, std::size_t align) override {
    if (bytes > kNode || align > alignof(std::max_align_t)) return upstream()->allocate(bytes, align);
    if (free_ != nullptr) {
      Free* f = free_;
      free_ = f->next;
      return f;
    }
    if (left_ == 0) {
      blocks_.emplace_back(new Slot[kBlock]);
      next_ = blocks_.back().get();
      left_ = kBlock;
    }
    --left_;
    return next_++;
  }
  void do_deallocate(void* p, std::size_t bytes, std::size_t align) override {
    if (bytes > kNode || align > alignof(std::max_align_t)) return upstream()->deallocate(p, bytes, align);
    free_ = new (p) Free{free_};
  }
  bool do_is_equal(const std::pmr::memory_resource& o) const noexcept override { return this == &o; }
  static std::pmr::memory_resource* upstream() { return std::pmr::new_delete_resource(); }

  static constexpr std::size_t kNode = 48;  // a std::set<int> node is 40 bytes
  static constexpr std::size_t kBlock = 1024;
  struct alignas(std::max_align_t) Slot {
    unsigned char bytes[kNode];
  };
  struct Free {
    Free* next;
  };
  std::vector<std::unique_ptr<Slot[]>> blocks_;
  Slot* next_ = nullptr;
  std::size_t left_ = 0;
  Free* free_ = nullptr;
};

// A vertex: the edge that starts there in ring order and the one before it.
struct Corner {
  std::uint64_t key;
  int out, in;
};

class Sweep {
 public:
  explicit Sweep(const Rings& rings, const std::vector<IPoint>& queries = {})
      : segs_(segments(rings)), status_(Below{&segs_}, &pool_) {
    const std::size_t n = segs_.size();
    // The vertices are sorted, not the events: half as many records, and the
    // few events at one point are put in order there.
    std::vector<Corner> corners;
    corners.reserve(n);
    for (std::size_t id = 0; id < n; ++id) {
      const Seg& s = segs_[id];
      const int i = static_cast<int>(id);
      corners.push_back({Event(s.a, 0, 0).key, i, s.index == 0 ? i + s.ring_size - 1 : i - 1});
    }
    std::sort(corners.begin(), corners.end(), [](const Corner& x, const Corner& y) { return x.key < y.key; });
    events_.reserve(2 * n + queries.size());
    for (std::size_t c = 0; c < corners.size();) {
      const std::size_t group = events_.size();
      const IPoint p = segs_[static_cast<std::size_t>(corners[c].out)].a;
      for (const std::uint64_t key = corners[c].key; c < corners.size() && corners[c].key == key; ++c) {
        const Seg& out = segs_[static_cast<std::size_t>(corners[c].out)];
        const Seg& in = segs_[static_cast<std::size_t>(corners[c].in)];
        // A zero-length edge is one event, at its first vertex.
        events_.push_back({p, corners[c].out, out.lo == out.hi ? 2 : out.forward ? 1 : 0});
        if (!(in.lo == in.hi)) events_.push_back({p, corners[c].in, in.forward ? 0 : 1});
      }
      if (events_.size() - group > 2) std::sort(events_.begin() + static_cast<std::ptrdiff_t>(group), events_.end());
      else if (events_.size() - group == 2 && events_.back() < events_[group]) std::swap(events_.back(), events_[group]);
    }
    if (!queries.empty()) {
      std::vector<Event> asked;
      asked.reserve(queries.size());
      for (std::size_t i = 0; i < queries.size(); ++i) asked.push_back({queries[i], static_cast<int>(i), 3});
      if (!std::is_sorted(asked.begin(), asked.end())) std::sort(asked.begin(), asked.end());
      std::vector<Event> all;
      all.reserve(events_.size() + asked.size());
      std::merge(asked.begin(), asked.end(), events_.begin(), events_.end(), std::back_inserter(all));
      events_ = std::move(all);
    }
    where_.resize(segs_.size(), status_.end());
  }

  const std::vector<Seg>& segs() const { return segs_; }

  // Runs the sweep. `found(u, v)` is called for pairs of edges that meet and
  // returns false to stop; with `every_pair`, all edges through each event
  // point are paired up as well. `after(p)` runs once the edges starting at p
  // are in the status, and returns false to stop. `query(i, below)` tells for
  // query point i the edge directly below it, -1 for none, or -2 when the
  // point lies on an edge. `close(u, v)`, when given, is called at every
  // vertex for the edge just below it and the edge just above it that lie
  // within a grid step of it (u an edge at the vertex), and returns
  // false to stop.
  template <class Found, class After, class Query, class Close = std::nullptr_t>
  void run(bool every_pair, Found&& found, After&& after, Query&& query, Close&& close = nullptr) {
    auto test = [&](int u, int v) {
      return !meet(segs_[static_cast<std::size_t>(u)], segs_[static_cast<std::size_t>(v)]) || found(u, v);
    };
    std::vector<int> through;
    for (std::size_t e = 0; e < events_.size();) {
      const IPoint p = events_[e].at();
      const std::uint64_t here = events_[e].key;
      std::size_t end = e;
      int ends = 0;  // edge end points here: two per vertex of a ring
      while (end < events_.size() && events_[end].key == here) ends += events_[end++].kind() != 3 ? 1 : 0;
      const bool vertex = ends > 0;
      // Two vertices at one point: when the edges of one end here and those
      // of the other start here, the edges are never neighbours in the
      // status, so the coincidence is caught here.
      if (!every_pair && ends > 2 && !found(events_[end - 1].seg(), events_[end - 2].seg())) return;
      for (std::size_t i = e; i < end && events_[i].kind() == 3; ++i) {
        const auto it = status_.lower_bound(p);
        int below = -2;
        if (!vertex && (it == status_.end() || orient(segs_[static_cast<std::size_t>(*it)].lo,
                                                      segs_[static_cast<std::size_t>(*it)].hi, p) != 0))
          below = it == status_.begin() ? -1 : *std::prev(it);
        query(events_[i].seg(), below);
      }
      if (every_pair) {
        through.clear();
        for (auto it = status_.lower_bound(p); it != status_.end(); ++it) {
          const Seg& s = segs_[static_cast<std::size_t>(*it)];
          if (orient(s.lo, s.hi, p) != 0) break;
          through.push_back(*it);
        }
        for (std::size_t i = e; i < end; ++i)
          if (events_[i].kind() == 1 || events_[i].kind() == 2) through.push_back(events_[i].seg());
        for (std::size_t i = 0; i < through.size(); ++i)
          for (std::size_t j = i + 1; j < through.size(); ++j)
            if (!test(through[i], through[j])) return;
      }
      for (std::size_t i = e; i < end; ++i) {
        const Event& ev = events_[i];
        if (ev.kind() != 0) continue;
        const auto it = where_[static_cast<std::size_t>(ev.seg())];
        const auto next = std::next(it);
        const bool has_prev = it != status_.begin();
        const auto prev = has_prev ? std::prev(it) : status_.end();
        status_.erase(it);
        if (has_prev && next != status_.end() && !test(*prev, *next)) return;
      }
      for (std::size_t i = e; i < end; ++i) {
        const Event& ev = events_[i];
        if (ev.kind() != 1) continue;
        const int seg = ev.seg();
        const auto it = status_.insert(seg).first;
        where_[static_cast<std::size_t>(seg)] = it;
        if (it != status_.begin() && !test(*std::prev(it), seg)) return;
        if (const auto next = std::next(it); next != status_.end() && !test(seg, *next)) return;
      }
      if constexpr (!std::is_same_v<std::decay_t<Close>, std::nullptr_t>) {
        if (vertex && !close_neighbours(p, events_[end - 1].seg(), close)) return;
      }
      if (!after(p)) return;
      e = end;
    }
  }

  // The edges just below and just above vertex p (edges through p aside),
  // each if it lies within a grid step of p. While no edges meet, an edge
  // within d of p whose slope is at most 1 in magnitude lies within sqrt(2) d
  // of p straight above or below it, and so does the neighbour on that side:
  // one sweep in this frame and one with x and y swapped find every vertex
  // within half a step of an edge. (The vertical through p
  // meets such an edge inside it: a foot beyond an end point would put that
  // grid point within 2d < 1 of p.)
  template <class Close>
  bool close_neighbours(const IPoint& p, int own, Close& close) {
    auto it = status_.lower_bound(p);
    auto near = [&](int u) {
      const Seg& s = segs_[static_cast<std::size_t>(u)];
      return exact::within_a_step(s.lo, s.hi, p);
    };
    if (it != status_.begin() && near(*std::prev(it)) && !close(own, *std::prev(it))) return false;
    while (it != status_.end() && orient(segs_[static_cast<std::size_t>(*it)].lo, segs_[static_cast<std::size_t>(*it)].hi, p) == 0) ++it;
    return it == status_.end() || !near(*it) || close(own, *it);
  }

  // The edge directly below the lower of two edges in the status, or -1.
  int below(int u, int v) const {
    const auto lower = Below{&segs_}(u, v) ? where_[static_cast<std::size_t>(u)] : where_[static_cast<std::size_t>(v)];
    return lower == status_.begin() ? -1 : *std::prev(lower);
  }

 private:
  using Status = std::pmr::set<int, Below>;
  std::vector<Seg> segs_;
  std::vector<Event> events_;
  // Every edge comes in and goes out of the status once: its nodes are pooled.
  Nodes pool_;
  Status status_;
  std::vector<Status::const_iterator> where_;
};

EdgeRef ref(const Seg& s) { return {s.ring, s.index}; }

bool ref_less(const EdgeRef& a, const EdgeRef& b) {
  return a.boundary < b.boundary || (a.boundary == b.boundary && a.index < b.index);
}

}  // namespace

Rings rings_of(const IPolygon& p) {
  Rings r{&p.outer};
  for (const IRing& h : p.holes) r.push_back(&h);
  return r;
}

std::vector<std::pair<EdgeRef, EdgeRef>> meeting_edges(const Rings& rings, std::size_t max_report) {
  using Pair = std::pair<EdgeRef, EdgeRef>;
  auto less = [](const Pair& x, const Pair& y) {
    return ref_less(x.first, y.first) || (!ref_less(y.first, x.first) && ref_less(x.second, y.second));
  };
  auto same = [&](const Pair& x, const Pair& y) { return !less(x, y) && !less(y, x); };
  // A pair can be found twice (as neighbours and at a shared point).
  auto unique = [&](std::vector<Pair>& v) {
    std::sort(v.begin(), v.end(), less);
    v.erase(std::unique(v.begin(), v.end(), same), v.end());
  };
  std::vector<Pair> out;
  if (max_report == 0) return out;
  Sweep sweep(rings);
  const auto& segs = sweep.segs();
  sweep.run(
      true,
      [&](int u, int v) {
        EdgeRef r1 = ref(segs[static_cast<std::size_t>(u)]), r2 = ref(segs[static_cast<std::size_t>(v)]);
        if (ref_less(r2, r1)) std::swap(r1, r2);
        out.emplace_back(r1, r2);
        return true;
      },
      [&](const IPoint&) {
        if (out.size() < 2 * max_report) return true;
        unique(out);
        return out.size() < max_report;
      },
      [](int, int) {});
  unique(out);
  if (out.size() > max_report) out.resize(max_report);
  return out;
}

namespace {

// The rings with x and y swapped, the second frame of the clearance test.
// Edges keep their EdgeRefs.
std::vector<IRing> swapped(const Rings& rings) {
  std::vector<IRing> out(rings.size());
  for (std::size_t k = 0; k < rings.size(); ++k) {
    out[k].reserve(rings[k]->size());
    for (const IPoint& q : *rings[k]) out[k].push_back({q.y, q.x});
  }
  return out;
}

Rings pointers(const std::vector<IRing>& rings) {
  Rings out;
  out.reserve(rings.size());
  for (const IRing& r : rings) out.push_back(&r);
  return out;
}

}  // namespace

std::vector<std::pair<EdgeRef, EdgeRef>> close_pairs(const Rings& rings, std::size_t max_report) {
  std::vector<std::pair<EdgeRef, EdgeRef>> out;
  if (max_report == 0) return out;
  const std::vector<IRing> other = swapped(rings);
  for (const Rings& frame : {rings, pointers(other)}) {
    Sweep sweep(frame);
    const auto& segs = sweep.segs();
    sweep.run(
        false, [](int, int) { return true; }, [](const IPoint&) { return true; }, [](int, int) {},
        [&](int u, int v) {
          EdgeRef r1 = ref(segs[static_cast<std::size_t>(u)]), r2 = ref(segs[static_cast<std::size_t>(v)]);
          if (ref_less(r2, r1)) std::swap(r1, r2);
          out.emplace_back(r1, r2);
          return out.size() < 2 * max_report;
        });
  }
  auto less = [](const auto& x, const auto& y) {
    return ref_less(x.first, y.first) || (!ref_less(y.first, x.first) && ref_less(x.second, y.second));
  };
  std::sort(out.begin(), out.end(), less);
  out.erase(std::unique(out.begin(), out.end(), [&](const auto& x, const auto& y) { return !less(x, y) && !less(y, x); }),
            out.end());
  if (out.size() > max_report) out.resize(max_report);
  return out;
}

namespace {

// The nesting test of is_simple_and_nested(), run alongside a sweep: each
// hole's first vertex in sweep order, where both its edges start, must lie
// inside the outer ring and outside every other hole.
class Nesting {
 public:
  explicit Nesting(const Rings& rings) : ccw_(rings.size()) {
    int base = 0;  // edge ids count the edges ring by ring
    for (std::size_t k = 0; k < rings.size(); ++k) {
      const IRing& r = *rings[k];
      const int m = static_cast<int>(r.size());
      if (m < 3) valid_ = false;
      if (m == 0) continue;
      const auto a = exact::twice_area(r);
      if (a == 0) valid_ = false;
      ccw_[k] = a > 0;
      const int i = static_cast<int>(std::min_element(r.begin(), r.end(), lex_less) - r.begin());
      if (k > 0) starts_.push_back({r[static_cast<std::size_t>(i)], base + i, base + (i + m - 1) % m});
      base += m;
    }
    std::sort(starts_.begin(), starts_.end(), [](const Start& x, const Start& y) {
      return lex_less(x.at, y.at) || (x.at == y.at && x.from < y.from);
    });
  }
  // Every ring has three vertices and nonzero area.
  [[nodiscard]] bool valid() const { return valid_; }
  [[nodiscard]] static bool no_zero_length(const Sweep& sweep) {
    return std::none_of(sweep.segs().begin(), sweep.segs().end(), [](const Seg& s) { return s.lo == s.hi; });
  }
  // Once the edges starting at `at` are in the status: false when a hole
  // starting there is not inside the outer ring and outside every other
  // hole, that is, not directly above an edge of the outer ring with its
  // interior above, or of another hole with that hole's interior below.
  bool check(const Sweep& sweep, const IPoint& at) {
    for (; next_ < starts_.size() && !lex_less(at, starts_[next_].at); ++next_) {
      const int below = sweep.below(starts_[next_].from, starts_[next_].into);
      if (below < 0) return nested_ = false;
      const Seg& s = sweep.segs()[static_cast<std::size_t>(below)];
      const bool interior_above = s.forward == ccw_[static_cast<std::size_t>(s.ring)];
      if ((s.ring == 0) != interior_above) return nested_ = false;
    }
    return nested_;
  }

 private:
  struct Start {
    IPoint at;
    int from, into;
  };
  std::vector<bool> ccw_;
  std::vector<Start> starts_;
  std::size_t next_ = 0;
  bool valid_ = true;
  bool nested_ = true;
};

}  // namespace

Contacts contacts(const Rings& rings) {
  using Pair = std::pair<EdgeRef, EdgeRef>;
  auto less = [](const Pair& x, const Pair& y) {
    return ref_less(x.first, y.first) || (!ref_less(y.first, x.first) && ref_less(x.second, y.second));
  };
  auto unique = [&](std::vector<Pair>& v) {
    std::sort(v.begin(), v.end(), less);
    v.erase(std::unique(v.begin(), v.end(), [&](const Pair& x, const Pair& y) { return !less(x, y) && !less(y, x); }),
            v.end());
  };
  Contacts out;
  const std::vector<IRing> other = swapped(rings);
  bool first = true;
  Nesting nesting(rings);
  for (const Rings& frame : {rings, pointers(other)}) {
    Sweep sweep(frame);
    const auto& segs = sweep.segs();
    if (first) out.nested = nesting.valid() && Nesting::no_zero_length(sweep);
    auto pair_of = [&](int u, int v) {
      EdgeRef r1 = ref(segs[static_cast<std::size_t>(u)]), r2 = ref(segs[static_cast<std::size_t>(v)]);
      if (ref_less(r2, r1)) std::swap(r1, r2);
      return Pair{r1, r2};
    };
    sweep.run(
        first,
        [&](int u, int v) {
          if (first) out.meeting.push_back(pair_of(u, v));
          return true;
        },
        [&](const IPoint& at) {
          if (first && out.nested) out.nested = nesting.check(sweep, at);
          return true;
        },
        [](int, int) {},
        [&](int u, int v) {
          out.close.push_back(pair_of(u, v));
          return true;
        });
    first = false;
  }
  unique(out.meeting);
  unique(out.close);
  return out;
}

namespace {

// Whether every edge is horizontal or vertical (a tracing along pixel
// edges): then no vertex lies within a step of an edge without touching it,
// for its distance from one is a whole number of steps.
bool axis_parallel(const Rings& rings) {
  for (const IRing* r : rings)
    for (std::size_t i = 0, n = r->size(); i < n; ++i) {
      const IPoint& a = (*r)[i];
      const IPoint& b = (*r)[i + 1 == n ? 0 : i + 1];
      if (a.x != b.x && a.y != b.y) return false;
    }
  return true;
}

// The checks of is_simple_and_nested() in the polygon's own frame: every
// ring has three vertices and nonzero area, no edge has zero length, no two
// edges meet, no vertex lies within a step of the edges just below and above
// it (with `clearance`), and every hole lies inside the outer ring and
// outside every other hole.
bool simple_and_nested_in_frame(const Rings& rings, bool clearance) {
  Nesting nesting(rings);
  if (!nesting.valid()) return false;
  Sweep sweep(rings);
  if (!nesting.no_zero_length(sweep)) return false;
  bool simple = true;
  auto nested = [&](const IPoint& at) { return simple = nesting.check(sweep, at); };
  auto fault = [&](int, int) { return simple = false; };
  if (clearance) sweep.run(false, fault, nested, [](int, int) {}, fault);
  else sweep.run(false, fault, nested, [](int, int) {});
  return simple;
}

}  // namespace

bool is_simple_and_nested(const IPolygon& p) {
  const Rings rings = rings_of(p);
  const bool axis = axis_parallel(rings);
  if (!simple_and_nested_in_frame(rings, !axis)) return false;
  if (axis) return true;
  // The clearance in the other frame (no edges meet, so only that is left).
  bool simple = true;
  const std::vector<IRing> other = swapped(rings);
  Sweep(pointers(other))
      .run(
          false, [&](int, int) { return simple = false; }, [](const IPoint&) { return true; }, [](int, int) {},
          [&](int, int) { return simple = false; });
  return simple;
}

std::vector<Location> locate(const Rings& rings, const std::vector<IPoint>& queries, bool uncrossed) {
  std::vector<bool> ccw(rings.size());
  for (std::size_t k = 0; k < rings.size(); ++k) ccw[k] = exact::twice_area(*rings[k]) > 0;
  std::vector<Location> out(queries.size());
  auto answer = [&](const std::vector<Seg>& segs, int i, int below) {
    Location& l = out[static_cast<std::size_t>(i)];
    l.on_boundary = below == -2;
    if (below < 0) return;
    const Seg& s = segs[static_cast<std::size_t>(below)];
    l.ring = s.ring;
    l.inside = s.forward == ccw[static_cast<std::size_t>(s.ring)];
  };
  constexpr std::size_t kFewQueries = 32;  // about what one sweep costs
  if (uncrossed && queries.size() <= kFewQueries) {
    // While no edges cross, the status order is the same at every point
    // where two edges are both active: what the sweep's status holds
    // directly below a point is, of the edges active there and below it, the
    // highest in that order, and the point is on the boundary when it is a
    // vertex or on an active edge.
    const std::vector<Seg> segs = segments(rings);
    const Below order{&segs};
    for (std::size_t i = 0; i < queries.size(); ++i) {
      const IPoint& q = queries[i];
      int below = -1;
      for (std::size_t u = 0; u < segs.size(); ++u) {
        const Seg& s = segs[u];
        if (s.lo == q || s.hi == q) {
          below = -2;
          break;
        }
        if (!lex_less(s.lo, q) || !lex_less(q, s.hi)) continue;
        const i64 o = orient(s.lo, s.hi, q);
        if (o == 0) {
          below = -2;
          break;
        }
        if (o > 0 && (below < 0 || order(below, static_cast<int>(u)))) below = static_cast<int>(u);
      }
      answer(segs, static_cast<int>(i), below);
    }
    return out;
  }
  Sweep sweep(rings, queries);
  const auto& segs = sweep.segs();
  sweep.run(
      false, [](int, int) { return true; }, [](const IPoint&) { return true; },
      [&](int i, int below) { answer(segs, i, below); });
  return out;
}

}  // namespace alphadecomp::sweep
