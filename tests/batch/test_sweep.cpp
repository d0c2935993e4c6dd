// Experiments of whole scenarios (the Python module's sweeps of scenarios):
// each condition's scenario survives the experiment.yaml a sweep keeps, and
// a trial of it is that scenario at the trial's seed.
#include "batch/sweep.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <utility>
#include <vector>

#include "config/yaml_io.hpp"
#include "support/temp_dir.hpp"

namespace scarab::experiments {
namespace {

std::vector<Scenario> two_scenarios() {
  Scenario flat = default_scenario();
  apply_override(flat, "trial.time_limit_s=3");
  Scenario walking = default_scenario();
  apply_override(walking, "task=walking");
  apply_override(walking, "world.terrain=uneven");
  return {flat, walking};
}

TEST(ExperimentOfScenarios, EachTrialIsItsScenarioAtTheTrialsSeed) {
  const auto scenarios = two_scenarios();
  const Experiment e = experiment_of_scenarios(scenarios, {"flat", "walk"}, 3, 1001, "mine");
  ASSERT_EQ(e.conditions.size(), 2u);
  EXPECT_EQ(trial_id(e, {1, 1002}), "walk#1002");
  Scenario expected = scenarios[1];
  expected.seed = 1002;
  EXPECT_EQ(scenario_to_yaml(scenario_for(e, {1, 1002})), scenario_to_yaml(expected));
  EXPECT_EQ(all_trials(e).size(), 6u);
}

TEST(ExperimentOfScenarios, SurvivesTheSweepsExperimentFile) {
  const Experiment e = experiment_of_scenarios(two_scenarios(), {}, 2, 7, "mine");
  EXPECT_EQ(e.conditions[0].name, "scenario-1");
  const Experiment back = experiment_from_yaml(experiment_to_yaml(e), "experiment.yaml");
  ASSERT_EQ(back.conditions.size(), 2u);
  for (std::size_t c = 0; c < 2; ++c) {
    EXPECT_EQ(back.conditions[c].scenario_yaml, e.conditions[c].scenario_yaml);
    EXPECT_EQ(scenario_to_yaml(scenario_for(back, {c, 8})), scenario_to_yaml(scenario_for(e, {c, 8})));
  }
}

TEST(ExperimentOfScenarios, RefusesWhatCannotBeASweep) {
  const auto s = two_scenarios();
  EXPECT_THROW(experiment_of_scenarios({}, {}, 1, 1, "x"), config::ConfigError);
  EXPECT_THROW(experiment_of_scenarios(s, {"a", "a"}, 1, 1, "x"), config::ConfigError);
  EXPECT_THROW(experiment_of_scenarios(s, {"a#1", "b"}, 1, 1, "x"), config::ConfigError);
  EXPECT_THROW(experiment_of_scenarios(s, {"a"}, 1, 1, "x"), config::ConfigError);
  EXPECT_THROW(experiment_of_scenarios(s, {}, 0, 1, "x"), config::ConfigError);
  EXPECT_THROW(experiment_of_scenarios(s, {}, 2, kMaxSeed, "x"), config::ConfigError);
  EXPECT_NO_THROW(experiment_of_scenarios(s, {}, 1, kMaxSeed, "x"));
}

TEST(LoadExperiment, RefusesALevelGivenTwice) {
  const auto dir = scarab::testing::make_temp_dir();
  scarab::testing::write_file(dir / "e.yaml",
                              "name: twice\nfactors:\n  legs:\n    FL: {world.legs: FL}\n    FL: {world.legs: NL}\n");
  try {
    load_experiment((dir / "e.yaml").string());
    FAIL() << "accepted a level given twice";
  } catch (const config::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("factors.legs.FL: given twice"), std::string::npos) << e.what();
  }
}

/// Each experiment file text is refused with an error holding its expected part.
void expect_each_refused(const std::vector<std::pair<std::string, std::string>>& cases) {
  const auto dir = scarab::testing::make_temp_dir();
  for (const auto& [text, expected] : cases) {
    scarab::testing::write_file(dir / "e.yaml", text);
    try {
      load_experiment((dir / "e.yaml").string());
      ADD_FAILURE() << "accepted:\n" << text;
    } catch (const config::ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
    }
  }
}

// Every mapping of an experiment file takes each key once: yaml-cpp keeps a
// second one, and a lookup would read the first (trials) or both would be
// applied in turn, the last winning unseen (set).
TEST(LoadExperiment, RefusesAnyKeyGivenTwice) {
  const std::string factor = "factors:\n  legs:\n    FL: {world.legs: FL}\n";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"name: a\ntrials: 1\ntrials: 2\n" + factor, "e.yaml: trials: given twice"},
      {"name: a\nset: {trial.time_limit_s: 1, trial.time_limit_s: 2}\n" + factor, "set.trial.time_limit_s: given twice"},
      {"name: a\n" + factor + "  legs:\n    NL: {world.legs: NL}\n", "factors.legs: given twice"},
      {"name: a\nfactors:\n  legs:\n    FL: {world.legs: FL, world.legs: NL}\n", "factors.legs.FL.world.legs: given twice"},
      {"name: a\ntrails: 2\n" + factor, "trails: unknown key (known here: factors, first_seed, name, set, trials)"}};
  expect_each_refused(cases);
}

// Level names may hold '/', so two products can join to one condition name
// (x/y + z and x + y/z): their trials would share ids. A '#' in a level's
// name would make a trial's id ambiguous.
TEST(LoadExperiment, RefusesTwoConditionsOfOneNameAndAHashInALevel) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"name: a\nfactors:\n  f:\n    x/y: {}\n    x: {}\n  g:\n    z: {}\n    y/z: {}\n",
       "factors: two conditions are both named 'x/y/z'"},
      {"name: a\nfactors:\n  f:\n    'x#1': {}\n", "factors.f: level 'x#1': a name must be non-empty, without '#'"}};
  expect_each_refused(cases);
}

// The records the summary, the claims and a merge count: the planned trials
// in the experiment's order, each id once (its first record), whatever else
// the log holds (a trial appended twice, one of an earlier, longer run).
TEST(PlannedRecords, AreThePlannedTrialsEachOnceInTheExperimentsOrder) {
  Experiment e = experiment_of_scenarios(two_scenarios(), {"a", "b"}, 2, 10, "two");
  const auto record = [&](std::size_t condition, long seed, double distance) {
    TrialRecord r;
    r.id = trial_id(e, {condition, seed});
    r.condition_name = e.conditions[condition].name;
    r.seed = seed;
    r.result.ball_distance_m = distance;
    return r;
  };
  const std::vector<TrialRecord> log = {record(1, 11, 1.0), record(0, 10, 2.0), record(0, 10, 3.0),
                                        record(0, 12, 4.0), record(1, 10, 5.0), record(0, 11, 6.0)};
  const std::vector<TrialRecord> planned = planned_records(e, log);
  std::vector<std::string> ids;
  for (const TrialRecord& r : planned) ids.push_back(r.id);
  EXPECT_EQ(ids, (std::vector<std::string>{"a#10", "a#11", "b#10", "b#11"}));
  EXPECT_EQ(planned[0].result.ball_distance_m, 2.0);  // the first of the two a#10
  const nlohmann::json summary = summarize(e, log);
  EXPECT_EQ(summary["trials_done"], 4);
  EXPECT_EQ(summary["first_seed"], 10);
  EXPECT_EQ(summary["conditions"][0]["trials"], 2);
  // What is not there is not 0: no success has no speed, no trial no rate
  // (NaN here, null in summary.json).
  EXPECT_TRUE(std::isnan(summary["conditions"][0]["speed_cm_per_s"]["mean"].get<double>()));
  EXPECT_EQ(summary["conditions"][0]["success_rate"].get<double>(), 0.0);
  const nlohmann::json only_a = summarize(e, {record(0, 10, 2.0)});
  EXPECT_TRUE(std::isnan(only_a["conditions"][1]["success_rate"].get<double>()));
  EXPECT_NE(only_a.dump().find("\"success_rate\":null"), std::string::npos);
  EXPECT_TRUE(only_a["conditions"][1]["success_interval"]["estimate"].is_null());
  EXPECT_TRUE(std::isnan(only_a["conditions"][1]["speed_cm_per_s"]["std"].get<double>()));
}

// The resolved experiment.yaml a sweep writes is read back on resume; a
// hand edit that repeats a condition or a key, or adds an unknown one, is
// refused in one line instead of running two conditions of one name.
TEST(ExperimentFromYaml, RefusesARepeatedConditionOrKey) {
  const Experiment e = experiment_of_scenarios(two_scenarios(), {"a", "b"}, 2, 7, "mine");
  const std::string text = experiment_to_yaml(e);
  const auto error_of = [](const std::string& edited) {
    try {
      experiment_from_yaml(edited, "experiment.yaml");
    } catch (const config::ConfigError& err) {
      return std::string(err.what());
    }
    return std::string("accepted");
  };
  ASSERT_EQ(error_of(text), "accepted");
  std::string renamed = text;
  renamed.replace(renamed.find("name: b"), 7, "name: a");
  EXPECT_NE(error_of(renamed).find("experiment.yaml: conditions: 'a' given twice"), std::string::npos) << renamed;
  EXPECT_NE(error_of("trials: 3\n" + text).find("experiment.yaml: trials: given twice"), std::string::npos);
  EXPECT_NE(error_of("seeds: 3\n" + text).find("experiment.yaml: seeds: unknown key"), std::string::npos);
}

TEST(CheckTrialSeeds, KeepsEveryTrialsSeedInRange) {
  EXPECT_NO_THROW(check_trial_seeds(1, kMaxSeed, "x"));
  EXPECT_NO_THROW(check_trial_seeds(kMaxTrialsPerCondition, 0, "x"));
  EXPECT_THROW(check_trial_seeds(2, kMaxSeed, "x"), config::ConfigError);
  EXPECT_THROW(check_trial_seeds(0, 1, "x"), config::ConfigError);
  EXPECT_THROW(check_trial_seeds(kMaxTrialsPerCondition + 1, 1, "x"), config::ConfigError);
  EXPECT_THROW(check_trial_seeds(1, -1, "x"), config::ConfigError);
  const Experiment e = experiment_of_scenarios(two_scenarios(), {}, 1, 1, "x");
  EXPECT_THROW(scenario_for(e, {0, -1}), config::ConfigError);
  EXPECT_THROW(scenario_for(e, {0, kMaxSeed + 1}), config::ConfigError);
}

TEST(RunSweep, AStopBeforeTheFirstTrialRunsNoneAndKeepsThePlan) {
  const auto dir = scarab::testing::make_temp_dir();
  const Experiment e = experiment_of_scenarios(two_scenarios(), {}, 2, 1001, "x");
  const std::atomic<bool> stop{true};
  SweepOptions options;
  options.stop = &stop;
  const SweepReport report = run_sweep(e, dir.string(), options);
  EXPECT_EQ(report.planned, 4);
  EXPECT_EQ(report.skipped, 0);
  EXPECT_EQ(report.ran, 0);
  EXPECT_TRUE(TrialLog(dir.string() + "/trials.jsonl").read().records.empty());
}

// A resume checks that each condition still resolves to the scenario its
// trials ran with (the fingerprint its experiment.yaml keeps): after a
// changed default, robot file or build the old and new trials would mix.
TEST(RunSweep, AResumeWhoseConditionResolvesOtherwiseIsRefused) {
  const auto dir = scarab::testing::make_temp_dir();
  const Experiment e = experiment_of_scenarios(two_scenarios(), {}, 2, 1001, "x");
  EXPECT_EQ(resolved_fingerprint(e, 0), resolved_fingerprint(e, 0));
  EXPECT_NE(resolved_fingerprint(e, 0), resolved_fingerprint(e, 1));
  Experiment heavier = e;
  heavier.base = {"world.ball_params.mass_kg=2.5"};
  EXPECT_NE(resolved_fingerprint(heavier, 0), resolved_fingerprint(e, 0));
  const std::atomic<bool> stop{true};
  SweepOptions options;
  options.stop = &stop;
  run_sweep(e, dir.string(), options);
  const std::string path = (dir / "experiment.yaml").string();
  const std::string written = scarab::testing::read_file(path);
  const std::string fingerprint = resolved_fingerprint(e, 1);
  ASSERT_NE(written.find("resolved: " + fingerprint), std::string::npos) << written;
  EXPECT_NO_THROW(run_sweep(e, dir.string(), options));  // the same model resumes
  // As if the trials had run under another model: the file keeps its fingerprint.
  std::string edited = written;
  edited.replace(edited.find(fingerprint), fingerprint.size(), "0123456789abcdef");
  scarab::testing::write_file(path, edited);
  try {
    run_sweep(e, dir.string(), options);
    ADD_FAILURE() << "resumed under another model";
  } catch (const config::ConfigError& err) {
    EXPECT_NE(std::string(err.what()).find("resolves to another scenario than when its trials ran"), std::string::npos)
        << err.what();
  }
  // A file written before the fingerprint (no resolved key) resumes as before.
  std::string old;
  for (std::size_t at = 0, next; at < written.size(); at = next + 1) {
    next = written.find('\n', at);
    if (next == std::string::npos) next = written.size();
    const std::string line = written.substr(at, next - at);
    if (line.find("resolved:") == std::string::npos) old += line + "\n";
  }
  scarab::testing::write_file(path, old);
  EXPECT_NO_THROW(run_sweep(e, dir.string(), options));
}

// Shards merge when they plan the same trials: a shard resumed since (its
// experiment.yaml now with fingerprints) still matches one written before
// them, but not one whose fingerprint differs.
TEST(SamePlan, ComparesFingerprintsOnlyWhereBothHaveOne) {
  const Experiment e = experiment_of_scenarios(two_scenarios(), {"a", "b"}, 2, 10, "two");
  Experiment with = experiment_from_yaml(experiment_to_yaml(e), "with");
  ASSERT_FALSE(with.conditions[0].resolved.empty());
  EXPECT_TRUE(same_plan(with, e));
  EXPECT_TRUE(same_plan(e, with));
  Experiment other = with;
  other.conditions[0].resolved = "0123456789abcdef";
  EXPECT_FALSE(same_plan(other, with));
  other = with;
  other.trials = 3;
  EXPECT_FALSE(same_plan(other, with));
}

// The faults experiment must test what it names: its push and its IMU
// dropouts come while the robot still rolls (until 2026-12-18 they came at
// 5 s of gait, after every trial of the lab's ALPHA had ended, so those
// trials equalled the fault-free ones). On the two seeds of
// `scarab paper --robustness --robustness-trials 2`, the fault-free trial
// outlasts the push and the first dropout, and the faulty one differs.
TEST(FaultsExperiment, ThePushAndTheDropoutMeetARunningTrial) {
  const Experiment e = load_experiment(std::string(SCARAB_SOURCE_DIR) + "/configs/experiments/faults.yaml");
  const auto condition = [&](const std::string& name) {
    for (std::size_t c = 0; c < e.conditions.size(); ++c) {
      if (e.conditions[c].name == name) return c;
    }
    throw std::runtime_error("no condition " + name);
  };
  for (long seed : {e.first_seed, e.first_seed + 1}) {
    SCOPED_TRACE(seed);
    const TrialOutcome none = run_trial(scenario_for(e, {condition("LCPG+ROC/none"), seed}));
    for (const char* fault : {"LCPG+ROC/push_40n", "LCPG+ROC/imu_dropout_15"}) {
      SCOPED_TRACE(fault);
      const Scenario s = scenario_for(e, {condition(fault), seed});
      const FaultParams& f = s.trial.faults;
      const double dropout_ends_s = f.imu_dropout_period_s + f.imu_dropout_steps / s.controller.control_rate_hz;
      const double fault_ends_s = f.push_force_n != 0.0 ? f.push_time_s + f.push_duration_s : dropout_ends_s;
      EXPECT_GT(none.result.duration_s, fault_ends_s);
      const TrialOutcome faulty = run_trial(s);
      EXPECT_NE(faulty.result.ball_distance_m, none.result.ball_distance_m);
    }
  }
}

}  // namespace
}  // namespace scarab::experiments
