#pragma once
// Robot files on disk: the mapping under "robot:" of configs/robots/*.yaml
// (core/robot_description.hpp). ALPHA's, configs/robots/alpha.yaml, is
// compiled into the program as the default robot, so that no robot lives
// in C++ defaults and the build reads no file at run time.
#include <yaml-cpp/yaml.h>

#include <string>

#include "core/robot_description.hpp"

namespace scarab {

/// The robot of configs/robots/alpha.yaml as committed (compiled in).
RobotDescription alpha_robot_description();

}  // namespace scarab

namespace scarab::config {

/// Reads a whole robot file (nothing of the default robot is kept); throws
/// ConfigError naming the file and key (unknown keys, ranges, validate()).
RobotDescription load_robot_file(const std::string& path);

/// Reads a robot file over `base` (a file that changes some fields of a
/// robot, e.g. the servo wiring of a robot built like ALPHA); throws as
/// load_robot_file.
RobotDescription load_robot_description(const std::string& path, const RobotDescription& base);

/// Reads robot-file text (`source` names it in messages) onto `robot`.
void read_robot_text(const std::string& text, const std::string& source, RobotDescription& robot);

/// Each leg a document's robot section (`robot_node`, the mapping under
/// robot:) adds to `before` names its BC, CF and FT servos with their IDs
/// under joints: (else it would run on default servos, and validate() could
/// say only that their IDs repeat); throws ConfigError naming `source`.
void check_new_legs_have_joints(const YAML::Node& robot_node, const RobotDescription& robot,
                                const RobotDescription& before, const std::string& source);

/// The description as a YAML document (top level: robot:).
std::string robot_description_to_yaml(const RobotDescription& robot);

}  // namespace scarab::config
