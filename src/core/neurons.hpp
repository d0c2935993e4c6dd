#pragma once
// Transfer functions of the discrete-time, non-spiking neurons (paper Eq. 1):
//   a_i(t+1) = sum_j w_ij o_j(t) + b_i,   o_i = f(a_i).
#include <algorithm>
#include <cmath>

namespace scarab::neuron {

/// Standard neurons (CPG, phase switching network): f = tanh.
inline double tanh_transfer(double activation) { return std::tanh(activation); }

/// Pre-processing neurons PC1/PC2: a step function, +1 at or above the
/// threshold and -1 below it.
inline double step_transfer(double activation, double threshold) {
  return activation >= threshold ? 1.0 : -1.0;
}

/// Motor neurons: piecewise linear, identity between the joint limits and
/// saturated outside them (radians in, radians out).
inline double piecewise_linear(double activation, double lower, double upper) {
  return std::clamp(activation, lower, upper);
}

/// ReLU used by the roll pathway (paper Eq. 3-4).
inline double relu(double x) { return x > 0.0 ? x : 0.0; }

}  // namespace scarab::neuron
