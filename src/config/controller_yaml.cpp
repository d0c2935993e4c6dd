#include "config/controller_yaml.hpp"

#include "config/yaml_io.hpp"

namespace scarab::config {

ControllerParams load_controller_params(const std::string& path) {
  ControllerParams params;
  read_section(load_yaml_file(path), path, "controller", params, /*strict_top_level=*/true);
  check_controller_params(params, path);
  return params;
}

void check_controller_params(const ControllerParams& params, const std::string& source) {
  if (const std::string problem = validate(params); !problem.empty()) {
    throw ConfigError(source + ": controller." + problem);
  }
}

std::string controller_params_to_yaml(const ControllerParams& params) {
  YAML::Emitter out;
  out.SetDoublePrecision(17);
  out << YAML::BeginMap;
  write_section(out, "controller", params);
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

}  // namespace scarab::config
