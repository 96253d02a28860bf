#include <iostream>
#include <thread>

#include "alphadecomp/eval.hpp"
#include "app/acd_options.hpp"
#include "app/cli.hpp"

namespace alphadecomp::cli {

void add_eval(CLI::App& app, Action& action) {
  auto* cmd = app.add_subcommand("eval", "Score decompositions against the human ones of the 2D Shape Structure Dataset");
  struct Args {
    std::string dataset, out, html, shape;
    std::vector<std::string> methods{"alpha"};
    MethodArgs method;
    int jobs = 1;
    bool no_timing = false;
  };
  auto args = std::make_shared<Args>();
  cmd->add_option("--dataset", args->dataset, "Folder with Shapes/, Annotations/, Majority/")->required();
  cmd->add_option("--method", args->methods, "alpha and/or acd, comma-separated")
      ->delimiter(',')
      ->check(CLI::IsMember({"alpha", "acd"}))
      ->capture_default_str();
  add_preset(*cmd, args->method.preset);
  add_alpha(*cmd, args->method.alpha);
  cmd->add_option("--tau", args->method.cuts.tau, "Concavity tolerance, as a fraction of D")->check(CLI::NonNegativeNumber)->capture_default_str();
  cmd->add_option("-o,--output", args->out, "JSON report")->required();
  cmd->add_option("--html", args->html, "HTML report");
  cmd->add_option("--shape", args->shape, "Shape drawn in the HTML report (default: the first)");
  cmd->add_option("-j,--jobs", args->jobs, "Threads")->check(CLI::Range(1, 1024))->capture_default_str();
  cmd->add_flag("--no-timing", args->no_timing, "Leave out the elapsed time");
  cmd->callback([&action, args, cmd] {
    action = [args, cmd]() -> int {
      EvalOptions eo;
      eo.methods.clear();
      eo.options = resolve_options(*cmd, args->method);
      for (const auto& m : args->methods) eo.methods.push_back(m == "acd" ? Method::Acd : Method::Alpha);
      eo.jobs = args->jobs;
      const EvalReport r = evaluate_dataset(args->dataset, eo);
      for (const auto& p : r.problems) std::cerr << "eval: " << p << "\n";
      write_output(args->out, eval_json(r, !args->no_timing));
      if (!args->html.empty()) write_output(args->html, eval_html(r, args->shape));
      for (const auto& row : r.rows)
        std::cerr << "eval: " << row.name << " RI " << row.scores.rand_index << " GCE " << row.scores.gce << " LCE "
                  << row.scores.lce << " parts " << row.scores.part_diff << " (" << row.shapes << " shapes)\n";
      return 0;
    };
  });
}

}  // namespace alphadecomp::cli
