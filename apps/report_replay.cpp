#include "apps/report_replay.hpp"

#include <filesystem>
#include <set>

#include "apps/commands.hpp"
#include "apps/python_scripts.hpp"
#include "config/yaml_io.hpp"
#include "trial/results.hpp"

namespace scarab::app {

std::string trial_to_replay(const experiments::Experiment& e, const std::vector<experiments::TrialRecord>& records) {
  std::set<std::string> ran, succeeded;
  for (const auto& r : records) {
    ran.insert(r.id);
    if (r.result.success) succeeded.insert(r.id);
  }
  std::string first_ran;
  for (const auto& key : experiments::all_trials(e)) {
    const std::string id = experiments::trial_id(e, key);
    if (succeeded.count(id)) return id;
    if (first_ran.empty() && ran.count(id)) first_ran = id;
  }
  return first_ran;
}

void replay_trial(const experiments::Experiment& e, const std::string& id, const std::string& trial_dir,
                  TrialFigures figures) {
  for (const auto& key : experiments::all_trials(e)) {
    if (experiments::trial_id(e, key) != id) continue;
    const auto outcome = experiments::run_trial(experiments::scenario_for(e, key));
    experiments::write_trial_outputs(trial_dir, outcome, 0.0);
    if (figures == TrialFigures::Draw) run_python_script("plot_trial.py", {trial_dir, trial_dir, "png,svg"});
    return;
  }
  throw UsageError("--trial: no trial '" + id + "' in this experiment (ids look like soft/flat/FL/LCPG+ROC#1)");
}

std::string write_report(const std::string& dir, const std::string& trial) {
  const std::string exp_path = dir + "/experiment.yaml";
  if (!std::filesystem::is_regular_file(exp_path)) {
    throw UsageError(dir + ": no experiment.yaml here (a directory written by `scarab sweep`)");
  }
  const experiments::Experiment e =
      experiments::experiment_from_yaml(config::read_text_file(exp_path, "the sweep's experiment.yaml"), exp_path);
  experiments::write_summary(e, dir);

  // The trial to replay: the one asked for, else the first success.
  const auto contents = experiments::TrialLog(dir + "/trials.jsonl").read();
  const std::string chosen = trial.empty() ? trial_to_replay(e, contents.records) : trial;
  std::string trial_dir;
  if (!chosen.empty()) {
    trial_dir = dir + "/report/trial";
    replay_trial(e, chosen, trial_dir);
  }
  std::vector<std::string> args = {"--claims", std::string(SCARAB_CONFIGS_DIR) + "/paper/claims.yaml", dir};
  if (!trial_dir.empty()) args.push_back(trial_dir);
  run_python_script("report.py", args);
  return chosen;
}

}  // namespace scarab::app
