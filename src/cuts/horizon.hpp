// Private to Section 5's fallbacks: which vertices of P a vertex v cannot
// see, from the segments seen so far (cuts/visibility.cpp, the two-diagonal
// fallback in decompose/steiner.cpp).
#pragma once
#include <map>
#include <memory>
#include <memory_resource>
#include <vector>

#include "geometry/edge_index.hpp"
#include "cuts/internal.hpp"

namespace alphadecomp::detail {

// A direction from v with its half-turn class about `ref` (v's outgoing
// edge), so that the counter-clockwise order from ref (exact::ccw_before())
// takes one cross product.
struct Dir {
  IVec d;
  int half = 0;
};
struct Before {
  bool operator()(const Dir& a, const Dir& b) const {
    if (a.half != b.half) return a.half < b.half;
    return cross(a.d, b.d) > 0;
  }
};

// What hides what from a vertex v of P: occluders (segments that do not end
// at v, edges of P or cuts that do not cross them) over the directions they
// span, counter-clockwise around v within its interior angle. A vertex u or
// a box of them is hidden when an occluder over its directions meets every
// segment from v into it: such a segment is no proper diagonal (an edge) or
// meets a cut (an obstacle) away from its ends.
class Horizon {
 public:
  // With open_sides, a box need not be hidden along the two sides of v's
  // interior angle (the directions of its edges): no u there is seen, since
  // the segment vu runs along an edge at v. Otherwise every direction of the
  // closed angle counts.
  explicit Horizon(const Corner& c, bool open_sides = false)
      : apex_(c.apex), ref_{c.out, 0}, in_(dir(c.in)), open_sides_(open_sides), pool_(std::make_unique<std::pmr::unsynchronized_pool_resource>()),
        spans_(before_, pool_.get()) {}

  // The segment ab hides what lies beyond it within the directions it spans.
  void add(const IPoint& a, const IPoint& b) {
    if (a == apex_ || b == apex_ || exact::orient(a, b, apex_) == 0) return;
    IVec s = a - apex_, t = b - apex_;
    if (cross(s, t) < 0) std::swap(s, t);
    const int id = static_cast<int>(occluders_.size());
    occluders_.push_back({a, b});
    for_clipped(dir(s), dir(t), [&](const Dir& lo, const Dir& hi) { cover(lo, hi, id); });
  }

  // Some occluder over u's direction meets the segment from v to u (and is
  // not an edge at u), so u is hidden.
  [[nodiscard]] bool hides(const IPoint& u) const {
    const Dir d = dir(u - apex_);
    auto it = spans_.upper_bound(d);
    if (it == spans_.begin()) return false;
    --it;
    if (before_(it->second.end, d)) return false;
    const Occluder& o = occluders_[static_cast<std::size_t>(it->second.occluder)];
    return !(o.a == u || o.b == u) && exact::segments_meet(apex_, u, o.a, o.b);
  }

  // Every vertex in the box is hidden: each direction of the box inside v's
  // interior angle is spanned by an occluder that lies wholly between v and
  // the box (the box is strictly beyond the occluder's line).
  // The spans looked at so far, by add() and hides(): what the horizon has cost.
  [[nodiscard]] std::size_t steps() const { return steps_; }

  [[nodiscard]] bool hides(const EdgeIndex::Box& b) const {
    if (b.x0 <= apex_.x && apex_.x <= b.x1 && b.y0 <= apex_.y && apex_.y <= b.y1) return false;
    const IPoint corners[4] = {{b.x0, b.y0}, {b.x1, b.y0}, {b.x0, b.y1}, {b.x1, b.y1}};
    // The box subtends less than pi from v: its extreme corners bound it.
    IVec s = corners[0] - apex_, t = s;
    for (const IPoint& c : corners) {
      const IVec d = c - apex_;
      if (cross(d, s) > 0) s = d;
      if (cross(t, d) > 0) t = d;
    }
    bool hidden = true;
    int budget = kBudget;
    for_clipped(dir(s), dir(t), [&](const Dir& lo, const Dir& hi) {
      if (hidden && !(open_sides_ && on_side(lo, hi))) hidden = covered(lo, hi, corners, budget);
    });
    return hidden;
  }

 private:
  struct Span {
    Dir end;
    int occluder;
  };
  struct Occluder {
    IPoint a, b;
  };
  static constexpr int kBudget = 32;  // occluders looked at per box before giving up

  // The wedge from s counter-clockwise to t (narrower than pi) within v's
  // interior angle [ref, in], as one or two closed spans.
  [[nodiscard]] Dir dir(const IVec& d) const { return {d, exact::half_turn_class(ref_.d, d)}; }

  template <class F>
  void for_clipped(const Dir& s, const Dir& t, F&& f) const {
    auto upto_in = [&](const Dir& x) { return before_(in_, x) ? in_ : x; };
    if (!before_(t, s)) {
      if (!before_(in_, s)) f(s, upto_in(t));
      return;
    }
    f(ref_, upto_in(t));  // it wraps through ref
    if (!before_(in_, s)) f(s, in_);
  }

  // [lo, hi] is the one direction of a side of v's interior angle (a box
  // that only touches the angle along an edge at v).
  [[nodiscard]] bool on_side(const Dir& lo, const Dir& hi) const {
    if (lo.half != hi.half || cross(lo.d, hi.d) != 0) return false;
    return lo.half == 0 || (lo.half == in_.half && cross(lo.d, in_.d) == 0);
  }

  // Spans [lo, hi] with occluder id where it has none yet or where id lies
  // in front of the one it has.
  void cover(const Dir& lo, const Dir& hi, int id) {
    Dir cursor = lo;
    auto it = spans_.upper_bound(cursor);
    if (it != spans_.begin() && !before_(std::prev(it)->second.end, cursor)) --it;
    while (before_(cursor, hi)) {
      ++steps_;
      if (it == spans_.end() || before_(hi, it->first)) {
        spans_.emplace(cursor, Span{hi, id});
        return;
      }
      if (before_(cursor, it->first)) {
        spans_.emplace(cursor, Span{it->first, id});
        cursor = it->first;
      }
      const Dir end = it->second.end;
      const Dir top = before_(hi, end) ? hi : end;
      if (!before_(cursor, top) || !in_front(id, it->second.occluder)) {
        if (before_(cursor, end)) cursor = top;
        ++it;
        continue;
      }
      // id takes [cursor, top] over; the old occluder keeps the rest.
      const int old = it->second.occluder;
      if (before_(it->first, cursor)) {
        it->second.end = cursor;
        it = spans_.emplace_hint(std::next(it), cursor, Span{top, id});
      } else {
        it->second = Span{top, id};
      }
      if (before_(top, end)) spans_.emplace_hint(std::next(it), top, Span{end, old});
      cursor = top;
      ++it;
    }
  }

  // Whether edge e lies in front of edge o, seen from v, where their
  // directions overlap (edges of P do not cross).
  [[nodiscard]] bool in_front(int e, int o) const {
    const Occluder& a = occluders_[static_cast<std::size_t>(e)];
    const Occluder& b = occluders_[static_cast<std::size_t>(o)];
    auto on_side = [](i64 side, i64 ref) { return side == 0 || (side > 0) == (ref > 0); };
    const i64 vb = exact::orient(b.a, b.b, apex_);
    const bool a_near = on_side(exact::orient(b.a, b.b, a.a), vb) && on_side(exact::orient(b.a, b.b, a.b), vb);
    const bool a_far = on_side(exact::orient(b.a, b.b, a.a), -vb) && on_side(exact::orient(b.a, b.b, a.b), -vb);
    if (a_near != a_far) return a_near;
    const i64 va = exact::orient(a.a, a.b, apex_);
    return on_side(exact::orient(a.a, a.b, b.a), -va) && on_side(exact::orient(a.a, a.b, b.b), -va);
  }

  bool covered(const Dir& lo, const Dir& hi, const IPoint (&corners)[4], int& budget) const {
    Dir cursor = lo;
    auto it = spans_.upper_bound(cursor);
    if (it == spans_.begin()) return false;
    --it;
    for (;;) {
      ++steps_;
      if (it == spans_.end() || before_(cursor, it->first) || before_(it->second.end, cursor)) return false;
      if (--budget < 0 || !beyond(it->second.occluder, corners)) return false;
      if (!before_(it->second.end, hi)) return true;
      cursor = it->second.end;
      ++it;
    }
  }

  // All four corners lie strictly on the far side of the occluder's line from v.
  bool beyond(int id, const IPoint (&corners)[4]) const {
    const Occluder& o = occluders_[static_cast<std::size_t>(id)];
    const bool left = exact::orient(o.a, o.b, apex_) > 0;
    for (const IPoint& c : corners) {
      const i64 side = exact::orient(o.a, o.b, c);
      if (left ? side >= 0 : side <= 0) return false;
    }
    return true;
  }

  IPoint apex_;
  Dir ref_, in_;
  bool open_sides_;
  Before before_;
  // The spans come and go by the thousand per search: their nodes are pooled.
  std::unique_ptr<std::pmr::unsynchronized_pool_resource> pool_;
  std::pmr::map<Dir, Span, Before> spans_;  // disjoint closed spans by their start
  std::vector<Occluder> occluders_;
  mutable std::size_t steps_ = 0;
};

}  // namespace alphadecomp::detail
