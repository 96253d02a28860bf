// Reading polygons from files and writing them back, inputs and outputs.
// Readers return the polygons as written, without repair: closing
// repeated vertices are dropped, nothing else is changed. normalize() does the
// rest. Every reader throws InputError (file, line, vertex) on malformed input
// and never anything else; see docs/formats.md for what each format accepts.
#pragma once
#include <cstddef>
#include <cstdint>
#include <exception>
#include <iosfwd>
#include <string>
#include <vector>

#include "alphadecomp/limits.hpp"
#include "alphadecomp/types.hpp"

namespace alphadecomp {

enum class Format { Auto, Poly, Wkt, GeoJson, ShapeJson, Image };

// What to read and how much of it (limits.hpp): load() throws LimitError
// for an input over a limit, checked before the memory is taken.
struct LoadOptions {
  Format format = Format::Auto;
  bool invert = false;  // images only: swap foreground and background
  // Vertices of all polygons of the file together (images: counted while
  // tracing), so hostile input cannot exhaust memory in the later stages.
  std::size_t max_vertices = kDefaultMaxVertices;
  // Bytes of the file, from its size before reading; a pipe or a device
  // (stdin, a FIFO, /dev/zero) is read no further than this.
  std::uint64_t max_input_bytes = kDefaultMaxInputBytes;
  // Pixels of an image, from its header before decoding.
  std::uint64_t max_image_pixels = kDefaultMaxImagePixels;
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
// format. A UTF-8 byte order mark at the start of a text file is skipped. With Format::Auto a .json file that holds GeoJSON (an object with a
// "type" and no "points") is read as GeoJSON. An image yields its largest
// foreground component with holes.
PolygonSet load(const std::string& path, const LoadOptions& options = {});

// What load() measured on the way, and what an image held beyond its largest
// component.
struct LoadReport {
  double read_ms = 0;   // reading and parsing; for an image, reading and decoding
  double trace_ms = 0;  // tracing an image
  std::size_t components_left_out = 0;
  std::size_t pixels_left_out = 0;
};
PolygonSet load(const std::string& path, const LoadOptions& options, LoadReport& report);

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

// One output of a run: where it goes ("-" is stdout) and what it holds.
struct OutputFile {
  std::string path;
  std::string content;
};

// Writes every output of one run, or none. Each file is first written to a
// temporary file in its target's folder, and only when all are written are
// they renamed over their targets, so readers never see a half-written file
// and a failure leaves every target as it was. An output that is a symlink
// is written through it (the link stays, its target gets the content); a
// file that is replaced keeps its permissions; a target that is a device or
// a FIFO (/dev/null, /dev/stdout) is written in place; "-" is written last.
// Throws InputError naming the path (check_output_paths() first).
void write_outputs(const std::vector<OutputFile>& outputs);
// InputError when two outputs are the same file (after following symlinks;
// also two "-"), or an output is one of `inputs`: the checks of
// write_outputs(), for a caller to run before computing anything.
void check_output_paths(const std::vector<std::string>& outputs, const std::vector<std::string>& inputs);
// write_outputs() of one file ("-" names a file here, not stdout).
void write_file_atomic(const std::string& path, const std::string& content);

// Writes by extension: .poly, .wkt, .geojson. Throws InputError otherwise.
void save(const std::string& path, const PolygonSet& polygons);

}  // namespace alphadecomp
