#include "io/io_detail.hpp"

#include <array>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cstdint>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <istream>
#include <system_error>

#include "alphadecomp/errors.hpp"

namespace alphadecomp::io_detail {

std::string slurp(std::istream& in, const std::string& name, std::uint64_t limit, std::size_t expected) {
  std::string text;
  // A file of known size is read straight into the text. The chunk serves
  // pipes, devices and a file that grew since its size was taken; it is not
  // zeroed, so that only the part a read fills is touched (zeroing it cost
  // 16 fresh stack pages a run).
  if (expected > 0) {
    text.resize(expected);
    in.read(text.data(), static_cast<std::streamsize>(expected));
    text.resize(static_cast<std::size_t>(in.gcount()));
  }
  std::array<char, 1 << 16> chunk;
  while (in) {
    in.read(chunk.data(), static_cast<std::streamsize>(chunk.size()));
    text.append(chunk.data(), static_cast<std::size_t>(in.gcount()));
    // A pipe or a device has no size to check first: stop one chunk past it.
    if (text.size() > limit)
      throw LimitError("input is too large", "max-input-bytes", limit, name);
  }
  if (in.bad()) throw InputError("read error", name);
  return text;
}

std::string read_file(const std::string& path, std::uint64_t limit) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (std::filesystem::is_directory(status)) throw InputError("is a directory, not a file", path);
  std::uint64_t size = 0;
  if (std::filesystem::is_regular_file(status)) {
    size = std::filesystem::file_size(path, ec);
    if (!ec) check_input_bytes(size, limit, path);
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(std::string("cannot open: ") + std::strerror(errno), path);
  return slurp(in, path, limit, static_cast<std::size_t>(size));
}

std::string_view without_bom(std::string_view text) {
  constexpr std::string_view kBom = "\xEF\xBB\xBF";
  if (text.substr(0, kBom.size()) == kBom) text.remove_prefix(kBom.size());
  return text;
}

NumberStatus parse_number(std::string_view text, std::size_t& pos, double& value) {
  std::size_t start = pos;
  // from_chars rejects the '+' that strtod (and so ACD2D's istream) accepts.
  if (start < text.size() && text[start] == '+') {
    ++start;
    if (start >= text.size() || !(std::isdigit(static_cast<unsigned char>(text[start])) || text[start] == '.'))
      return NumberStatus::NotANumber;
  }
  const char* first = text.data() + start;
  const char* last = text.data() + text.size();
  // Most coordinates of traced outlines are small integers: read exactly, as
  // from_chars would (below 10^15 every integer is a double), in a few
  // instructions a digit.
  {
    const char* d = first;
    const bool negative = d < last && *d == '-';
    if (negative) ++d;
    std::int64_t n = 0;
    const char* digits = d;
    while (d < last && d - digits < 15 && *d >= '0' && *d <= '9') n = n * 10 + (*d++ - '0');
    const bool more = d < last && ((*d >= '0' && *d <= '9') || *d == '.' || *d == 'e' || *d == 'E');
    if (d > digits && !more) {
      value = negative ? -static_cast<double>(n) : static_cast<double>(n);
      pos = static_cast<std::size_t>(d - text.data());
      return NumberStatus::Ok;
    }
  }
  auto [ptr, ec] = std::from_chars(first, last, value, std::chars_format::general);
  if (ptr == first) return NumberStatus::NotANumber;
  pos = static_cast<std::size_t>(ptr - text.data());
  if (ec == std::errc::result_out_of_range) return NumberStatus::OutOfRange;
  if (!std::isfinite(value)) return NumberStatus::NotFinite;
  return NumberStatus::Ok;
}

const char* number_problem(NumberStatus status) {
  return status == NumberStatus::OutOfRange ? " is out of the range of a double" : " is not finite";
}

std::string printable(std::string_view text) {
  static constexpr char kHex[] = "0123456789abcdef";
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    auto u = static_cast<unsigned char>(c);
    if (u >= 0x20 && u < 0x7f) {
      out += c;
    } else {
      out += "\\x";
      out += kHex[u >> 4];
      out += kHex[u & 15];
    }
  }
  return out;
}

std::string quote_token(std::string_view token) {
  constexpr std::size_t kMax = 40;
  bool cut = token.size() > kMax;
  return "'" + printable(token.substr(0, kMax)) + (cut ? "..." : "") + "'";
}

std::string to_lower(std::string_view text) {
  std::string out(text);
  for (char& c : out)
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  return out;
}

void finish_ring(Ring& ring, const std::string& what, const std::string& name, int line) {
  // Some shape-structure outlines repeat the closing point twice.
  while (ring.size() > 1 && ring.front() == ring.back()) ring.pop_back();
  if (ring.size() < 3)
    throw InputError(what + " has " + std::to_string(ring.size()) +
                         (ring.size() == 1 ? " vertex" : " vertices") + ", needs at least 3",
                     name, line);
}

void append_double(std::string& out, double value) {
  if (!std::isfinite(value)) throw InputError("cannot write a non-finite coordinate");
  std::array<char, 32> buf{};
  auto [ptr, ec] = std::to_chars(buf.data(), buf.data() + buf.size(), value);
  (void)ec;  // 32 bytes hold the longest shortest-form double
  out.append(buf.data(), ptr);
}

}  // namespace alphadecomp::io_detail
