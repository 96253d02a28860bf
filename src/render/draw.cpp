#include "alphadecomp/draw.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "render/svg.hpp"

namespace alphadecomp {
namespace {

SvgStyle fill_style(const std::string& fill, const std::string& stroke, double width, double fill_opacity = 1) {
  SvgStyle s;
  s.fill = fill;
  s.stroke = stroke;
  s.stroke_width = width;
  s.fill_opacity = fill_opacity;
  return s;
}

SvgStyle line_style(const std::string& stroke, double width, const std::string& dash = "") {
  SvgStyle s;
  s.stroke = stroke;
  s.stroke_width = width;
  s.dash = dash;
  return s;
}

// Dots sized by concavity: 8% of the concavity depth, so that deep minima
// stand out as in Fig. 2 without covering the parts they separate.
double dot_radius(const Shape& shape, const Feature& f) { return 0.08 * f.concavity * shape.diameter; }

// One piece of the picture: a shape and the minima found on it.
struct Drawn {
  const Shape* shape;
  const FeatureSet* features;
};

// The polygons and every dot, so that no dot is clipped at the edge.
SvgBounds bounds_with_minima(const std::vector<Drawn>& pieces) {
  SvgBounds b;
  for (const Drawn& d : pieces) {
    b.extend(d.shape->polygon);
    for (const Feature& f : d.features->minima) b.extend(Circle{f.point, dot_radius(*d.shape, f)});
  }
  return b;
}

void draw_minima(SvgCanvas& canvas, const std::vector<Drawn>& pieces, double tau) {
  std::vector<Point> strong, weak;
  std::vector<double> strong_r, weak_r;
  const double floor = 1.5 / canvas.scale();  // visible at any size
  for (const Drawn& d : pieces) {
    for (const Feature& f : d.features->minima) {
      const double r = std::max(floor, dot_radius(*d.shape, f));
      (f.concavity > tau ? strong : weak).push_back(f.point);
      (f.concavity > tau ? strong_r : weak_r).push_back(r);
    }
  }
  canvas.layer("minima");
  if (!weak.empty()) canvas.points(weak, weak_r, fill_style("none", "#c62828", 1));
  if (!strong.empty()) canvas.points(strong, strong_r, fill_style("#e53935", "#8e0000", 1, 0.8));
}

std::string label(const char* fmt, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, v);
  return buf;
}

}  // namespace

namespace {
std::string draw_bridges(const std::vector<const Shape*>& shapes, const std::vector<const std::vector<AlphaBridge>*>& found,
                         double alpha, double width_px) {
  SvgBounds bounds;
  for (std::size_t k = 0; k < shapes.size(); ++k) {
    const double r = alpha * shapes[k]->diameter / 2;
    bounds.extend(shapes[k]->polygon);
    for (const AlphaBridge& b : *found[k]) bounds.extend(Circle{b.center, r});
  }
  SvgCanvas canvas(bounds, width_px);
  canvas.set_title("alpha-bridges at alpha = " + label("%g", alpha));
  canvas.layer("polygon");
  for (const Shape* shape : shapes) canvas.polygon(shape->polygon, fill_style("#dfe7f2", "#34495e", 1));
  // The alpha-convolution of P, to the extent it is drawn here: the curve at
  // distance r outside P, whose self-intersections are the bridge centres.
  canvas.layer("convolution");
  SvgStyle conv = line_style("#7f8c8d", 0.8, "3 2");
  for (const Shape* shape : shapes) {
    const double r = alpha * shape->diameter / 2;
    for (std::size_t k = 0; k < shape->polygon.boundary_count(); ++k) {
      const Ring& ring = shape->polygon.boundary(k);
      const std::size_t n = ring.size();
      for (std::size_t i = 0; i < n; ++i) {
        const Point p = ring[i];
        const Point q = ring[(i + 1) % n];
        const double len = distance(p, q);
        // The interior lies to the left, so the outward normal is on the right.
        const Point nrm{(q.y - p.y) / len * r, -(q.x - p.x) / len * r};
        canvas.segments({{{p.x + nrm.x, p.y + nrm.y}, {q.x + nrm.x, q.y + nrm.y}}}, conv);
        const Point o = ring[(i + n - 1) % n];
        const double a_in = std::atan2(-(p.x - o.x), (p.y - o.y));
        double a_out = std::atan2(-(q.x - p.x), (q.y - p.y));
        if (orient(o, p, q) > 0) {  // convex vertex: the arc turns counter-clockwise
          while (a_out < a_in) a_out += 2 * M_PI;
        } else {
          while (a_out > a_in) a_out -= 2 * M_PI;
        }
        canvas.arc(p, r, a_in, a_out, conv);
      }
    }
  }
  std::vector<Circle> circles;
  std::vector<Point> centres;
  std::vector<std::pair<Point, Point>> segs;
  for (std::size_t k = 0; k < shapes.size(); ++k) {
    const double r = alpha * shapes[k]->diameter / 2;
    for (const AlphaBridge& b : *found[k]) {
      circles.push_back({b.center, r});
      centres.push_back(b.center);
      segs.emplace_back(b.a, b.b);
    }
  }
  canvas.layer("circles");
  canvas.circles(circles, fill_style("none", "#2e86c1", 0.8));
  canvas.layer("centres");
  canvas.markers(centres, 2.5, fill_style("#5dade2", "#1b4f72", 0.8));
  canvas.layer("bridges");
  canvas.segments(segs, line_style("#c0392b", 2));
  return canvas.str();
}

std::string draw_features(const std::vector<Drawn>& pieces, double tau, double width_px) {
  const FeatureSet& first = *pieces.front().features;
  SvgCanvas canvas(bounds_with_minima(pieces), width_px);
  canvas.set_title("pocket minima over alpha in [" + label("%g", first.alphas.front()) + ", " +
                   label("%g", first.alphas.back()) + "]");
  canvas.layer("polygon");
  for (const Drawn& d : pieces) canvas.polygon(d.shape->polygon, fill_style("#e8e8e8", "#333", 1));
  draw_minima(canvas, pieces, tau);
  return canvas.str();
}

std::string draw_decomposition(const std::vector<Drawn>& pieces, const std::vector<const Decomposition*>& ds,
                               double tau, double width_px) {
  SvgCanvas canvas(bounds_with_minima(pieces), width_px);
  std::vector<Polygon> components;
  std::vector<std::pair<Point, Point>> segs;
  for (const Decomposition* d : ds) {
    components.insert(components.end(), d->components.begin(), d->components.end());
    for (const Cut& c : d->cuts) segs.emplace_back(c.a, c.b);
  }
  canvas.set_title(std::to_string(components.size()) + " components, " + std::to_string(segs.size()) + " cuts");
  canvas.layer("components");
  canvas.components(components);
  canvas.layer("cuts");
  canvas.segments(segs, line_style("#111", 1.6));
  draw_minima(canvas, pieces, tau);
  return canvas.str();
}
}  // namespace

std::string bridges_svg(const Shape& shape, double alpha, const std::vector<AlphaBridge>& bridges, double width_px) {
  return draw_bridges({&shape}, {&bridges}, alpha, width_px);
}

std::string bridges_svg(const std::vector<Shape>& pieces, const std::vector<std::vector<AlphaBridge>>& bridges,
                        double alpha, double width_px) {
  std::vector<const Shape*> shapes;
  std::vector<const std::vector<AlphaBridge>*> found;
  for (std::size_t k = 0; k < pieces.size(); ++k) {
    shapes.push_back(&pieces[k]);
    found.push_back(&bridges[k]);
  }
  return draw_bridges(shapes, found, alpha, width_px);
}

std::string features_svg(const Shape& shape, const FeatureSet& features, double tau, double width_px) {
  return draw_features({{&shape, &features}}, tau, width_px);
}

std::string features_svg(const std::vector<Shape>& pieces, const std::vector<FeatureSet>& features, double tau,
                         double width_px) {
  std::vector<Drawn> drawn;
  for (std::size_t k = 0; k < pieces.size(); ++k) drawn.push_back({&pieces[k], &features[k]});
  return draw_features(drawn, tau, width_px);
}

std::string persistence_svg(const FeatureSet& features, double tau, double width_px) {
  // Plot coordinates: x = log(alpha) mapped to [0, 1], one row per feature.
  const double lo = std::log(features.alphas.front());
  const double hi = std::log(features.alphas.back());
  const double span = hi > lo ? hi - lo : 1;
  const std::size_t rows = std::max<std::size_t>(features.minima.size(), 1);
  const double row = 0.025;
  const double label_w = 0.18;
  SvgBounds b;
  b.extend(Point{-label_w, 0});
  b.extend(Point{1.02, -(static_cast<double>(rows) + 2) * row});
  SvgCanvas canvas(b, width_px);
  canvas.set_title("persistence barcode: birth and death alpha of each pocket minimum");
  auto x_of = [&](double a) { return (std::log(a) - lo) / span; };
  canvas.layer("axis");
  const double base = -(static_cast<double>(rows) + 0.5) * row;
  canvas.segments({{{0, base}, {1, base}}}, line_style("#555", 1));
  for (double a : features.alphas) {
    canvas.segments({{{x_of(a), base}, {x_of(a), base - 0.3 * row}}}, line_style("#555", 1));
  }
  canvas.text({0, base - 1.3 * row}, "alpha " + label("%g", features.alphas.front()), 10, SvgCanvas::text_style(),
              TextAnchor::Start);
  canvas.text({1, base - 1.3 * row}, label("%g", features.alphas.back()), 10, SvgCanvas::text_style(),
              TextAnchor::End);
  canvas.layer("bars");
  for (std::size_t i = 0; i < features.minima.size(); ++i) {
    const Feature& f = features.minima[i];
    const double y = -(static_cast<double>(i) + 0.5) * row;
    const double x0 = x_of(f.alpha_birth);
    const double x1 = f.survives() ? 1.0 : x_of(f.alpha_death);
    SvgStyle bar = line_style(f.concavity > tau ? "#d32f2f" : "#90a4ae", 4);
    bar.css_class = "bar";
    canvas.segments({{{x0, y}, {std::max(x1, x0 + 0.004), y}}}, bar);
    canvas.text({-0.01, y - 0.3 * row}, label("%.3f", f.concavity), 8, SvgCanvas::text_style(), TextAnchor::End);
  }
  return canvas.str();
}

std::string decomposition_svg(const Shape& shape, const FeatureSet& features, const Decomposition& d, double tau,
                              double width_px) {
  return draw_decomposition({{&shape, &features}}, {&d}, tau, width_px);
}

std::string decomposition_svg(const std::vector<PieceResult>& pieces, double tau, double width_px) {
  std::vector<Drawn> drawn;
  std::vector<const Decomposition*> ds;
  for (const PieceResult& p : pieces) {
    drawn.push_back({&p.shape, &p.features});
    ds.push_back(&p.decomposition);
  }
  return draw_decomposition(drawn, ds, tau, width_px);
}

}  // namespace alphadecomp
