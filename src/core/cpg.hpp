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
  /// MI while rolling, dimensionless (authors' code: default_front_MI =
  /// default_back_MI = 0.15, a period of 34.3 control steps, 0.57 s at
  /// 60 Hz). Range [0, 0.5].
  double modulatory_input = 0.15;
  /// MI during the start-up, while the second tripod waits its tau steps
  /// (authors' code: the walking default_MI 0.01, a period of about 144
  /// steps, so tau = 70 is about half a period). The CPG map is odd-
  /// symmetric, so the anti-phase survives the switch to the rolling MI.
  /// Range [0, 0.5].
  double startup_modulatory_input = 0.01;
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

/// One update of Eq. 1 for the two CPG neurons at the rolling MI (no
/// allocation).
void cpg_step(const CpgParams& params, CpgState& state);
/// The same at an explicit MI (the start-up runs at startup_modulatory_input).
void cpg_step(const CpgParams& params, double modulatory_input, CpgState& state);

/// Phase of the CPG, radians in (-pi, pi]: atan2(o1, o0).
double cpg_phase_rad(const CpgState& state);

/// Steady phase lead of the first tripod's CPG over the second's, radians in
/// [0, 2 pi), after the start-up the controller runs (the second tripod
/// starts tripod_delay_steps later, both at startup_mi until then, then at
/// the rolling MI). Pi is anti-phase. Computed, not used in the loop.
double tripod_phase_offset_rad(const CpgParams& params, int tripod_delay_steps);

/// Period in control steps, measured from upward zero crossings of o0 after
/// the transient (a tool for tests, documentation and start-up; not called in
/// the control loop). Returns 0 if the CPG does not oscillate.
double cpg_period_steps(const CpgParams& params, int transient_steps = 600,
                        int measured_steps = 1200);

/// The lowest and highest o0 of the limit cycle, after the transient, over
/// the same window (a tool for checks; not called in the control loop).
struct CpgOutputRange {
  double min = 0.0, max = 0.0;
};
CpgOutputRange cpg_output_range(const CpgParams& params, int transient_steps = 600, int measured_steps = 1200);

}  // namespace scarab
