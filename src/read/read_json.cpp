// GeoJSON (RFC 7946) polygons and the 2D Shape Structure Dataset's outline
// JSON ({"points":[{"x":..,"y":..},...]}).
#include <cmath>
#include <istream>
#include <string_view>

#include <nlohmann/json.hpp>

#include "alphadecomp/errors.hpp"
#include "alphadecomp/io.hpp"
#include "io/io_detail.hpp"

namespace alphadecomp {
namespace io_detail {
namespace {

using nlohmann::json;

// Nesting is bounded before nlohmann sees the text, so no input can make a
// parse or a later walk recurse without limit. GeoJSON needs about 8 levels.
constexpr int kMaxJsonDepth = 64;
constexpr int kMaxCollectionDepth = 8;

int line_at(std::string_view text, std::size_t offset) {
  offset = std::min(offset, text.size());
  int line = 1;
  for (std::size_t i = 0; i < offset; ++i)
    if (text[i] == '\n') ++line;
  return line;
}

void check_depth(std::string_view text, const std::string& name) {
  int depth = 0;
  bool in_string = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      if (c == '\\') ++i;
      else if (c == '"') in_string = false;
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > kMaxJsonDepth)
        throw InputError("JSON nested deeper than " + std::to_string(kMaxJsonDepth) + " levels", name,
                         line_at(text, i));
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
}

// nlohmann's message without its "[json.exception...] parse error at line L,
// column C: " prefix, since the line goes into the InputError itself.
std::string json_detail(const std::string& what) {
  std::string detail = what;
  if (std::size_t col = detail.find("column "); col != std::string::npos) {
    if (std::size_t colon = detail.find(": ", col); colon != std::string::npos) detail = detail.substr(colon + 2);
  } else if (std::size_t close = detail.find("] "); close != std::string::npos) {
    detail = detail.substr(close + 2);
  }
  if (detail.size() > 160) detail = detail.substr(0, 160) + "...";
  return printable(detail);
}

std::string prefix(const std::string& where) { return where.empty() ? "" : where + ": "; }
std::string child(const std::string& where, const std::string& key) { return where.empty() ? key : where + "." + key; }

class GeoJsonReader {
 public:
  explicit GeoJsonReader(const std::string& name) : name_(name) {}

  // One feature on its own: its polygons, or InputError naming the place.
  PolygonSet read_one_feature(const json& feature, const std::string& where) {
    polygons_.clear();
    const std::string type = type_of(feature, where);
    if (type != "Feature") fail(where, "expected a Feature, found type " + quote_token(type));
    read_feature(feature, where);
    if (polygons_.empty()) fail(where, "no polygons in the feature");
    return std::move(polygons_);
  }

  PolygonSet read(const json& doc) {
    const std::string type = type_of(doc, "");
    if (type == "FeatureCollection") read_collection(doc);
    else if (type == "Feature") read_feature(doc, "");
    else if (is_geometry(type)) read_geometry(doc, "", 0);
    else
      fail("", "unsupported GeoJSON type " + quote_token(type) +
                   " (expected Polygon, MultiPolygon, GeometryCollection, Feature or FeatureCollection)");
    if (polygons_.empty()) fail("", "no polygons in the file");
    return std::move(polygons_);
  }

 private:
  [[noreturn]] void fail(const std::string& where, const std::string& message, int vertex = -1) const {
    throw InputError(prefix(where) + message, name_, 0, vertex);
  }

  static bool is_geometry(const std::string& type) {
    return type == "Polygon" || type == "MultiPolygon" || type == "GeometryCollection";
  }

  std::string type_of(const json& j, const std::string& where) const {
    if (!j.is_object()) fail(where, std::string("expected a GeoJSON object, found ") + j.type_name());
    auto it = j.find("type");
    if (it == j.end()) fail(where, "missing \"type\" member");
    if (!it->is_string()) fail(where, "\"type\" is not a string");
    return it->get<std::string>();
  }

  const json& member(const json& j, const char* key, const std::string& where) const {
    auto it = j.find(key);
    if (it == j.end()) fail(where, std::string("missing \"") + key + "\" member");
    return *it;
  }

  const json& array_member(const json& j, const char* key, const std::string& where) const {
    const json& m = member(j, key, where);
    if (!m.is_array()) fail(where, std::string("\"") + key + "\" is not an array");
    return m;
  }

  void read_collection(const json& doc) {
    const json& features = array_member(doc, "features", "");
    for (std::size_t i = 0; i < features.size(); ++i) {
      const std::string where = "features[" + std::to_string(i) + "]";
      const std::string type = type_of(features[i], where);
      if (type != "Feature") fail(where, "expected a Feature, found type " + quote_token(type));
      read_feature(features[i], where);
    }
  }

  void read_feature(const json& feature, const std::string& where) {
    const json& geometry = member(feature, "geometry", where);
    if (geometry.is_null()) fail(where, "the feature has no geometry (null)");
    read_geometry(geometry, child(where, "geometry"), 0);
  }

  void read_geometry(const json& geometry, const std::string& where, int depth) {
    const std::string type = type_of(geometry, where);
    if (type == "Polygon") {
      polygons_.push_back(read_polygon(array_member(geometry, "coordinates", where), child(where, "coordinates")));
    } else if (type == "MultiPolygon") {
      const json& coords = array_member(geometry, "coordinates", where);
      if (coords.empty()) fail(where, "MultiPolygon has no polygons");
      for (std::size_t i = 0; i < coords.size(); ++i)
        polygons_.push_back(read_polygon(coords[i], child(where, "coordinates[" + std::to_string(i) + "]")));
    } else if (type == "GeometryCollection") {
      if (depth >= kMaxCollectionDepth)
        fail(where, "GeometryCollection nested deeper than " + std::to_string(kMaxCollectionDepth) + " levels");
      const json& members = array_member(geometry, "geometries", where);
      for (std::size_t i = 0; i < members.size(); ++i)
        read_geometry(members[i], child(where, "geometries[" + std::to_string(i) + "]"),
                      depth + 1);
    } else {
      fail(where, "unsupported GeoJSON type " + quote_token(type) + " (expected Polygon or MultiPolygon)");
    }
  }

  Polygon read_polygon(const json& rings, const std::string& where) const {
    if (!rings.is_array()) fail(where, std::string("expected an array of rings, found ") + rings.type_name());
    if (rings.empty()) fail(where, "the polygon has no rings (empty)");
    Polygon polygon;
    for (std::size_t r = 0; r < rings.size(); ++r) {
      const std::string ring_where = where + "[" + std::to_string(r) + "]";
      Ring ring = read_ring(rings[r], ring_where);
      finish_ring(ring, ring_where, name_, 0);
      if (r == 0) polygon.outer = std::move(ring);
      else polygon.holes.push_back(std::move(ring));
    }
    return polygon;
  }

  Ring read_ring(const json& positions, const std::string& where) const {
    if (!positions.is_array())
      fail(where, std::string("expected an array of positions, found ") + positions.type_name());
    Ring ring;
    ring.reserve(positions.size());
    for (std::size_t i = 0; i < positions.size(); ++i) {
      const int vertex = static_cast<int>(i);
      const json& p = positions[i];
      // Altitude and further values are allowed by RFC 7946 and dropped.
      if (!p.is_array() || p.size() < 2) fail(where, "a position needs [x, y]", vertex);
      if (!p[0].is_number() || !p[1].is_number()) fail(where, "coordinate is not a number", vertex);
      const Point q{p[0].get<double>(), p[1].get<double>()};
      if (!std::isfinite(q.x) || !std::isfinite(q.y)) fail(where, "coordinate is not finite", vertex);
      ring.push_back(q);
    }
    return ring;
  }

  const std::string& name_;
  PolygonSet polygons_;
};

double shape_coordinate(const json& point, const char* key, std::size_t i, const std::string& name) {
  const std::string where = "points[" + std::to_string(i) + "]";
  const int vertex = static_cast<int>(i);
  auto it = point.find(key);
  if (it == point.end()) throw InputError(where + ": missing \"" + key + "\"", name, 0, vertex);
  if (!it->is_number()) throw InputError(where + ": \"" + key + "\" is not a number", name, 0, vertex);
  const double v = it->get<double>();
  if (!std::isfinite(v)) throw InputError(where + ": \"" + key + "\" is not finite", name, 0, vertex);
  return v;
}

}  // namespace

json parse_json(std::string_view text, const std::string& name) {
  text = without_bom(text);
  if (text.find_first_not_of(" \t\r\n") == std::string_view::npos)
    throw InputError("empty file: no JSON value", name);
  check_depth(text, name);
  try {
    return json::parse(text.begin(), text.end());
  } catch (const json::parse_error& e) {
    throw InputError("invalid JSON: " + json_detail(e.what()), name, line_at(text, e.byte == 0 ? 0 : e.byte - 1));
  } catch (const json::exception& e) {
    throw InputError("invalid JSON: " + json_detail(e.what()), name);
  }
}

bool looks_like_geojson(const json& doc) {
  return doc.is_object() && doc.contains("type") && !doc.contains("points");
}

PolygonSet geojson_from_json(const json& doc, const std::string& name) { return GeoJsonReader(name).read(doc); }

PolygonSet shape_json_from_json(const json& doc, const std::string& name) {
  if (!doc.is_object())
    throw InputError(std::string("expected a JSON object with a \"points\" array, found ") + doc.type_name(), name);
  auto it = doc.find("points");
  if (it == doc.end()) throw InputError("missing \"points\" array", name);
  if (!it->is_array()) throw InputError("\"points\" is not an array", name);
  Ring ring;
  ring.reserve(it->size());
  for (std::size_t i = 0; i < it->size(); ++i) {
    const json& p = (*it)[i];
    if (!p.is_object())
      throw InputError("points[" + std::to_string(i) + "]: expected an object {\"x\":..,\"y\":..}", name, 0,
                       static_cast<int>(i));
    ring.push_back({shape_coordinate(p, "x", i, name), shape_coordinate(p, "y", i, name)});
  }
  finish_ring(ring, "the \"points\" outline", name, 0);
  return {Polygon{std::move(ring), {}}};
}

}  // namespace io_detail

std::vector<GeoJsonFeature> read_geojson_features(std::istream& in, const std::string& name) {
  using nlohmann::json;
  const std::string text = io_detail::slurp(in, name);
  const json doc = io_detail::parse_json(text, name);
  if (!io_detail::looks_like_geojson(doc)) throw InputError("expected a GeoJSON object", name);
  // Ids and properties are written back as they were, members in file order.
  const auto ordered = nlohmann::ordered_json::parse(text);
  auto keep = [](const nlohmann::ordered_json& object, GeoJsonFeature& f) {
    if (!object.is_object()) return;
    if (auto id = object.find("id"); id != object.end()) f.id = id->dump();
    if (auto props = object.find("properties"); props != object.end()) f.properties = props->dump();
  };
  std::vector<GeoJsonFeature> out;
  if (doc["type"] != "FeatureCollection") {
    // A lone Feature or geometry is one feature, read like the whole file.
    GeoJsonFeature f;
    if (doc["type"] == "Feature") keep(ordered, f);
    try {
      f.polygons = io_detail::geojson_from_json(doc, name);
    } catch (const InputError&) {
      f.error = std::current_exception();
    }
    out.push_back(std::move(f));
    return out;
  }
  auto features = doc.find("features");
  if (features == doc.end() || !features->is_array()) throw InputError("\"features\" is not an array", name);
  out.reserve(features->size());
  for (std::size_t i = 0; i < features->size(); ++i) {
    const json& feature = (*features)[i];
    GeoJsonFeature f;
    f.index = i;
    keep(ordered["features"][i], f);
    try {
      f.polygons = io_detail::GeoJsonReader(name).read_one_feature(feature, "features[" + std::to_string(i) + "]");
    } catch (const InputError&) {
      f.error = std::current_exception();
    }
    out.push_back(std::move(f));
  }
  return out;
}

PolygonSet read_geojson(std::istream& in, const std::string& name) {
  const std::string text = io_detail::slurp(in, name);
  return io_detail::geojson_from_json(io_detail::parse_json(text, name), name);
}

PolygonSet read_shape_json(std::istream& in, const std::string& name) {
  const std::string text = io_detail::slurp(in, name);
  return io_detail::shape_json_from_json(io_detail::parse_json(text, name), name);
}

}  // namespace alphadecomp
