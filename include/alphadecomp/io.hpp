// Reading polygons from files and writing them back (issue 2, "Inputs" and
// "Outputs"). Readers return the polygons as written, without repair: closing
// repeated vertices are dropped, nothing else is changed. normalize() does the
// rest. Every reader throws InputError (file, line, vertex) on malformed input
// and never anything else; see docs/formats.md for what each format accepts.
#pragma once
#include <cstddef>
#include <exception>
#include <iosfwd>
#include <string>
#include <vector>

#include "alphadecomp/types.hpp"

namespace alphadecomp {

enum class Format { Auto, Poly, Wkt, GeoJson, ShapeJson, Image };

struct LoadOptions {
  Format format = Format::Auto;
  bool invert = false;  // images only: swap foreground and background
  // load() refuses a file whose polygons hold more vertices than this in all
  // ("too many vertices: N > limit"), so hostile input cannot exhaust memory
  // in the later stages.
  std::size_t max_vertices = 2000000;
};

// The format for a path's extension, case-insensitive: .poly, .wkt, .geojson,
// .json (shape-structure JSON), .png/.gif/.pgm/.bmp (image). Throws InputError
// for any other extension.
Format format_from_path(const std::string& path);

// "poly", "wkt", "geojson", "json", "image" (as accepted by format_from_name).
std::string format_name(Format format);
// Inverse of format_name, case-insensitive; also accepts "shapejson". Throws
// InputError for an unknown name.
Format format_from_name(const std::string& name);

// Reads every polygon in the file. "-" reads stdin and needs an explicit
// format. With Format::Auto a .json file that holds GeoJSON (an object with a
// "type" and no "points") is read as GeoJSON. An image yields its largest
// foreground component with holes.
PolygonSet load(const std::string& path, const LoadOptions& options = {});

// The readers behind load(); `name` only appears in error messages.
PolygonSet read_poly(std::istream& in, const std::string& name);
PolygonSet read_wkt(std::istream& in, const std::string& name);
PolygonSet read_geojson(std::istream& in, const std::string& name);
PolygonSet read_shape_json(std::istream& in, const std::string& name);

// One feature of a GeoJSON document, read on its own.
struct GeoJsonFeature {
  std::size_t index = 0;     // its place in the FeatureCollection: "features[index]"
  std::string id;            // its "id" as JSON text; "" when it has none
  std::string properties;    // its "properties" as JSON text (an object or "null"); "" when absent
  PolygonSet polygons;       // as written; empty when `error` is set
  std::exception_ptr error;  // the InputError that reading its geometry raised, naming the feature
};

// Every feature of a GeoJSON FeatureCollection, each read on its own, so that
// a feature whose geometry cannot be read fails alone; a lone Feature or
// geometry is one feature (index 0). Throws InputError for text that is not
// JSON, or JSON that is not GeoJSON, or a collection without a "features" array.
std::vector<GeoJsonFeature> read_geojson_features(std::istream& in, const std::string& name);

// Writers. Outer boundaries are written CCW and holes CW (reversed in place
// when needed, keeping the first vertex); coordinates use the shortest text
// that reads back to the same double, so reading a written set gives back the
// same vertices. Non-finite coordinates throw InputError.
std::string to_poly(const PolygonSet& polygons);
// POLYGON for one polygon, MULTIPOLYGON otherwise (POLYGON EMPTY for none).
std::string to_wkt(const PolygonSet& polygons);
// A FeatureCollection with one Polygon feature per polygon.
std::string to_geojson(const PolygonSet& polygons);

// Writes through a temporary file in the same directory and renames it over
// `path`, so readers never see a half-written file. Throws InputError.
void write_file_atomic(const std::string& path, const std::string& content);

// Writes by extension: .poly, .wkt, .geojson. Throws InputError otherwise.
void save(const std::string& path, const PolygonSet& polygons);

}  // namespace alphadecomp
