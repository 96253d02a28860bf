#include "alphadecomp/alphadecomp.hpp"
#include "alphadecomp/draw.hpp"
#include "app/acd_options.hpp"
#include "app/cli.hpp"

namespace alphadecomp::cli {

void add_decompose(CLI::App& app, Action& action) {
  auto* cmd = app.add_subcommand("decompose", "Decompose a shape into natural parts (Section 5)");
  struct Args {
    InputArgs input;
    MethodArgs method;
    std::string out = "-";
    std::string svg;
    bool no_timing = false;
    bool check = false;
  };
  auto args = std::make_shared<Args>();
  add_input(*cmd, args->input);
  add_preset(*cmd, args->method.preset);
  add_alpha(*cmd, args->method.alpha);
  add_cut_options(*cmd, args->method.cuts);
  add_method(*cmd, args->method.method);
  add_acd(*cmd, args->method);
  cmd->add_option("-o,--output", args->out, "JSON output file, - for stdout")->capture_default_str();
  cmd->add_option("--svg", args->svg, "Draw the decomposition");
  cmd->add_flag("--no-timing", args->no_timing, "Leave out timing_ms, so that reruns are byte-identical");
  cmd->add_flag("--check", args->check, "Run the invariant checker on the result; exit 1 if it fails");
  cmd->callback([&action, args, cmd] {
    action = [args, cmd] {
      check_outputs({args->out, args->svg}, args->input.path);
      const LoadedShape s = load_shape(args->input);
      const Options o = resolve_options(*cmd, args->method);
      // Each piece is its own shape, with its own D.
      std::vector<PieceResult> pieces;
      Timings timing = s.timing;
      for (const Shape& piece : s.pieces) {
        Result r = decompose(piece, o);
        if (args->check) {
          const std::string problem = o.method == Method::Acd ? check_acd(piece, r.decomposition, o.acd)
                                                              : check(piece, r.features, r.decomposition, o.decompose);
          if (!problem.empty()) throw std::runtime_error("checker: " + problem);
        }
        timing.sources += r.timing.sources;
        timing.bridges_pockets += r.timing.bridges_pockets;
        timing.cuts += r.timing.cuts;
        pieces.push_back({piece, std::move(r.features), std::move(r.decomposition)});
      }
      ReportOptions ro;
      ro.timing = !args->no_timing;
      timing.total = ms_since_start();
      std::string json = decomposition_json(args->input.path, pieces, o, timing, s.left_out, ro);
      std::string svg = args->svg.empty() ? "" : decomposition_svg(pieces, o.decompose.tau);
      write_all({args->out, std::move(json)}, {args->svg, std::move(svg)});
      return 0;
    };
  });
}

}  // namespace alphadecomp::cli
