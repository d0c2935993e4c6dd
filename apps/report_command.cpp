// `scarab report SWEEP_DIR`: figures, report.md and a self-contained
// index.html that set the sweep's numbers beside the paper's. One trial
// (--trial ID, default the first success) is replayed with its time series
// for the gait diagram and the roll/pitch traces.
#include <memory>
#include <string>

#include "apps/commands.hpp"
#include "apps/report_replay.hpp"

namespace scarab::app {
namespace {

struct ReportOptions {
  std::string dir;
  std::string trial;
};

int run_report(const ReportOptions& o) {
  const std::string chosen = write_report(o.dir, o.trial);
  std::printf("report written to %s/report/ (index.html, report.md, figures)%s\n", o.dir.c_str(),
              chosen.empty() ? "" : (", replayed trial " + chosen).c_str());
  return 0;
}

}  // namespace

Command add_report_command(CLI::App& app) {
  auto o = std::make_shared<ReportOptions>();
  CLI::App* cmd = app.add_subcommand("report", "Figures and a report of a sweep beside the paper's numbers");
  cmd->add_option("dir", o->dir, "Directory written by `scarab sweep`")->required();
  cmd->add_option("--trial", o->trial, "Trial to replay for the gait diagram, e.g. 'soft/flat/FL/LCPG+ROC#1'");
  return {cmd, [o] { return run_report(*o); }};
}

}  // namespace scarab::app
