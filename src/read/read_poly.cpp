// The ACD2D .poly format (acd2d/POLY_FORMAT.txt): a chain count, then per
// chain a header "N out|in", N vertex lines and N 1-based indices giving the
// order of the chain's vertices.
#include <charconv>
#include <climits>
#include <cmath>
#include <istream>
#include <limits>
#include <memory>
#include <string_view>
#include <vector>

#include "alphadecomp/errors.hpp"
#include "alphadecomp/geometry.hpp"
#include "alphadecomp/io.hpp"
#include "io/io_detail.hpp"
#include "geometry/ring_locator.hpp"

namespace alphadecomp {
namespace io_detail {
namespace {

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

std::vector<std::string_view> split_words(std::string_view s) {
  std::vector<std::string_view> words;
  std::size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && is_space(s[i])) ++i;
    std::size_t start = i;
    while (i < s.size() && !is_space(s[i])) ++i;
    if (i > start) words.push_back(s.substr(start, i - start));
  }
  return words;
}

bool has_word(std::string_view s) {
  for (const char c : s)
    if (!is_space(c)) return true;
  return false;
}

bool parse_integer(std::string_view word, long long& value) {
  const char* first = word.data();
  const char* last = word.data() + word.size();
  if (first != last && *first == '+') ++first;
  auto [ptr, ec] = std::from_chars(first, last, value);
  return ec == std::errc() && ptr == last && first != last;
}

bool all_integers(const std::vector<std::string_view>& words) {
  long long v = 0;
  for (auto w : words)
    if (!parse_integer(w, v)) return false;
  return true;
}

bool is_chain_type(std::string_view word) {
  std::string w = to_lower(word);
  return w == "out" || w == "in";
}

// Lines with comments ('#' to the end of the line, anywhere) and blank lines
// removed. ACD2D only allows comments at the top; the format description
// itself uses trailing comments, so both are accepted.
class LineSource {
 public:
  explicit LineSource(std::string_view text) : text_(text) {}

  bool next(std::string_view& line) {
    while (pos_ < text_.size()) {
      std::size_t end = text_.find('\n', pos_);
      if (end == std::string_view::npos) end = text_.size();
      std::string_view raw = text_.substr(pos_, end - pos_);
      pos_ = end + 1;
      ++line_;
      if (std::size_t hash = raw.find('#'); hash != std::string_view::npos) raw = raw.substr(0, hash);
      if (has_word(raw)) {
        line = raw;
        return true;
      }
    }
    return false;
  }
  [[nodiscard]] int line() const { return line_; }

 private:
  std::string_view text_;
  std::size_t pos_ = 0;
  int line_ = 0;
};

struct Chain {
  bool outer = true;
  Ring ring;
  int line = 0;  // of the header
};

class PolyParser {
 public:
  PolyParser(std::string_view text, const std::string& name) : lines_(text), name_(name) {}

  PolygonSet parse() {
    const long long count = read_chain_count();
    std::vector<Chain> chains;
    // Content after the declared chains is ignored, as ACD2D ignores it
    // (acd2d's simple5.poly is hole3.poly with a chain count of 1).
    for (long long k = 1; k <= count; ++k) chains.push_back(read_chain(static_cast<int>(k), count));
    return assemble(chains);
  }

 private:
  [[noreturn]] void fail(const std::string& message, int vertex = -1) const {
    throw InputError(message, name_, lines_.line(), vertex);
  }

  long long read_chain_count() {
    std::string_view line;
    if (!lines_.next(line)) throw InputError("empty file: expected the number of chains", name_);
    auto words = split_words(line);
    long long count = 0;
    if (words.size() != 1 || !parse_integer(words[0], count))
      fail("expected the number of chains on the first line, found " + quote_token(line));
    if (count <= 0) fail("chain count " + std::to_string(count) + " must be at least 1");
    if (count > INT_MAX) fail("chain count " + std::to_string(count) + " is too large");
    return count;
  }

  Chain read_chain(int k, long long count) {
    const std::string chain = "chain " + std::to_string(k);
    std::string_view line;
    if (!lines_.next(line))
      fail("expected " + std::to_string(count) + " chains, found " + std::to_string(k - 1));
    Chain c;
    c.line = lines_.line();
    auto words = split_words(line);
    long long n = 0;
    if (words.size() != 2 || !parse_integer(words[0], n))
      fail(chain + ": expected a header 'N out' or 'N in', found " + quote_token(line));
    if (!is_chain_type(words[1]))
      fail(chain + ": type " + quote_token(words[1]) + " must be 'out' or 'in'");
    c.outer = to_lower(words[1]) == "out";
    if (n < 3) fail(chain + " has " + std::to_string(n) + " vertices, needs at least 3");
    if (n > INT_MAX)
      fail(chain + ": header claims " + std::to_string(n) + " vertices, more than the " +
           std::to_string(INT_MAX) + " supported");
    // No reserve(n): the header is not trusted until the vertex lines exist.
    Ring listed;
    for (long long i = 0; i < n; ++i) listed.push_back(read_vertex(chain, static_cast<int>(i), n));
    c.ring = apply_order(chain, listed);
    return c;
  }

  Point read_vertex(const std::string& chain, int i, long long n) {
    std::string_view line;
    // Built only on failure: this runs once per vertex.
    const auto short_count = [&] {
      return chain + ": expected " + std::to_string(n) + " vertex lines, found " + std::to_string(i);
    };
    if (!lines_.next(line)) fail(short_count());
    // Numbers are scanned like istream >> double, so "-6.64248.788605" is two
    // numbers, -6.64248 and .788605 (acd2d's bird.poly has such lines).
    double xy[2] = {0, 0};
    int found = 0;
    std::size_t pos = 0;
    while (true) {
      while (pos < line.size() && is_space(line[pos])) ++pos;
      if (pos >= line.size()) break;
      double v = 0;
      const std::size_t start = pos;
      NumberStatus status = parse_number(line, pos, v);
      if (status == NumberStatus::NotANumber) {
        if (looks_like_other_line(line)) fail(short_count());
        std::size_t end = start;
        while (end < line.size() && !is_space(line[end])) ++end;
        fail(chain + ": coordinate " + quote_token(line.substr(start, end - start)) + " is not a number", i);
      }
      if (status != NumberStatus::Ok)
        fail(chain + ": coordinate " + quote_token(line.substr(start, pos - start)) + number_problem(status), i);
      if (found < 2) xy[found] = v;
      ++found;
    }
    if (found != 2) {
      if (looks_like_other_line(line)) fail(short_count());
      fail(chain + ": a vertex line holds 2 numbers (x y), found " + std::to_string(found), i);
    }
    return {xy[0], xy[1]};
  }

  // A header or an index line where a vertex line was due: the vertex count
  // in the header was too large for the lines that follow.
  static bool looks_like_other_line(std::string_view line) {
    auto words = split_words(line);
    if (words.size() == 2 && is_chain_type(words[1])) return true;
    return words.size() != 2 && all_integers(words);
  }

  Ring apply_order(const std::string& chain, const Ring& listed) {
    const auto n = static_cast<long long>(listed.size());
    const std::string short_count = chain + ": expected " + std::to_string(n) + " indices, found ";
    Ring ordered;
    ordered.reserve(listed.size());
    std::vector<bool> used(listed.size(), false);
    // The index list may wrap onto several lines (acd2d's simple3.poly).
    while (static_cast<long long>(ordered.size()) < n) {
      std::string_view line;
      if (!lines_.next(line)) fail(short_count + std::to_string(ordered.size()));
      auto words = split_words(line);
      for (auto w : words) {
        long long index = 0;
        if (!parse_integer(w, index)) {
          if (is_chain_type(w)) fail(short_count + std::to_string(ordered.size()));
          fail(chain + ": index " + quote_token(w) + " is not a whole number");
        }
        if (static_cast<long long>(ordered.size()) == n)
          fail(chain + ": more than " + std::to_string(n) + " indices");
        if (index < 1 || index > n)
          fail(chain + ": index " + std::to_string(index) + " out of range 1.." + std::to_string(n));
        if (used[static_cast<std::size_t>(index - 1)])
          fail(chain + ": index " + std::to_string(index) + " appears twice");
        used[static_cast<std::size_t>(index - 1)] = true;
        ordered.push_back(listed[static_cast<std::size_t>(index - 1)]);
      }
    }
    return ordered;
  }

  PolygonSet assemble(std::vector<Chain>& chains) const {
    PolygonSet polygons;
    std::vector<double> areas;
    for (Chain& c : chains) {
      if (!c.outer) continue;
      areas.push_back(std::abs(signed_area(c.ring)));
      polygons.push_back(Polygon{std::move(c.ring), {}});
    }
    if (polygons.empty()) throw InputError("no 'out' chain: every chain is a hole", name_);
    std::vector<std::unique_ptr<detail::RingLocator>> locators(polygons.size());
    for (std::size_t k = 0; k < chains.size(); ++k) {
      Chain& c = chains[k];
      if (c.outer) continue;
      const std::size_t host = host_of(c.ring, polygons, areas, locators);
      if (host == polygons.size())
        throw InputError("hole chain " + std::to_string(k + 1) + " is not inside any 'out' chain",
                         name_, c.line);
      polygons[host].holes.push_back(std::move(c.ring));
    }
    return polygons;
  }

  // The outer chain with the most hole vertices strictly inside it, the
  // smaller one on a tie (a hole of an island inside a lake). Counting rather
  // than testing one vertex keeps a hole that crosses its outer chain, as the
  // example in POLY_FORMAT.txt does, for normalize() to repair.
  static std::size_t host_of(const Ring& hole, const PolygonSet& polygons, const std::vector<double>& areas,
                             std::vector<std::unique_ptr<detail::RingLocator>>& locators) {
    std::size_t best = polygons.size();
    std::size_t best_inside = 0;
    for (std::size_t p = 0; p < polygons.size(); ++p) {
      if (!locators[p]) locators[p] = std::make_unique<detail::RingLocator>(polygons[p].outer);
      std::size_t inside = 0;
      for (const Point& q : hole) inside += locators[p]->locate(q) > 0 ? 1 : 0;
      if (inside == 0) continue;
      if (inside > best_inside || (inside == best_inside && areas[p] < areas[best])) {
        best = p;
        best_inside = inside;
      }
    }
    return best;
  }

  LineSource lines_;
  const std::string& name_;
};

}  // namespace

PolygonSet parse_poly(std::string_view text, const std::string& name) {
  return PolyParser(without_bom(text), name).parse();
}

}  // namespace io_detail

PolygonSet read_poly(std::istream& in, const std::string& name) {
  return io_detail::parse_poly(io_detail::slurp(in, name), name);
}

}  // namespace alphadecomp
