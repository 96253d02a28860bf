// Helpers shared by the readers and writers in src/read and src/write (not installed).
#pragma once
#include <cstddef>
#include <cstdint>
#include <iosfwd>
#include <string>
#include <string_view>

#include <nlohmann/json_fwd.hpp>

#include "alphadecomp/limits.hpp"
#include "alphadecomp/types.hpp"

namespace alphadecomp::io_detail {

// The whole stream, up to `limit` bytes: LimitError (max-input-bytes) once
// it holds more, InputError naming `name` when reading fails.
// `expected` is reserved first (the size of a regular file).
std::string slurp(std::istream& in, const std::string& name, std::uint64_t limit = kDefaultMaxInputBytes,
                  std::size_t expected = 0);

// The whole file at `path`: its size is checked against `limit` before
// reading when it has one (a regular file); pipes and devices are read
// through slurp(). InputError for a folder or a file that cannot be opened.
std::string read_file(const std::string& path, std::uint64_t limit);

// The text without a leading UTF-8 byte order mark.
std::string_view without_bom(std::string_view text);

// Parses one floating-point number starting exactly at text[pos] (an optional
// leading '+' is allowed, as strtod does). On success advances pos past it.
// Returns false, leaving pos alone, when no number starts there. `value` may
// come back non-finite ("inf", "nan", overflow): callers report that.
enum class NumberStatus { Ok, NotANumber, NotFinite, OutOfRange };
// " is not finite" or " is out of the range of a double", for messages.
const char* number_problem(NumberStatus status);
NumberStatus parse_number(std::string_view text, std::size_t& pos, double& value);

// A token as it may appear in an error message: quoted, printable ASCII only
// (other bytes as \xNN), cut to a few dozen characters.
std::string quote_token(std::string_view token);
// Replaces bytes that are not printable ASCII by \xNN.
std::string printable(std::string_view text);

std::string to_lower(std::string_view text);

// Drops closing vertices that repeat the first one, then insists on at
// least three vertices. `what` names the ring in the message ("chain 2").
void finish_ring(Ring& ring, const std::string& what, const std::string& name, int line);

// Shortest text that reads back to exactly `value` (std::to_chars).
void append_double(std::string& out, double value);

// JSON parsing with bounded nesting; errors carry the line of the fault.
nlohmann::json parse_json(std::string_view text, const std::string& name);
PolygonSet geojson_from_json(const nlohmann::json& doc, const std::string& name);
PolygonSet shape_json_from_json(const nlohmann::json& doc, const std::string& name);
// True for an object that looks like GeoJSON rather than shape-structure JSON.
bool looks_like_geojson(const nlohmann::json& doc);

// InputError "too many vertices: N > limit" naming `name` when the polygons
// hold more than `limit` vertices in all.
void enforce_vertex_limit(const PolygonSet& polygons, std::size_t limit, const std::string& name);

PolygonSet parse_poly(std::string_view text, const std::string& name);
PolygonSet parse_wkt(std::string_view text, const std::string& name);

}  // namespace alphadecomp::io_detail
