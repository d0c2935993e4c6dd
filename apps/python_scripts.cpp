#include "apps/python_scripts.hpp"

#include <sys/wait.h>

#include <cstdlib>

#include "apps/commands.hpp"

namespace scarab::app {
namespace {
std::string quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}
}  // namespace

void run_python_script(const std::string& script, const std::vector<std::string>& args) {
  std::string cmd = "/usr/bin/python3 " + quote(std::string(SCARAB_SCRIPTS_DIR) + "/" + script);
  for (const auto& a : args) cmd += " " + quote(a);
  const int status = std::system(cmd.c_str());
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    throw UsageError(script + " failed (see the message above)");
  }
}

}  // namespace scarab::app
