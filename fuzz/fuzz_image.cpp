// libFuzzer target: decode_image() and trace_all() on arbitrary bytes; every
// traced component must be a valid input for normalize().
#include "fuzz_util.hpp"
#include "alphadecomp/trace.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace alphadecomp;
  Image image;
  try {
    image = decode_image(data, size, "fuzz", size > 0 && (data[0] & 1) != 0);
  } catch (const InputError&) {
    return 0;
  } catch (const LimitError&) {
    return 0;  // a header that promises more pixels than the limit
  }
  if (image.foreground.size() != static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height))
    fuzz::finding("decode_image: buffer does not match width x height");
  std::vector<Polygon> components;
  try {
    components = trace_all(image);
  } catch (const InputError&) {
    return 0;  // "no foreground"
  }
  std::size_t pixels = 0;
  for (std::uint8_t v : image.foreground) pixels += v;
  double traced = 0;
  for (const Polygon& p : components) traced += area(p);
  // Tracing follows pixel edges, so the areas add up to the pixel count exactly.
  if (traced != static_cast<double>(pixels)) fuzz::finding("trace_all: area differs from the pixel count");
  fuzz::normalize_each(components);
  return 0;
}
