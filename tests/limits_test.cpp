// Resource limits (limits.hpp): every input limit is checked before its
// memory is taken and names the option that raises it; every option whose
// cost grows with its value is refused outside its range, before any work.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <csignal>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <new>
#include <stdexcept>
#include <string>
#include <thread>

#include "alphadecomp/alphadecomp.hpp"
#include "alphadecomp/limits.hpp"
#include "alphadecomp/trace.hpp"
#include "explore/explore.hpp"
#include "test_util.hpp"

namespace alphadecomp {
namespace {

namespace fs = std::filesystem;
using alphadecomp::testing::TempDir;
using alphadecomp::testing::test_data;

const char* kElbow = "POLYGON ((0 0, 10 0, 10 3, 3 3, 3 10, 0 10, 0 0))";

Shape elbow() {
  std::istringstream in(kElbow);
  return normalize(read_wkt(in, "elbow").front());
}

// The LimitError that `f` throws; fails the test when it throws none.
template <class F>
LimitError limit_error(F f) {
  try {
    f();
  } catch (const LimitError& e) {
    return e;
  }
  ADD_FAILURE() << "no LimitError";
  return LimitError("", "", 0);
}

TEST(LimitErrors, AreErrorsNamingTheLimitAndTheOptionThatRaisesIt) {
  const LimitError e("input is too large: 9 bytes", "max-input-bytes", 8, "f.wkt");
  const Error& base = e;
  EXPECT_EQ(std::string(base.what()), "f.wkt: input is too large: 9 bytes (the limit is 8; --max-input-bytes raises it)");
  EXPECT_EQ(e.message(), "input is too large: 9 bytes");
  EXPECT_EQ(e.limit(), "max-input-bytes");
  EXPECT_EQ(e.bound(), 8u);
  // InputError and GeometryError share the base, with their texts unchanged.
  const InputError input("bad", "f.wkt", 3, 2);
  EXPECT_EQ(std::string(static_cast<const Error&>(input).what()), "f.wkt:3: bad (vertex 2)");
  EXPECT_EQ(std::string(static_cast<const Error&>(GeometryError("g", 1, 2)).what()), "g (boundary 1, vertex 2)");
}

TEST(LimitErrors, ALimitThatNoOptionRaisesIsStatedByItsMessageAlone) {
  // The GLPK time limit of select_cuts is a C++ argument, not an option.
  const LimitError e("GLPK time limit of 5 ms reached in the cut selection", "", 5);
  EXPECT_EQ(std::string(e.what()), "GLPK time limit of 5 ms reached in the cut selection");
  EXPECT_EQ(e.limit(), "");
  EXPECT_EQ(e.bound(), 5u);
}

TEST(LimitErrors, FailureOfMapsErrorsToExitCodeTwoAndEverythingElseToOne) {
  const auto of = [](auto error) { return failure_of(std::make_exception_ptr(error)); };
  const Failure input = of(InputError("bad", "f.wkt", 3));
  EXPECT_EQ(input.exit_code, 2);
  EXPECT_EQ(input.message, "f.wkt:3: bad");
  EXPECT_EQ(input.file, "f.wkt");
  const Failure limit = of(LimitError("too many vertices: 9", "max-vertices", 8, "f.wkt"));
  EXPECT_EQ(limit.exit_code, 2);
  EXPECT_EQ(limit.file, "f.wkt");
  const Failure geometry = of(GeometryError("g", 1));
  EXPECT_EQ(geometry.exit_code, 2);
  EXPECT_EQ(geometry.message, "g (boundary 1)");
  EXPECT_EQ(geometry.file, "");
  const Failure memory = of(std::bad_alloc());
  EXPECT_EQ(memory.exit_code, 1);
  EXPECT_EQ(memory.message, "out of memory");
  const Failure bug = of(std::logic_error("oops"));
  EXPECT_EQ(bug.exit_code, 1);
  EXPECT_EQ(bug.message, "internal error: oops");
  EXPECT_EQ(of(42).exit_code, 1);
}

TEST(LimitInputBytes, AFileLargerThanTheLimitIsRefusedBeforeReading) {
  TempDir dir;
  const fs::path p = dir.write("elbow.wkt", kElbow);
  LoadOptions o;
  o.max_input_bytes = 10;
  const LimitError e = limit_error([&] { load(p.string(), o); });
  EXPECT_EQ(e.file(), p.string());
  EXPECT_EQ(e.limit(), "max-input-bytes");
  EXPECT_NE(e.message().find(std::to_string(fs::file_size(p)) + " bytes"), std::string::npos) << e.what();
  o.max_input_bytes = fs::file_size(p);
  EXPECT_EQ(load(p.string(), o).size(), 1u);
}

TEST(LimitInputBytes, ASparseThreeGigabyteFileIsRefusedWithoutReadingIt) {
  TempDir dir;
  const fs::path p = dir.path() / "huge.wkt";
  { std::ofstream(p) << ""; }
  fs::resize_file(p, std::uintmax_t{3} << 30);
  const LimitError e = limit_error([&] { load(p.string()); });
  EXPECT_EQ(e.bound(), kDefaultMaxInputBytes);
  EXPECT_NE(e.message().find("3221225472 bytes"), std::string::npos) << e.what();
}

TEST(LimitInputBytes, DevZeroAndAFifoAreReadNoFurtherThanTheLimit) {
  LoadOptions o;
  o.max_input_bytes = 1 << 20;
  o.format = Format::Image;
  EXPECT_EQ(limit_error([&] { load("/dev/zero", o); }).limit(), "max-input-bytes");
  o.format = Format::Wkt;
  EXPECT_EQ(limit_error([&] { load("/dev/zero", o); }).limit(), "max-input-bytes");
  // A FIFO whose writer never stops (until the reader closes its end: then
  // its writes fail with EPIPE rather than killing the test).
  std::signal(SIGPIPE, SIG_IGN);
  TempDir dir;
  const fs::path fifo = dir.path() / "endless.wkt";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  std::thread writer([&] {
    std::FILE* f = std::fopen(fifo.c_str(), "w");
    if (f == nullptr) return;
    const std::string chunk(4096, ' ');
    while (std::fwrite(chunk.data(), 1, chunk.size(), f) == chunk.size()) {
    }
    std::fclose(f);
  });
  EXPECT_EQ(limit_error([&] { load(fifo.string(), o); }).limit(), "max-input-bytes");
  writer.join();  // the writer stops at the broken pipe
}

TEST(LimitImagePixels, HeadersThatPromiseMoreThanTheLimitAreRefusedBeforeDecoding) {
  const fs::path regress = test_data() / "regress";
  for (const char* name : {"image_png_header_promises_900m_pixels.png", "image_gif_header_promises_4g_pixels.gif"}) {
    const LimitError e = limit_error([&] { load((regress / name).string()); });
    EXPECT_EQ(e.limit(), "max-image-pixels") << name;
    EXPECT_EQ(e.bound(), kDefaultMaxImagePixels) << name;
  }
  const LimitError e = limit_error([&] { load((regress / "image_png_header_promises_900m_pixels.png").string()); });
  EXPECT_NE(e.message().find("30000 x 30000 = 900000000 pixels"), std::string::npos) << e.what();
}

TEST(LimitImagePixels, TheLimitAppliesToEveryImageFormat) {
  LoadOptions o;
  o.max_image_pixels = 10;
  for (const char* name : {"images/dark_ring.png", "images/pinch_hole.pgm"}) {
    EXPECT_EQ(limit_error([&] { load((test_data() / name).string(), o); }).limit(), "max-image-pixels") << name;
  }
  // Plain Netpbm (P1) is read by the project's own decoder.
  const std::string p1 = "P1\n4 4\n0000\n0110\n0110\n0000\n";
  EXPECT_EQ(limit_error([&] {
              decode_image(reinterpret_cast<const unsigned char*>(p1.data()), p1.size(), "p1", false, 15);
            }).limit(),
            "max-image-pixels");
  EXPECT_EQ(decode_image(reinterpret_cast<const unsigned char*>(p1.data()), p1.size(), "p1", false, 16).width, 4);
}

TEST(LimitVertices, TheTracerStopsAtTheVertexLimit) {
  // A checkerboard: every pixel is a corner of the one 8-connected component.
  Image img;
  img.width = img.height = 64;
  img.foreground.assign(64 * 64, 0);
  for (int r = 1; r < 63; ++r)
    for (int c = 1; c < 63; ++c) img.foreground[static_cast<std::size_t>(r * 64 + c)] = (r + c) % 2;
  const std::size_t all = trace(img).vertex_count();
  EXPECT_GT(all, 1000u);
  EXPECT_EQ(limit_error([&] { trace(img, 1000); }).limit(), "max-vertices");
  EXPECT_EQ(limit_error([&] { trace_all(img, 1000); }).limit(), "max-vertices");
  EXPECT_EQ(trace(img, all).vertex_count(), all);
}

TEST(LimitOptions, AlphaStepsAndSampleListsAreBounded) {
  FeatureOptions o;
  o.alpha_steps = kMaxAlphaSamples;
  EXPECT_EQ(alpha_samples(o).size(), static_cast<std::size_t>(kMaxAlphaSamples));
  o.alpha_steps = kMaxAlphaSamples + 1;
  EXPECT_THROW(alpha_samples(o), InputError);
  o.alpha_steps = 1000000;
  EXPECT_THROW(features(elbow(), o), InputError);
  FeatureOptions list;
  list.alphas.assign(kMaxAlphaSamples + 1, 0.5);
  EXPECT_THROW(alpha_samples(list), InputError);
}

TEST(LimitOptions, AlphaValuesOutsideTheirRangeAreRefusedNotOverflowed) {
  FeatureOptions o;
  o.alpha_max = 1e308;  // alpha_max / alpha_min would be infinite
  try {
    alpha_samples(o);
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.message(), "alpha_max must be from 1e-09 to 1e+06 (a fraction of D), got 1e+308");
  }
  // Numbers in messages are short ("0.05"), never "0.050000" nor DBL_MAX in full.
  o.alpha_min = 1;
  o.alpha_max = 0.05;
  try {
    alpha_samples(o);
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.message(), "alpha_max 0.05 is below alpha_min 1");
  }
  try {
    convolution_bridges(elbow(), -0.5);
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.message(), "alpha must be a positive finite number, got -0.5");
  }
  o.alpha_max = kMaxAlpha;
  o.alpha_min = kMinAlpha;
  o.alpha_steps = 3;
  const std::vector<double> s = alpha_samples(o);
  EXPECT_EQ(s.front(), kMinAlpha);
  EXPECT_EQ(s.back(), kMaxAlpha);
  EXPECT_THROW(bridges(elbow(), 1e300, Engine::Medial), InputError);
  EXPECT_THROW(bridges(elbow(), 0, Engine::Convolution), InputError);
}

TEST(LimitOptions, SamplesTimesVerticesAreBoundedBeforeTheBridgesAreKept) {
  // A comb of 7000 teeth (28002 vertices) at 10000 samples: 2.8e8 sample-vertices.
  std::string wkt = "POLYGON ((0 0, 70000 0";
  for (int i = 7000; i > 0; --i)
    wkt += ", " + std::to_string(i * 10) + " 50, " + std::to_string(i * 10 - 5) + " 50, " +
           std::to_string(i * 10 - 5) + " 10, " + std::to_string(i * 10 - 10) + " 10";
  wkt += ", 0 0))";
  std::istringstream in(wkt);
  const Shape comb = normalize(read_wkt(in, "comb").front());
  ASSERT_GT(comb.polygon.vertex_count() * kMaxAlphaSamples, kMaxSampleVertices);
  FeatureOptions o;
  o.alpha_steps = kMaxAlphaSamples;
  try {
    features(comb, o);
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_NE(e.message().find("sample-vertices supported"), std::string::npos) << e.what();
  }
}

TEST(LimitOptions, KnapsackCapacityIsBounded) {
  DecomposeOptions o;
  o.max_cuts = kMaxCuts;
  EXPECT_NO_THROW(decompose(elbow(), features(elbow()), o));
  o.max_cuts = kMaxCuts + 1;
  EXPECT_THROW(decompose(elbow(), features(elbow()), o), InputError);
}

TEST(LimitOptions, ExplorerViewsAndStopsAreBounded) {
  ExploreOptions o;
  o.max_alpha_views = kMaxExploreStops + 1;
  EXPECT_THROW(explore_data(elbow(), o), InputError);
  o.max_alpha_views = 48;
  o.max_taus = 1;
  EXPECT_THROW(explore_data(elbow(), o), InputError);
}

TEST(LimitOptions, JsonIndentIsBounded) {
  const Shape s = elbow();
  ReportOptions r;
  r.indent = kMaxJsonIndent;
  EXPECT_NO_THROW(info_json("x", s, 6, 1, r));
  for (const int bad : {-2, kMaxJsonIndent + 1, 1025, 100000}) {
    r.indent = bad;
    EXPECT_THROW(info_json("x", s, 6, 1, r), InputError) << bad;
  }
}

}  // namespace
}  // namespace alphadecomp
