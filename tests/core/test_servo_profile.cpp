// The servo's trapezoidal profile against the kinematics worked out by hand.
#include <gtest/gtest.h>

#include <cmath>

#include "core/servo_profile.hpp"
#include "core/units.hpp"

namespace scarab {
namespace {

constexpr double kDt = 0.002;
// ALPHA's servos (the lab's driver): Profile Velocity 200 x 0.229 rev/min =
// 4.796 rad/s, Profile Acceleration 50 x 214.577 rev/min^2 = 18.72 rad/s^2.
constexpr double kVmax = 200 * 0.229 * 2 * kPi / 60;
constexpr double kAmax = 50 * 214.577 * 2 * kPi / 3600;

/// Steps until the profile is at rest on the goal; the largest speed,
/// speed change and position seen.
struct Move {
  double time_s = 0.0, peak_speed = 0.0, peak_acceleration = 0.0, farthest = 0.0;
};
Move move_to(double goal) {
  ProfileState s;
  Move r;
  for (int k = 0; k < 100000; ++k) {
    const double v0 = s.velocity;
    profile_step(s, goal, kVmax, kAmax, kDt);
    r.peak_speed = std::max(r.peak_speed, std::fabs(s.velocity));
    r.peak_acceleration = std::max(r.peak_acceleration, std::fabs(s.velocity - v0) / kDt);
    r.farthest = std::max(r.farthest, s.position);
    if (std::fabs(s.position - goal) < 1e-9 && std::fabs(s.velocity) < 1e-9) {
      r.time_s = (k + 1) * kDt;
      return r;
    }
  }
  return r;
}

TEST(ServoProfile, AShortMoveIsATriangle) {
  // 1 rad: accelerating to sqrt(a d) = 4.33 rad/s (below 4.80) and back
  // takes 2 sqrt(d / a) = 0.462 s.
  const Move r = move_to(1.0);
  EXPECT_NEAR(r.peak_speed, std::sqrt(kAmax * 1.0), 0.05);
  EXPECT_LE(r.peak_acceleration, kAmax * (1 + 1e-9));
  EXPECT_NEAR(r.time_s, 2.0 * std::sqrt(1.0 / kAmax), 8 * kDt);  // 4 steps of discretisation each way
  EXPECT_LE(r.farthest, 1.0 + 1e-12);  // no overshoot
}

TEST(ServoProfile, ALongMoveIsATrapezoidAtTheProfileVelocity) {
  // 3 rad: v/a = 0.256 s to reach 4.80 rad/s (0.614 rad), the same to stop,
  // 3 - 1.229 = 1.771 rad at full speed (0.369 s): 0.881 s in all.
  const Move r = move_to(3.0);
  EXPECT_NEAR(r.peak_speed, kVmax, 1e-9);
  EXPECT_LE(r.peak_acceleration, kAmax * (1 + 1e-9));
  const double ramp_s = kVmax / kAmax;
  EXPECT_NEAR(r.time_s, 2.0 * ramp_s + (3.0 - kVmax * ramp_s) / kVmax, 8 * kDt);
  EXPECT_NEAR(kVmax, 4.796, 1e-3);
  EXPECT_NEAR(kAmax, 18.72, 0.01);
}

TEST(ServoProfile, ANewGoalMidMoveStartsFromThePresentVelocity) {
  ProfileState s;
  for (int k = 0; k < 50; ++k) profile_step(s, 2.0, kVmax, kAmax, kDt);  // 0.1 s: 1.87 rad/s
  const double v = s.velocity;
  EXPECT_NEAR(v, kAmax * 0.1, 1e-9);
  profile_step(s, -2.0, kVmax, kAmax, kDt);  // the goal reversed
  EXPECT_NEAR(s.velocity, v - kAmax * kDt, 1e-9);  // it brakes, no jump
}

TEST(ServoProfile, NoProfileVelocityIsAStepAndNoAccelerationARectangle) {
  ProfileState s;
  profile_step(s, 0.7, 0.0, kAmax, kDt);
  EXPECT_EQ(s.position, 0.7);
  EXPECT_EQ(s.velocity, 0.0);
  ProfileState r;
  profile_step(r, 1.0, kVmax, 0.0, kDt);  // rectangular: full speed at once
  EXPECT_NEAR(r.velocity, kVmax, 1e-12);
  ProfileState near;
  profile_step(near, 0.001, kVmax, 0.0, kDt);  // within one step: lands on it
  EXPECT_NEAR(near.position, 0.001, 1e-15);
}

}  // namespace
}  // namespace scarab
