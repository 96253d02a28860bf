// Resource limits: how much the library agrees to read, decode and compute in
// one call, so that no input file and no option value can exhaust the memory
// or the time of the machine. Two kinds:
//
// - Limits on the input, with defaults that fit a 2 GB machine, raised per
//   call through LoadOptions (io.hpp) or the CLI option of the same name. A
//   breach throws LimitError (errors.hpp), which names that option, and is
//   checked before the memory is allocated: the file size before reading,
//   the pixel count from the image header before decoding, the vertex count
//   while tracing.
// - Ranges of option values whose cost grows with the value (alpha samples,
//   knapsack capacity, explorer views, JSON indent). A value outside its
//   range is refused with InputError, as any other bad option value.
#pragma once
#include <cstddef>
#include <cstdint>
#include <string>

namespace alphadecomp {

// ---------------------------------------------------------------- input limits

// Bytes of one input file (or of stdin). Files are read whole; JSON is then
// held as a document of about 5-11 times the text, so 128 MiB of JSON peaks
// near 1.5 GB. --max-input-bytes.
inline constexpr std::uint64_t kDefaultMaxInputBytes = std::uint64_t{128} << 20;
// Pixels of one image (width x height), as PIL's MAX_IMAGE_PIXELS: decoding
// takes up to 16 bytes a pixel (a 16-bit RGBA PNG), tracing up to 14, so
// 10^8 pixels peak near 1.6 GB. --max-image-pixels.
inline constexpr std::uint64_t kDefaultMaxImagePixels = 100'000'000;
// Vertices of all polygons of one input, counted as they are read or traced.
// --max-vertices.
inline constexpr std::uint64_t kDefaultMaxVertices = 2'000'000;

// Throw LimitError naming `file` when the value is over the limit.
void check_input_bytes(std::uint64_t bytes, std::uint64_t limit, const std::string& file);
void check_image_pixels(std::uint64_t width, std::uint64_t height, std::uint64_t limit, const std::string& file);
void check_vertex_count(std::uint64_t vertices, std::uint64_t limit, const std::string& file);

// ---------------------------------------------------------------- option ranges

// Alpha samples of one run (alpha_steps, or the length of an explicit list).
inline constexpr int kMaxAlphaSamples = 10000;
// An alpha sample, as a fraction of D. Below the least, the alpha-circle is
// smaller than a step of the coordinate grid (D / 2^27); above the most,
// every bridge is one of the convex hull (1e3 and 1e6 give the same bridges
// on MPEG-7). Within them, alpha_max / alpha_min stays a finite double.
inline constexpr double kMinAlpha = 1e-9;
inline constexpr double kMaxAlpha = 1e6;
// Alpha samples times vertices: every sample queries the whole medial axis
// (about 0.2 s per million sample-vertices). Checked once the samples are
// known, so it also bounds the continuous mode (one sample per event of the
// medial axis).
inline constexpr std::uint64_t kMaxSampleVertices = std::uint64_t{1} << 28;
// Bridges of all samples together: each is kept with its pocket, about 230
// bytes, until the hierarchy is built (a comb of 5000 teeth in the continuous
// mode: 566 samples of up to 5000 bridges). Checked while they are found.
inline constexpr std::uint64_t kMaxBridges = std::uint64_t{1} << 22;
// Knapsack capacity n (DecomposeOptions::max_cuts): the dynamic program
// keeps and sweeps one column per unit of n, whatever the shape needs.
inline constexpr int kMaxCuts = 10000;
// Explorer: alpha views and tau stops, each at most this many...
inline constexpr int kMaxExploreStops = 1000;
// ...and (views + stops) times vertices at most this: each view holds P~
// and each stop a decomposition, about 36 bytes a vertex while the page is
// built, and 3 bytes a vertex in the page itself.
inline constexpr std::uint64_t kMaxExploreViewVertices = std::uint64_t{1} << 24;
// JSON indentation of the reports (ReportOptions::indent): -1 (one line) to this.
inline constexpr int kMaxJsonIndent = 32;
// Threads of a batch or an evaluation.
inline constexpr int kMaxJobs = 256;

// InputError "<what>: <value> is more than the <max> supported" style checks,
// shared by the library, the CLI and the bindings.
void check_alpha_value(double alpha, const char* what);
// Both ends checked, and alpha_min <= alpha_max.
void check_alpha_range(double alpha_min, double alpha_max);
void check_sample_count(std::uint64_t samples, std::uint64_t vertices);
void check_bridge_count(std::uint64_t bridges, std::uint64_t samples);

}  // namespace alphadecomp
