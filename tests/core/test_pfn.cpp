#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/pfn.hpp"

namespace scarab {
namespace {

std::vector<PfnState> run_pfn(bool walk_backward, int steps = 600) {
  const CpgParams cpg;
  const PfnParams pfn;
  CpgState c = cpg_initial_state(cpg);
  PfnState s = pfn_initial_state(pfn, cpg);
  std::vector<PfnState> trace;
  for (int t = 0; t < steps; ++t) {
    cpg_step(cpg, c);
    pfn_step(pfn, c.output[0], walk_backward, s);
    trace.push_back(s);
  }
  return trace;
}

constexpr int kSettled = 200;

TEST(Pfn, RampRisesAtOnceFromAFullStanceAndFallsLinearly) {
  // The authors' PCPG: high phase y = min(1, 2k/D_high - y_end), low phase
  // y = max(-1, 1 - 2k/D_low), k = 1, 2, ... (values by hand).
  PhaseRamp r;
  r.high = false;
  r.last_high_steps = 4;
  r.last_low_steps = 8;
  r.steps_in_phase = 8;  // a full stance has just ended at -1
  r.value = -1.0;
  ramp_step(r, true, 20, 70);  // y_end = -1: 2/4 + 1 > 1
  EXPECT_DOUBLE_EQ(r.value, 1.0);
  ramp_step(r, true, 20, 70);
  ramp_step(r, true, 20, 70);
  EXPECT_DOUBLE_EQ(r.value, 1.0);
  const double expected_fall[] = {0.75, 0.5, 0.25, 0.0, -0.25, -0.5, -0.75, -1.0, -1.0};
  for (double e : expected_fall) {
    ramp_step(r, false, 20, 70);
    EXPECT_DOUBLE_EQ(r.value, e);
  }
  EXPECT_EQ(r.last_high_steps, 3);  // the high phase just ended lasted 3 steps
}

TEST(Pfn, RampAfterAShortStanceStartsBelowTheTop) {
  PhaseRamp r;
  r.high = false;
  r.last_high_steps = 4;
  r.last_low_steps = 4;
  r.value = 1.0;
  ramp_step(r, false, 20, 70);  // 1 - 2/4 = 0.5
  EXPECT_DOUBLE_EQ(r.value, 0.5);
  ramp_step(r, true, 20, 70);  // y_end = 0.5: 2/4 - 0.5 = 0
  EXPECT_DOUBLE_EQ(r.value, 0.0);
  ramp_step(r, true, 20, 70);  // 4/4 - 0.5
  EXPECT_DOUBLE_EQ(r.value, 0.5);
  EXPECT_EQ(r.last_low_steps, 1);
}

TEST(Pfn, VrnMultipliesItsInputs) {
  // Values by hand from the VRN's weights (1.7246, bias -2.48285, 0.5).
  EXPECT_NEAR(vrn_output(1.75 * 0.5, 1.0), 0.46853086, 1e-7);
  EXPECT_NEAR(vrn_output(1.75 * -0.25, 1.0), -0.25463980, 1e-7);
  EXPECT_NEAR(vrn_output(1.75, 1.0), -vrn_output(-1.75, 1.0), 1e-12);
  EXPECT_NEAR(vrn_output(1.75, 0.0), 0.0, 1e-12);  // no drive, no output
}

TEST(Pfn, PsnOutputsMatchTheEquationsByHand) {
  // Ramps 0.5 (PC1) and -0.25 (delayed PC2) through the VRN and the PSN with
  // the authors' weights; expected values computed by hand (tanh at each
  // neuron, Eq. 1).
  const PfnParams params;
  for (bool backward : {false, true}) {
    PfnState s;
    s.pc2_history.fill(-0.25);
    s.ramp1.high = false;
    s.ramp1.last_low_steps = 4;
    s.ramp1.value = 1.0;
    s.ramp2.high = false;
    s.ramp2.last_low_steps = 4;
    s.ramp2.value = 1.0;
    // o0 below both thresholds: PC1 ramp 1 - 2/4 = 0.5; PC2's delayed value
    // is the -0.25 already in the delay line.
    pfn_step(params, 0.0, backward, s);
    ASSERT_DOUBLE_EQ(s.ramp1.value, 0.5);
    ASSERT_DOUBLE_EQ(s.pc2_ramp_delayed, -0.25);
    EXPECT_NEAR(s.psn[0], std::tanh(backward ? 1.0 : 0.0), 1e-12);
    EXPECT_NEAR(s.psn[1], std::tanh(backward ? 0.0 : 1.0), 1e-12);
    EXPECT_NEAR(s.psn[10], backward ? 0.18162687 : 0.28663107, 1e-7);   // P11
    EXPECT_NEAR(s.psn[11], backward ? -0.24287118 : -0.11588178, 1e-7);  // P12
    EXPECT_DOUBLE_EQ(s.bc_drive, std::tanh(s.psn[10]));  // premotor neurons
    EXPECT_DOUBLE_EQ(s.cf_drive, std::tanh(s.psn[11]));
  }
}

TEST(Pfn, Pc2RampIsDelayedByThreeSteps) {
  const auto tr = run_pfn(false);
  for (std::size_t t = kSettled; t < tr.size(); ++t) {
    EXPECT_DOUBLE_EQ(tr[t].pc2_ramp_delayed, tr[t - 3].ramp2.value) << "t " << t;
  }
}

/// Correlation sign of a drive's step changes with a ramp's.
double co_movement(const std::vector<PfnState>& tr, double PfnState::*drive, bool pc1) {
  double sum = 0.0;
  for (std::size_t t = kSettled; t < tr.size(); ++t) {
    const double ramp = pc1 ? tr[t].ramp1.value - tr[t - 1].ramp1.value
                            : tr[t].pc2_ramp_delayed - tr[t - 1].pc2_ramp_delayed;
    sum += ramp * (tr[t].*drive - tr[t - 1].*drive);
  }
  return sum;
}

TEST(Pfn, DirectionInputSwapsAndInvertsTheChannels) {
  const auto fwd = run_pfn(false);
  const auto bwd = run_pfn(true);
  // i = 0: P11 follows +PC1, P12 follows +PC2 (delayed).
  EXPECT_GT(co_movement(fwd, &PfnState::bc_drive, true), 0.1);
  EXPECT_GT(co_movement(fwd, &PfnState::cf_drive, false), 0.1);
  // i = 1: P11 follows -PC2, P12 follows -PC1 (the crossed +-0.5 inputs).
  EXPECT_LT(co_movement(bwd, &PfnState::bc_drive, false), -0.1);
  EXPECT_LT(co_movement(bwd, &PfnState::cf_drive, true), -0.1);
}

TEST(Pfn, RampsRiseShortAndFallLong) {
  const auto tr = run_pfn(false);
  int rising = 0, falling = 0;
  for (std::size_t t = kSettled; t < tr.size(); ++t) {
    const double d = tr[t].ramp1.value - tr[t - 1].ramp1.value;
    rising += d > 1e-9;
    falling += d < -1e-9;
  }
  EXPECT_GT(rising, 0);
  EXPECT_GT(falling, 3 * rising);
}

TEST(Pfn, ClosedChannelsAreSilent) {
  const auto fwd = run_pfn(false);
  for (std::size_t t = kSettled; t < fwd.size(); ++t) {
    const auto& n = fwd[t].psn;
    EXPECT_LT(n[3], -0.99);        // P4: shut by P2 = tanh(1)
    EXPECT_LT(n[5], -0.99);        // P6
    EXPECT_NEAR(n[7], 0.0, 3e-3);  // P8
    EXPECT_NEAR(n[9], 0.0, 3e-3);  // P10
  }
}

}  // namespace
}  // namespace scarab
