#include "alphadecomp/draw.hpp"
#include "alphadecomp/report.hpp"
#include "app/cli.hpp"

namespace alphadecomp::cli {

void add_features(CLI::App& app, Action& action) {
  auto* cmd = app.add_subcommand("features", "Pocket minima, concavity and persistence across alpha (Sections 4.1, 4.3)");
  struct Args {
    InputArgs input;
    AlphaArgs alpha;
    double tau = 0.05;
    std::string out = "-";
    std::string svg;
    std::string plot;
  };
  auto args = std::make_shared<Args>();
  add_input(*cmd, args->input);
  add_alpha(*cmd, args->alpha);
  add_tau(*cmd, args->tau, "Concavity tolerance, as a fraction of D (marks intolerable minima)");
  cmd->add_option("-o,--output", args->out, "JSON output file, - for stdout")->capture_default_str();
  cmd->add_option("--svg", args->svg, "Draw the pocket minima (like the paper's Fig. 2)");
  cmd->add_option("--plot", args->plot, "Draw the persistence barcode");
  cmd->callback([&action, args] {
    action = [args] {
      check_outputs({args->out, args->svg, args->plot}, args->input.path);
      const LoadedShape s = load_shape(args->input);
      const FeatureOptions fo = feature_options(args->alpha);
      std::vector<FeatureSet> fs;
      for (const Shape& piece : s.pieces) fs.push_back(features(piece, fo));
      std::string json = features_json(args->input.path, s.pieces, fs, fo, args->tau, s.left_out);
      std::string svg = args->svg.empty() ? "" : features_svg(s.pieces, fs, args->tau);
      // The barcode of every piece's minima, one bar each.
      FeatureSet all = fs.front();
      for (std::size_t k = 1; k < fs.size(); ++k)
        all.minima.insert(all.minima.end(), fs[k].minima.begin(), fs[k].minima.end());
      std::string plot = args->plot.empty() ? "" : persistence_svg(all, args->tau);
      write_all({args->out, std::move(json)}, {args->svg, std::move(svg)}, {args->plot, std::move(plot)});
      return 0;
    };
  });
}

}  // namespace alphadecomp::cli
