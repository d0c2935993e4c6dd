#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/pfn.hpp"

namespace scarab {
namespace {

struct Trace {
  std::vector<PfnState> states;
};

Trace run_pfn(bool walk_backward, int steps = 600) {
  const CpgParams cpg;
  const PfnParams pfn;
  CpgState c = cpg_initial_state(cpg);
  PfnState s = pfn_initial_state(pfn, cpg);
  Trace trace;
  for (int t = 0; t < steps; ++t) {
    cpg_step(cpg, c);
    pfn_step(pfn, c.output[0], walk_backward, s);
    trace.states.push_back(s);
  }
  return trace;
}

constexpr int kSettled = 200;

TEST(Pfn, SwingWindowsAreShortAndNested) {
  const Trace tr = run_pfn(false);
  int pc1_high = 0, pc2_high = 0, n = 0;
  for (std::size_t t = kSettled; t < tr.states.size(); ++t) {
    const PfnState& s = tr.states[t];
    pc1_high += s.pc1 > 0;
    pc2_high += s.pc2 > 0;
    ++n;
    // PC1 high implies PC2 high: the lift window contains the protraction.
    if (s.pc1 > 0) {
      EXPECT_GT(s.pc2, 0) << "t " << t;
    }
  }
  EXPECT_GT(pc1_high, 0);
  EXPECT_LT(pc1_high, pc2_high);
  EXPECT_LT(static_cast<double>(pc2_high) / n, 0.5);
}

TEST(Pfn, ForwardLegProtractsDuringSwingAndRetractsDuringStance) {
  const Trace tr = run_pfn(false);
  double swing_motion = 0.0, stance_motion = 0.0;
  for (std::size_t t = kSettled; t < tr.states.size(); ++t) {
    const double d = tr.states[t].bc_drive - tr.states[t - 1].bc_drive;
    (tr.states[t].pc1 > 0 ? swing_motion : stance_motion) += d;
  }
  EXPECT_GT(swing_motion, 1.0);
  EXPECT_LT(stance_motion, -1.0);
}

TEST(Pfn, BackwardLegReversesTheProtractionButNotTheLift) {
  const Trace fwd = run_pfn(false);
  const Trace bwd = run_pfn(true);
  for (std::size_t t = kSettled; t < fwd.states.size(); ++t) {
    // Same timing: the CPG and the pre-processing do not depend on i.
    EXPECT_EQ(fwd.states[t].pc2, bwd.states[t].pc2);
    EXPECT_NEAR(fwd.states[t].lift_drive, bwd.states[t].lift_drive, 1e-3);
    // Opposite protraction: the backward channel carries the inverted ramp
    // (through the PSN's monotone nonlinearity, so compare directions).
    const double ramp_change = fwd.states[t].protraction_ramp - fwd.states[t - 1].protraction_ramp;
    const double fwd_change = fwd.states[t].bc_drive - fwd.states[t - 1].bc_drive;
    const double bwd_change = bwd.states[t].bc_drive - bwd.states[t - 1].bc_drive;
    if (std::abs(ramp_change) > 1e-9) {
      EXPECT_GT(fwd_change * ramp_change, 0.0) << "t " << t;
      EXPECT_LT(bwd_change * ramp_change, 0.0) << "t " << t;
    }
    if (fwd.states[t].protraction_ramp == 1.0) {
      EXPECT_NEAR(fwd.states[t].bc_drive, 1.0, 1e-3);
      EXPECT_NEAR(bwd.states[t].bc_drive, -1.0, 1e-3);
    }
  }
}

TEST(Pfn, ClosedChannelIsSilent) {
  const Trace fwd = run_pfn(false);
  for (std::size_t t = kSettled; t < fwd.states.size(); ++t) {
    const auto& n = fwd.states[t].psn;
    EXPECT_EQ(n[0], 0.0);            // P1 = i
    EXPECT_EQ(n[1], 1.0);            // P2 = 1 - i
    EXPECT_LT(n[3], -0.99);          // P4: backward BC channel inhibited
    EXPECT_LT(n[5], -0.99);          // P6: backward lift channel inhibited
    EXPECT_NEAR(n[7], 0.0, 3e-3);    // P8
    EXPECT_NEAR(n[9], 0.0, 3e-3);    // P10
  }
}

TEST(Pfn, LiftIsZeroDuringStanceAndPeaksInSwing) {
  const Trace tr = run_pfn(false);
  double peak = 0.0;
  for (std::size_t t = kSettled; t < tr.states.size(); ++t) {
    const PfnState& s = tr.states[t];
    if (s.pc2 < 0) {
      EXPECT_LT(s.lift_drive, 1e-3);
    }
    peak = std::max(peak, s.lift_drive);
  }
  EXPECT_GT(peak, 0.85);
}

}  // namespace
}  // namespace scarab
