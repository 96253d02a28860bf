// What the command line loads at start-up: the library is linked in, and GLPK
// (with the five libraries it pulls in) is mapped only when --solver exact
// asks for it.
#include <gtest/gtest.h>

#include <string>

#include "test_util.hpp"

namespace {

using alphadecomp::testing::run_shell;

const std::string kComb =
    "'POLYGON ((0 0, 60 0, 60 40, 52 40, 52 10, 44 10, 44 40, 36 40, 36 10, 28 10, 28 40, 20 40, 20 10, 12 10, "
    "12 40, 4 40, 4 10, 0 10, 0 0))'";

// The CLI's stderr with the dynamic loader naming every file it maps.
alphadecomp::testing::ShellRun decompose_traced(const std::string& options) {
  return run_shell("echo " + kComb + " | LD_DEBUG=files " + std::string(ALPHADECOMP_CLI) +
                   " decompose - --format wkt -o /dev/null " + options);
}

TEST(CliStartup, LoadsGlpkOnlyForTheExactSolver) {
  const auto dp = decompose_traced("");
  ASSERT_EQ(dp.code, 0) << dp.out;
  ASSERT_NE(dp.out.find("file=libc.so"), std::string::npos) << "LD_DEBUG=files printed nothing";
  EXPECT_EQ(dp.out.find("libglpk"), std::string::npos);
  // The solver serves the paper's cut rule.
  const auto exact = decompose_traced("--preset paper --solver exact");
  ASSERT_EQ(exact.code, 0) << exact.out;
  EXPECT_NE(exact.out.find("libglpk"), std::string::npos);
}

TEST(CliStartup, HasTheLibraryLinkedIn) {
  const auto r = decompose_traced("");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_EQ(r.out.find("libalphadecomp"), std::string::npos);
}

TEST(CliStartup, ExactSolverRunsAndAgreesWithTheDpOnAComb) {
  // The comb's four notches: the exact program and the DP agree on it (the
  // solvers are the paper's cut selection).
  const auto dp = run_shell("echo " + kComb + " | " + std::string(ALPHADECOMP_CLI) +
                            " decompose - --format wkt --no-timing --preset paper");
  const auto exact = run_shell("echo " + kComb + " | " + std::string(ALPHADECOMP_CLI) +
                               " decompose - --format wkt --no-timing --preset paper --solver exact");
  ASSERT_EQ(dp.code, 0) << dp.out;
  ASSERT_EQ(exact.code, 0) << exact.out;
  EXPECT_NE(exact.out.find("\"solver\": \"exact\""), std::string::npos);
  EXPECT_EQ(dp.out.substr(0, dp.out.find("\"params\"")), exact.out.substr(0, exact.out.find("\"params\"")));
}

}  // namespace
