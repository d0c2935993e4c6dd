#include "trial/scenario.hpp"

#include <filesystem>

#include <cmath>
#include <cstdlib>
#include <sstream>

#include "core/controller.hpp"

#include "config/controller_yaml.hpp"
#include "config/robot_yaml.hpp"
#include "config/yaml_io.hpp"
#include "sim/model_builder.hpp"

namespace scarab::experiments {

using config::ConfigError;

Scenario default_scenario() {
  Scenario s;
  set_ball(s, sim::BallKind::Soft);
  return s;
}

void set_ball(Scenario& s, sim::BallKind kind) {
  s.world.ball_kind = kind;
  s.world.ball = sim::ball_preset(kind);
}

namespace {

/// A task's built-in file as a YAML document, and its name for messages.
YAML::Node task_document(TaskKind kind, std::string& source) {
  const std::string name(config::kTaskNames[static_cast<std::size_t>(kind)]);
  source = "configs/tasks/" + name + ".yaml (built in)";
  return YAML::Load(config::builtin_task_file(name));
}

}  // namespace

void set_task(Scenario& s, TaskKind kind) {
  s.task = kind;
  s.controller = ControllerParams{};
  s.world.object = sim::ObjectKind::Ball;
  const RobotDescription file_robot =
      s.robot_file.empty() ? alpha_robot_description() : config::load_robot_file(s.robot_file);
  for (std::size_t k = 0; k < kBodyJointCount; ++k) s.robot.body[k].hold_rad = file_robot.body[k].hold_rad;
  std::string source;
  const YAML::Node task = task_document(kind, source);
  config::read_document(task, source, s);
}

void set_robot_file(Scenario& s, const std::string& path) {
  s.robot = path.empty() ? alpha_robot_description() : config::load_robot_file(path);
  // Absolute, so that a trial's config.yaml replays from any directory.
  s.robot_file = path.empty() ? path : std::filesystem::absolute(path).lexically_normal().string();
  // The task's own robot values (walking: its body pose) stay the task's.
  std::string source;
  const YAML::Node task = task_document(s.task, source);
  if (task["robot"]) {
    YAML::Node robot_only(YAML::NodeType::Map);
    robot_only["robot"] = task["robot"];
    config::read_document(robot_only, source, s);
  }
}

namespace {

/// Reads a document into s. A robot file named in it (robot_file) first
/// sets the robot, a task named in it (task) that task's preset, a ball
/// named in it (world.ball) that ball's, so that the document's own values
/// then override them.
void read_with_presets(const YAML::Node& doc, const std::string& source, Scenario& s) {
  if (doc.IsMap() && doc["robot_file"] && doc["robot_file"].IsScalar()) {
    // A relative path is the scenario file's neighbour, not the working
    // directory's.
    std::filesystem::path file = doc["robot_file"].Scalar();
    if (!file.empty() && file.is_relative()) file = std::filesystem::path(source).parent_path() / file;
    set_robot_file(s, file.string());
  }
  if (doc.IsMap() && doc["task"]) {
    Scenario probe;
    config::YamlReader reader(doc, source, "");
    reader.choice("task", probe.task, config::kTaskNames);
    set_task(s, probe.task);
  }
  if (doc.IsMap() && doc["world"] && doc["world"].IsMap() && doc["world"]["ball"]) {
    sim::WorldParams probe;
    config::YamlReader reader(doc["world"], source, "world");
    reader.choice("ball", probe.ball_kind, sim::kBallKindNames);
    set_ball(s, probe.ball_kind);
  }
  const RobotDescription robot_before = s.robot;
  // The field list reads robot_file's text as written; the absolute path
  // set above is what a config.yaml must carry to replay from anywhere.
  const std::string resolved_robot_file = s.robot_file;
  config::read_document(doc, source, s);
  s.robot_file = resolved_robot_file;
  if (doc.IsMap() && doc["robot"]) {
    // The legs themselves first (their joints are keyed by their names).
    if (const std::string problem = validate_legs(s.robot); !problem.empty()) {
      throw config::ConfigError(source + ": robot." + problem);
    }
    config::check_new_legs_have_joints(doc["robot"], s.robot, robot_before, source);
  }
}

}  // namespace

Scenario load_scenario(const std::string& path) {
  Scenario s = default_scenario();
  read_scenario_file(s, path);
  return s;
}

void read_scenario_file(Scenario& s, const std::string& path) {
  read_with_presets(config::load_yaml_file(path), path, s);
  check_scenario(s, path);
}

Scenario scenario_from_yaml(const std::string& text, const std::string& source) {
  const YAML::Node doc = config::parse_yaml(text, source);
  Scenario s = default_scenario();
  read_with_presets(doc, source, s);
  check_scenario(s, source);
  return s;
}

namespace {

/// "KEY=*F": the field's current value times F, as text (for sensitivity
/// sweeps and faults relative to the defaults: world.friction.rubber.laminate=*0.7).
std::string scaled_value(const Scenario& s, const std::vector<std::string>& path, const std::string& factor_text,
                         const std::string& source) {
  char* end = nullptr;
  const double factor = std::strtod(factor_text.c_str(), &end);
  if (factor_text.empty() || *end != '\0' || !std::isfinite(factor)) {
    throw ConfigError(source + ": expected KEY=*FACTOR with a finite number, e.g. trial.imu_noise_deg=*2");
  }
  YAML::Node node = YAML::Load(scenario_to_yaml(s));
  for (const std::string& part : path) {
    if (!node.IsMap() || !node[part]) throw ConfigError(source + ": unknown key '" + part + "'");
    node.reset(node[part]);  // rebind (operator= would overwrite the tree)
  }
  double current = 0.0;
  try {
    current = node.as<double>();
  } catch (const YAML::Exception&) {
    throw ConfigError(source + ": '*' scales a number, and this field is not one");
  }
  std::ostringstream text;
  text.precision(17);
  text << current * factor;
  return text.str();
}

}  // namespace

void apply_override(Scenario& s, const std::string& assignment) {
  const std::string source = "--set " + assignment;
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw ConfigError(source + ": expected KEY=VALUE, e.g. trial.time_limit_s=20");
  }
  const std::string key = assignment.substr(0, eq);
  std::string value = assignment.substr(eq + 1);
  std::vector<std::string> parts;
  for (std::size_t start = 0;;) {
    const auto dot = key.find('.', start);
    parts.push_back(key.substr(start, dot - start));
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  if (key == "robot_file") {
    // A path on the command line: relative to the working directory, as
    // --robot's (not to a file).
    set_robot_file(s, value);
    check_scenario(s, source);
    return;
  }
  if (!value.empty() && value[0] == '*') value = scaled_value(s, parts, value.substr(1), source);
  YAML::Node leaf;
  try {
    leaf = YAML::Load(value);
  } catch (const YAML::Exception&) {
    leaf = YAML::Node(value);
  }
  // Build {a: {b: {c: value}}} and read it like a file.
  YAML::Node node = leaf;
  for (auto it = parts.rbegin(); it != parts.rend(); ++it) {
    YAML::Node parent(YAML::NodeType::Map);
    parent[*it] = node;
    node = parent;
  }
  read_with_presets(node, source, s);
  check_scenario(s, source);
}

std::optional<std::size_t> faulty_servo_index(const FaultParams& f, const RobotDescription& robot) {
  for (std::size_t k = 0; k < robot.leg_joint_count(); ++k) {
    if (leg_joint_label(robot, k) == f.servo) return k;
  }
  return std::nullopt;
}

StepWindow push_window_steps(const FaultParams& f, double control_rate_hz) {
  return {std::lround(f.push_time_s * control_rate_hz),
          std::lround((f.push_time_s + f.push_duration_s) * control_rate_hz)};
}

void check_scenario(const Scenario& s, const std::string& source) {
  config::check_controller_params(s.controller, source);
  // Walking has no object; rolling rolls the ball or the cylinder.
  const bool walking = s.task == TaskKind::Walking;
  if (walking != (s.world.object == sim::ObjectKind::None)) {
    throw ConfigError(source + ": world.object: " +
                      std::string(sim::kObjectKindNames[static_cast<std::size_t>(s.world.object)]) + " does not suit task " +
                      std::string(config::kTaskNames[static_cast<std::size_t>(s.task)]) + " (allowed: " +
                      (walking ? "none" : "ball, cylinder") + ")");
  }
  if (const std::string problem = validate(s.robot); !problem.empty()) {
    throw ConfigError(source + ": robot." + problem);
  }
  if (!walking) {
    // Rolling stands the front legs on the ground and the others on the object.
    bool front = false, on_object = false;
    for (const LegSpec& leg : s.robot.legs) (leg.role == LegGroup::Front ? front : on_object) = true;
    if (!front || !on_object) {
      throw ConfigError(source + ": robot.legs: rolling needs a front leg (on the ground) and a middle or hind leg "
                        "(on the object); " + s.robot.name + " has " + (front ? "no middle or hind leg" : "no front leg"));
    }
  }
  if (const std::string problem = posture_problem(s.controller, leg_layout(s.robot)); !problem.empty()) {
    throw ConfigError(source + ": " + problem);
  }
  const double parts = bodies_mass_kg(s.robot) + sim::leg_setup_mass_kg(s.world, s.robot);
  if (sim::missing_mass_kg(s.world, s.robot) <= 0.0) {
    throw ConfigError(source + ": robot.total_mass_kg: " + std::to_string(s.robot.total_mass_kg) +
                      " kg leaves no missing mass (the bodies and the leg setup's feet weigh " +
                      std::to_string(parts) + " kg; allowed: above that)");
  }
  // A dropout as long as its period would never let a reading through.
  const long period_steps = std::lround(s.trial.faults.imu_dropout_period_s * s.controller.control_rate_hz);
  if (s.trial.faults.imu_dropout_steps > 0 && s.trial.faults.imu_dropout_steps >= period_steps) {
    throw ConfigError(source + ": trial.faults.imu_dropout_steps: " + std::to_string(s.trial.faults.imu_dropout_steps) +
                      " must be below the period's " + std::to_string(period_steps) +
                      " control steps (trial.faults.imu_dropout_period_s x controller.control_rate_hz; a longer "
                      "period allows longer dropouts)");
  }
  // A push whose window rounds to no control step would silently be none.
  const StepWindow push = push_window_steps(s.trial.faults, s.controller.control_rate_hz);
  if (s.trial.faults.push_force_n != 0.0 && push.end <= push.first) {
    throw ConfigError(source + ": trial.faults.push_duration_s: " + std::to_string(s.trial.faults.push_duration_s) +
                      " s from trial.faults.push_time_s covers no control step (both edges round to the same "
                      "step of " + std::to_string(1.0 / s.controller.control_rate_hz) +
                      " s; allowed: a window that spans one)");
  }
  if (!s.trial.faults.servo.empty() && !faulty_servo_index(s.trial.faults, s.robot)) {
    throw ConfigError(source + ": trial.faults.servo: unknown joint '" + s.trial.faults.servo +
                      "' (allowed: empty, or <leg>.BC, .CF, .FT of the robot's legs)");
  }
  if (s.world.ball.contact_timeconst_s < 2.0 * s.world.timestep_s) {
    throw ConfigError(source + ": world.ball_params.contact_timeconst_s: must be at least twice "
                      "world.timestep_s (" + std::to_string(2.0 * s.world.timestep_s) + " s)");
  }
}

std::string scenario_to_yaml(const Scenario& s) { return config::write_document(s); }

}  // namespace scarab::experiments
