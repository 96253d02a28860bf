// The alphadecomp command line: a thin layer over the library. Exit codes:
// 0 success, 2 bad input or usage, 1 internal error.
#include <iostream>
#include <string>

#include "alphadecomp/errors.hpp"
#include "app/cli.hpp"

namespace {

// Messages are one line: control characters (a newline in a file name) are
// written as \xNN; other bytes, UTF-8 included, as they are.
std::string one_line(const std::string& text) {
  static constexpr char kHex[] = "0123456789abcdef";
  std::string out;
  for (const char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x20 || u == 0x7f) {
      out += "\\x";
      out += kHex[u >> 4];
      out += kHex[u & 15];
    } else {
      out += c;
    }
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace alphadecomp;
  CLI::App app{"alphadecomp: alpha-decomposition of 2D shapes into natural parts (Lu et al. 2012)"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "alphadecomp 0.1.0");
  // Usage errors read like every other error: one line, then the hint.
  app.failure_message([](const CLI::App*, const CLI::Error& e) {
    return "alphadecomp: " + one_line(e.what()) + "\nRun with --help for more information.\n";
  });
  cli::Action action;
  cli::add_info(app, action);
  cli::add_trace(app, action);
  cli::add_demo(app, action);
  cli::add_bridges(app, action);
  cli::add_features(app, action);
  cli::add_decompose(app, action);
  cli::add_batch(app, action);
  cli::add_explore(app, action);
  cli::add_eval(app, action);
  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return 2;
  }
  try {
    return action ? action() : 2;
  } catch (const Error& e) {
    // InputError, GeometryError and LimitError: the input or the options.
    std::cerr << "alphadecomp: " << one_line(e.what()) << "\n";
    return 2;
  } catch (const std::bad_alloc&) {
    std::cerr << "alphadecomp: out of memory\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "alphadecomp: internal error: " << one_line(e.what()) << "\n";
    return 1;
  }
}
