// `alphadecomp eval`: the methods (alpha with each preset, acd) and the
// baselines scored on a split of the 2D Shape Structure Dataset with
// gt_eval.py's definitions; one JSON report, an optional table and gallery.
#include <algorithm>
#include <iostream>
#include <limits>

#include "app/acd_options.hpp"
#include "app/cli.hpp"
#include "eval/eval.hpp"

namespace alphadecomp::cli {

void add_eval(CLI::App& app, Action& action) {
  auto* cmd = app.add_subcommand(
      "eval", "Score decompositions against the human ones of the 2D Shape Structure Dataset, as gt_eval.py does");
  struct Args {
    std::string dataset, out, html, parts, sort;
    std::vector<std::string> methods{to_string(Method::Alpha)};
    std::vector<std::string> presets = names_of(Preset::Paper, Preset::Natural);
    std::vector<std::string> baselines{"one-part", "human", "majority"};
    std::vector<std::string> classes, names;
    MethodArgs method;
    int human_max_pairs = EvalOptions{}.human_max_pairs;
    int jobs = 1;
    bool no_timing = false;
  };
  auto args = std::make_shared<Args>();
  cmd->add_option("--dataset", args->dataset, "Split folder with Shapes/, Annotations/, Majority/")->required();
  cmd->add_option("--method", args->methods, "alpha and/or acd, comma-separated; alpha runs once per preset")
      ->delimiter(',')
      ->check(CLI::IsMember(names_of(Method::Alpha, Method::Acd)))
      ->capture_default_str();
  cmd->add_option("--preset", args->presets,
                  "Presets of alpha-decomposition to score, comma-separated; each is a method labelled by its name. "
                  "Options given explicitly override the presets' values; the defaults shown are paper's (see decompose --help for natural's)")
      ->delimiter(',')
      ->check(CLI::IsMember(names_of(Preset::Paper, Preset::Natural)))
      ->capture_default_str();
  cmd->add_option("--baseline", args->baselines, "Baselines, comma-separated: one-part, human, majority")
      ->delimiter(',')
      ->check(CLI::IsMember({"one-part", "human", "majority"}))
      ->capture_default_str();
  add_alpha(*cmd, args->method.alpha);
  add_cut_options(*cmd, args->method.cuts);
  add_acd(*cmd, args->method);
  cmd->add_option("--classes", args->classes, "Keep only these classes, comma-separated")->delimiter(',');
  cmd->add_option("--names", args->names, "Keep only these shapes, comma-separated")->delimiter(',');
  cmd->add_option("--human-max-pairs", args->human_max_pairs,
                  "Human baseline: every annotator pair up to this many per shape, else this many seeded random "
                  "pairs, as gt_eval draws them (0 = always every pair)")
      ->check(integer_in(0, std::numeric_limits<int>::max()))
      ->capture_default_str();
  cmd->add_option("-o,--output", args->out, "JSON report (gt_eval's layout), - for stdout")->required();
  cmd->add_option("--html", args->html, "Gallery: every scored shape sorted by RI, worst first");
  cmd->add_option("--sort", args->sort, "Method whose RI sorts the gallery (default: the last alpha-decomposition preset)");
  cmd->add_option("--parts", args->parts,
                  "Also write each decomposition to DIR/<method>/<shape>.json (gt_eval reads these as candidates)");
  add_jobs(*cmd, args->jobs, 1, "Threads");
  cmd->add_flag("--no-timing", args->no_timing, "Leave out the elapsed time");
  cmd->callback([&action, args, cmd] {
    action = [args, cmd]() -> int {
      check_outputs({args->out, args->html}, "");
      EvalOptions eo;
      eo.methods.clear();
      for (const std::string& m : args->methods) {
        if (parse_method(m) == Method::Acd) {
          Options o = resolve_options(*cmd, args->method);
          o.method = Method::Acd;
          eo.methods.push_back({m, o});
          continue;
        }
        for (const std::string& p : args->presets) {
          MethodArgs a = args->method;
          a.preset = p;
          Options o = resolve_options(*cmd, a);
          o.method = Method::Alpha;
          eo.methods.push_back({p, o});
        }
      }
      eo.baselines = args->baselines;
      eo.classes = args->classes;
      eo.names = args->names;
      eo.human_max_pairs = args->human_max_pairs;
      eo.parts_dir = args->parts;
      eo.jobs = args->jobs;
      if (!args->sort.empty()) {
        bool known = std::find(eo.baselines.begin(), eo.baselines.end(), args->sort) != eo.baselines.end();
        for (const EvalMethod& m : eo.methods) known = known || m.label == args->sort;
        if (!known) throw InputError("eval: --sort names no method of this run");
      }
      const EvalReport r = evaluate_dataset(args->dataset, eo);
      // Check the sort key before anything is written.
      std::string page = args->html.empty() ? "" : eval_html(r, args->sort);
      write_all({args->out, eval_json(r, !args->no_timing)}, {args->html, std::move(page)});
      for (const MethodReport& m : r.methods)
        for (const auto& [kind, v] : m.skipped)
          for (const std::string& s : v) std::cerr << "eval: [" << m.label << "] skipped " << kind << ": " << s << "\n";
      for (const auto& [kind, v] : r.issues.lists) std::cerr << "eval: data issue " << kind << ": " << v.size() << "\n";
      for (const auto& [kind, v] : r.issues.by_shape) std::cerr << "eval: data issue " << kind << ": " << v.size() << "\n";
      std::cerr << "eval: " << r.listed << " shapes listed, " << r.shapes.size() << " scored\n" << eval_table(r);
      return 0;
    };
  });
}

}  // namespace alphadecomp::cli
