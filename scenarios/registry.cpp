#include "scenarios/scenario.hpp"

#include "scenarios/resource_check.hpp"

#include <algorithm>
#include <map>

namespace sfrdem::scenarios {

namespace {
std::map<std::string, ScenarioType>& types() {
  static std::map<std::string, ScenarioType> registry;
  return registry;
}
}  // namespace

void ScenarioRegistry::add(ScenarioType type) {
  const std::string name = type.name;
  if (!types().emplace(name, std::move(type)).second) throw std::logic_error("scenario registered twice: " + name);
}

const ScenarioType* ScenarioRegistry::find(const std::string& name) {
  const auto it = types().find(name);
  return it == types().end() ? nullptr : &it->second;
}

std::vector<const ScenarioType*> ScenarioRegistry::all() {
  std::vector<const ScenarioType*> out;
  for (const auto& [name, type] : types()) out.push_back(&type);
  return out;
}

LoadedScene load_scene(const nlohmann::json& input, const std::string& file) {
  if (!input.is_object()) throw io::ConfigError(file, "", "a scene must be a JSON object");
  auto known = [] {
    std::string list;
    for (const auto* t : ScenarioRegistry::all()) list += (list.empty() ? "" : ", ") + t->name;
    return list;
  };
  if (!input.contains("scenario") || !input["scenario"].is_string())
    throw io::ConfigError(file, "scenario", "missing; name one of: " + known());
  const std::string name = input["scenario"].get<std::string>();
  const ScenarioType* type = ScenarioRegistry::find(name);
  if (!type) throw io::ConfigError(file, "scenario", "unknown scenario '" + name + "' (known: " + known() + ")");
  nlohmann::json rest = input;
  rest.erase("scenario");
  nlohmann::json resolved = type->schema().resolve(rest, file);
  resolved["scenario"] = name;
  LoadedScene scene;
  scene.type = type;
  scene.config = io::Config(resolved, file);
  scene.scenario = type->make(scene.config);
  if (const auto planned = scene.scenario->planned_particles(); planned.count > 0)
    check_particles_fit(scene.config, planned.key, planned.count);
  if (type->estimate_particle_steps) check_cost_is_finite(scene.config, type->estimate_particle_steps(scene.config));
  return scene;
}

LoadedScene load_scene_file(const std::string& file) { return load_scene(io::read_json_file(file), file); }

nlohmann::json recorded_inputs_as_read_now(const nlohmann::json& recorded) {
  if (!recorded.is_object() || !recorded.contains("scenario") || !recorded["scenario"].is_string()) return recorded;
  const ScenarioType* type = ScenarioRegistry::find(recorded["scenario"].get<std::string>());
  if (!type) return recorded;
  nlohmann::json rest = recorded;
  rest.erase("scenario");
  try {
    nlohmann::json resolved = type->schema().resolve(rest, "recorded inputs");
    resolved["scenario"] = recorded["scenario"];
    return resolved;
  } catch (const io::ConfigError&) {
    return recorded;
  }
}

void Scenario::remeasure(const std::string& run_dir, const nlohmann::json&, const RunOptions&, io::Manifest&) {
  throw std::runtime_error(run_dir + ": this scene keeps no snapshots to measure again");
}

void Scenario::measure_frames(const std::string& frames, double, const RunOptions&, io::Manifest&) {
  throw std::runtime_error(frames + ": this scene has no measurement of frames");
}

}  // namespace sfrdem::scenarios
