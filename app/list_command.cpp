// sfrdem list, and sfrdem schema NAME: what scenarios exist and every key they take.
#include "app/command.hpp"
#include "io/config_error.hpp"
#include "scenarios/scenario.hpp"

#include <iostream>

namespace sfrdem::app {
namespace {

const CommandRegistration list_registration{"list", [](CLI::App& program) {
  auto* list = program.add_subcommand("list", "list the scenarios with one line each");
  list->callback([] {
    for (const auto* type : scenarios::ScenarioRegistry::all()) std::cout << type->name << "  " << type->description << "\n";
  });
}};

const CommandRegistration schema_registration{"schema", [](CLI::App& program) {
  auto name = std::make_shared<std::string>();
  auto* schema = program.add_subcommand("schema", "print every key of a scenario: default, unit, range, documentation");
  schema->add_option("name", *name, "scenario name (see sfrdem list)")->required();
  schema->callback([name] {
    const auto* type = scenarios::ScenarioRegistry::find(*name);
    if (!type) {
      std::string known;
      for (const auto* t : scenarios::ScenarioRegistry::all()) known += (known.empty() ? "" : ", ") + t->name;
      throw io::ConfigError("", "scenario", "unknown scenario '" + *name + "' (known: " + known + ")");
    }
    std::cout << "scenario \"" << type->name << "\": " << type->description << "\n\n"
              << "scenario  (string)  required\n    \"" << type->name << "\"\n"
              << type->schema().describe();
  });
}};

}  // namespace
}  // namespace sfrdem::app
