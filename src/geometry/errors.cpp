#include "alphadecomp/errors.hpp"

#include <new>

namespace alphadecomp {
namespace {
std::string format_input(const std::string& message, const std::string& file, int line, int vertex) {
  std::string out;
  if (!file.empty()) {
    out += file;
    if (line > 0) out += ":" + std::to_string(line);
    out += ": ";
  } else if (line > 0) {
    out += "line " + std::to_string(line) + ": ";
  }
  out += message;
  if (vertex >= 0) out += " (vertex " + std::to_string(vertex) + ")";
  return out;
}
std::string format_geometry(const std::string& message, int boundary, int vertex) {
  std::string out = message;
  if (boundary >= 0 && vertex >= 0) {
    out += " (boundary " + std::to_string(boundary) + ", vertex " + std::to_string(vertex) + ")";
  } else if (boundary >= 0) {
    out += " (boundary " + std::to_string(boundary) + ")";
  }
  return out;
}
}  // namespace

InputError::InputError(std::string message, std::string file, int line, int vertex)
    : Error(format_input(message, file, line, vertex)),
      message_(std::move(message)),
      file_(std::move(file)),
      line_(line),
      vertex_(vertex) {}

GeometryError::GeometryError(const std::string& message, int boundary, int vertex)
    : Error(format_geometry(message, boundary, vertex)), boundary_(boundary), vertex_(vertex) {}

LimitError::LimitError(std::string message, std::string limit, std::uint64_t bound, std::string file)
    : Error(format_input(limit.empty() ? message
                                       : message + " (the limit is " + std::to_string(bound) + "; --" + limit + " raises it)",
                         file, 0, -1)),
      message_(std::move(message)),
      limit_(std::move(limit)),
      bound_(bound),
      file_(std::move(file)) {}

Failure failure_of(const std::exception_ptr& error) {
  try {
    std::rethrow_exception(error);
  } catch (const InputError& e) {
    return {2, e.what(), e.file()};
  } catch (const LimitError& e) {
    return {2, e.what(), e.file()};
  } catch (const Error& e) {
    return {2, e.what(), {}};
  } catch (const std::bad_alloc&) {
    return {1, "out of memory", {}};
  } catch (const std::exception& e) {
    return {1, std::string("internal error: ") + e.what(), {}};
  } catch (...) {
    return {1, "internal error: an exception of unknown type", {}};
  }
}

}  // namespace alphadecomp
