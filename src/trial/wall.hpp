#pragma once
// The wall experiment's outcome (paper Fig. 6): the ball rolled into a wall
// makes the robot yaw until it is parallel to it. The paper judged
// "parallel" by eye from video, where a heading that wanders with the gait
// still reads as parallel; so the rule is an observer's: once the ball has
// met the wall, the robot's heading averaged over a window of several gait
// cycles (window_s) lies within a tolerance of the wall's direction. The
// rule used until 2026-12-17 (the heading within the tolerance without a
// break for a hold time) is kept beside it for comparison.
#include <deque>
#include <optional>

namespace scarab::experiments {

/// The robot's yaw relative to the wall's direction, degrees in [-90, 90]
/// (either way along the wall is parallel). The wall's face runs along the
/// world y axis turned by wall_angle_deg.
double yaw_to_wall_deg(double yaw_deg, double wall_angle_deg);

/// Period of the yaw-to-wall trace a wall trial records, s.
inline constexpr double kWallTracePeriodS = 0.5;

/// Mean and spread of headings relative to the wall, degrees. An axial
/// mean (either way along the wall is the same line): the mean direction
/// of the doubled angles, halved, so that -89 and +89 average to 90, not
/// 0. spread: the circular standard deviation sqrt(-2 ln R) of the doubled
/// angles, halved (degrees; about the ordinary standard deviation for a
/// narrow spread).
struct AxialMean {
  double mean_deg = 0.0;
  double spread_deg = 0.0;
};
AxialMean axial_mean(const std::deque<double>& yaw_to_wall_deg);

struct WallRule {
  double tolerance_deg = 10.0;
  double window_s = 5.0;  ///< the heading is averaged over this window
  double hold_s = 2.0;    ///< the old rule: within the tolerance this long
  /// ... and its spread over the window at most this, degrees: a heading
  /// that sweeps through the wall's direction, or a robot that spins,
  /// averages anywhere but is not parallel.
  double max_spread_deg = 20.0;
};

class WallMonitor {
 public:
  explicit WallMonitor(const WallRule& rule) : rule_(rule) {}

  /// One control step: its time (s), the yaw to the wall (degrees) and
  /// whether the ball touches the wall now.
  void add(double time_s, double yaw_to_wall_deg, bool ball_on_wall);

  /// When the ball first touched the wall, s.
  std::optional<double> contact_time_s() const { return contact_s_; }
  /// The rule: when the heading averaged over the last window_s, all of it
  /// after the contact, first lay within the tolerance with a spread of at
  /// most max_spread_deg, s.
  std::optional<double> parallel_time_s() const { return parallel_s_; }
  bool parallel() const { return parallel_s_.has_value(); }
  /// The old rule: when the heading had stayed within the tolerance for
  /// hold_s without a break, after the contact, s.
  std::optional<double> parallel_by_hold_time_s() const { return hold_parallel_s_; }
  /// The heading over the last whole window after the contact (none until
  /// window_s has passed since it).
  std::optional<AxialMean> last_window() const;

 private:
  WallRule rule_;
  std::optional<double> contact_s_, within_since_s_, parallel_s_, hold_parallel_s_;
  std::deque<double> window_times_s_, window_yaws_deg_;
};

}  // namespace scarab::experiments
