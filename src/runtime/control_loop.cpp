#include "runtime/control_loop.hpp"

#include <algorithm>
#include <cmath>

#include "core/roc.hpp"
#include "core/safety.hpp"

namespace scarab::runtime {

std::string_view name(Phase phase) {
  switch (phase) {
    case Phase::ToPosture: return "to the posture";
    case Phase::PitchReference: return "pitch reference";
    case Phase::Gait: return "gait";
    case Phase::BackToPosture: return "back to the posture";
    case Phase::Done: return "done";
  }
  return "?";
}

ControlLoop::ControlLoop(const ControllerParams& params, const RobotDescription& robot, const LoopPlan& plan)
    : safety_(robot.safety),
      plan_(plan),
      period_s_(1.0 / plan.control_rate_hz),
      control_(params, leg_layout(robot), robot.safety.max_step_rad) {
  for (std::size_t j = 0; j < kBodyJointCount; ++j) body_hold_[j] = robot.body[j].hold_rad;
}

long ControlLoop::ticks_of(double seconds) const { return std::max(1L, std::lround(seconds / period_s_)); }

void ControlLoop::start(const JointArray& legs_present_rad, const BodyGoals& body_present_rad, double now_s) {
  control_.start(legs_present_rad);
  ramp_from_ = control_.guard().last();  // the present angles, clamped into the limits
  body_from_ = body_goals_ = body_present_rad;
  deadline_s_ = now_s;
  enter(Phase::ToPosture);
}

void ControlLoop::enter(Phase phase) {
  phase_ = phase;
  step_in_phase_ = 0;
}

void ControlLoop::begin_return() {
  ramp_from_ = control_.guard().last();
  body_from_ = body_goals_;
  enter(Phase::BackToPosture);
}

void ControlLoop::stop() {
  if (phase_ == Phase::ToPosture || phase_ == Phase::PitchReference || phase_ == Phase::Gait) begin_return();
}

void ControlLoop::return_after_fault() {
  if (phase_ != Phase::Done) begin_return();
}

void ControlLoop::ramp_goals(long step, long steps) {
  const double f = static_cast<double>(step + 1) / static_cast<double>(steps);
  BodyGoals body{};
  for (std::size_t j = 0; j < kBodyJointCount; ++j) body[j] = body_from_[j] + f * (body_hold_[j] - body_from_[j]);
  body_goals_ = body;
  tick_.goals = control_.hold(interpolate(ramp_from_, control_.posture(), f));
}

void ControlLoop::measure_pitch(const PlantReading& reading) {
  if (tick_.imu == ImuStatus::Fresh) {
    pitch_sum_deg_ += reading.imu.pitch_deg;
    roll_sum_deg_ += reading.imu.roll_deg;
    ++pitch_samples_;
  }
  tick_.goals = control_.hold(control_.posture());
}

namespace {
/// Whether a limit is set (infinity: not checked, where not even NaN fails).
bool checked(double limit) { return limit < std::numeric_limits<double>::infinity(); }
}  // namespace

bool ControlLoop::tilted_for_reference() const {
  // NaN refuses a limit that is checked.
  const bool rolled = checked(plan_.max_reference_roll_deg) &&
                      !(std::fabs(reference_roll_deg_) <= plan_.max_reference_roll_deg);
  const bool head_up = checked(plan_.max_reference_head_up_deg) &&
                       !(reference_pitch_deg_ <= plan_.max_reference_head_up_deg);
  return rolled || head_up;
}

void ControlLoop::gait_goals() {
  tick_.goals = control_.step(tick_.reading, tick_.imu == ImuStatus::Fresh);
}

const Tick& ControlLoop::tick(Plant& plant, Clock& clock) {
  if (clock.now_s() > deadline_s_ + period_s_) deadline_s_ = clock.now_s();
  clock.sleep_until(deadline_s_);
  tick_.start_s = clock.now_s();
  tick_.reading = plant.read();
  tick_.imu = imu_status(tick_.reading.imu_age_s, safety_);
  if (phase_ == Phase::Gait && tick_.imu == ImuStatus::Lost) {
    // The robot's posture is held from this tick on: the way back begins.
    fault_ = LoopFault::ImuLost;
    lost_imu_age_s_ = tick_.reading.imu_age_s;
    begin_return();
  }
  tick_.phase = phase_;
  tick_.step = step_in_phase_;
  const long ramp_steps = ticks_of(plan_.ramp_s);
  switch (phase_) {
    case Phase::ToPosture:
    case Phase::BackToPosture: ramp_goals(step_in_phase_, ramp_steps); break;
    case Phase::PitchReference: measure_pitch(tick_.reading); break;
    case Phase::Gait: gait_goals(); break;
    case Phase::Done: tick_.goals = control_.hold(control_.posture()); break;
  }
  if (phase_ != Phase::ToPosture && phase_ != Phase::BackToPosture) body_goals_ = body_hold_;
  plant.set_body_goals(body_goals_);
  plant.write(tick_.goals);
  // Counted once written: a write that throws (a bus fault) sent no step.
  if (phase_ == Phase::Gait) {
    ++gait_steps_;
    if (tick_.imu == ImuStatus::Silent) ++imu_hold_steps_;
  }
  deadline_s_ += period_s_;
  ++step_in_phase_;
  advance_phase(ramp_steps);
  return tick_;
}

void ControlLoop::advance_phase(long ramp_steps) {
  switch (phase_) {
    case Phase::ToPosture:
      if (step_in_phase_ < ramp_steps) return;
      if (plan_.pitch_reference_s > 0.0) enter(Phase::PitchReference);
      else enter_gait();
      return;
    case Phase::PitchReference:
      if (step_in_phase_ < ticks_of(plan_.pitch_reference_s)) return;
      if (pitch_samples_ == 0) {
        fault_ = LoopFault::NoImuForPitchReference;
        begin_return();
        return;
      }
      reference_roll_deg_ = roll_sum_deg_ / static_cast<double>(pitch_samples_);
      reference_pitch_deg_ = pitch_sum_deg_ / static_cast<double>(pitch_samples_);
      if (tilted_for_reference()) {
        fault_ = LoopFault::TiltedForPitchReference;
        begin_return();
        return;
      }
      // The controller, not yet stepped, starts with the measured theta_r.
      control_.set_pitch_reference_deg(reference_pitch_deg_);
      enter_gait();
      return;
    case Phase::Gait:
      if (plan_.gait_steps >= 0 && gait_steps_ >= plan_.gait_steps) end_gait();
      return;
    case Phase::BackToPosture:
      if (step_in_phase_ >= ramp_steps) enter(Phase::Done);
      return;
    case Phase::Done: return;
  }
}

void ControlLoop::enter_gait() {
  if (plan_.gait_steps == 0) end_gait();
  else enter(Phase::Gait);
}

void ControlLoop::end_gait() {
  if (plan_.return_after_gait) begin_return();
  else enter(Phase::Done);
}

}  // namespace scarab::runtime
