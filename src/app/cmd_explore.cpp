#include <filesystem>

#include "alphadecomp/explore.hpp"
#include "app/acd_options.hpp"
#include "app/cli.hpp"

namespace alphadecomp::cli {

void add_explore(CLI::App& app, Action& action) {
  auto* cmd = app.add_subcommand("explore", "Write one self-contained HTML page to explore the decomposition space");
  struct Args {
    InputArgs input;
    MethodArgs method;
    ExploreOptions explore;
    std::string solver = "dp";
    std::string out;
  };
  auto args = std::make_shared<Args>();
  add_input(*cmd, args->input);
  add_preset(*cmd, args->method.preset);
  add_alpha(*cmd, args->method.alpha);
  cmd->add_option("--tau", args->method.cuts.tau, "Where the tau slider starts, as a fraction of D")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_option("--tau-min", args->explore.tau_min, "Smallest tau stop, as a fraction of D")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_option("--max-taus", args->explore.max_taus, "Most tau stops (one decomposition each)")
      ->check(CLI::Range(2, 1000))
      ->capture_default_str();
  cmd->add_option("--max-alpha-views", args->explore.max_alpha_views, "Most alpha samples drawn")
      ->check(CLI::Range(2, 1000))
      ->capture_default_str();
  cmd->add_option("--solver", args->solver, "dp or exact")->check(CLI::IsMember({"dp", "exact"}))->capture_default_str();
  cmd->add_option("--max-cuts", args->method.cuts.max_cuts, "Knapsack capacity n; -1 = automatic")
      ->check(CLI::Range(-1, 1000000))
      ->capture_default_str();
  cmd->add_option("-o,--output", args->out, "HTML output file, - for stdout")->required();
  cmd->callback([&action, args, cmd] {
    action = [args, cmd] {
      const LoadedShape s = load_shape(args->input);
      MethodArgs m = args->method;
      m.cuts.solver = args->solver == "exact" ? Solver::Exact : Solver::DynamicProgram;
      const Options resolved = resolve_options(*cmd, m);
      ExploreOptions o = args->explore;
      o.features = resolved.features;
      o.decompose = resolved.decompose;
      o.preset = resolved.preset;
      if (o.title.empty()) o.title = std::filesystem::path(args->input.path).stem().string();
      write_output(args->out, explore_page(s.shape, o));
      return 0;
    };
  });
}

}  // namespace alphadecomp::cli
