#pragma once
// Quantities of a whole trial computed from its per-step samples, one
// function each, used by the trial's result, the report and the claims.
#include <array>
#include <optional>
#include <vector>

#include "core/legs.hpp"
#include "sim/world.hpp"

namespace scarab::experiments {

struct TrialSample;
enum class TaskKind;

/// Mean over the trial's control steps of each foot's vertical load on the
/// ball and on the ground (zero while it does not touch), N (paper Fig. 3).
struct LoadShares {
  PerLeg<double> ball_load_n{};
  PerLeg<double> ground_load_n{};
  /// Share of control steps in which the body (thorax, head, abdomen)
  /// touches the ball.
  double body_on_ball_share = 0.0;
  /// Mean vertical load of each foot on its own support (supports_of: in
  /// rolling the front the ground, middle and hind the ball), N, over the control steps in which
  /// the controller commands the leg to swing, and over the others (NaN
  /// where there are none). A foot that keeps its stance load while it is
  /// commanded to swing has not lifted: the body tipped onto it instead.
  PerLeg<double> support_load_in_swing_n{};
  PerLeg<double> support_load_in_stance_n{};
};
/// `supports`: what each leg stands on (supports_of).
LoadShares mean_loads(const std::vector<TrialSample>& samples, const PerLeg<sim::FootContact>& supports,
                      std::size_t leg_count);

/// ROC activity (the share of control steps with roll / pitch control
/// active, the flags of roll_control_active() and pitch_control_active())
/// before and after a moment, e.g. the ball meeting the wall (Fig. 6C).
struct ActivitySplit {
  double roll_before = 0.0, pitch_before = 0.0;
  double roll_after = 0.0, pitch_after = 0.0;
};
ActivitySplit activity_around(const std::vector<TrialSample>& samples, double time_s);

/// Counts of the torso's own roll and pitch per bin (the supporting
/// information's orientation distributions; the torso's angles, as every
/// record and monitor reads them, not the mounted IMU's, which at -90 read a
/// smaller roll at the rolling pitch): bins of kOrientationBinDeg from
/// -kOrientationLimitDeg to +kOrientationLimitDeg; values outside count in
/// the end bins (a NaN in the first), so every step counts once.
inline constexpr double kOrientationBinDeg = 5.0;
inline constexpr double kOrientationLimitDeg = 90.0;
struct OrientationHistogram {
  double bin_deg = kOrientationBinDeg;
  double low_deg = -kOrientationLimitDeg;
  std::vector<long> roll;
  std::vector<long> pitch;
};
OrientationHistogram orientation_histogram(const std::vector<TrialSample>& samples);

}  // namespace scarab::experiments
