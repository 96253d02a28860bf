#include <polyclipping/clipper.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "alphadecomp/demo.hpp"
#include "alphadecomp/draw.hpp"
#include "alphadecomp/errors.hpp"
#include "alphadecomp/geometry.hpp"
#include "render/html.hpp"

namespace alphadecomp {

namespace {

constexpr double kPi = std::numbers::pi;

void orient(Ring& r, bool ccw) {
  if ((signed_area(r) > 0) != ccw) std::reverse(r.begin(), r.end());
}

// Samples the ellipse counter-clockwise, starting at angle `phase`.
Ring ellipse(Point c, double rx, double ry, int n, double rotation = 0, double phase = 0) {
  Ring r;
  const double cr = std::cos(rotation);
  const double sr = std::sin(rotation);
  for (int i = 0; i < n; ++i) {
    const double t = phase + 2 * kPi * i / n;
    const double x = rx * std::cos(t);
    const double y = ry * std::sin(t);
    r.push_back({c.x + cr * x - sr * y, c.y + sr * x + cr * y});
  }
  return r;
}

Ring circle(Point c, double radius, int n) { return ellipse(c, radius, radius, n); }

// A segment thickened by `radius` with round ends, counter-clockwise.
Ring capsule(Point a, Point b, double radius, int per_cap = 16) {
  const double heading = std::atan2(b.y - a.y, b.x - a.x);
  Ring r;
  // Cap around b from heading - pi/2 to heading + pi/2, then around a.
  for (int i = 0; i <= per_cap; ++i) {
    const double t = heading - kPi / 2 + kPi * i / per_cap;
    r.push_back({b.x + radius * std::cos(t), b.y + radius * std::sin(t)});
  }
  for (int i = 0; i <= per_cap; ++i) {
    const double t = heading + kPi / 2 + kPi * i / per_cap;
    r.push_back({a.x + radius * std::cos(t), a.y + radius * std::sin(t)});
  }
  return r;
}

Ring rectangle(double x0, double y0, double x1, double y1) { return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}; }

// Clipper works on integers; thousandths of a unit are far finer than any feature here.
constexpr double kClipperScale = 1000.0;

ClipperLib::Path to_clipper(const Ring& r) {
  ClipperLib::Path p;
  for (const Point& q : r)
    p.push_back({static_cast<ClipperLib::cInt>(std::llround(q.x * kClipperScale)),
                 static_cast<ClipperLib::cInt>(std::llround(q.y * kClipperScale))});
  return p;
}

Ring from_clipper(const ClipperLib::Path& p) {
  Ring r;
  for (const auto& q : p) r.push_back({static_cast<double>(q.X) / kClipperScale, static_cast<double>(q.Y) / kClipperScale});
  return r;
}

// Union of counter-clockwise primitives. The largest result ring is the outer
// boundary; the others (if the primitives enclose any gaps) become holes.
Polygon union_of(const std::vector<Ring>& parts) {
  ClipperLib::Paths in;
  for (const Ring& r : parts) in.push_back(to_clipper(r));
  ClipperLib::Clipper clipper;
  clipper.AddPaths(in, ClipperLib::ptSubject, true);
  ClipperLib::Paths out;
  clipper.Execute(ClipperLib::ctUnion, out, ClipperLib::pftNonZero, ClipperLib::pftNonZero);
  ClipperLib::CleanPolygons(out);
  std::sort(out.begin(), out.end(), [](const ClipperLib::Path& a, const ClipperLib::Path& b) {
    return std::abs(ClipperLib::Area(a)) > std::abs(ClipperLib::Area(b));
  });
  Polygon poly;
  for (std::size_t i = 0; i < out.size(); ++i) {
    if (out[i].size() < 3) continue;
    Ring r = from_clipper(out[i]);
    if (poly.outer.empty()) {
      orient(r, true);
      poly.outer = std::move(r);
    } else {
      orient(r, false);
      poly.holes.push_back(std::move(r));
    }
  }
  return poly;
}

Polygon simple(Ring outer, std::vector<Ring> holes = {}) {
  Polygon p;
  orient(outer, true);
  p.outer = std::move(outer);
  for (Ring& h : holes) {
    orient(h, false);
    p.holes.push_back(std::move(h));
  }
  return p;
}

// Fig. 1(a): two arms meeting at one reflex corner, ambiguous between the two
// cuts from that corner.
Polygon elbow() { return simple({{0, 0}, {100, 0}, {100, 40}, {40, 40}, {40, 100}, {0, 100}}); }

Polygon ring() { return simple(circle({50, 50}, 50, 64), {circle({54, 52}, 24, 40)}); }

// Like Fig. 1(d) and the chicken with holes: one hole large enough to matter
// and smaller ones that are topological noise.
Polygon holes() {
  return simple({{0, 0}, {100, 0}, {100, 45}, {45, 45}, {45, 100}, {0, 100}},
                {circle({22, 22}, 12, 24),
                 rectangle(62, 15, 76, 29),
                 rectangle(15, 66, 28, 80),
                 {{84, 32}, {90, 32}, {87, 37}}});
}

// Teeth of different heights, so their pockets differ in depth.
Polygon comb() {
  const double heights[] = {80, 68, 88, 58, 76, 84};
  const double tooth = 8;
  const double gap = 8;
  const double base = 20;
  const int n = 6;
  const double right = n * tooth + (n - 1) * gap;
  Ring r = {{0, 0}, {right, 0}};
  for (int i = n - 1; i >= 0; --i) {
    const double x0 = i * (tooth + gap);
    r.push_back({x0 + tooth, heights[i]});
    r.push_back({x0, heights[i]});
    if (i > 0) {
      r.push_back({x0, base});
      r.push_back({x0 - gap, base});
    }
  }
  return simple(std::move(r));
}

Polygon star() {
  Ring r;
  const int points = 8;
  for (int i = 0; i < 2 * points; ++i) {
    const double t = kPi / 2 + kPi * i / points;
    const double rad = (i % 2 == 0) ? 50 : 20;
    r.push_back({50 + rad * std::cos(t), 50 + rad * std::sin(t)});
  }
  return simple(std::move(r));
}

// A four-legged animal facing right: body, neck, head with snout and ear,
// four legs and a tail, as the union of sampled ellipses and capsules.
Polygon animal() {
  std::vector<Ring> parts = {
      ellipse({50, 50}, 28, 12, 120),                // body
      capsule({72, 54}, {85, 68}, 6.5),              // neck
      ellipse({89, 71}, 9, 7, 72, 0.15),             // head
      ellipse({98, 67}, 5.5, 3.8, 48),               // snout
      capsule({86, 76}, {83.5, 84}, 2.4, 8),         // ear
      capsule({70, 44}, {73, 10}, 4),                // front legs
      capsule({58, 44}, {56, 10}, 4),
      capsule({38, 44}, {40, 10}, 4.5),              // hind legs
      capsule({26, 46}, {22, 11}, 4),
      capsule({24, 55}, {9, 68}, 2.5, 8),            // tail
  };
  return union_of(parts);
}

// A thick Archimedean strip, r = a + b*theta, winding 1.75 times; successive
// turns are 2*pi*b apart, well over the strip width, so it never touches itself.
Polygon spiral() {
  const double a = 6;
  const double b = 4;
  const double half_width = 5;
  const double turns = 1.75;
  const int n = 140;
  Ring outer_side;
  Ring inner_side;
  for (int i = 0; i <= n; ++i) {
    const double t = 2 * kPi * turns * i / n;
    const double r = a + b * t;
    outer_side.push_back({50 + (r + half_width) * std::cos(t), 50 + (r + half_width) * std::sin(t)});
    inner_side.push_back({50 + (r - half_width) * std::cos(t), 50 + (r - half_width) * std::sin(t)});
  }
  Ring r(outer_side.begin(), outer_side.end());
  r.insert(r.end(), inner_side.rbegin(), inner_side.rend());
  return simple(std::move(r));
}

// A block with a bottle-shaped pocket: a narrow neck opens at the top edge
// into a wide elliptical chamber.
Polygon bottle() {
  const Point c{50, 42};
  const double rx = 32;
  const double ry = 28;
  const double neck_half = 5;
  const double t_right = std::acos(neck_half / rx);
  const double t_left = kPi - t_right;
  Ring r = {{0, 0}, {100, 0}, {100, 100}, {c.x + neck_half, 100}};
  // Clockwise around the chamber (the solid stays on the left), from the
  // neck's right wall to its left wall.
  const int n = 60;
  const double sweep = 2 * kPi - (t_left - t_right);
  for (int i = 0; i <= n; ++i) {
    const double t = t_right - sweep * i / n;
    r.push_back({c.x + rx * std::cos(t), c.y + ry * std::sin(t)});
  }
  r.push_back({c.x - neck_half, 100});
  r.push_back({0, 100});
  return simple(std::move(r));
}

Polygon convex() { return simple(ellipse({50, 50}, 50, 30, 18, 0.35)); }

Polygon plus() {
  return simple({{35, 0}, {65, 0}, {65, 35}, {100, 35}, {100, 65}, {65, 65},
                 {65, 100}, {35, 100}, {35, 65}, {0, 65}, {0, 35}, {35, 35}});
}

Polygon dumbbell() {
  return union_of({circle({22, 50}, 22, 48), circle({118, 50}, 22, 48), rectangle(36, 43, 104, 57)});
}

std::string counts(const Polygon& p) {
  return std::to_string(p.vertex_count()) + " vertices, " + std::to_string(p.holes.size()) + " holes, " +
         std::to_string(reflex_vertex_count(p)) + " reflex vertices";
}

}  // namespace

std::vector<DemoShape> demo_shapes() {
  return {
      {"elbow", "An L with one reflex vertex: the ambiguous elbow of the paper's Fig. 1(a).", elbow()},
      {"ring", "A disc with one off-centre hole.", ring()},
      {"holes", "An elbow with one significant hole and three small ones, like Fig. 1(d).", holes()},
      {"comb", "Six teeth of different heights: five pockets of different depths.", comb()},
      {"star", "An eight-pointed star: eight equal pockets.", star()},
      {"animal", "A four-legged animal with head, ear and tail, from unions of ellipses and capsules.", animal()},
      {"spiral", "A thick spiral strip winding 1.75 times: one long, deep pocket.", spiral()},
      {"bottle", "A block with a bottle-shaped pocket: a wide chamber behind a narrow neck.", bottle()},
      {"convex", "A convex polygon: nothing to decompose.", convex()},
      {"plus", "A plus sign: four reflex corners around a central square.", plus()},
      {"dumbbell", "Two discs joined by a narrow bar.", dumbbell()},
  };
}

std::vector<std::string> demo_shape_names() {
  std::vector<std::string> names;
  for (const DemoShape& s : demo_shapes()) names.push_back(s.name);
  return names;
}

DemoShape demo_shape(const std::string& name) {
  std::string known;
  for (DemoShape& s : demo_shapes()) {
    if (s.name == name) return s;
    known += (known.empty() ? "" : ", ") + s.name;
  }
  throw InputError("unknown demo shape '" + name + "' (known: " + known + ")");
}

std::string demo_shapes_page() {
  std::vector<Tile> tiles;
  for (const DemoShape& s : demo_shapes()) {
    const std::string group = s.polygon.holes.empty() ? "Without holes" : "With holes";
    tiles.push_back({s.name, polygon_svg(s.polygon, 260, s.name), s.description + "\n" + counts(s.polygon), group, ""});
  }
  return gallery_page("alphadecomp demo shapes", tiles,
                      "The built-in sample shapes, drawn as given (before normalisation).");
}

}  // namespace alphadecomp
