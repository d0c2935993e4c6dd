#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include "config/robot_yaml.hpp"
#include "core/controller.hpp"
#include "core/gait.hpp"
#include "core/units.hpp"
#include "support/alpha_legs.hpp"

namespace scarab {
namespace {
using namespace scarab::alpha;  // ALPHA's legs by name

constexpr int kStartup = 300;  // steps before the gait is in its steady state

ControllerParams with_variant(ControllerVariant v) {
  ControllerParams p;
  p.variant = v;
  return p;
}

/// Times (steps) of the upward zero crossings of a leg's CPG output o0.
std::vector<long> upward_crossings(const std::vector<std::array<double, kLegCount>>& o0, Leg leg) {
  std::vector<long> times;
  for (std::size_t t = kStartup; t < o0.size(); ++t) {
    if (o0[t - 1][index(leg)] < 0.0 && o0[t][index(leg)] >= 0.0) times.push_back(static_cast<long>(t));
  }
  return times;
}

TEST(Controller, TripodsRunInAntiPhaseAndLegsWithinATripodInPhase) {
  BallRollingController c{ControllerParams{}, alpha::layout()};
  std::vector<std::array<double, kLegCount>> o0;
  for (int t = 0; t < 1500; ++t) {
    c.step({});
    std::array<double, kLegCount> row{};
    for (Leg leg : kAllLegs) row[index(leg)] = c.state().cpg[index(leg)].output[0];
    o0.push_back(row);
  }
  const auto r1 = upward_crossings(o0, Leg::R1);
  const auto l1 = upward_crossings(o0, Leg::L1);
  ASSERT_GE(r1.size(), 10u);
  const double period = static_cast<double>(r1.back() - r1.front()) / (r1.size() - 1);
  // Phase of L1 relative to R1, from the time from each R1 crossing to the next L1 crossing.
  for (long t : r1) {
    const auto next = std::lower_bound(l1.begin(), l1.end(), t);
    if (next == l1.end()) break;
    const double phase = 2.0 * kPi * static_cast<double>(*next - t) / period;
    EXPECT_NEAR(phase, kPi, 0.3) << "R1 crossing at step " << t;
  }
  // Legs within a tripod are in phase: identical CPG outputs.
  for (std::size_t t = kStartup; t < o0.size(); ++t) {
    EXPECT_EQ(o0[t][index(Leg::L2)], o0[t][index(Leg::R1)]);
    EXPECT_EQ(o0[t][index(Leg::R3)], o0[t][index(Leg::R1)]);
    EXPECT_EQ(o0[t][index(Leg::R2)], o0[t][index(Leg::L1)]);
    EXPECT_EQ(o0[t][index(Leg::L3)], o0[t][index(Leg::L1)]);
  }
}

TEST(Controller, TheFirstTripodRunsTauStepsAtTheWalkingMiBeforeTheFirstStep) {
  // As the authors' real-robot code starts it: before anything moves, the
  // first tripod's CPGs run tau steps at the walking MI; the second's stay
  // at their initial outputs. From the first step on, all run at the
  // rolling MI.
  ControllerParams p;
  BallRollingController c{p, alpha::layout()};
  CpgState ahead = cpg_initial_state(p.cpg), waiting = cpg_initial_state(p.cpg);
  for (int t = 0; t < p.tripod_delay_steps; ++t) cpg_step(p.cpg, p.cpg.startup_modulatory_input, ahead);
  for (Leg leg : kAllLegs) {
    const CpgState expected = contains(kFirstTripod, leg) ? ahead : waiting;
    EXPECT_EQ(c.state().cpg[index(leg)].output, expected.output) << name(leg);
  }
  EXPECT_EQ(c.targets(), c.posture());  // nothing moved yet
  c.step({});
  cpg_step(p.cpg, p.cpg.modulatory_input, ahead);
  cpg_step(p.cpg, p.cpg.modulatory_input, waiting);
  EXPECT_EQ(c.state().cpg[index(Leg::R1)].output, ahead.output);
  EXPECT_EQ(c.state().cpg[index(Leg::L1)].output, waiting.output);
}

/// Stance and swing as the controller commands them (the "swing" signal),
/// and the BC motion in each.
struct GaitStats {
  double duty_factor;
  double bc_motion_in_stance;  // rad summed over stance steps
  double cf_mean_swing_minus_stance;  // rad: the foot is higher in swing
};

std::array<GaitStats, kLegCount> gait_stats(BallRollingController& c, int steps) {
  std::array<GaitStats, kLegCount> out{};
  std::array<double, kLegCount> cf_swing{}, cf_stance{};
  std::array<int, kLegCount> n_swing{}, n_stance{};
  JointArray previous = c.targets();
  for (int t = 0; t < steps; ++t) {
    const JointArray q = c.step({});
    if (t < kStartup) {
      previous = q;
      continue;
    }
    for (Leg leg : kAllLegs) {
      const std::size_t l = index(leg);
      const bool swing = c.signal_by_index(leg_signal_index(leg, kSwingLegSignal)) > 0.0;
      const double cf = q[joint_index(leg, Joint::CF)];
      if (swing) {
        cf_swing[l] += cf;
        ++n_swing[l];
      } else {
        cf_stance[l] += cf;
        ++n_stance[l];
        out[l].bc_motion_in_stance += q[joint_index(leg, Joint::BC)] - previous[joint_index(leg, Joint::BC)];
      }
    }
    previous = q;
  }
  for (std::size_t l = 0; l < kLegCount; ++l) {
    out[l].duty_factor = static_cast<double>(n_stance[l]) / (n_stance[l] + n_swing[l]);
    out[l].cf_mean_swing_minus_stance = cf_swing[l] / n_swing[l] - cf_stance[l] / n_stance[l];
  }
  return out;
}

TEST(Controller, ItsOutputsSpanWhatTheAuthorsRealRobotNetworkGives) {
  // The authors' modular controller built as their real robot builds it
  // (cpg_type 1, decoupled, PCPG ramps straight into the PSN), run on its
  // own at MI 0.15: final outputs within [-0.468, 0.448], a period of 34.33
  // steps (the issue "The lab's ALPHA", from a standalone run of their
  // network). Ours, the premotor outputs lift = tanh P11 (the front BC's
  // drive) and down = tanh P12, over the steady state; the front BC then
  // swings 0.5 x that about its 0.1 rad bias: about +-13 degrees.
  const ControllerParams p;
  BallRollingController c{p, alpha::layout()};
  double lo = 1.0, hi = -1.0, bc_lo = 10.0, bc_hi = -10.0;
  std::vector<std::array<double, kLegCount>> o0;
  for (int t = 0; t < 3000; ++t) {
    const JointArray& q = c.step({});
    std::array<double, kLegCount> row{};
    for (Leg leg : kAllLegs) row[index(leg)] = c.signal(std::string(name(leg)) + ".cpg0");
    o0.push_back(row);
    if (t < kStartup) continue;
    for (const char* drive : {"L1.P11", "L1.P12"}) {
      const double v = std::tanh(c.signal(drive));
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
    bc_lo = std::min(bc_lo, q[joint_index(Leg::L1, Joint::BC)]);
    bc_hi = std::max(bc_hi, q[joint_index(Leg::L1, Joint::BC)]);
  }
  EXPECT_NEAR(lo, -0.468, 0.005);
  EXPECT_NEAR(hi, 0.448, 0.005);
  const std::vector<long> up = upward_crossings(o0, Leg::L1);
  ASSERT_GT(up.size(), 10u);
  EXPECT_NEAR(static_cast<double>(up.back() - up.front()) / static_cast<double>(up.size() - 1), 34.33, 0.1);
  EXPECT_NEAR(rad_to_deg(0.5 * (bc_hi - bc_lo)), 13.1, 0.3);
}

TEST(Controller, StanceIsLongerThanSwingAndFrontLegsWalkBackward) {
  const ControllerParams p;
  BallRollingController c{p, alpha::layout()};
  const auto stats = gait_stats(c, kStartup + 20 * 34);
  for (Leg leg : kAllLegs) {
    const GaitStats& s = stats[index(leg)];
    EXPECT_GT(s.duty_factor, 0.6) << name(leg);
    EXPECT_LT(s.duty_factor, 0.9) << name(leg);
    // The foot is raised while it swings: CF lower (the femur up).
    EXPECT_LT(s.cf_mean_swing_minus_stance, -0.02) << name(leg);
    // In the lab's convention BC > 0 swings every leg forward (towards the
    // head) and CF > 0 lowers the femur.
    if (group_of(leg) == LegGroup::Front) {
      // Backward walking: the foot moves forward relative to the body on
      // the ground, i.e. the leg swings forward (BC rises) during stance.
      EXPECT_GT(s.bc_motion_in_stance, 0.5) << name(leg);
    } else {
      EXPECT_LT(s.bc_motion_in_stance, -0.5) << name(leg);
    }
  }
}

TEST(Controller, RollWithinTheDeadBandChangesNothing) {
  ControllerParams p;
  p.roc.imu_filter_alpha = 1.0;
  BallRollingController roc{p, alpha::layout()};
  BallRollingController lcpg{with_variant(ControllerVariant::Lcpg), alpha::layout()};
  for (int t = 0; t < 400; ++t) {
    const double roll = 10.0 * std::sin(0.05 * t);  // never beyond +-10
    EXPECT_EQ(roc.step({roll, 0.0}), lcpg.step({})) << t;
    EXPECT_EQ(roc.signal("roll_inhibition"), 0.0);
  }
}

TEST(Controller, RollStretchesTheLowSidesFrontLegAndHoldsTheOthers) {
  ControllerParams p;
  p.roc.imu_filter_alpha = 1.0;
  p.roc.k_cf_rad_per_deg = 0.02;
  p.roc.k_ft_rad_per_deg = 0.04;
  BallRollingController roc{p, alpha::layout()};
  BallRollingController lcpg{with_variant(ControllerVariant::Lcpg), alpha::layout()};
  const JointArray bias = lcpg.posture();
  for (int t = 0; t < 400; ++t) {
    // Left side down 15 degrees: e_phi = 0 - (-15) = 15, m_L = 5 (Eq. 3);
    // the left front leg stretches: CF and FT raised by k m (Eq. 5; in the
    // lab's convention +CF lowers the femur, +FT swings the tibia out).
    const JointArray q = roc.step({-15.0, 0.0});
    const JointArray free = lcpg.step({});
    EXPECT_DOUBLE_EQ(roc.signal("m_L"), 5.0);
    EXPECT_EQ(roc.signal("m_R"), 0.0);
    EXPECT_EQ(roc.signal("roll_inhibition"), 1.0);
    EXPECT_EQ(roc.signal("roll_active"), 1.0);
    const auto cf = [](Leg l) { return joint_index(l, Joint::CF); };
    const auto ft = [](Leg l) { return joint_index(l, Joint::FT); };
    EXPECT_NEAR(q[cf(Leg::L1)], std::min(free[cf(Leg::L1)] + 0.02 * 5.0, roc.legs().joints[cf(Leg::L1)].max_rad), 1e-12);
    EXPECT_NEAR(q[ft(Leg::L1)], std::min(free[ft(Leg::L1)] + 0.04 * 5.0, roc.legs().joints[ft(Leg::L1)].max_rad), 1e-12);
    EXPECT_EQ(q[cf(Leg::R1)], free[cf(Leg::R1)]);
    EXPECT_EQ(q[ft(Leg::R1)], free[ft(Leg::R1)]);
    for (Leg leg : {Leg::L2, Leg::L3, Leg::R2, Leg::R3}) {
      for (Joint j : kAllJoints) {
        EXPECT_EQ(q[joint_index(leg, j)], bias[joint_index(leg, j)]) << name(leg) << name(j);
      }
    }
  }
}

TEST(Controller, PitchScaleFactorsScaleTheBcAmplitudes) {
  ControllerParams p;
  p.roc.imu_filter_alpha = 1.0;
  p.roc.pitch_reference_deg = 30.0;
  BallRollingController roc{p, alpha::layout()};
  BallRollingController lcpg{with_variant(ControllerVariant::Lcpg), alpha::layout()};
  const JointArray bias = lcpg.posture();
  for (int t = 0; t < 400; ++t) {
    const double pitch = 30.0 - 6.0 * std::sin(0.03 * t);  // e in [-6, 6]
    const JointArray q = roc.step({0.0, pitch});
    const JointArray free = lcpg.step({});
    const double sf_f = roc.signal("sf_F");
    const double sf_b = roc.signal("sf_B");
    for (Leg leg : kAllLegs) {
      const std::size_t bc = joint_index(leg, Joint::BC);
      const double sf = group_of(leg) == LegGroup::Front ? sf_f : sf_b;
      // Unclamped legs: (BC - bias) scales exactly by the factor.
      const ServoJoint& range = roc.legs().joints[bc];
      if (free[bc] > range.min_rad && free[bc] < range.max_rad) {
        EXPECT_NEAR(q[bc] - bias[bc], sf * (free[bc] - bias[bc]), 1e-12) << name(leg) << " " << t;
      }
      // CF and FT do not depend on pitch.
      EXPECT_EQ(q[joint_index(leg, Joint::CF)], free[joint_index(leg, Joint::CF)]);
    }
  }
}

TEST(Controller, PitchErrorOfTenStopsTheFrontBcSwing) {
  ControllerParams p;
  p.roc.imu_filter_alpha = 1.0;
  p.roc.pitch_alpha = 1.0;
  p.roc.pitch_reference_deg = 10.0;
  BallRollingController c{p, alpha::layout()};
  const JointArray bias = c.posture();
  for (int t = 0; t < 200; ++t) {
    const JointArray q = c.step({0.0, 0.0});  // e = +10 -> sf_F = 0 at once
    EXPECT_EQ(q[joint_index(Leg::L1, Joint::BC)], bias[joint_index(Leg::L1, Joint::BC)]);
    EXPECT_EQ(q[joint_index(Leg::R1, Joint::BC)], bias[joint_index(Leg::R1, Joint::BC)]);
    EXPECT_EQ(c.signal("sf_B"), 1.0);
  }
}

TEST(Controller, WithRocOffTheOutputsEqualLcpgAlone) {
  BallRollingController off{with_variant(ControllerVariant::Lcpg), alpha::layout()};
  BallRollingController reference{with_variant(ControllerVariant::Lcpg), alpha::layout()};
  BallRollingController roc_at_reference{ControllerParams{}, alpha::layout()};
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> angle(-60.0, 60.0);
  for (int t = 0; t < 2000; ++t) {
    const JointArray q = off.step({angle(rng), angle(rng)});
    const JointArray r = reference.step({});
    ASSERT_EQ(q, r) << t;
    // LCPG+ROC at its reference orientation is the LCPG controller too.
    ASSERT_EQ(roc_at_reference.step({0.0, 0.0}), r) << t;
  }
}

TEST(Controller, AblationsRunOnlyTheirPathway) {
  ControllerParams roll_only = with_variant(ControllerVariant::LcpgRoll);
  ControllerParams pitch_only = with_variant(ControllerVariant::LcpgPitch);
  roll_only.roc.imu_filter_alpha = pitch_only.roc.imu_filter_alpha = 1.0;
  BallRollingController r{roll_only, alpha::layout()}, q{pitch_only, alpha::layout()};
  for (int t = 0; t < 50; ++t) {
    r.step({-20.0, -20.0});
    q.step({-20.0, -20.0});
  }
  EXPECT_EQ(r.signal("m_L"), 10.0);  // left side 20 degrees down
  EXPECT_EQ(r.signal("sf_B"), 1.0);
  EXPECT_EQ(r.signal("sf_F"), 1.0);
  EXPECT_EQ(q.signal("m_L"), 0.0);
  EXPECT_EQ(q.signal("roll_inhibition"), 0.0);
  // e_theta = 0 - (-20) = +20: the front legs' BC swing stops, the others' stays.
  EXPECT_LT(q.signal("sf_F"), 1e-6);
  EXPECT_EQ(q.signal("sf_B"), 1.0);
}

TEST(Controller, NonFiniteImuNeverGivesANonFiniteTarget) {
  const ControllerParams p;
  BallRollingController c{p, alpha::layout()};
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> angle(-500.0, 500.0);
  std::bernoulli_distribution bad(0.2);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for (int t = 0; t < 5000; ++t) {
    const bool fault = bad(rng);
    Observation obs{angle(rng), angle(rng)};
    if (fault) (t % 2 ? obs.roll_deg : obs.pitch_deg) = (t % 3 ? nan : (t % 5 ? inf : -inf));
    const JointArray& q = c.step(obs);
    EXPECT_EQ(c.signal("imu_fault"), fault ? 1.0 : 0.0) << t;
    for (Leg leg : kAllLegs) {
      for (Joint j : kAllJoints) {
        const double v = q[joint_index(leg, j)];
        const ServoJoint& limits = c.legs().joints[joint_index(leg, j)];
        ASSERT_TRUE(std::isfinite(v)) << t;
        ASSERT_GE(v, limits.min_rad);
        ASSERT_LE(v, limits.max_rad);
      }
    }
    for (double s : c.signals()) ASSERT_TRUE(std::isfinite(s)) << t;
  }
}

TEST(Controller, SameInputsGiveTheSameOutputsBitForBit) {
  BallRollingController a{ControllerParams{}, alpha::layout()}, b{ControllerParams{}, alpha::layout()};
  std::mt19937 rng(11);
  std::normal_distribution<double> noise(0.0, 12.0);
  std::vector<Observation> inputs;
  for (int t = 0; t < 3000; ++t) inputs.push_back({noise(rng), noise(rng)});
  std::vector<JointArray> first;
  for (const auto& obs : inputs) {
    const JointArray qa = a.step(obs);
    const JointArray qb = b.step(obs);
    ASSERT_EQ(0, std::memcmp(qa.data(), qb.data(), sizeof(qa))) << "step " << first.size();
    first.push_back(qa);
  }
  a.reset();
  for (std::size_t t = 0; t < inputs.size(); ++t) {
    const JointArray qa = a.step(inputs[t]);
    ASSERT_EQ(0, std::memcmp(qa.data(), first[t].data(), sizeof(qa))) << "after reset, step " << t;
  }
}

TEST(Controller, SignalsAreNamedAndReadable) {
  BallRollingController c{ControllerParams{}, alpha::layout()};
  const auto names = c.signal_names();
  ASSERT_EQ(names.size(), signal_count(kLegCount));
  ASSERT_EQ(c.signals().size(), names.size());
  EXPECT_EQ(names.front(), "roll_f_deg");  // the whole-robot signals first
  EXPECT_EQ(names[leg_signal_index(Leg::L1, 0)], "L1.cpg0");
  EXPECT_EQ(names[kMLeftSignal], "m_L");
  EXPECT_EQ(names[kPitchActiveSignal], "pitch_active");
  c.step({});
  for (const char* n : {"R3.cpg1", "L2.pc1", "L2.pc2", "R1.P1", "R1.P12", "L3.mn_FT", "m_L",
                        "m_R", "sf_F", "sf_B", "roll_inhibition", "imu_fault"}) {
    EXPECT_NO_THROW(c.signal(n)) << n;
  }
  EXPECT_EQ(c.signal("R1.cpg0"), c.state().cpg[index(Leg::R1)].output[0]);
  EXPECT_THROW(c.signal("no.such.signal"), std::out_of_range);
}

TEST(Controller, RejectsInconsistentParameters) {
  ControllerParams p;
  p.pfn.pc2_threshold = 0.9;  // above PC1's
  EXPECT_THROW((BallRollingController{p, alpha::layout()}), std::invalid_argument);
  p = ControllerParams{};
  p.motor.groups[0].cf_bias_rad = 0.0;  // outside the front CF range
  EXPECT_THROW((BallRollingController{p, alpha::layout()}), std::invalid_argument);
  p.motor.groups[0].cf_bias_rad = std::nan("");  // NaN is outside every range
  EXPECT_NE(posture_problem(p, alpha::layout()).find("cf_bias_rad"), std::string::npos);
  // More legs than the arrays hold: refused before anything indexes them.
  LegLayout seven = alpha::layout();
  seven.count = kMaxLegs + 1;
  EXPECT_THROW((BallRollingController{ControllerParams{}, seven}), std::invalid_argument);
}

TEST(Controller, ThresholdsTheCpgsOutputNeverCrossesAreRefused) {
  const CpgOutputRange o0 = cpg_output_range(ControllerParams{}.cpg);
  EXPECT_LT(o0.min, -0.8);  // the rolling MI's cycle spans most of (-1, 1)
  EXPECT_GT(o0.max, 0.8);
  ControllerParams p;
  p.pfn.pc1_threshold = o0.max + 0.01;  // PC1 never fires: no leg would lift
  p.pfn.pc2_threshold = o0.max + 0.005;
  EXPECT_NE(validate(p).find("must lie within the CPG's output o0"), std::string::npos) << validate(p);
  p.pfn.pc1_threshold = o0.min - 0.005;  // PC2 never falls: always high
  p.pfn.pc2_threshold = o0.min - 0.01;
  EXPECT_NE(validate(p).find("must lie within the CPG's output o0"), std::string::npos) << validate(p);
  EXPECT_EQ(validate(ControllerParams{}), "");
}

TEST(Controller, RejectsAStartUpThatDoesNotGiveAntiPhase) {
  ControllerParams p;
  EXPECT_EQ(validate(p), "");
  p.cpg.startup_modulatory_input = p.cpg.modulatory_input;  // tau = 2.04 periods at 0.15
  EXPECT_NE(validate(p).find("tripod_delay_steps"), std::string::npos) << validate(p);
  p = ControllerParams{};
  p.tripod_delay_steps = 140;  // a whole walking period: in phase
  EXPECT_NE(validate(p), "");
}

}  // namespace
}  // namespace scarab
