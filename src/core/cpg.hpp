#pragma once
// Two-neuron SO(2)-like central pattern generator of one leg (paper section
// 4; weights of the Manoonpong CPG family, paper-facts):
//   a0(t+1) =  w_self * o0(t) + (w_cross + MI) * o1(t)
//   a1(t+1) = -(w_cross + MI) * o0(t) + w_self * o1(t)
//   o_k = tanh(a_k)
// The modulatory input MI sets the frequency: a larger MI, a shorter period.
#include <array>

namespace scarab {

struct CpgParams {
  /// MI, dimensionless. Our choice for rolling (paper-facts give 0.15 for the
  /// authors' setting): 0.203 gives a period of 28.0 steps (0.47 s at 60 Hz),
  /// so the tripod delay of 70 steps is 2.50 periods, i.e. anti-phase. With
  /// MI 0.15 (34.3 steps) the same delay would leave the tripods 0.25 rad
  /// apart, nearly in phase; of the MIs that put 70 steps at an odd number
  /// of half periods (0.092: 46.8 steps, 0.203: 28.0) we take the one
  /// nearer the authors' stepping rate. Range [0, 0.5].
  double modulatory_input = 0.203;
  /// w00 = w11, dimensionless (paper-facts: 1.4). Range (1, 3].
  double self_weight = 1.4;
  /// Base of the cross weights w01 = -w10 = cross_weight + MI (paper-facts:
  /// 0.18). Range (0, 1].
  double cross_weight = 0.18;
  /// Initial outputs o0(0) = o1(0) (paper-facts: 0.1). Range (0, 1).
  double initial_output = 0.1;
};

struct CpgState {
  std::array<double, 2> output{};
};

/// Initial state of the CPG.
CpgState cpg_initial_state(const CpgParams& params);

/// One update of Eq. 1 for the two CPG neurons (no allocation).
void cpg_step(const CpgParams& params, CpgState& state);

/// Period in control steps, measured from upward zero crossings of o0 after
/// the transient (a tool for tests, documentation and start-up; not called in
/// the control loop). Returns 0 if the CPG does not oscillate.
double cpg_period_steps(const CpgParams& params, int transient_steps = 600,
                        int measured_steps = 1200);

}  // namespace scarab
