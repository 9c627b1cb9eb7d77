// sfrdem study stability [--out DIR]: the stability map of every integrator and contact law.
// sfrdem study speed-accuracy FILE [--full] [--jobs N] ...: a scene's variants charted error against cost.
#include "app/command.hpp"
#include "io/atomic_file.hpp"
#include "io/results_folder.hpp"
#include "scenarios/comparison/run_report.hpp"
#include "workflow/studies/speed_accuracy.hpp"
#include "workflow/studies/stability_map.hpp"

#include <spdlog/spdlog.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>

namespace sfrdem::app {
namespace {

namespace fs = std::filesystem;

struct StabilityArguments {
  std::string out = "results/stability";
  int threads = 1;
  bool force = false;
};

void run_stability(const StabilityArguments& a) {
  const auto lock = io::prepare_locked_results_folder(a.out, a.force);
  workflow::StabilitySettings settings;
  settings.threads = a.threads;
  spdlog::info("stability map: {} step sizes x 3 tests x 4 methods", settings.dt_over_tc.size());
  const auto points = workflow::stability_map(settings);
  nlohmann::json all = nlohmann::json::array();
  std::string csv = "law,integrator,test,dt_over_tc,energy_error,max_overlap,failed\n";
  for (const auto& p : points) {
    csv += fmt::format("{},{},{},{:.6g},{:.6g},{:.6g},{}\n", law_name(p.law), integrator_name(p.integrator),
                       workflow::stability_test_name(p.test), p.dt_over_tc, p.energy_error, p.max_overlap,
                       p.failed ? 1 : 0);
    all.push_back({{"law", law_name(p.law)},
                   {"integrator", integrator_name(p.integrator)},
                   {"test", workflow::stability_test_name(p.test)},
                   {"dt_over_tc", p.dt_over_tc},
                   {"energy_error", p.energy_error},
                   {"max_overlap", p.max_overlap},
                   {"failed", p.failed},
                   {"diagnosis", p.diagnosis}});
  }
  io::write_atomically((fs::path(a.out) / "stability.csv").string(), [&](std::ostream& o) { o << csv; });
  const nlohmann::json rule = workflow::dt_rule_from_map(points);
  io::write_atomically((fs::path(a.out) / "stability.json").string(), [&](std::ostream& o) {
    o << nlohmann::json{{"points", all}, {"dt_rule", rule}}.dump(2) << "\n";
  });
  scenarios::run_plot_script("studies/plot_stability.py", {}, a.out);
  for (const auto& r : rule)
    std::cout << r["law"].get<std::string>() << " / " << r["integrator"].get<std::string>() << ": accurate up to dt = "
              << r["accurate_up_to_dt_over_tc"] << " t_c, fails from " << r["fails_from_dt_over_tc"] << " t_c\n";
  std::cout << "results in " << a.out << "\n";
}

const CommandRegistration registration{"study", [](CLI::App& program) {
  auto* study = program.add_subcommand("study", "studies of the methods: stability map, speed against accuracy");
  study->require_subcommand(1);
  auto args = std::make_shared<StabilityArguments>();
  auto* stability = study->add_subcommand(
      "stability", "sweep dt past failure for every integrator and law on a collision, a packing at rest and a flow");
  stability->add_option("--out", args->out, "results folder (default results/stability)");
  stability->add_option("--threads", args->threads, "worker threads")->check(CLI::Range(1, 1024));
  stability->add_flag("--force", args->force, "overwrite a results folder that holds earlier results");
  stability->callback([args] { run_stability(*args); });

  auto o = std::make_shared<workflow::SpeedAccuracyOptions>();
  auto* speed = study->add_subcommand(
      "speed-accuracy",
      "run a scene's variants (time step, stiffness, law, integrator, wedge, width, packing, skin...) and chart each "
      "one's error against the reference versus its cost");
  speed->add_option("file", o->study_file, "study JSON file (studies/couette.json, studies/silo.json)")
      ->required()
      ->check(CLI::ExistingFile);
  speed->add_option("--out", o->out, "study folder (default results/<study name>)");
  speed->add_flag("--full", o->full, "add the study's full_variants to the reduced default grid");
  speed->add_option("--jobs", o->jobs, "variants run at once")->check(CLI::Range(1, 1024));
  speed->add_option("--threads", o->threads, "threads per variant (default: hardware threads / jobs)")
      ->check(CLI::Range(1, 1024));
  speed->add_flag("--dry-run", o->dry_run, "check every variant and print the plan and its cost; write nothing");
  speed->add_flag("--report-only", o->report_only, "judge the finished variants and redraw the charts; run nothing");
  speed->add_flag("--retry-failed", o->retry_failed, "run again the variants that failed before");
  speed->add_option("--throughput", o->throughput, "particle-steps/s per variant for the cost estimate")
      ->check(CLI::PositiveNumber);
  speed->callback([o] {
    o->program = this_program();
    const int status = workflow::run_speed_accuracy(*o);
    if (status != 0) std::exit(status);
  });
}};

}  // namespace
}  // namespace sfrdem::app
