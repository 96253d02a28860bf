// Readers and writers: round trips, the good fixtures, every malformed file in
// tests/data/bad with its expected message, robustness against arbitrary
// bytes, and every real .poly / shape-structure file.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <sys/stat.h>
#include <unistd.h>

#include <thread>

#include "alphadecomp/errors.hpp"
#include "alphadecomp/geometry.hpp"
#include "alphadecomp/io.hpp"
#include "alphadecomp/report.hpp"
#include "alphadecomp/trace.hpp"
#include "test_util.hpp"

namespace alphadecomp {
namespace {

namespace fs = std::filesystem;
using ::alphadecomp::testing::test_data;
using alphadecomp::testing::slurp;
using alphadecomp::testing::TempDir;

// Doubles that a naive "%g" or "%.15g" would not bring back exactly.
PolygonSet awkward_set() {
  Polygon a;
  a.outer = {{0.1, 0.2}, {1.0 / 3.0, -0.7}, {123456789.123456789, 1e-300}, {5e-324, 2.0 / 3.0}};
  a.holes.push_back({{0.15, 0.1}, {0.12, 0.05}, {0.2, 0.02}});
  Polygon b;
  b.outer = {{-1e20, -1e20}, {1e20, -1e20}, {0, 3.0000000000000004}};
  // Keep the writers from reversing anything: outer CCW, holes CW.
  for (Polygon* p : {&a, &b}) {
    if (signed_area(p->outer) < 0) std::reverse(p->outer.begin() + 1, p->outer.end());
    for (Ring& h : p->holes)
      if (signed_area(h) > 0) std::reverse(h.begin() + 1, h.end());
  }
  return {a, b};
}

void expect_same(const PolygonSet& got, const PolygonSet& want) {
  ASSERT_EQ(got.size(), want.size());
  for (std::size_t i = 0; i < got.size(); ++i) {
    ASSERT_EQ(got[i].outer.size(), want[i].outer.size()) << "polygon " << i;
    for (std::size_t v = 0; v < got[i].outer.size(); ++v) {
      EXPECT_EQ(got[i].outer[v].x, want[i].outer[v].x) << "polygon " << i << " vertex " << v;
      EXPECT_EQ(got[i].outer[v].y, want[i].outer[v].y) << "polygon " << i << " vertex " << v;
    }
    ASSERT_EQ(got[i].holes.size(), want[i].holes.size());
    for (std::size_t h = 0; h < got[i].holes.size(); ++h) EXPECT_EQ(got[i].holes[h], want[i].holes[h]);
  }
}

PolygonSet from_string(PolygonSet (*reader)(std::istream&, const std::string&), const std::string& text) {
  std::istringstream in(text);
  return reader(in, "test");
}

// ---------------------------------------------------------------- round trips

TEST(IoRoundTrip, PolyIsExact) {
  const PolygonSet set = awkward_set();
  expect_same(from_string(read_poly, to_poly(set)), set);
}

TEST(IoRoundTrip, WktIsExact) {
  const PolygonSet set = awkward_set();
  const std::string text = to_wkt(set);
  EXPECT_EQ(text.rfind("MULTIPOLYGON (", 0), 0u) << text;
  expect_same(from_string(read_wkt, text), set);
  const PolygonSet one{set[0]};
  EXPECT_EQ(to_wkt(one).rfind("POLYGON ((", 0), 0u);
  expect_same(from_string(read_wkt, to_wkt(one)), one);
}

TEST(IoRoundTrip, GeoJsonIsExact) {
  const PolygonSet set = awkward_set();
  expect_same(from_string(read_geojson, to_geojson(set)), set);
}

TEST(IoRoundTrip, SaveAndLoadEveryWrittenFormat) {
  TempDir dir;
  const PolygonSet set = awkward_set();
  for (const char* name : {"out.poly", "out.wkt", "out.geojson", "OUT.GEOJSON"}) {
    const fs::path p = dir.path() / name;
    save(p.string(), set);
    expect_same(load(p.string()), set);
  }
}

TEST(IoRoundTrip, GeoJsonInAJsonFileIsRecognised) {
  TempDir dir;
  const PolygonSet set = awkward_set();
  const fs::path p = dir.path() / "shape.json";
  write_file_atomic(p.string(), to_geojson(set));
  expect_same(load(p.string()), set);
  // An explicit format is not second-guessed.
  EXPECT_THROW(load(p.string(), {Format::ShapeJson}), InputError);
}

// ------------------------------------------------------------------- writers

TEST(IoWriters, RingsAreWrittenClosedAndOriented) {
  Polygon p;
  p.outer = {{0, 0}, {0, 4}, {4, 4}, {4, 0}};  // clockwise
  p.holes.push_back({{1, 1}, {3, 1}, {3, 3}});  // counter-clockwise
  EXPECT_EQ(to_wkt({p}), "POLYGON ((0 0, 4 0, 4 4, 0 4, 0 0), (1 1, 3 3, 3 1, 1 1))\n");
  EXPECT_EQ(to_poly({p}), "2\n4 out\n0 0\n4 0\n4 4\n0 4\n1 2 3 4\n3 in\n1 1\n3 3\n3 1\n1 2 3\n");
  const PolygonSet back = from_string(read_geojson, to_geojson({p}));
  ASSERT_EQ(back.size(), 1u);
  EXPECT_GT(signed_area(back[0].outer), 0);
  EXPECT_LT(signed_area(back[0].holes[0]), 0);
  EXPECT_EQ(back[0].outer.front(), (Point{0, 0}));
}

TEST(IoWriters, EmptySetGivesValidEmptyOutput) {
  EXPECT_EQ(to_wkt({}), "POLYGON EMPTY\n");
  EXPECT_EQ(to_poly({}), "0\n");
  EXPECT_NE(to_geojson({}).find("\"features\":["), std::string::npos);
}

TEST(IoWriters, NonFiniteCoordinatesAreRefused) {
  Polygon p;
  p.outer = {{0, 0}, {1, 0}, {std::numeric_limits<double>::quiet_NaN(), 1}};
  EXPECT_THROW(to_poly({p}), InputError);
  EXPECT_THROW(to_wkt({p}), InputError);
  p.outer[2].x = std::numeric_limits<double>::infinity();
  EXPECT_THROW(to_geojson({p}), InputError);
}

TEST(IoWriters, AtomicWriteReplacesAndLeavesNoTemporaryFile) {
  TempDir dir;
  const fs::path p = dir.path() / "file.txt";
  write_file_atomic(p.string(), "first");
  write_file_atomic(p.string(), "second, longer");
  EXPECT_EQ(slurp(p), "second, longer");
  EXPECT_EQ(testing::entries_in(dir.path()).size(), 1u);
}

TEST(IoWriters, AtomicWriteFailsWithInputError) {
  TempDir dir;
  try {
    write_file_atomic((dir.path() / "missing" / "file.txt").string(), "x");
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_NE(e.message().find("cannot write"), std::string::npos) << e.what();
  }
  // A directory in the way: rename fails and the temporary file is removed.
  fs::create_directories(dir.path() / "dir" / "inner");
  EXPECT_THROW(write_file_atomic((dir.path() / "dir").string(), "x"), InputError);
  EXPECT_EQ(testing::entries_in(dir.path()).size(), 1u);
}

TEST(IoWriters, SaveRejectsUnknownExtension) {
  TempDir dir;
  EXPECT_THROW(save((dir.path() / "x.svg").string(), awkward_set()), InputError);
  EXPECT_THROW(save((dir.path() / "x").string(), awkward_set()), InputError);
}

// Every output of a run is written or none; an output is never the input,
// never given twice, and a symlink is written through.
TEST(IoOutputs, AFailingOutputLeavesEveryOtherTargetAsItWas) {
  TempDir dir;
  const fs::path json = dir.path() / "out.json";
  write_file_atomic(json.string(), "old");
  EXPECT_THROW(write_outputs({{json.string(), "new"}, {(dir.path() / "missing" / "x.svg").string(), "svg"}}),
               InputError);
  EXPECT_EQ(slurp(json), "old");
  // Nothing left but the old file: no temporary file, no backup.
  EXPECT_EQ(testing::entries_in(dir.path()).size(), 1u);
  // A folder in the way of the second output: the first is not written either.
  fs::remove(json);
  fs::create_directories(dir.path() / "pic.svg");
  EXPECT_THROW(write_outputs({{json.string(), "new"}, {(dir.path() / "pic.svg").string(), "svg"}}), InputError);
  EXPECT_FALSE(fs::exists(json));
}

TEST(IoOutputs, OutputsThatNameTheInputOrEachOtherAreRefused) {
  TempDir dir;
  const fs::path in = dir.write("self.wkt", "POLYGON ((0 0, 1 0, 0 1))");
  fs::create_symlink(in, dir.path() / "link.json");
  EXPECT_THROW(check_output_paths({in.string()}, {in.string()}), InputError);
  EXPECT_THROW(check_output_paths({(dir.path() / "link.json").string()}, {in.string()}), InputError);
  EXPECT_THROW(check_output_paths({(dir.path() / "." / "self.wkt").string()}, {in.string()}), InputError);
  const std::string f = (dir.path() / "f").string();
  EXPECT_THROW(check_output_paths({f, f}, {}), InputError);
  EXPECT_THROW(write_outputs({{f, "a"}, {f, "b"}}), InputError);
  EXPECT_FALSE(fs::exists(f));
  EXPECT_THROW(check_output_paths({"-", "-"}, {}), InputError);
  EXPECT_NO_THROW(check_output_paths({f, "", "-", (dir.path() / "g").string()}, {in.string(), "-"}));
}

TEST(IoOutputs, ASymlinkIsWrittenThroughAndAReplacedFileKeepsItsMode) {
  TempDir dir;
  const fs::path real = dir.path() / "real.json";
  const fs::path link = dir.path() / "link.json";
  fs::create_symlink("real.json", link);  // dangling until written
  write_file_atomic(link.string(), "through");
  EXPECT_TRUE(fs::is_symlink(fs::symlink_status(link)));
  EXPECT_EQ(slurp(real), "through");
  fs::permissions(real, fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
  write_file_atomic(link.string(), "again");
  EXPECT_TRUE(fs::is_symlink(fs::symlink_status(link)));
  EXPECT_EQ(slurp(real), "again");
  EXPECT_EQ(fs::status(real).permissions() & fs::perms::all,
            fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
}

TEST(IoOutputs, ADeviceOrAFifoIsWrittenInPlaceNotReplaced) {
  TempDir dir;
  const fs::path fifo = dir.path() / "pipe.json";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  std::string got;
  std::thread reader([&] { got = slurp(fifo); });
  write_outputs({{fifo.string(), "to the pipe"}});
  reader.join();
  EXPECT_EQ(got, "to the pipe");
  EXPECT_TRUE(fs::is_fifo(fs::status(fifo)));
}

// ------------------------------------------------------------ readers

TEST(IoReaders, Utf8ByteOrderMarkIsSkippedInEveryTextFormat) {
  const fs::path regress = test_data() / "regress";
  for (const char* name : {"wkt_utf8_bom.wkt", "poly_utf8_bom.poly", "geojson_utf8_bom.geojson", "shape_json_utf8_bom.json"}) {
    const PolygonSet p = load((regress / name).string());
    ASSERT_EQ(p.size(), 1u) << name;
    EXPECT_EQ(p.front().outer.size(), 6u) << name;
    EXPECT_EQ(p.front().outer.front(), (Point{0, 0})) << name;
  }
  // Only at the start: elsewhere it is a character like any other.
  EXPECT_THROW(from_string(read_wkt, "POLYGON \xEF\xBB\xBF((0 0, 1 0, 0 1))"), InputError);
}

TEST(IoReaders, TruncatedImagesAndBadBitmapValuesAreRefused) {
  const fs::path regress = test_data() / "regress";
  const std::pair<const char*, const char*> cases[] = {
      {"image_gif_truncated_in_image_data.gif", "gif: truncated image data"},
      {"image_bmp_truncated_pixel_rows.bmp", "bmp: truncated pixel data"},
      {"image_p1_pixel_value_two.pgm", "netpbm: a P1 pixel must be 0 or 1, found 2"},
      {"image_truncated_pgm_promises_72m_pixels.pgm", "netpbm: truncated pixel data"},
  };
  for (const auto& [name, message] : cases) {
    try {
      load((regress / name).string());
      ADD_FAILURE() << name << ": no InputError";
    } catch (const InputError& e) {
      EXPECT_EQ(e.message(), message) << name;
      EXPECT_EQ(e.file(), (regress / name).string());
    }
  }
}

TEST(IoReaders, EveryPrefixOfAGifOrBmpIsRefusedOrGivesTheWholeImage) {
  // The regression files above are these cut at two thirds.
  for (const char* name : {"rect_hole.gif", "rect_hole.bmp"}) {
    const std::string bytes = slurp(test_data() / "images" / name);
    const auto* data = reinterpret_cast<const unsigned char*>(bytes.data());
    const Image whole = decode_image(data, bytes.size(), name);
    std::size_t refused = 0;
    for (std::size_t n = 0; n < bytes.size(); ++n) {
      try {
        const Image part = decode_image(data, n, name);
        // Only the bytes after the pixels (a GIF's trailer) may be missing.
        EXPECT_EQ(part.foreground, whole.foreground) << name << " cut at " << n;
      } catch (const InputError&) {
        ++refused;
      }
    }
    EXPECT_GE(refused + 2, bytes.size()) << name;
  }
}

TEST(IoReports, NamesThatAreNotUtf8AreWrittenAsReplacementCharacters) {
  std::istringstream in("POLYGON ((0 0, 10 0, 10 3, 3 3, 3 10, 0 10, 0 0))");
  const Shape s = normalize(read_wkt(in, "elbow").front());
  const std::string json = info_json("bad\xff.wkt", s, 6, 1);
  EXPECT_NE(json.find("bad\xEF\xBF\xBD.wkt"), std::string::npos) << json;
  EXPECT_NE(error_json("bad\xff", "x\xfe").find("\xEF\xBF\xBD"), std::string::npos);
}

// ------------------------------------------------------------ format choice

TEST(IoFormat, ByExtensionIgnoringCase) {
  EXPECT_EQ(format_from_path("a/b.poly"), Format::Poly);
  EXPECT_EQ(format_from_path("B.POLY"), Format::Poly);
  EXPECT_EQ(format_from_path("x.wkt"), Format::Wkt);
  EXPECT_EQ(format_from_path("x.GeoJSON"), Format::GeoJson);
  EXPECT_EQ(format_from_path("x.json"), Format::ShapeJson);
  for (const char* image : {"a.png", "a.gif", "a.PGM", "dir.d/a.bmp"}) EXPECT_EQ(format_from_path(image), Format::Image);
  EXPECT_THROW(format_from_path("a.txt"), InputError);
  EXPECT_THROW(format_from_path("noext"), InputError);
  EXPECT_THROW(format_from_path("dir.poly/"), InputError);
}

TEST(IoFormat, NamesRoundTrip) {
  for (Format f : {Format::Auto, Format::Poly, Format::Wkt, Format::GeoJson, Format::ShapeJson, Format::Image})
    EXPECT_EQ(format_from_name(format_name(f)), f);
  EXPECT_EQ(format_from_name("GeoJSON"), Format::GeoJson);
  EXPECT_THROW(format_from_name("svg"), InputError);
}

TEST(IoFormat, StdinNeedsAnExplicitFormat) {
  try {
    load("-");
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_NE(e.message().find("stdin needs an explicit format"), std::string::npos);
  }
}

TEST(IoFormat, MissingFileAndDirectoryAreInputErrors) {
  TempDir dir;
  EXPECT_THROW(load((dir.path() / "absent.poly").string()), InputError);
  fs::create_directories(dir.path() / "d.poly");
  EXPECT_THROW(load((dir.path() / "d.poly").string()), InputError);
}

TEST(IoFormat, VertexLimitIsEnforced) {
  const std::string square = (test_data() / "square.wkt").string();
  LoadOptions options;
  options.max_vertices = 4;
  EXPECT_EQ(load(square, options).size(), 1u);
  options.max_vertices = 3;
  try {
    load(square, options);
    FAIL() << "no exception";
  } catch (const LimitError& e) {
    EXPECT_EQ(e.message(), "too many vertices: 4") << e.what();
    EXPECT_EQ(e.limit(), "max-vertices");
    EXPECT_EQ(e.bound(), 3u);
  }
}

// ------------------------------------------------------------ good fixtures

TEST(IoFixtures, SquareWkt) {
  const PolygonSet s = load((test_data() / "square.wkt").string());
  ASSERT_EQ(s.size(), 1u);
  EXPECT_EQ(s[0].outer, (Ring{{0, 0}, {10, 0}, {10, 10}, {0, 10}}));
  EXPECT_TRUE(s[0].holes.empty());
}

TEST(IoFixtures, SquareHoleGeoJson) {
  const PolygonSet s = load((test_data() / "square_hole.geojson").string());
  ASSERT_EQ(s.size(), 1u);
  EXPECT_EQ(s[0].outer.size(), 4u);
  ASSERT_EQ(s[0].holes.size(), 1u);
  EXPECT_EQ(s[0].holes[0], (Ring{{3, 3}, {3, 7}, {7, 7}, {7, 3}}));
  EXPECT_DOUBLE_EQ(area(s[0]), 100 - 16);
}

TEST(IoFixtures, TwoChainsPolyAppliesIndexOrderAndAssignsHoles) {
  const PolygonSet s = load((test_data() / "two_chains.poly").string());
  ASSERT_EQ(s.size(), 2u);
  // The index line "1 4 3 2" turns the clockwise listing into CCW order.
  EXPECT_EQ(s[0].outer, (Ring{{20, 0}, {30, 0}, {30, 10}, {20, 10}}));
  EXPECT_TRUE(s[0].holes.empty());
  EXPECT_EQ(s[1].outer, (Ring{{0, 0}, {10, 0}, {10, 10}, {0, 10}}));
  ASSERT_EQ(s[1].holes.size(), 1u);  // the hole was listed before its outer chain
  EXPECT_EQ(s[1].holes[0], (Ring{{2, 2}, {2, 8}, {8, 8}, {8, 2}}));
}

TEST(IoFixtures, CrlfPoly) {
  const PolygonSet s = load((test_data() / "crlf.poly").string());
  ASSERT_EQ(s.size(), 1u);
  EXPECT_EQ(s[0].outer, (Ring{{0, 0}, {1, 0}, {0, 1}}));
}

TEST(IoFixtures, MultiWktDropsZAndSrid) {
  const PolygonSet s = load((test_data() / "multi.wkt").string());
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s[0].outer, (Ring{{0, 0}, {4, 0}, {4, 4}, {0, 4}}));
  ASSERT_EQ(s[0].holes.size(), 1u);
  EXPECT_EQ(s[0].holes[0].size(), 4u);
  EXPECT_EQ(s[1].outer, (Ring{{10, 10}, {12, 10}, {11, 12}}));
}

TEST(IoFixtures, FeatureCollectionWithMultiPolygonAndCollection) {
  const PolygonSet s = load((test_data() / "features.geojson").string());
  ASSERT_EQ(s.size(), 3u);
  EXPECT_EQ(s[0].outer, (Ring{{0, 0}, {1, 0}, {1, 1}}));
  EXPECT_EQ(s[1].outer, (Ring{{5, 5}, {6, 5}, {6, 6}}));  // unclosed ring, altitude dropped
  EXPECT_EQ(s[2].outer, (Ring{{-1.5, -1.5}, {-0.5, -1.5}, {-1, -0.5}}));
}

TEST(IoFixtures, ShapeStructureJsonDropsClosingPoint) {
  const PolygonSet s = load((test_data() / "shape.json").string());
  ASSERT_EQ(s.size(), 1u);
  EXPECT_EQ(s[0].outer, (Ring{{0.1, 0.2}, {0.9, 0.2}, {0.5, 0.95}}));
}

TEST(IoFixtures, GeoJsonInJsonFileIsSniffed) {
  const PolygonSet s = load((test_data() / "geojson_in.json").string());
  ASSERT_EQ(s.size(), 1u);
  EXPECT_EQ(s[0].outer, (Ring{{0, 0}, {2, 0}, {2, 2}}));
}

TEST(IoFixtures, PolyNumbersAreScannedLikeAnIstream) {
  // acd2d's bird.poly has lines such as "-6.64248.788605": two numbers.
  const PolygonSet s = from_string(read_poly, "1\n3 out\n0 0\n-6.64248.788605\n+1e1 -2 # note\n3 2 1\n");
  ASSERT_EQ(s.size(), 1u);
  EXPECT_EQ(s[0].outer, (Ring{{10, -2}, {-6.64248, 0.788605}, {0, 0}}));
}

TEST(IoFixtures, PolyIgnoresContentAfterTheDeclaredChains) {
  const PolygonSet s = from_string(read_poly, "1\n3 out\n0 0\n1 0\n0 1\n1 2 3\n3 in\nrubbish\n");
  ASSERT_EQ(s.size(), 1u);
  EXPECT_TRUE(s[0].holes.empty());
}

TEST(IoFixtures, NestedOuterChainsTakeTheSmallestContainingHost) {
  // An island inside a lake: the island's hole belongs to the island.
  const std::string text =
      "4\n4 out\n0 0\n100 0\n100 100\n0 100\n1 2 3 4\n"
      "4 in\n10 10\n10 90\n90 90\n90 10\n1 2 3 4\n"
      "4 out\n20 20\n80 20\n80 80\n20 80\n1 2 3 4\n"
      "4 in\n40 40\n40 60\n60 60\n60 40\n1 2 3 4\n";
  const PolygonSet s = from_string(read_poly, text);
  ASSERT_EQ(s.size(), 2u);
  ASSERT_EQ(s[0].holes.size(), 1u);
  EXPECT_EQ(s[0].holes[0][0], (Point{10, 10}));
  ASSERT_EQ(s[1].holes.size(), 1u);
  EXPECT_EQ(s[1].holes[0][0], (Point{40, 40}));
}

TEST(IoFixtures, ErrorLocationIsInWhat) {
  try {
    from_string(read_wkt, "POLYGON ((0 0,\n1 0,\n1 q, 0 0))");
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "test");
    EXPECT_EQ(e.line(), 3);
    EXPECT_EQ(e.vertex(), 2);
    EXPECT_EQ(std::string(e.what()), "test:3: ring 1: coordinate 'q' is not a number (vertex 2)");
  }
}

// ------------------------------------------------------------ bad fixtures

struct BadFile {
  const char* file;
  const char* expected;  // substring of InputError::message()
  int line;              // expected InputError::line(), -1 = not checked
};

const BadFile kBadFiles[] = {
    {"poly_truncated.poly", "chain 1: expected 12 vertex lines, found 7", -1},
    {"poly_short_vertex_lines.poly", "chain 1: expected 5 vertex lines, found 3", 6},
    {"poly_index_out_of_range.poly", "index 9 out of range 1..8", 11},
    {"poly_index_repeated.poly", "index 2 appears twice", 7},
    {"poly_index_short.poly", "expected 4 indices, found 3", -1},
    {"poly_index_letter.poly", "index 'x' is not a whole number", 7},
    {"poly_nan.poly", "coordinate 'nan' is not finite", 4},
    {"poly_overflow.poly", "coordinate '1e999' is out of the range of a double", 4},
    {"poly_letters.poly", "coordinate 'abc' is not a number", 4},
    {"poly_three_numbers.poly", "a vertex line holds 2 numbers (x y), found 3", 4},
    {"poly_huge_count.poly", "header claims 1000000000000 vertices", 2},
    {"poly_million.poly", "expected 1000000 vertex lines, found 3", 6},
    {"poly_bad_type.poly", "type 'up' must be 'out' or 'in'", 2},
    {"poly_missing_chain.poly", "expected 2 chains, found 1", -1},
    {"poly_zero_chains.poly", "chain count 0 must be at least 1", 1},
    {"poly_only_holes.poly", "no 'out' chain", -1},
    {"poly_hole_outside.poly", "hole chain 2 is not inside any 'out' chain", 7},
    {"poly_bad_chain_count.poly", "expected the number of chains on the first line, found 'two'", 2},
    {"poly_empty.poly", "empty file", -1},
    {"poly_comments_only.poly", "empty file", -1},
    {"poly_two_vertices.poly", "chain 1 has 2 vertices, needs at least 3", 2},
    {"poly_bad_header.poly", "expected a header 'N out' or 'N in', found 'out 3'", 2},
    {"poly_binary.poly", "expected the number of chains on the first line", 1},
    {"wkt_unbalanced.wkt", "unbalanced parentheses", -1},
    {"wkt_extra_paren.wkt", "unbalanced parentheses: extra ')'", 1},
    {"wkt_linestring.wkt", "unknown WKT type LINESTRING", 1},
    {"wkt_empty_polygon.wkt", "POLYGON EMPTY: the geometry is empty", 1},
    {"wkt_letters.wkt", "ring 1: coordinate 'x' is not a number", 1},
    {"wkt_untagged_z.wkt", "a point has more than 2 numbers", 1},
    {"wkt_nan.wkt", "coordinate 'nan' is not finite", 2},
    {"wkt_two_points.wkt", "ring 1 has 2 vertices, needs at least 3", -1},
    {"wkt_trailing_text.wkt", "unexpected text after the geometry: 'POLYGON'", 1},
    {"wkt_bad_dimension.wkt", "unknown WKT dimension 'q'", 1},
    {"wkt_missing_comma.wkt", "expected ',' or ')', found '('", 1},
    {"wkt_empty.wkt", "empty file", -1},
    {"geojson_wrong_type.geojson", "unsupported GeoJSON type 'LineString'", -1},
    {"geojson_missing_coordinates.geojson", "missing \"coordinates\" member", -1},
    {"geojson_invalid.geojson", "invalid JSON", 3},
    {"geojson_point_feature.geojson", "features[1].geometry: unsupported GeoJSON type 'Point'", -1},
    {"geojson_null_geometry.geojson", "the feature has no geometry", -1},
    {"geojson_string_coordinate.geojson", "coordinates[0]: coordinate is not a number", -1},
    {"geojson_deep.geojson", "JSON nested deeper than 64 levels", 1},
    {"geojson_no_type.geojson", "missing \"type\" member", -1},
    {"geojson_empty_collection.geojson", "no polygons in the file", -1},
    {"geojson_short_position.geojson", "a position needs [x, y]", -1},
    {"geojson_empty.geojson", "empty file", -1},
    {"json_no_points.json", "missing \"points\" array", -1},
    {"json_points_not_array.json", "\"points\" is not an array", -1},
    {"json_point_missing_y.json", "points[2]: missing \"y\"", -1},
    {"json_array.json", "expected a JSON object with a \"points\" array, found array", -1},
    {"json_two_points.json", "has 2 vertices, needs at least 3", -1},
    {"json_garbage.json", "invalid JSON", 1},
    {"unknown_extension.xyz", "unknown file extension '.xyz'", -1},
    {"no_extension", "without a file extension", -1},
};

class IoBadFile : public ::testing::TestWithParam<BadFile> {};

TEST_P(IoBadFile, FailsWithItsMessage) {
  const BadFile& bad = GetParam();
  const fs::path p = test_data() / "bad" / bad.file;
  ASSERT_TRUE(fs::exists(p)) << p;
  try {
    const PolygonSet s = load(p.string());
    FAIL() << "loaded " << s.size() << " polygons from " << bad.file;
  } catch (const InputError& e) {
    EXPECT_NE(e.message().find(bad.expected), std::string::npos)
        << "file " << bad.file << "\n  message:  " << e.message() << "\n  expected: " << bad.expected;
    EXPECT_EQ(e.file(), p.string());
    if (bad.line >= 0) {
      EXPECT_EQ(e.line(), bad.line) << e.what();
    }
  }
}

std::string bad_file_test_name(const ::testing::TestParamInfo<BadFile>& info) {
  std::string name = info.param.file;
  for (char& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return name;
}

INSTANTIATE_TEST_SUITE_P(Io, IoBadFile, ::testing::ValuesIn(kBadFiles), bad_file_test_name);

TEST(IoBadFiles, TableListsEveryFileInTheFolder) {
  std::set<std::string> listed;
  for (const BadFile& b : kBadFiles) EXPECT_TRUE(listed.insert(b.file).second) << "listed twice: " << b.file;
  std::set<std::string> present;
  for (const fs::path& e : testing::entries_in(test_data() / "bad")) present.insert(e.filename().string());
  EXPECT_EQ(listed, present);
  EXPECT_GE(present.size(), 24u);
}

// -------------------------------------------------------------- robustness

using Reader = PolygonSet (*)(std::istream&, const std::string&);

// Runs a reader on `text`: it must return or throw InputError, nothing else.
void expect_clean(Reader reader, const std::string& text) {
  std::istringstream in(text);
  try {
    (void)reader(in, "fuzz");
  } catch (const InputError&) {
  } catch (const std::exception& e) {
    ADD_FAILURE() << "non-InputError " << e.what() << " on input of " << text.size() << " bytes";
  }
}

std::vector<std::pair<Reader, std::string>> good_inputs() {
  std::vector<std::pair<Reader, std::string>> inputs;
  for (const char* f : {"two_chains.poly", "crlf.poly"}) inputs.emplace_back(read_poly, slurp(test_data() / f));
  for (const char* f : {"square.wkt", "multi.wkt"}) inputs.emplace_back(read_wkt, slurp(test_data() / f));
  for (const char* f : {"square_hole.geojson", "features.geojson"})
    inputs.emplace_back(read_geojson, slurp(test_data() / f));
  inputs.emplace_back(read_shape_json, slurp(test_data() / "shape.json"));
  return inputs;
}

TEST(IoRobustness, EveryPrefixOfAGoodFileIsHandled) {
  for (const auto& [reader, text] : good_inputs()) {
    ASSERT_FALSE(text.empty());
    for (std::size_t n = 0; n <= text.size(); ++n) expect_clean(reader, text.substr(0, n));
  }
}

TEST(IoRobustness, RandomByteEditsAreHandled) {
  std::mt19937 rng(12345);
  for (const auto& [reader, text] : good_inputs()) {
    for (int round = 0; round < 400; ++round) {
      std::string t = text;
      const int edits = 1 + static_cast<int>(rng() % 4);
      for (int e = 0; e < edits; ++e) {
        const std::size_t at = rng() % t.size();
        switch (rng() % 3) {
          case 0: t[at] = static_cast<char>(rng() % 256); break;
          case 1: t.erase(at, 1); break;
          default: t.insert(at, 1, "()[]{},.-+e0123456789 \n#\"\0"[rng() % 26]); break;
        }
        if (t.empty()) t = "x";
      }
      expect_clean(reader, t);
    }
  }
}

TEST(IoRobustness, RandomBytesAreHandledByEveryReader) {
  std::mt19937 rng(777);
  for (int round = 0; round < 200; ++round) {
    std::string t(rng() % 300, '\0');
    for (char& c : t) c = static_cast<char>(rng() % 256);
    for (Reader r : {read_poly, read_wkt, read_geojson, read_shape_json}) expect_clean(r, t);
  }
}

TEST(IoRobustness, DeepNestingDoesNotRecurse) {
  const std::string deep(1'000'000, '[');
  expect_clean(read_geojson, deep);
  expect_clean(read_shape_json, deep);
  expect_clean(read_wkt, "MULTIPOLYGON " + std::string(100'000, '('));
  std::string collections;
  for (int i = 0; i < 20; ++i) collections += "{\"type\":\"GeometryCollection\",\"geometries\":[";
  expect_clean(read_geojson, collections);
}

// ------------------------------------------------------------------ real data

TEST(IoRealData, EveryAcd2dPolyLoads) {
  ALPHADECOMP_REQUIRE_DATA("acd2d");
  const auto files = testing::files_under(data_path_, ".poly");
  EXPECT_EQ(files.size(), 54u);
  for (const fs::path& f : files) {
    SCOPED_TRACE(f.string());
    PolygonSet s;
    ASSERT_NO_THROW(s = load(f.string()));
    ASSERT_FALSE(s.empty());
    for (const Polygon& p : s) EXPECT_GE(p.outer.size(), 3u);
  }
}

TEST(IoRealData, Acd2dChainsLandWhereTheyBelong) {
  ALPHADECOMP_REQUIRE_DATA("acd2d");
  auto holes = [&](const char* name) {
    const PolygonSet s = load((data_path_ / name).string());
    std::vector<std::size_t> h;
    for (const Polygon& p : s) h.push_back(p.holes.size());
    return h;
  };
  EXPECT_EQ(holes("neuron/neuron.poly"), (std::vector<std::size_t>{18}));
  EXPECT_EQ(holes("fisheye.poly"), (std::vector<std::size_t>{3}));
  EXPECT_EQ(holes("hole3.poly"), (std::vector<std::size_t>{3}));
  EXPECT_EQ(holes("simple5.poly"), (std::vector<std::size_t>{0}));  // chain count 1, extra chains ignored
  EXPECT_EQ(holes("neuron/nacd.poly").size(), 234u);
  const PolygonSet bird = load((data_path_ / "bird.poly").string());
  ASSERT_EQ(bird.size(), 1u);
  ASSERT_EQ(bird[0].outer.size(), 275u);
  EXPECT_EQ(bird[0].outer[44], (Point{-6.64248, 0.788605}));  // the line "-6.64248.788605"
}

TEST(IoRealData, FormatDescriptionItselfParses) {
  ALPHADECOMP_REQUIRE_DATA("acd2d");
  std::ifstream in(data_path_ / "POLY_FORMAT.txt");
  const PolygonSet s = read_poly(in, "POLY_FORMAT.txt");
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s[0].outer, (Ring{{10, 10}, {0, 10}, {0, 0}}));  // index line "3 2 1"
  ASSERT_EQ(s[0].holes.size(), 1u);
  EXPECT_EQ(s[1].outer.size(), 4u);
}

TEST(IoRealData, EveryShapeStructureOutlineLoads) {
  ALPHADECOMP_REQUIRE_DATA("shape-structure/Shapes");
  std::size_t count = 0;
  for (const fs::path& f : testing::files_in(data_path_, ".json")) {
    SCOPED_TRACE(f.string());
    PolygonSet s;
    ASSERT_NO_THROW(s = load(f.string()));
    ASSERT_EQ(s.size(), 1u);
    EXPECT_GE(s[0].outer.size(), 100u);
    EXPECT_NE(s[0].outer.front(), s[0].outer.back());
    ++count;
  }
  EXPECT_EQ(count, 564u);
}

TEST(IoRealData, ImagesLoadThroughTheTracer) {
  ALPHADECOMP_REQUIRE_DATA("mpeg7");
  const fs::path gif = data_path_ / "apple-1.gif";
  if (!fs::exists(gif)) GTEST_SKIP() << "mpeg7/apple-1.gif not found";
  const PolygonSet s = load(gif.string());
  ASSERT_EQ(s.size(), 1u);
  EXPECT_GT(s[0].outer.size(), 20u);
  EXPECT_GT(area(s[0]), 100);
  const PolygonSet inverted = load(gif.string(), {Format::Auto, true});
  ASSERT_EQ(inverted.size(), 1u);
  EXPECT_NE(area(inverted[0]), area(s[0]));
}

}  // namespace
}  // namespace alphadecomp
