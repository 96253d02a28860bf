// Choosing a reader: by extension, by name, and load() itself.
#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string_view>

#include <nlohmann/json.hpp>

#include "alphadecomp/errors.hpp"
#include "alphadecomp/io.hpp"
#include "alphadecomp/trace.hpp"
#include "io/io_detail.hpp"

namespace alphadecomp {
namespace {

struct NamedFormat {
  std::string_view name;
  Format format;
};

constexpr NamedFormat kExtensions[] = {
    {".poly", Format::Poly}, {".wkt", Format::Wkt},   {".geojson", Format::GeoJson}, {".json", Format::ShapeJson},
    {".png", Format::Image}, {".gif", Format::Image}, {".pgm", Format::Image},        {".bmp", Format::Image},
};

constexpr NamedFormat kNames[] = {
    {"poly", Format::Poly},        {"wkt", Format::Wkt},          {"geojson", Format::GeoJson},
    {"json", Format::ShapeJson},   {"shapejson", Format::ShapeJson}, {"image", Format::Image},
};

double ms_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

PolygonSet load_image(const std::string& path, const std::string& name, const LoadOptions& options,
                      LoadReport& report) {
  const auto t0 = std::chrono::steady_clock::now();
  const Image image = read_image(path, options);
  report.read_ms = ms_since(t0);
  const auto t1 = std::chrono::steady_clock::now();
  // The tracer does not know the file.
  try {
    PolygonSet out{trace(image, report.components_left_out, report.pixels_left_out, options.max_vertices)};
    report.trace_ms = ms_since(t1);
    return out;
  } catch (const InputError& e) {
    if (!e.file().empty()) throw;
    throw InputError(e.message(), name, e.line(), e.vertex());
  } catch (const LimitError& e) {
    if (!e.file().empty()) throw;
    throw LimitError(e.message(), e.limit(), e.bound(), name);
  }
}

PolygonSet load_text(std::string_view text, Format format, bool sniff_json, const std::string& name) {
  switch (format) {
    case Format::Poly: return io_detail::parse_poly(text, name);
    case Format::Wkt: return io_detail::parse_wkt(text, name);
    case Format::GeoJson: return io_detail::geojson_from_json(io_detail::parse_json(text, name), name);
    case Format::ShapeJson: {
      const nlohmann::json doc = io_detail::parse_json(text, name);
      if (sniff_json && io_detail::looks_like_geojson(doc)) return io_detail::geojson_from_json(doc, name);
      return io_detail::shape_json_from_json(doc, name);
    }
    case Format::Auto:
    case Format::Image: break;
  }
  throw InputError("internal: no text reader for this format", name);
}

}  // namespace

Format format_from_path(const std::string& path) {
  const std::string ext = io_detail::to_lower(std::filesystem::path(path).extension().string());
  for (const auto& e : kExtensions)
    if (e.name == ext) return e.format;
  std::string known;
  for (const auto& e : kExtensions) known += (known.empty() ? "" : " ") + std::string(e.name);
  if (ext.empty())
    throw InputError("cannot tell the format without a file extension (known: " + known + ")", path);
  throw InputError("unknown file extension " + io_detail::quote_token(ext) + " (known: " + known + ")", path);
}

std::string format_name(Format format) {
  switch (format) {
    case Format::Auto: return "auto";
    case Format::Poly: return "poly";
    case Format::Wkt: return "wkt";
    case Format::GeoJson: return "geojson";
    case Format::ShapeJson: return "json";
    case Format::Image: return "image";
  }
  return "auto";
}

Format format_from_name(const std::string& name) {
  const std::string lower = io_detail::to_lower(name);
  if (lower == "auto") return Format::Auto;
  for (const auto& n : kNames)
    if (n.name == lower) return n.format;
  throw InputError("unknown format " + io_detail::quote_token(name) + " (known: auto poly wkt geojson json image)");
}

void io_detail::enforce_vertex_limit(const PolygonSet& polygons, std::size_t limit, const std::string& name) {
  std::size_t n = 0;
  for (const Polygon& p : polygons) n += p.vertex_count();
  check_vertex_count(n, limit, name);
}

namespace {

PolygonSet load_unchecked(const std::string& path, const LoadOptions& options, LoadReport& report) {
  const bool from_stdin = path == "-";
  const std::string name = from_stdin ? "<stdin>" : path;
  Format format = options.format;
  const bool sniff_json = format == Format::Auto;
  if (format == Format::Auto) {
    if (from_stdin) throw InputError("reading stdin needs an explicit format", name);
    format = format_from_path(path);
  }
  if (format == Format::Image) return load_image(path, name, options, report);
  const auto t0 = std::chrono::steady_clock::now();
  const std::string text = from_stdin ? io_detail::slurp(std::cin, name, options.max_input_bytes)
                                      : io_detail::read_file(path, options.max_input_bytes);
  PolygonSet out = load_text(text, format, sniff_json, name);
  report.read_ms = ms_since(t0);
  return out;
}

}  // namespace

PolygonSet load(const std::string& path, const LoadOptions& options) {
  LoadReport report;
  return load(path, options, report);
}

PolygonSet load(const std::string& path, const LoadOptions& options, LoadReport& report) {
  PolygonSet polygons = load_unchecked(path, options, report);
  io_detail::enforce_vertex_limit(polygons, options.max_vertices, path == "-" ? "<stdin>" : path);
  return polygons;
}

}  // namespace alphadecomp
