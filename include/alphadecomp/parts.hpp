// The parts of a decomposition as a GIS or a notebook sees them: each
// component with its area, its own concavity and the cuts along its boundary,
// and GeoJSON features of them (batch's parts.geojson, Python's to_geojson()).
#pragma once
#include <cstddef>
#include <string>
#include <vector>

#include "alphadecomp/decompose.hpp"
#include "alphadecomp/geometry.hpp"

namespace alphadecomp {

struct Part {
  Polygon polygon;  // the component as split() gives it, outer CCW and holes CW
  // The same region as a valid OGC polygon: where a cut joins a hole to the
  // rest and the outer ring walks it twice, the ring is opened there into the
  // outer ring and the hole it went round; what GIS output writes.
  Polygon simple;
  double area = 0;  // of `simple`, in the input's units squared (summed about the shape's centre, for precision)
  // The part's own concavity: ACD's straight-line measure of the component
  // alone (max_component_concavity), as a fraction of the whole shape's D so
  // that it compares with tau; +infinity for a component that keeps a hole no
  // cut joins (ACD's measure does not apply to those).
  double concavity = 0;
  std::vector<std::size_t> cuts;  // indices into Decomposition::cuts of the cuts on its boundary, ascending
};

// One Part per component of `d`, in the components' (canonical) order.
std::vector<Part> describe_parts(const Shape& shape, const Decomposition& d);

// Moves each vertex of the parts that is an input vertex snapped to `grid`
// (normalisation puts every vertex on it) back onto that input vertex, so that
// the parts reproduce the input's own coordinates bit for bit; vertices that
// normalisation made (repairs, Steiner points) stay where they are. Both
// polygons of each part are moved and its area is taken again. `input` is
// what was normalised, before normalisation; where several input vertices
// snap to one grid point, the first in input order is used.
void restore_input_vertices(std::vector<Part>& parts, const Grid& grid, const PolygonSet& input);

// What the features written for the parts carry of the shape they came from.
struct PartSource {
  std::string id;          // JSON text of the source feature's "id"; "" for none
  std::string properties;  // JSON text of its "properties" (an object); "" or "null" for none
};

// One GeoJSON Feature per part, comma-separated without brackets, so that the
// parts of many shapes stream into one FeatureCollection. Each has the
// source's "id" when it has one, a Polygon geometry (RFC 7946 orientation,
// rings closed, every coordinate the shortest text that reads back to the
// same double), and as properties the source's properties followed by
// "part" (first_part + its index), "area", "concavity" (null for a part with
// holes) and "cuts". A source property with one of those four names is kept
// as "source_<name>". Throws InputError when `properties` is not a JSON object.
std::string part_features(const std::vector<Part>& parts, const PartSource& source, std::size_t first_part = 0);

// A Feature with a null geometry that records a shape that failed: the
// source's "id" and properties, with "error" (renamed like the part
// properties when the source has one).
std::string failed_feature(const PartSource& source, const std::string& error);

}  // namespace alphadecomp
