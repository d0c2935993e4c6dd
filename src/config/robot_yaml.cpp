#include "config/robot_yaml.hpp"

#include <algorithm>

#include "config/builtin_files.hpp"
#include "config/yaml_io.hpp"

namespace scarab {

RobotDescription alpha_robot_description() {
  static const RobotDescription alpha = [] {
    RobotDescription r;
    config::read_robot_text(config::kAlphaRobotFile, "configs/robots/alpha.yaml (built in)", r);
    return r;
  }();
  return alpha;
}

}  // namespace scarab

namespace scarab::config {
namespace {

void check(const RobotDescription& robot, const std::string& source) {
  if (const std::string problem = validate(robot); !problem.empty()) {
    throw ConfigError(source + ": robot." + problem);
  }
}

void read_whole_or_over(const YAML::Node& document, const std::string& source, RobotDescription& robot) {
  const RobotDescription before = robot;
  read_section(document, source, "robot", robot, /*strict_top_level=*/true);
  // The legs themselves first: a leg's joints are keyed by its valid name.
  if (const std::string problem = validate_legs(robot); !problem.empty()) {
    throw ConfigError(source + ": robot." + problem);
  }
  check_new_legs_have_joints(document["robot"], robot, before, source);
  check(robot, source);
}

}  // namespace

void check_new_legs_have_joints(const YAML::Node& robot_node, const RobotDescription& robot,
                                const RobotDescription& before, const std::string& source) {
  const YAML::Node joints = robot_node ? robot_node["joints"] : YAML::Node();
  for (const LegSpec& leg : robot.legs) {
    const bool known = std::any_of(before.legs.begin(), before.legs.end(),
                                   [&](const LegSpec& b) { return b.name == leg.name; });
    if (known) continue;
    for (Joint joint : kAllJoints) {
      const std::string joint_name(name(joint));
      // Its ID at least: a servo without one would be a default servo.
      if (!joints || !joints[leg.name] || !joints[leg.name][joint_name] || !joints[leg.name][joint_name]["id"]) {
        throw ConfigError(source + ": robot.joints." + leg.name + "." + joint_name +
                          ": missing (each leg in legs: lists its BC, CF and FT servos, with their ids, under joints:)");
      }
    }
  }
}

void read_robot_text(const std::string& text, const std::string& source, RobotDescription& robot) {
  read_whole_or_over(parse_yaml(text, source), source, robot);
}

RobotDescription load_robot_file(const std::string& path) {
  RobotDescription robot;
  read_whole_or_over(load_yaml_file(path), path, robot);
  return robot;
}

RobotDescription load_robot_description(const std::string& path, const RobotDescription& base) {
  RobotDescription robot = base;
  read_whole_or_over(load_yaml_file(path), path, robot);
  return robot;
}

std::string robot_description_to_yaml(const RobotDescription& robot) {
  YAML::Emitter out;
  out.SetDoublePrecision(17);
  out << YAML::BeginMap;
  write_section(out, "robot", robot);
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

}  // namespace scarab::config
