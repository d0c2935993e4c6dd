#include "core/pfn.hpp"

#include <algorithm>

#include "core/neurons.hpp"

namespace scarab {
namespace {

// PSN weights and biases (paper-facts, neurons indexed 0..11 = P1..P12).
constexpr double kGateWeight = -5.0;       // w(2,0) = w(3,1) = w(4,0) = w(5,1)
constexpr double kShiftWeight = 0.5;       // w(6,2) = w(7,3) = w(8,4) = w(9,5)
constexpr double kShiftBias = 0.5;         // b6..b9
constexpr double kOutputWeight = 3.0;      // w(10,6) = w(10,7) = w(11,8) = w(11,9)
constexpr double kOutputBias = -1.35;      // b10, b11
constexpr double kRampInputWeight = 1.0;   // our choice (see pfn.hpp)

/// Output of an open PSN channel for a ramp value x (closed channel adds ~0).
double open_channel(double x) {
  const double hidden = neuron::tanh_transfer(kRampInputWeight * x);
  const double shifted = neuron::tanh_transfer(kShiftWeight * hidden + kShiftBias);
  return neuron::tanh_transfer(kOutputWeight * shifted + kOutputBias);
}

struct ChannelRange {
  double low;
  double high;
};

const ChannelRange& channel_range() {
  static const ChannelRange range{open_channel(-1.0), open_channel(1.0)};
  return range;
}

void advance(PhaseRamp& ramp, bool high, int max_up_steps, int max_down_steps) {
  if (high != ramp.high) {
    // The phase that just ended sets the expected duration of its next occurrence.
    if (ramp.high) {
      ramp.last_high_steps = std::clamp(ramp.steps_in_phase, 1, max_up_steps);
    } else {
      ramp.last_low_steps = std::clamp(ramp.steps_in_phase, 1, max_down_steps);
    }
    ramp.high = high;
    ramp.steps_in_phase = 0;
  }
  ++ramp.steps_in_phase;
  const int expected = ramp.high ? ramp.last_high_steps : ramp.last_low_steps;
  ramp.progress = std::min(1.0, static_cast<double>(ramp.steps_in_phase) / expected);
}

/// Durations of the high and low phases of step(o0 >= threshold) on the CPG's
/// limit cycle, averaged over a few periods.
void limit_cycle_durations(const CpgParams& cpg, double threshold, int& high_steps,
                           int& low_steps) {
  CpgState state = cpg_initial_state(cpg);
  for (int t = 0; t < 600; ++t) cpg_step(cpg, state);
  bool high = state.output[0] >= threshold;
  int run = 0;
  long high_total = 0, low_total = 0;
  int high_runs = 0, low_runs = 0;
  bool counting = false;  // the first run is partial
  for (int t = 0; t < 2000; ++t) {
    cpg_step(cpg, state);
    const bool now = state.output[0] >= threshold;
    ++run;
    if (now != high) {
      if (counting) {
        if (high) {
          high_total += run;
          ++high_runs;
        } else {
          low_total += run;
          ++low_runs;
        }
      }
      counting = true;
      high = now;
      run = 0;
    }
  }
  high_steps = high_runs > 0 ? static_cast<int>(high_total / high_runs) : 1;
  low_steps = low_runs > 0 ? static_cast<int>(low_total / low_runs) : 1;
}

}  // namespace

PfnState pfn_initial_state(const PfnParams& params, const CpgParams& cpg) {
  PfnState state;
  int high = 1, low = 1;
  limit_cycle_durations(cpg, params.pc1_threshold, high, low);
  state.protraction.last_high_steps = std::clamp(high, 1, params.max_up_steps);
  state.protraction.last_low_steps = std::clamp(low, 1, params.max_down_steps);
  limit_cycle_durations(cpg, params.pc2_threshold, high, low);
  state.lift.last_high_steps = std::clamp(high, 1, params.max_up_steps);
  state.lift.last_low_steps = std::clamp(low, 1, params.max_down_steps);
  // Start as in the middle of a stance: fully protracted, foot down.
  state.protraction.high = false;
  state.lift.high = false;
  state.protraction_ramp = 1.0;
  state.bc_drive = 1.0;
  return state;
}

void pfn_step(const PfnParams& params, double cpg_output0, bool walk_backward, PfnState& state) {
  // Pre-processing neurons (step functions) and the ramps rebuilt from them.
  state.pc1 = neuron::step_transfer(cpg_output0, params.pc1_threshold);
  state.pc2 = neuron::step_transfer(cpg_output0, params.pc2_threshold);
  advance(state.protraction, state.pc1 > 0.0, params.max_up_steps, params.max_down_steps);
  advance(state.lift, state.pc2 > 0.0, params.max_up_steps, params.max_down_steps);

  const double p = state.protraction.progress;
  state.protraction_ramp = state.protraction.high ? -1.0 + 2.0 * p : 1.0 - 2.0 * p;
  const double q = state.lift.progress;
  state.lift_ramp = state.lift.high ? 1.0 - 2.0 * std::abs(2.0 * q - 1.0) : -1.0;

  // Phase switching network.
  auto& n = state.psn;
  n[0] = walk_backward ? 1.0 : 0.0;
  n[1] = 1.0 - n[0];
  n[2] = neuron::tanh_transfer(kRampInputWeight * state.protraction_ramp + kGateWeight * n[0]);
  n[3] = neuron::tanh_transfer(-kRampInputWeight * state.protraction_ramp + kGateWeight * n[1]);
  n[4] = neuron::tanh_transfer(kRampInputWeight * state.lift_ramp + kGateWeight * n[0]);
  n[5] = neuron::tanh_transfer(kRampInputWeight * state.lift_ramp + kGateWeight * n[1]);
  for (std::size_t k = 6; k <= 9; ++k) {
    n[k] = neuron::tanh_transfer(kShiftWeight * n[k - 4] + kShiftBias);
  }
  n[10] = neuron::tanh_transfer(kOutputWeight * (n[6] + n[7]) + kOutputBias);
  n[11] = neuron::tanh_transfer(kOutputWeight * (n[8] + n[9]) + kOutputBias);

  // Map the monotone PSN outputs back onto the ramps' ranges.
  const ChannelRange& range = channel_range();
  const double span = range.high - range.low;
  state.bc_drive = std::clamp(2.0 * (n[10] - range.low) / span - 1.0, -1.0, 1.0);
  state.lift_drive = std::clamp((n[11] - range.low) / span, 0.0, 1.0);
}

}  // namespace scarab
