// Many shapes at once: the engine behind `alphadecomp batch`. Runs shapes in
// parallel and hands the outcomes back in input order, whatever the number of
// threads, so that results.jsonl does not depend on --jobs.
#pragma once
#include <atomic>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "alphadecomp/alphadecomp.hpp"
#include "alphadecomp/limits.hpp"

namespace alphadecomp {

struct BatchInput {
  std::string source;   // a path, or an inline WKT / GeoJSON geometry
  bool inline_geometry = false;
  std::string name;     // unique within a batch; names the shape's files
  std::string group;    // the class: "octopus" for octopus-7.gif, else the folder's name
  // Read from a .geojson file (`source`): one feature of its FeatureCollection
  // (`in_collection`, named <stem>-<index>), or the file's lone Feature or
  // geometry. Its parts also go to parts.geojson.
  std::shared_ptr<const GeoJsonFeature> feature;
  bool in_collection = false;
};

// Files, folders (their supported files, sorted by name, not recursive) and
// list files (@list.txt: one path per line, # comments, read no further than
// max_list_bytes), in the order given. A .geojson file that holds a
// FeatureCollection gives one input per feature, each decomposed on its own.
// Throws InputError for a path that does not exist, LimitError for a list
// file over the limit.
std::vector<BatchInput> expand_inputs(const std::vector<std::string>& args,
                                      std::uint64_t max_list_bytes = kDefaultMaxInputBytes);

// How results.jsonl and error messages name an input: its path; the path and
// "#features[<index>]" for a feature of a collection; the name of an inline geometry.
std::string input_label(const BatchInput& input);

// One line of `batch --stream`: a path, or a WKT (POLYGON/MULTIPOLYGON ...) or
// GeoJSON ({...}) geometry written inline.
BatchInput stream_input(const std::string& line, std::size_t line_number);

struct BatchOptions {
  Options options;
  LoadOptions load;
  bool svg = true;        // draw each decomposition
  bool timing = true;     // timing_ms in the JSON lines
};

struct ShapeOutcome {
  BatchInput input;
  bool ok = false;
  int exit_code = 0;      // 2 for bad input, 1 for an internal error
  std::string error;
  std::string json;       // one line, newline-terminated: the decompose JSON or {"input","error"}
  std::string svg;
  // For an input read from GeoJSON: part_features() of its parts, with the
  // source feature's id and properties, or failed_feature() when it failed.
  std::string parts_geojson;
  std::size_t vertices = 0;
  std::size_t holes = 0;
  std::size_t components = 0;
  std::size_t cuts = 0;
  std::size_t intolerable = 0;
  double load_ms = 0;     // reading, tracing and normalising
  Timings timing;
};

// Loads, normalises and decomposes one input; never throws.
ShapeOutcome run_shape(const BatchInput& input, const BatchOptions& options);

// Runs every input on `jobs` threads (0 = all cores) and calls on_done from
// the calling thread, in input order. Once *stop becomes true no new shape is
// started; the ones running finish and are delivered. Returns how many were
// delivered.
std::size_t run_batch(const std::vector<BatchInput>& inputs, const BatchOptions& options, int jobs,
                      const std::function<void(std::size_t, ShapeOutcome&&)>& on_done,
                      const std::atomic<bool>* stop = nullptr);

// summary.csv: a header and one row per shape.
std::string summary_csv_header();
std::string summary_csv_row(const ShapeOutcome& o);

// What the gallery needs of each shape, once its pictures are on disk.
struct GalleryEntry {
  std::string name, group, svg_path, link, error;
  bool ok = false;
  std::size_t vertices = 0, components = 0;
  double total_ms = 0;
};
// index.html: one tile per shape grouped by class, with a summary per class.
// Pictures are referenced by relative path, so the page opens from disk.
std::string batch_gallery(const std::string& title, const std::vector<GalleryEntry>& entries);

// One method's batch, as a column of a comparison page. The entries' svg_path
// and link must be relative to the comparison page.
struct GalleryColumn {
  std::string label;  // e.g. "α-decomposition", "ACD"
  std::vector<GalleryEntry> entries;
};
// The page of `batch --compare` (the paper's Fig. 10 next to Fig. 11/12): one
// row per shape, matched by name across the columns (in the order of the
// first column, then shapes only later columns have), with each method's
// picture, component count and time side by side; one table per class, whose
// first row gives every method's mean (min-max) components and mean time.
std::string comparison_gallery(const std::string& title, const std::vector<GalleryColumn>& columns);

}  // namespace alphadecomp
