#include "core/safety.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace scarab {

TargetGuard::TargetGuard(const LegLayout& legs, double max_step_rad)
    : joints_(legs.joints), joint_count_(legs.joint_count()), max_step_rad_(max_step_rad) {
  if (!(max_step_rad > 0.0)) throw std::invalid_argument("TargetGuard: max_step_rad must be positive");
}

void TargetGuard::start_from(const JointArray& present_rad) {
  for (std::size_t k = 0; k < joint_count_; ++k) last_[k] = clamp_to_limits(joints_[k], present_rad[k]);
  started_ = true;
}

const JointArray& TargetGuard::apply(const JointArray& desired) {
  if (!started_) throw std::logic_error("TargetGuard: apply() before start_from()");
  bool limited = false;
  for (std::size_t k = 0; k < joint_count_; ++k) {
    const double wanted = std::isfinite(desired[k]) ? desired[k] : last_[k];
    const double within = clamp_to_limits(joints_[k], wanted);
    const double change = within - last_[k];
    const bool too_fast = std::fabs(change) > max_step_rad_;
    limited = limited || within != wanted || too_fast;
    // The previous goal is inside the limits and so is `within`: every
    // point between them is too. Within the rate limit the goal is exactly
    // the wanted one (no rounding from last + change).
    last_[k] = too_fast ? last_[k] + std::copysign(max_step_rad_, change) : within;
  }
  if (limited) ++limited_steps_;
  return last_;
}

JointArray interpolate(const JointArray& from, const JointArray& to, double fraction) {
  const double f = std::clamp(fraction, 0.0, 1.0);
  JointArray out{};
  for (std::size_t k = 0; k < kMaxJoints; ++k) out[k] = from[k] + f * (to[k] - from[k]);
  return out;
}

}  // namespace scarab
