#pragma once
// A campaign's folder: scenes/<id>.json (each case's self-contained scene), cases/<id>/ (its results
// folder, exactly what `sfrdem run` writes), logs/<id>.log (its output) and campaign_manifest.json
// (case id -> parameters -> folder -> status, and who makes which packing). The scenes live beside
// the case folders rather than in them because `sfrdem run` starts only in an empty folder.
#include "workflow/campaign/campaign_expansion.hpp"

#include <nlohmann/json.hpp>

#include <string>

namespace sfrdem::workflow::campaign {

struct CampaignLayout {
  std::string root;

  static std::string scene_name(const std::string& id) { return "scenes/" + id + ".json"; }
  static std::string case_name(const std::string& id) { return "cases/" + id; }
  static std::string log_name(const std::string& id) { return "logs/" + id + ".log"; }
  std::string scene_file(const std::string& id) const { return root + "/" + scene_name(id); }
  std::string case_dir(const std::string& id) const { return root + "/" + case_name(id); }
  std::string log_file(const std::string& id) const { return root + "/" + log_name(id); }
  std::string manifest_file() const { return root + "/campaign_manifest.json"; }
};

// What a case folder says about its case.
enum class CaseState {
  not_started,  // no folder, or an empty one
  finished,
  failed,       // its manifest says "failed: ..." (not retried unless asked)
  resumable,    // not finished, with a checkpoint to continue from
  restartable,  // something there but nothing to continue from (killed before its first checkpoint)
};

struct CaseStatus {
  CaseState state = CaseState::not_started;
  std::string detail;  // the manifest's status line
  // Of a case to resume: the particle-steps its checkpoint holds (the manifest's `progress`; 0 when a
  // build older than that key wrote it).
  double particle_steps_done = 0.0;
};

// Reads cases/<id>/manifest.json. Throws io::ConfigError when the folder holds a run of other inputs
// (the campaign changed since): a finished case is never run twice, nor silently mixed with another.
CaseStatus read_case_status(const CampaignLayout& layout, const CampaignCase& c);

// Writes scenes/<id>.json for every case (atomically, byte-identical for the same campaign).
void write_scenes(const Campaign& campaign, const CampaignLayout& layout);

// The manifest's description of the campaign and its cases; statuses are filled in by the caller.
nlohmann::json campaign_manifest(const Campaign& campaign, const CampaignLayout& layout);
void write_json(const std::string& path, const nlohmann::json& content);

}  // namespace sfrdem::workflow::campaign
