// Shared helpers for the tests: where the real data is, and how to skip without it.
#pragma once
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "alphadecomp/geometry.hpp"

namespace alphadecomp::testing {

// ../shared/data, or $ALPHADECOMP_DATA when set. Empty path when absent.
inline std::filesystem::path data_dir() {
  std::filesystem::path p = ALPHADECOMP_DATA_DIR;
  if (const char* env = std::getenv("ALPHADECOMP_DATA")) p = env;
  std::error_code ec;
  if (!std::filesystem::is_directory(p, ec)) return {};
  return p;
}

inline std::filesystem::path test_data() { return ALPHADECOMP_TEST_DATA; }

namespace detail {
template <class Iterator>
std::vector<std::filesystem::path> sorted_entries(const std::filesystem::path& dir, const std::string& ext,
                                                  bool files_only) {
  std::vector<std::filesystem::path> out;
  for (const auto& e : Iterator(dir))
    if ((!files_only || e.is_regular_file()) && (ext.empty() || e.path().extension() == ext)) out.push_back(e.path());
  // Sorted, because directory order differs between file systems and a test's
  // order (and its sample of every n-th file) must not.
  std::sort(out.begin(), out.end());
  return out;
}
}  // namespace detail

// The regular files directly in `dir` whose name ends in `ext` (all when `ext`
// is empty), sorted.
inline std::vector<std::filesystem::path> files_in(const std::filesystem::path& dir, const std::string& ext = "") {
  return detail::sorted_entries<std::filesystem::directory_iterator>(dir, ext, true);
}

// The same, in `dir` and all its subfolders.
inline std::vector<std::filesystem::path> files_under(const std::filesystem::path& dir, const std::string& ext = "") {
  return detail::sorted_entries<std::filesystem::recursive_directory_iterator>(dir, ext, true);
}

// Every entry directly in `dir`, files, folders and others alike, sorted:
// what a test that no stray file is left behind counts.
inline std::vector<std::filesystem::path> entries_in(const std::filesystem::path& dir) {
  return detail::sorted_entries<std::filesystem::directory_iterator>(dir, "", false);
}

// The same, in `dir` and all its subfolders.
inline std::vector<std::filesystem::path> entries_under(const std::filesystem::path& dir) {
  return detail::sorted_entries<std::filesystem::recursive_directory_iterator>(dir, "", false);
}

// A star of n vertices at radii drawn uniformly from [r0, r1]: simple, and
// with about half of its vertices reflex, a hard case for every stage.
inline Polygon random_star(unsigned seed, int n, double r0, double r1) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> radius(r0, r1);
  Polygon p;
  for (int i = 0; i < n; ++i) {
    const double t = 2 * std::numbers::pi * i / n;
    const double r = radius(rng);
    p.outer.push_back({std::round(r * std::cos(t)), std::round(r * std::sin(t))});
  }
  return p;
}

// The 8 symmetries of the square, k = 0..7: bit 2 swaps x and y, then bit 0
// negates x and bit 1 negates y. k = 0 is the identity; 1, 2, 4 and 7 are
// reflections, 3, 5 and 6 rotations by multiples of 90 degrees.
inline Point square_symmetry(int k, Point p) {
  if (k & 4) std::swap(p.x, p.y);
  if (k & 1) p.x = -p.x;
  if (k & 2) p.y = -p.y;
  return p;
}
inline Point square_symmetry_inverse(int k, Point p) {
  if (k & 1) p.x = -p.x;
  if (k & 2) p.y = -p.y;
  if (k & 4) std::swap(p.x, p.y);
  return p;
}
// Every vertex mapped; a reflection leaves the rings clockwise, which
// normalize() turns back.
inline Polygon square_symmetry(int k, Polygon p) {
  for (std::size_t b = 0; b < p.boundary_count(); ++b)
    for (Point& q : b == 0 ? p.outer : p.holes[b - 1]) q = square_symmetry(k, q);
  return p;
}

// A shell command's exit code and its stdout and stderr together.
struct ShellRun {
  int code = -1;
  std::string out;
};

inline ShellRun run_shell(const std::string& cmd) {
  ShellRun r;
  FILE* p = popen((cmd + " 2>&1").c_str(), "r");
  if (!p) return r;
  std::array<char, 4096> buf{};
  std::size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) r.out.append(buf.data(), n);
  const int status = pclose(p);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

// The command line under test, run with `args` through the shell.
inline ShellRun run_cli(const std::string& args) { return run_shell(std::string(ALPHADECOMP_CLI) + " " + args); }

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// A fresh directory per test (named after the process, the test and a counter,
// so parallel ctest runs never share one), removed at the end.
class TempDir {
 public:
  explicit TempDir(const std::string& prefix = "alphadecomp-test") {
    static int counter = 0;
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = std::filesystem::temp_directory_path() /
            (prefix + "-" + std::to_string(::getpid()) + "-" + (info ? info->name() : "none") + "-" +
             std::to_string(counter++));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  [[nodiscard]] const std::filesystem::path& path() const { return path_; }
  std::filesystem::path write(const std::string& name, const std::string& content) const {
    std::ofstream(path_ / name, std::ios::binary) << content;
    return path_ / name;
  }

 private:
  std::filesystem::path path_;
};

}  // namespace alphadecomp::testing

// Skips the current test with a clear message when ../shared/data (or one of its
// subfolders) is missing.
#define ALPHADECOMP_REQUIRE_DATA(sub)                                                        \
  std::filesystem::path data_root_ = ::alphadecomp::testing::data_dir();                    \
  if (data_root_.empty() || !std::filesystem::is_directory(data_root_ / (sub)))            \
    GTEST_SKIP() << "shared data folder '" << (sub) << "' not found next to the repository" \
                 << " (set ALPHADECOMP_DATA); skipping";                                    \
  const std::filesystem::path data_path_ = data_root_ / (sub)
