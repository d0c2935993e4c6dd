#include "core/imu.hpp"

#include <algorithm>
#include <cmath>

#include "core/controller_params.hpp"  // rad_to_deg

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

std::string validate(const ImuMount& mount) {
  switch (mount.yaw_deg) {
    case -90: case 0: case 90: case 180: return "";
    default: return "imu.mount_yaw_deg: " + std::to_string(mount.yaw_deg) + " (allowed: -90, 0, 90, 180)";
  }
}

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

ImuAngles robot_angles_from_imu_deg(const Rotation3& R, const ImuMount& mount) {
  // The sensor's roll r (about x_s) and pitch p (about y_s) onto the
  // robot's roll (about x, right side down) and pitch (about -y, head up).
  const SensorRpy s = sensor_rpy_deg(R, mount);
  const double r = s.roll_deg, p = s.pitch_deg;
  switch (quarter_of(mount.yaw_deg)) {
    case Quarter::Zero: return {r, -p};
    case Quarter::Plus90: return {-p, -r};
    case Quarter::Half: return {-r, p};
    case Quarter::Minus90: return {p, r};
  }
  return {r, -p};
}

}  // namespace scarab
