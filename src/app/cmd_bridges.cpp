#include "alphadecomp/draw.hpp"
#include "alphadecomp/errors.hpp"
#include "alphadecomp/report.hpp"
#include "app/cli.hpp"

namespace alphadecomp::cli {

void add_bridges(CLI::App& app, Action& action) {
  auto* cmd = app.add_subcommand("bridges", "The alpha-bridges and pockets at one alpha (Section 4.2)");
  struct Args {
    InputArgs input;
    double alpha = 0.1;
    Engine engine = Engine::Medial;
    std::string out = "-";
    std::string svg;
  };
  auto args = std::make_shared<Args>();
  add_input(*cmd, args->input);
  cmd->add_option("--alpha", args->alpha, "Alpha, as a fraction of the MEC diameter D")
      ->required()
      ->check(alpha_value());
  add_engine(*cmd, args->engine);
  cmd->add_option("-o,--output", args->out, "JSON output file, - for stdout")->capture_default_str();
  cmd->add_option("--svg", args->svg, "Also draw the bridges (like the paper's Figs. 4-5)");
  cmd->callback([&action, args] {
    action = [args] {
      check_outputs({args->out, args->svg}, args->input.path);
      const LoadedShape s = load_shape(args->input);
      const Engine engine = args->engine;
      std::vector<std::vector<AlphaBridge>> found;
      for (const Shape& piece : s.pieces) found.push_back(bridges(piece, args->alpha, engine));
      std::string json = bridges_json(s.pieces, found, args->alpha, engine);
      std::string svg = args->svg.empty() ? "" : bridges_svg(s.pieces, found, args->alpha);
      write_all({args->out, std::move(json)}, {args->svg, std::move(svg)});
      return 0;
    };
  });
}

}  // namespace alphadecomp::cli
