#pragma once
// Experiments: a matrix of conditions x seeds, run in parallel (threads,
// MPI ranks, batch shards), with results appended whole to a JSON-lines file
// so that an interrupted sweep resumes without losing or repeating trials.
#include <nlohmann/json.hpp>

#include <atomic>
#include <functional>
#include <string>
#include <vector>

#include "trial/record.hpp"
#include "trial/scenario.hpp"
#include "trial/trial.hpp"

namespace scarab::experiments {

/// Trials per condition an experiment may ask for.
inline constexpr int kMaxTrialsPerCondition = 100000;
/// Threads a sweep may run on.
inline constexpr int kMaxSweepJobs = 1024;

/// Trials first_seed .. first_seed + trials - 1 within 1..kMaxTrialsPerCondition
/// trials and seeds 0..kMaxSeed; throws config::ConfigError naming `source`.
void check_trial_seeds(int trials, long first_seed, const std::string& source);

struct ExperimentCondition {
  std::string name;                    // e.g. "soft/flat/FL/LCPG+ROC"
  std::vector<std::string> overrides;  // "KEY=VALUE", applied in order
  /// A whole scenario (config.yaml's text) the overrides start from; empty:
  /// the defaults. The Python module's sweeps of scenarios use it.
  std::string scenario_yaml;
  /// The fingerprint of the condition's resolved scenario when its
  /// experiment.yaml was written (resolved_fingerprint), read back on resume;
  /// empty in a file written before 2026-12-18 (then nothing is compared).
  std::string resolved;
};

/// A fingerprint (FNV-1a, 64 bits, in hex) of condition c's scenario as it
/// resolves now, at the experiment's first seed: every value a trial reads
/// (the compiled-in defaults, the robot file's contents, the overrides). A
/// resume whose fingerprint differs from the one its experiment.yaml holds
/// would mix trials of two models, and is refused. What the values do not
/// describe (a change in the code itself) it cannot see.
struct Experiment;
std::string resolved_fingerprint(const Experiment& e, std::size_t condition);

/// Whether two experiments plan the same trials of the same conditions (the
/// same name, trials, first seed, settings and conditions; their
/// fingerprints equal where both have one): shards of one experiment.
bool same_plan(const Experiment& a, const Experiment& b);

struct Experiment {
  std::string name;
  int trials = 5;
  long first_seed = 1;
  std::vector<std::string> base;  // applied to every condition first
  std::vector<ExperimentCondition> conditions;
};

/// Reads an experiment file (see configs/experiments/figure2.yaml): the
/// conditions are the cartesian product of the factors' levels. Every
/// condition's scenario is resolved once here, so a bad key fails at once.
/// Throws config::ConfigError naming the file and key.
Experiment load_experiment(const std::string& path);

/// An experiment whose conditions are whole scenarios (their own seeds are
/// replaced by first_seed..., and not kept: scenarios that differ only in
/// their seed are the same condition, so a sweep of them resumes): one condition per scenario, named by `names`
/// (default "scenario-1", ...). Throws config::ConfigError on a repeated
/// name, an empty list or a count outside its range.
Experiment experiment_of_scenarios(const std::vector<Scenario>& scenarios, const std::vector<std::string>& names,
                                   int trials, long first_seed, const std::string& name);

/// The resolved experiment as YAML (saved beside the results).
std::string experiment_to_yaml(const Experiment& e);
/// Reads what experiment_to_yaml wrote.
Experiment experiment_from_yaml(const std::string& text, const std::string& source);

struct TrialKey {
  std::size_t condition = 0;
  long seed = 1;
};

/// Every trial of the experiment, condition-major, seeds ascending.
std::vector<TrialKey> all_trials(const Experiment& e);
/// "condition#seed": the identity of a trial in trials.jsonl.
std::string trial_id(const Experiment& e, const TrialKey& key);
/// The scenario of one trial; a seed outside 0..kMaxSeed throws
/// config::ConfigError.
Scenario scenario_for(const Experiment& e, const TrialKey& key);

/// trials.jsonl: one trial record (record.hpp) per line, each appended
/// whole under an exclusive file lock (safe across threads and processes).
class TrialLog {
 public:
  explicit TrialLog(std::string path) : path_(std::move(path)) {}
  struct Contents {
    std::vector<TrialRecord> records;  // valid records, file order
    std::vector<int> damaged_lines;    // 1-based line numbers
  };
  /// Lines that are not whole records count as damaged; a record of
  /// another schema throws RecordError (the file is another program's).
  Contents read() const;
  void append(const TrialRecord& record) const;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

/// The record of one finished trial, with its id and the condition's name.
TrialRecord trial_record(const Experiment& e, const TrialKey& key, const TrialOutcome& outcome, double wall_time_s);

/// The records of the experiment's planned trials, in its order (condition
/// by condition, seed by seed), each id once (its first record in `records`):
/// a log holds more when run before with more trials per condition, and a
/// trial twice when two processes appended to one directory. The summary,
/// the claims and a merge all count these.
std::vector<TrialRecord> planned_records(const Experiment& e, std::vector<TrialRecord> records);

/// Per-condition statistics, in the experiment's condition order, of the
/// planned records (planned_records). Nothing depends on wall time.
nlohmann::json summarize(const Experiment& e, const std::vector<TrialRecord>& records);

struct SweepOptions {
  int jobs = 1;
  int shard_index = 0;  // this shard, 0-based
  int shard_count = 1;
  int rank = 0;         // MPI rank and size (1 without MPI)
  int ranks = 1;
  bool progress = false;  // a progress line on stderr
  /// Set by another thread to stop: the trials under way finish and are
  /// kept, no other begins (the Python module's Ctrl-C). Null: never.
  const std::atomic<bool>* stop = nullptr;
};

struct SweepReport {
  int planned = 0;   // trials of this shard/rank
  int skipped = 0;   // already in trials.jsonl
  int ran = 0;
  int successes = 0;
  std::vector<int> damaged_lines;
};

/// Runs this process's share of the experiment's unfinished trials into
/// out_dir (trials.jsonl, experiment.yaml). Throws config::ConfigError on a
/// directory that holds another experiment.
SweepReport run_sweep(const Experiment& e, const std::string& out_dir, const SweepOptions& options);

/// Writes out_dir/summary.json from out_dir/trials.jsonl.
nlohmann::json write_summary(const Experiment& e, const std::string& out_dir);

}  // namespace scarab::experiments
