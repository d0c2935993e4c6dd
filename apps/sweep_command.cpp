// `scarab sweep EXPERIMENT.yaml --out DIR`: the experiment's trials on every
// core (--jobs), over MPI ranks (mpirun -np K scarab sweep ...), or as one
// shard of a batch job array (--shard I/N); `scarab merge` joins shards.
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "apps/commands.hpp"
#include "apps/parallel_sweep.hpp"
#include "batch/sweep.hpp"
#include "trial/results.hpp"
#include "config/yaml_io.hpp"

namespace scarab::app {
namespace {

struct SweepCommandOptions {
  std::string experiment;
  std::string out;
  int trials = 0;
  int jobs = 0;
  std::string shard;
};

}  // namespace

void print_summary_table(const nlohmann::json& summary) {
  std::printf("%-28s %8s %14s  %s\n", "condition", "success", "speed cm/s", "failures");
  for (const auto& c : summary["conditions"]) {
    std::string failures;
    for (const auto& [k, v] : c["failures"].items()) failures += k + " " + std::to_string(v.get<int>()) + "  ";
    const auto& sp = c["speed_cm_per_s"];
    char speed[32] = "     -       ";
    if (sp["n"].get<int>() > 0) {
      std::snprintf(speed, sizeof(speed), "%5.1f +- %-4.1f", sp["mean"].get<double>(), sp["std"].get<double>());
    }
    std::printf("%-28s %3d/%-4d %s  %s\n", c["name"].get<std::string>().c_str(), c["successes"].get<int>(),
                c["trials"].get<int>(), speed, failures.c_str());
  }
}

namespace {

int run_sweep_command(const SweepCommandOptions& o) {
  experiments::Experiment e = experiments::load_experiment(o.experiment);
  if (o.trials > 0) e.trials = o.trials;
  const ParallelResult run = run_experiments({{e, o.out}}, {o.jobs, o.shard});
  if (run.rank != 0) return 0;
  const experiments::SweepReport& report = run.reports.front();
  const nlohmann::json summary = experiments::write_summary(e, o.out);
  std::printf("sweep %s: %d trials here (%d already done, %d run now, %d of them successes); %d of %d in %s\n",
              e.name.c_str(), report.planned, report.skipped, report.ran, report.successes,
              summary["trials_done"].get<int>(), summary["trials_planned"].get<int>(), o.out.c_str());
  print_summary_table(summary);
  return 0;
}

struct MergeOptions {
  std::string out;
  std::vector<std::string> inputs;
};

int run_merge(const MergeOptions& o) {
  const std::string exp_text = config::read_text_file(o.inputs.front() + "/experiment.yaml", "a shard's experiment.yaml");
  const experiments::Experiment e = experiments::experiment_from_yaml(exp_text, o.inputs.front() + "/experiment.yaml");
  std::map<std::string, experiments::TrialRecord> records;
  int damaged = 0;
  for (const std::string& dir : o.inputs) {
    const std::string path = dir + "/experiment.yaml";
    if (!experiments::same_plan(experiments::experiment_from_yaml(config::read_text_file(path, "a shard's experiment.yaml"), path), e)) {
      throw UsageError(dir + ": holds a different experiment than " + o.inputs.front());
    }
    const auto contents = experiments::TrialLog(dir + "/trials.jsonl").read();
    for (int line : contents.damaged_lines) {
      std::fprintf(stderr, "scarab: %s/trials.jsonl:%d: damaged record ignored\n", dir.c_str(), line);
      ++damaged;
    }
    for (const auto& r : contents.records) records.emplace(r.id, r);
  }
  std::filesystem::create_directories(o.out);
  if (std::filesystem::exists(o.out + "/trials.jsonl")) {
    throw UsageError(o.out + "/trials.jsonl exists already; merge into a new directory");
  }
  experiments::write_file_atomically(o.out + "/experiment.yaml", exp_text);
  const experiments::TrialLog log(o.out + "/trials.jsonl");
  for (const auto& key : experiments::all_trials(e)) {
    const auto it = records.find(experiments::trial_id(e, key));
    if (it != records.end()) log.append(it->second);
  }
  const nlohmann::json summary = experiments::write_summary(e, o.out);
  std::printf("merged %zu inputs: %d of %d trials in %s%s\n", o.inputs.size(),
              summary["trials_done"].get<int>(), summary["trials_planned"].get<int>(), o.out.c_str(),
              damaged ? " (damaged records were ignored)" : "");
  print_summary_table(summary);
  return 0;
}

}  // namespace

Command add_sweep_command(CLI::App& app) {
  auto o = std::make_shared<SweepCommandOptions>();
  CLI::App* cmd = app.add_subcommand("sweep", "Run an experiment's matrix of trials in parallel");
  cmd->add_option("experiment", o->experiment, "Experiment YAML (configs/experiments/*.yaml)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--out", o->out, "Output directory (resumes what is there)")->required();
  cmd->add_option("--trials", o->trials, "Trials per condition (seeds first_seed...)")->check(CLI::Range(1, experiments::kMaxTrialsPerCondition));
  cmd->add_option("--jobs", o->jobs, "Threads (default: every core, shared among local MPI ranks)")
      ->check(CLI::Range(1, experiments::kMaxSweepJobs));
  cmd->add_option("--shard", o->shard, "Run only shard I of N (0 <= I < N), for batch job arrays");
  return {cmd, [o] { return run_sweep_command(*o); }};
}

Command add_merge_command(CLI::App& app) {
  auto o = std::make_shared<MergeOptions>();
  CLI::App* cmd = app.add_subcommand("merge", "Join the output directories of sweep shards");
  cmd->add_option("--out", o->out, "New output directory")->required();
  cmd->add_option("inputs", o->inputs, "Shard output directories")->required()->check(CLI::ExistingDirectory);
  return {cmd, [o] { return run_merge(*o); }};
}

}  // namespace scarab::app
