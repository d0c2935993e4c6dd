#pragma once
// Running experiments' trials in parallel, shared by `scarab sweep` and
// `scarab paper`: threads (--jobs), MPI ranks when started by mpirun, or one
// shard of a batch job array (--shard I/N).
#include <string>
#include <vector>

#include "batch/sweep.hpp"

namespace scarab::app {

struct ParallelOptions {
  int jobs = 0;       // 0: every core, shared among this node's MPI ranks
  std::string shard;  // "I/N" or empty
};

struct ExperimentRun {
  experiments::Experiment experiment;
  std::string out_dir;
};

struct ParallelResult {
  std::vector<experiments::SweepReport> reports;  // one per experiment, in order
  std::vector<double> wall_time_s;                // each experiment's, on this process
  int rank = 0;                                   // this process's MPI rank (0 without MPI)
};

/// Runs this process's share of every experiment's unfinished trials, one
/// experiment after the other (MPI is started and finished once). Damaged
/// records are reported on stderr by rank 0. Throws UsageError on a bad
/// --shard or an output directory that holds another experiment.
ParallelResult run_experiments(const std::vector<ExperimentRun>& runs, const ParallelOptions& options);

/// The per-condition table of a sweep's summary.json on stdout.
void print_summary_table(const nlohmann::json& summary);

}  // namespace scarab::app
