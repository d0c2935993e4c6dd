#include "experiments/wall.hpp"

#include <cmath>

namespace scarab::experiments {

double yaw_to_wall_deg(double yaw_deg, double wall_angle_deg) {
  constexpr double kWallFaceYawDeg = 90.0;  // the face runs along world y before it is turned
  return std::remainder(yaw_deg - (kWallFaceYawDeg + wall_angle_deg), 180.0);
}

void WallMonitor::add(double time_s, double yaw_deg, bool ball_on_wall) {
  if (parallel_s_) return;
  if (ball_on_wall && !contact_s_) contact_s_ = time_s;
  if (!contact_s_ || std::abs(yaw_deg) >= tolerance_deg_) {
    within_since_s_.reset();
    return;
  }
  if (!within_since_s_) within_since_s_ = time_s;
  if (time_s - *within_since_s_ >= hold_s_) parallel_s_ = time_s;
}

}  // namespace scarab::experiments
