// Shared by the libFuzzer targets: what counts as a finding. A reader may
// refuse its input with InputError (or LimitError, over a resource limit) and
// nothing else; a shape it accepts goes through normalize(), which may refuse
// it with InputError. Any other exception escapes, and libFuzzer reports it
// as a crash.
#pragma once
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstdio>
#include <string>

#include "alphadecomp/alphadecomp.hpp"

namespace alphadecomp::fuzz {

// Big inputs only slow the fuzzer down without reaching new code.
inline constexpr std::size_t kMaxNormalizeVertices = 4000;

[[noreturn]] inline void finding(const std::string& what) {
  std::fprintf(stderr, "FUZZ FINDING: %s\n", what.c_str());
  std::abort();
}

// normalize_all() on every polygon that is small enough; InputError is the
// accepted way to refuse. Shapes it returns must be valid input for the rest.
inline void normalize_each(const PolygonSet& polygons) {
  for (const Polygon& p : polygons) {
    if (p.vertex_count() > kMaxNormalizeVertices) continue;
    try {
      for (const Shape& s : normalize_all(p)) {
        if (!(s.diameter > 0)) finding("normalize returned a shape with diameter <= 0");
        if (s.polygon.outer.size() < 3) finding("normalize returned an outer ring with < 3 vertices");
      }
    } catch (const InputError&) {
    }
  }
}

template <class Reader>
void read_then_normalize(const std::uint8_t* data, std::size_t size, Reader reader) {
  PolygonSet polygons;
  try {
    polygons = reader(std::string(reinterpret_cast<const char*>(data), size));
  } catch (const InputError&) {
    return;
  } catch (const LimitError&) {
    return;
  }
  normalize_each(polygons);
}

}  // namespace alphadecomp::fuzz
