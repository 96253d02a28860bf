// The ASCII and 1-bit Netpbm variants (P1, P2, P4) that stb_image does not
// read; stb handles P5 and P6.
#pragma once
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace alphadecomp::detail {

struct GreyImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> light;  // 1 where the pixel is lighter than mid grey
};

// nullopt when the bytes are not P1, P2 or P4; throws InputError naming
// `name` when they are but are malformed, and LimitError when the header
// gives more than `max_pixels` pixels.
std::optional<GreyImage> decode_plain_netpbm(const unsigned char* bytes, std::size_t size, const std::string& name,
                                             std::uint64_t max_pixels);

}  // namespace alphadecomp::detail
