// Binary image reading and tracing.
#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <cmath>
#include <map>
#include <ostream>
#include <random>
#include <string>
#include <vector>

#include "alphadecomp/errors.hpp"
#include "alphadecomp/geometry.hpp"
#include "alphadecomp/trace.hpp"
#include "test_util.hpp"

namespace ad = alphadecomp;
using ad::Image;
using ad::Point;
using ad::Polygon;
using ad::Ring;

namespace alphadecomp {
// Readable failure messages for rings.
void PrintTo(const Point& p, std::ostream* os) { *os << "(" << p.x << ", " << p.y << ")"; }
}  // namespace alphadecomp

namespace {

// Rows top first; '#' is foreground.
Image picture(const std::vector<std::string>& rows) {
  Image im;
  im.height = static_cast<int>(rows.size());
  im.width = static_cast<int>(rows.front().size());
  for (const auto& r : rows) {
    for (char c : r) im.foreground.push_back(c == '#' ? 1 : 0);
  }
  return im;
}

bool fg(const Image& im, int col, int row) {
  return col >= 0 && row >= 0 && col < im.width && row < im.height &&
         im.foreground[static_cast<std::size_t>(row * im.width + col)] != 0;
}

// Reference labelling, independent of the tracer: 8-connected flood fill.
// Returns the label per pixel (-1 background) and the pixel count per label.
std::pair<std::vector<int>, std::vector<std::size_t>> flood_labels(const Image& im) {
  std::vector<int> label(im.foreground.size(), -1);
  std::vector<std::size_t> count;
  for (int row = 0; row < im.height; ++row) {
    for (int col = 0; col < im.width; ++col) {
      if (!fg(im, col, row) || label[static_cast<std::size_t>(row * im.width + col)] >= 0) continue;
      const int k = static_cast<int>(count.size());
      count.push_back(0);
      std::vector<std::pair<int, int>> stack{{col, row}};
      label[static_cast<std::size_t>(row * im.width + col)] = k;
      while (!stack.empty()) {
        auto [c, r] = stack.back();
        stack.pop_back();
        ++count.back();
        for (int dr = -1; dr <= 1; ++dr) {
          for (int dc = -1; dc <= 1; ++dc) {
            const int nc = c + dc;
            const int nr = r + dr;
            if (!fg(im, nc, nr) || label[static_cast<std::size_t>(nr * im.width + nc)] >= 0) continue;
            label[static_cast<std::size_t>(nr * im.width + nc)] = k;
            stack.emplace_back(nc, nr);
          }
        }
      }
    }
  }
  return {label, count};
}

double cross(Point o, Point a, Point b) { return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x); }

bool on_segment(Point p, Point a, Point b) {
  return cross(a, b, p) == 0 && std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) &&
         std::min(a.y, b.y) <= p.y && p.y <= std::max(a.y, b.y);
}

// Exact for the tracer's dyadic coordinates.
bool segments_meet(Point a, Point b, Point c, Point d) {
  const double d1 = cross(a, b, c);
  const double d2 = cross(a, b, d);
  const double d3 = cross(c, d, a);
  const double d4 = cross(c, d, b);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) return true;
  return on_segment(c, a, b) || on_segment(d, a, b) || on_segment(a, c, d) || on_segment(b, c, d);
}

struct Edge {
  Point a;
  Point b;
  std::size_t ring;
  std::size_t index;
  std::size_t ring_size;
};

// Brute-force simplicity check, independent of crossing_edges(): no two edges
// meet except consecutive edges of one ring at their shared vertex.
bool brute_force_simple(const Polygon& p) {
  std::vector<Edge> edges;
  for (std::size_t k = 0; k < p.boundary_count(); ++k) {
    const Ring& r = p.boundary(k);
    for (std::size_t i = 0; i < r.size(); ++i) edges.push_back({r[i], r[(i + 1) % r.size()], k, i, r.size()});
  }
  for (std::size_t i = 0; i < edges.size(); ++i) {
    for (std::size_t j = i + 1; j < edges.size(); ++j) {
      const Edge& e = edges[i];
      const Edge& f = edges[j];
      const bool next = e.ring == f.ring && (e.index + 1) % e.ring_size == f.index;
      const bool prev = e.ring == f.ring && (f.index + 1) % f.ring_size == e.index;
      if (next || prev) {
        // Sharing one vertex is fine; the far ends must not touch the other edge.
        const Point far_e = next ? e.a : e.b;
        const Point far_f = next ? f.b : f.a;
        if (on_segment(far_e, f.a, f.b) || on_segment(far_f, e.a, e.b)) return false;
        continue;
      }
      if (segments_meet(e.a, e.b, f.a, f.b)) return false;
    }
  }
  return true;
}

bool has_collinear_vertex(const Ring& r) {
  for (std::size_t i = 0; i < r.size(); ++i) {
    if (cross(r[(i + r.size() - 1) % r.size()], r[i], r[(i + 1) % r.size()]) == 0) return true;
  }
  return false;
}

bool starts_at_smallest(const Ring& r) {
  return std::all_of(r.begin(), r.end(), [&](Point q) {
    return r.front().x < q.x || (r.front().x == q.x && r.front().y <= q.y);
  });
}

Point pixel_centre(const Image& im, int col, int row) { return {col + 0.5, im.height - row - 0.5}; }

// Everything a traced component must satisfy: exact area, simple, oriented,
// canonical, and covering exactly its own pixel centres.
void expect_valid_component(const Image& im, const Polygon& p, const std::vector<int>& label, int k,
                            std::size_t pixels) {
  EXPECT_EQ(ad::area(p), static_cast<double>(pixels));
  EXPECT_TRUE(ad::is_ccw(p.outer));
  for (const Ring& h : p.holes) EXPECT_FALSE(ad::is_ccw(h));
  for (std::size_t b = 0; b < p.boundary_count(); ++b) {
    EXPECT_FALSE(has_collinear_vertex(p.boundary(b))) << "boundary " << b;
    EXPECT_TRUE(starts_at_smallest(p.boundary(b))) << "boundary " << b;
  }
  EXPECT_TRUE(ad::crossing_edges(p).empty());
  if (p.vertex_count() < 400) {
    EXPECT_TRUE(brute_force_simple(p));
  }
  for (int row = 0; row < im.height; ++row) {
    for (int col = 0; col < im.width; ++col) {
      const bool mine = label[static_cast<std::size_t>(row * im.width + col)] == k;
      ASSERT_EQ(ad::locate(p, pixel_centre(im, col, row)), mine ? 1 : -1) << "pixel " << col << "," << row;
    }
  }
}

std::string pgm(const Image& im, bool fg_white) {
  std::string s = "P5\n# written by trace_test\n" + std::to_string(im.width) + " " + std::to_string(im.height) +
                  "\n255\n";
  for (auto v : im.foreground) s.push_back(static_cast<char>((v != 0) == fg_white ? 255 : 0));
  return s;
}

Image decode(const std::string& bytes, bool invert = false) {
  return ad::decode_image(reinterpret_cast<const unsigned char*>(bytes.data()), bytes.size(), "mem.pgm", invert);
}

// Minimal encoders, so the tests need no image library of their own: PNG
// with stored (uncompressed) deflate blocks, and 24-bit BMP.
void put_be32(std::string& s, std::uint32_t v) {
  for (int shift = 24; shift >= 0; shift -= 8) s.push_back(static_cast<char>((v >> shift) & 0xFF));
}
void put_le(std::string& s, std::uint32_t v, int bytes) {
  for (int i = 0; i < bytes; ++i) s.push_back(static_cast<char>((v >> (8 * i)) & 0xFF));
}
std::uint32_t crc32(const std::string& data) {
  std::uint32_t c = 0xFFFFFFFFu;
  for (unsigned char b : data) {
    c ^= b;
    for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xEDB88320u & (0u - (c & 1u)));
  }
  return c ^ 0xFFFFFFFFu;
}
void png_chunk(std::string& out, const std::string& type, const std::string& data) {
  put_be32(out, static_cast<std::uint32_t>(data.size()));
  out += type + data;
  put_be32(out, crc32(type + data));
}
// channels 1 (grey) or 4 (RGBA), rows top first.
std::string encode_png(int w, int h, int channels, const std::vector<unsigned char>& px) {
  std::string raw;
  for (int row = 0; row < h; ++row) {
    raw.push_back(0);  // filter: none
    const auto* begin = px.data() + static_cast<std::size_t>(row * w * channels);
    raw.append(begin, begin + w * channels);
  }
  std::string z = "\x78\x01";
  z.push_back(1);  // final stored block; the test images are far below 64 KiB
  put_le(z, static_cast<std::uint32_t>(raw.size()), 2);
  put_le(z, static_cast<std::uint32_t>(~raw.size() & 0xFFFF), 2);
  z += raw;
  std::uint32_t a = 1;
  std::uint32_t b = 0;
  for (unsigned char c : raw) {
    a = (a + c) % 65521;
    b = (b + a) % 65521;
  }
  put_be32(z, (b << 16) | a);
  std::string ihdr;
  put_be32(ihdr, static_cast<std::uint32_t>(w));
  put_be32(ihdr, static_cast<std::uint32_t>(h));
  ihdr += std::string{8, static_cast<char>(channels == 1 ? 0 : 6), 0, 0, 0};
  std::string out = "\x89PNG\r\n\x1a\n";
  png_chunk(out, "IHDR", ihdr);
  png_chunk(out, "IDAT", z);
  png_chunk(out, "IEND", "");
  return out;
}
std::string encode_bmp(int w, int h, const std::vector<unsigned char>& grey) {
  const int row_bytes = (3 * w + 3) / 4 * 4;
  std::string out = "BM";
  put_le(out, static_cast<std::uint32_t>(54 + row_bytes * h), 4);
  put_le(out, 0, 4);
  put_le(out, 54, 4);
  put_le(out, 40, 4);
  put_le(out, static_cast<std::uint32_t>(w), 4);
  put_le(out, static_cast<std::uint32_t>(h), 4);  // positive: bottom row first
  put_le(out, 1, 2);
  put_le(out, 24, 2);
  for (int i = 0; i < 6; ++i) put_le(out, 0, 4);
  for (int row = h - 1; row >= 0; --row) {
    for (int col = 0; col < w; ++col) out.append(3, static_cast<char>(grey[static_cast<std::size_t>(row * w + col)]));
    out.append(static_cast<std::size_t>(row_bytes - 3 * w), '\0');
  }
  return out;
}

const std::vector<std::string> kRing = {
    ".......",
    ".#####.",
    ".#...#.",
    ".#...#.",
    ".#####.",
    ".......",
};

}  // namespace

TEST(Trace, SinglePixelIsAUnitSquare) {
  const Polygon p = ad::trace(picture({"...", ".#.", "..."}));
  EXPECT_EQ(p.outer, (Ring{{1, 1}, {2, 1}, {2, 2}, {1, 2}}));
  EXPECT_TRUE(p.holes.empty());
}

TEST(Trace, StraightRunsAreSingleEdges) {
  const Image im = picture({"......", ".####.", ".####.", ".####.", "......"});
  const Polygon p = ad::trace(im);
  // Row 1 from the top of a 5-row image spans y in [1, 4].
  EXPECT_EQ(p.outer, (Ring{{1, 1}, {5, 1}, {5, 4}, {1, 4}}));
  EXPECT_EQ(ad::area(p), 12);
}

TEST(Trace, ShapeTouchingTheImageBorder) {
  const Image im = picture({"##", "##"});
  EXPECT_EQ(ad::trace(im).outer, (Ring{{0, 0}, {2, 0}, {2, 2}, {0, 2}}));
}

TEST(Trace, SquareWithHole) {
  const Image im = picture(kRing);
  const Polygon p = ad::trace(im);
  EXPECT_EQ(p.outer, (Ring{{1, 1}, {6, 1}, {6, 5}, {1, 5}}));
  ASSERT_EQ(p.holes.size(), 1u);
  // Hole: clockwise, interior of P on its left.
  EXPECT_EQ(p.holes[0], (Ring{{2, 2}, {2, 4}, {5, 4}, {5, 2}}));
  EXPECT_EQ(ad::area(p), 14);
  const auto [label, count] = flood_labels(im);
  expect_valid_component(im, p, label, 0, count[0]);
}

TEST(Trace, CheckerboardPinchIsOneSimpleComponent) {
  const Image im = picture({"#.", ".#"});
  const Polygon p = ad::trace(im);
  EXPECT_TRUE(p.holes.empty());
  EXPECT_EQ(ad::area(p), 2);
  // 8 pixel corners with the shared corner split into two per pass.
  EXPECT_EQ(p.outer.size(), 10u);
  const auto [label, count] = flood_labels(im);
  expect_valid_component(im, p, label, 0, 2);
  // The shared corner itself is no longer a vertex: the passes are apart.
  EXPECT_EQ(std::count(p.outer.begin(), p.outer.end(), Point{1, 1}), 0);
}

TEST(Trace, BothPinchOrientationsAndFullCheckerboard) {
  for (const auto& rows : std::vector<std::vector<std::string>>{
           {".#", "#."}, {"#.#", ".#.", "#.#"}, {".#.#", "#.#.", ".#.#", "#.#."}}) {
    const Image im = picture(rows);
    const auto [label, count] = flood_labels(im);
    ASSERT_EQ(count.size(), 1u);
    const Polygon p = ad::trace(im);
    expect_valid_component(im, p, label, 0, count[0]);
  }
}

TEST(Trace, HoleTouchingOutsideAtACornerStaysAHole) {
  // Background is 4-connected: the hole at (2,2) does not leak to (3,3).
  const Image im = picture({".....", ".###.", ".#.#.", ".##..", "....."});
  const Polygon p = ad::trace(im);
  ASSERT_EQ(p.holes.size(), 1u);
  EXPECT_EQ(ad::area(p), 7);
  const auto [label, count] = flood_labels(im);
  expect_valid_component(im, p, label, 0, 7);
}

TEST(Trace, TwoHolesTouchingAtACorner) {
  const Image im = picture({"......", ".####.", ".#.##.", ".##.#.", ".####.", "......"});
  const Polygon p = ad::trace(im);
  EXPECT_EQ(p.holes.size(), 2u);
  EXPECT_EQ(ad::area(p), 14);
  const auto [label, count] = flood_labels(im);
  expect_valid_component(im, p, label, 0, 14);
}

TEST(Trace, HoleTouchingItselfAtAPinch) {
  // (3,3) hangs on (4,4) by a corner; the hole around it passes that corner twice.
  const Image im = picture({".......", ".#####.", ".#...#.", ".#.#.#.", ".#..##.", ".#####.", "......."});
  const Polygon p = ad::trace(im);
  ASSERT_EQ(p.holes.size(), 1u);
  EXPECT_EQ(ad::area(p), 18);
  const auto [label, count] = flood_labels(im);
  expect_valid_component(im, p, label, 0, 18);
}

TEST(Trace, LargestComponentIsKept) {
  const Image im = picture({"#......", "..###..", "..###..", "#.....#"});
  EXPECT_EQ(ad::largest_component_pixels(im), 6u);
  const Polygon p = ad::trace(im);
  EXPECT_EQ(p.outer, (Ring{{2, 1}, {5, 1}, {5, 3}, {2, 3}}));
  const std::vector<Polygon> all = ad::trace_all(im);
  ASSERT_EQ(all.size(), 4u);
  EXPECT_EQ(all[0].outer, p.outer);
  // Equal sizes keep scan order (top row first).
  EXPECT_EQ(all[1].outer.front(), (Point{0, 3}));
  EXPECT_EQ(all[2].outer.front(), (Point{0, 0}));
  EXPECT_EQ(all[3].outer.front(), (Point{6, 0}));
}

TEST(Trace, DiagonalNeighboursAreOneComponent) {
  const Image im = picture({"##..", "##..", "..##", "..##"});
  EXPECT_EQ(ad::largest_component_pixels(im), 8u);
  EXPECT_EQ(ad::trace_all(im).size(), 1u);
}

TEST(Trace, IslandInAHoleIsItsOwnComponent) {
  Image im = picture({".......", ".#####.", ".#...#.", ".#.#.#.", ".#...#.", ".#####.", "......."});
  const std::vector<Polygon> all = ad::trace_all(im);
  ASSERT_EQ(all.size(), 2u);
  EXPECT_EQ(all[0].holes.size(), 1u);
  EXPECT_EQ(ad::area(all[0]), 16);
  EXPECT_EQ(all[1].outer, (Ring{{3, 3}, {4, 3}, {4, 4}, {3, 4}}));
}

TEST(Trace, NoForegroundThrows) {
  const Image im = picture({"...", "..."});
  try {
    (void)ad::trace(im);
    FAIL() << "expected InputError";
  } catch (const ad::InputError& e) {
    EXPECT_EQ(e.message(), "no foreground");
  }
  EXPECT_THROW((void)ad::trace_all(im), ad::InputError);
  EXPECT_EQ(ad::largest_component_pixels(im), 0u);
  EXPECT_THROW((void)ad::trace(Image{}), ad::InputError);
}

TEST(Trace, MismatchedBufferThrows) {
  Image im = picture({"##", "##"});
  im.width = 3;
  EXPECT_THROW((void)ad::trace(im), ad::InputError);
}

TEST(Trace, RandomImagesGiveExactSimplePolygons) {
  std::mt19937 rng(20120101);
  for (int trial = 0; trial < 300; ++trial) {
    Image im;
    im.width = 4 + static_cast<int>(rng() % 21);
    im.height = 4 + static_cast<int>(rng() % 21);
    const unsigned density = 30 + rng() % 50;
    for (int i = 0; i < im.width * im.height; ++i) im.foreground.push_back(rng() % 100 < density ? 1 : 0);
    const auto [label, count] = flood_labels(im);
    if (count.empty()) continue;
    const std::vector<Polygon> all = ad::trace_all(im);
    ASSERT_EQ(all.size(), count.size()) << "trial " << trial;
    std::size_t total = 0;
    for (const Polygon& p : all) {
      // Find the reference label from an inside pixel centre.
      int k = -1;
      for (int row = 0; row < im.height && k < 0; ++row) {
        for (int col = 0; col < im.width && k < 0; ++col) {
          const int l = label[static_cast<std::size_t>(row * im.width + col)];
          if (l >= 0 && ad::locate(p, pixel_centre(im, col, row)) == 1) k = l;
        }
      }
      ASSERT_GE(k, 0);
      expect_valid_component(im, p, label, k, count[static_cast<std::size_t>(k)]);
      total += count[static_cast<std::size_t>(k)];
      if (::testing::Test::HasFailure()) FAIL() << "trial " << trial;
    }
    EXPECT_EQ(total, static_cast<std::size_t>(std::count(im.foreground.begin(), im.foreground.end(), 1)));
    for (std::size_t i = 1; i < all.size(); ++i) EXPECT_GE(ad::area(all[i - 1]), ad::area(all[i]));
    EXPECT_EQ(ad::largest_component_pixels(im), static_cast<std::size_t>(ad::area(all[0])));
  }
}

TEST(Trace, NormalizeKeepsTracedPolygonsUnchanged) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 100; ++trial) {
    Image im;
    im.width = 20;
    im.height = 16;
    for (int i = 0; i < im.width * im.height; ++i) im.foreground.push_back(rng() % 100 < 60 ? 1 : 0);
    if (std::count(im.foreground.begin(), im.foreground.end(), 1) == 0) continue;
    const Polygon p = ad::trace(im);
    const ad::Shape s = ad::normalize(p);
    EXPECT_EQ(ad::area(s.polygon), ad::area(p)) << "trial " << trial;
    EXPECT_EQ(s.polygon.outer, p.outer) << "trial " << trial;
    EXPECT_EQ(s.polygon.holes.size(), p.holes.size()) << "trial " << trial;
    EXPECT_EQ(s.polygon.vertex_count(), p.vertex_count()) << "trial " << trial;
  }
}

// ------------------------------------------------------------------ reading

TEST(ReadImage, BorderDecidesBackground) {
  const Image im = picture(kRing);
  // White shape on black and black shape on white give the same foreground.
  EXPECT_EQ(decode(pgm(im, true)).foreground, im.foreground);
  EXPECT_EQ(decode(pgm(im, false)).foreground, im.foreground);
  const Image dec = decode(pgm(im, false));
  EXPECT_EQ(dec.width, 7);
  EXPECT_EQ(dec.height, 6);
}

TEST(ReadImage, MajorityOfBorderWins) {
  // '#' covers 5 of the 8 border pixels, so it is the background in either
  // colour, and the other class is the foreground although it touches the border.
  const Image im = picture({"###", "#..", "#.."});
  const Image other = picture({"...", ".##", ".##"});
  EXPECT_EQ(decode(pgm(im, true)).foreground, other.foreground);
  EXPECT_EQ(decode(pgm(im, false)).foreground, other.foreground);
  // Fewer than half: '#' is the foreground again.
  const Image minority = picture({"##.", "#..", "..."});
  EXPECT_EQ(decode(pgm(minority, true)).foreground, minority.foreground);
  EXPECT_EQ(decode(pgm(minority, false)).foreground, minority.foreground);
}

TEST(ReadImage, BorderTieMakesDarkTheBackground) {
  const Image im = picture({"##", ".."});
  EXPECT_EQ(decode(pgm(im, true)).foreground, im.foreground);
  EXPECT_EQ(decode(pgm(im, false)).foreground, picture({"..", "##"}).foreground);
}

TEST(ReadImage, InvertSwaps) {
  const Image im = picture(kRing);
  Image inverted = im;
  for (auto& v : inverted.foreground) v ^= 1;
  EXPECT_EQ(decode(pgm(im, true), true).foreground, inverted.foreground);
  EXPECT_EQ(decode(pgm(im, false), true).foreground, inverted.foreground);
  // Tracing the inverted ring gives the frame around it and the inner square.
  EXPECT_EQ(ad::trace_all(inverted).size(), 2u);
}

TEST(ReadImage, ThresholdAtMidGrey) {
  std::string s = "P5 3 1 255\n";
  s += std::string{static_cast<char>(127), static_cast<char>(128), static_cast<char>(127)};
  EXPECT_EQ(decode(s).foreground, (std::vector<std::uint8_t>{0, 1, 0}));
}

TEST(ReadImage, PngBmpAndTransparency) {
  const Image im = picture(kRing);
  auto decode_as = [](const std::string& bytes, const std::string& name) {
    return ad::decode_image(reinterpret_cast<const unsigned char*>(bytes.data()), bytes.size(), name);
  };
  std::vector<unsigned char> grey;
  for (auto v : im.foreground) grey.push_back(v ? 20 : 230);
  EXPECT_EQ(decode_as(encode_png(im.width, im.height, 1, grey), "a.png").foreground, im.foreground);
  EXPECT_EQ(decode_as(encode_bmp(im.width, im.height, grey), "a.bmp").foreground, im.foreground);
  // A shape painted half black, half white on a transparent black canvas:
  // brightness would keep only the white half, opacity gives the whole shape.
  std::vector<unsigned char> rgba;
  for (std::size_t i = 0; i < im.foreground.size(); ++i) {
    const unsigned char c = im.foreground[i] && i % 2 == 0 ? 255 : 0;
    rgba.insert(rgba.end(), {c, c, c, static_cast<unsigned char>(im.foreground[i] ? 255 : 0)});
  }
  EXPECT_EQ(decode_as(encode_png(im.width, im.height, 4, rgba), "b.png").foreground, im.foreground);
}

TEST(ReadImage, FixtureFiles) {
  const auto dir = ad::testing::test_data() / "images";
  const Image pinch = ad::read_image((dir / "pinch_hole.pgm").string());
  const Polygon p = ad::trace(pinch);
  EXPECT_EQ(p.holes.size(), 2u);
  EXPECT_EQ(ad::area(p), static_cast<double>(ad::largest_component_pixels(pinch)));
  EXPECT_TRUE(ad::crossing_edges(p).empty());
  const Image ring = ad::read_image((dir / "dark_ring.png").string());
  EXPECT_EQ(ring.foreground, picture(kRing).foreground);
}

TEST(ReadImage, PlainNetpbm) {
  const Image im = picture({"#..", ".#.", "#.#"});
  // P1: 1 is black; pixels may run together; comments anywhere.
  EXPECT_EQ(decode("P1\n# bitmap\n3 3\n100\n0 1 0\n# row 3\n101\n").foreground, im.foreground);
  EXPECT_EQ(decode("P1 3 3 100 010 101", true).foreground, picture({".##", "#.#", ".#."}).foreground);
  // P2 with maxval 15: 8 is above mid grey, 7 below.
  EXPECT_EQ(decode("P2 3 3 15\n8 7 7\n7 8 7\n8 7 8\n").foreground, im.foreground);
  // P4: rows packed MSB first, padded to a byte; bits 1 = black on a white frame.
  std::string p4 = "P4\n3 3\n";
  p4 += std::string{static_cast<char>(0x60), static_cast<char>(0xA0), static_cast<char>(0x40)};
  EXPECT_EQ(decode(p4).foreground, im.foreground);
  EXPECT_THROW((void)decode("P2 3 3 15\n8 7 7\n"), ad::InputError);
  EXPECT_THROW((void)decode("P2 2 1 15\n16 0\n"), ad::InputError);
  EXPECT_THROW((void)decode("P4\n9 2\n\x01"), ad::InputError);
  EXPECT_THROW((void)decode("P1\n0 4\n"), ad::InputError);
}

TEST(Trace, RejectsImagesBeyondTheGrid) {
  Image im;
  im.width = (1 << 22) + 1;
  im.height = 1;
  im.foreground.assign(static_cast<std::size_t>(im.width), 1);
  EXPECT_THROW((void)ad::trace(im), ad::InputError);
}

TEST(ReadImage, ErrorsNameTheFile) {
  try {
    (void)ad::read_image("/nonexistent/shape.png");
    FAIL() << "expected InputError";
  } catch (const ad::InputError& e) {
    EXPECT_EQ(e.file(), "/nonexistent/shape.png");
  }
  const std::string junk = "this is not an image";
  try {
    (void)ad::decode_image(reinterpret_cast<const unsigned char*>(junk.data()), junk.size(), "junk.gif");
    FAIL() << "expected InputError";
  } catch (const ad::InputError& e) {
    EXPECT_EQ(e.file(), "junk.gif");
    EXPECT_NE(std::string(e.what()).find("junk.gif"), std::string::npos);
  }
  EXPECT_THROW((void)ad::decode_image(nullptr, 0, "empty.png"), ad::InputError);
}

// --------------------------------------------------------------- real data

TEST(TraceMpeg7, AllSilhouettesAreExactAndSimple) {
  ALPHADECOMP_REQUIRE_DATA("mpeg7");
  const auto files = ad::testing::files_in(data_path_, ".gif");
  ASSERT_EQ(files.size(), 1400u);
  std::map<std::string, std::pair<std::size_t, std::size_t>> per_class;  // vertices, shapes
  std::size_t total_vertices = 0;
  std::size_t pinched = 0;
  for (std::size_t i = 0; i < files.size(); ++i) {
    const auto& f = files[i];
    SCOPED_TRACE(f.filename().string());
    const Image im = ad::read_image(f.string());
    const Polygon p = ad::trace(im);
    ASSERT_EQ(ad::area(p), static_cast<double>(ad::largest_component_pixels(im)));
    if (i % 10 == 0) {
      // Every tenth image against the independent flood fill as well.
      const auto counts = flood_labels(im).second;
      ASSERT_EQ(ad::area(p), static_cast<double>(*std::max_element(counts.begin(), counts.end())));
    }
    ASSERT_TRUE(ad::crossing_edges(p).empty());
    const ad::Shape s = ad::normalize(p);
    ASSERT_EQ(ad::area(s.polygon), ad::area(p));
    EXPECT_EQ(s.polygon.vertex_count(), p.vertex_count());
    const std::string name = f.stem().string();
    auto& c = per_class[name.substr(0, name.rfind('-'))];
    c.first += p.vertex_count();
    c.second += 1;
    total_vertices += p.vertex_count();
    for (std::size_t b = 0; b < p.boundary_count(); ++b) {
      const Ring& r = p.boundary(b);
      pinched += static_cast<std::size_t>(std::count_if(r.begin(), r.end(), [](Point q) {
        return q.x != std::floor(q.x) || q.y != std::floor(q.y);
      }));
    }
  }
  std::cout << "mean vertices over 1400 shapes: " << static_cast<double>(total_vertices) / 1400.0
            << "; pinch passes (2 off-corner vertices each): " << pinched / 2 << "\n";
  for (const char* cls : {"octopus", "dog", "horse", "fly", "beetle"}) {
    const auto& c = per_class[cls];
    ASSERT_EQ(c.second, 20u) << cls;
    const double mean = static_cast<double>(c.first) / static_cast<double>(c.second);
    std::cout << "mean vertices " << cls << ": " << mean << "\n";
    RecordProperty(std::string("mean_vertices_") + cls, std::to_string(mean));
  }
}
