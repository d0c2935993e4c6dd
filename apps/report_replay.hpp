#pragma once
// The one trial a report replays for its traces (gait diagram, roll/pitch,
// neural signals: the paper's Fig. 5C), shared by `scarab report` and
// `scarab paper`.
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "batch/sweep.hpp"

namespace scarab::app {

/// The id of the first successful trial in the experiment's order, else
/// the first trial that ran, else "".
std::string trial_to_replay(const experiments::Experiment& e, const std::vector<experiments::TrialRecord>& records);

/// Whether replay_trial draws the trial's figures itself (`scarab report`)
/// or leaves them to the report (`scarab paper`: scripts/scarab_report draws them
/// alongside its own).
enum class TrialFigures { Draw, LeaveToReport };

/// Runs trial `id` of the experiment again with its time series and writes
/// its outputs, and with TrialFigures::Draw its figures (plot_trial.py), to
/// trial_dir. Throws UsageError for an id the experiment does not have.
void replay_trial(const experiments::Experiment& e, const std::string& id, const std::string& trial_dir,
                  TrialFigures figures = TrialFigures::Draw);

/// `scarab report DIR`: summary.json, the replayed trial (`trial`, else
/// trial_to_replay's) and report/ (index.html, report.md, figures) of a
/// sweep's directory. Returns the replayed trial's id ("" if none ran).
/// Throws UsageError for a directory without experiment.yaml.
std::string write_report(const std::string& dir, const std::string& trial);

}  // namespace scarab::app
