// step() must not touch the heap: this binary counts every allocation
// (tests/support/allocation_counter.cpp) made while the controller steps.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "config/robot_yaml.hpp"
#include "core/controller.hpp"
#include "runtime/control_loop.hpp"
#include "runtime/plant_faults.hpp"
#include "support/alpha_legs.hpp"
#include "support/allocation_counter.hpp"

namespace scarab {
namespace {
using namespace scarab::alpha;  // ALPHA's legs by name

TEST(Allocation, CounterSeesAllocations) {
  const long before = scarab::testing::allocation_count();
  void* p = ::operator new(16);  // a direct call cannot be elided, a new-expression can
  ::operator delete(p);
  EXPECT_EQ(scarab::testing::allocation_count() - before, 1);
}

TEST(Allocation, StepMakesNoHeapAllocation) {
  for (ControllerVariant v : {ControllerVariant::Lcpg, ControllerVariant::LcpgRoc,
                              ControllerVariant::LcpgRoll, ControllerVariant::LcpgPitch}) {
    ControllerParams p;
    p.variant = v;
    BallRollingController c{p, alpha::layout()};
    const long before = scarab::testing::allocation_count();
    double sum = 0.0;
    for (int t = 0; t < 20000; ++t) {
      Observation obs{25.0 * std::sin(0.01 * t), 15.0 * std::cos(0.013 * t)};
      if (t % 97 == 0) obs.roll_deg = std::numeric_limits<double>::quiet_NaN();
      sum += c.step(obs)[0];
    }
    c.reset();
    EXPECT_EQ(scarab::testing::allocation_count() - before, 0) << "variant " << static_cast<int>(v);
    EXPECT_TRUE(std::isfinite(sum));
  }
}

/// A plant whose joints follow their goals, and an IMU that swings.
class EchoPlant final : public Plant {
 public:
  PlantReading read() override {
    ++reads_;
    PlantReading r;
    r.imu = {20.0 * std::sin(0.01 * reads_), -70.0 + 10.0 * std::cos(0.013 * reads_)};
    r.joint_angles_rad = angles_;
    return r;
  }
  void write(const JointArray& goals) override { angles_ = goals; }

 private:
  long reads_ = 0;
  JointArray angles_{};
};

TEST(Allocation, TheControlLoopAndItsFaultsTickWithoutTheHeap) {
  const RobotDescription robot = alpha_robot_description();
  ControllerParams params;
  runtime::LoopPlan plan;
  plan.ramp_s = 0.25;
  plan.pitch_reference_s = 0.5;
  plan.gait_steps = 20000;
  EchoPlant plant;
  runtime::ControlLatency latency(plant, 3);
  runtime::ImuDropout dropout(latency, 12, 200, plan.control_rate_hz);  // held past the silence, not lost
  SimulatedClock clock;
  runtime::ControlLoop loop(params, robot, plan);
  loop.start(JointArray{}, BodyGoals{}, 0.0);
  // Every phase: the ramp, the pitch reference (theta_r set in the
  // controller), the gait with its faults armed, the way back.
  const long before = scarab::testing::allocation_count();
  while (loop.phase() != runtime::Phase::Gait) loop.tick(dropout, clock);
  latency.arm();
  dropout.arm();
  while (loop.phase() == runtime::Phase::Gait) loop.tick(dropout, clock);
  while (!loop.done()) loop.tick(dropout, clock);
  EXPECT_EQ(scarab::testing::allocation_count() - before, 0);
  EXPECT_EQ(loop.gait_steps(), 20000);
  EXPECT_GT(loop.imu_hold_steps(), 0);
}

}  // namespace
}  // namespace scarab
