#pragma once
// Running the project's matplotlib scripts (scripts/*.py) with Debian's
// /usr/bin/python3, which has python3-matplotlib (a python3 that a version
// manager may put first on PATH does not).
#include <string>
#include <vector>

namespace scarab::app {

/// Runs scripts/<script> with the arguments; throws UsageError on failure.
void run_python_script(const std::string& script, const std::vector<std::string>& args);

}  // namespace scarab::app
