// SVG drawing of polygons and of what the pipeline finds on them (bridges,
// pockets, minima, cuts, components). Pure: builds a string, does no file IO.
#pragma once
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "alphadecomp/types.hpp"

namespace alphadecomp {

// An axis-aligned box in shape coordinates (y-up). Starts empty.
struct SvgBounds {
  double min_x = 0;
  double min_y = 0;
  double max_x = 0;
  double max_y = 0;
  bool empty = true;

  void extend(Point p);
  void extend(const Ring& r);
  void extend(const Polygon& p);
  void extend(const Circle& c);
  // Bounds of every vertex of p (holes lie inside the outer boundary, but a
  // not-yet-normalised input may not know that).
  static SvgBounds of(const Polygon& p);
};

// Presentation attributes of one element. Colours are any CSS colour string.
// Widths and font sizes are in pixels and stay constant however large or small
// the shape is.
struct SvgStyle {
  std::string fill = "none";
  std::string stroke = "#222";
  double stroke_width = 1.0;
  double opacity = 1.0;       // whole element
  double fill_opacity = 1.0;
  std::string dash;           // stroke-dasharray in pixels, e.g. "4 3"; empty = solid
  std::string css_class;      // optional class attribute
};

enum class TextAnchor { Start, Middle, End };

// The i-th colour of the fixed component palette (cycles). Neighbouring
// indices are far apart in hue so adjacent components stay distinguishable.
const std::string& palette_colour(std::size_t i);
std::size_t palette_size();

// A drawing in shape coordinates. The bounds are fitted into a square of
// width_px (plus a margin on each side), keeping their aspect ratio.
// Shape y points up, SVG y points down: every coordinate is mapped to pixels
// with y flipped (see to_pixels), so larger shape y means smaller SVG y, and
// stroke widths are true pixels in every renderer. Elements are grouped into
// layers, each written as <g class="...">, in the order the layers were first
// used. Output is deterministic: the same calls give the same bytes.
class SvgCanvas {
 public:
  explicit SvgCanvas(const Polygon& bounds_from, double width_px = 480, double margin_px = 8);
  explicit SvgCanvas(const SvgBounds& bounds, double width_px = 480, double margin_px = 8);

  void set_title(std::string title);
  void set_desc(std::string desc);
  // Subsequent elements go to the layer with this class (created on first use).
  // Elements added before any call go to an unnamed first layer.
  void layer(const std::string& css_class);

  // One <path> with the outer boundary and the holes, fill-rule evenodd.
  void polygon(const Polygon& p, const SvgStyle& style);
  // One <path> per component, filled from the palette in order.
  void components(const std::vector<Polygon>& parts, double fill_opacity = 0.85,
                  const std::string& stroke = "#222");
  // One <circle> per point; radii in shape units, either one per point or a
  // single radius for all. Throws InputError otherwise.
  void points(const std::vector<Point>& pts, const std::vector<double>& radii, const SvgStyle& style);
  // One <circle> per point with a radius in pixels: markers that look the same at any scale.
  void markers(const std::vector<Point>& pts, double radius_px, const SvgStyle& style);
  // One <circle> per circle, radius in shape units.
  void circles(const std::vector<Circle>& cs, const SvgStyle& style);
  // One <line> per segment.
  void segments(const std::vector<std::pair<Point, Point>>& segs, const SvgStyle& style);
  // One <path>: the arc of the circle (center, r) from angle a0 to a1 (radians,
  // counter-clockwise in shape coordinates when a1 > a0, clockwise when a1 < a0).
  // A sweep of 2*pi or more draws the whole circle.
  void arc(Point center, double r, double a0, double a1, const SvgStyle& style);
  // One <polyline> through the points (open).
  void polyline(const std::vector<Point>& pts, const SvgStyle& style);
  // One <text> whose anchor sits at p; upright, font size in pixels.
  void text(Point p, const std::string& s, double size_px = 12, const SvgStyle& style = text_style(),
            TextAnchor anchor = TextAnchor::Middle);

  [[nodiscard]] std::string str() const;

  // Where p lands in the SVG's pixel frame (origin top-left, y down).
  [[nodiscard]] Point to_pixels(Point p) const;
  [[nodiscard]] double width_px() const { return width_px_; }
  [[nodiscard]] double height_px() const { return height_px_; }
  // Pixels per shape unit.
  [[nodiscard]] double scale() const { return scale_; }
  // Elements added so far, over all layers.
  [[nodiscard]] std::size_t element_count() const;

  static SvgStyle text_style();

 private:
  struct Layer {
    std::string css_class;
    std::vector<std::string> elements;
  };

  void add(std::string element);
  void add_circle(Point center, double radius_px, const SvgStyle& style);
  // p in pixels as "x,y".
  [[nodiscard]] std::string xy(Point p) const;
  void append_xy(std::string& out, Point p) const;
  [[nodiscard]] std::string length(double shape_units) const;
  [[nodiscard]] std::string ring_path(const Ring& r) const;

  SvgBounds bounds_;
  double width_px_ = 0;
  double height_px_ = 0;
  double margin_px_ = 0;
  double scale_ = 1;
  std::string title_;
  std::string desc_;
  std::vector<Layer> layers_;
  std::size_t current_ = 0;
};

// Escapes &, <, >, " and ' for XML text and attribute values.
std::string xml_escape(const std::string& s);

}  // namespace alphadecomp
