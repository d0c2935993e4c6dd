// Cost of a trial: the whole loop (controller, IMU, monitors, logging)
// against a bare mj_step loop replaying the same targets on the same model.
//   build/bin/bench_trial
// Compare items_per_second (physics steps per second) of
// BM_TrialLoop and BM_BareMjStep: the target is a ratio of at least 0.9.
#include <benchmark/benchmark.h>

#include <vector>

#include "experiments/trial.hpp"

namespace {

using scarab::experiments::Scenario;

Scenario bench_scenario(double seconds) {
  Scenario s = scarab::experiments::default_scenario();
  s.trial.time_limit_s = seconds;
  return s;
}

void BM_DefaultTrial(benchmark::State& state) {
  const Scenario s = scarab::experiments::default_scenario();
  for (auto _ : state) {
    const auto outcome = scarab::experiments::run_trial(s);
    benchmark::DoNotOptimize(outcome.result.ball_distance_m);
    state.counters["sim_seconds"] = outcome.result.duration_s;
  }
}

// Model compilation and placement happen once per trial in both loops and
// are left out of the timing; what is timed is the stepping.
void BM_TrialLoop(benchmark::State& state) {
  const Scenario s = bench_scenario(8.0);
  long steps = 0;
  for (auto _ : state) {
    state.PauseTiming();
    scarab::experiments::TrialRunner runner(s);
    state.ResumeTiming();
    while (!runner.finished()) runner.step();
    state.PauseTiming();
    steps += static_cast<long>(runner.outcome().result.duration_s / s.world.timestep_s + 0.5);
    state.ResumeTiming();
  }
  state.SetItemsProcessed(steps);
}

/// The joint targets a trial sends, one per control step.
std::vector<scarab::JointArray> record_targets(const Scenario& s) {
  scarab::experiments::TrialRunner runner(s);
  std::vector<scarab::JointArray> targets;
  while (!runner.finished()) targets.push_back(runner.step().targets);
  return targets;
}

// The same physics as BM_TrialLoop: the same placed and settled world, the
// same joint targets at the same instants, but nothing else (no IMU, no
// controller, no monitors, no logging), so the ratio of the two is the
// trial loop's own cost.
void BM_BareMjStep(benchmark::State& state) {
  const Scenario s = bench_scenario(8.0);
  const std::vector<scarab::JointArray> targets = record_targets(s);
  const double control_period_s = 1.0 / s.controller.control_rate_hz;
  long steps = 0;
  for (auto _ : state) {
    state.PauseTiming();
    scarab::experiments::TrialRunner runner(s);
    scarab::sim::World& world = runner.world();
    const double t0 = world.time();
    state.ResumeTiming();
    for (std::size_t k = 0; k < targets.size(); ++k) {
      world.set_joint_targets(targets[k]);
      const double next = t0 + static_cast<double>(k + 1) * control_period_s;
      while (world.data()->time < next - 1e-9) {
        mj_step(world.model(), world.data());
        ++steps;
      }
    }
  }
  state.SetItemsProcessed(steps);
}

BENCHMARK(BM_DefaultTrial)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_TrialLoop)->Unit(benchmark::kMillisecond)->Iterations(5);
BENCHMARK(BM_BareMjStep)->Unit(benchmark::kMillisecond)->Iterations(5);

}  // namespace

BENCHMARK_MAIN();
