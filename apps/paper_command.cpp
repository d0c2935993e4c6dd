// `scarab paper --out DIR`: every experiment of the paper (Fig. 2's matrix
// and the wall of Fig. 6) on fresh seeds, then the claims judged one by one
// (DIR/claims.json) and the report (DIR/report/index.html, report.md).
// Resumable and parallel like `scarab sweep` (threads, MPI, --shard; shards
// are joined per experiment with `scarab merge`, then `scarab paper` on the
// joined directory only judges and reports).
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "apps/commands.hpp"
#include "apps/parallel_sweep.hpp"
#include "apps/python_scripts.hpp"
#include "apps/report_replay.hpp"
#include "analysis/claims.hpp"
#include "trial/results.hpp"
#include "batch/sensitivity.hpp"
#include "hw/realtime_clock.hpp"

namespace scarab::app {
namespace {

struct PaperOptions {
  std::string out;
  int trials = 20;
  long first_seed = 1001;  // seeds 1-500 are for development and calibration
  int jobs = 0;
  std::string shard;
  std::vector<std::string> set;
  std::string figure2 = std::string(SCARAB_CONFIGS_DIR) + "/experiments/figure2.yaml";
  std::string wall = std::string(SCARAB_CONFIGS_DIR) + "/experiments/wall.yaml";
  bool robustness = false;
  int robustness_trials = 5;
  std::string faults = std::string(SCARAB_CONFIGS_DIR) + "/experiments/faults.yaml";
  std::string sensitivity = std::string(SCARAB_CONFIGS_DIR) + "/experiments/sensitivity.yaml";
  std::string claims = std::string(SCARAB_CONFIGS_DIR) + "/paper/claims.yaml";
};

/// The condition whose first trial the report replays for its traces: the
/// paper's default (soft ball, flat floor, fin-ray tarsi, LCPG+ROC).
constexpr const char* kTracedCondition = "soft/flat/FL/LCPG+ROC";
/// Experiments with more conditions than this (the sensitivity's) print no
/// per-condition table.
constexpr std::size_t kLongestTable = 40;

experiments::Experiment paper_experiment(const std::string& path, const PaperOptions& o) {
  experiments::Experiment e = experiments::load_experiment(path);
  e.trials = o.trials;
  e.first_seed = o.first_seed;
  e.base.insert(e.base.end(), o.set.begin(), o.set.end());
  for (std::size_t c = 0; c < e.conditions.size(); ++c) experiments::scenario_for(e, {c, e.first_seed});  // checks --set
  return e;
}

void write_json(const std::string& path, const nlohmann::json& j) {
  try {
    experiments::write_json_file(path, j);
  } catch (const std::runtime_error& e) {
    throw UsageError(e.what());
  }
}

void print_claims(const nlohmann::json& claims) {
  std::printf("\n%-3s %-24s %-24s %s\n", "#", "claim", "verdict", "figure");
  for (const auto& c : claims["claims"]) {
    std::printf("%-3d %-24s %-24s %s\n", c["number"].get<int>(), c["id"].get<std::string>().c_str(),
                c["verdict"].get<std::string>().c_str(), c["figure"].get<std::string>().c_str());
  }
  std::string counts;
  for (const auto& [verdict, n] : claims["counts"].items()) counts += (counts.empty() ? "" : ", ") + verdict + " " + std::to_string(n.get<int>());
  std::printf("claims: %s\n", counts.c_str());
}

/// The records of the experiment's planned trials, each once (a directory
/// run before with more trials per condition holds more).
std::vector<experiments::TrialRecord> planned_records(const ExperimentRun& run) {
  return experiments::planned_records(run.experiment,
                                      experiments::TrialLog(run.out_dir + "/trials.jsonl").read().records);
}

/// Fig. 2 and the wall; with --robustness also the faults and the
/// sensitivity variations (their trials on the first seeds of the paper's).
std::vector<ExperimentRun> paper_runs(const PaperOptions& o, experiments::SensitivityPlan& plan) {
  std::vector<ExperimentRun> runs = {{paper_experiment(o.figure2, o), o.out + "/figure2"},
                                     {paper_experiment(o.wall, o), o.out + "/wall"}};
  if (!o.robustness) return runs;
  if (o.robustness_trials > o.trials) {
    throw UsageError("--robustness-trials " + std::to_string(o.robustness_trials) + " exceeds --trials " +
                     std::to_string(o.trials) + ": the variations are compared seed for seed with the paper's trials");
  }
  PaperOptions fewer = o;
  fewer.trials = o.robustness_trials;
  runs.push_back({paper_experiment(o.faults, fewer), o.out + "/faults"});
  plan = experiments::plan_sensitivity(runs[0].experiment, runs[1].experiment,
                                       experiments::load_variations(o.sensitivity), o.robustness_trials, o.first_seed);
  for (const auto& skipped : plan.skipped) {
    std::printf("sensitivity: %s left out: %s\n", skipped.variation.name().c_str(), skipped.reason.c_str());
  }
  runs.push_back({plan.experiment, o.out + "/sensitivity"});
  return runs;
}

/// The paper's own records on the sensitivity's seeds: the variations'
/// baseline, seed for seed.
experiments::PaperRecords first_seeds(const experiments::PaperRecords& all, long first_seed, int trials) {
  experiments::PaperRecords out;
  const auto keep = [&](const std::vector<experiments::TrialRecord>& from, std::vector<experiments::TrialRecord>& to) {
    for (const auto& r : from) {
      if (r.seed < first_seed + trials) to.push_back(r);
    }
  };
  keep(all.figure2, out.figure2);
  keep(all.wall, out.wall);
  return out;
}

void write_sensitivity(const PaperOptions& o, const experiments::PaperRecords& paper,
                       const experiments::SensitivityPlan& plan, const experiments::ClaimsFile& rules) {
  const std::vector<experiments::Variation>& variations = plan.variations;
  const auto records = planned_records({plan.experiment, o.out + "/sensitivity"});
  std::vector<std::vector<experiments::Claim>> varied;
  for (const auto& v : variations) varied.push_back(experiments::judge_claims(experiments::records_of(records, v), rules));
  const auto nominal = experiments::judge_claims(first_seeds(paper, o.first_seed, o.robustness_trials), rules);
  const nlohmann::json summary = experiments::sensitivity_summary(nominal, plan, varied, o.robustness_trials);
  write_json(o.out + "/sensitivity.json", summary);
  std::printf("sensitivity: %d of %zu verdicts (on %d trials per condition) survive all %zu variations\n",
              summary["claims_surviving"].get<int>(), nominal.size(), o.robustness_trials, variations.size());
}

int run_paper(const PaperOptions& o) {
  // The rules first: a bad claims file fails before any trial runs.
  const experiments::ClaimsFile rules = experiments::load_claims_file(o.claims);
  experiments::SensitivityPlan plan;
  const std::vector<ExperimentRun> runs = paper_runs(o, plan);
  const ParallelResult ran = run_experiments(runs, {o.jobs, o.shard});
  if (ran.rank != 0) return 0;
  experiments::PaperRecords records;
  bool complete = true;
  for (std::size_t k = 0; k < runs.size(); ++k) {
    const nlohmann::json summary = experiments::write_summary(runs[k].experiment, runs[k].out_dir);
    std::printf("%s: %d of %d trials (%d run now in %.1f s)\n", runs[k].experiment.name.c_str(),
                summary["trials_done"].get<int>(), summary["trials_planned"].get<int>(), ran.reports[k].ran,
                ran.wall_time_s[k]);
    if (runs[k].experiment.conditions.size() <= kLongestTable) print_summary_table(summary);
    complete = complete && summary["trials_done"] == summary["trials_planned"];
    if (k < 2) {
      (k == 0 ? records.figure2 : records.wall) = planned_records(runs[k]);
    }
  }
  if (!complete) {
    std::printf("not every trial has run here (a shard?): join the shards per experiment with `scarab merge`, "
                "then run `scarab paper` on the joined directory to judge the claims\n");
    return 0;
  }
  const double start = hw::RealTimeClock::now_s();
  const nlohmann::json claims = experiments::claims_to_json(experiments::judge_claims(records, rules), rules);
  write_json(o.out + "/claims.json", claims);
  std::filesystem::copy_file(o.claims, o.out + "/claims.yaml", std::filesystem::copy_options::overwrite_existing);
  if (o.robustness) write_sensitivity(o, records, plan, rules);
  const std::string trial_dir = o.out + "/report/trial";
  replay_trial(runs[0].experiment, std::string(kTracedCondition) + "#" + std::to_string(o.first_seed), trial_dir,
               TrialFigures::LeaveToReport);
  run_python_script("report.py", {"--paper", o.out, trial_dir});
  print_claims(claims);
  std::printf("claims, replayed trial and report in %.1f s: %s/claims.json, %s/report/index.html\n",
              hw::RealTimeClock::now_s() - start, o.out.c_str(), o.out.c_str());
  return 0;
}

}  // namespace

Command add_paper_command(CLI::App& app) {
  auto o = std::make_shared<PaperOptions>();
  CLI::App* cmd = app.add_subcommand("paper", "Every experiment of the paper on fresh seeds, its claims judged, a report");
  cmd->add_option("--out", o->out, "Output directory (resumes what is there)")->required();
  cmd->add_option("--trials", o->trials, "Trials per condition")->check(CLI::Range(1, 100000))->capture_default_str();
  cmd->add_option("--first-seed", o->first_seed, "Seed of each condition's first trial")
      ->check(CLI::Range(0L, experiments::kMaxSeed))
      ->capture_default_str();
  cmd->add_option("--jobs", o->jobs, "Threads (default: every core, shared among local MPI ranks)")
      ->check(CLI::Range(1, experiments::kMaxSweepJobs));
  cmd->add_option("--shard", o->shard, "Run only shard I of N (0 <= I < N) of each experiment");
  cmd->add_option("--set", o->set, "KEY=VALUE for every trial, e.g. trial.time_limit_s=20 (repeatable)");
  cmd->add_option("--figure2", o->figure2, "Fig. 2's experiment file")->check(CLI::ExistingFile)->capture_default_str();
  cmd->add_option("--wall", o->wall, "The wall experiment's file")->check(CLI::ExistingFile)->capture_default_str();
  cmd->add_flag("--robustness", o->robustness, "Also the faults and the sensitivity to every uncertain parameter");
  cmd->add_option("--robustness-trials", o->robustness_trials, "Trials per condition of the faults and of each variation")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  cmd->add_option("--faults", o->faults, "The faults' experiment file")->check(CLI::ExistingFile)->capture_default_str();
  cmd->add_option("--sensitivity", o->sensitivity, "The sensitivity file (parameters and factors)")
      ->check(CLI::ExistingFile)
      ->capture_default_str();
  cmd->add_option("--claims", o->claims, "The claims and the rules that judge them")
      ->check(CLI::ExistingFile)
      ->capture_default_str();
  return {cmd, [o] { return run_paper(*o); }};
}

}  // namespace scarab::app
