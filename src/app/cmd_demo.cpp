#include <filesystem>
#include <iostream>

#include "alphadecomp/alphadecomp.hpp"
#include "alphadecomp/demo.hpp"
#include "alphadecomp/draw.hpp"
#include "app/cli.hpp"
#include "render/html.hpp"

namespace alphadecomp::cli {

void add_demo(CLI::App& app, Action& action) {
  auto* cmd = app.add_subcommand("demo", "Decompose the built-in sample shapes into DIR/index.html");
  struct Args {
    std::string dir = "out/demo";
    AlphaArgs alpha;
    double tau = 0.05;
  };
  auto args = std::make_shared<Args>();
  cmd->add_option("-o,--output", args->dir, "Output folder")->capture_default_str();
  add_alpha(*cmd, args->alpha);
  add_tau(*cmd, args->tau, "Concavity tolerance, as a fraction of D");
  cmd->callback([&action, args] {
    action = [args] {
      namespace fs = std::filesystem;
      prepare_folder(args->dir);
      Options o;
      o.features = feature_options(args->alpha);
      o.decompose.tau = args->tau;
      std::vector<Tile> tiles;
      int failures = 0;
      for (const DemoShape& demo : demo_shapes()) {
        Tile tile;
        tile.title = demo.name;
        tile.group = "built-in shapes";
        tile.link = demo.name + ".svg";
        const Shape shape = normalize(demo.polygon);
        try {
          const Result r = decompose(shape, o);
          const std::string problem = check(shape, r.features, r.decomposition, o.decompose);
          if (!problem.empty()) throw std::runtime_error("checker: " + problem);
          tile.svg = decomposition_svg(shape, r.features, r.decomposition, o.decompose.tau, 300);
          tile.caption = demo.description + "\n" + std::to_string(r.decomposition.components.size()) +
                         " components, " + std::to_string(r.decomposition.cuts.size()) + " cuts, " +
                         std::to_string(shape.polygon.vertex_count()) + " vertices";
          write_file_atomic(args->dir + "/" + demo.name + ".json",
                            decomposition_json(demo.name, shape, r.features, o.features, o.decompose,
                                               r.decomposition, r.timing, {2, false}));
          write_file_atomic(args->dir + "/" + demo.name + ".svg",
                            decomposition_svg(shape, r.features, r.decomposition, o.decompose.tau));
        } catch (const std::exception& e) {
          ++failures;
          std::cerr << "alphadecomp demo: " << demo.name << ": " << e.what() << "\n";
          tile.svg = polygon_svg(shape.polygon, 300, demo.name);
          tile.caption = demo.description + "\nfailed: " + e.what();
          write_file_atomic(args->dir + "/" + demo.name + ".svg", polygon_svg(shape.polygon, 520, demo.name));
        }
        tiles.push_back(std::move(tile));
      }
      write_file_atomic(args->dir + "/index.html",
                        gallery_page("alphadecomp: built-in shapes", tiles,
                                     "alpha-decomposition (Lu, Lien, Ghosh, Amato 2012) of the built-in sample "
                                     "shapes, with alpha in [0.05, 1] and tau = 0.05 of the minimum enclosing "
                                     "circle's diameter. Colours are components, black lines are cuts, red dots "
                                     "are pocket minima sized by concavity (filled: intolerable)."));
      std::cout << args->dir << "/index.html: " << tiles.size() << " shapes\n";
      return failures == 0 ? 0 : 1;
    };
  });
}

}  // namespace alphadecomp::cli
