// Binary images: reading them and tracing the foreground into a polygon with
// holes along pixel edges, as the paper does for the MPEG-7 silhouettes.
#pragma once
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "alphadecomp/io.hpp"
#include "alphadecomp/types.hpp"

namespace alphadecomp {

// A thresholded image. foreground is row-major with row 0 at the top; a value
// of 1 marks a foreground pixel, 0 background.
struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> foreground;
};

// Reads a png, gif (first frame), bmp, pgm/ppm (P5, P6) with stb_image, or a
// plain Netpbm P1, P2 or P4 file. Pixels are split at mid grey (8-bit value
// >= 128 is light); if the image has real transparency (any alpha < 128),
// opaque/transparent is the split instead. The class that covers the strict
// majority of border pixels is the background (ties: dark, or transparent,
// is background). `invert` swaps foreground and background after that
// decision. Throws InputError naming the file when it cannot be read or is
// truncated (a PNG, GIF, BMP or Netpbm file whose pixel data ends early), and
// LimitError when the file is larger than options.max_input_bytes or its
// header gives more than options.max_image_pixels pixels (checked before
// decoding). "-" reads stdin.
Image read_image(const std::string& path, const LoadOptions& options);
Image read_image(const std::string& path, bool invert = false);
// The same for an image already in memory; `name` is used in error messages.
Image decode_image(const unsigned char* bytes, std::size_t size, const std::string& name, bool invert = false,
                   std::uint64_t max_pixels = kDefaultMaxImagePixels);

// Coordinates are pixel corners with x right and y UP: pixel (col, row) covers
// [col, col+1] x [H-row-1, H-row]. Foreground is 8-connected, background (and
// so every hole) 4-connected. The boundary follows pixel edges with each
// straight run as one edge; the area equals the pixel count exactly. Where two
// pixels of one component touch only at a corner the boundary would touch
// itself; the tracer keeps the polygon simple there (docs/algorithm.md, "Diagonal pinches").
// Outer boundary CCW, holes CW, rings start at their lexicographically
// smallest vertex.

// The largest foreground component (by pixel count) with its holes.
// Throws InputError "no foreground" for an image without foreground pixels,
// and InputError for a buffer that does not match width x height or a side
// longer than 2^22 pixels (where the pinch vertices would leave the grid).
// Throws LimitError (max-vertices) as soon as the traced boundaries hold
// more than `max_vertices` vertices in all.
Polygon trace(const Image& image, std::size_t max_vertices = SIZE_MAX);
// The same, and how many other components there are and their pixels in all
// (what trace() leaves out).
Polygon trace(const Image& image, std::size_t& components_left_out, std::size_t& pixels_left_out,
              std::size_t max_vertices = SIZE_MAX);
// Every foreground component, largest first (ties: first in scan order).
std::vector<Polygon> trace_all(const Image& image, std::size_t max_vertices = SIZE_MAX);
// Pixel count of the component that trace() returns (0 for no foreground).
std::size_t largest_component_pixels(const Image& image);

}  // namespace alphadecomp
