#pragma once
// The controller's parameters on disk: the mapping under "controller:".
#include <string>

#include "core/controller_params.hpp"

namespace scarab::config {

/// Reads a controller file (top level: controller:). Fields not given keep
/// their defaults. Throws ConfigError on any problem, naming file and key.
ControllerParams load_controller_params(const std::string& path);

/// Checks the cross-field rules of validate(); throws ConfigError naming
/// source and key.
void check_controller_params(const ControllerParams& params, const std::string& source);

/// The whole parameter set as a YAML document (top level: controller:).
std::string controller_params_to_yaml(const ControllerParams& params);

}  // namespace scarab::config
