// The one control loop on a scripted plant and a simulated clock: its
// phases and their lengths, the ramps, theta_r, the silent-IMU rule, stops
// and faults, and the tick deadlines; the fault decorators on their own.
// Every expected value follows from the plan's durations and the rules in
// runtime/control_loop.hpp, worked out in the comments.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "config/robot_yaml.hpp"
#include "core/safety.hpp"
#include "runtime/control_loop.hpp"
#include "runtime/plant_faults.hpp"
#include "support/alpha_legs.hpp"

namespace scarab::runtime {
namespace {
using namespace scarab::alpha;  // ALPHA's legs by name

constexpr double kRateHz = 60.0;
constexpr double kTickS = 1.0 / kRateHz;

/// A plant whose joints follow their goals at once, and whose IMU gives a
/// scripted pitch with a scripted age per read.
class ScriptedPlant final : public Plant {
 public:
  JointArray angles{};
  std::vector<JointArray> writes;
  std::vector<BodyGoals> body_writes;
  std::vector<double> pitches;  // per read; the last repeats
  double roll_deg = 0.0;        // every read's
  std::vector<double> ages;     // per read; 0 beyond the list
  long reads = 0;

  PlantReading read() override {
    PlantReading r;
    const std::size_t k = static_cast<std::size_t>(reads++);
    r.imu.roll_deg = roll_deg;
    r.imu.pitch_deg = pitches.empty() ? -70.0 : pitches[std::min(k, pitches.size() - 1)];
    r.imu_age_s = k < ages.size() ? ages[k] : 0.0;
    r.joint_angles_rad = angles;
    return r;
  }
  void write(const JointArray& goals) override {
    writes.push_back(goals);
    angles = goals;
  }
  void set_body_goals(const BodyGoals& goals) override { body_goals = goals; body_writes.push_back(goals); }
  BodyGoals body_goals{};
};

struct Rig {
  RobotDescription robot = alpha_robot_description();
  ControllerParams params;
  LoopPlan plan;
  ScriptedPlant plant;
  SimulatedClock clock;
  JointArray present{};
  BodyGoals body_present{};

  Rig() {
    plan.control_rate_hz = kRateHz;
    plan.ramp_s = 15 * kTickS;
    plan.pitch_reference_s = 60 * kTickS;
    plan.gait_steps = 30;
    // Each joint at the middle of its limits, the body joints off their holds.
    for (std::size_t k = 0; k < kJointCount; ++k) present[k] = 0.5 * (robot.leg_servos[k].min_rad + robot.leg_servos[k].max_rad);
    for (std::size_t j = 0; j < kBodyJointCount; ++j) body_present[j] = robot.body[j].hold_rad + 0.15;
    plant.angles = present;
  }
  /// Ticks until done (at most `limit` ticks); the phase of each tick.
  std::vector<Phase> run(ControlLoop& loop, long limit = 1000) {
    std::vector<Phase> phases;
    while (!loop.done() && static_cast<long>(phases.size()) < limit) phases.push_back(loop.tick(plant, clock).phase);
    return phases;
  }
};

long count(const std::vector<Phase>& phases, Phase p) { return std::count(phases.begin(), phases.end(), p); }

TEST(ControlLoop, RunsItsPhasesInOrderForTheirPlannedTicks) {
  Rig rig;
  ControlLoop loop(rig.params, rig.robot, rig.plan);
  loop.start(rig.present, rig.body_present, rig.clock.now_s());
  const std::vector<Phase> phases = rig.run(loop);
  ASSERT_EQ(phases.size(), 15u + 60u + 30u + 15u);
  EXPECT_EQ(count(phases, Phase::ToPosture), 15);
  EXPECT_EQ(count(phases, Phase::PitchReference), 60);
  EXPECT_EQ(count(phases, Phase::Gait), 30);
  EXPECT_EQ(count(phases, Phase::BackToPosture), 15);
  EXPECT_TRUE(std::is_sorted(phases.begin(), phases.end()));  // the enum's order is the phases'
  EXPECT_EQ(loop.gait_steps(), 30);
  EXPECT_EQ(loop.fault(), LoopFault::None);
  // One read and one write a tick, at the deadlines 0, 1/60, 2/60, ...
  EXPECT_EQ(rig.plant.reads, 120);
  EXPECT_EQ(rig.plant.writes.size(), 120u);
  EXPECT_NEAR(rig.clock.now_s(), 119 * kTickS, 1e-12);
}

TEST(ControlLoop, TheRampsAreStraightFromWhereTheJointsAreAndEndInThePosture) {
  Rig rig;
  rig.robot.safety.max_step_rad = 10.0;  // no rate limit: the ramp itself is seen
  ControlLoop loop(rig.params, rig.robot, rig.plan);
  loop.start(rig.present, rig.body_present, 0.0);
  rig.run(loop);
  const JointArray posture = loop.control().posture();
  for (int k = 0; k < 15; ++k) {
    const JointArray expected = interpolate(rig.present, posture, (k + 1) / 15.0);
    for (std::size_t j = 0; j < kJointCount; ++j) EXPECT_NEAR(rig.plant.writes[k][j], expected[j], 1e-12) << k << " " << j;
    for (std::size_t b = 0; b < kBodyJointCount; ++b) {
      const double hold = rig.robot.body[b].hold_rad;
      EXPECT_NEAR(rig.plant.body_writes[k][b], rig.body_present[b] + (k + 1) / 15.0 * (hold - rig.body_present[b]), 1e-12);
    }
  }
  // Held through the pitch reference; the way back ends in the posture too.
  for (int k = 15; k < 75; ++k) EXPECT_EQ(rig.plant.writes[k], posture) << k;
  EXPECT_EQ(rig.plant.writes.back(), posture);
  for (std::size_t b = 0; b < kBodyJointCount; ++b) EXPECT_EQ(rig.plant.body_writes.back()[b], rig.robot.body[b].hold_rad);
}

TEST(ControlLoop, ThetaRIsTheMeanPitchOfTheFreshSamplesOfTheHold) {
  Rig rig;
  // Reads 0-14 are the ramp's (pitch 0, not counted), 15-74 the hold's:
  // pitch 10 + k for the hold's k-th read, and its reads 15-24 silent.
  rig.plant.pitches.assign(15, 0.0);
  for (int k = 0; k < 60; ++k) rig.plant.pitches.push_back(10.0 + k);
  rig.plant.ages.assign(75, 0.0);
  for (int k = 15; k < 25; ++k) rig.plant.ages[k] = 0.5;  // silent (0.1 s < 0.5 s < 1 s)
  ControlLoop loop(rig.params, rig.robot, rig.plan);
  loop.start(rig.present, rig.body_present, 0.0);
  rig.run(loop);
  // The fresh samples are k = 10..59: mean pitch 10 + 34.5.
  EXPECT_DOUBLE_EQ(loop.pitch_reference_deg(), 44.5);
  EXPECT_DOUBLE_EQ(loop.control().controller().params().roc.pitch_reference_deg, 44.5);
}

TEST(ControlLoop, NoFreshSampleForThetaRIsAFaultAndTheWayBack) {
  Rig rig;
  rig.plant.ages.assign(200, std::numeric_limits<double>::infinity());
  ControlLoop loop(rig.params, rig.robot, rig.plan);
  loop.start(rig.present, rig.body_present, 0.0);
  const std::vector<Phase> phases = rig.run(loop);
  EXPECT_EQ(loop.fault(), LoopFault::NoImuForPitchReference);
  EXPECT_EQ(count(phases, Phase::Gait), 0);
  EXPECT_EQ(count(phases, Phase::BackToPosture), 15);
  EXPECT_DOUBLE_EQ(loop.pitch_reference_deg(), rig.params.roc.pitch_reference_deg);
}

// The hold's mean roll against the plan's limit: beyond it no gait and the
// way back; within it, or with no limit (a simulated trial's plan), the
// gait. NaN is beyond any limit that is set.
TEST(ControlLoop, AMeanRollBeyondThePlansLimitInTheHoldRefusesTheGait) {
  struct Case {
    double roll_deg, limit_deg;
    bool gait;
  };
  const double kInf = std::numeric_limits<double>::infinity();
  for (const Case c : {Case{19.9, 20.0, true}, Case{-20.0, 20.0, true}, Case{20.1, 20.0, false},
                       Case{-35.0, 20.0, false}, Case{70.0, kInf, true},
                       Case{std::nan(""), 20.0, false}, Case{std::nan(""), kInf, true}}) {
    Rig rig;
    rig.plant.roll_deg = c.roll_deg;
    rig.plan.max_reference_roll_deg = c.limit_deg;
    ControlLoop loop(rig.params, rig.robot, rig.plan);
    loop.start(rig.present, rig.body_present, 0.0);
    const std::vector<Phase> phases = rig.run(loop);
    EXPECT_EQ(count(phases, Phase::Gait), c.gait ? 30 : 0) << c.roll_deg;
    EXPECT_EQ(count(phases, Phase::BackToPosture), 15) << c.roll_deg;
    EXPECT_EQ(loop.fault(), c.gait ? LoopFault::None : LoopFault::TiltedForPitchReference) << c.roll_deg;
    if (!std::isnan(c.roll_deg)) {
      EXPECT_DOUBLE_EQ(loop.reference_roll_deg(), c.roll_deg);
    }
    if (!c.gait) {
      EXPECT_DOUBLE_EQ(loop.pitch_reference_deg(), rig.params.roc.pitch_reference_deg);  // not taken
    }
  }
  EXPECT_EQ(LoopPlan{}.max_reference_roll_deg, kInf);  // off unless a plan sets it
}

// The hold's mean pitch head up (> 0) against the plan's limit: a posture is
// level or head down, so beyond it no gait; head down however far, within
// it, or with no limit, the gait. NaN is beyond a limit that is set.
TEST(ControlLoop, AMeanPitchHeadUpBeyondThePlansLimitInTheHoldRefusesTheGait) {
  struct Case {
    double pitch_deg, limit_deg;
    bool gait;
  };
  const double kInf = std::numeric_limits<double>::infinity();
  for (const Case c : {Case{-70.0, 20.0, true}, Case{19.9, 20.0, true}, Case{20.0, 20.0, true},
                       Case{20.1, 20.0, false}, Case{45.0, 20.0, false}, Case{45.0, kInf, true},
                       Case{std::nan(""), 20.0, false}, Case{std::nan(""), kInf, true}}) {
    Rig rig;
    rig.plant.pitches = {c.pitch_deg};
    rig.plan.max_reference_head_up_deg = c.limit_deg;
    ControlLoop loop(rig.params, rig.robot, rig.plan);
    loop.start(rig.present, rig.body_present, 0.0);
    const std::vector<Phase> phases = rig.run(loop);
    EXPECT_EQ(count(phases, Phase::Gait), c.gait ? 30 : 0) << c.pitch_deg;
    EXPECT_EQ(loop.fault(), c.gait ? LoopFault::None : LoopFault::TiltedForPitchReference) << c.pitch_deg;
    if (!std::isnan(c.pitch_deg)) {
      EXPECT_DOUBLE_EQ(loop.reference_mean_pitch_deg(), c.pitch_deg);
    }
    if (!c.gait) {
      EXPECT_DOUBLE_EQ(loop.pitch_reference_deg(), rig.params.roc.pitch_reference_deg);  // not taken
    }
  }
  EXPECT_EQ(LoopPlan{}.max_reference_head_up_deg, kInf);  // off unless a plan sets it
}

TEST(ControlLoop, ASilentImuHoldsTheGaitALostOneEndsItWithTheFault) {
  Rig rig;
  rig.plan.pitch_reference_s = 0.0;  // the gait starts at read 15
  rig.plan.gait_steps = -1;
  // Half a tick off the tick boundaries, so that the counts are exact.
  rig.robot.safety.imu_silence_s = 6.5 * kTickS;
  rig.robot.safety.imu_lost_s = 60.5 * kTickS;
  // From gait step 10 on the IMU is silent, its age (k + 1) / 60 s at its
  // k-th silent read: fresh up to 6.5 ticks (k <= 5), held up to 60.5 (k <= 59),
  // lost at k = 60.
  rig.plant.ages.assign(15 + 10, 0.0);
  for (int k = 0; k < 100; ++k) rig.plant.ages.push_back((k + 1) * kTickS);
  ControlLoop loop(rig.params, rig.robot, rig.plan);
  loop.start(rig.present, rig.body_present, 0.0);
  const std::vector<Phase> phases = rig.run(loop);
  EXPECT_EQ(loop.fault(), LoopFault::ImuLost);
  EXPECT_NEAR(loop.lost_imu_age_s(), 61 * kTickS, 1e-12);
  EXPECT_EQ(loop.gait_steps(), 10 + 60);
  EXPECT_EQ(loop.imu_hold_steps(), 60 - 6);
  EXPECT_EQ(count(phases, Phase::Gait), 70);
  EXPECT_EQ(count(phases, Phase::BackToPosture), 15);  // the lost tick is the way back's first
  // While held the goals move to the posture, rate-limited, and stay there.
  const JointArray posture = loop.control().posture();
  EXPECT_EQ(rig.plant.writes[15 + 69], posture);
}

TEST(ControlLoop, AStopInAnyPhaseBeforeTheWayBackRampsBackFromTheLastGoals) {
  for (const long stop_after : {5L, 40L, 90L}) {  // in the ramp, the reference, the gait
    Rig rig;
    rig.plan.gait_steps = -1;
    rig.robot.safety.max_step_rad = 10.0;  // no rate limit: the ramp itself is seen
    ControlLoop loop(rig.params, rig.robot, rig.plan);
    loop.start(rig.present, rig.body_present, 0.0);
    for (long k = 0; k < stop_after; ++k) loop.tick(rig.plant, rig.clock);
    const JointArray last = rig.plant.writes.back();
    const BodyGoals last_body = rig.plant.body_writes.back();
    loop.stop();
    ASSERT_EQ(loop.phase(), Phase::BackToPosture) << stop_after;
    const std::vector<Phase> rest = rig.run(loop);
    EXPECT_EQ(rest.size(), 15u) << stop_after;
    loop.stop();  // nothing once done
    loop.return_after_fault();
    EXPECT_TRUE(loop.done());
    // Each step back is the straight ramp from the last goals (legs and
    // body joints) to the posture.
    const JointArray posture = loop.control().posture();
    for (int k = 0; k < 15; ++k) {
      const std::size_t n = static_cast<std::size_t>(stop_after + k);
      const JointArray expected = interpolate(last, posture, (k + 1) / 15.0);
      for (std::size_t j = 0; j < kJointCount; ++j) {
        EXPECT_NEAR(rig.plant.writes[n][j], expected[j], 1e-12) << stop_after << " " << k << " " << j;
      }
      for (std::size_t b = 0; b < kBodyJointCount; ++b) {
        const double hold = rig.robot.body[b].hold_rad;
        EXPECT_NEAR(rig.plant.body_writes[n][b], last_body[b] + (k + 1) / 15.0 * (hold - last_body[b]), 1e-12);
      }
    }
  }
}

TEST(ControlLoop, WithoutTheWayBackTheLoopIsDoneOnceInThePosture) {
  Rig rig;  // the robot's pose task
  rig.plan.pitch_reference_s = 0.0;
  rig.plan.gait_steps = 0;
  rig.plan.return_after_gait = false;
  ControlLoop loop(rig.params, rig.robot, rig.plan);
  loop.start(rig.present, rig.body_present, 0.0);
  const std::vector<Phase> phases = rig.run(loop);
  EXPECT_EQ(phases, std::vector<Phase>(15, Phase::ToPosture));
  EXPECT_EQ(loop.gait_steps(), 0);
}

TEST(ControlLoop, ALateTickIsNotCaughtUpInABurst) {
  Rig rig;
  ControlLoop loop(rig.params, rig.robot, rig.plan);
  SimulatedClock clock;
  loop.start(rig.present, rig.body_present, clock.now_s());
  std::vector<double> starts;
  for (int k = 0; k < 3; ++k) starts.push_back(loop.tick(rig.plant, clock).start_s);
  clock.advance(5 * kTickS);  // the process was descheduled for five periods
  for (int k = 0; k < 3; ++k) starts.push_back(loop.tick(rig.plant, clock).start_s);
  // After the gap the next tick starts at once, the ones after it a period apart.
  EXPECT_NEAR(starts[4] - starts[3], kTickS, 1e-9);
  EXPECT_NEAR(starts[5] - starts[4], kTickS, 1e-9);
  EXPECT_GT(starts[3] - starts[2], 5 * kTickS);
}

TEST(PlantFaults, ImuDropoutRepeatsTheLastReadingForItsStepsEveryPeriodFromArm) {
  ScriptedPlant inner;
  for (int k = 0; k < 40; ++k) inner.pitches.push_back(k);
  ImuDropout dropout(inner, 3, 10, kRateHz);
  for (int k = 0; k < 5; ++k) EXPECT_EQ(dropout.read().imu.pitch_deg, k);  // before arm(): untouched
  dropout.arm();  // read 5 is the dropout's step 0
  std::vector<double> seen, ages;
  for (int k = 0; k < 25; ++k) {
    const PlantReading r = dropout.read();
    seen.push_back(r.imu.pitch_deg);
    ages.push_back(r.imu_age_s);
  }
  for (int k : {0, 5, 9, 13, 19, 23, 24}) EXPECT_EQ(seen[k], 5.0 + k) << k;
  for (int k : {10, 11, 12}) EXPECT_EQ(seen[k], 5.0 + 9) << k;  // held at the last reading before
  for (int k : {20, 21, 22}) EXPECT_EQ(seen[k], 5.0 + 19) << k;
  EXPECT_NEAR(ages[10], 1 * kTickS, 1e-12);
  EXPECT_NEAR(ages[12], 3 * kTickS, 1e-12);
  EXPECT_EQ(ages[13], 0.0);
  ScriptedPlant other;
  ImuDropout off(other, 0, 10, kRateHz);
  off.arm();
  for (int k = 0; k < 25; ++k) EXPECT_EQ(off.read().imu_age_s, 0.0);
}

TEST(PlantFaults, ControlLatencyDeliversEachGoalThatManyWritesLate) {
  ScriptedPlant inner;
  ControlLatency latency(inner, 3);
  auto goals = [](double v) {
    JointArray g{};
    g.fill(v);
    return g;
  };
  latency.write(goals(-1.0));  // before arm(): passes, and is what is held
  latency.arm();
  for (int k = 0; k < 10; ++k) latency.write(goals(k));
  ASSERT_EQ(inner.writes.size(), 11u);
  for (int k = 1; k <= 3; ++k) EXPECT_EQ(inner.writes[k][0], -1.0) << k;
  for (int k = 4; k <= 10; ++k) EXPECT_EQ(inner.writes[k][0], k - 4) << k;
  ScriptedPlant direct;
  ControlLatency none(direct, 0);
  none.arm();
  none.write(goals(2.0));
  EXPECT_EQ(direct.writes.back()[0], 2.0);
}

}  // namespace
}  // namespace scarab::runtime
