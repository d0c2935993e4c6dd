#pragma once
// Angles: one definition of pi and of the degree-radian conversions, for
// every layer (core has no MuJoCo and no I/O, so sim, hw and trial may all
// include it). Files and records speak degrees where the paper does (roll,
// pitch, yaw, the IMU's mount, ranges) and the joints radians.

#include <numbers>

namespace scarab {

inline constexpr double kPi = std::numbers::pi;
/// Radians in one degree, pi / 180 (the same double as the literal
/// 0.017453292519943295 that deg_to_rad used before this header).
inline constexpr double kRadPerDeg = kPi / 180.0;
/// Degrees in one radian, 180 / pi (the same double as 57.29577951308232).
inline constexpr double kDegPerRad = 180.0 / kPi;

inline constexpr double deg_to_rad(double deg) { return deg * kRadPerDeg; }
inline constexpr double rad_to_deg(double rad) { return rad * kDegPerRad; }

}  // namespace scarab
