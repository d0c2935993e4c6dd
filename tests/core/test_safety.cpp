#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "config/robot_yaml.hpp"
#include "core/plant.hpp"
#include "core/robot_description.hpp"
#include "core/safety.hpp"
#include "support/alpha_legs.hpp"

namespace scarab {
namespace {
using namespace scarab::alpha;  // ALPHA's legs by name

TEST(RobotDescription, AlphaDefaultsAreTheLabsWiringAndValid) {
  const RobotDescription r = alpha_robot_description();
  EXPECT_EQ(validate(r), "");
  EXPECT_EQ(r.baud, 4000000);
  // 10 k + j: left front k = 5, right hind k = 2, left middle k = 3.
  EXPECT_EQ(r.leg_servos[joint_index(Leg::L1, Joint::BC)].id, 51);
  EXPECT_EQ(r.leg_servos[joint_index(Leg::R3, Joint::FT)].id, 23);
  EXPECT_EQ(r.leg_servos[joint_index(Leg::L2, Joint::CF)].id, 32);
  EXPECT_EQ(r.body[0].servo.id, 71);
  EXPECT_DOUBLE_EQ(r.leg_servos[joint_index(Leg::R1, Joint::CF)].min_rad, -1.8078);  // the authors' dungBeetleController.h
  EXPECT_DOUBLE_EQ(r.leg_servos[joint_index(Leg::L3, Joint::BC)].min_rad, -1.2860);
  EXPECT_EQ(r.body[1].model_joint, "TA");  // the transversal joint is the lab model's TA
  EXPECT_EQ(r.servo_settings.operating_mode, 5);
  EXPECT_EQ(r.servo_settings.profile_velocity, 200);
  EXPECT_EQ(r.servo_settings.profile_acceleration, 50);
  EXPECT_NEAR(profile_velocity_radps(r.servo_settings), 4.796, 1e-3);  // 200 x 0.229 rev/min
  EXPECT_NEAR(profile_acceleration_radps2(r.servo_settings), 18.72, 0.01);  // 50 x 214.577 rev/min^2
}

TEST(RobotDescription, ValidateNamesTheProblem) {
  RobotDescription r = alpha_robot_description();
  r.leg_servos[joint_index(Leg::R2, Joint::BC)].id = 51;
  EXPECT_NE(validate(r).find("joints.R2.BC.id: 51 is also joints.L1.BC"), std::string::npos) << validate(r);
  r = alpha_robot_description();
  r.leg_servos[0].min_rad = 2.0;
  EXPECT_NE(validate(r).find("joints.L1.BC.min_rad"), std::string::npos);
  r = alpha_robot_description();
  r.leg_servos[0].zero_offset_rad = 2.0;  // 1.556 + 2 is beyond the servo's +pi
  EXPECT_NE(validate(r).find("outside the servo's range"), std::string::npos);
  r = alpha_robot_description();
  r.body[2].hold_rad = 1.0;
  EXPECT_NE(validate(r).find("body.head.hold_rad"), std::string::npos);
}

TEST(RobotDescription, DirectionAndZeroOffset) {
  ServoJoint j;
  j.direction = -1;
  j.zero_offset_rad = 0.25;
  EXPECT_DOUBLE_EQ(servo_angle_rad(j, 0.5), -0.25);
  EXPECT_DOUBLE_EQ(joint_angle_rad(j, servo_angle_rad(j, 0.3)), 0.3);
}

TEST(TargetGuard, NeverOutsideTheLimitsNeverTooFast) {
  const RobotDescription r = alpha_robot_description();
  TargetGuard guard(leg_layout(r), 0.1);
  JointArray present{};
  for (std::size_t k = 0; k < kJointCount; ++k) present[k] = 0.5 * (r.leg_servos[k].min_rad + r.leg_servos[k].max_rad);
  present[0] = 5.0;  // a reading beyond the limit starts at the limit
  guard.start_from(present);
  EXPECT_DOUBLE_EQ(guard.last()[0], r.leg_servos[0].max_rad);
  JointArray wild{};
  wild.fill(100.0);
  wild[1] = std::nan("");
  JointArray previous = guard.last();
  for (int step = 0; step < 100; ++step) {
    const JointArray& goal = guard.apply(wild);
    for (std::size_t k = 0; k < kJointCount; ++k) {
      EXPECT_LE(goal[k], r.leg_servos[k].max_rad);
      EXPECT_GE(goal[k], r.leg_servos[k].min_rad);
      EXPECT_LE(std::fabs(goal[k] - previous[k]), 0.1 + 1e-12);
    }
    previous = goal;
  }
  EXPECT_DOUBLE_EQ(guard.last()[1], present[1]);  // NaN held the goal
  EXPECT_DOUBLE_EQ(guard.last()[2], r.leg_servos[2].max_rad);
  EXPECT_EQ(guard.limited_steps(), 100);
}

/// Eighteen joints with limits [-1, 1] rad, but joint 4 (L2.CF) with the
/// real front CF's [-1.808, -0.549], which does not contain 0.
LegLayout unit_limits() {
  LegLayout legs = alpha::layout();
  for (ServoJoint& j : legs.joints) {
    j.min_rad = -1.0;
    j.max_rad = 1.0;
  }
  legs.joints[4].min_rad = -1.808;
  legs.joints[4].max_rad = -0.549;
  return legs;
}

// Step sizes that are exact binary fractions, so that "exactly one step"
// is exact in floating point too.
constexpr double kStep = 0.25;

TEST(ImuStatus, FreshUpToTheSilenceThenSilentUpToLostThenLost) {
  SafetyLimits limits;
  limits.imu_silence_s = 0.25;  // both exact in binary
  limits.imu_lost_s = 1.0;
  EXPECT_EQ(imu_status(0.0, limits), ImuStatus::Fresh);
  EXPECT_EQ(imu_status(0.25, limits), ImuStatus::Fresh);  // "silent for longer than", not "as long as"
  EXPECT_EQ(imu_status(std::nextafter(0.25, 1.0), limits), ImuStatus::Silent);
  EXPECT_EQ(imu_status(1.0, limits), ImuStatus::Silent);
  EXPECT_EQ(imu_status(std::nextafter(1.0, 2.0), limits), ImuStatus::Lost);
  EXPECT_EQ(imu_status(std::numeric_limits<double>::infinity(), limits), ImuStatus::Lost);  // no sample yet
  EXPECT_EQ(imu_status(std::numeric_limits<double>::quiet_NaN(), limits), ImuStatus::Lost);
}

TEST(TargetGuard, GuardsOnlyTheRobotsJoints) {
  LegLayout four = unit_limits();
  four.count = 4;  // 12 joints; the rest of a JointArray is no joint
  TargetGuard guard(four, kStep);
  guard.start_from(JointArray{});
  JointArray far{};
  far.fill(100.0);
  const JointArray& goal = guard.apply(far);
  for (std::size_t k = 0; k < 12; ++k) EXPECT_NE(goal[k], 0.0) << k;  // moved (or clamped into its limits)
  for (std::size_t k = 12; k < kMaxJoints; ++k) EXPECT_EQ(goal[k], 0.0) << k;
}

TEST(TargetGuard, AGoalMovingDownIsLimitedToOneStepPerControlStep) {
  TargetGuard guard(unit_limits(), kStep);
  JointArray start{};
  start[4] = -0.75;
  guard.start_from(start);
  JointArray down{};
  down.fill(-100.0);
  // -100 is clamped to -1 (-1.808 for joint 4), then approached from the
  // start 0.25 rad a step: 0 -> -0.25 -> -0.5 -> -0.75 -> -1 -> -1.
  // Joint 4 from -0.75: -1.0, -1.25, -1.5, -1.75, then its limit -1.808.
  const double expected[] = {-0.25, -0.5, -0.75, -1.0, -1.0};
  const double expected_joint4[] = {-1.0, -1.25, -1.5, -1.75, -1.808};
  for (std::size_t n = 0; n < std::size(expected); ++n) {
    const JointArray& goal = guard.apply(down);
    EXPECT_EQ(goal[0], expected[n]) << n;
    EXPECT_EQ(goal[17], expected[n]) << n;
    EXPECT_EQ(goal[4], expected_joint4[n]) << n;
  }
  EXPECT_EQ(guard.limited_steps(), 5);  // clamped every step (-100 is outside)
}

TEST(TargetGuard, AGoalInsideTheLimitsAndTheRateIsSentExactlyAndNotCounted) {
  TargetGuard guard(unit_limits(), kStep);
  JointArray start{};
  start[4] = -0.6;
  guard.start_from(start);
  JointArray wanted{};
  for (std::size_t k = 0; k < kJointCount; ++k) wanted[k] = 0.1 + 0.001 * static_cast<double>(k);
  wanted[4] = -0.7;
  const JointArray& goal = guard.apply(wanted);
  for (std::size_t k = 0; k < kJointCount; ++k) EXPECT_EQ(goal[k], wanted[k]) << k;
  EXPECT_EQ(guard.limited_steps(), 0);
  // The limit itself is inside the limits: not clamped, not counted.
  wanted.fill(0.0);
  wanted[0] = 0.25;
  wanted[4] = -0.549;
  guard.apply(wanted);
  EXPECT_EQ(guard.last()[4], -0.549);
  EXPECT_EQ(guard.limited_steps(), 0);
}

TEST(TargetGuard, AChangeOfExactlyOneStepPassesOneBeyondIsLimited) {
  TargetGuard guard(unit_limits(), kStep);
  JointArray start{};
  start[4] = -0.75;
  guard.start_from(start);
  JointArray wanted = start;
  wanted[0] = kStep;  // exactly max_step from 0: allowed, not counted
  EXPECT_EQ(guard.apply(wanted)[0], kStep);
  EXPECT_EQ(guard.limited_steps(), 0);
  wanted[0] = 2.0 * kStep + 1.0 / 1024.0;  // one step and 1/1024 rad more
  EXPECT_EQ(guard.apply(wanted)[0], 2.0 * kStep);
  EXPECT_EQ(guard.limited_steps(), 1);
  wanted[0] = 1.0 + 1.0 / 1024.0;  // beyond the limit: clamped to 1 (and a step away)
  EXPECT_EQ(guard.apply(wanted)[0], 3.0 * kStep);
  EXPECT_EQ(guard.apply(wanted)[0], 1.0);
  EXPECT_EQ(guard.limited_steps(), 3);
}

TEST(TargetGuard, ANonFiniteStartReadingStartsAtZeroClampedIntoTheLimits) {
  TargetGuard guard(unit_limits(), kStep);
  JointArray start{};
  start[0] = std::nan("");
  start[1] = std::numeric_limits<double>::infinity();
  start[4] = -std::numeric_limits<double>::infinity();
  guard.start_from(start);
  EXPECT_EQ(guard.last()[0], 0.0);
  EXPECT_EQ(guard.last()[1], 0.0);   // not the +1 limit an infinite reading would clamp to
  EXPECT_EQ(guard.last()[4], -0.549);  // 0 is outside [-1.808, -0.549]: its nearer end
  // From there every goal is rate-limited as usual.
  JointArray wanted{};
  wanted.fill(1.0);
  wanted[4] = -1.808;
  const JointArray& goal = guard.apply(wanted);
  EXPECT_EQ(goal[0], kStep);
  EXPECT_EQ(goal[4], -0.549 - kStep);
}

TEST(TargetGuard, MustStartFromMeasuredPositions) {
  TargetGuard guard(alpha::layout(), 0.1);
  EXPECT_THROW(guard.apply(JointArray{}), std::logic_error);
  EXPECT_THROW(TargetGuard(alpha::layout(), 0.0), std::invalid_argument);
}

TEST(TargetGuard, Interpolate) {
  JointArray a{}, b{};
  b.fill(1.0);
  EXPECT_DOUBLE_EQ(interpolate(a, b, 0.25)[5], 0.25);
  EXPECT_DOUBLE_EQ(interpolate(a, b, 2.0)[5], 1.0);
  // A fraction below 0 gives the start, not a point behind it.
  a.fill(0.5);
  EXPECT_EQ(interpolate(a, b, -0.5)[5], 0.5);
  EXPECT_EQ(interpolate(a, b, -0.5)[17], 0.5);
}

}  // namespace
}  // namespace scarab

namespace scarab {
namespace {
using namespace scarab::alpha;  // ALPHA's legs by name

TEST(ControlStep, AnActionActsThroughTheGuardAndOnlyInTheGait) {
  const ControllerParams params;
  const LegLayout& legs = alpha::layout();
  const double max_step = 0.9;
  ControlStep plain(params, legs, max_step), offset(params, legs, max_step), goals(params, legs, max_step);
  BallRollingController reference(params, legs);
  PlantReading reading;
  for (ControlStep* c : {&plain, &offset, &goals}) c->start(c->posture());
  GaitAction add;
  add.kind = ActionKind::TargetOffsets;
  add.values[joint_index(Leg::L1, Joint::CF)] = 0.1;
  offset.set_action(add);
  GaitAction beyond;
  beyond.kind = ActionKind::JointGoals;
  beyond.values.fill(10.0);
  goals.set_action(beyond);
  TargetGuard guard(legs, max_step);
  guard.start_from(plain.posture());
  JointArray goal_before = goals.posture();
  for (int t = 0; t < 200; ++t) {
    reading.imu = {5.0 * std::sin(0.05 * t), -40.0};
    const JointArray expected = guard.apply(reference.step(reading.imu));
    const JointArray& q = plain.step(reading);
    ASSERT_EQ(q, expected) << t;  // no action: the controller through the guard, bit for bit
    const JointArray& o = offset.step(reading);
    const std::size_t cf = joint_index(Leg::L1, Joint::CF);
    EXPECT_NEAR(o[cf], std::min(q[cf] + 0.1, legs.joints[cf].max_rad), 1e-12) << t;
    EXPECT_EQ(o[joint_index(Leg::R1, Joint::CF)], q[joint_index(Leg::R1, Joint::CF)]) << t;
    // Goals of 10 rad: each joint climbs to its upper limit by the rate
    // limit a step and stays there (from the posture no upper limit is
    // more than 3 steps away).
    const JointArray before = goal_before;
    const JointArray& g = goals.step(reading);
    goal_before = g;
    for (std::size_t k = 0; k < legs.joint_count(); ++k) {
      ASSERT_NEAR(g[k], std::min(before[k] + max_step, legs.joints[k].max_rad), 1e-12) << k << " at " << t;
      if (t >= 3) {
        ASSERT_EQ(g[k], legs.joints[k].max_rad) << k << " at " << t;
      }
    }
  }
  // Held (a silent IMU): the posture, whatever the action.
  for (int t = 0; t < 100; ++t) goals.step(reading, /*gait=*/false);
  EXPECT_EQ(goals.step(reading, false), goals.posture());
}

}  // namespace
}  // namespace scarab
