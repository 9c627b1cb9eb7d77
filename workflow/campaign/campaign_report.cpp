#include "workflow/campaign/campaign_report.hpp"

#include "io/atomic_file.hpp"
#include "io/json_path.hpp"
#include "workflow/campaign/campaign_cost.hpp"
#include "workflow/campaign/campaign_results.hpp"
#include "workflow/campaign/case_naming.hpp"
#include "scenarios/comparison/run_report.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

namespace sfrdem::workflow::campaign {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::string joined(const std::vector<std::string>& list) {
  std::string out;
  for (const auto& s : list) scenarios::append_item(out, s);
  return out;
}

void generic_table(std::ostream& md, const scenarios::CampaignReportContext& context) {
  md << "## Cases\n\n";
  const scenarios::ParameterColumns columns = scenarios::parameter_columns(context.varied);
  md << "| case |" << columns.header << " status | particle-steps | wall time |\n";
  md << "|---|" << columns.rule << "---|---|---|\n";
  for (const auto& c : context.results["cases"])
    md << "| " << c["id"].get<std::string>() << " |" << scenarios::parameter_cells(c, context.varied) << " " << scenarios::short_status(c)
       << " | " << scenarios::table_value(io::number_at(c, "/metrics/cost/particle_steps")) << " | "
       << scenarios::human_duration(io::number_at(c, "/metrics/cost/wall_seconds")) << " |\n";
  md << "\n";
}

// The replicas of each physical case combined, and the campaign's trend, where there are any.
void replicas_section(std::ostream& md, const json& results) {
  const json& groups = results.value("replica_groups", json::array());
  bool replicated = false;
  for (const auto& g : groups) replicated = replicated || g["cases"].size() > 1;
  const json& trend = results.value("trend", json());
  if (!replicated && trend.is_null()) return;
  if (replicated) {
    md << "## Replicas combined\n\nCases that differ only by their seed are independent runs of one case. Each "
          "value is their mean; its error is that of the runs' own (blocked-jackknife) errors, scaled up by the Birge "
          "ratio sqrt(chi^2 / (R - 1)) where the replicas scatter more than those errors allow; p is the chance of a "
          "scatter at least this large if the errors are right (small p: the runs' errors are too small).\n\n";
    std::vector<std::string> names;
    if (!groups.empty())
      for (const auto& [name, _] : groups[0]["observables"].items()) names.push_back(name);
    md << "| parameters | cases |";
    for (const auto& n : names) md << " " << n << " | Birge, p |";
    md << "\n|---|---|";
    for (std::size_t k = 0; k < names.size(); ++k) md << "---|---|";
    md << "\n";
    for (const auto& g : groups) {
      std::string parameters;
      for (const auto& [key, v] : g["parameters"].items()) scenarios::append_item(parameters, key + " = " + scenarios::value_text(v));
      md << "| " << (parameters.empty() ? "(base)" : parameters) << " | " << g["cases"].size() << " |";
      for (const auto& n : names) {
        const json& o = g["observables"][n];
        md << " " << scenarios::table_value_with_error(io::number_at(o, "/value"), io::number_at(o, "/uncertainty")) << " | "
           << scenarios::table_value(io::number_at(o, "/birge_ratio"), "{:.2f}") << ", " << scenarios::table_value(io::number_at(o, "/consistency_p"), "{:.2f}")
           << " |";
      }
      md << "\n";
    }
    md << "\n";
  }
  if (!trend.is_null())
    md << fmt::format("**Trend**: d({})/d({}) = {} (weighted line through {} cases; chi^2 = {:.2f} for {} degrees of "
                      "freedom, p = {:.2f}; the error is scaled up by the Birge ratio {:.2f} where above 1).\n\n",
                      trend["observable"].get<std::string>(), trend["parameter"].get<std::string>(),
                      scenarios::table_value_with_error(io::number_at(trend, "/slope"), io::number_at(trend, "/slope_uncertainty")),
                      trend["points"].get<int>(), io::number_at(trend, "/chi2"), trend["dof"].get<int>(),
                      io::number_at(trend, "/consistency_p"), io::number_at(trend, "/birge_ratio"));
}

void figure(std::ostream& md, const CampaignLayout& layout, const std::string& file, const std::string& caption) {
  if (fs::exists(fs::path(layout.root) / file)) md << "![" << caption << "](" << file << ")\n\n";
}

}  // namespace

json write_campaign_report(const Campaign& campaign, const CampaignLayout& layout) {
  const json results = collect_campaign_results(campaign, layout);
  const std::string json_file = (fs::path(layout.root) / "campaign.json").string();
  io::write_atomically(json_file, [&](std::ostream& o) { o << results.dump(2) << "\n"; });
  const scenarios::SceneReporting& reporting = campaign.type->reporting;
  // Old figures would describe older results.
  for (const auto& png : reporting.campaign_figures) fs::remove(fs::path(layout.root) / png);
  // A scene without figures has nothing to plot, and nothing to say about it.
  const bool plotted =
      reporting.plot_script.empty() || scenarios::run_plot_script(reporting.plot_script, {"campaign"}, layout.root);

  const auto s = studies(campaign);
  std::vector<scenarios::ReportedCase> cases;
  for (const auto& c : campaign.cases) cases.push_back({c.id, c.scene});
  const scenarios::CampaignReportContext context{results, campaign.varied_keys, s, cases,
                                      [&](std::ostream& md, const std::string& file, const std::string& caption) {
                                        figure(md, layout, file, caption);
                                      }};
  std::size_t finished = 0;
  for (const auto& c : results["cases"]) finished += c["status"] == "finished" ? 1 : 0;
  std::ostringstream md;
  md << "# Campaign " << campaign.spec.name << "\n\n";
  if (!campaign.spec.description.empty()) md << campaign.spec.description << "\n\n";
  md << fmt::format("Scene `{}`, {} case{} ({} finished); varied: {}. Each case's own comparison is in "
                    "cases/<id>/report.md, its scene in scenes/<id>.json. All numbers: campaign.json.\n\n",
                    campaign.type->name, campaign.cases.size(), campaign.cases.size() == 1 ? "" : "s", finished,
                    campaign.varied_keys.empty() ? std::string("nothing") : joined(campaign.varied_keys));
  if (reporting.campaign_cases_section) reporting.campaign_cases_section(md, context);
  else generic_table(md, context);
  if (!reporting.observables.empty()) replicas_section(md, results);
  if (reporting.campaign_studies_section) reporting.campaign_studies_section(md, context);
  if (!plotted) md << "(Figures were not made: python3 with matplotlib is needed.)\n";
  io::write_atomically((fs::path(layout.root) / "report.md").string(), [&](std::ostream& o) { o << md.str(); });
  return results;
}

}  // namespace sfrdem::workflow::campaign
