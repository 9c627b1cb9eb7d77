#pragma once
// Sub-commands of `sfrdem` register themselves: each app/*_command.cpp holds one static
// CommandRegistration, so main.cpp never lists them.
#include <CLI/CLI.hpp>

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace sfrdem::app {

struct Command {
  std::string name;
  // Adds the sub-command (its options and its callback) to the program.
  std::function<void(CLI::App& program)> add_to;
};

std::vector<Command>& registered_commands();

struct CommandRegistration {
  CommandRegistration(std::string name, std::function<void(CLI::App&)> add_to) {
    registered_commands().push_back({std::move(name), std::move(add_to)});
  }
};

// This very program, for commands that run their cases as `sfrdem run` subprocesses.
inline std::string this_program() {
  std::error_code error;
  const auto self = std::filesystem::read_symlink("/proc/self/exe", error);
  return error ? std::string("sfrdem") : self.string();
}

}  // namespace sfrdem::app
