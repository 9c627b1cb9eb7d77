#include "workflow/campaign/campaign_folder.hpp"

#include "io/atomic_file.hpp"
#include "io/config.hpp"
#include "io/json_path.hpp"
#include "io/results_folder.hpp"
#include "scenarios/run/scene_run.hpp"
#include "scenarios/scenario.hpp"
#include "scenarios/scene_reporting.hpp"

#include <cmath>
#include <filesystem>

namespace sfrdem::workflow::campaign {

namespace fs = std::filesystem;
using nlohmann::json;

CaseStatus read_case_status(const CampaignLayout& layout, const CampaignCase& c) {
  const std::string dir = layout.case_dir(c.id);
  CaseStatus s;
  if (!fs::exists(dir) || (fs::is_directory(dir) && fs::is_empty(dir))) return s;
  if (!fs::exists(fs::path(dir) / "manifest.json")) {
    s.state = CaseState::restartable;
    s.detail = "no manifest";
    return s;
  }
  const json manifest = io::Manifest::read(dir);
  const json inputs = scenarios::recorded_inputs_as_read_now(manifest.value("inputs", json()));
  if (inputs != c.scene)
    throw io::ConfigError(dir, "", "holds a run of case '" + c.id + "' with other inputs (they differ at " +
                                       io::differing_paths_text(inputs, c.scene) +
                                       "): the campaign changed since; use another --out, or delete this folder to run "
                                       "the case again");
  s.detail = manifest.value("status", "");
  if (s.detail == "finished") {
    s.state = CaseState::finished;
  } else if (s.detail.rfind("failed", 0) == 0) {
    s.state = CaseState::failed;
  } else {
    s.state = scenarios::SceneRun::has_checkpoint(dir) ? CaseState::resumable : CaseState::restartable;
    if (s.state == CaseState::resumable) {
      // A damaged checkpoint cannot be continued: the case starts again rather than failing.
      try {
        scenarios::SceneRun::check_checkpoint(dir, &c.scene);
        const json done = scenarios::value_at(manifest, "/progress/particle_steps");
        if (done.is_number()) s.particle_steps_done = done.get<double>();
      } catch (const io::ConfigError& e) {
        s.state = CaseState::restartable;
        s.detail = e.reason();
      }
    }
  }
  return s;
}

void write_json(const std::string& path, const json& content) {
  io::write_atomically(path, [&](std::ostream& o) { o << content.dump(2) << "\n"; });
}

void write_scenes(const Campaign& campaign, const CampaignLayout& layout) {
  fs::create_directories(fs::path(layout.root) / "scenes");
  for (const auto& c : campaign.cases) write_json(layout.scene_file(c.id), c.scene);
}

json campaign_manifest(const Campaign& campaign, const CampaignLayout& layout) {
  json m;
  m["campaign"] = campaign.spec.name;
  m["description"] = campaign.spec.description;
  m["campaign_file"] = fs::absolute(campaign.spec.file).lexically_normal().string();
  m["campaign_input"] = campaign.spec.input;
  m["scenario"] = campaign.type->name;
  m["varied"] = campaign.varied_keys;
  m["seed"] = campaign.seed_derived ? "derived from the id of the case that makes the packing" : "fixed by the campaign";
  m["folder"] = fs::absolute(layout.root).lexically_normal().string();
  json cases = json::array(), packings = json::array();
  for (const auto& c : campaign.cases) {
    json parameters = json::object();
    for (const auto& s : c.settings) parameters[s.key] = s.value;
    json entry = {{"id", c.id},
                  {"parameters", parameters},
                  {"scene", CampaignLayout::scene_name(c.id)},
                  {"folder", CampaignLayout::case_name(c.id)},
                  {"log", CampaignLayout::log_name(c.id)},
                  {"estimated_particle_steps", std::isfinite(c.particle_steps) ? json(c.particle_steps) : json()},
                  {"status", "pending"}};
    if (c.scene.contains("seed")) entry["seed"] = c.scene["seed"];
    entry["packing_from"] = c.packing_from.empty() ? json() : json(c.packing_from);
    cases.push_back(entry);
    if (c.packing_from.empty() && !c.packing_users.empty()) {
      json users = json::array({c.id});
      for (const auto& u : c.packing_users) users.push_back(u);
      packings.push_back({{"made_by", c.id}, {"file", CampaignLayout::case_name(c.id) + "/packing.dump"}, {"used_by", users}});
    }
  }
  m["cases"] = cases;
  m["shared_packings"] = packings;
  return m;
}

}  // namespace sfrdem::workflow::campaign
