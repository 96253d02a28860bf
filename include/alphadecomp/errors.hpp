// Typed errors, with one base class. The library never prints; it throws
// these, and the CLI turns every Error into one line on stderr and exit code 2
// (failure_of below). Anything else that escapes is a bug of the library
// (exit code 1).
#pragma once
#include <cstdint>
#include <exception>
#include <stdexcept>
#include <string>

namespace alphadecomp {

// What the library throws for anything it refuses; what() is the message the
// CLI prints after "alphadecomp: ".
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Bad input: a malformed file, a polygon that cannot be used, or an option
// value outside its range. Carries the file, line (1-based, 0 = unknown) and
// vertex (0-based, -1 = unknown) so the message can point at the offending place.
class InputError : public Error {
 public:
  InputError(std::string message, std::string file = {}, int line = 0, int vertex = -1);
  [[nodiscard]] const std::string& file() const { return file_; }
  [[nodiscard]] int line() const { return line_; }
  [[nodiscard]] int vertex() const { return vertex_; }
  // The bare message, without the "file:line:" prefix that what() carries.
  [[nodiscard]] const std::string& message() const { return message_; }

 private:
  std::string message_;
  std::string file_;
  int line_;
  int vertex_;
};

// Geometry that violates a stage's precondition (degenerate, not simple, ...),
// with the boundary and vertex where it was found.
class GeometryError : public Error {
 public:
  explicit GeometryError(const std::string& message, int boundary = -1, int vertex = -1);
  [[nodiscard]] int boundary() const { return boundary_; }
  [[nodiscard]] int vertex() const { return vertex_; }

 private:
  int boundary_;
  int vertex_;
};

// A resource limit (limits.hpp): the input is larger than the library agrees
// to read, decode or compute with under the current limit, or a computation
// ran out of the time it was given. limit() names the limit as the option
// that raises it is spelt on the command line ("max-image-pixels"; the Python
// keyword is the same with '_'), so what() is
// "FILE: MESSAGE (the limit is N; --LIMIT raises it)". A limit that only a
// function argument sets (the time_limit_ms of select_cuts) has an empty
// limit(); its message states the bound, and what() is "FILE: MESSAGE".
class LimitError : public Error {
 public:
  LimitError(std::string message, std::string limit, std::uint64_t bound, std::string file = {});
  [[nodiscard]] const std::string& file() const { return file_; }
  [[nodiscard]] const std::string& limit() const { return limit_; }
  [[nodiscard]] std::uint64_t bound() const { return bound_; }
  [[nodiscard]] const std::string& message() const { return message_; }

 private:
  std::string message_;
  std::string limit_;
  std::uint64_t bound_;
  std::string file_;
};

// The one mapping from an exception that ends a run to the CLI's exit code
// and message: an Error (the input, an option value or a limit) exits 2 with
// what(); anything else is a bug of the library and exits 1, with "out of
// memory" or "internal error: what()". `file` is the file that `message`
// already names (empty when it names none), so that a caller running many
// inputs knows whether to put the input's name in front.
struct Failure {
  int exit_code = 1;
  std::string message;
  std::string file;
};
Failure failure_of(const std::exception_ptr& error);

}  // namespace alphadecomp
