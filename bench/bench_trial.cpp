// Cost of a trial: the whole loop (controller, IMU, monitors, logging)
// against a bare mj_step loop on the same compiled model.
//   build/bin/bench_trial
// Compare items_per_second (physics steps per second) of
// BM_TrialLoop and BM_BareMjStep: the target is a ratio of at least 0.9.
#include <benchmark/benchmark.h>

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

void BM_BareMjStep(benchmark::State& state) {
  const Scenario s = bench_scenario(8.0);
  scarab::sim::World world(s.world, s.controller.motor.groups, 1);
  scarab::BallRollingController controller(s.controller);
  const int n = static_cast<int>(s.trial.time_limit_s / s.world.timestep_s);
  long steps = 0;
  for (auto _ : state) {
    state.PauseTiming();
    scarab::experiments::place_robot(world, s, controller.posture());
    world.set_joint_targets(controller.posture());
    state.ResumeTiming();
    for (int k = 0; k < n; ++k) mj_step(world.model(), world.data());
    steps += n;
  }
  state.SetItemsProcessed(steps);
}

BENCHMARK(BM_DefaultTrial)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_TrialLoop)->Unit(benchmark::kMillisecond)->Iterations(5);
BENCHMARK(BM_BareMjStep)->Unit(benchmark::kMillisecond)->Iterations(5);

}  // namespace

BENCHMARK_MAIN();
