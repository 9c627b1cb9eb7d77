#pragma once
// What a scene's finished runs tell campaigns and studies. Each scene fills this in from its own
// folder (scenarios/couette/couette_reporting.cpp, scenarios/silo/silo_reporting.cpp), so that the
// code which gathers, combines and judges results never names a scene. A scene that fills in nothing
// is reported by its results as they are and its cost.
#include <nlohmann/json.hpp>

#include <functional>
#include <ostream>
#include <string>
#include <vector>

namespace sfrdem::scenarios {

// A headline number of a run with its error, as JSON pointers into the run's metrics. Studies judge
// these; a campaign combines the replicas of a case in them.
struct ReportedObservable {
  std::string key;    // "half_width"
  std::string label;  // "half-width b", for charts and tables
  std::string unit;   // "d"
  std::string value;  // "/half_width_dem"
  std::string error;  // "/half_width_dem_uncertainty"
};

// One case of a campaign: its id and its resolved scene.
struct ReportedCase {
  std::string id;
  nlohmann::json scene;
};

// A trend a campaign fits when it makes `study`: the combined `observable` against `parameter`.
struct ReportedTrend {
  std::string study;       // "friction"
  std::string parameter;   // "contact.mu"
  std::string observable;  // "half_width", one of the observables
};

// What a scene's sections of a campaign's report.md are given.
struct CampaignReportContext {
  const nlohmann::json& results;            // campaign.json
  const std::vector<std::string>& varied;   // the varied keys, in order
  const std::vector<std::string>& studies;  // what the campaign studies (SceneReporting::studies)
  const std::vector<ReportedCase>& cases;
  // The Markdown of a figure the campaign's plots made (nothing where they did not).
  std::function<void(std::ostream& md, const std::string& file, const std::string& caption)> figure;
};

struct SceneReporting {
  // The metrics of one finished run that campaign.json holds, from its manifest's results and
  // inputs. Unset: the results as they are.
  std::function<nlohmann::json(const nlohmann::json& results, const nlohmann::json& inputs)> metrics;
  // Those metrics in one line, for the sweep's log. Unset: the run's particle-steps and wall time.
  std::function<std::string(const nlohmann::json& metrics)> headline;
  std::vector<ReportedObservable> observables;
  // The particles a run held, from its metrics (the speed-accuracy study's cost per particle).
  std::function<double(const nlohmann::json& metrics)> particles;
  // The studies a campaign of this scene amounts to, from the keys it varies ("friction", "radius").
  std::function<std::vector<std::string>(const std::vector<std::string>& varied)> studies;
  std::vector<ReportedTrend> trends;
  // What such a campaign adds to campaign.json once its cases are gathered into `results` (whose
  // "studies" and "cases" are set): a friction sweep's SFR table.
  std::function<void(const std::vector<ReportedCase>& cases, const std::string& campaign_file, nlohmann::json& results)>
      campaign_results;
  // The scene's sections of the campaign report: its table of cases (unset: their cost), which the
  // replicas' section follows, then what the campaign's studies show, with their figures.
  std::function<void(std::ostream& md, const CampaignReportContext& c)> campaign_cases_section;
  std::function<void(std::ostream& md, const CampaignReportContext& c)> campaign_studies_section;
  // The scene's plot script, relative to the scripts' folder ("couette/plot_couette.py"): called
  // with "run RUN_FOLDER" at the end of a run and "campaign CAMPAIGN_FOLDER" for a campaign report.
  std::string plot_script;
  // The figures its campaign plots make: removed before they are plotted again, so that none
  // describes older results.
  std::vector<std::string> campaign_figures;
};

// The metrics of a finished run from its manifest: what its scene reports (`reporting.metrics`; the
// results as they are for a scene that says nothing), with the packing and the cost. Every finished
// run keeps them in its manifest ("metrics"), and campaign.json holds them per case, so that no
// reader outside the scene (a campaign table, the Python package) works them out again.
nlohmann::json run_metrics(const SceneReporting& reporting, const nlohmann::json& manifest);

// The value at a JSON pointer, or null where it is missing (a non-finite number is stored as null).
nlohmann::json value_at(const nlohmann::json& root, const std::string& pointer);

// "2.31 +- 0.05 d", "2.31 d" without an error, "not measured" without a value.
std::string value_with_error(double value, double error, const std::string& unit);

}  // namespace sfrdem::scenarios
