// Many shapes through the pipeline on a pool of threads. Each shape is a
// pure run of the library (load, normalise, decompose, report), so the
// threads share nothing but the queue; results are handed back in input
// order, so that the JSONL, the CSV and the gallery are byte-identical for
// any number of jobs.
#include "batch/batch.hpp"

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <set>
#include <sstream>
#include <thread>

#include "alphadecomp/draw.hpp"
#include "alphadecomp/limits.hpp"
#include "alphadecomp/parts.hpp"
#include "io/io_detail.hpp"
#include "render/html.hpp"

namespace alphadecomp {
namespace fs = std::filesystem;

namespace {

// A folder is read for the files the loader knows by their extension, so
// that a README or a stray .txt beside the shapes is not a failed shape.
bool supported(const fs::path& p) {
  try {
    format_from_path(p.string());
    return true;
  } catch (const InputError&) {
    return false;
  }
}

// MPEG-7 names shapes <class>-<i>; anything else is grouped by its folder.
std::string group_of(const fs::path& p) {
  const std::string stem = p.stem().string();
  const auto dash = stem.rfind('-');
  if (dash != std::string::npos && dash > 0 && dash + 1 < stem.size() &&
      std::all_of(stem.begin() + static_cast<long>(dash) + 1, stem.end(), [](unsigned char c) { return std::isdigit(c); })) {
    return stem.substr(0, dash);
  }
  const std::string parent = p.parent_path().filename().string();
  return parent.empty() ? "inputs" : parent;
}

// The features of a .geojson file, or nothing when it cannot be read as
// GeoJSON; then it stays one input, and loading it reports why.
std::vector<GeoJsonFeature> geojson_features(const fs::path& p) {
  if (io_detail::to_lower(p.extension().string()) != ".geojson") return {};
  std::ifstream in(p, std::ios::binary);
  if (!in) return {};
  try {
    return read_geojson_features(in, p.string());
  } catch (const InputError&) {
    return {};
  }
}

// One file as inputs. A GeoJSON file is read here, once, to tell a
// FeatureCollection (one input per feature, each with its own line, parts
// and exit code, as a GIS user expects) from a single geometry.
void add_path(const fs::path& p, std::vector<BatchInput>& out) {
  BatchInput in;
  in.source = p.string();
  in.name = p.stem().string();
  in.group = group_of(p);
  std::vector<GeoJsonFeature> features = geojson_features(p);
  if (features.size() == 1) {
    in.feature = std::make_shared<const GeoJsonFeature>(std::move(features.front()));
    features.clear();
  }
  if (features.empty()) {
    out.push_back(std::move(in));
    return;
  }
  // A FeatureCollection: every feature is a shape of its own.
  in.group = in.name;
  in.in_collection = true;
  for (GeoJsonFeature& f : features) {
    BatchInput member = in;
    member.name = in.name + "-" + std::to_string(f.index);
    member.feature = std::make_shared<const GeoJsonFeature>(std::move(f));
    out.push_back(std::move(member));
  }
}

// One command-line argument: a file, a folder (its supported files), or
// @list (one argument a line). A list may name lists, to a bounded depth, so
// that a list naming itself ends with an error instead of a stack overflow.
void add_arg(const std::string& arg, std::vector<BatchInput>& out, int depth, std::uint64_t max_list_bytes) {
  if (arg.size() > 1 && arg[0] == '@') {
    const std::string list = arg.substr(1);
    // Read like any input, so that a list on a pipe or a device is bounded.
    std::istringstream in(io_detail::read_file(list, max_list_bytes));
    std::string line;
    int n = 0;
    while (std::getline(in, line)) {
      ++n;
      if (n == 1 && line.rfind("\xEF\xBB\xBF", 0) == 0) line.erase(0, 3);  // a byte order mark
      if (!line.empty() && line.back() == '\r') line.pop_back();
      if (line.empty() || line[0] == '#') continue;
      // Relative paths in a list are relative to the list's folder.
      fs::path p(line);
      if (p.is_relative()) p = fs::path(list).parent_path() / p;
      if (!fs::exists(p)) throw InputError("no such file: " + line, list, n);
      if (depth > 8) throw InputError("list files nest too deeply", list, n);
      add_arg(p.string(), out, depth + 1, max_list_bytes);
    }
    return;
  }
  const fs::path p(arg);
  std::error_code ec;
  if (fs::is_directory(p, ec)) {
    // Sorted, because directory order differs between file systems and the
    // output order is the input order.
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(p)) {
      if (e.is_regular_file() && supported(e.path())) files.push_back(e.path());
    }
    std::sort(files.begin(), files.end());
    for (const auto& f : files) add_path(f, out);
  } else if (fs::exists(p, ec)) {
    add_path(p, out);
  } else {
    throw InputError("no such file or folder", arg);
  }
}

// Names compare as on a case-insensitive file system, so that every input
// gets its own files wherever the output folder lives.
std::string name_key(const std::string& name) {
  std::string key = name;
  for (char& c : key)
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  return key;
}

// A name is part of file names (svg/<name>.svg): at most 200 bytes, cut at a
// UTF-8 character boundary, leaving room for "~N" and the extension.
std::string file_name_part(const std::string& name) {
  constexpr std::size_t kMaxBytes = 200;
  if (name.size() <= kMaxBytes) return name;
  std::size_t end = kMaxBytes;
  while (end > 0 && (static_cast<unsigned char>(name[end]) & 0xC0) == 0x80) --end;
  return name.substr(0, end);
}

// The first input of each name keeps it; every later one gets the first
// "~2", "~3", ... that no input has, so that a/x-1.gif, b/x-1.gif and
// c/x-1~2.wkt become x-1, x-1~3 and x-1~2. Depends only on the input order.
void make_names_unique(std::vector<BatchInput>& inputs) {
  std::set<std::string> taken;
  std::vector<bool> keeps(inputs.size());
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    inputs[i].name = file_name_part(inputs[i].name);
    keeps[i] = taken.insert(name_key(inputs[i].name)).second;
  }
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    if (keeps[i]) continue;
    const std::string base = inputs[i].name;
    for (int n = 2;; ++n) {
      const std::string candidate = base + "~" + std::to_string(n);
      if (taken.insert(name_key(candidate)).second) {
        inputs[i].name = candidate;
        break;
      }
    }
  }
}

double ms_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\r\n") - b + 1);
}

// A feature was read with its collection, past load() and its checks, so
// its reading error (kept to be its own line) and the vertex limit apply here.
PolygonSet load_input(const BatchInput& input, const LoadOptions& lo, LoadReport& report) {
  if (input.feature) {
    if (input.feature->error) std::rethrow_exception(input.feature->error);
    io_detail::enforce_vertex_limit(input.feature->polygons, lo.max_vertices, input_label(input));
    return input.feature->polygons;
  }
  if (!input.inline_geometry) {
    // A path cannot hold one; the file system would see only its first part.
    if (input.source.find('\0') != std::string::npos)
      throw InputError("the line holds a NUL byte, so it is not a path", input.name);
    return load(input.source, lo, report);
  }
  const auto t0 = std::chrono::steady_clock::now();
  std::istringstream in(input.source);
  PolygonSet out = input.source[0] == '{' ? read_geojson(in, input.name) : read_wkt(in, input.name);
  report.read_ms = ms_since(t0);
  return out;
}

PartSource part_source(const BatchInput& input) { return {input.feature->id, input.feature->properties}; }

// RFC 4180, with OWASP's rule against CSV injection: a cell that starts
// with = + - @ (or a tab or CR) would be a formula to a spreadsheet, so it
// gets a leading ' and quotes. Newlines stay as they are, inside quotes, so
// a name that holds one still matches its input.
std::string csv_field(const std::string& s) {
  const bool formula = !s.empty() && std::string_view("=+-@\t\r").find(s[0]) != std::string_view::npos;
  if (!formula && s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string out = formula ? "\"'" : "\"";
  for (char c : s) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

// Milliseconds to the microsecond: finer digits are noise, and a fixed
// format keeps the columns aligned for the eye and for `sort -g`.
std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", v);
  return buf;
}

}  // namespace

std::vector<BatchInput> expand_inputs(const std::vector<std::string>& args, std::uint64_t max_list_bytes) {
  std::vector<BatchInput> out;
  for (const std::string& a : args) add_arg(a, out, 0, max_list_bytes);
  make_names_unique(out);
  return out;
}

// A feature of a collection is named by its place in the file, as a GIS
// tool would point at it; the file name alone would name every feature.
std::string input_label(const BatchInput& input) {
  if (input.inline_geometry) return input.name;
  if (input.in_collection) return input.source + "#features[" + std::to_string(input.feature->index) + "]";
  return input.source;
}

namespace {

// WKT's keyword (any case) ends where its text goes on with a blank or '(';
// "polygon-1.wkt" or "polygons/a.wkt" go on with a name, so they are paths.
bool opens_like_wkt(const std::string& line) {
  std::string head = line.substr(0, 13);
  std::transform(head.begin(), head.end(), head.begin(), [](unsigned char c) { return std::toupper(c); });
  for (const std::string_view keyword : {"POLYGON", "MULTIPOLYGON"}) {
    if (head.rfind(keyword, 0) != 0) continue;
    if (head.size() == keyword.size()) return true;
    const char next = head[keyword.size()];
    return next == '(' || next == ' ' || next == '\t';
  }
  return false;
}

}  // namespace

// A stream line is a geometry when it opens like one (GeoJSON's '{', WKT's
// keyword) and a path otherwise, so that one stream can mix files and
// geometries from a database; a line naming a file that exists is that file,
// however it opens. What has no file name to give (a geometry, or a line
// with a NUL byte, which no path holds) is named by its line number, which
// stays unique in the stream.
BatchInput stream_input(const std::string& raw, std::size_t line_number) {
  BatchInput in;
  in.source = trim(raw);
  std::error_code ec;
  in.inline_geometry = !in.source.empty() && (in.source[0] == '{' || opens_like_wkt(in.source)) &&
                       in.source.find('\0') == std::string::npos && !fs::is_regular_file(in.source, ec);
  if (in.inline_geometry) {
    in.name = "line-" + std::to_string(line_number);
    in.group = "stream";
  } else if (in.source.find('\0') != std::string::npos) {
    in.name = "line-" + std::to_string(line_number);
    in.group = "stream";
  } else {
    const fs::path p(in.source);
    in.name = p.stem().string();
    in.group = group_of(p);
  }
  return in;
}

ShapeOutcome run_shape(const BatchInput& input, const BatchOptions& options) {
  ShapeOutcome o;
  o.input = input;
  const std::string label = input_label(input);
  try {
    const auto t0 = std::chrono::steady_clock::now();
    LoadReport report;
    const PolygonSet polygons = load_input(input, options.load, report);
    if (polygons.empty()) throw InputError("no polygon in the input", label);
    Timings timing;
    timing.read = report.read_ms;
    timing.trace = report.trace_ms;
    std::vector<Shape> shapes;
    for (const Polygon& p : polygons) {
      NormalizeTiming t;
      for (Shape& s : normalize_all(p, t)) shapes.push_back(std::move(s));
      timing.normalize += t.normalize_ms;
      timing.mec += t.mec_ms;
    }
    o.load_ms = ms_since(t0);
    // Each piece is its own shape, with its own D.
    std::vector<PieceResult> pieces;
    for (const Shape& shape : shapes) {
      Result r = decompose(shape, options.options);
      timing.sources += r.timing.sources;
      timing.bridges_pockets += r.timing.bridges_pockets;
      timing.cuts += r.timing.cuts;
      o.vertices += shape.polygon.vertex_count();
      o.holes += shape.polygon.holes.size();
      o.components += r.decomposition.components.size();
      o.cuts += r.decomposition.cuts.size();
      for (const Feature& f : r.features.minima) o.intolerable += f.concavity > options.options.decompose.tau ? 1 : 0;
      pieces.push_back({shape, std::move(r.features), std::move(r.decomposition)});
    }
    ReportOptions ro;
    ro.indent = -1;
    ro.timing = options.timing;
    const LeftOut left_out{report.components_left_out, static_cast<double>(report.pixels_left_out)};
    if (options.svg) o.svg = decomposition_svg(pieces, options.options.decompose.tau);
    if (input.feature) {
      // The parts of every piece, numbered on from one piece to the next.
      std::vector<Part> parts;
      for (const PieceResult& piece : pieces) {
        std::vector<Part> more = describe_parts(piece.shape, piece.decomposition);
        // GIS parts carry the input's own coordinates, not their grid
        // rounding, so that they meet the source layer exactly.
        restore_input_vertices(more, piece.shape.grid, polygons);
        for (Part& p : more) parts.push_back(std::move(p));
      }
      o.parts_geojson = part_features(parts, part_source(input));
    }
    timing.total = ms_since(t0);
    o.json = decomposition_json(label, pieces, options.options, timing, left_out, ro);
    o.timing = timing;
    o.ok = true;
  } catch (...) {
    // A bad shape is a line of the output, never the end of the batch: the
    // exit codes are the CLI's (2 bad input, 1 our own bug), per shape, and
    // the message names the input unless it names its file already.
    const Failure f = failure_of(std::current_exception());
    o.exit_code = f.exit_code;
    o.error = f.file.empty() ? label + ": " + f.message : f.message;
  }
  if (!o.ok) {
    o.json = error_json(label, o.error);
    if (input.feature) o.parts_geojson = failed_feature(part_source(input), o.error);
  }
  return o;
}

std::size_t run_batch(const std::vector<BatchInput>& inputs, const BatchOptions& options, int jobs,
                      const std::function<void(std::size_t, ShapeOutcome&&)>& on_done,
                      const std::atomic<bool>* stop) {
  const std::size_t n = inputs.size();
  // No more threads than shapes: an idle thread would only cost its stack.
  if (jobs <= 0) jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  jobs = static_cast<int>(std::min<std::size_t>(static_cast<std::size_t>(jobs), std::max<std::size_t>(n, 1)));

  // Workers take the next index and park their outcome in `finished`; this
  // thread delivers outcomes strictly in index order as they become
  // available, so a slow shape holds back only the delivery, not the work.
  std::mutex m;
  std::condition_variable ready;
  std::map<std::size_t, ShapeOutcome> finished;  // done but not yet delivered
  std::size_t next = 0;                          // next index to start
  std::size_t started = 0;                       // how many were started in all
  int running = jobs;
  auto stopped = [&] { return stop && stop->load(); };

  auto worker = [&] {
    for (;;) {
      std::size_t i;
      {
        std::lock_guard lock(m);
        if (next >= n || stopped()) break;
        i = next++;
        started = next;
      }
      ShapeOutcome o = run_shape(inputs[i], options);
      {
        std::lock_guard lock(m);
        finished.emplace(i, std::move(o));
      }
      ready.notify_all();
    }
    {
      std::lock_guard lock(m);
      --running;
    }
    ready.notify_all();
  };
  std::vector<std::thread> threads;
  for (int t = 0; t < jobs; ++t) {
    // Each thread reserves its stack: under a low address-space limit
    // (ulimit -v) fewer threads than asked may start, and those do the work.
    try {
      threads.emplace_back(worker);
    } catch (const std::system_error&) {
      std::lock_guard lock(m);
      running -= jobs - t;
      if (threads.empty()) throw;
      break;
    }
  }

  std::size_t delivered = 0;
  for (;;) {
    std::unique_lock lock(m);
    ready.wait(lock, [&] { return finished.count(delivered) > 0 || (running == 0); });
    auto it = finished.find(delivered);
    if (it == finished.end()) {
      if (running == 0) break;
      continue;
    }
    ShapeOutcome o = std::move(it->second);
    finished.erase(it);
    lock.unlock();
    on_done(delivered, std::move(o));
    ++delivered;
    if (delivered >= n) break;
    lock.lock();
    // Stopped (Ctrl-C): once the workers are gone, every shape that was
    // started has been delivered, and the rest are never run.
    if (running == 0 && delivered >= started) break;
  }
  for (auto& t : threads) t.join();
  return delivered;
}

std::string summary_csv_header() {
  return "name,group,input,ok,vertices,holes,components,cuts,intolerable_minima,load_ms,sources_ms,"
         "bridges_pockets_ms,cuts_ms,total_ms,error\n";
}

// An inline geometry's text would make the row as long as the geometry; the
// JSON line holds it.
std::string summary_csv_row(const ShapeOutcome& o) {
  const std::string source = o.input.inline_geometry ? "(inline)" : o.input.source;
  return csv_field(o.input.name) + "," + csv_field(o.input.group) + "," + csv_field(source) + "," +
         (o.ok ? "1" : "0") + "," + std::to_string(o.vertices) + "," + std::to_string(o.holes) + "," +
         std::to_string(o.components) + "," + std::to_string(o.cuts) + "," + std::to_string(o.intolerable) + "," +
         num(o.load_ms) + "," + num(o.timing.sources) + "," + num(o.timing.bridges_pockets) + "," +
         num(o.timing.cuts) + "," + num(o.timing.total) + "," + csv_field(o.error) + "\n";
}

namespace {

// Per class (the gallery's group): the component counts' mean and range,
// the figures the paper reports per class, next to the mean time.
struct ClassStats {
  int shapes = 0, failed = 0;
  std::size_t lo = SIZE_MAX, hi = 0, sum = 0;
  double ms = 0;

  void add(const GalleryEntry& e) {
    ++shapes;
    if (!e.ok) {
      ++failed;
      return;
    }
    lo = std::min(lo, e.components);
    hi = std::max(hi, e.components);
    sum += e.components;
    ms += e.total_ms;
  }
  std::string line() const {
    const int ok = shapes - failed;
    std::string out = std::to_string(shapes) + " shapes";
    if (ok > 0) {
      out += "; components mean " + num(static_cast<double>(sum) / ok) + ", min " + std::to_string(lo) + ", max " +
             std::to_string(hi) + "; mean time " + num(ms / ok) + " ms";
    }
    if (failed > 0) out += "; " + std::to_string(failed) + " failed";
    return out;
  }
  // The same, one fact a line, for a table cell.
  std::string cell() const {
    const int ok = shapes - failed;
    std::string out = std::to_string(shapes) + " shapes";
    if (ok > 0) {
      out += "\ncomponents mean " + num(static_cast<double>(sum) / ok) + " (min " + std::to_string(lo) + ", max " +
             std::to_string(hi) + ")\nmean time " + num(ms / ok) + " ms";
    }
    if (failed > 0) out += "\n" + std::to_string(failed) + " failed";
    return out;
  }
};

std::string picture(const GalleryEntry& e) {
  return "<img class=\"shape\" src=\"" + html_escape(url_path(e.svg_path)) + "\" alt=\"" + html_escape(e.name) +
         "\" loading=\"lazy\" width=\"240\">";
}

}  // namespace

std::string batch_gallery(const std::string& title, const std::vector<GalleryEntry>& entries) {
  std::vector<Tile> tiles;
  std::map<std::string, ClassStats> stats;
  for (const GalleryEntry& e : entries) {
    Tile t;
    t.title = e.name;
    t.group = e.group;
    t.link = url_path(e.link);
    stats[e.group].add(e);
    if (e.ok) {
      t.svg = picture(e);
      t.caption = std::to_string(e.components) + " components\n" + std::to_string(e.vertices) + " vertices, " +
                  num(e.total_ms) + " ms";
    } else {
      t.caption = "failed: " + e.error;
    }
    tiles.push_back(std::move(t));
  }
  std::map<std::string, std::string> summary;
  for (const auto& [group, s] : stats) summary[group] = s.line();
  return gallery_page(title, tiles, "", summary);
}

// Rows are matched by shape name, so that a column which stopped early (an
// interrupted run) leaves "not run" cells instead of shifting the rows.
std::string comparison_gallery(const std::string& title, const std::vector<GalleryColumn>& columns) {
  std::vector<ComparisonRow> rows;
  std::map<std::string, std::size_t> row_of;
  std::vector<std::map<std::string, ClassStats>> stats(columns.size());
  std::vector<std::string> labels;
  for (std::size_t c = 0; c < columns.size(); ++c) {
    labels.push_back(columns[c].label);
    for (const GalleryEntry& e : columns[c].entries) {
      auto [it, fresh] = row_of.emplace(e.name, rows.size());
      if (fresh) {
        ComparisonRow r;
        r.title = e.name;
        r.group = e.group;
        r.cells.resize(columns.size());
        for (Tile& t : r.cells) t.caption = "not run";
        rows.push_back(std::move(r));
      }
      Tile& t = rows[it->second].cells[c];
      t.link = url_path(e.link);
      stats[c][e.group].add(e);
      if (e.ok) {
        t.svg = e.svg_path.empty() ? "" : picture(e);
        t.caption = std::to_string(e.components) + " components, " + num(e.total_ms) + " ms";
      } else {
        t.caption = "failed: " + e.error;
      }
    }
  }
  std::map<std::string, std::vector<std::string>> summary;
  for (const ComparisonRow& r : rows) {
    if (summary.count(r.group)) continue;
    std::vector<std::string>& cells = summary[r.group];
    for (std::size_t c = 0; c < columns.size(); ++c) {
      const auto it = stats[c].find(r.group);
      cells.push_back(it == stats[c].end() ? "not run" : it->second.cell());
    }
  }
  std::string intro = "One row per shape; each column is one method on the same input. ";
  intro += "The first row of every class gives each method's mean, minimum and maximum component count and mean time.";
  return comparison_page(title, labels, rows, intro, summary);
}

}  // namespace alphadecomp
