// Time of one control step of the whole controller, per robot: ALPHA (six
// legs, 18 joints) and the quadruped (configs/robots/alpha-quadruped.yaml,
// four legs, 12 joints).
//   build/bin/bench_controller
#include <benchmark/benchmark.h>

#include <cmath>
#include <string>

#include "config/robot_yaml.hpp"
#include "core/controller.hpp"

namespace {

const scarab::RobotDescription& quadruped() {
  static const scarab::RobotDescription robot =
      scarab::config::load_robot_file(std::string(SCARAB_CONFIGS_DIR) + "/robots/alpha-quadruped.yaml");
  return robot;
}

void run_steps(benchmark::State& state, scarab::ControllerVariant variant, const scarab::RobotDescription& robot) {
  scarab::ControllerParams params;
  params.variant = variant;
  scarab::BallRollingController controller(params, scarab::leg_layout(robot));
  long t = 0;
  for (auto _ : state) {
    // A moving IMU so that ROC's pathways are exercised, not constant-folded.
    const scarab::Observation obs{18.0 * std::sin(0.01 * t), 12.0 * std::cos(0.007 * t)};
    benchmark::DoNotOptimize(controller.step(obs).data());
    ++t;
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_ControllerStep_LcpgRoc(benchmark::State& state) {
  run_steps(state, scarab::ControllerVariant::LcpgRoc, scarab::alpha_robot_description());
}
void BM_ControllerStep_Lcpg(benchmark::State& state) {
  run_steps(state, scarab::ControllerVariant::Lcpg, scarab::alpha_robot_description());
}
void BM_ControllerStep_Quadruped_LcpgRoc(benchmark::State& state) {
  run_steps(state, scarab::ControllerVariant::LcpgRoc, quadruped());
}

BENCHMARK(BM_ControllerStep_LcpgRoc);
BENCHMARK(BM_ControllerStep_Lcpg);
BENCHMARK(BM_ControllerStep_Quadruped_LcpgRoc);

}  // namespace

BENCHMARK_MAIN();
