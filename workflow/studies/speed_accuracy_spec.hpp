#pragma once
// A speed-accuracy study as written: a reference scene (the most faithful variant the machine can
// afford) and variants of it, each changing one knob (or a named combination), so that the study can
// chart what every saving costs in accuracy. The study runs as a campaign (its variants are the
// cases), so it shares the sweep's resume, packing sharing and cost estimate.
//
//   {"study": "couette-speed-accuracy", "description": "...",
//    "base": {scene} or "scene.json",             the reference variant
//    "significance": 2,                            errors count beyond this many combined std. errors
//    "variants": [{"name": "dt-0.05", "knob": "time step", "dt_over_tc": 0.05},
//                 {"name": "soft-10", "knob": "stiffness", "stiffness_scale": 10},
//                 {"name": "wedge-15", "knob": "wedge angle", "geometry.wedge_angle": 15}, ...],
//    "full_variants": [...]}                       added by --full
//
// Besides scene keys, a variant may use two physical knobs:
//   stiffness_scale s: springs s times softer with the restitution kept (docs/physics/dem.md §6.3 #6):
//     Hooke kn/s, kt/s, gamma/sqrt(s), dt*sqrt(s); Hertz kn/s, kt/s, gamma*s^(-3/5), dt*s^(2/5);
//   dt_over_tc x: dt = x times the collision time of two particles meeting at 1 d/tau, for the
//     variant's own law and coefficients (after any stiffness_scale).
#include "io/config.hpp"
#include "workflow/campaign/campaign_spec.hpp"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace sfrdem::workflow {

struct StudyVariant {
  std::string name;
  std::string knob;         // what it changes ("time step", "stiffness", ...): one colour on the chart
  std::string where;        // variants[k] or full_variants[k]
  nlohmann::json as_written;  // the entry's settings and knobs, for the tables
  std::vector<campaign::Setting> settings;  // the scene settings it stands for
};

struct SpeedAccuracySpec {
  std::string file;
  std::string name;
  std::string description;
  double significance = 2.0;
  campaign::CampaignSpec campaign;    // the reference ("reference") and the variants, as cases
  std::vector<StudyVariant> variants;  // the reference first
};

inline constexpr const char* kReferenceVariant = "reference";

// Reads and checks a study file; `full` adds its full_variants. Throws io::ConfigError naming the file,
// the JSON path and the reason.
SpeedAccuracySpec read_speed_accuracy_file(const std::string& file, bool full);

// The scene settings standing for the knobs, for the scene `scene` (the base with the variant's own
// settings, defaults resolved). NaN leaves a knob out. Throws std::invalid_argument for a bad value.
std::vector<campaign::Setting> knob_settings(const io::Config& scene, double stiffness_scale, double dt_over_tc,
                                             const std::string& where);

}  // namespace sfrdem::workflow
