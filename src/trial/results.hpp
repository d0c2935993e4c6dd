#pragma once
// Writing a trial's outputs: result.json, config.yaml, timeseries.csv.
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "trial/trial.hpp"

namespace scarab::experiments {

/// result.json's content. Everything but wall_time_s (added by the caller)
/// depends only on the scenario.
nlohmann::json result_to_json(const TrialOutcome& outcome);

/// timeseries.csv: one row per control step, the columns of timeseries_table.
void write_timeseries_csv(const std::string& path, const TrialOutcome& outcome);

/// What a column holds: a number, a foot's contact (its sim::FootContact
/// code; timeseries.csv writes its name), a 0/1 flag.
enum class TimeSeriesKind { Number, Contact, Flag };
/// The time series as one row-major table of doubles: the columns of
/// timeseries.csv, in its order, for the robot's legs (the one definition
/// the CSV writer and the Python module share).
struct TimeSeriesTable {
  std::vector<std::string> columns;
  std::vector<TimeSeriesKind> kinds;
  std::vector<double> values;  // samples x columns
};
TimeSeriesTable timeseries_table(const TrialOutcome& outcome);

/// Writes result.json, config.yaml and timeseries.csv into dir (created).
/// Throws std::runtime_error naming the path that cannot be written.
void write_trial_outputs(const std::string& dir, const TrialOutcome& outcome, double wall_time_s);
/// As above, with more top-level entries in result.json (a hardware run's
/// loop timing and bus counts under "hardware").
void write_trial_outputs(const std::string& dir, const TrialOutcome& outcome, double wall_time_s,
                         const nlohmann::json& extra);

/// A few human lines: outcome, distance, speed, ROC activity.
std::string trial_summary(const TrialOutcome& outcome);

/// Writes j (indented) to path through a temporary file and a rename, so a
/// reader never sees half a file. Throws std::runtime_error if it cannot.
void write_json_file(const std::string& path, const nlohmann::json& j);
/// Writes text to path whole or not at all: to a temporary file of this
/// process beside it, checked, then renamed over path (a full disk, or two
/// processes writing one directory, never leave a half-written file).
/// Throws std::runtime_error naming the path.
void write_file_atomically(const std::string& path, const std::string& text);

}  // namespace scarab::experiments
