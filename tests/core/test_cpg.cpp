#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/cpg.hpp"

namespace scarab {
namespace {

CpgParams with_mi(double mi) {
  CpgParams p;
  p.modulatory_input = mi;
  return p;
}

TEST(Cpg, OscillatesWithLargeAmplitude) {
  const CpgParams p;
  CpgState s = cpg_initial_state(p);
  double lo = 1.0, hi = -1.0;
  int sign_changes = 0;
  double prev = s.output[0];
  for (int t = 0; t < 1000; ++t) {
    cpg_step(p, s);
    if (t > 300) {
      lo = std::min(lo, s.output[0]);
      hi = std::max(hi, s.output[0]);
      if ((prev < 0) != (s.output[0] < 0)) ++sign_changes;
    }
    prev = s.output[0];
  }
  EXPECT_GT(hi, 0.85);
  EXPECT_LT(lo, -0.85);
  EXPECT_GE(sign_changes, 2 * 19);  // about 700 / 34.3 periods, two crossings each
}

TEST(Cpg, PeriodFallsAsModulatoryInputRises) {
  double previous = 1e9;
  for (double mi : {0.01, 0.03, 0.05, 0.092, 0.12, 0.15, 0.18, 0.203, 0.25}) {
    const double period = cpg_period_steps(with_mi(mi));
    ASSERT_GT(period, 0.0) << "MI " << mi;
    EXPECT_LT(period, previous) << "MI " << mi;
    previous = period;
  }
}

TEST(Cpg, DefaultRollingPeriodIsTheAuthors) {
  // The authors' rolling MI 0.15 -> 34 +- 2 control steps.
  EXPECT_NEAR(cpg_period_steps(CpgParams{}), 34.0, 2.0);
}

TEST(Cpg, StartUpAtTheWalkingMiLeavesTheTripodsInAntiPhase) {
  // tau = 70 at MI 0.01 (a period of ~144 steps) is about half a period;
  // the switch to MI 0.15 keeps the offset.
  const double offset = tripod_phase_offset_rad(CpgParams{}, 70);
  EXPECT_NEAR(offset, 3.14159, 0.3);
  // Without the walking start-up (tau = 70 at MI 0.15 = 2.04 periods) the
  // tripods would be almost in phase.
  CpgParams rolling_only;
  rolling_only.startup_modulatory_input = rolling_only.modulatory_input;
  const double bad = tripod_phase_offset_rad(rolling_only, 70);
  EXPECT_GT(std::abs(bad - 3.14159), 2.0);
}

TEST(Cpg, PeriodsMatchThePublishedOnesOfTheFamily) {
  // paper-facts: MI 0.01 -> ~144, 0.05 -> 67, 0.15 -> 34, 0.18 -> 30 steps.
  EXPECT_NEAR(cpg_period_steps(with_mi(0.01)), 144.0, 2.0);
  EXPECT_NEAR(cpg_period_steps(with_mi(0.05)), 67.0, 2.0);
  EXPECT_NEAR(cpg_period_steps(with_mi(0.15)), 34.0, 2.0);
  EXPECT_NEAR(cpg_period_steps(with_mi(0.18)), 30.0, 2.0);
}

TEST(Cpg, SelfWeightBelowOneDoesNotOscillate) {
  CpgParams p;
  p.self_weight = 0.9;
  p.modulatory_input = 0.0;
  p.cross_weight = 0.1;
  EXPECT_EQ(cpg_period_steps(p), 0.0);
}

}  // namespace
}  // namespace scarab
