// Failures classified by what happened (failure.hpp), on constructed
// trials: the ball rolling away, the robot sliding off the ball's side, the
// body pitching off, a roll beyond the limit, and a loss no signal
// explains.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "trial/failure.hpp"

namespace scarab::experiments {
namespace {

constexpr double kStepS = 1.0 / 60.0;
constexpr double kReferencePitchDeg = -40.0;
constexpr std::size_t kWindowSteps = 90;  // trial.lost_ball_time_s (1.5 s) at 60 Hz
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
  const FailureSignals s = failure_signals(steps, kReferencePitchDeg, kWindowSteps);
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
  const FailureSignals s = failure_signals(steps, kReferencePitchDeg, kWindowSteps);
  EXPECT_NEAR(s.ball_aside_m, 0.4, 1e-9);
  EXPECT_LT(s.max_abs_roll_deg, 1e-12);
  std::string rule;
  EXPECT_EQ(classify_failure(TrialEnd::LostBall, s, kThresholds, &rule), Failure::FellSideways);
  EXPECT_EQ(rule, "ball 0.40 m aside (limit 0.30, >= ahead)");
  // Where both gaps grew past the offset, the larger decides.
  const auto both = trial(2.0, [](double t) { return XY{-0.18 * t, 0.0}; }, [](double t) { return XY{0.0, 0.2 * t}; },
                          level, 0.4);
  const FailureSignals b = failure_signals(both, kReferencePitchDeg, kWindowSteps);
  EXPECT_GT(b.ball_ahead_m, 0.3);
  EXPECT_GT(b.ball_aside_m, b.ball_ahead_m);
  EXPECT_EQ(classify_failure(TrialEnd::LostBall, b, kThresholds), Failure::FellSideways);
}

TEST(Failure, ARollBeyondTheLimitIsASidewaysFall) {
  const auto steps = trial(1.0, still, still, [](double t) { return XY{60.0 * t, kReferencePitchDeg}; });
  const FailureSignals s = failure_signals(steps, kReferencePitchDeg, kWindowSteps);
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
  const FailureSignals s = failure_signals(steps, kReferencePitchDeg, kWindowSteps);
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
  const FailureSignals s = failure_signals(steps, kReferencePitchDeg, kWindowSteps);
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
  const FailureSignals s = failure_signals(steps, kReferencePitchDeg, kWindowSteps);
  EXPECT_NEAR(s.ball_ahead_m, 0.6, 1e-9);
  EXPECT_NEAR(s.ball_aside_m, 0.0, 1e-9);
}

TEST(OffBallWindow, StandsOnGroundWhenTheGroundOutnumbersTheBallOverAWholeWindow) {
  OffBallWindow w(60);
  EXPECT_FALSE(w.stands_on_ground());
  EXPECT_EQ(w.ground_share(), 0.0);
  // On the ground only: not before the window has been watched whole.
  for (int k = 0; k < 59; ++k) {
    w.add(false, true);
    EXPECT_FALSE(w.full()) << k;
    EXPECT_FALSE(w.stands_on_ground()) << k;
  }
  w.add(false, true);
  EXPECT_TRUE(w.full());
  EXPECT_TRUE(w.stands_on_ground());
  EXPECT_DOUBLE_EQ(w.ground_share(), 1.0);
  EXPECT_DOUBLE_EQ(w.ball_share(), 0.0);
}

TEST(OffBallWindow, CountsOnlyTheLastWindowAndATieIsNotStanding) {
  OffBallWindow w(60);
  // 120 steps on the ball, then on the ground: the old steps leave the window.
  for (int k = 0; k < 120; ++k) w.add(true, false);
  EXPECT_FALSE(w.stands_on_ground());
  EXPECT_DOUBLE_EQ(w.ball_share(), 1.0);
  // 30 steps on the ground: 30 of the window's 60 steps each way, a tie.
  for (int k = 0; k < 30; ++k) w.add(false, true);
  EXPECT_DOUBLE_EQ(w.ground_share(), 0.5);
  EXPECT_DOUBLE_EQ(w.ball_share(), 0.5);
  EXPECT_FALSE(w.stands_on_ground());
  // One more: the ground has the majority.
  w.add(false, true);
  EXPECT_TRUE(w.stands_on_ground());
  // A robot that climbs back onto the ball is on it again once the ball
  // has the majority of the window.
  for (int k = 0; k < 31; ++k) w.add(true, false);
  EXPECT_FALSE(w.stands_on_ground());
}

TEST(OffBallWindow, AStepOnBothCountsForBoth) {
  // A middle foot on the ground in every step and a hind foot on the ball
  // in two of three: the ground has the majority.
  OffBallWindow w(30);
  for (int k = 0; k < 30; ++k) w.add(k % 3 != 0, true);
  EXPECT_DOUBLE_EQ(w.ground_share(), 1.0);
  EXPECT_NEAR(w.ball_share(), 2.0 / 3.0, 1e-12);
  EXPECT_TRUE(w.stands_on_ground());
  // Both in every step: a tie, not standing.
  OffBallWindow both(30);
  for (int k = 0; k < 30; ++k) both.add(true, true);
  EXPECT_FALSE(both.stands_on_ground());
}

TEST(OffBallWindow, NoFootOnTheBallForLongerThanTheWindowIsTheFirstRule) {
  OffBallWindow w(30);
  for (int k = 0; k < 30; ++k) w.add(false, false);  // feet in the air: not standing on the ground
  EXPECT_FALSE(w.off_ball_longer_than_window());
  EXPECT_FALSE(w.stands_on_ground());
  w.add(false, false);  // the 31st step without the ball
  EXPECT_TRUE(w.off_ball_longer_than_window());
  w.add(true, false);  // a touch resets it
  EXPECT_FALSE(w.off_ball_longer_than_window());
}

TEST(OffBallWindow, RefusesAnEmptyWindow) { EXPECT_THROW(OffBallWindow(0), std::invalid_argument); }

TEST(Failure, ARobotStandingOnTheGroundHasLostTheBall) {
  // The robot walks with the ball at its side: on the ball for its first
  // 91 steps, then, in the last window's 90, its middle and hind feet on
  // the ground in two steps of three and on the ball in the third. The
  // signals keep the last window's shares, not the whole trial's.
  auto steps = trial(3.0, [](double t) { return XY{-0.1 * t, 0.0}; }, [](double t) { return XY{-0.1 * t, 0.0}; },
                     level);
  ASSERT_EQ(steps.size(), 181u);
  for (std::size_t k = 91; k < steps.size(); ++k) {
    steps[k].robot_on_ball = (k - 91) % 3 == 0;
    steps[k].ball_legs_on_ground = (k - 91) % 3 != 0;
  }
  const FailureSignals s = failure_signals(steps, kReferencePitchDeg, kWindowSteps);
  EXPECT_NEAR(s.ball_legs_on_ground_share, 2.0 / 3.0, 1e-12);
  EXPECT_NEAR(s.ball_legs_on_ball_share, 1.0 / 3.0, 1e-12);
  std::string rule;
  EXPECT_EQ(classify_failure(TrialEnd::OnGround, s, kThresholds, &rule), Failure::LostBall);
  EXPECT_EQ(rule, "standing on the ground (67% of the window's steps; on the ball 33%); roll, ball offsets and pitch "
                  "within their limits");
  // Where a signal says how the robot left the ball, it names the kind.
  FailureSignals pitched = s;
  pitched.pitch_change_deg = 35.0;
  EXPECT_EQ(classify_failure(TrialEnd::OnGround, pitched, kThresholds, &rule), Failure::FellOffPitch);
}

TEST(Failure, ASharePercentRoundsHalfAwayFromZero) {
  EXPECT_EQ(share_percent(0.745), 75);  // 100 * 0.745 is 74.5: printf("%.0f") would give 74
  EXPECT_EQ(share_percent(0.125), 13);  // 12.5 exactly: away from zero, not to even (12)
  EXPECT_EQ(share_percent(0.0), 0);
  EXPECT_EQ(share_percent(1.0), 100);
}

TEST(Failure, EveryTrialEndHasItsOwnName) {
  for (std::size_t a = 0; a < kTrialEndNames.size(); ++a) {
    EXPECT_FALSE(kTrialEndNames[a].empty()) << a;
    for (std::size_t b = a + 1; b < kTrialEndNames.size(); ++b) EXPECT_NE(kTrialEndNames[a], kTrialEndNames[b]);
  }
  EXPECT_EQ(kTrialEndNames[static_cast<std::size_t>(TrialEnd::OnGround)], "on_ground");
  EXPECT_EQ(kTrialEndNames[static_cast<std::size_t>(TrialEnd::LostBall)], "lost_ball");
  EXPECT_EQ(kTrialEndNames[static_cast<std::size_t>(TrialEnd::TimeLimit)], "time_limit");
  EXPECT_EQ(kTrialEndNames[static_cast<std::size_t>(TrialEnd::Fell)], "fell");
}

}  // namespace
}  // namespace scarab::experiments
