#include "core/imu.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "core/units.hpp"

namespace scarab {
namespace {
/// The mounts, as quarter turns about the torso's z.
enum class Quarter { Zero, Plus90, Half, Minus90 };

Quarter quarter_of(int yaw_deg) {
  switch (yaw_deg) {
    case 90: return Quarter::Plus90;
    case 180: return Quarter::Half;
    case -90: return Quarter::Minus90;
    default: return Quarter::Zero;  // validate() refuses anything else
  }
}
}  // namespace

std::string imu_mount_names() {
  std::string names;
  for (int yaw : kImuMountYawsDeg) names += (names.empty() ? "" : ", ") + std::to_string(yaw);
  return names;
}

std::string validate(const ImuMount& mount) {
  for (int yaw : kImuMountYawsDeg) {
    if (mount.yaw_deg == yaw) return "";
  }
  return "imu.mount_yaw_deg: " + std::to_string(mount.yaw_deg) + " (allowed: " + imu_mount_names() + ")";
}

double angle_difference_deg(double a_deg, double b_deg) { return std::remainder(a_deg - b_deg, 360.0); }

SensorRpy sensor_rpy_deg(const Rotation3& R, const ImuMount& mount) {
  // The heights (world z) of the sensor's x and y axes, the torso's turned
  // about z: picked and negated, never multiplied, so that mount 0 is the
  // torso's own arithmetic to the bit (signed zeros included).
  double m20 = R[6], m21 = R[7];
  switch (quarter_of(mount.yaw_deg)) {
    case Quarter::Zero: break;
    case Quarter::Plus90: m20 = R[7]; m21 = -R[6]; break;    // x_s = y, y_s = -x
    case Quarter::Half: m20 = -R[6]; m21 = -R[7]; break;     // x_s = -x, y_s = -y
    case Quarter::Minus90: m20 = -R[7]; m21 = R[6]; break;   // x_s = -y (right), y_s = x (forward)
  }
  SensorRpy a;
  a.roll_deg = rad_to_deg(std::atan2(m21, R[8]));
  a.pitch_deg = rad_to_deg(-std::asin(std::clamp(m20, -1.0, 1.0)));
  return a;
}

namespace {
/// The axis map of a mount between the sensor's (roll about x_s, pitch
/// about y_s) and the robot's (roll about x, right side down; pitch about
/// -y, head up). Each of the four is its own inverse (a swap with both
/// signs alike, or one sign), so the one map serves both ways.
std::array<double, 2> mount_map(double first, double second, const ImuMount& mount) {
  switch (quarter_of(mount.yaw_deg)) {
    case Quarter::Zero: return {first, -second};
    case Quarter::Plus90: return {-second, -first};
    case Quarter::Half: return {-first, second};
    case Quarter::Minus90: return {second, first};
  }
  return {first, -second};
}
}  // namespace

ImuAngles robot_angles_from_sensor_deg(const SensorRpy& s, const ImuMount& mount) {
  const auto [roll, pitch] = mount_map(s.roll_deg, s.pitch_deg, mount);
  return {roll, pitch};
}

SensorRpy sensor_from_robot_angles_deg(const ImuAngles& a, const ImuMount& mount) {
  const auto [roll, pitch] = mount_map(a.roll_deg, a.pitch_deg, mount);
  return {roll, pitch};
}

std::optional<ImuMount> mount_from_tilts(const ImuTilts& t, double min_tilt_deg) {
  // The other axis may move at most this share of the tilted one: a clean
  // tilt about one axis, not one askew between two.
  constexpr double kOffAxisShare = 0.5;
  for (int yaw : kImuMountYawsDeg) {
    const ImuMount mount{yaw};
    const ImuAngles level = robot_angles_from_sensor_deg(t.level, mount);
    const ImuAngles right = robot_angles_from_sensor_deg(t.right_side_down, mount);
    const ImuAngles head = robot_angles_from_sensor_deg(t.head_down, mount);
    if (std::fabs(level.roll_deg) > kLevelLimitDeg || std::fabs(level.pitch_deg) > kLevelLimitDeg) continue;
    const double right_roll = angle_difference_deg(right.roll_deg, level.roll_deg);
    const double right_pitch = angle_difference_deg(right.pitch_deg, level.pitch_deg);
    const double head_roll = angle_difference_deg(head.roll_deg, level.roll_deg);
    const double head_pitch = angle_difference_deg(head.pitch_deg, level.pitch_deg);
    const bool right_reads_roll = right_roll >= min_tilt_deg && std::fabs(right_pitch) <= kOffAxisShare * right_roll;
    const bool head_reads_pitch = -head_pitch >= min_tilt_deg && std::fabs(head_roll) <= -kOffAxisShare * head_pitch;
    if (right_reads_roll && head_reads_pitch) return mount;
  }
  return std::nullopt;
}

ImuAngles robot_angles_from_imu_deg(const Rotation3& R, const ImuMount& mount) {
  return robot_angles_from_sensor_deg(sensor_rpy_deg(R, mount), mount);
}

}  // namespace scarab
