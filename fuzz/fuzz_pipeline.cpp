// libFuzzer target: the whole pipeline on small polygons, byte-coded as in
// pipeline_bytes.hpp. Whatever normalize() accepts must decompose without an
// exception, and check() must accept the decomposition.
#include <vector>

#include "fuzz_util.hpp"
#include "pipeline_bytes.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace alphadecomp;
  if (size < 7) return 0;
  std::vector<Shape> shapes;
  try {
    shapes = normalize_all(fuzz::polygon_from_bytes(data, size));
  } catch (const InputError&) {
    return 0;
  }
  Options options;
  options.features.engine = fuzz::engine_from_bytes(data, size);
  for (const Shape& shape : shapes) {
    const Result r = decompose(shape, options);
    const std::string problem = check(shape, r.features, r.decomposition, options.decompose);
    if (!problem.empty()) fuzz::finding("check: " + problem);
  }
  return 0;
}
