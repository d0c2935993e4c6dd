#pragma once
// The safety rules every goal position passes on its way to a plant (the
// simulated robot and the real one alike): never outside the joint limits,
// never more than max_step_rad from the previous goal, and the first goals
// start from where the joints are. Pure: no I/O, no clock.
#include <array>

#include "core/legs.hpp"
#include "core/robot_description.hpp"

namespace scarab {

class TargetGuard {
 public:
  /// Guards the leg joints of `legs` (the rest of a JointArray stays 0).
  TargetGuard(const LegLayout& legs, double max_step_rad);

  /// Starts from the measured joint angles (clamped into the limits).
  void start_from(const JointArray& present_rad);
  /// The goal sent for `desired`: within the limits and at most max_step
  /// from the previous goal; a NaN holds the previous goal.
  const JointArray& apply(const JointArray& desired);
  const JointArray& last() const { return last_; }
  /// Control steps the rate limit or the limits changed a goal.
  long limited_steps() const { return limited_steps_; }

 private:
  std::array<ServoJoint, kMaxJoints> joints_;
  std::size_t joint_count_;
  double max_step_rad_;
  JointArray last_{};
  bool started_ = false;
  long limited_steps_ = 0;
};

/// A straight ramp from `from` to `to`: fraction 0 gives `from`, 1 `to`.
JointArray interpolate(const JointArray& from, const JointArray& to, double fraction);

}  // namespace scarab
