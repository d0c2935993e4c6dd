// Failures classified by what happened (failure.hpp), on constructed
// trials: the ball rolling away, the robot sliding off the ball's side, the
// body pitching off, a roll beyond the limit, and a loss no signal
// explains.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "trial/failure.hpp"

namespace scarab::experiments {
namespace {

constexpr double kStepS = 1.0 / 60.0;
constexpr double kReferencePitchDeg = -40.0;
constexpr double kWindowS = 1.5;  // trial.lost_ball_time_s
const FailureThresholds kThresholds{50.0, 0.3, 1.0, 30.0};

/// A trial of `seconds`: the ball starts 0.2 m from the body along -x (the
/// rolling direction) and moves by ball(t); the body by body(t); the
/// robot leaves the ball at `off_ball_s`.
template <class BallPath, class BodyPath, class Orientation>
std::vector<FailureSample> trial(double seconds, BallPath ball, BodyPath body, Orientation roll_pitch,
                                 double off_ball_s = 1e9) {
  std::vector<FailureSample> out;
  for (int k = 0; k * kStepS <= seconds; ++k) {
    const double t = k * kStepS;
    FailureSample s;
    s.time_s = t;
    const auto [bx, by] = ball(t);
    const auto [cx, cy] = body(t);
    s.ball_x = -0.2 + bx;
    s.ball_y = by;
    s.body_x = cx;
    s.body_y = cy;
    const auto [roll, pitch] = roll_pitch(t);
    s.roll_deg = roll;
    s.pitch_deg = pitch;
    s.robot_on_ball = t < off_ball_s;
    out.push_back(s);
  }
  return out;
}

using XY = std::pair<double, double>;
auto still = [](double) { return XY{0.0, 0.0}; };
auto level = [](double) { return XY{0.0, kReferencePitchDeg}; };

TEST(Failure, TheBallRunningAheadIsAFallOffInPitch) {
  // The ball rolls away along -x at 0.4 m/s, the robot follows at 0.2 m/s:
  // after 3 s the gap has grown by 0.6 m, two ball radii.
  const auto steps = trial(3.0, [](double t) { return XY{-0.4 * t, 0.0}; }, [](double t) { return XY{-0.2 * t, 0.0}; },
                           level, 1.4);
  const FailureSignals s = failure_signals(steps, kReferencePitchDeg, kWindowS);
  EXPECT_NEAR(s.ball_ahead_m, 0.6, 1e-9);
  EXPECT_NEAR(s.ball_aside_m, 0.0, 1e-12);
  EXPECT_NEAR(s.time_off_ball_s, 3.0 - 1.4, kStepS + 1e-9);
  std::string rule;
  EXPECT_EQ(classify_failure(TrialEnd::LostBall, s, kThresholds, &rule), Failure::FellOffPitch);
  EXPECT_EQ(rule, "ball 0.60 m ahead (limit 0.30)");
}

TEST(Failure, TheRobotLeavingTheBallToTheSideIsASidewaysFallEvenWithALevelRoll) {
  // The body slides 0.4 m across the rolling direction while its roll
  // stays under the limit.
  const auto steps = trial(2.0, still, [](double t) { return XY{0.0, 0.2 * t}; }, level, 0.4);
  const FailureSignals s = failure_signals(steps, kReferencePitchDeg, kWindowS);
  EXPECT_NEAR(s.ball_aside_m, 0.4, 1e-9);
  EXPECT_LT(s.max_abs_roll_deg, 1e-12);
  std::string rule;
  EXPECT_EQ(classify_failure(TrialEnd::LostBall, s, kThresholds, &rule), Failure::FellSideways);
  EXPECT_EQ(rule, "ball 0.40 m aside (limit 0.30, >= ahead)");
  // Where both gaps grew past the offset, the larger decides.
  const auto both = trial(2.0, [](double t) { return XY{-0.18 * t, 0.0}; }, [](double t) { return XY{0.0, 0.2 * t}; },
                          level, 0.4);
  const FailureSignals b = failure_signals(both, kReferencePitchDeg, kWindowS);
  EXPECT_GT(b.ball_ahead_m, 0.3);
  EXPECT_GT(b.ball_aside_m, b.ball_ahead_m);
  EXPECT_EQ(classify_failure(TrialEnd::LostBall, b, kThresholds), Failure::FellSideways);
}

TEST(Failure, ARollBeyondTheLimitIsASidewaysFall) {
  const auto steps = trial(1.0, still, still, [](double t) { return XY{60.0 * t, kReferencePitchDeg}; });
  const FailureSignals s = failure_signals(steps, kReferencePitchDeg, kWindowS);
  EXPECT_NEAR(s.max_abs_roll_deg, 60.0, 1.0);
  std::string rule;
  EXPECT_EQ(classify_failure(TrialEnd::RollBeyondLimit, s, kThresholds, &rule), Failure::FellSideways);
  EXPECT_EQ(rule, "roll 60.00 deg (limit 50.00)");
}

TEST(Failure, TheBodyPitchingOffIsAFallOffInPitch) {
  // The robot stands up off the ball: pitch from -40 to -5 degrees, the
  // ball barely moving, the body on the ground at the end.
  auto steps = trial(2.0, still, still, [](double t) { return XY{0.0, kReferencePitchDeg + 17.5 * t}; });
  steps.back().body_on_ground = true;
  const FailureSignals s = failure_signals(steps, kReferencePitchDeg, kWindowS);
  EXPECT_NEAR(s.pitch_change_deg, 35.0, 1e-9);
  EXPECT_TRUE(s.body_on_ground);
  std::string rule;
  EXPECT_EQ(classify_failure(TrialEnd::BodyOnGround, s, kThresholds, &rule), Failure::FellOffPitch);
  EXPECT_EQ(rule, "pitch 35.00 deg off its reference (limit 30.00)");
}

TEST(Failure, ALossNoSignalExplainsIsReportedAsSuch) {
  // The feet lose the ball while the robot and the ball stay together,
  // level and at the reference pitch.
  const auto steps = trial(2.0, [](double t) { return XY{-0.1 * t, 0.0}; }, [](double t) { return XY{-0.1 * t, 0.0}; },
                           level, 0.3);
  const FailureSignals s = failure_signals(steps, kReferencePitchDeg, kWindowS);
  std::string rule;
  EXPECT_EQ(classify_failure(TrialEnd::LostBall, s, kThresholds, &rule), Failure::LostBall);
  // The last sample on the ball is at 17 / 60 s, the last of all at 2 s.
  EXPECT_EQ(rule, "off the ball 1.72 s; roll, ball offsets and pitch within their limits");
  // The body on the ground that no signal explains says so.
  EXPECT_EQ(classify_failure(TrialEnd::BodyOnGround, s, kThresholds, &rule), Failure::LostBall);
  EXPECT_EQ(rule, "body on the ground; roll, ball offsets and pitch within their limits");
}

TEST(Failure, TheOtherEndsAreWhatTheirMonitorsSay) {
  const FailureSignals s;
  EXPECT_EQ(classify_failure(TrialEnd::Stalled, s, kThresholds), Failure::PushedInPlace);
  EXPECT_EQ(classify_failure(TrialEnd::TimeLimit, s, kThresholds), Failure::Timeout);
  EXPECT_EQ(classify_failure(TrialEnd::Unstable, s, kThresholds), Failure::SimUnstable);
  EXPECT_EQ(classify_failure(TrialEnd::Success, s, kThresholds), Failure::None);
  // Their monitors say why; no rule of the signals does.
  std::string rule = "left from before";
  EXPECT_EQ(classify_failure(TrialEnd::Stalled, s, kThresholds, &rule), Failure::PushedInPlace);
  EXPECT_TRUE(rule.empty());
}

TEST(Failure, TheRollingDirectionIsFromTheBodyToTheBallAtTheStart) {
  // The same run turned by 90 degrees (the ball 0.2 m along +y of the
  // body, rolling that way): the same signals.
  std::vector<FailureSample> steps;
  for (int k = 0; k <= 180; ++k) {
    const double t = k * kStepS;
    FailureSample s;
    s.time_s = t;
    s.ball_y = 0.2 + 0.4 * t;
    s.body_y = 0.2 * t;
    s.pitch_deg = kReferencePitchDeg;
    steps.push_back(s);
  }
  const FailureSignals s = failure_signals(steps, kReferencePitchDeg, kWindowS);
  EXPECT_NEAR(s.ball_ahead_m, 0.6, 1e-9);
  EXPECT_NEAR(s.ball_aside_m, 0.0, 1e-9);
}

TEST(OffBallWindow, StandsOnGroundWhenTheGroundOutnumbersTheBallOverAWholeWindow) {
  OffBallWindow w(1.0);
  EXPECT_FALSE(w.stands_on_ground());
  EXPECT_EQ(w.ground_share(), 0.0);
  // 0..1 s on the ground only: not before the window has been watched whole.
  for (int k = 0; k < 60; ++k) {
    w.add(k * kStepS, false, true);
    EXPECT_FALSE(w.full()) << k;
    EXPECT_FALSE(w.stands_on_ground()) << k;
  }
  w.add(60 * kStepS, false, true);
  EXPECT_TRUE(w.full());
  EXPECT_TRUE(w.stands_on_ground());
  EXPECT_DOUBLE_EQ(w.ground_share(), 1.0);
  EXPECT_DOUBLE_EQ(w.ball_share(), 0.0);
}

TEST(OffBallWindow, CountsOnlyTheLastWindowAndATieIsNotStanding) {
  OffBallWindow w(1.0);
  // 2 s on the ball, then on the ground: the old steps leave the window.
  int k = 0;
  for (; k <= 120; ++k) w.add(k * kStepS, true, false);
  EXPECT_FALSE(w.stands_on_ground());
  EXPECT_DOUBLE_EQ(w.ball_share(), 1.0);
  // 30 steps on the ground: 30 of the window's 60 steps each way, a tie.
  for (int n = 0; n < 30; ++n, ++k) w.add(k * kStepS, false, true);
  EXPECT_NEAR(w.ground_share(), 0.5, 1e-12);
  EXPECT_NEAR(w.ball_share(), 0.5, 1e-12);
  EXPECT_FALSE(w.stands_on_ground());
  // One more: the ground has the majority.
  w.add(k * kStepS, false, true);
  EXPECT_TRUE(w.stands_on_ground());
}

TEST(OffBallWindow, AStepOnBothCountsForBoth) {
  OffBallWindow w(0.5);
  // A hind foot on the ball and a middle foot on the ground in every step,
  // then the ground alone in one of three: the ball never loses the count.
  for (int k = 0; k <= 60; ++k) w.add(k * kStepS, k % 3 != 0, true);
  EXPECT_TRUE(w.full());
  EXPECT_DOUBLE_EQ(w.ground_share(), 1.0);
  EXPECT_GT(w.ball_share(), 0.6);
  EXPECT_TRUE(w.stands_on_ground());
  OffBallWindow both(0.5);
  for (int k = 0; k <= 60; ++k) both.add(k * kStepS, true, true);
  EXPECT_FALSE(both.stands_on_ground());
}

TEST(Failure, ARobotStandingOnTheGroundHasLostTheBall) {
  // The robot walks with the ball at its side, its middle and hind feet on
  // the ground in three steps of four and on the ball in one (a robot that
  // pushes it from the ground): the signals keep the last window's shares.
  auto steps = trial(3.0, [](double t) { return XY{-0.1 * t, 0.0}; }, [](double t) { return XY{-0.1 * t, 0.0}; },
                     level);
  for (std::size_t k = 0; k < steps.size(); ++k) {
    steps[k].robot_on_ball = k % 4 == 0;
    steps[k].ball_legs_on_ground = k % 4 != 0;
  }
  const FailureSignals s = failure_signals(steps, kReferencePitchDeg, kWindowS);
  EXPECT_NEAR(s.ball_legs_on_ground_share, 0.75, 0.02);
  EXPECT_NEAR(s.ball_legs_on_ball_share, 0.25, 0.02);
  std::string rule;
  EXPECT_EQ(classify_failure(TrialEnd::OnGround, s, kThresholds, &rule), Failure::LostBall);
  EXPECT_EQ(rule, "standing on the ground (74% of the window's steps; on the ball 26%); roll, ball offsets and pitch "
                  "within their limits");
  // Where a signal says how the robot left the ball, it names the kind.
  FailureSignals pitched = s;
  pitched.pitch_change_deg = 35.0;
  EXPECT_EQ(classify_failure(TrialEnd::OnGround, pitched, kThresholds, &rule), Failure::FellOffPitch);
}

}  // namespace
}  // namespace scarab::experiments
