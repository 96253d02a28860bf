// GeoJSON features of the parts of a decomposition (parts.hpp).
#include <algorithm>
#include <cmath>

#include <nlohmann/json.hpp>

#include "alphadecomp/errors.hpp"
#include "alphadecomp/parts.hpp"

namespace alphadecomp {
namespace {

using nlohmann::ordered_json;

ordered_json closed_ring(const Ring& r) {
  ordered_json out = ordered_json::array();
  for (const Point& p : r) out.push_back({p.x, p.y});
  if (!r.empty()) out.push_back({r.front().x, r.front().y});
  return out;
}

ordered_json polygon_geometry(const Polygon& p) {
  ordered_json rings = ordered_json::array({closed_ring(p.outer)});
  for (const Ring& h : p.holes) rings.push_back(closed_ring(h));
  return {{"type", "Polygon"}, {"coordinates", std::move(rings)}};
}

// The source's properties, those named like one of `ours` kept as
// "source_<name>" so that nothing of the source is lost.
ordered_json source_properties(const PartSource& source, std::initializer_list<const char*> ours) {
  if (source.properties.empty()) return ordered_json::object();
  ordered_json props;
  try {
    props = ordered_json::parse(source.properties);
  } catch (const ordered_json::exception&) {
    throw InputError("the source's properties are not JSON");
  }
  if (props.is_null()) return ordered_json::object();
  if (!props.is_object()) throw InputError("the source's properties are not a JSON object");
  ordered_json out = ordered_json::object();
  for (auto& [key, value] : props.items()) {
    std::string name = key;
    while (std::find_if(ours.begin(), ours.end(), [&](const char* o) { return name == o; }) != ours.end() ||
           (name != key && props.contains(name)) || out.contains(name))
      name = "source_" + name;
    out[name] = value;
  }
  return out;
}

ordered_json feature(const PartSource& source, ordered_json properties, ordered_json geometry) {
  ordered_json f = {{"type", "Feature"}};
  if (!source.id.empty()) {
    try {
      f["id"] = ordered_json::parse(source.id);
    } catch (const ordered_json::exception&) {
      throw InputError("the source's id is not JSON");
    }
  }
  f["properties"] = std::move(properties);
  f["geometry"] = std::move(geometry);
  return f;
}

}  // namespace

std::string part_features(const std::vector<Part>& parts, const PartSource& source, std::size_t first_part) {
  const ordered_json base = source_properties(source, {"part", "area", "concavity", "cuts"});
  std::string out;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const Part& p = parts[i];
    ordered_json props = base;
    props["part"] = first_part + i;
    props["area"] = p.area;
    props["concavity"] = std::isfinite(p.concavity) ? ordered_json(p.concavity) : ordered_json(nullptr);
    props["cuts"] = p.cuts;
    if (i > 0) out += ",\n";
    out += feature(source, std::move(props), polygon_geometry(p.simple)).dump();
  }
  return out;
}

std::string failed_feature(const PartSource& source, const std::string& error) {
  ordered_json props = source_properties(source, {"error"});
  props["error"] = error;
  return feature(source, std::move(props), nullptr).dump(-1, ' ', false, ordered_json::error_handler_t::replace);
}

}  // namespace alphadecomp
