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
    AlphaArgs alpha;
    double tau = 0.05;
    int jobs = 1;
    bool no_timing = false;
    std::string acd_measure = "sl";
    std::vector<double> acd_weights{AcdWeights{}.concavity, AcdWeights{}.distance};
  };
  auto args = std::make_shared<Args>();
  cmd->add_option("--dataset", args->dataset, "Folder with Shapes/, Annotations/, Majority/")->required();
  cmd->add_option("--method", args->methods, "alpha and/or acd, comma-separated")
      ->delimiter(',')
      ->check(CLI::IsMember({"alpha", "acd"}))
      ->capture_default_str();
  add_alpha(*cmd, args->alpha);
  add_tau(*cmd, args->tau, "Concavity tolerance, as a fraction of D");
  cmd->add_option("-o,--output", args->out, "JSON report")->required();
  cmd->add_option("--html", args->html, "HTML report");
  cmd->add_option("--shape", args->shape, "Shape drawn in the HTML report (default: the first)");
  add_jobs(*cmd, args->jobs, 1, "Threads");
  cmd->add_flag("--no-timing", args->no_timing, "Leave out the elapsed time");
  cmd->callback([&action, args] {
    action = [args]() -> int {
      check_outputs({args->out, args->html}, "");
      EvalOptions eo;
      eo.methods.clear();
      eo.options.features = feature_options(args->alpha);
      eo.options.decompose.tau = args->tau;
      set_method(eo.options, "alpha", args->acd_measure, args->acd_weights);
      for (const auto& m : args->methods) eo.methods.push_back(m == "acd" ? Method::Acd : Method::Alpha);
      eo.jobs = args->jobs;
      const EvalReport r = evaluate_dataset(args->dataset, eo);
      for (const auto& p : r.problems) std::cerr << "eval: " << p << "\n";
      write_all({{args->out, eval_json(r, !args->no_timing)}, {args->html, args->html.empty() ? "" : eval_html(r, args->shape)}});
      for (const auto& row : r.rows)
        std::cerr << "eval: " << row.name << " RI " << row.scores.rand_index << " GCE " << row.scores.gce << " LCE "
                  << row.scores.lce << " parts " << row.scores.part_diff << " (" << row.shapes << " shapes)\n";
      return 0;
    };
  });
}

}  // namespace alphadecomp::cli
