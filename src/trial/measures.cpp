#include "trial/measures.hpp"

#include <algorithm>
#include <cmath>

#include "trial/trial.hpp"

namespace scarab::experiments {
namespace {

double fraction(long count, long of) { return of > 0 ? static_cast<double>(count) / of : 0.0; }

std::size_t orientation_bin(double angle_deg, std::size_t bins) {
  const double from_low = (angle_deg + kOrientationLimitDeg) / kOrientationBinDeg;
  if (!(from_low > 0.0)) return 0;  // also NaN
  return std::min(bins - 1, static_cast<std::size_t>(from_low));
}

}  // namespace

LoadShares mean_loads(const std::vector<TrialSample>& samples, const PerLeg<sim::FootContact>& supports,
                      std::size_t leg_count) {
  LoadShares out;
  out.support_load_in_swing_n.fill(std::nan(""));
  out.support_load_in_stance_n.fill(std::nan(""));
  if (samples.empty()) return out;
  long body = 0;
  PerLeg<double> swing_sum{}, stance_sum{};
  PerLeg<long> swing_steps{}, stance_steps{};
  for (const TrialSample& s : samples) {
    for (std::size_t l = 0; l < leg_count; ++l) {
      out.ball_load_n[l] += s.ball_load_n[l];
      out.ground_load_n[l] += s.ground_load_n[l];
      const double support = supports[l] == sim::FootContact::Ground ? s.ground_load_n[l] : s.ball_load_n[l];
      if (s.commanded_swing[l]) {
        swing_sum[l] += support;
        ++swing_steps[l];
      } else {
        stance_sum[l] += support;
        ++stance_steps[l];
      }
    }
    body += s.body_on_ball;
  }
  const double n = static_cast<double>(samples.size());
  for (std::size_t l = 0; l < leg_count; ++l) {
    out.ball_load_n[l] /= n;
    out.ground_load_n[l] /= n;
    if (swing_steps[l] > 0) out.support_load_in_swing_n[l] = swing_sum[l] / swing_steps[l];
    if (stance_steps[l] > 0) out.support_load_in_stance_n[l] = stance_sum[l] / stance_steps[l];
  }
  out.body_on_ball_share = fraction(body, static_cast<long>(samples.size()));
  return out;
}

ActivitySplit activity_around(const std::vector<TrialSample>& samples, double time_s) {
  long before = 0, after = 0, roll_before = 0, pitch_before = 0, roll_after = 0, pitch_after = 0;
  for (const TrialSample& s : samples) {
    if (s.time_s < time_s) {
      ++before;
      roll_before += s.roll_active;
      pitch_before += s.pitch_active;
    } else {
      ++after;
      roll_after += s.roll_active;
      pitch_after += s.pitch_active;
    }
  }
  return {fraction(roll_before, before), fraction(pitch_before, before), fraction(roll_after, after),
          fraction(pitch_after, after)};
}

OrientationHistogram orientation_histogram(const std::vector<TrialSample>& samples) {
  const auto bins = static_cast<std::size_t>(std::lround(2.0 * kOrientationLimitDeg / kOrientationBinDeg));
  OrientationHistogram h;
  h.roll.assign(bins, 0);
  h.pitch.assign(bins, 0);
  for (const TrialSample& s : samples) {
    ++h.roll[orientation_bin(s.roll_deg, bins)];
    ++h.pitch[orientation_bin(s.pitch_deg, bins)];
  }
  return h;
}

}  // namespace scarab::experiments
