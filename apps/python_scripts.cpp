#include "apps/python_scripts.hpp"

#include <sys/wait.h>

#include <cstdlib>

#include "apps/commands.hpp"
#include "sim/shell.hpp"

namespace scarab::app {
void run_python_script(const std::string& script, const std::vector<std::string>& args) {
  std::string cmd = "/usr/bin/python3 " + sim::shell_quote(std::string(SCARAB_SCRIPTS_DIR) + "/" + script);
  for (const auto& a : args) cmd += " " + sim::shell_quote(a);
  const int status = std::system(cmd.c_str());
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    throw UsageError(script + " failed (see the message above)");
  }
}

}  // namespace scarab::app
