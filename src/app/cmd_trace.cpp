#include <filesystem>

#include "alphadecomp/draw.hpp"
#include "alphadecomp/errors.hpp"
#include "alphadecomp/trace.hpp"
#include "app/cli.hpp"

namespace alphadecomp::cli {
namespace {

// The output format: --output-format, else the extension of -o, else WKT
// (the one that stdout gets by default).
std::string output_format(const std::string& chosen, const std::string& out) {
  if (!chosen.empty()) return chosen;
  if (out == "-") return "wkt";
  std::string ext = std::filesystem::path(out).extension().string();
  for (char& c : ext)
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  if (ext == ".poly" || ext == ".wkt" || ext == ".geojson" || ext == ".svg") return ext.substr(1);
  throw InputError("cannot tell the output format from the extension '" + ext +
                       "': use .poly, .wkt, .geojson or .svg, or --output-format",
                   out);
}

}  // namespace

void add_trace(CLI::App& app, Action& action) {
  auto* cmd = app.add_subcommand("trace", "Trace a binary image into a polygon with holes");
  struct Args {
    std::string image;
    std::string out = "-";
    std::string format;
    bool invert = false;
    bool all = false;
    LimitArgs limits;
  };
  auto args = std::make_shared<Args>();
  cmd->add_option("image", args->image, "Image file (.png .gif .pgm .bmp), or - for stdin")->required();
  cmd->add_option("-o,--output", args->out, "Output file: .poly .geojson .wkt or .svg; - for stdout")
      ->capture_default_str();
  cmd->add_option("--output-format", args->format, "Output format when it cannot come from -o (default for stdout: wkt)")
      ->check(CLI::IsMember({"poly", "wkt", "geojson", "svg"}));
  cmd->add_flag("--invert", args->invert, "Swap foreground and background");
  cmd->add_flag("--all", args->all, "Write every foreground component, not only the largest");
  add_limits(*cmd, args->limits);
  cmd->callback([&action, args] {
    action = [args] {
      check_outputs({args->out}, args->image);
      const std::string format = output_format(args->format, args->out);
      // load() with Format::Image is the tracer behind every other subcommand.
      LoadOptions lo;
      lo.format = Format::Image;
      lo.invert = args->invert;
      apply_limits(args->limits, lo);
      PolygonSet polygons;
      try {
        if (args->all) {
          polygons = trace_all(read_image(args->image, lo), lo.max_vertices);
          std::size_t vertices = 0;
          for (const Polygon& p : polygons) vertices += p.vertex_count();
          check_vertex_count(vertices, lo.max_vertices, args->image);
        } else {
          polygons = load(args->image, lo);
        }
      } catch (const InputError& e) {
        if (!e.file().empty()) throw;
        throw InputError(e.message(), args->image);
      } catch (const LimitError& e) {
        if (!e.file().empty()) throw;
        throw LimitError(e.message(), e.limit(), e.bound(), args->image);
      }
      std::string text;
      if (format == "svg") text = polygon_svg(polygons.front(), 480, args->image);
      else if (format == "poly") text = to_poly(polygons);
      else if (format == "geojson") text = to_geojson(polygons);
      else text = to_wkt(polygons);
      write_all({args->out, std::move(text)});
      return 0;
    };
  });
}

}  // namespace alphadecomp::cli
