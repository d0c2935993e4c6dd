#include "trial/failure.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace scarab::experiments {

OffBallWindow::OffBallWindow(std::size_t window_steps) : window_steps_(window_steps) {
  if (window_steps == 0) throw std::invalid_argument("OffBallWindow: a window of at least one control step");
  ring_.resize(window_steps);
}

void OffBallWindow::add(bool on_ball, bool on_ground) {
  steps_off_ball_ = on_ball ? 0 : steps_off_ball_ + 1;
  Step& slot = ring_[next_];
  if (full()) {  // the oldest step leaves the window
    on_ball_ -= slot.on_ball;
    on_ground_ -= slot.on_ground;
  } else {
    ++count_;
  }
  slot = {on_ball, on_ground};
  on_ball_ += on_ball;
  on_ground_ += on_ground;
  next_ = (next_ + 1) % window_steps_;
}

double OffBallWindow::ground_share() const {
  return count_ == 0 ? 0.0 : static_cast<double>(on_ground_) / static_cast<double>(count_);
}

double OffBallWindow::ball_share() const {
  return count_ == 0 ? 0.0 : static_cast<double>(on_ball_) / static_cast<double>(count_);
}

bool OffBallWindow::stands_on_ground() const { return full() && on_ground_ > on_ball_; }

long share_percent(double share) { return std::lround(100.0 * share); }

FailureSignals failure_signals(const std::vector<FailureSample>& steps, double pitch_reference_deg,
                               std::size_t window_steps) {
  FailureSignals s;
  if (steps.empty()) return s;
  const FailureSample& first = steps.front();
  const FailureSample& last = steps.back();
  // The rolling direction: from the body to the ball at the gait's start
  // (the robot pushes the ball away from itself), and its normal.
  double ux = first.ball_x - first.body_x, uy = first.ball_y - first.body_y;
  const double length = std::hypot(ux, uy);
  if (length > 0.0) {
    ux /= length;
    uy /= length;
  } else {
    ux = -1.0;  // the robot faces +x and rolls the ball towards -x
    uy = 0.0;
  }
  const auto along = [&](const FailureSample& p) { return (p.ball_x - p.body_x) * ux + (p.ball_y - p.body_y) * uy; };
  const auto across = [&](const FailureSample& p) { return -(p.ball_x - p.body_x) * uy + (p.ball_y - p.body_y) * ux; };
  s.ball_ahead_m = along(last) - along(first);
  s.ball_aside_m = std::abs(across(last) - across(first));
  double last_on_ball = first.time_s;
  OffBallWindow window(window_steps);
  for (const FailureSample& p : steps) {
    s.max_abs_roll_deg = std::fmax(s.max_abs_roll_deg, std::abs(p.roll_deg));
    if (p.robot_on_ball) last_on_ball = p.time_s;
    window.add(p.robot_on_ball, p.ball_legs_on_ground);
  }
  s.ball_legs_on_ground_share = window.ground_share();
  s.ball_legs_on_ball_share = window.ball_share();
  s.end_roll_deg = last.roll_deg;
  s.end_pitch_deg = last.pitch_deg;
  s.pitch_change_deg = last.pitch_deg - pitch_reference_deg;
  s.time_off_ball_s = last.time_s - last_on_ball;
  s.body_on_ground = last.body_on_ground;
  return s;
}

namespace {

/// One line of a rule with its numbers: a format of one or two doubles
/// (the C standard, 7.21.6.1: an argument the format does not use is
/// evaluated and ignored); the longest rule is under 80 characters.
std::string rule_text(const char* format, double a, double b = 0.0) {
  char line[128];
  std::snprintf(line, sizeof line, format, a, b);
  return line;
}

/// What the monitor saw of a lost ball that no signal explains.
std::string lost_ball_text(TrialEnd end, const FailureSignals& s) {
  const std::string limits = "; roll, ball offsets and pitch within their limits";
  if (end == TrialEnd::BodyOnGround) return "body on the ground" + limits;
  if (end == TrialEnd::OnGround) {
    return "standing on the ground (" + std::to_string(share_percent(s.ball_legs_on_ground_share)) +
           "% of the window's steps; on the ball " + std::to_string(share_percent(s.ball_legs_on_ball_share)) + "%)" +
           limits;
  }
  return rule_text("off the ball %.2f s", s.time_off_ball_s) + limits;
}

}  // namespace

Failure classify_failure(TrialEnd end, const FailureSignals& s, const FailureThresholds& t, std::string* rule) {
  std::string unused;
  std::string& why = rule ? *rule : unused;
  why.clear();
  switch (end) {
    case TrialEnd::Running:
    case TrialEnd::Success:
      return Failure::None;
    case TrialEnd::Unstable:
      return Failure::SimUnstable;
    case TrialEnd::Stalled:
      return Failure::PushedInPlace;
    case TrialEnd::TimeLimit:
      return Failure::Timeout;
    case TrialEnd::ImuLost:
      return Failure::ImuLost;
    case TrialEnd::Fell:
      return Failure::FellOver;
    case TrialEnd::RollBeyondLimit:
    case TrialEnd::LostBall:
    case TrialEnd::OnGround:
    case TrialEnd::BodyOnGround:
      break;
  }
  if (std::abs(s.end_roll_deg) > t.sideways_roll_deg) {
    why = rule_text("roll %.2f deg (limit %.2f)", std::abs(s.end_roll_deg), t.sideways_roll_deg);
    return Failure::FellSideways;
  }
  // Each gap as a share of the offset that means the robot left the ball;
  // where both grew past it, the larger decides.
  const double offset_m = t.fall_offset_ball_radii * t.ball_radius_m;
  const double aside = s.ball_aside_m / offset_m;
  const double ahead = s.ball_ahead_m / offset_m;
  if (aside >= 1.0 && aside >= ahead) {
    why = rule_text("ball %.2f m aside (limit %.2f, >= ahead)", s.ball_aside_m, offset_m);
    return Failure::FellSideways;
  }
  if (ahead >= 1.0) {
    why = rule_text("ball %.2f m ahead (limit %.2f)", s.ball_ahead_m, offset_m);
    return Failure::FellOffPitch;
  }
  if (std::abs(s.pitch_change_deg) >= t.pitch_off_deg) {
    why = rule_text("pitch %.2f deg off its reference (limit %.2f)", std::abs(s.pitch_change_deg),
                    t.pitch_off_deg);
    return Failure::FellOffPitch;
  }
  // Lost, and no signal says how: the end that the monitor saw, with what
  // is known of it (walking never gets here: its ends return above).
  why = lost_ball_text(end, s);
  return Failure::LostBall;
}

}  // namespace scarab::experiments
