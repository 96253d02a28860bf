// The alphadecomp command line: a thin layer over the library. Exit codes:
// 0 success, 2 bad input or usage, 1 internal error.
#include <malloc.h>

#include <cstring>
#include <iostream>
#include <string>
#include <utility>

#include "alphadecomp/errors.hpp"
#include "alphadecomp/version.hpp"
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
  // The stages allocate and free blocks of megabytes one after another; by
  // default glibc gives each back to the kernel (unmapping it, or trimming
  // the heap's top) and the next stage faults the pages in afresh. Keeping
  // them saves a sixth of the page faults of a run (horse-1: 810 -> 690)
  // and changes no output.
  mallopt(M_MMAP_THRESHOLD, 64 << 20);
  mallopt(M_TRIM_THRESHOLD, 256 << 20);
  mallopt(M_TOP_PAD, 16 << 20);
  CLI::App app{"alphadecomp: alpha-decomposition of 2D shapes into natural parts (Lu et al. 2012)"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "alphadecomp " ALPHADECOMP_VERSION);
  // Usage errors read like every other error: one line, then the hint.
  app.failure_message([](const CLI::App*, const CLI::Error& e) {
    return "alphadecomp: " + one_line(e.what()) + "\nRun with --help for more information.\n";
  });
  cli::Action action;
  using Registration = void (*)(CLI::App&, cli::Action&);
  static constexpr std::pair<const char*, Registration> kSubcommands[] = {
      {"info", cli::add_info},         {"trace", cli::add_trace}, {"demo", cli::add_demo},
      {"bridges", cli::add_bridges},   {"features", cli::add_features}, {"decompose", cli::add_decompose},
      {"batch", cli::add_batch},       {"explore", cli::add_explore},   {"eval", cli::add_eval}};
  // Registering every subcommand's options costs more than decomposing a
  // small shape; when the first argument names a subcommand, only that one is
  // registered, and --version alone needs none. Anything else (--help, a
  // typo) sees them all.
  bool registered = argc == 2 && std::strcmp(argv[1], "--version") == 0;
  for (const auto& [name, add] : kSubcommands) {
    if (argc > 1 && std::strcmp(argv[1], name) == 0) {
      add(app, action);
      registered = true;
    }
  }
  if (!registered)
    for (const auto& [name, add] : kSubcommands) add(app, action);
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
  } catch (...) {
    // Every Error (the input, the options, a limit) exits 2, anything else 1.
    const Failure f = failure_of(std::current_exception());
    std::cerr << "alphadecomp: " << one_line(f.message) << "\n";
    return f.exit_code;
  }
}
