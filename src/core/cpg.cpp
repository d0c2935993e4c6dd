#include "core/cpg.hpp"

#include <algorithm>
#include <cmath>

#include "core/neurons.hpp"
#include "core/units.hpp"

namespace scarab {
namespace {
constexpr double kMinAmplitude = 0.1;
}  // namespace

CpgState cpg_initial_state(const CpgParams& params) {
  CpgState state;
  state.output = {params.initial_output, params.initial_output};
  return state;
}

void cpg_step(const CpgParams& params, CpgState& state) {
  cpg_step(params, params.modulatory_input, state);
}

void cpg_step(const CpgParams& params, double modulatory_input, CpgState& state) {
  const double w_cross = params.cross_weight + modulatory_input;
  const double o0 = state.output[0];
  const double o1 = state.output[1];
  state.output[0] = neuron::tanh_transfer(params.self_weight * o0 + w_cross * o1);
  state.output[1] = neuron::tanh_transfer(-w_cross * o0 + params.self_weight * o1);
}

double cpg_phase_rad(const CpgState& state) {
  return std::atan2(state.output[1], state.output[0]);
}

double tripod_phase_offset_rad(const CpgParams& params, int tripod_delay_steps) {
  // Long enough for both CPGs to reach the rolling limit cycle.
  constexpr int kSettleSteps = 1200;
  CpgState first = cpg_initial_state(params);
  CpgState second = first;
  for (int t = 0; t < tripod_delay_steps + kSettleSteps; ++t) {
    const double mi = t < tripod_delay_steps ? params.startup_modulatory_input : params.modulatory_input;
    cpg_step(params, mi, first);
    if (t >= tripod_delay_steps) cpg_step(params, mi, second);
  }
  // The CPG turns clockwise in (o0, o1) (o1 lags o0), so the leader's phase is
  // the smaller angle.
  const double lead = cpg_phase_rad(second) - cpg_phase_rad(first);
  return std::fmod(lead + 4.0 * kPi, 2.0 * kPi);
}

double cpg_period_steps(const CpgParams& params, int transient_steps, int measured_steps) {
  CpgState state = cpg_initial_state(params);
  for (int t = 0; t < transient_steps; ++t) cpg_step(params, state);
  int first = -1;
  int last = -1;
  int crossings = 0;
  double amplitude = 0.0;
  for (int t = 0; t < measured_steps; ++t) {
    const double before = state.output[0];
    cpg_step(params, state);
    amplitude = std::max(amplitude, std::abs(state.output[0]));
    if (before < 0.0 && state.output[0] >= 0.0) {
      if (first < 0) first = t;
      last = t;
      ++crossings;
    }
  }
  // A decaying spiral also crosses zero; only a sustained oscillation counts.
  if (crossings < 2 || amplitude < kMinAmplitude) return 0.0;
  return static_cast<double>(last - first) / (crossings - 1);
}

CpgOutputRange cpg_output_range(const CpgParams& params, int transient_steps, int measured_steps) {
  CpgState state = cpg_initial_state(params);
  for (int t = 0; t < transient_steps; ++t) cpg_step(params, state);
  CpgOutputRange range{state.output[0], state.output[0]};
  for (int t = 0; t < measured_steps; ++t) {
    cpg_step(params, state);
    range.min = std::min(range.min, state.output[0]);
    range.max = std::max(range.max, state.output[0]);
  }
  return range;
}

}  // namespace scarab
