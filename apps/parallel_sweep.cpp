#include "apps/parallel_sweep.hpp"

#if SCARAB_HAVE_MPI
#include <mpi.h>
#endif
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <thread>

#include "apps/commands.hpp"
#include "hw/realtime_clock.hpp"

namespace scarab::app {
namespace {

/// True when started by mpirun (OpenMPI or another PMI launcher).
bool launched_by_mpi() {
  return std::getenv("OMPI_COMM_WORLD_SIZE") || std::getenv("PMI_SIZE") || std::getenv("PMIX_RANK");
}

int local_ranks() {
  const char* s = std::getenv("OMPI_COMM_WORLD_LOCAL_SIZE");
  return s ? std::max(1, std::atoi(s)) : 1;
}

experiments::SweepOptions sweep_options(const ParallelOptions& o) {
  experiments::SweepOptions so;
  if (!o.shard.empty()) {
    char extra = 0;
    if (std::sscanf(o.shard.c_str(), "%d/%d%c", &so.shard_index, &so.shard_count, &extra) != 2 ||
        so.shard_count < 1 || so.shard_index < 0 || so.shard_index >= so.shard_count) {
      throw UsageError("--shard: expected I/N with 0 <= I < N, got '" + o.shard + "'");
    }
  }
  return so;
}

// MPI where the build found it; threads and shards always.
#if SCARAB_HAVE_MPI
void start_mpi(experiments::SweepOptions& so) {
  MPI_Init(nullptr, nullptr);
  MPI_Comm_rank(MPI_COMM_WORLD, &so.rank);
  MPI_Comm_size(MPI_COMM_WORLD, &so.ranks);
}
void end_mpi() {
  MPI_Barrier(MPI_COMM_WORLD);
  MPI_Finalize();
}
#else
/// How many processes the launcher started (1 where it does not say).
int launched_ranks() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE"}) {
    if (const char* s = std::getenv(name)) return std::max(1, std::atoi(s));
  }
  return 1;
}

// One process under a launcher runs as if started alone; several would
// each run every trial, so they are refused.
void start_mpi(experiments::SweepOptions&) {
  if (launched_ranks() > 1) {
    throw UsageError("started by mpirun with " + std::to_string(launched_ranks()) +
                     " processes, but this scarab was built without MPI (install libopenmpi-dev and rebuild); "
                     "use --jobs or --shard I/N instead");
  }
}
void end_mpi() {}
#endif

}  // namespace

ParallelResult run_experiments(const std::vector<ExperimentRun>& runs, const ParallelOptions& o) {
  experiments::SweepOptions so = sweep_options(o);
  const bool mpi = launched_by_mpi();
  if (mpi) start_mpi(so);
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  so.jobs = o.jobs > 0 ? o.jobs : std::max(1, cores / (mpi ? local_ranks() : 1));
  so.progress = so.rank == 0 && isatty(STDERR_FILENO);

  ParallelResult result;
  result.rank = so.rank;
  std::string error;
  try {
    for (const ExperimentRun& run : runs) {
      const double start = hw::RealTimeClock::now_s();
      result.reports.push_back(experiments::run_sweep(run.experiment, run.out_dir, so));
      result.wall_time_s.push_back(hw::RealTimeClock::now_s() - start);
    }
  } catch (const std::exception& ex) {
    error = ex.what();
  }
  if (mpi) end_mpi();
  if (!error.empty()) throw UsageError(error);
  for (std::size_t k = 0; k < result.reports.size() && so.rank == 0; ++k) {
    for (int line : result.reports[k].damaged_lines) {
      std::fprintf(stderr, "scarab: %s/trials.jsonl:%d: damaged record ignored; its trial is run again\n",
                   runs[k].out_dir.c_str(), line);
    }
  }
  return result;
}

}  // namespace scarab::app
