// The checks behind limits.hpp: one wording for every limit, in one place.
#include "alphadecomp/limits.hpp"

#include <cmath>
#include <cstdio>

#include "alphadecomp/errors.hpp"

namespace alphadecomp {
namespace {

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

}  // namespace

void check_input_bytes(std::uint64_t bytes, std::uint64_t limit, const std::string& file) {
  if (bytes > limit)
    throw LimitError("input is too large: " + std::to_string(bytes) + " bytes", "max-input-bytes", limit, file);
}

void check_image_pixels(std::uint64_t width, std::uint64_t height, std::uint64_t limit, const std::string& file) {
  // Sides of decoders are ints, so the product cannot wrap.
  const std::uint64_t pixels = width * height;
  if (pixels > limit)
    throw LimitError("image is too large: " + std::to_string(width) + " x " + std::to_string(height) + " = " +
                         std::to_string(pixels) + " pixels",
                     "max-image-pixels", limit, file);
}

void check_vertex_count(std::uint64_t vertices, std::uint64_t limit, const std::string& file) {
  if (vertices > limit)
    throw LimitError("too many vertices: " + std::to_string(vertices), "max-vertices", limit, file);
}

void check_alpha_value(double alpha, const char* what) {
  if (!std::isfinite(alpha) || alpha <= 0)
    throw InputError(std::string(what) + " must be a positive number, got " + number(alpha));
  if (alpha < kMinAlpha || alpha > kMaxAlpha)
    throw InputError(std::string(what) + " must be from " + number(kMinAlpha) + " to " + number(kMaxAlpha) +
                     " (a fraction of D), got " + number(alpha));
}

void check_alpha_range(double alpha_min, double alpha_max) {
  check_alpha_value(alpha_min, "alpha_min");
  check_alpha_value(alpha_max, "alpha_max");
  if (alpha_max < alpha_min)
    throw InputError("alpha_max " + number(alpha_max) + " is below alpha_min " + number(alpha_min));
}

void check_sample_count(std::uint64_t samples, std::uint64_t vertices) {
  if (samples > static_cast<std::uint64_t>(kMaxAlphaSamples))
    throw InputError(std::to_string(samples) + " alpha samples are more than the " +
                     std::to_string(kMaxAlphaSamples) + " supported");
  if (samples * vertices > kMaxSampleVertices)
    throw InputError(std::to_string(samples) + " alpha samples of a shape with " + std::to_string(vertices) +
                     " vertices are more than the " + std::to_string(kMaxSampleVertices) +
                     " sample-vertices supported; use fewer samples");
}

void check_bridge_count(std::uint64_t bridges, std::uint64_t samples) {
  if (bridges > kMaxBridges)
    throw InputError("the bridges of " + std::to_string(samples) + " alpha samples are more than the " +
                     std::to_string(kMaxBridges) + " supported; use fewer samples or a narrower alpha range");
}

}  // namespace alphadecomp
