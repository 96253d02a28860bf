// Private: JSON text written as it goes, the same bytes as nlohmann::json's
// dump(indent) of the same document (whose objects keep their keys sorted),
// without building the document first. The reports of src/write/report.cpp
// hold thousands of coordinates; building them as nlohmann values cost more
// than the decomposition's own bridges and cuts.
#pragma once
#include <nlohmann/json.hpp>

#include <charconv>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

namespace alphadecomp::io_detail {

class JsonOut {
 public:
  // indent >= 0: one value per line, nested `indent` spaces deeper (as
  // dump(indent)); indent < 0: one line without spaces (as dump()).
  explicit JsonOut(int indent) : indent_(indent) {}

  JsonOut& begin_object() { return open('{', true); }
  JsonOut& end_object() { return close('}'); }
  JsonOut& begin_array() { return open('[', false); }
  JsonOut& end_array() { return close(']'); }

  // The next member's name, a string literal of plain ASCII (it is kept, not
  // copied). Within an object the names must come in ascending byte order,
  // as nlohmann's std::map keeps them; out of order is a bug in the caller
  // (std::logic_error).
  JsonOut& key(std::string_view name) {
    Level& l = levels_.back();
    if (!l.object || l.has_key) throw std::logic_error("JsonOut: key outside an object");
    if (l.count > 0 && !(l.last_key < name)) throw std::logic_error("JsonOut: keys out of order: " + std::string(name));
    l.last_key = name;
    separate(l);
    out_ += '"';
    out_.append(name);
    out_.append("\": ", indent_ >= 0 ? 3 : 2);
    l.has_key = true;
    return *this;
  }

  template <typename T>
  JsonOut& value(T v) {
    before_value();
    if constexpr (std::is_same_v<T, bool>) {
      out_ += v ? "true" : "false";
    } else if constexpr (std::is_floating_point_v<T>) {
      number(static_cast<double>(v));
    } else {
      static_assert(std::is_integral_v<T>);
      char buf[24];
      out_.append(buf, std::to_chars(buf, buf + sizeof buf, v).ptr);
    }
    return *this;
  }
  JsonOut& null() {
    before_value();
    out_ += "null";
    return *this;
  }
  // A string, escaped by nlohmann itself (same escapes). Bytes that are not
  // UTF-8 (file names are bytes from the file system) become U+FFFD.
  JsonOut& string(const std::string& s) {
    before_value();
    out_ += nlohmann::json(s).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
    return *this;
  }
  // A string known to need no escaping.
  JsonOut& plain(std::string_view s) {
    before_value();
    out_ += '"';
    out_ += s;
    out_ += '"';
    return *this;
  }
  JsonOut& point(double x, double y) { return begin_array().value(x).value(y).end_array(); }

  void reserve(std::size_t bytes) { out_.reserve(bytes); }
  // The text, with a final newline.
  std::string take_line() {
    out_ += '\n';
    return std::move(out_);
  }

 private:
  struct Level {
    bool object = false;
    bool has_key = false;
    int count = 0;
    std::string_view last_key;
  };

  // nlohmann prints a finite double in the shortest form that reads back
  // (Grisu2), an integral one below 1e15 as its digits and ".0", and a
  // non-finite one as null.
  void number(double v) {
    if (!std::isfinite(v)) {
      out_ += "null";
      return;
    }
    if (v == std::trunc(v) && std::abs(v) < 1e15) {
      char buf[24];
      char* p = buf;
      if (std::signbit(v)) *p++ = '-';
      p = std::to_chars(p, buf + sizeof buf - 2, static_cast<std::int64_t>(std::abs(v))).ptr;
      *p++ = '.';
      *p++ = '0';
      out_.append(buf, p);
      return;
    }
    char buf[64];
    out_.append(buf, nlohmann::detail::to_chars(buf, buf + sizeof buf, v));
  }

  // A comma, a line break and the indentation of `depth`, one append taken
  // from line_ (",\n" and the deepest indentation so far): the writer's
  // hottest path, thousands of times per report.
  void line_break(bool comma, std::size_t depth) {
    const std::size_t spaces = depth * static_cast<std::size_t>(indent_);
    if (line_.size() < 2 + spaces) line_.resize(2 + spaces, ' ');
    out_.append(line_.data() + (comma ? 0 : 1), (comma ? 2 : 1) + spaces);
  }
  void newline(std::size_t depth) { line_break(false, depth); }

  // Before an array element or an object member's name.
  void separate(Level& l) {
    if (indent_ >= 0) line_break(l.count > 0, levels_.size());
    else if (l.count > 0) out_ += ',';
    ++l.count;
  }

  void before_value() {
    if (levels_.empty()) return;
    Level& l = levels_.back();
    if (l.object) {
      if (!l.has_key) throw std::logic_error("JsonOut: value without a key");
      l.has_key = false;
    } else {
      separate(l);
    }
  }

  JsonOut& open(char bracket, bool object) {
    before_value();
    out_ += bracket;
    Level l;
    l.object = object;
    levels_.push_back(l);
    return *this;
  }

  JsonOut& close(char bracket) {
    const Level& l = levels_.back();
    if (l.has_key) throw std::logic_error("JsonOut: key without a value");
    const bool empty = l.count == 0;
    levels_.pop_back();
    if (!empty && indent_ >= 0) newline(levels_.size());
    out_ += bracket;
    return *this;
  }

  int indent_;
  std::string out_;
  std::string line_ = ",\n";
  std::vector<Level> levels_;
};

}  // namespace alphadecomp::io_detail
