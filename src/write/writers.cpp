// Writers for .poly, WKT and GeoJSON (the file write behind save() is in outputs.cpp).
#include <cstdio>
#include <filesystem>

#include "alphadecomp/errors.hpp"
#include "alphadecomp/geometry.hpp"
#include "alphadecomp/io.hpp"
#include "io/io_detail.hpp"

namespace alphadecomp {
namespace {

using io_detail::append_double;

// The ring as it is written: reversed (keeping its first vertex first) when
// its orientation is not the wanted one. Zero-area rings are left alone.
Ring oriented(const Ring& ring, bool ccw) {
  const double a = signed_area(ring);
  if (a == 0 || (a > 0) == ccw) return ring;
  Ring r;
  r.reserve(ring.size());
  r.push_back(ring.front());
  for (std::size_t i = ring.size() - 1; i >= 1; --i) r.push_back(ring[i]);
  return r;
}

// Room for every vertex written as two long doubles, so the text is not
// copied over and over while it grows.
std::string reserved_text(const PolygonSet& polygons) {
  std::size_t vertices = 0;
  for (const Polygon& p : polygons) vertices += p.vertex_count() + p.boundary_count();
  std::string out;
  out.reserve(64 + vertices * 56);
  return out;
}

void check_ring(const Ring& ring) {
  if (ring.empty()) throw InputError("cannot write an empty ring");
}

void append_pair(std::string& out, Point p, char between) {
  append_double(out, p.x);
  out += between;
  append_double(out, p.y);
}

void append_poly_chain(std::string& out, const Ring& ring, bool outer) {
  check_ring(ring);
  const Ring r = oriented(ring, outer);
  out += std::to_string(r.size()) + (outer ? " out\n" : " in\n");
  for (const Point& p : r) {
    append_pair(out, p, ' ');
    out += '\n';
  }
  for (std::size_t i = 1; i <= r.size(); ++i) {
    out += std::to_string(i);
    out += i == r.size() ? '\n' : ' ';
  }
}

// Closed ring, "(x y, x y, ..., x y)".
void append_wkt_ring(std::string& out, const Ring& ring, bool outer) {
  check_ring(ring);
  const Ring r = oriented(ring, outer);
  out += '(';
  for (const Point& p : r) {
    append_pair(out, p, ' ');
    out += ", ";
  }
  append_pair(out, r.front(), ' ');
  out += ')';
}

void append_wkt_polygon(std::string& out, const Polygon& polygon) {
  out += '(';
  append_wkt_ring(out, polygon.outer, true);
  for (const Ring& h : polygon.holes) {
    out += ", ";
    append_wkt_ring(out, h, false);
  }
  out += ')';
}

// Closed ring, "[[x,y],...,[x,y]]".
void append_json_ring(std::string& out, const Ring& ring, bool outer) {
  check_ring(ring);
  const Ring r = oriented(ring, outer);
  out += '[';
  for (const Point& p : r) {
    out += '[';
    append_pair(out, p, ',');
    out += "],";
  }
  out += '[';
  append_pair(out, r.front(), ',');
  out += "]]";
}

std::string extension_of(const std::string& path) {
  return io_detail::to_lower(std::filesystem::path(path).extension().string());
}

}  // namespace

std::string to_poly(const PolygonSet& polygons) {
  std::size_t chains = 0;
  for (const Polygon& p : polygons) chains += p.boundary_count();
  std::string out = reserved_text(polygons);
  out += std::to_string(chains) + "\n";
  for (const Polygon& p : polygons) {
    append_poly_chain(out, p.outer, true);
    for (const Ring& h : p.holes) append_poly_chain(out, h, false);
  }
  return out;
}

std::string to_wkt(const PolygonSet& polygons) {
  if (polygons.empty()) return "POLYGON EMPTY\n";
  std::string out = reserved_text(polygons);
  if (polygons.size() == 1) {
    out += "POLYGON ";
    append_wkt_polygon(out, polygons.front());
  } else {
    out += "MULTIPOLYGON (";
    for (std::size_t i = 0; i < polygons.size(); ++i) {
      if (i > 0) out += ", ";
      append_wkt_polygon(out, polygons[i]);
    }
    out += ')';
  }
  out += '\n';
  return out;
}

std::string to_geojson(const PolygonSet& polygons) {
  std::string out = reserved_text(polygons);
  out += "{\"type\":\"FeatureCollection\",\"features\":[";
  for (std::size_t i = 0; i < polygons.size(); ++i) {
    out += i == 0 ? "\n" : ",\n";
    out += "{\"type\":\"Feature\",\"properties\":{},\"geometry\":{\"type\":\"Polygon\",\"coordinates\":[";
    append_json_ring(out, polygons[i].outer, true);
    for (const Ring& h : polygons[i].holes) {
      out += ',';
      append_json_ring(out, h, false);
    }
    out += "]}}";
  }
  out += "\n]}\n";
  return out;
}

void save(const std::string& path, const PolygonSet& polygons) {
  const std::string ext = extension_of(path);
  std::string content;
  if (ext == ".poly") content = to_poly(polygons);
  else if (ext == ".wkt") content = to_wkt(polygons);
  else if (ext == ".geojson") content = to_geojson(polygons);
  else
    throw InputError("cannot save as " + io_detail::quote_token(ext.empty() ? path : ext) +
                         ": use .poly, .wkt or .geojson",
                     path);
  write_file_atomic(path, content);
}

}  // namespace alphadecomp
