#include "render/svg.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <numbers>

#include "alphadecomp/draw.hpp"
#include "alphadecomp/errors.hpp"

namespace alphadecomp {

namespace {

// Appends v rounded to two decimals (1/100 px is below what any screen
// shows), without trailing zeros and never as "-0", so equal values always
// print the same way. Integer arithmetic: locale-free, and several times
// faster than std::to_chars with a precision, which matters for shapes with
// 1e5 vertices.
void append_px(std::string& out, double v) {
  if (!std::isfinite(v)) throw InputError("SVG: non-finite coordinate");
  const double hundredths = std::round(v * 100);
  if (std::abs(hundredths) >= 9e15) throw InputError("SVG: coordinate out of range");
  auto n = static_cast<long long>(hundredths);
  if (n < 0) {
    out += '-';
    n = -n;
  }
  std::array<char, 24> buf{};
  auto [end, ec] = std::to_chars(buf.data(), buf.data() + buf.size(), n / 100);
  out.append(buf.data(), end);
  const auto frac = static_cast<int>(n % 100);
  if (frac != 0) {
    out += '.';
    out += static_cast<char>('0' + frac / 10);
    if (frac % 10 != 0) out += static_cast<char>('0' + frac % 10);
  }
}

std::string px(double v) {
  std::string out;
  append_px(out, v);
  return out;
}

std::string attributes(const SvgStyle& st) {
  std::string a;
  a += " fill=\"" + xml_escape(st.fill) + "\"";
  a += " stroke=\"" + xml_escape(st.stroke) + "\"";
  if (st.stroke != "none") {
    a += " stroke-width=\"" + px(st.stroke_width) + "\"";
    if (!st.dash.empty()) a += " stroke-dasharray=\"" + xml_escape(st.dash) + "\"";
    a += " vector-effect=\"non-scaling-stroke\"";
  }
  if (st.opacity != 1.0) a += " opacity=\"" + px(st.opacity) + "\"";
  if (st.fill_opacity != 1.0) a += " fill-opacity=\"" + px(st.fill_opacity) + "\"";
  if (!st.css_class.empty()) a += " class=\"" + xml_escape(st.css_class) + "\"";
  return a;
}

// <circle .../> at a point already in pixels, with attributes(style) given.
std::string circle_element(Point c, double radius_px, const std::string& attrs) {
  std::string e = "<circle cx=\"";
  e.reserve(48 + attrs.size());
  append_px(e, c.x);
  e += "\" cy=\"";
  append_px(e, c.y);
  e += "\" r=\"";
  append_px(e, radius_px);
  e += '"';
  e += attrs;
  e += "/>";
  return e;
}

// Chosen by hand: alternating warm and cool hues, light enough that black
// outlines and red cuts stay visible on top.
constexpr std::array<std::string_view, 12> kPalette = {
    "#8dd3c7", "#fdb462", "#80b1d3", "#fb8072", "#b3de69", "#bebada",
    "#ffed6f", "#67c2a5", "#fccde5", "#a6cee3", "#e5c494", "#ccebc5"};

}  // namespace

// ---- SvgBounds ----

void SvgBounds::extend(Point p) {
  if (empty) {
    min_x = max_x = p.x;
    min_y = max_y = p.y;
    empty = false;
    return;
  }
  min_x = std::min(min_x, p.x);
  min_y = std::min(min_y, p.y);
  max_x = std::max(max_x, p.x);
  max_y = std::max(max_y, p.y);
}

void SvgBounds::extend(const Ring& r) {
  for (const Point& p : r) extend(p);
}

void SvgBounds::extend(const Polygon& p) {
  extend(p.outer);
  for (const Ring& h : p.holes) extend(h);
}

void SvgBounds::extend(const Circle& c) {
  extend(Point{c.center.x - c.radius, c.center.y - c.radius});
  extend(Point{c.center.x + c.radius, c.center.y + c.radius});
}

SvgBounds SvgBounds::of(const Polygon& p) {
  SvgBounds b;
  b.extend(p);
  return b;
}

const std::string& palette_colour(std::size_t i) {
  static const std::vector<std::string> colours(kPalette.begin(), kPalette.end());
  return colours[i % colours.size()];
}

std::size_t palette_size() { return kPalette.size(); }

std::string xml_escape(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default: out += c;
    }
  }
  return out;
}

// ---- SvgCanvas ----

SvgCanvas::SvgCanvas(const Polygon& bounds_from, double width_px, double margin_px)
    : SvgCanvas(SvgBounds::of(bounds_from), width_px, margin_px) {}

SvgCanvas::SvgCanvas(const SvgBounds& bounds, double width_px, double margin_px)
    : bounds_(bounds), width_px_(width_px), margin_px_(margin_px) {
  if (!(width_px > 0) || !std::isfinite(width_px) || !(margin_px >= 0) || !std::isfinite(margin_px))
    throw InputError("SVG: width must be positive and margin non-negative");
  if (bounds_.empty) bounds_.extend(Point{0, 0});
  for (double v : {bounds_.min_x, bounds_.min_y, bounds_.max_x, bounds_.max_y})
    if (!std::isfinite(v)) throw InputError("SVG: non-finite bounds");
  // A single point still gets a unit box, so the scale stays finite.
  if (bounds_.max_x - bounds_.min_x <= 0 && bounds_.max_y - bounds_.min_y <= 0) {
    bounds_.min_x -= 0.5;
    bounds_.max_x += 0.5;
    bounds_.min_y -= 0.5;
    bounds_.max_y += 0.5;
  }
  const double dx = bounds_.max_x - bounds_.min_x;
  const double dy = bounds_.max_y - bounds_.min_y;
  // Fit the longer side, so tall shapes do not grow without bound.
  scale_ = width_px / std::max(dx, dy);
  const double drawn_w = dx * scale_;
  height_px_ = dy * scale_ + 2 * margin_px;
  width_px_ = drawn_w + 2 * margin_px;
  layers_.push_back(Layer{});
}

void SvgCanvas::set_title(std::string title) { title_ = std::move(title); }
void SvgCanvas::set_desc(std::string desc) { desc_ = std::move(desc); }

void SvgCanvas::layer(const std::string& css_class) {
  for (std::size_t i = 0; i < layers_.size(); ++i) {
    if (layers_[i].css_class == css_class) {
      current_ = i;
      return;
    }
  }
  if (layers_.size() == 1 && layers_[0].css_class.empty() && layers_[0].elements.empty()) {
    layers_[0].css_class = css_class;
    current_ = 0;
    return;
  }
  layers_.push_back(Layer{css_class, {}});
  current_ = layers_.size() - 1;
}

void SvgCanvas::add(std::string element) { layers_[current_].elements.push_back(std::move(element)); }

std::size_t SvgCanvas::element_count() const {
  std::size_t n = 0;
  for (const Layer& l : layers_) n += l.elements.size();
  return n;
}

void SvgCanvas::append_xy(std::string& out, Point p) const {
  const Point q = to_pixels(p);
  append_px(out, q.x);
  out += ',';
  append_px(out, q.y);
}

std::string SvgCanvas::xy(Point p) const {
  std::string out;
  append_xy(out, p);
  return out;
}

std::string SvgCanvas::length(double shape_units) const { return px(shape_units * scale_); }

std::string SvgCanvas::ring_path(const Ring& r) const {
  std::string d = "M";
  for (std::size_t i = 0; i < r.size(); ++i) {
    if (i > 0) d += ' ';
    append_xy(d, r[i]);
  }
  d += "Z";
  return d;
}

Point SvgCanvas::to_pixels(Point p) const {
  return Point{margin_px_ + (p.x - bounds_.min_x) * scale_, margin_px_ + (bounds_.max_y - p.y) * scale_};
}

void SvgCanvas::polygon(const Polygon& p, const SvgStyle& style) {
  std::string d;
  for (std::size_t k = 0; k < p.boundary_count(); ++k) {
    const Ring& r = p.boundary(k);
    if (r.size() < 2) continue;
    if (!d.empty()) d += ' ';
    d += ring_path(r);
  }
  if (d.empty()) return;
  add("<path d=\"" + d + "\" fill-rule=\"evenodd\"" + attributes(style) + "/>");
}

void SvgCanvas::components(const std::vector<Polygon>& parts, double fill_opacity, const std::string& stroke) {
  for (std::size_t i = 0; i < parts.size(); ++i) {
    SvgStyle st;
    st.fill = palette_colour(i);
    st.fill_opacity = fill_opacity;
    st.stroke = stroke;
    polygon(parts[i], st);
  }
}

void SvgCanvas::points(const std::vector<Point>& pts, const std::vector<double>& radii, const SvgStyle& style) {
  if (radii.size() != 1 && radii.size() != pts.size())
    throw InputError("SVG: points() needs one radius, or one per point");
  const std::string attrs = attributes(style);
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const double r = radii.size() == 1 ? radii[0] : radii[i];
    add(circle_element(to_pixels(pts[i]), r * scale_, attrs));
  }
}

void SvgCanvas::add_circle(Point center, double radius_px, const SvgStyle& style) {
  add(circle_element(to_pixels(center), radius_px, attributes(style)));
}

void SvgCanvas::markers(const std::vector<Point>& pts, double radius_px, const SvgStyle& style) {
  const std::string attrs = attributes(style);
  for (const Point& p : pts) add(circle_element(to_pixels(p), radius_px, attrs));
}

void SvgCanvas::circles(const std::vector<Circle>& cs, const SvgStyle& style) {
  for (const Circle& c : cs) points({c.center}, {c.radius}, style);
}

void SvgCanvas::segments(const std::vector<std::pair<Point, Point>>& segs, const SvgStyle& style) {
  const std::string attrs = attributes(style);
  for (const auto& [a, b] : segs) {
    const Point pa = to_pixels(a);
    const Point pb = to_pixels(b);
    add("<line x1=\"" + px(pa.x) + "\" y1=\"" + px(pa.y) + "\" x2=\"" + px(pb.x) + "\" y2=\"" + px(pb.y) + "\"" +
        attrs + "/>");
  }
}

void SvgCanvas::arc(Point center, double r, double a0, double a1, const SvgStyle& style) {
  const double sweep = a1 - a0;
  auto at = [&](double a) { return Point{center.x + r * std::cos(a), center.y + r * std::sin(a)}; };
  const std::string rr = length(r) + "," + length(r);
  // SVG's positive-angle direction runs from +x towards +y in pixels, where y
  // points down: that is clockwise in shape coordinates.
  const char* dir = sweep > 0 ? "0" : "1";
  std::string d = "M" + xy(at(a0));
  if (std::abs(sweep) >= 2 * std::numbers::pi) {
    d += " A" + rr + " 0 1 " + dir + " " + xy(at(a0 + std::numbers::pi));
    d += " A" + rr + " 0 1 " + dir + " " + xy(at(a0)) + "Z";
  } else {
    const char* large = std::abs(sweep) > std::numbers::pi ? "1" : "0";
    d += " A" + rr + " 0 " + large + " " + dir + " " + xy(at(a1));
  }
  add("<path d=\"" + d + "\"" + attributes(style) + "/>");
}

void SvgCanvas::polyline(const std::vector<Point>& pts, const SvgStyle& style) {
  std::string list;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (i > 0) list += ' ';
    append_xy(list, pts[i]);
  }
  add("<polyline points=\"" + list + "\"" + attributes(style) + "/>");
}

void SvgCanvas::text(Point p, const std::string& s, double size_px, const SvgStyle& style, TextAnchor anchor) {
  static constexpr std::array<const char*, 3> kAnchor = {"start", "middle", "end"};
  const Point c = to_pixels(p);
  add("<text x=\"" + px(c.x) + "\" y=\"" + px(c.y) + "\" font-size=\"" + px(size_px) + "\" font-family=\"sans-serif\" text-anchor=\"" + kAnchor[static_cast<int>(anchor)] +
      "\" dominant-baseline=\"central\"" + attributes(style) + ">" + xml_escape(s) + "</text>");
}

SvgStyle SvgCanvas::text_style() {
  SvgStyle st;
  st.fill = "#222";
  st.stroke = "none";
  return st;
}

std::string SvgCanvas::str() const {
  const std::string w = px(width_px_);
  const std::string h = px(height_px_);
  std::string out = "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + w + "\" height=\"" + h +
                    "\" viewBox=\"0 0 " + w + " " + h + "\">\n";
  if (!title_.empty()) out += "<title>" + xml_escape(title_) + "</title>\n";
  if (!desc_.empty()) out += "<desc>" + xml_escape(desc_) + "</desc>\n";
  out += "<g stroke-linejoin=\"round\" stroke-linecap=\"round\">\n";
  std::size_t bytes = out.size() + 64;
  for (const Layer& l : layers_)
    for (const std::string& e : l.elements) bytes += e.size() + 1;
  out.reserve(bytes + 32 * layers_.size());
  for (const Layer& l : layers_) {
    if (l.elements.empty()) continue;
    out += l.css_class.empty() ? std::string("<g>\n") : "<g class=\"" + xml_escape(l.css_class) + "\">\n";
    for (const std::string& e : l.elements) {
      out += e;
      out += '\n';
    }
    out += "</g>\n";
  }
  out += "</g>\n</svg>\n";
  return out;
}

std::string polygon_svg(const Polygon& p, double width_px, const std::string& title) {
  SvgCanvas canvas(p, width_px);
  if (!title.empty()) canvas.set_title(title);
  canvas.layer("shape");
  SvgStyle st;
  st.fill = "#cfe0f5";
  st.stroke = "#1f4e8c";
  st.stroke_width = 1.25;
  canvas.polygon(p, st);
  return canvas.str();
}

}  // namespace alphadecomp
