#include "config/task_files.hpp"

#include "config/builtin_files.hpp"

namespace scarab::config {

const char* builtin_task_file(std::string_view name) {
  if (name == "rolling") return kRollingTaskFile;
  if (name == "walking") return kWalkingTaskFile;
  return nullptr;
}

}  // namespace scarab::config
