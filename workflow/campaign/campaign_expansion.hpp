#pragma once
// A campaign expanded into its cases: each one a fully resolved, self-contained scene (every default
// filled in, paths absolute, its seed fixed), validated by the scene itself, so that a bad value is
// found, with the case it belongs to, before anything runs.
#include "workflow/campaign/campaign_spec.hpp"
#include "scenarios/scenario.hpp"

#include <cmath>
#include <string>
#include <vector>

namespace sfrdem::workflow::campaign {

struct CampaignCase {
  std::string id;                 // names its scene file and results folder
  std::string where;              // where the campaign file defines it (cases[k], or its first vary value)
  std::vector<Setting> settings;  // what the campaign sets for it: its case entry's, then the vary values
  nlohmann::json scene;           // the resolved scene, exactly what scenes/<id>.json holds
  // Packing sharing (packing_sharing.hpp): the case whose packing.dump this one starts from (empty:
  // it makes its own), and for a case that makes one, the others that start from it.
  std::string packing_from;
  std::vector<std::string> packing_users;
  double particle_steps = 0.0;  // the scene's own estimate (NaN when the scene gives none)
  double particles = NAN;       // the most particles it holds at once (NaN when the scene does not say)
};

struct Campaign {
  CampaignSpec spec;
  const scenarios::ScenarioType* type = nullptr;
  std::vector<std::string> varied_keys;  // every key some case sets, in the order first met
  bool seed_derived = false;             // the seed comes from the case id (the campaign fixes none)
  std::vector<CampaignCase> cases;       // in the campaign's order

  const CampaignCase* find(const std::string& id) const;
};

// Expands, validates every case with the scene's schema and checks, shares packings, and estimates
// each case's cost. Throws io::ConfigError naming the campaign file, the JSON path and the reason
// (for a value the scene refuses, also the case id and the scene's own key and reason).
Campaign expand_campaign(const CampaignSpec& spec);

// The seed of a packing made for the case `id` (deterministic: FNV-1a of the id, below 2^31).
long long seed_from_id(const std::string& id);

// Reads a dotted key of a scene ("contact.mu"); null when absent.
nlohmann::json scene_value(const nlohmann::json& scene, const std::string& key);
void set_scene_value(nlohmann::json& scene, const std::string& key, const nlohmann::json& value);

}  // namespace sfrdem::workflow::campaign
