#include "apps/scenario_options.hpp"

#include <optional>

#include "apps/commands.hpp"

namespace scarab::app {
namespace {

template <std::size_t N>
std::string joined(const std::array<std::string_view, N>& names) {
  std::string s;
  for (auto n : names) s += (s.empty() ? "" : "|") + std::string(n);
  return s;
}

template <class Enum, std::size_t N>
Enum parse_choice(const std::string& option, const std::string& value,
                  const std::array<std::string_view, N>& names) {
  for (std::size_t k = 0; k < N; ++k) {
    if (names[k] == value) return static_cast<Enum>(k);
  }
  throw UsageError(option + ": unknown value '" + value + "' (allowed: " + joined(names) + ")");
}

}  // namespace

void add_scenario_options(CLI::App* cmd, ScenarioOptions& o) {
  cmd->add_option("--scenario", o.scenario_file, "Scenario YAML (e.g. a trial's config.yaml to replay it)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--robot", o.robot_file, "Robot file (default: ALPHA's, configs/robots/alpha.yaml, built in)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--task", o.task,
                  "rolling | walking: the task's preset (configs/tasks/NAME.yaml: its controller, object, body pose)");
  cmd->add_option("--ball", o.ball, "soft | rigid");
  cmd->add_option("--terrain", o.terrain, "flat | uneven | wall");
  cmd->add_option("--legs", o.legs, "NL | FL | FL+SM");
  cmd->add_option("--controller", o.controller, "lcpg | lcpg+roc | lcpg+roll | lcpg+pitch");
  cmd->add_option("--seed", o.seed, "Seed of the trial's randomness")->check(CLI::Range(0L, experiments::kMaxSeed));
  cmd->add_option("--set", o.overrides,
                  "KEY=VALUE for any scenario or controller field, e.g. trial.time_limit_s=20 "
                  "(repeatable)");
}

experiments::Scenario resolve_scenario(const ScenarioOptions& o) {
  // The task's preset first, then the scenario file over it (a file that
  // names another task is refused), then the robot file.
  experiments::Scenario s = experiments::default_scenario();
  std::optional<experiments::TaskKind> task;
  if (!o.task.empty()) {
    task = parse_choice<experiments::TaskKind>("--task", o.task, config::kTaskNames);
    experiments::set_task(s, *task);
  }
  if (!o.scenario_file.empty()) experiments::read_scenario_file(s, o.scenario_file);
  if (task && s.task != *task) {
    throw UsageError("--task " + o.task + ": the scenario file " + o.scenario_file + " names task " +
                     std::string(config::kTaskNames[static_cast<std::size_t>(s.task)]));
  }
  if (!o.robot_file.empty()) experiments::set_robot_file(s, o.robot_file);
  if (!o.ball.empty()) experiments::set_ball(s, parse_choice<sim::BallKind>("--ball", o.ball, sim::kBallKindNames));
  if (!o.terrain.empty()) {
    s.world.terrain_kind = parse_choice<sim::TerrainKind>("--terrain", o.terrain, sim::kTerrainKindNames);
  }
  if (!o.legs.empty()) s.world.leg_setup = parse_choice<sim::LegSetup>("--legs", o.legs, sim::kLegSetupNames);
  if (!o.controller.empty()) {
    s.controller.variant = parse_choice<ControllerVariant>("--controller", o.controller, kControllerVariantNames);
  }
  if (o.seed) s.seed = *o.seed;
  for (const std::string& assignment : o.overrides) experiments::apply_override(s, assignment);
  experiments::check_scenario(s, "command line");
  return s;
}

}  // namespace scarab::app
