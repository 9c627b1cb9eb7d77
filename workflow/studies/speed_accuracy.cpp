#include "workflow/studies/speed_accuracy.hpp"

#include "io/atomic_file.hpp"
#include "io/config.hpp"
#include "io/json_path.hpp"
#include "workflow/campaign/campaign_results.hpp"
#include "workflow/campaign/sweep.hpp"
#include "scenarios/comparison/run_report.hpp"
#include "workflow/studies/speed_accuracy_analysis.hpp"
#include "workflow/studies/speed_accuracy_spec.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

namespace sfrdem::workflow {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

Measurement measurement(const json& metrics, const std::string& value, const std::string& uncertainty) {
  return {io::number_at(metrics, value), io::number_at(metrics, uncertainty)};
}

VariantResult variant_result(const StudyVariant& v, const json& entry, const scenarios::SceneReporting& reporting) {
  VariantResult r;
  r.name = v.name;
  r.knob = v.knob;
  r.settings = v.as_written;
  r.status = entry.value("status", "");
  r.finished = r.status == "finished";
  if (!r.finished) return r;
  const json& m = entry["metrics"];
  r.wall_seconds = io::number_at(m, "/cost/wall_seconds");
  r.cpu_seconds = io::number_at(m, "/cost/cpu_seconds");
  r.particle_steps = io::number_at(m, "/cost/particle_steps");
  r.bytes_per_particle = io::number_at(m, "/cost/bytes_per_particle");
  for (const scenarios::ReportedObservable& o : reporting.observables) r.observed[o.key] = measurement(m, o.value, o.error);
  if (reporting.particles) r.particles = reporting.particles(m);
  return r;
}

std::string value_text(const Measurement& m) {
  if (!std::isfinite(m.value)) return "-";
  return std::isfinite(m.uncertainty) ? fmt::format("{:.4g} ± {:.2g}", m.value, m.uncertainty) : fmt::format("{:.4g}", m.value);
}

std::string report_markdown(const SpeedAccuracySpec& spec, const StudyAssessment& a, const std::vector<Observable>& obs,
                            bool chart) {
  std::string md = "# Speed against accuracy: " + spec.name + "\n\n";
  if (!spec.description.empty()) md += spec.description + "\n\n";
  md += fmt::format(
      "Every variant changes one knob of the reference (or a named combination). An error counts only beyond "
      "{:g} combined standard errors of the variant and the reference (block averaging over the measurement "
      "window); **bold** marks an error that does. Cost is the time inside the steps of the whole run (packing included), "
      "in CPU seconds of all its threads (time other processes take from the cores does not count), on the same "
      "thread count.\n\n",
      a.significance);
  if (a.replicas > 0) {
    md += fmt::format("{} replica{} of the reference (another seed) measure the run-to-run scatter; the block "
                      "errors are scaled up where the scatter is larger:",
                      a.replicas, a.replicas == 1 ? "" : "s");
    for (const auto& o : obs) md += fmt::format(" {} x{:.2f};", o.label, a.uncertainty_inflation.at(o.key));
    md.back() = '.';
    md += " (From so few replicas the scatter itself is uncertain by a third or more.)\n\n";
  } else {
    md += "No replicas: the uncertainties are the block-averaging errors alone, which can be too small.\n\n";
  }
  if (chart) md += "![error against cost](speed_accuracy.png)\n\n";
  md += "| variant | knob | CPU s | speed-up |";
  for (const auto& o : obs) md += " " + o.label + " | rel. error |";
  md += " faithful |\n|---|---|---|---|";
  for (std::size_t k = 0; k < obs.size(); ++k) md += "---|---|";
  md += "---|\n";
  for (const auto& v : a.variants) {
    md += fmt::format("| {}{} | {} | {} | {} |", v.result.name, v.on_front ? " ★" : "", v.result.knob,
                      std::isfinite(v.result.cpu_seconds) ? fmt::format("{:.0f}", v.result.cpu_seconds) : "-",
                      std::isfinite(v.speedup) ? fmt::format("{:.2f}x", v.speedup) : "-");
    for (const auto& o : obs) {
      const auto m = v.result.observed.find(o.key);
      const auto e = v.errors.find(o.key);
      md += fmt::format(" {} |", m == v.result.observed.end() ? std::string("-") : value_text(m->second));
      if (e == v.errors.end() || !std::isfinite(e->second.relative_error)) {
        md += " - |";
      } else {
        const std::string pct = fmt::format("{:.1f} %", 100.0 * e->second.relative_error);
        md += e->second.significant ? fmt::format(" **{}** |", pct) : fmt::format(" {} |", pct);
      }
    }
    // A failed run's status line goes on with its diagnosis after the first ';': the table keeps the cause.
    const std::string status = v.result.status.substr(0, v.result.status.find(';'));
    md += std::string(" ") + (!v.result.finished ? status : !v.assessed ? "not assessed" : v.faithful ? "yes" : "no") + " |\n";
  }
  md += "\n★ on the Pareto front of cost against counted error.\n\n";
  md += a.cheapest_faithful.empty()
            ? "No variant could be judged: the reference has not finished.\n"
            : "Cheapest faithful variant: **" + a.cheapest_faithful + "** (no observable beyond the combined uncertainty).\n";
  return md;
}

// One line per variant for the terminal: its cost and each observable's signed error.
std::string summary_line(const VariantAssessment& v, const std::vector<Observable>& observables) {
  std::string line = fmt::format("{:<18} {:<14}", v.result.name, v.result.knob);
  if (!v.result.finished) return line + " " + v.result.status;
  line += fmt::format(" {:>7.0f} CPU s", v.result.cpu_seconds);
  for (const auto& ob : observables) {
    const auto e = v.errors.find(ob.key);
    if (e == v.errors.end() || !std::isfinite(e->second.relative_error)) {
      line += "  " + ob.key + " -";
      continue;
    }
    const double reference = v.result.observed.at(ob.key).value - e->second.delta;
    line += fmt::format("  {} {:+.1f}%{}", ob.key, 100.0 * e->second.delta / reference,
                        e->second.significant ? " (beyond uncertainty)" : "");
  }
  return line;
}

}  // namespace

int run_speed_accuracy(const SpeedAccuracyOptions& o) {
  const SpeedAccuracySpec spec = read_speed_accuracy_file(o.study_file, o.full);
  campaign::SweepOptions sweep;
  sweep.campaign_file = o.study_file;
  sweep.out = !o.out.empty() ? o.out : (fs::path("results") / spec.name).string();
  sweep.jobs = o.jobs;
  sweep.threads = o.threads;
  sweep.throughput = o.throughput;
  sweep.dry_run = o.dry_run;
  sweep.report_only = o.report_only;
  sweep.retry_failed = o.retry_failed;
  sweep.program = o.program;
  const int status = campaign::run_campaign(spec.campaign, sweep);
  if (o.dry_run || status == 130) return status;

  const campaign::Campaign expanded = campaign::expand_campaign(spec.campaign);
  const campaign::CampaignLayout layout{sweep.out};
  const json results = campaign::collect_campaign_results(expanded, layout);
  const std::string scenario = expanded.type->name;
  std::vector<VariantResult> variants;
  for (const auto& v : spec.variants)
    for (const auto& entry : results["cases"])
      if (entry["id"] == v.name) variants.push_back(variant_result(v, entry, expanded.type->reporting));
  const auto& observables = expanded.type->reporting.observables;
  const StudyAssessment assessment = assess_variants(variants, kReferenceVariant, observables, spec.significance);

  json out = assessment_json(assessment, observables);
  out["study"] = spec.name;
  out["description"] = spec.description;
  out["scenario"] = scenario;
  out["full"] = o.full;
  const fs::path root(sweep.out);
  io::write_atomically((root / "speed_accuracy.json").string(), [&](std::ostream& s) { s << out.dump(2) << "\n"; });
  io::write_atomically((root / "speed_accuracy.csv").string(),
                       [&](std::ostream& s) { s << assessment_csv(assessment, observables); });
  const bool chart = scenarios::run_plot_script("studies/plot_speed_accuracy.py", {}, sweep.out);
  io::write_atomically((root / "speed_accuracy.md").string(),
                       [&](std::ostream& s) { s << report_markdown(spec, assessment, observables, chart); });
  for (const auto& v : assessment.variants) std::cout << summary_line(v, observables) << "\n";
  if (!assessment.cheapest_faithful.empty())
    std::cout << "cheapest faithful variant: " << assessment.cheapest_faithful << "\n";
  std::cout << "results in " << sweep.out << "/speed_accuracy.md\n";
  // A variant stopped by the health check (too soft, too long a step) is a finding of the study, shown
  // in its table, not a failure of the study.
  return status == 3 ? 0 : status;
}

}  // namespace sfrdem::workflow
