// `alphadecomp batch`: options to BatchOptions, then run_batch() with one
// callback that takes each shape's JSON line, CSV row and SVG as it is
// delivered (in input order); the files are committed whole at the end, also
// after Ctrl-C, so that they always hold complete lines for the shapes done.
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>

#include "app/acd_options.hpp"
#include "app/cli.hpp"
#include "batch/batch.hpp"
#include "explore/explore.hpp"

namespace alphadecomp::cli {
namespace {

// Ctrl-C stops starting new shapes instead of killing the process, so that
// the outputs written so far are whole and the summary says how far it got.
std::atomic<bool> g_interrupted{false};
extern "C" void on_sigint(int) { g_interrupted.store(true); }

void install_sigint() {
  struct sigaction sa {};
  sa.sa_handler = on_sigint;
  sigemptyset(&sa.sa_mask);
  // A second Ctrl-C kills at once.
  sa.sa_flags = SA_RESETHAND;
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

// Progress on stderr: a bar with rate and ETA on a terminal, otherwise a
// plain line every few seconds.
class Progress {
 public:
  explicit Progress(std::size_t total) : total_(total), tty_(isatty(STDERR_FILENO) != 0) {}
  void update(std::size_t done, std::size_t failed) {
    const auto now = std::chrono::steady_clock::now();
    const double s = std::chrono::duration<double>(now - start_).count();
    const double since = std::chrono::duration<double>(now - last_).count();
    const bool end = done == total_;
    if (!end && since < (tty_ ? 0.1 : 5.0)) return;
    last_ = now;
    const double rate = s > 0 ? static_cast<double>(done) / s : 0;
    const double eta = rate > 0 ? static_cast<double>(total_ - done) / rate : 0;
    char buf[200];
    if (tty_) {
      const int width = 30;
      const int fill = total_ ? static_cast<int>(width * done / total_) : width;
      std::string bar(static_cast<std::size_t>(fill), '#');
      bar.resize(width, '.');
      std::snprintf(buf, sizeof buf, "\r[%s] %zu/%zu  %.1f shapes/s  ETA %.0fs  failed %zu ", bar.c_str(), done,
                    total_, rate, eta, failed);
      std::cerr << buf << (end ? "\n" : "") << std::flush;
    } else {
      std::snprintf(buf, sizeof buf, "batch: %zu/%zu done, %.1f shapes/s, ETA %.0fs, %zu failed\n", done, total_,
                    rate, eta, failed);
      std::cerr << buf << std::flush;
    }
  }

 private:
  std::size_t total_;
  bool tty_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  std::chrono::steady_clock::time_point last_{};
};

// A file that is written line by line under a temporary name and appears
// under its real name only when complete.
class StagedFile {
 public:
  explicit StagedFile(std::filesystem::path path) : path_(std::move(path)), tmp_(path_) {
    tmp_ += ".partial";
    out_.open(tmp_, std::ios::binary | std::ios::trunc);
    if (!out_) throw InputError("cannot write", tmp_.string());
  }
  StagedFile(const StagedFile&) = delete;
  StagedFile& operator=(const StagedFile&) = delete;
  // A run that fails leaves no partial file behind.
  ~StagedFile() {
    if (committed_) return;
    out_.close();
    std::error_code ec;
    std::filesystem::remove(tmp_, ec);
  }
  void write(const std::string& s) { out_ << s; }
  void commit() {
    out_.close();
    if (!out_) throw InputError("write failed", tmp_.string());
    std::filesystem::rename(tmp_, path_);
    committed_ = true;
  }

 private:
  std::filesystem::path path_, tmp_;
  std::ofstream out_;
  bool committed_ = false;
};

int worst(int a, int b) { return a == 1 || b == 1 ? 1 : std::max(a, b); }

// std::getline with a bound: false at the end of the input, and false with
// failbit set (eof not set) when a line is longer than `limit` bytes.
bool read_line(std::istream& in, std::string& line, std::uint64_t limit) {
  line.clear();
  std::streambuf* buf = in.rdbuf();
  for (;;) {
    const int c = buf->sbumpc();
    if (c == std::char_traits<char>::eof()) {
      in.setstate(std::ios::eofbit);
      if (line.empty()) {
        in.setstate(std::ios::failbit);
        return false;
      }
      return true;
    }
    if (c == '\n') return true;
    if (line.size() >= limit) {
      in.setstate(std::ios::failbit);
      return false;
    }
    line.push_back(static_cast<char>(c));
  }
}

struct BatchArgs {
  std::vector<std::string> inputs;
  std::string out;
  int jobs = 0;
  MethodArgs method;
  LimitArgs limits;
  bool invert = false;
  bool no_svg = false;
  bool no_timing = false;
  bool stream = false;
  bool explore = false;
  std::string compare;
};

struct FolderRun {
  std::vector<GalleryEntry> gallery;  // paths prefixed with `link_prefix`
  int code = 0;                       // 130 when interrupted
};

// One batch into `dir`: results.jsonl, summary.csv, svg/ and index.html.
// The gallery entries handed back link through `link_prefix`, so that a page
// one folder up can show them.
FolderRun run_folder(const std::vector<BatchInput>& inputs, const BatchOptions& bo, const BatchArgs& args,
                     const std::filesystem::path& dir, const std::string& link_prefix) {
  namespace fs = std::filesystem;
  prepare_folder(dir.string());
  if (bo.svg) prepare_folder((dir / "svg").string());
  if (args.explore) prepare_folder((dir / "explore").string());
  StagedFile results(dir / "results.jsonl");
  StagedFile summary(dir / "summary.csv");
  summary.write(summary_csv_header());
  // parts.geojson: the parts of every input read from GeoJSON, in its units.
  std::optional<StagedFile> parts;
  if (std::any_of(inputs.begin(), inputs.end(), [](const BatchInput& in) { return in.feature != nullptr; })) {
    parts.emplace(dir / "parts.geojson");
    parts->write("{\"type\":\"FeatureCollection\",\"features\":[\n");
  }
  bool first_part = true;
  std::vector<GalleryEntry> gallery;
  Progress progress(inputs.size());
  std::size_t failed = 0;
  int code = 0;
  const std::size_t delivered = run_batch(
      inputs, bo, args.jobs,
      [&](std::size_t, ShapeOutcome&& o) {
        results.write(o.json);
        summary.write(summary_csv_row(o));
        if (parts && !o.parts_geojson.empty()) {
          parts->write(first_part ? o.parts_geojson : ",\n" + o.parts_geojson);
          first_part = false;
        }
        GalleryEntry e;
        e.name = o.input.name;
        e.group = o.input.group;
        e.ok = o.ok;
        e.error = o.error;
        e.vertices = o.vertices;
        e.components = o.components;
        e.total_ms = o.timing.total;
        if (o.ok && bo.svg) {
          e.svg_path = "svg/" + o.input.name + ".svg";
          e.link = e.svg_path;
          write_file_atomic((dir / e.svg_path).string(), o.svg);
        }
        if (o.ok && args.explore && !o.input.inline_geometry && !o.input.in_collection) {
          ExploreOptions eo;
          eo.features = bo.options.features;
          eo.decompose = bo.options.decompose;
          eo.preset = bo.options.preset;
          eo.title = o.input.name;
          InputArgs in;
          in.path = o.input.source;
          in.invert = args.invert;
          in.limits = args.limits;
          const std::string link = "explore/" + o.input.name + ".html";
          try {
            fs::create_directories(dir / "explore");
            const LoadedShape loaded = load_shape(in);
            write_file_atomic((dir / link).string(), explore_page(single_piece(loaded, in, "explore"), eo));
            e.link = link;
          } catch (const std::exception& x) {
            std::cerr << "batch: " << o.input.name << ": no explore page: " << x.what() << "\n";
          }
        }
        if (!o.ok) ++failed;
        code = worst(code, o.exit_code);
        gallery.push_back(std::move(e));
        progress.update(gallery.size(), failed);
      },
      &g_interrupted);
  results.commit();
  summary.commit();
  if (parts) {
    parts->write("\n]}\n");
    parts->commit();
  }
  write_file_atomic((dir / "index.html").string(),
                    batch_gallery("alphadecomp batch: " + std::to_string(delivered) + " shapes", gallery));
  for (GalleryEntry& e : gallery) {
    if (!e.svg_path.empty()) e.svg_path = link_prefix + e.svg_path;
    if (!e.link.empty()) e.link = link_prefix + e.link;
  }
  if (g_interrupted.load()) {
    std::cerr << "batch: interrupted after " << delivered << " of " << inputs.size() << " shapes; the files in "
              << dir.string() << " hold those\n";
    return {std::move(gallery), 130};
  }
  if (failed > 0) std::cerr << "batch: " << failed << " of " << inputs.size() << " shapes failed\n";
  return {std::move(gallery), code};
}

}  // namespace

void add_batch(CLI::App& app, Action& action) {
  auto* cmd = app.add_subcommand("batch", "Decompose many shapes in parallel: JSONL, CSV, SVGs and a gallery");
  auto args = std::make_shared<BatchArgs>();
  cmd->add_option("inputs", args->inputs, "Files, folders, or @list.txt files");
  cmd->add_option("-o,--output", args->out, "Output folder (required unless --stream)");
  add_jobs(*cmd, args->jobs, 0, "Parallel jobs; 0 = all cores");
  add_preset(*cmd, args->method.preset);
  add_alpha(*cmd, args->method.alpha);
  add_cut_options(*cmd, args->method.cuts);
  add_method(*cmd, args->method.method);
  add_acd(*cmd, args->method);
  cmd->add_option("--compare", args->compare,
                  "Also run this method (alpha or acd) and write OUTDIR/<method>/ for each, with OUTDIR/index.html "
                  "showing both side by side")
      ->check(CLI::IsMember(names_of(Method::Alpha, Method::Acd)));
  cmd->add_flag("--invert", args->invert, "Images: swap foreground and background");
  add_limits(*cmd, args->limits);
  cmd->add_flag("--explore", args->explore, "Also write OUTDIR/explore/<name>.html and link each gallery tile to it");
  cmd->add_flag("--no-svg", args->no_svg, "Do not draw the shapes");
  cmd->add_flag("--no-timing", args->no_timing, "Leave timing_ms out of the JSON lines");
  cmd->add_flag("--stream", args->stream,
                "Read one input per line from stdin (a path, or a WKT or GeoJSON geometry); write JSONL to stdout");
  cmd->callback([&action, args, cmd] {
    action = [args, cmd]() -> int {
      namespace fs = std::filesystem;
      BatchOptions bo;
      bo.options = resolve_options(*cmd, args->method);
      bo.load.invert = args->invert;
      apply_limits(args->limits, bo.load);
      bo.timing = !args->no_timing;

      if (args->stream) {
        // One line in, one line out, flushed at once: a filter for xargs, GNU
        // parallel, Slurm arrays or Spark's RDD.pipe.
        bo.svg = false;
        int code = 0;
        std::string line;
        std::size_t n = 0;
        while (read_line(std::cin, line, bo.load.max_input_bytes)) {
          ++n;
          // A byte order mark may open the stream, as it may open a file.
          if (n == 1 && line.rfind("\xEF\xBB\xBF", 0) == 0) line.erase(0, 3);
          if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
          const ShapeOutcome o = run_shape(stream_input(line, n), bo);
          std::cout << o.json << std::flush;
          code = worst(code, o.exit_code);
        }
        if (std::cin.fail() && !std::cin.eof()) {
          // The line did not end within the limit: refuse it and stop, as
          // there is no telling where the next input starts.
          ++n;
          const std::string name = "line-" + std::to_string(n);
          const LimitError e("line " + std::to_string(n) + " is too long", "max-input-bytes",
                             bo.load.max_input_bytes, "<stdin>");
          std::cout << error_json(name, e.what()) << std::flush;
          std::cerr << "alphadecomp: " << e.what() << "\n";
          return 2;
        }
        return code;
      }
      if (args->out.empty()) throw InputError("batch: -o OUTDIR is required (or --stream)");
      if (args->inputs.empty()) throw InputError("batch: no inputs given");
      prepare_folder(args->out);
      if (args->compare == args->method.method) throw InputError("batch: --compare names the method already chosen by --method");
      // Before any file is opened, so that an early Ctrl-C also leaves none half written.
      install_sigint();
      const std::vector<BatchInput> inputs = expand_inputs(args->inputs, bo.load.max_input_bytes);
      bo.svg = !args->no_svg;
      const fs::path dir(args->out);
      if (args->compare.empty()) return run_folder(inputs, bo, *args, dir, "").code;

      // --compare: each method in its own subfolder, then one page that puts
      // them side by side (the paper's Fig. 10 next to Figs. 11 and 12).
      std::vector<GalleryColumn> columns;
      int code = 0;
      for (const std::string& method : {args->method.method, args->compare}) {
        bo.options.method = parse_method(method);
        FolderRun run = run_folder(inputs, bo, *args, dir / method, method + "/");
        code = worst(code, run.code);
        const std::string alpha = bo.options.preset == Preset::Paper
                                      ? "α-decomposition"
                                      : std::string("α-decomposition (") + to_string(bo.options.preset) + ")";
        columns.push_back({bo.options.method == Method::Acd ? std::string("ACD (") + to_string(bo.options.acd.measure) + ")"
                                                           : alpha,
                           std::move(run.gallery)});
        if (g_interrupted.load()) break;
      }
      write_file_atomic((dir / "index.html").string(),
                        comparison_gallery("alphadecomp batch: " + args->method.method + " vs. " + args->compare + ", " +
                                               std::to_string(inputs.size()) + " shapes",
                                           columns));
      return code;
    };
  });
}

}  // namespace alphadecomp::cli
