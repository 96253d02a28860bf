// P1 (ASCII bitmap), P2 (ASCII greymap) and P4 (packed bitmap).
#include "trace/image_netpbm.hpp"

#include <cctype>
#include <limits>

#include "alphadecomp/errors.hpp"
#include "alphadecomp/limits.hpp"

namespace alphadecomp::detail {
namespace {

class Reader {
 public:
  Reader(const unsigned char* bytes, std::size_t size, const std::string& name) : p_(bytes), size_(size), name_(name) {}

  // The next unsigned decimal; comments run from '#' to the end of the line.
  // P1 allows pixels without separators, so `single_digit` reads one digit.
  unsigned long number(const char* what, bool single_digit = false) {
    skip_space_and_comments();
    if (pos_ >= size_ || !std::isdigit(p_[pos_])) throw InputError(std::string("netpbm: missing ") + what, name_);
    unsigned long v = 0;
    do {
      v = v * 10 + static_cast<unsigned long>(p_[pos_++] - '0');
      if (v > static_cast<unsigned long>(std::numeric_limits<int>::max())) {
        throw InputError(std::string("netpbm: ") + what + " is too large", name_);
      }
    } while (!single_digit && pos_ < size_ && std::isdigit(p_[pos_]));
    return v;
  }
  // P4: exactly one whitespace byte separates the header from the bits.
  const unsigned char* binary_body(std::size_t bytes) {
    ++pos_;
    if (pos_ > size_ || size_ - pos_ < bytes) throw InputError("netpbm: truncated pixel data", name_);
    return p_ + pos_;
  }

 private:
  void skip_space_and_comments() {
    while (pos_ < size_) {
      if (p_[pos_] == '#') {
        while (pos_ < size_ && p_[pos_] != '\n') ++pos_;
      } else if (std::isspace(p_[pos_])) {
        ++pos_;
      } else {
        return;
      }
    }
  }

  const unsigned char* p_;
  std::size_t size_;
  std::size_t pos_ = 2;  // after the magic number
  const std::string& name_;
};

}  // namespace

std::optional<GreyImage> decode_plain_netpbm(const unsigned char* bytes, std::size_t size, const std::string& name,
                                             std::uint64_t max_pixels) {
  if (size < 2 || bytes[0] != 'P' || (bytes[1] != '1' && bytes[1] != '2' && bytes[1] != '4')) return std::nullopt;
  const char kind = static_cast<char>(bytes[1]);
  Reader in(bytes, size, name);
  GreyImage g;
  g.width = static_cast<int>(in.number("width"));
  g.height = static_cast<int>(in.number("height"));
  if (g.width == 0 || g.height == 0) throw InputError("netpbm: image has no pixels", name);
  const auto w = static_cast<std::size_t>(g.width);
  const auto h = static_cast<std::size_t>(g.height);
  // Every pixel takes at least one byte in P1 and P2, and one bit in P4:
  // refuse a header that promises more before allocating the raster.
  const std::size_t least = kind == '4' ? (w + 7) / 8 * h : w * h;
  if (w > size * 8 || h > size * 8 || least > size) throw InputError("netpbm: truncated pixel data", name);
  check_image_pixels(w, h, max_pixels, name);
  g.light.resize(w * h);
  if (kind == '1') {
    // Bitmaps store 1 for black.
    for (auto& v : g.light) {
      const unsigned long bit = in.number("pixel", true);
      if (bit > 1) throw InputError("netpbm: a P1 pixel must be 0 or 1, found " + std::to_string(bit), name);
      v = bit == 0 ? 1 : 0;
    }
  } else if (kind == '2') {
    const unsigned long maxval = in.number("maximum value");
    if (maxval == 0 || maxval > 65535) throw InputError("netpbm: maximum value must be 1..65535", name);
    for (auto& v : g.light) {
      const unsigned long grey = in.number("pixel");
      if (grey > maxval) throw InputError("netpbm: pixel value above the maximum", name);
      v = 2 * grey > maxval ? 1 : 0;  // the same mid-grey rule as 8-bit images
    }
  } else {
    const std::size_t row_bytes = (w + 7) / 8;
    const unsigned char* bits = in.binary_body(row_bytes * h);
    for (std::size_t row = 0; row < h; ++row) {
      for (std::size_t col = 0; col < w; ++col) {
        const bool black = (bits[row * row_bytes + col / 8] >> (7 - col % 8)) & 1;
        g.light[row * w + col] = black ? 0 : 1;
      }
    }
  }
  return g;
}

}  // namespace alphadecomp::detail
