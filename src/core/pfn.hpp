#pragma once
// Pattern formation network (PFN) of one leg (paper section 4).
//
// 1. Pre-processing. PC1 and PC2 are step neurons on the CPG output o0 with
//    thresholds 0.8 and 0.5 (paper-facts). Their high phases are short (about
//    22 % and 36 % of a period) and nested (PC1 inside PC2), so
//    they mark the swing; the low phases mark the stance. From each step
//    signal a ramp is rebuilt whose rise and fall last as long as the last
//    measured high and low phases (capped at 20 and 70 steps, paper-facts):
//      - PC1 gives the protraction ramp in [-1, 1]: it rises during the short
//        swing and falls during the long stance (short swing, long stance);
//      - PC2 gives the lift ramp in [-1, 1]: a triangle that goes up and down
//        during PC2's high phase and rests at -1 during the stance. Because
//        PC2's window contains PC1's, the foot is off the ground for all of
//        the protraction.
// 2. Phase switching network (PSN), neurons P1..P12 (= neurons 0..11 of the
//    facts' weight list). Input neuron i selects the walking direction:
//    i = 0 forward (middle and hind legs on the ball), i = 1 backward (front
//    legs on the ground).
//      P1 = i, P2 = 1 - i                     (linear input neurons)
//      P3 = tanh( ramp_bc   - 5 P1)   forward protraction channel
//      P4 = tanh(-ramp_bc   - 5 P2)   backward channel: protraction reversed
//      P5 = tanh( ramp_lift - 5 P1)   lift, forward channel
//      P6 = tanh( ramp_lift - 5 P2)   lift, backward channel
//      P7..P10 = tanh(0.5 P3..P6 + 0.5)       (a closed channel gives ~0)
//      P11 = tanh(3 P7 + 3 P8 - 1.35)  BC drive
//      P12 = tanh(3 P9 + 3 P10 - 1.35) lift drive (CF, FT)
//    The weights -5, 0.5, 0.5 (bias), 3 and -1.35 (bias) are the facts'
//    PSN weights; the unit weights from the ramps and the gating by i are
//    our reading of the PSN's role (the paper names the neurons, not these
//    connections). Reversing the protraction ramp while keeping the lift
//    timing reverses the stepping direction: a forward-walking leg moves its
//    BC backward during stance, a backward-walking leg forward.
// 3. P11 and P12 are mapped back linearly onto [-1, 1] and [0, 1] (the PSN
//    chain is monotone; its end points are computed once) and drive the
//    motor neurons.
#include <array>

#include "core/cpg.hpp"

namespace scarab {

struct PfnParams {
  /// PC1 threshold on the CPG output o0 (paper-facts: 0.8). Range (-1, 1).
  double pc1_threshold = 0.8;
  /// PC2 threshold on o0 (paper-facts: 0.5); must be below PC1's so that the
  /// lift window contains the protraction. Range (-1, 1).
  double pc2_threshold = 0.5;
  /// Cap on the remembered duration of a high (swing) phase, control steps
  /// (paper-facts: 20). Range [1, 1000].
  int max_up_steps = 20;
  /// Cap on the remembered duration of a low (stance) phase, control steps
  /// (paper-facts: 70). Range [1, 1000].
  int max_down_steps = 70;
};

inline constexpr std::size_t kPsnNeuronCount = 12;

/// Rebuilds a ramp from a step signal: counts the steps of the current phase
/// and remembers how long the last high and low phases lasted.
struct PhaseRamp {
  bool high = false;
  int steps_in_phase = 0;
  int last_high_steps = 1;
  int last_low_steps = 1;
  /// Progress through the current phase in [0, 1].
  double progress = 0.0;
};

struct PfnState {
  PhaseRamp protraction;  // from PC1
  PhaseRamp lift;         // from PC2
  double pc1 = -1.0;
  double pc2 = -1.0;
  double protraction_ramp = -1.0;  // [-1, 1]
  double lift_ramp = -1.0;         // [-1, 1]
  std::array<double, kPsnNeuronCount> psn{};
  double bc_drive = 0.0;    // [-1, 1], +1 = most protracted (forward walking)
  double lift_drive = 0.0;  // [0, 1], 1 = highest lift
};

/// Initial PFN state. The remembered phase durations are those of the CPG's
/// limit cycle (measured here, once, by running a copy of the CPG), so the
/// first steps already have the steady-state ramp shape.
PfnState pfn_initial_state(const PfnParams& params, const CpgParams& cpg);

/// One update from the leg's CPG output o0 and the direction input i
/// (true = walk backward). No allocation.
void pfn_step(const PfnParams& params, double cpg_output0, bool walk_backward, PfnState& state);

}  // namespace scarab
