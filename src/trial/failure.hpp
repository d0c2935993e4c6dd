#pragma once
// How a trial failed, classified by what happened (paper Fig. 2F: fell off
// the ball in pitch, tilted and fell sideways, pushed the ball in place),
// each kind from a measured signal that result.json keeps
// ("failure_signals"). A monitor ends the trial (the roll beyond its limit,
// no foot on the ball for a while, its feet on the ground instead, the body
// on the ground, no progress, the time limit); what the robot and the ball
// did by then decides the kind:
//   fell_sideways   the roll beyond its limit, or the robot left the ball
//                   to the side (its offset across the rolling direction
//                   grew by fall_offset_ball_radii ball radii);
//   fell_off_pitch  the ball ran ahead of the robot along the rolling
//                   direction (the gap grew by as much), or the body
//                   pitched off (its pitch changed by pitch_off_deg from
//                   the pitch reference);
//   lost_ball       the robot lost the ball and none of these says how:
//                   reported as such, not folded into another kind.
// The robot has lost the ball when no leg that walks on it has touched it
// for trial.lost_ball_time_s, or when, over as many control steps, those
// legs stood on the ground in more of them than on the ball
// (OffBallWindow): a robot that walks on the ground and shoves the ball
// with a hind foot is not rolling it.
// Pushed in place, timeout, an unstable simulation and a lost IMU (silent
// beyond the robot file's imu_lost_s: the fault the robot exits 3 on) are
// what their monitors say.
#include <array>
#include <cstddef>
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

/// What ended the trial, the monitor's (Fell: the walking task's fall;
/// OnGround: the legs that walk on the ball stood on the ground more than
/// on it, OffBallWindow::stands_on_ground). result.json's "ended_by".
enum class TrialEnd {
  Running, Success, RollBeyondLimit, LostBall, OnGround, BodyOnGround, Stalled, TimeLimit, Unstable, ImuLost, Fell
};
inline constexpr std::array<std::string_view, 11> kTrialEndNames = {
    "running",        "success", "roll_beyond_limit", "lost_ball", "on_ground", "body_on_ground",
    "stalled",        "time_limit", "unstable",       "imu_lost",  "fell"};
static_assert(kTrialEndNames.size() == static_cast<std::size_t>(TrialEnd::Fell) + 1, "a name for every TrialEnd");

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
  /// Over the last window (OffBallWindow; all steps if the trial was
  /// shorter) at the end, the share of control steps in which a middle or
  /// hind foot touched the ground (or the wall), and the share in which one
  /// touched the ball (0..1; a step may count in both).
  double ball_legs_on_ground_share = 0.0;
  double ball_legs_on_ball_share = 0.0;
  bool body_on_ground = false;  ///< at the end
};

/// Positions at one control step, world frame (m), and the orientation.
struct FailureSample {
  double time_s = 0.0;
  double ball_x = 0.0, ball_y = 0.0;
  double body_x = 0.0, body_y = 0.0;
  double roll_deg = 0.0, pitch_deg = 0.0;
  bool robot_on_ball = false;
  /// A middle or hind foot (a leg that walks on the ball) on the ground or
  /// the wall (ball_legs_on_ground of trial.hpp).
  bool ball_legs_on_ground = false;
  bool body_on_ground = false;
};

/// The last control steps of a trial, counted: in how many a leg that
/// walks on the ball touched the ground, in how many one touched the ball,
/// and how long since one touched it. The one definition of both ways the
/// robot loses the ball (no foot on it for the window, standing on the
/// ground over it), which the trial's monitor and the failure signals use. The
/// window is a number of control steps (off_ball_window_steps), not of
/// seconds: a step's time is a sum of physics steps, and where t - window
/// falls on a step would depend on its rounding.
class OffBallWindow {
 public:
  /// `window_steps` >= 1 (std::invalid_argument otherwise).
  explicit OffBallWindow(std::size_t window_steps);
  /// The next control step.
  void add(bool on_ball, bool on_ground);
  std::size_t window_steps() const { return window_steps_; }
  /// The window has been watched whole: window_steps steps added.
  bool full() const { return count_ == window_steps_; }
  /// Shares of the last window_steps steps, or of all steps while fewer
  /// (0 before the first).
  double ground_share() const;
  double ball_share() const;
  /// The window full and more of its steps with a leg that walks on the
  /// ball on the ground than on the ball (a majority: no threshold).
  bool stands_on_ground() const;
  /// The first lost-ball rule, over the same window: more than
  /// window_steps steps since a leg that walks on the ball was on it.
  bool off_ball_longer_than_window() const { return steps_off_ball_ > window_steps_; }

 private:
  struct Step {
    bool on_ball, on_ground;
  };
  std::size_t window_steps_;
  // The last window_steps steps, a ring sized once: the 60 Hz step
  // allocates nothing. next_: where the next step goes; count_: how many
  // the ring holds (window_steps_ once full).
  std::vector<Step> ring_;
  std::size_t next_ = 0, count_ = 0;
  long on_ball_ = 0, on_ground_ = 0;
  std::size_t steps_off_ball_ = 0;  // since a leg that walks on the ball was on it
};

/// A share (0..1) as a whole percentage, the one rounding of the rule's
/// shares in result.json's detail and in the summary (half away from zero).
long share_percent(double share);

/// The signals of a trial's control steps (first: the gait's start);
/// `window_steps`: OffBallWindow's (off_ball_window_steps).
FailureSignals failure_signals(const std::vector<FailureSample>& steps, double pitch_reference_deg,
                               std::size_t window_steps);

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
