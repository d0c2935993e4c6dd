#pragma once
// The tasks as data: configs/tasks/<name>.yaml, scenario fragments compiled
// into the program (the task, its object, the robot's body pose, the
// controller the authors run it with, the trial's settings).
#include <array>
#include <string_view>

namespace scarab::config {

inline constexpr std::array<std::string_view, 2> kTaskNames = {"rolling", "walking"};

/// The built-in task file's text by its name (kTaskNames); nullptr for
/// another name.
const char* builtin_task_file(std::string_view name);

}  // namespace scarab::config
