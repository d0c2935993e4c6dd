#include "trial/wall.hpp"

#include <cmath>

#include "core/units.hpp"

namespace scarab::experiments {
namespace {
/// Slack on the window's length for control steps that do not divide it, s.
constexpr double kWindowSlackS = 1e-9;
}  // namespace

double yaw_to_wall_deg(double yaw_deg, double wall_angle_deg) {
  constexpr double kWallFaceYawDeg = 90.0;  // the face runs along world y before it is turned
  return std::remainder(yaw_deg - (kWallFaceYawDeg + wall_angle_deg), 180.0);
}

AxialMean axial_mean(const std::deque<double>& yaw_to_wall_deg) {
  double c = 0.0, s = 0.0;
  for (double yaw : yaw_to_wall_deg) {
    c += std::cos(2.0 * yaw / kDegPerRad);
    s += std::sin(2.0 * yaw / kDegPerRad);
  }
  const double n = static_cast<double>(yaw_to_wall_deg.size());
  if (n == 0.0) return {std::nan(""), std::nan("")};
  const double resultant = std::hypot(c, s) / n;
  AxialMean m;
  m.mean_deg = 0.5 * std::atan2(s, c) * kDegPerRad;
  m.spread_deg = resultant > 0.0 ? 0.5 * std::sqrt(-2.0 * std::log(std::fmin(resultant, 1.0))) * kDegPerRad : 90.0;
  return m;
}

void WallMonitor::add(double time_s, double yaw_deg, bool ball_on_wall) {
  if (ball_on_wall && !contact_s_) contact_s_ = time_s;
  if (!contact_s_) return;
  // The old rule: within the tolerance without a break for hold_s.
  if (!hold_parallel_s_) {
    if (std::abs(yaw_deg) >= rule_.tolerance_deg) {
      within_since_s_.reset();
    } else {
      if (!within_since_s_) within_since_s_ = time_s;
      if (time_s - *within_since_s_ >= rule_.hold_s) hold_parallel_s_ = time_s;
    }
  }
  // The rule: the mean over the last window, once a whole window has passed.
  window_times_s_.push_back(time_s);
  window_yaws_deg_.push_back(yaw_deg);
  while (window_times_s_.front() <= time_s - rule_.window_s - kWindowSlackS) {
    window_times_s_.pop_front();
    window_yaws_deg_.pop_front();
  }
  if (parallel_s_) return;
  const std::optional<AxialMean> w = last_window();
  if (w && std::abs(w->mean_deg) <= rule_.tolerance_deg && w->spread_deg <= rule_.max_spread_deg) parallel_s_ = time_s;
}

std::optional<AxialMean> WallMonitor::last_window() const {
  if (!contact_s_ || window_times_s_.empty() || window_times_s_.back() - *contact_s_ < rule_.window_s - kWindowSlackS) {
    return std::nullopt;
  }
  return axial_mean(window_yaws_deg_);
}

}  // namespace scarab::experiments
