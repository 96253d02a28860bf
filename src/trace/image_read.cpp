// Reading binary images with stb_image (and plain Netpbm) and deciding which
// colour is the shape.
#include <stb/stb_image.h>

#include <cstdint>
#include <cstdlib>
#include <iostream>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "alphadecomp/errors.hpp"
#include "alphadecomp/limits.hpp"
#include "alphadecomp/trace.hpp"
#include "io/io_detail.hpp"
#include "trace/image_netpbm.hpp"

namespace alphadecomp {
namespace {

constexpr int kMidGrey = 128;

struct StbDeleter {
  void operator()(unsigned char* p) const { stbi_image_free(p); }
};

// One bit per pixel before the background is known: "light" for grey images,
// "opaque" for images with real transparency. Transparency wins because a
// transparent canvas is the background whatever colour stb assigns to it.
std::vector<std::uint8_t> classify(const unsigned char* grey_alpha, std::size_t pixels) {
  bool has_transparency = false;
  for (std::size_t i = 0; i < pixels && !has_transparency; ++i) {
    has_transparency = grey_alpha[2 * i + 1] < kMidGrey;
  }
  const int channel = has_transparency ? 1 : 0;
  std::vector<std::uint8_t> bit(pixels);
  for (std::size_t i = 0; i < pixels; ++i) bit[i] = grey_alpha[2 * i + channel] >= kMidGrey ? 1 : 0;
  return bit;
}

// The class covering the strict majority of border pixels is the background;
// on a tie the "0" class (dark) is, which matches white-on-black silhouettes.
bool border_is_class_one(const std::vector<std::uint8_t>& bit, int w, int h) {
  std::size_t ones = 0;
  std::size_t total = 0;
  auto count = [&](int col, int row) {
    ones += bit[static_cast<std::size_t>(row) * static_cast<std::size_t>(w) + static_cast<std::size_t>(col)];
    ++total;
  };
  for (int col = 0; col < w; ++col) {
    count(col, 0);
    if (h > 1) count(col, h - 1);
  }
  for (int row = 1; row + 1 < h; ++row) {
    count(0, row);
    if (w > 1) count(w - 1, row);
  }
  return 2 * ones > total;
}

}  // namespace

namespace {

// Applies the border rule to light/dark (or opaque/transparent) classes.
Image choose_foreground(int w, int h, std::vector<std::uint8_t> classes, bool invert) {
  Image image;
  image.width = w;
  image.height = h;
  image.foreground = std::move(classes);
  const bool foreground_is_one = !border_is_class_one(image.foreground, w, h) != invert;
  if (!foreground_is_one) {
    for (auto& v : image.foreground) v ^= 1;
  }
  return image;
}

}  // namespace

namespace {

std::uint32_t le16(const unsigned char* p) { return p[0] | (static_cast<std::uint32_t>(p[1]) << 8); }
std::uint32_t le32(const unsigned char* p) { return le16(p) | (le16(p + 2) << 16); }

// stb_image decodes a GIF or BMP whose data ends early without complaint,
// filling the rest with background. These walk the structure first.

// The first frame of a GIF is complete when the chain of data sub-blocks of
// its image descriptor ends with its empty block inside the file.
void check_gif_complete(const unsigned char* b, std::size_t size, const std::string& name) {
  if (size < 13 || b[0] != 'G' || b[1] != 'I' || b[2] != 'F') return;  // stb reports it
  std::size_t pos = 13;
  auto colour_table = [](unsigned packed) { return (packed & 0x80) != 0 ? std::size_t{3} << ((packed & 7) + 1) : 0; };
  auto truncated = [&] { throw InputError("gif: truncated image data", name); };
  auto skip_sub_blocks = [&] {
    for (;;) {
      if (pos >= size) truncated();
      const std::size_t n = b[pos++];
      if (n == 0) return;
      if (size - pos < n) truncated();
      pos += n;
    }
  };
  pos += colour_table(b[10]);
  for (;;) {
    if (pos >= size) truncated();
    const unsigned char block = b[pos++];
    if (block == 0x21) {  // extension: label, then sub-blocks
      if (pos >= size) truncated();
      ++pos;
      skip_sub_blocks();
    } else if (block == 0x2C) {  // image descriptor, colour table, LZW code size, data
      if (size - pos < 9) truncated();
      const unsigned packed = b[pos + 8];
      pos += 9;
      const std::size_t table = colour_table(packed);
      if (size - pos < table + 1) truncated();
      pos += table + 1;
      skip_sub_blocks();
      return;
    } else {
      return;  // a trailer or junk before any image: stb reports it
    }
  }
}

// An uncompressed BMP holds every row, padded to 4 bytes, after its offset.
void check_bmp_complete(const unsigned char* b, std::size_t size, const std::string& name) {
  if (size < 2 || b[0] != 'B' || b[1] != 'M') return;
  if (size < 18) throw InputError("bmp: truncated header", name);
  const std::uint64_t offset = le32(b + 10);
  const std::uint32_t header = le32(b + 14);
  if (size - 14 < header) throw InputError("bmp: truncated header", name);
  std::uint64_t width = 0, height = 0, bits = 0, compression = 0;
  if (header == 12) {
    width = le16(b + 18);
    height = le16(b + 20);
    bits = le16(b + 24);
  } else if (header >= 40) {
    width = static_cast<std::uint64_t>(std::abs(static_cast<std::int64_t>(static_cast<std::int32_t>(le32(b + 18)))));
    height = static_cast<std::uint64_t>(std::abs(static_cast<std::int64_t>(static_cast<std::int32_t>(le32(b + 22)))));
    bits = le16(b + 28);
    compression = le32(b + 30);
  } else {
    return;
  }
  // Run-length encoded BMPs (1, 2) have no fixed size; stb does not read them.
  if (compression == 1 || compression == 2 || bits == 0 || width == 0 || height == 0) return;
  const std::uint64_t row = (width * bits + 31) / 32 * 4;
  if (offset > size || row > (size - offset) / height) throw InputError("bmp: truncated pixel data", name);
}

}  // namespace

Image decode_image(const unsigned char* bytes, std::size_t size, const std::string& name, bool invert,
                   std::uint64_t max_pixels) {
  if (bytes == nullptr || size == 0) throw InputError("image file is empty", name);
  if (size > static_cast<std::size_t>(std::numeric_limits<int>::max())) throw InputError("image file is too large", name);
  if (auto plain = detail::decode_plain_netpbm(bytes, size, name, max_pixels)) {
    return choose_foreground(plain->width, plain->height, std::move(plain->light), invert);
  }
  int w = 0;
  int h = 0;
  int channels = 0;
  // The header alone, before anything the size of the image is allocated.
  if (stbi_info_from_memory(bytes, static_cast<int>(size), &w, &h, &channels) == 0 || w <= 0 || h <= 0) {
    const char* reason = stbi_failure_reason();
    throw InputError(std::string("cannot decode image: ") + (reason ? reason : "unknown format"), name);
  }
  // Binary Netpbm stores every pixel uncompressed: a header that promises more
  // pixels than the file holds is truncated, and decoding it would allocate
  // (and trace) the whole promised raster from a few bytes.
  if (size >= 2 && bytes[0] == 'P' && (bytes[1] == '5' || bytes[1] == '6') && channels > 0 &&
      (static_cast<std::size_t>(w) > size ||
       static_cast<std::size_t>(w) * static_cast<std::size_t>(h) > size / static_cast<std::size_t>(channels))) {
    throw InputError("netpbm: truncated pixel data", name);
  }
  check_gif_complete(bytes, size, name);
  check_bmp_complete(bytes, size, name);
  check_image_pixels(static_cast<std::uint64_t>(w), static_cast<std::uint64_t>(h), max_pixels, name);
  std::unique_ptr<unsigned char, StbDeleter> data(
      stbi_load_from_memory(bytes, static_cast<int>(size), &w, &h, &channels, 2));
  if (!data) {
    const char* reason = stbi_failure_reason();
    throw InputError(std::string("cannot decode image: ") + (reason ? reason : "unknown format"), name);
  }
  if (w <= 0 || h <= 0) throw InputError("image has no pixels", name);
  const std::size_t pixels = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
  return choose_foreground(w, h, classify(data.get(), pixels), invert);
}

Image read_image(const std::string& path, bool invert) {
  LoadOptions options;
  options.invert = invert;
  return read_image(path, options);
}

Image read_image(const std::string& path, const LoadOptions& options) {
  const bool from_stdin = path == "-";
  const std::string name = from_stdin ? "<stdin>" : path;
  const std::string bytes = from_stdin ? io_detail::slurp(std::cin, name, options.max_input_bytes)
                                       : io_detail::read_file(path, options.max_input_bytes);
  return decode_image(reinterpret_cast<const unsigned char*>(bytes.data()), bytes.size(), name, options.invert,
                      options.max_image_pixels);
}

}  // namespace alphadecomp
