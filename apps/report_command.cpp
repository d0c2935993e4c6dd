// `scarab report SWEEP_DIR`: figures, report.md and a self-contained
// index.html that set the sweep's numbers beside the paper's. One trial
// (--trial ID, default the first success) is replayed with its time series
// for the gait diagram and the roll/pitch traces.
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>

#include "apps/commands.hpp"
#include "apps/python_scripts.hpp"
#include "apps/report_replay.hpp"
#include "trial/results.hpp"
#include "batch/sweep.hpp"

namespace scarab::app {
namespace {

struct ReportOptions {
  std::string dir;
  std::string trial;
};

int run_report(const ReportOptions& o) {
  const std::string exp_path = o.dir + "/experiment.yaml";
  std::ifstream in(exp_path);
  if (!in) throw UsageError(o.dir + ": no experiment.yaml here (a directory written by `scarab sweep`)");
  std::stringstream text;
  text << in.rdbuf();
  const experiments::Experiment e = experiments::experiment_from_yaml(text.str(), exp_path);
  experiments::write_summary(e, o.dir);

  // The trial to replay: the one asked for, else the first success.
  const auto contents = experiments::TrialLog(o.dir + "/trials.jsonl").read();
  const std::string chosen = o.trial.empty() ? trial_to_replay(e, contents.records) : o.trial;
  std::string trial_dir;
  if (!chosen.empty()) {
    trial_dir = o.dir + "/report/trial";
    replay_trial(e, chosen, trial_dir);
  }
  std::vector<std::string> args = {"--claims", std::string(SCARAB_CONFIGS_DIR) + "/paper/claims.yaml", o.dir};
  if (!trial_dir.empty()) args.push_back(trial_dir);
  run_python_script("report.py", args);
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
