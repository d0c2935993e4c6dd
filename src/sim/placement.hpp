#pragma once
// Placing the robot in its rolling posture against the ball, before a
// trial settles it: the ball on the ground at the origin, the torso pitched
// head down, the front feet on the ground, the robot moved towards the ball
// until a part of it comes within the gap, then raised clear of the ground.
#include <limits>

#include "core/legs.hpp"
#include "sim/world.hpp"

namespace scarab::sim {

/// The scenario gives both numbers (trial.initial_pitch_deg, calibrated,
/// and trial.placement_gap_m): no default here to drift from them.
struct Placement {
  double initial_pitch_deg = std::numeric_limits<double>::quiet_NaN();  ///< head-down pitch of the torso about y, degrees
  double gap_m = std::numeric_limits<double>::quiet_NaN();              ///< clearance kept to the ground and the ball, m
  /// The robot approaches the ball in 2 mm steps, tested this many at a time
  /// and then one by one within the stride where it first touches (1: every
  /// step; the result is the same, a test compares them).
  int approach_stride = 10;
};

/// Resets the world's state and places the robot (no settling): lowered
/// until the lowest of the `ground_feet` (the legs the task stands on the
/// ground: the front legs while rolling) touches, then against the ball.
/// SimError without an object, a ground foot, or a finite pitch and gap.
void place_robot(World& world, const JointArray& posture, const Placement& placement, const PerLeg<bool>& ground_feet);

}  // namespace scarab::sim
