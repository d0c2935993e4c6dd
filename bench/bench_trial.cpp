// Cost of a trial: the whole loop (controller, IMU, monitors, logging)
// against a bare mj_step loop replaying the same targets on the same model.
//   build/bin/bench_trial
// items_per_second is physics steps per second. At the end it prints two
// ratios to BM_BareMjStep: BM_TrialLoop (the stepping alone; target 0.9)
// and BM_DefaultTrial (a whole trial with model building, placement, the
// loop's ramp and pitch-reference hold included; target 0.85).
#include <benchmark/benchmark.h>

#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "trial/trial.hpp"
#include "runtime/control_loop.hpp"

namespace {

using scarab::experiments::Scenario;

Scenario bench_scenario(double seconds) {
  Scenario s = scarab::experiments::default_scenario();
  s.trial.time_limit_s = seconds;
  return s;
}

// A whole trial as `scarab run` makes it: the model built and compiled,
// the robot placed, the loop run to its end. Steps counted: the ramp's,
// the pitch reference's and the gait's.
void BM_DefaultTrial(benchmark::State& state) {
  const Scenario s = scarab::experiments::default_scenario();
  long steps = 0;
  for (auto _ : state) {
    const auto outcome = scarab::experiments::run_trial(s);
    benchmark::DoNotOptimize(outcome.result.ball_distance_m);
    state.counters["sim_seconds"] = outcome.result.duration_s;
    // The loop's ramp and pitch-reference hold, then the gait.
    const double pre_gait_s = s.trial.settle_time_s + (s.trial.measure_pitch_reference ? scarab::runtime::kPitchReferenceHoldS : 0.0);
    steps += static_cast<long>((pre_gait_s + outcome.result.duration_s) / s.world.timestep_s + 0.5);
  }
  state.SetItemsProcessed(steps);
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
// trial loop's own cost. The servos follow their goals on their profiles in
// both: that is the simulated servo, not the trial's bookkeeping.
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
        world.step();  // the servos' profiles (part of the servo), then mj_step
        ++steps;
      }
    }
  }
  state.SetItemsProcessed(steps);
}

// Five repetitions each, interleaved at random (so a slow spell of a shared
// machine hits all three alike); the ratios use the medians.
BENCHMARK(BM_DefaultTrial)->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_TrialLoop)->Unit(benchmark::kMillisecond)->Iterations(2)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_BareMjStep)->Unit(benchmark::kMillisecond)->Iterations(2)->Repetitions(5)->ReportAggregatesOnly(true);

}  // namespace

/// The console output, and the median steps per second of each benchmark
/// for the ratios.
class RatioReporter : public benchmark::ConsoleReporter {
 public:
  RatioReporter() : ConsoleReporter(OO_Tabular) {}
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& run : runs) {
      const auto it = run.counters.find("items_per_second");
      if (run.aggregate_name == "median" && it != run.counters.end()) rate_[run.benchmark_name()] = it->second.value;
    }
    ConsoleReporter::ReportRuns(runs);
  }
  void print_ratios() const {
    const double bare = rate_of("BM_BareMjStep");
    if (bare <= 0.0) return;
    std::printf("ratio to bare mj_step: trial loop %.2f (target 0.9), whole trial with setup %.2f (target 0.85)\n",
                rate_of("BM_TrialLoop") / bare, rate_of("BM_DefaultTrial") / bare);
  }

 private:
  double rate_of(const std::string& prefix) const {
    for (const auto& [name, rate] : rate_) {
      if (name.rfind(prefix, 0) == 0) return rate;
    }
    return 0.0;
  }
  std::map<std::string, double> rate_;
};

int main(int argc, char** argv) {
  std::vector<char*> args(argv, argv + argc);
  char interleave[] = "--benchmark_enable_random_interleaving=true";
  args.insert(args.begin() + 1, interleave);
  argc = static_cast<int>(args.size());
  argv = args.data();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  reporter.print_ratios();
  benchmark::Shutdown();
  return 0;
}
