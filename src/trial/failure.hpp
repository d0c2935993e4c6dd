#pragma once
// How a trial failed, classified by what happened (paper Fig. 2F: fell off
// the ball in pitch, tilted and fell sideways, pushed the ball in place),
// each kind from a measured signal that result.json keeps
// ("failure_signals"). A monitor ends the trial (the roll beyond its limit,
// no foot on the ball for a while, the body on the ground, no progress, the
// time limit); what the robot and the ball did by then decides the kind:
//   fell_sideways   the roll beyond its limit, or the robot left the ball
//                   to the side (its offset across the rolling direction
//                   grew by fall_offset_ball_radii ball radii);
//   fell_off_pitch  the ball ran ahead of the robot along the rolling
//                   direction (the gap grew by as much), or the body
//                   pitched off (its pitch changed by pitch_off_deg from
//                   the pitch reference);
//   lost_ball       the robot lost the ball and none of these says how:
//                   reported as such, not folded into another kind.
// Pushed in place, timeout, an unstable simulation and a lost IMU (silent
// beyond the robot file's imu_lost_s: the fault the robot exits 3 on) are
// what their monitors say.
#include <array>
#include <string_view>
#include <string>
#include <vector>

namespace scarab::experiments {

/// The walking task's own: fell_over (tipped beyond the roll or pitch
/// limit, or the body on the ground) and stalled (no progress).
enum class Failure {
  None, FellOffPitch, FellSideways, PushedInPlace, SimUnstable, Timeout, LostBall, ImuLost, FellOver, Stalled
};
inline constexpr std::array<std::string_view, 10> kFailureNames = {
    "none",    "fell_off_pitch", "fell_sideways", "pushed_in_place", "sim_unstable",
    "timeout", "lost_ball",      "imu_lost",      "fell_over",       "stalled"};

/// What ended the trial (Fell: the walking task's fall).
enum class TrialEnd {
  Running, Success, RollBeyondLimit, LostBall, BodyOnGround, Stalled, TimeLimit, Unstable, ImuLost, Fell
};

/// The signals a failure is classified by, measured over the trial's
/// control steps (m, degrees, s).
struct FailureSignals {
  double max_abs_roll_deg = 0.0;  ///< over the trial
  double end_roll_deg = 0.0;      ///< at its last step
  double end_pitch_deg = 0.0;
  /// End pitch minus the pitch reference theta_r.
  double pitch_change_deg = 0.0;
  /// How much farther ahead of the body the ball is along the rolling
  /// direction (from the body to the ball at the start) than at the
  /// start, m: > 0 the ball ran away from the robot.
  double ball_ahead_m = 0.0;
  /// How much the body's offset from the ball across the rolling direction
  /// grew, m (absolute).
  double ball_aside_m = 0.0;
  /// Since a middle or hind foot last touched the ball, at the end, s.
  double time_off_ball_s = 0.0;
  bool body_on_ground = false;  ///< at the end
};

/// Positions at one control step, world frame (m), and the orientation.
struct FailureSample {
  double time_s = 0.0;
  double ball_x = 0.0, ball_y = 0.0;
  double body_x = 0.0, body_y = 0.0;
  double roll_deg = 0.0, pitch_deg = 0.0;
  bool robot_on_ball = false;
  bool body_on_ground = false;
};

/// The signals of a trial's control steps (first: the gait's start).
FailureSignals failure_signals(const std::vector<FailureSample>& steps, double pitch_reference_deg);

struct FailureThresholds {
  double sideways_roll_deg = 50.0;
  double ball_radius_m = 0.3;
  double fall_offset_ball_radii = 1.0;
  double pitch_off_deg = 30.0;
};

/// The failure of a trial that ended as `end`, from its signals; None for
/// a success or a trial still running. Where the signals decide the kind,
/// `rule` (if given) receives the rule that did, in one line with its
/// numbers (e.g. "roll 50.21 deg (limit 50.00)"); else it is left empty.
Failure classify_failure(TrialEnd end, const FailureSignals& signals, const FailureThresholds& thresholds,
                         std::string* rule = nullptr);

}  // namespace scarab::experiments
