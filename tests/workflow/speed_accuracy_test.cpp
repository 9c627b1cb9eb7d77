// The speed-accuracy study: its knobs mean what docs/physics/dem.md §6.3 says (softer springs keep e_n and the
// steps per collision; dt_over_tc is a fraction of the pair collision time), its judgement counts an
// error only beyond the combined uncertainty, and a tiny study runs end to end, where a variant that
// changes only how the profile is measured must agree with the reference exactly.
#include "../engine/test_support.hpp"
#include "program_support.hpp"
#include "io/config_error.hpp"
#include "io/engine_config.hpp"
#include "workflow/campaign/campaign_expansion.hpp"
#include "scenarios/scene_builder.hpp"
#include "workflow/studies/speed_accuracy_analysis.hpp"
#include "workflow/studies/speed_accuracy_spec.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace sfrdem::testing {
namespace {

using nlohmann::json;
using workflow::knob_settings;

io::Config scene_config(const std::string& law, const std::vector<workflow::campaign::Setting>& settings = {}) {
  json scene = quick_silo();
  scene["contact"]["law"] = law;
  scene["time"]["dt"] = 1e-4;
  for (const auto& s : settings) workflow::campaign::set_scene_value(scene, s.key, s.value);
  return scenarios::load_scene(scene, "test.json").config;
}

// A head-on pair collision at 1 d/tau under the scene's law, coefficients and dt.
Collision collision_of(const io::Config& config) {
  SimulationSettings settings = io::simulation_settings(config, 1);
  settings.gravity = Vec3::Zero();
  Simulation s(settings);
  s.particles().add(sphere(1, Vec3(-0.5 - 0.01, 0, 0), Vec3(0.5, 0, 0)));
  s.particles().add(sphere(2, Vec3(0.5 + 0.01, 0, 0), Vec3(-0.5, 0, 0)));
  auto slot = [&](std::uint64_t id) { return slot_of_id(s, id); };
  return measure_collision(
      s, [&] { return 1.0 - (s.particles().x[slot(2)] - s.particles().x[slot(1)]).norm(); },
      [&] { return (s.particles().v[slot(2)] - s.particles().v[slot(1)]).x(); });
}

// Softer springs with the rescaled damping and step collide exactly as the stiff ones, in units of the
// longer collision: the same e_n and the same number of steps in contact. For Hooke the scaling is
// exact; for Hertz it is exact too at a given impact speed (the damping group is gamma t_c^(3/2)
// v^(1/2)), so both must hold to the discrete-time resolution of collision_test.cpp: e_n within
// 0.1 % (the step at which contact begins shifts with the scaled gap; measured 0.06 % for Hooke at
// s = 10, 4e-6 for Hertz), steps within one.
TEST(SpeedAccuracyKnobs, SofterSpringsKeepRestitutionAndStepsPerCollision) {
  for (const std::string law : {"hooke", "hertz"}) {
    const io::Config stiff = scene_config(law);
    const Collision reference = collision_of(stiff);
    for (const double s : {10.0, 100.0}) {
      const auto knobs = knob_settings(stiff, s, NAN, "variants[0]");
      const io::Config soft = scene_config(law, knobs);
      EXPECT_DOUBLE_EQ(soft.number("contact.kn"), 2e5 / s);
      const Collision c = collision_of(soft);
      EXPECT_NEAR(c.restitution, reference.restitution, 1e-3 * reference.restitution) << law << " s = " << s;
      EXPECT_NEAR(c.contact_steps, reference.contact_steps, 1) << law << " s = " << s;
      // The step grows as t_c: sqrt(s) for Hooke, s^(2/5) for Hertz.
      EXPECT_NEAR(soft.number("time.dt") / 1e-4, std::pow(s, law == "hooke" ? 0.5 : 0.4), 1e-12);
    }
  }
}

TEST(SpeedAccuracyKnobs, StepAsFractionOfTheCollisionTime) {
  for (const std::string law : {"hooke", "hertz"}) {
    const io::Config base = scene_config(law);
    const double tc = scenarios::pair_collision_scales(base).collision_time;
    const auto knobs = knob_settings(base, NAN, 0.05, "variants[1]");
    ASSERT_EQ(knobs.size(), 1u);
    EXPECT_EQ(knobs[0].key, "time.dt");
    EXPECT_NEAR(knobs[0].value.get<double>(), 0.05 * tc, 1e-15);
    // With a stiffness scale the fraction is of the softer spring's (longer) collision.
    const auto both = knob_settings(base, 10.0, 0.05, "variants[2]");
    const io::Config soft = scene_config(law, both);
    EXPECT_NEAR(soft.number("time.dt"), 0.05 * scenarios::pair_collision_scales(soft).collision_time, 1e-15);
    EXPECT_GT(soft.number("time.dt"), 2.0 * knobs[0].value.get<double>());
  }
  // Hooke at kn = 2e5, gamma_n = 50 (docs/physics/dem.md §2.7): t_c = 4.97e-3 tau.
  EXPECT_NEAR(scenarios::pair_collision_scales(scene_config("hooke")).collision_time, 4.97e-3, 1e-5);
}

workflow::VariantResult variant(const std::string& name, double b, double sigma, double cpu) {
  workflow::VariantResult v;
  v.name = name;
  v.knob = name;
  v.finished = true;
  v.cpu_seconds = cpu;
  v.observed["half_width"] = {b, sigma};
  return v;
}

workflow::VariantResult unfinished(workflow::VariantResult v) {
  v.finished = false;
  return v;
}

// Reference b = 2.00 +- 0.05. k = 2 combined standard errors is 2 sqrt(2) 0.05 = 0.141.
TEST(SpeedAccuracyJudgement, ErrorsCountOnlyBeyondTheCombinedUncertainty) {
  const std::vector<workflow::Observable> obs{{"half_width", "b", "d", "/half_width_dem", "/half_width_dem_uncertainty"}};
  const auto a = workflow::assess_variants({variant("reference", 2.0, 0.05, 100), variant("close", 2.10, 0.05, 50),
                                             variant("off", 2.50, 0.05, 10), variant("cheap-close", 1.95, 0.05, 20),
                                             unfinished(variant("unfinished", 2.0, 0.05, 1))},
                                            "reference", obs, 2.0);
  auto find = [&](const std::string& name) {
    for (const auto& v : a.variants)
      if (v.result.name == name) return v;
    throw std::runtime_error(name);
  };
  const double k_sigma = 2.0 * std::sqrt(2.0) * 0.05;
  EXPECT_NEAR(find("close").errors.at("half_width").relative_error, 0.05, 1e-12);
  EXPECT_FALSE(find("close").errors.at("half_width").significant);
  EXPECT_DOUBLE_EQ(find("close").errors.at("half_width").counted_error, 0.0);
  EXPECT_TRUE(find("close").faithful);
  EXPECT_TRUE(find("off").errors.at("half_width").significant);
  EXPECT_NEAR(find("off").errors.at("half_width").counted_error, (0.5 - k_sigma) / 2.0, 1e-12);
  EXPECT_FALSE(find("off").faithful);
  EXPECT_NEAR(find("cheap-close").speedup, 5.0, 1e-12);
  // The cheapest variant that agrees, and the front: "off" (cheapest), then "cheap-close" (no counted
  // error); "close" and the reference cost more for no less error.
  EXPECT_EQ(a.cheapest_faithful, "cheap-close");
  EXPECT_TRUE(find("off").on_front);
  EXPECT_TRUE(find("cheap-close").on_front);
  EXPECT_FALSE(find("close").on_front);
  EXPECT_FALSE(find("reference").on_front);
  EXPECT_FALSE(find("unfinished").assessed) << "not finished is never judged";
}

// Replicas scattered by 0.3 against block errors of 0.05 make every uncertainty 6 times larger, and
// the variant 0.5 off is then within 2 combined standard errors (2 sqrt(2) 0.3 = 0.85).
TEST(SpeedAccuracyJudgement, ReplicasScaleUpUncertaintiesThatAreTooSmall) {
  const std::vector<workflow::Observable> obs{{"half_width", "b", "d", "/half_width_dem", "/half_width_dem_uncertainty"}};
  auto replica = [](const std::string& name, double b) {
    auto v = variant(name, b, 0.05, 100);
    v.knob = workflow::kReplicaKnob;
    return v;
  };
  const auto a = workflow::assess_variants({variant("reference", 2.0, 0.05, 100), replica("replica-2", 2.3),
                                             replica("replica-3", 1.7), variant("off", 2.5, 0.05, 10)},
                                            "reference", obs, 2.0);
  EXPECT_EQ(a.replicas, 2);
  EXPECT_NEAR(a.uncertainty_inflation.at("half_width"), 6.0, 1e-9);
  const auto& off = a.variants[3];
  EXPECT_NEAR(off.errors.at("half_width").combined_uncertainty, 6.0 * std::sqrt(2.0) * 0.05, 1e-12);
  EXPECT_FALSE(off.errors.at("half_width").significant);
  // Replicas that agree better than their block errors leave the uncertainties as they are.
  const auto calm = workflow::assess_variants(
      {variant("reference", 2.0, 0.05, 100), replica("replica-2", 2.01), variant("off", 2.5, 0.05, 10)}, "reference",
      obs, 2.0);
  EXPECT_DOUBLE_EQ(calm.uncertainty_inflation.at("half_width"), 1.0);
  EXPECT_TRUE(calm.variants[2].errors.at("half_width").significant);
}

TEST(SpeedAccuracyJudgement, NothingIsJudgedWithoutTheReference) {
  const std::vector<workflow::Observable> obs{{"half_width", "b", "d", "/half_width_dem", "/half_width_dem_uncertainty"}};
  const auto a = workflow::assess_variants(
      {unfinished(variant("reference", 2.0, 0.05, 100)), variant("close", 2.1, 0.05, 50)}, "reference", obs, 2.0);
  EXPECT_TRUE(a.cheapest_faithful.empty());
  for (const auto& v : a.variants) EXPECT_FALSE(v.assessed);
}

struct BadStudy {
  std::string name;
  json content;
  std::string path;    // the JSON path the error must name
  std::string reason;  // and a word of its reason
};

TEST(SpeedAccuracyInput, BadStudiesAreRefusedAtTheirKey) {
  const json base = quick_silo();
  auto study = [&](json variants) { return json{{"study", "t"}, {"base", base}, {"variants", variants}}; };
  const std::vector<BadStudy> cases = {
      {"unknown-top", json{{"study", "t"}, {"base", base}, {"variant", json::array()}}, "variant", "unknown key"},
      {"no-knob", study(json::parse(R"([{"name": "a", "time.dt": 2e-4}])")), "variants[0].knob", "missing"},
      {"nothing", study(json::parse(R"([{"name": "a", "knob": "x"}])")), "variants[0]", "changes nothing"},
      {"negative", study(json::parse(R"([{"name": "a", "knob": "x", "stiffness_scale": -1}])")),
       "variants[0].stiffness_scale", "positive"},
      {"twice", study(json::parse(R"([{"name": "a", "knob": "x", "dt_over_tc": 0.05, "time.dt": 1e-4}])")),
       "variants[0][\"time.dt\"]", "dt_over_tc"},
      {"reserved", study(json::parse(R"([{"name": "reference", "knob": "x", "time.dt": 2e-4}])")),
       "variants[0].name", "reference"},
      {"bad-value", study(json::parse(R"([{"name": "a", "knob": "x", "contact.mu": -1}])")),
       "variants[0][\"contact.mu\"]", "variant 'a'"},
      {"box", json{{"study", "t"}, {"base", {{"scenario", "box"}}}, {"variants", json::array()}}, "base.scenario",
       "scenario 'box' reports none (use one of: couette, silo)"},
      // Found by the fuzz harness's long mode: a scenario that is not a string escaped as a JSON error.
      {"not-a-name", json{{"study", "t"}, {"base", {{"scenario", true}}}, {"variants", json::array()}}, "base.scenario",
       "must name its scenario"},
  };
  const std::string dir = fresh_folder("speed-accuracy-input");
  for (const auto& c : cases) {
    const std::string file = write_json_file(dir, c.name + ".json", c.content);
    try {
      workflow::read_speed_accuracy_file(file, false);
      ADD_FAILURE() << c.name << ": accepted";
    } catch (const io::ConfigError& e) {
      EXPECT_EQ(e.file(), file) << c.name;
      EXPECT_EQ(e.path(), c.path) << c.name << ": " << e.what();
      EXPECT_NE(std::string(e.what()).find(c.reason), std::string::npos) << c.name << ": " << e.what();
    }
  }
}

// Two tiny variants beside the reference: measuring from snapshot files instead of frames in memory
// gives the very same numbers (error exactly zero: every variant builds its own packing from the same
// seed, so the runs are bit-identical), and a 10x softer spring gives a judged result.
TEST(SpeedAccuracyStudy, RunsEndToEndAndJudgesEveryVariant) {
  const std::string dir = fresh_folder("speed-accuracy-study");
  const json content = {{"study", "tiny"},
                        {"base", quick_silo()},
                        {"variants", json::parse(R"([
                          {"name": "snapshots", "knob": "measurement", "measure.write_snapshots": true,
                           "measure.from": "snapshots"},
                          {"name": "soft-10", "knob": "stiffness", "stiffness_scale": 10}])")}};
  const std::string file = write_json_file(dir, "tiny.json", content);
  const auto r = run_program(SFRDEM_BINARY, {"study", "speed-accuracy", file, "--out", dir + "/out", "--threads", "1"},
                             {"SFRDEM_SCRIPTS=/nonexistent"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const json s = read_json(dir + "/out/speed_accuracy.json");
  ASSERT_EQ(s["variants"].size(), 3u);
  EXPECT_EQ(s["reference"], "reference");
  for (const auto& v : s["variants"]) {
    EXPECT_TRUE(v["finished"].get<bool>()) << v["name"];
    EXPECT_GT(v["cost"]["cpu_seconds"].get<double>(), 0.0) << v["name"];
  }
  const json& snap = s["variants"][1];
  ASSERT_EQ(snap["name"], "snapshots");
  for (const char* key : {"width2_slope", "flow_rate"}) {
    ASSERT_TRUE(snap["observables"][key]["value"].is_number()) << key;
    EXPECT_EQ(snap["observables"][key]["delta"].get<double>(), 0.0) << key;
  }
  EXPECT_TRUE(snap["faithful"].get<bool>());
  const json& soft = s["variants"][2];
  EXPECT_TRUE(soft["assessed"].get<bool>()) << soft.dump();
  EXPECT_EQ(soft["settings"]["stiffness_scale"].get<double>(), 10.0);
  EXPECT_TRUE(std::filesystem::exists(dir + "/out/speed_accuracy.csv"));
  EXPECT_NE(read_text(dir + "/out/speed_accuracy.md").find("| snapshots"), std::string::npos);
}

}  // namespace
}  // namespace sfrdem::testing
