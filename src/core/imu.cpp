#include "core/imu.hpp"

#include <algorithm>
#include <cmath>

namespace scarab {
namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kRadToDeg = 180.0 / kPi;
constexpr int kQuarterTurnDeg = 90;

/// cos and sin of a multiple of 90 degrees, exactly.
void quarter_turn(int yaw_deg, int& c, int& s) {
  static constexpr int kCos[4] = {1, 0, -1, 0}, kSin[4] = {0, 1, 0, -1};
  const int k = ((yaw_deg / kQuarterTurnDeg) % 4 + 4) % 4;
  c = kCos[k];
  s = kSin[k];
}
}  // namespace

std::string validate(const ImuMount& mount) {
  if (mount.yaw_deg % kQuarterTurnDeg != 0 || std::abs(mount.yaw_deg) > 180) {
    return "imu.mount_yaw_deg: " + std::to_string(mount.yaw_deg) + " (allowed: -90, 0, 90, 180)";
  }
  return "";
}

ImuAngles sensor_rpy_deg(const Rotation3& R, const ImuMount& mount) {
  int c = 1, s = 0;
  quarter_turn(mount.yaw_deg, c, s);
  // The sensor's x and y axes are the torso's turned about z: x_s = (c, s,
  // 0), y_s = (-s, c, 0); m2j is the height (world z) of its axis j.
  const double m20 = c * R[6] + s * R[7];
  const double m21 = -s * R[6] + c * R[7];
  const double m22 = R[8];
  ImuAngles a;
  a.roll_deg = std::atan2(m21, m22) * kRadToDeg;
  a.pitch_deg = -std::asin(std::clamp(m20, -1.0, 1.0)) * kRadToDeg;
  return a;
}

ImuAngles robot_angles_from_imu_deg(const Rotation3& R, const ImuMount& mount) {
  int c = 1, s = 0;
  quarter_turn(mount.yaw_deg, c, s);
  const ImuAngles sensor = sensor_rpy_deg(R, mount);
  // A small turn r about x_s and p about y_s is r x_s + p y_s in the
  // torso's axes: about x (roll, right side down) r c - p s, about y
  // r s + p c, and the robot's pitch is head up, about -y.
  ImuAngles robot;
  robot.roll_deg = c * sensor.roll_deg - s * sensor.pitch_deg;
  robot.pitch_deg = -(s * sensor.roll_deg + c * sensor.pitch_deg);
  return robot;
}

}  // namespace scarab
