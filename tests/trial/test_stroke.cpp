#include <gtest/gtest.h>

#include <cmath>

#include "core/controller.hpp"
#include "trial/stroke.hpp"
#include "trial/trial.hpp"
#include "support/alpha_legs.hpp"

namespace scarab::experiments {
namespace {
using namespace scarab::alpha;  // ALPHA's legs by name

/// Rolling: ALPHA's front legs on the ground.
PerLeg<bool> alpha_ground() { return ground_legs(supports_of(TaskKind::Rolling, alpha::layout())); }

/// A cycle of n steps, every leg in stance, each step's targets the
/// posture with `front_bc` added to both front BC joints, linearly from 0
/// to `front_bc` over the cycle.
ControllerCycle front_bc_sweep(const JointArray& posture, double front_bc, int n) {
  ControllerCycle c;
  c.period_s = 0.5;
  for (int k = 0; k < n; ++k) {
    JointArray t = posture;
    for (Leg leg : {Leg::L1, Leg::R1}) t[joint_index(leg, Joint::BC)] += front_bc * k / (n - 1);
    c.targets.push_back(t);
    StanceFlags all{};
    all.fill(true);
    all[index(Leg::L1)] = all[index(Leg::R1)] = k < n - 1;  // the wrap-around step is swing
    c.stance.push_back(all);
  }
  return c;
}

TEST(Stroke, FrontBcTowardsTheHeadWalksAwayFromTheBallAndTheOtherWayBack) {
  TrialRunner runner(default_scenario());
  const JointArray posture = rolling_posture(runner.resolved().controller, leg_layout(runner.resolved().robot));
  const auto forward = stance_strokes(runner.world(), front_bc_sweep(posture, 0.03, 10), alpha_ground());
  const auto backward = stance_strokes(runner.world(), front_bc_sweep(posture, -0.03, 10), alpha_ground());
  for (Leg leg : {Leg::L1, Leg::R1}) {
    EXPECT_GT(forward[index(leg)].along_m, 0.0005) << name(leg);
    EXPECT_NEAR(forward[index(leg)].along_m, -backward[index(leg)].along_m, 0.2 * forward[index(leg)].along_m);
    EXPECT_NEAR(forward[index(leg)].speed_mps, forward[index(leg)].along_m / 0.5, 1e-12);
  }
  // Legs whose targets do not change do not move.
  for (Leg leg : {Leg::L2, Leg::L3, Leg::R2, Leg::R3}) EXPECT_NEAR(forward[index(leg)].along_m, 0.0, 1e-12);
}

TEST(Stroke, MeasuringLeavesTheWorldAsItWas) {
  TrialRunner runner(default_scenario());
  const sim::Vec3 before = runner.world().torso_position();
  const double bc = runner.world().joint_angle(index(Leg::L1), Joint::BC);
  const JointArray posture = rolling_posture(runner.resolved().controller, leg_layout(runner.resolved().robot));
  stance_strokes(runner.world(), front_bc_sweep(posture, 0.3, 10), alpha_ground());
  EXPECT_EQ(runner.world().torso_position().x, before.x);
  EXPECT_EQ(runner.world().joint_angle(index(Leg::L1), Joint::BC), bc);
}

TEST(Stroke, ZeroAmplitudeMovesNoFootAndHalfTheAmplitudeAboutHalfTheStroke) {
  Scenario s = default_scenario();
  s.controller.motor.overall_amplitude_rad = 0.0;
  for (const auto& row : measure_stance_strokes(s).strokes) {
    for (const StanceStroke& leg : row) EXPECT_NEAR(leg.along_m, 0.0, 1e-9);
  }
  Scenario full = default_scenario();
  Scenario half = default_scenario();
  half.controller.motor.overall_amplitude_rad *= 0.5;
  const auto f = measure_stance_strokes(full).strokes[1];  // BC alone
  const auto h = measure_stance_strokes(half).strokes[1];
  // Only where the full swing stays inside the real robot's software
  // limits: the middle and hind BCs' (max 0.3714 and 0.1565 rad) clip
  // their swings, so half the amplitude gives more than half their stroke.
  TrialRunner runner(full);
  const LegLayout limits = leg_layout(runner.resolved().robot);
  const ControllerCycle cycle =
      controller_cycle(runner.resolved().controller, limits, runner.resolved().controller.roc.pitch_reference_deg);
  int compared = 0;
  for (Leg leg : kAllLegs) {
    const std::size_t bc = joint_index(leg, Joint::BC);
    bool clipped = false;
    for (const JointArray& t : cycle.targets) clipped |= t[bc] <= limits.joints[bc].min_rad || t[bc] >= limits.joints[bc].max_rad;
    if (clipped || std::abs(f[index(leg)].along_m) < 0.003) continue;  // clipped or too small to compare
    EXPECT_NEAR(h[index(leg)].along_m / f[index(leg)].along_m, 0.5, 0.15) << name(leg);
    ++compared;
  }
  EXPECT_EQ(compared, 2);  // the front legs
}

TEST(Stroke, ClearanceIsTheSwingLiftAndThePostureCarriesTheRobotsWeight) {
  TrialRunner runner(default_scenario());
  const JointArray posture = rolling_posture(runner.resolved().controller, leg_layout(runner.resolved().robot));
  // Two steps: stance in the posture, then swing with the front femurs raised.
  ControllerCycle c;
  c.period_s = 0.5;
  c.targets = {posture, posture};
  // The lab's convention: each joint turns about its own frame's x axis,
  // and CF < 0 raises the femur on both sides (the real robot's swing).
  for (Leg leg : {Leg::L1, Leg::R1}) c.targets[1][joint_index(leg, Joint::CF)] -= 0.2;
  StanceFlags stance{}, swing{};
  stance.fill(true);
  swing.fill(true);
  swing[index(Leg::L1)] = swing[index(Leg::R1)] = false;
  c.stance = {stance, swing};
  const auto strokes = stance_strokes(runner.world(), c, alpha_ground());
  EXPECT_GT(strokes[index(Leg::L1)].clearance_m, 0.01);
  EXPECT_NEAR(strokes[index(Leg::L1)].clearance_m, strokes[index(Leg::R1)].clearance_m, 0.005);
  const SettledPosture p = settled_posture(runner.world(), alpha::layout());
  double total = 0.0;
  for (double f : p.feet.normal_force_n) total += f;
  const double weight = runner.world().robot_mass_kg() * 9.81;
  EXPECT_GT(p.front_load_share, 0.0);
  EXPECT_LE(total, 1.05 * weight);  // the feet carry at most the robot (the body may lean on the ball)
  EXPECT_LT(p.pitch_deg, 0.0);      // head down
  // The ball started at rest at the origin; the settling robot moved it a
  // little (the default posture holds it: 1.9 cm on seed 1).
  const sim::Vec3 ball = runner.world().ball_position();
  EXPECT_DOUBLE_EQ(p.ball_drift_m, std::hypot(ball.x, ball.y));
  EXPECT_GT(p.ball_drift_m, 0.0);
  EXPECT_LT(p.ball_drift_m, 0.05);
}

TEST(Stroke, FrontFeetStaticsIsTheLeverRule) {
  // Ball contact at the origin, front feet on the line x = -0.5, the centre
  // of mass 0.2 m from the ball: the front feet carry 0.2 / 0.5 of it.
  const FrontFeetStatics s = front_feet_statics({-0.2, 0.03, 0.25}, {0.0, 0.0, 0.0}, {-0.5, 0.1, 0.0},
                                                {-0.5, -0.1, 0.0});
  EXPECT_NEAR(s.com_m, 0.2, 1e-12);
  EXPECT_NEAR(s.front_feet_m, 0.5, 1e-12);
  EXPECT_NEAR(s.front_share, 0.4, 1e-12);
  // The feet's order and the height of things do not matter; a centre of
  // mass beyond the front feet needs more than the whole weight on them.
  const FrontFeetStatics t = front_feet_statics({-0.6, 0.0, 0.9}, {0.0, 0.0, 0.0}, {-0.5, -0.1, 0.2},
                                                {-0.5, 0.1, 0.0});
  EXPECT_NEAR(t.front_feet_m, 0.5, 1e-12);
  EXPECT_NEAR(t.front_share, 1.2, 1e-12);
}

// The default posture meets the statics' assumptions (front feet the only
// ground contacts, the rest on the ball, nothing else pushing the ball):
// the measured load on the front feet is what the lever rule demands.
TEST(Stroke, SettledFrontLoadIsWhatTheStaticsDemand) {
  Scenario s = default_scenario();
  s.seed = 1;
  const StrokeReport report = measure_stance_strokes(s);
  const SettledPosture& p = report.posture;
  ASSERT_EQ(p.feet.contact[index(Leg::L1)], sim::FootContact::Ground);
  ASSERT_EQ(p.feet.contact[index(Leg::R1)], sim::FootContact::Ground);
  EXPECT_GT(p.statics.com_m, 0.0);
  EXPECT_GT(p.statics.front_feet_m, p.statics.com_m);
  EXPECT_NEAR(p.front_load_share, p.statics.front_share, 0.05);
}

TEST(Stroke, OnlyOneJointKindMovesInWithOnlyJoint) {
  ControllerCycle c;
  for (int k = 0; k < 4; ++k) {
    JointArray t{};
    for (std::size_t j = 0; j < kJointCount; ++j) t[j] = 0.1 * k + static_cast<double>(j);
    c.targets.push_back(t);
    c.stance.push_back({});
  }
  const ControllerCycle cf = with_only_joint(c, Joint::CF);
  for (Leg leg : kAllLegs) {
    const std::size_t bc = joint_index(leg, Joint::BC), cfj = joint_index(leg, Joint::CF);
    EXPECT_DOUBLE_EQ(cf.targets[0][bc], cf.targets[3][bc]);
    EXPECT_DOUBLE_EQ(cf.targets[0][bc], static_cast<double>(bc) + 0.15);  // the mean
    EXPECT_DOUBLE_EQ(cf.targets[3][cfj], c.targets[3][cfj]);
  }
}

}  // namespace
}  // namespace scarab::experiments

namespace scarab::experiments {
namespace {

std::array<sim::Vec3, kLegCount> feet_at(const sim::Vec3& front, const sim::Vec3& hind) {
  std::array<sim::Vec3, kLegCount> feet{};
  feet[index(Leg::L1)] = front;
  feet[index(Leg::L3)] = hind;
  return feet;
}

TEST(RealizedStroke, ATorsoMovingOverAPlantedFrontFootIsStrokeWithoutSlip) {
  RealizedStrokeMeter meter(alpha_ground(), kLegCount);
  StanceFlags stance{};
  stance[index(Leg::L1)] = true;
  const std::array<double, 4> level{1.0, 0.0, 0.0, 0.0};
  // Ball at the origin, torso at +x: the rolling direction is -x.
  meter.add({0.0, 0.0, 0.3}, level, {0.5, 0.0, 0.4}, feet_at({0.6, 0.1, 0.0}, {}), stance);
  meter.add({0.0, 0.0, 0.3}, level, {0.48, 0.0, 0.4}, feet_at({0.6, 0.1, 0.0}, {}), stance);
  EXPECT_NEAR(meter.stance_speed_mps(1.0)[index(Leg::L1)], 0.02, 1e-12);
  EXPECT_NEAR(meter.slip_speed_mps(1.0)[index(Leg::L1)], 0.0, 1e-12);
  EXPECT_NEAR(meter.stance_speed_mps(2.0)[index(Leg::L1)], 0.01, 1e-12);  // per second of trial
  // The same foot sliding 3 cm on the ground: slip.
  meter.add({0.0, 0.0, 0.3}, level, {0.48, 0.0, 0.4}, feet_at({0.63, 0.1, 0.0}, {}), stance);
  EXPECT_NEAR(meter.slip_speed_mps(1.0)[index(Leg::L1)], 0.03, 1e-12);
}

TEST(RealizedStroke, AFootCarriedByTheRollingBallDoesNotSlipAndOneLeftBehindDoes) {
  const double a = 0.05;  // rad the ball turns about y between the two steps
  const std::array<double, 4> level{1.0, 0.0, 0.0, 0.0};
  const std::array<double, 4> turned{std::cos(0.5 * a), 0.0, std::sin(0.5 * a), 0.0};
  const sim::Vec3 centre{0.0, 0.0, 0.3};
  const sim::Vec3 top{0.0, 0.0, 0.6};
  // Rotation about y by a carries the top point to (R sin a, 0, R cos a) from the centre.
  const sim::Vec3 carried{0.3 * std::sin(a), 0.0, 0.3 + 0.3 * std::cos(a)};
  StanceFlags stance{};
  stance[index(Leg::L3)] = true;
  RealizedStrokeMeter with_ball(alpha_ground(), kLegCount), left_behind(alpha_ground(), kLegCount);
  with_ball.add(centre, level, {0.5, 0.0, 0.4}, feet_at({}, top), stance);
  with_ball.add(centre, turned, {0.5, 0.0, 0.4}, feet_at({}, carried), stance);
  EXPECT_NEAR(with_ball.slip_speed_mps(1.0)[index(Leg::L3)], 0.0, 1e-9);
  left_behind.add(centre, level, {0.5, 0.0, 0.4}, feet_at({}, top), stance);
  left_behind.add(centre, turned, {0.5, 0.0, 0.4}, feet_at({}, top), stance);
  EXPECT_NEAR(left_behind.slip_speed_mps(1.0)[index(Leg::L3)], 0.3 * a, 1e-3);
  // Legs not in stance count nothing.
  EXPECT_EQ(with_ball.slip_speed_mps(1.0)[index(Leg::L2)], 0.0);
}

TEST(RealizedStroke, EveryTrialReportsItPerLeg) {
  Scenario s = default_scenario();
  s.trial.time_limit_s = 2.0;
  const TrialOutcome o = run_trial(s);
  // A leg that was never in stance has no stroke and no slip; a leg that
  // was has moved against its support (real feet slip a little).
  std::array<int, kLegCount> stance_steps{};
  for (const TrialSample& sample : o.samples) {
    const StanceFlags stance = stance_of(sample.contacts, supports_of(TaskKind::Rolling, alpha::layout()));
    for (Leg leg : kAllLegs) stance_steps[index(leg)] += stance[index(leg)] ? 1 : 0;
  }
  int legs_in_stance = 0;
  const FootContacts supports = supports_of(TaskKind::Rolling, alpha::layout());
  for (Leg leg : kAllLegs) {
    SCOPED_TRACE(std::string(name(leg)));
    // The front feet walk backward on the ground: a stroke of at least
    // 1 cm/s (7.1 and 7.4 cm/s on seed 1); a stroke reported as 0 fails.
    if (supports[index(leg)] == sim::FootContact::Ground) {
      EXPECT_GT(o.result.stance_speed_mps[index(leg)], 0.01);
    }
    if (stance_steps[index(leg)] == 0) {
      EXPECT_EQ(o.result.stance_speed_mps[index(leg)], 0.0);
      EXPECT_EQ(o.result.slip_speed_mps[index(leg)], 0.0);
    } else {
      ++legs_in_stance;
      EXPECT_TRUE(std::isfinite(o.result.stance_speed_mps[index(leg)]));
      EXPECT_GT(o.result.slip_speed_mps[index(leg)], 0.0);
    }
  }
  EXPECT_GE(legs_in_stance, 2);  // at least the front feet on the ground
}

}  // namespace
}  // namespace scarab::experiments
