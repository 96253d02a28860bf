// Well-known text: one POLYGON or MULTIPOLYGON, optionally with Z, M or ZM
// ordinates (dropped) and an EWKT "SRID=n;" prefix (ignored).
#include <cctype>
#include <istream>
#include <string_view>

#include "alphadecomp/errors.hpp"
#include "alphadecomp/io.hpp"
#include "io/io_detail.hpp"

namespace alphadecomp {
namespace io_detail {
namespace {

enum class Kind { Word, Number, LParen, RParen, Comma, Semicolon, Equals, End, Bad };

struct Token {
  Kind kind = Kind::End;
  std::string_view text;
  double value = 0;
  NumberStatus status = NumberStatus::Ok;
  int line = 1;
};

bool is_word_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

class Lexer {
 public:
  explicit Lexer(std::string_view text) : text_(text) { advance(); }

  [[nodiscard]] const Token& peek() const { return current_; }
  Token take() {
    Token t = current_;
    advance();
    return t;
  }

 private:
  void advance() {
    skip_space();
    current_ = Token{};
    current_.line = line_;
    if (pos_ >= text_.size()) return;
    const std::size_t start = pos_;
    const char c = text_[pos_];
    if (std::isalpha(static_cast<unsigned char>(c))) {
      while (pos_ < text_.size() && is_word_char(text_[pos_])) ++pos_;
      current_.kind = Kind::Word;
    } else if (std::isdigit(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '+') {
      NumberStatus status = parse_number(text_, pos_, current_.value);
      if (status == NumberStatus::NotANumber) {
        ++pos_;
        current_.kind = Kind::Bad;
      } else {
        current_.kind = Kind::Number;
        current_.status = status;
      }
    } else {
      ++pos_;
      current_.kind = punctuation(c);
    }
    current_.text = text_.substr(start, pos_ - start);
  }

  static Kind punctuation(char c) {
    switch (c) {
      case '(': return Kind::LParen;
      case ')': return Kind::RParen;
      case ',': return Kind::Comma;
      case ';': return Kind::Semicolon;
      case '=': return Kind::Equals;
      default: return Kind::Bad;
    }
  }

  void skip_space() {
    while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_]))) {
      if (text_[pos_] == '\n') ++line_;
      ++pos_;
    }
  }

  std::string_view text_;
  std::size_t pos_ = 0;
  int line_ = 1;
  Token current_;
};

std::string describe(const Token& t) { return t.kind == Kind::End ? "the end of the text" : quote_token(t.text); }

class WktParser {
 public:
  WktParser(std::string_view text, const std::string& name) : lex_(text), name_(name) {}

  PolygonSet parse() {
    if (lex_.peek().kind == Kind::End) throw InputError("empty file: no WKT geometry", name_);
    skip_srid();
    const bool multi = read_type();
    PolygonSet polygons;
    if (is_word(lex_.peek(), "empty"))
      fail(std::string(multi ? "MULTIPOLYGON" : "POLYGON") + " EMPTY: the geometry is empty");
    if (multi) {
      expect(Kind::LParen, "'('");
      do {
        if (is_word(lex_.peek(), "empty")) {
          lex_.take();
          continue;
        }
        polygons.push_back(read_polygon(polygons.size() + 1));
      } while (separator());
      if (polygons.empty()) fail("MULTIPOLYGON holds only EMPTY polygons: the geometry is empty");
    } else {
      polygons.push_back(read_polygon(0));
    }
    if (lex_.peek().kind == Kind::Semicolon) lex_.take();
    if (lex_.peek().kind == Kind::RParen) fail("unbalanced parentheses: extra ')'");
    if (lex_.peek().kind != Kind::End) fail("unexpected text after the geometry: " + describe(lex_.peek()));
    return polygons;
  }

 private:
  [[noreturn]] void fail(const std::string& message, int vertex = -1) const {
    throw InputError(message, name_, lex_.peek().line, vertex);
  }

  static bool is_word(const Token& t, std::string_view lower) {
    return t.kind == Kind::Word && to_lower(t.text) == lower;
  }

  void expect(Kind kind, const char* what) {
    const Token& t = lex_.peek();
    if (t.kind == kind) {
      lex_.take();
      return;
    }
    if (t.kind == Kind::End) fail(std::string("unbalanced parentheses: the text ends where ") + what + " was due");
    fail(std::string("expected ") + what + ", found " + describe(t));
  }

  // After an element of a list: true for ',', false for the closing ')'.
  bool separator() {
    const Token& t = lex_.peek();
    if (t.kind == Kind::Comma) {
      lex_.take();
      return true;
    }
    expect(Kind::RParen, "',' or ')'");
    return false;
  }

  void skip_srid() {
    if (!is_word(lex_.peek(), "srid")) return;
    lex_.take();
    expect(Kind::Equals, "'=' after SRID");
    if (lex_.peek().kind != Kind::Number) fail("expected the SRID number, found " + describe(lex_.peek()));
    lex_.take();
    expect(Kind::Semicolon, "';' after the SRID");
  }

  // Reads "POLYGON", "MULTIPOLYGON" and their Z/M/ZM forms, spelt apart or
  // joined ("POLYGONZ"). Returns whether it is a MULTIPOLYGON.
  bool read_type() {
    const Token t = lex_.peek();
    if (t.kind != Kind::Word) fail("expected a WKT type such as POLYGON, found " + describe(t));
    lex_.take();
    std::string type = to_lower(t.text);
    std::string dims;
    for (std::string_view base : {"multipolygon", "polygon"}) {
      if (type.rfind(base, 0) == 0) {
        dims = type.substr(base.size());
        type = std::string(base);
        break;
      }
    }
    if (type != "polygon" && type != "multipolygon")
      fail("unknown WKT type " + printable(t.text.substr(0, 40)) + " (expected POLYGON or MULTIPOLYGON)");
    if (dims.empty() && lex_.peek().kind == Kind::Word && !is_word(lex_.peek(), "empty"))
      dims = to_lower(lex_.take().text);
    if (dims.empty()) ordinates_ = 2;
    else if (dims == "z" || dims == "m") ordinates_ = 3;
    else if (dims == "zm") ordinates_ = 4;
    else fail("unknown WKT dimension " + quote_token(dims) + " (expected Z, M or ZM)");
    return type == "multipolygon";
  }

  // `index` is 1-based within a MULTIPOLYGON and 0 for a lone POLYGON.
  Polygon read_polygon(std::size_t index) {
    const std::string prefix = index == 0 ? "" : "polygon " + std::to_string(index) + ", ";
    expect(Kind::LParen, "'('");
    Polygon polygon;
    std::size_t ring_index = 0;
    do {
      ++ring_index;
      const std::string what = prefix + "ring " + std::to_string(ring_index);
      if (is_word(lex_.peek(), "empty")) fail(what + " is EMPTY");
      Ring ring = read_ring(what);
      if (ring_index == 1) polygon.outer = std::move(ring);
      else polygon.holes.push_back(std::move(ring));
    } while (separator());
    return polygon;
  }

  Ring read_ring(const std::string& what) {
    expect(Kind::LParen, "'('");
    const int line = lex_.peek().line;
    Ring ring;
    do ring.push_back(read_point(what, static_cast<int>(ring.size())));
    while (separator());
    finish_ring(ring, what, name_, line);
    return ring;
  }

  Point read_point(const std::string& what, int vertex) {
    double values[2] = {0, 0};
    for (int k = 0; k < ordinates_; ++k) {
      const Token& t = lex_.peek();
      if (t.kind == Kind::Number && t.status != NumberStatus::Ok)
        fail(what + ": coordinate " + quote_token(t.text) + number_problem(t.status), vertex);
      if (t.kind == Kind::Word && (to_lower(t.text) == "nan" || to_lower(t.text).rfind("inf", 0) == 0))
        fail(what + ": coordinate " + quote_token(t.text) + " is not finite", vertex);
      if (t.kind != Kind::Number) {
        if (t.kind == Kind::End) fail("unbalanced parentheses: the text ends inside " + what);
        if (k >= 2 || t.kind == Kind::Comma || t.kind == Kind::RParen)
          fail(what + ": a point needs " + std::to_string(ordinates_) + " numbers, found " + std::to_string(k),
               vertex);
        fail(what + ": coordinate " + describe(t) + " is not a number", vertex);
      }
      if (k < 2) values[k] = t.value;
      lex_.take();
    }
    if (lex_.peek().kind == Kind::Number)
      fail(what + ": a point has more than " + std::to_string(ordinates_) +
               " numbers (write POLYGON Z or ZM for 3 or 4)",
           vertex);
    return {values[0], values[1]};
  }

  Lexer lex_;
  const std::string& name_;
  int ordinates_ = 2;
};

}  // namespace

PolygonSet parse_wkt(std::string_view text, const std::string& name) {
  return WktParser(without_bom(text), name).parse();
}

}  // namespace io_detail

PolygonSet read_wkt(std::istream& in, const std::string& name) {
  return io_detail::parse_wkt(io_detail::slurp(in, name), name);
}

}  // namespace alphadecomp
