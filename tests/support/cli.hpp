#pragma once
// Running the built `scarab` program from tests.
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "support/temp_dir.hpp"

namespace scarab::testing {

/// Exit status of a shell command (-1 if it did not exit normally).
inline int shell(const std::string& cmd) {
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

inline std::string scarab_path() { return std::string(SCARAB_BIN_DIR) + "/scarab"; }

struct CommandResult {
  int exit_code;
  std::string out;
  std::string err;
};

/// Runs `scarab ARGS` (no input, two minutes at most), capturing its output
/// in files under dir.
inline CommandResult run_scarab(const std::string& args, const std::filesystem::path& dir) {
  const auto out = dir / "stdout.txt", err = dir / "stderr.txt";
  const int code = shell("timeout 120 " + scarab_path() + " " + args + " >" + out.string() + " 2>" +
                         err.string() + " </dev/null");
  return {code, read_file(out), read_file(err)};
}

inline int count_lines(const std::string& text) {
  int n = 0;
  for (char c : text) n += c == '\n';
  return n;
}

}  // namespace scarab::testing
