// `scarab plot RUN_DIR`: the figures of one trial (gait diagram, neural
// traces, orientation and ROC, ball distance), drawn by matplotlib.
#include <filesystem>
#include <memory>
#include <string>

#include "apps/commands.hpp"
#include "apps/python_scripts.hpp"

namespace scarab::app {
namespace {

struct PlotOptions {
  std::string run_dir;
  std::string out_dir;
  std::string formats = "png";
};

int run_plot(const PlotOptions& o) {
  if (!std::filesystem::exists(o.run_dir + "/timeseries.csv")) {
    throw UsageError(o.run_dir + ": no timeseries.csv here (a directory written by `scarab run`)");
  }
  const std::string out = o.out_dir.empty() ? o.run_dir : o.out_dir;
  run_python_script("plot_trial.py", {o.run_dir, out, o.formats});
  std::printf("figures written to %s: gait, neural, orientation, distance (%s)\n", out.c_str(),
              o.formats.c_str());
  return 0;
}

}  // namespace

Command add_plot_command(CLI::App& app) {
  auto o = std::make_shared<PlotOptions>();
  CLI::App* cmd = app.add_subcommand("plot", "Draw the figures of one trial (PNG)");
  cmd->add_option("run_dir", o->run_dir, "Directory written by `scarab run`")->required();
  cmd->add_option("--out", o->out_dir, "Directory for the figures (default: RUN_DIR)");
  cmd->add_option("--formats", o->formats, "Comma-separated: png, svg")
      ->check(CLI::IsMember({"png", "svg", "png,svg", "svg,png"}));
  return {cmd, [o] { return run_plot(*o); }};
}

}  // namespace scarab::app
