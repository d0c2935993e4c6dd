#include "config/robot_yaml.hpp"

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

}  // namespace

void read_robot_text(const std::string& text, const std::string& source, RobotDescription& robot) {
  YAML::Node document;
  try {
    document = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw ConfigError(source + ":" + std::to_string(e.mark.line + 1) + ":" + std::to_string(e.mark.column + 1) +
                      ": malformed YAML: " + e.msg);
  }
  read_section(document, source, "robot", robot, /*strict_top_level=*/true);
  check(robot, source);
}

RobotDescription load_robot_file(const std::string& path) {
  RobotDescription robot;
  read_section(load_yaml_file(path), path, "robot", robot, /*strict_top_level=*/true);
  check(robot, path);
  return robot;
}

RobotDescription load_robot_description(const std::string& path, const RobotDescription& base) {
  RobotDescription robot = base;
  read_section(load_yaml_file(path), path, "robot", robot, /*strict_top_level=*/true);
  check(robot, path);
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
