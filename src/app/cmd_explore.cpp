#include <filesystem>

#include "alphadecomp/limits.hpp"
#include "app/acd_options.hpp"
#include "app/cli.hpp"
#include "explore/explore.hpp"

namespace alphadecomp::cli {

void add_explore(CLI::App& app, Action& action) {
  auto* cmd = app.add_subcommand("explore", "Write one self-contained HTML page to explore the decomposition space");
  struct Args {
    InputArgs input;
    MethodArgs method;
    ExploreOptions explore;
    std::string out = "-";
  };
  auto args = std::make_shared<Args>();
  add_input(*cmd, args->input);
  add_preset(*cmd, args->method.preset);
  add_alpha(*cmd, args->method.alpha);
  add_tau(*cmd, args->method.cuts.tau, "Where the tau slider starts, as a fraction of D");
  cmd->add_option("--tau-min", args->explore.tau_min, "Smallest tau stop, as a fraction of D")
      ->check(number_in(0, std::numeric_limits<double>::infinity(), false))
      ->capture_default_str();
  cmd->add_option("--max-taus", args->explore.max_taus, "Most tau stops (one decomposition each)")
      ->check(integer_in(2, kMaxExploreStops))
      ->capture_default_str();
  cmd->add_option("--max-alpha-views", args->explore.max_alpha_views, "Most alpha samples drawn")
      ->check(integer_in(2, kMaxExploreStops))
      ->capture_default_str();
  add_solver(*cmd, args->method.cuts.solver);
  add_max_cuts(*cmd, args->method.cuts.max_cuts);
  cmd->add_option("-o,--output", args->out, "HTML output file, - for stdout")->capture_default_str();
  cmd->callback([&action, args, cmd] {
    action = [args, cmd] {
      check_outputs({args->out}, args->input.path);
      const LoadedShape s = load_shape(args->input);
      const Options resolved = resolve_options(*cmd, args->method);
      ExploreOptions o = args->explore;
      o.features = resolved.features;
      o.decompose = resolved.decompose;
      o.preset = resolved.preset;
      if (o.title.empty()) o.title = std::filesystem::path(args->input.path).stem().string();
      write_all({args->out, explore_page(single_piece(s, args->input, "explore"), o)});
      return 0;
    };
  });
}

}  // namespace alphadecomp::cli
