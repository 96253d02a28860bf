#include "alphadecomp/report.hpp"
#include "app/cli.hpp"

namespace alphadecomp::cli {

void add_info(CLI::App& app, Action& action) {
  auto* cmd = app.add_subcommand("info", "Print the vertex count, holes, area, MEC diameter and reflex vertices as JSON");
  auto args = std::make_shared<InputArgs>();
  add_input(*cmd, *args);
  cmd->callback([&action, args] {
    action = [args] {
      const LoadedShape s = load_shape(*args);
      write_all({"-", info_json(args->path, s.pieces, s.input_vertices, s.polygons, s.left_out)});
      return 0;
    };
  });
}

}  // namespace alphadecomp::cli
