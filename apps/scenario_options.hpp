#pragma once
// The options that choose a scenario, shared by `scarab run` and `scarab view`.
#include <CLI/CLI.hpp>

#include <optional>
#include <string>
#include <vector>

#include "trial/scenario.hpp"

namespace scarab::app {

struct ScenarioOptions {
  std::string scenario_file;
  std::string robot_file;
  std::string task, ball, terrain, legs, controller;
  std::optional<long> seed;
  std::vector<std::string> overrides;
};

void add_scenario_options(CLI::App* cmd, ScenarioOptions& o);

/// The scenario file (or the default), the robot file, the task's preset
/// (--task), then the condition options, the seed and the --set
/// assignments in order. Throws UsageError or ConfigError.
experiments::Scenario resolve_scenario(const ScenarioOptions& o);

}  // namespace scarab::app
