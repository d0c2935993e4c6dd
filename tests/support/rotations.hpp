#pragma once
// Rotations for the IMU tests: a torso's orientation in the world, row-major
// (core/imu.hpp's Rotation3).
#include <cmath>

#include "core/imu.hpp"
#include "core/units.hpp"

namespace scarab::testing {

using scarab::kRadPerDeg;

/// Rz(yaw) Ry(pitch_nose_down) Rx(roll), angles in degrees (the standard
/// ZYX: a positive pitch about y turns the head down, a positive roll about
/// x the right side down).
inline Rotation3 zyx(double yaw_deg, double pitch_nose_down_deg, double roll_deg) {
  const double cy = std::cos(yaw_deg * kRadPerDeg), sy = std::sin(yaw_deg * kRadPerDeg);
  const double cp = std::cos(pitch_nose_down_deg * kRadPerDeg), sp = std::sin(pitch_nose_down_deg * kRadPerDeg);
  const double cr = std::cos(roll_deg * kRadPerDeg), sr = std::sin(roll_deg * kRadPerDeg);
  return {cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr,
          sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr,
          -sp,     cp * sr,                cp * cr};
}

}  // namespace scarab::testing
