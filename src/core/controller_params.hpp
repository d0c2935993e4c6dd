#pragma once
// Every parameter of the ball-rolling controller, with its default, unit and
// source. Each field is listed once, in visit_fields(), for reading, writing
// and range checking (see config/yaml_io.hpp).
#include <array>
#include <string>
#include <string_view>

#include "core/cpg.hpp"
#include "core/legs.hpp"
#include "core/pfn.hpp"
#include "core/roc.hpp"

namespace scarab {

/// The controllers the paper compares, plus the two ablations.
enum class ControllerVariant { Lcpg, LcpgRoc, LcpgRoll, LcpgPitch };
inline constexpr std::array<std::string_view, 4> kControllerVariantNames = {
    "lcpg", "lcpg+roc", "lcpg+roll", "lcpg+pitch"};

constexpr bool roll_control_enabled(ControllerVariant v) {
  return v == ControllerVariant::LcpgRoc || v == ControllerVariant::LcpgRoll;
}
constexpr bool pitch_control_enabled(ControllerVariant v) {
  return v == ControllerVariant::LcpgRoc || v == ControllerVariant::LcpgPitch;
}

/// Motor-neuron weights and biases of one leg group (front, middle, hind).
/// target = clamp(bias + overall * factor * drive, joint limits), the drive a
/// premotor output (tanh of P11 or P12, about -0.47 .. 0.45), as the
/// authors' code maps it. Angles are the servos' (the lab's convention,
/// the robot file's): each joint turns about its own axis, 0 at servo count
/// 2048.
struct LegGroupParams {
  /// Input neuron i of the PSN: true = walk backward (front legs on the
  /// ground), false = walk forward (middle and hind legs on the ball).
  bool walk_backward = false;
  /// Which PSN output drives BC; CF and FT take the other. The authors' code
  /// drives the front BC from P11 and the middle and hind BC from P12, in
  /// rolling and walking alike. While rolling (front legs backward, the
  /// others forward) BC so follows the PC2 ramp and CF/FT the PC1 ramp on
  /// every leg; while walking (all forward) the front BC follows PC1 and its
  /// CF/FT PC2. true: BC from P12.
  bool bc_from_p12 = false;
  /// Biases b_BC, b_CF, b_FT, rad: the rolling posture.
  double bc_bias_rad = 0.0;
  double cf_bias_rad = 0.0;
  double ft_bias_rad = 0.0;
  /// Amplitude factors W_BC, W_CF, W_FT, dimensionless, with their signs
  /// (the authors' code: the middle and hind CF and the hind FT take the
  /// premotor output negated); multiplied by MotorParams::overall_amplitude_rad.
  double bc_amplitude = 0.0;
  double cf_amplitude = 0.0;
  double ft_amplitude = 0.0;
  // The joint limits, where the motor neurons saturate, are the robot's
  // (RobotDescription::legs), not the controller's.
};

struct MotorParams {
  /// Overall amplitude during rolling, radians per unit factor. The
  /// authors' real-robot code multiplies its front factors by 0.5 and
  /// sends the middle and hind BC without it; the factors below are those
  /// products, so 1.0 here. Range [0, 1.5].
  double overall_amplitude_rad = 1.0;
  /// Indexed by LegGroup. The authors' real-robot rolling code
  /// (real/dungBeetleController: its 'R' mode, the code of the paper's
  /// experiments), as it sends its commands in radians: front BC 0.5 lift
  /// + 0.1, CF 0.5 down - 1.1, FT 0.5 down + 0.25; middle BC 0.6 down +
  /// 0.2, CF -0.2 lift - 0.1, FT 0.3 lift + 0.5; hind BC 0.6 down, CF -0.2
  /// lift - 0.4, FT -0.3 lift + 0.3 (lift = tanh P11, down = tanh P12). The
  /// hind "grab" offset belongs to their walking pose, not to rolling.
  /// Their simulation's values are in configs/controller/authors_simulation.yaml.
  std::array<LegGroupParams, kLegGroupCount> groups{
      LegGroupParams{true, false, 0.1, -1.1, 0.25, 0.5, 0.5, 0.5},
      LegGroupParams{false, true, 0.2, -0.1, 0.5, 0.6, -0.2, 0.3},
      LegGroupParams{false, true, 0.0, -0.4, 0.3, 0.6, -0.2, -0.3}};
};

struct ControllerParams {
  /// Which pathways run (lcpg, lcpg+roc, lcpg+roll, lcpg+pitch).
  ControllerVariant variant = ControllerVariant::LcpgRoc;
  /// Control rate, Hz (paper: 60). Sets only the time axis of logs; the
  /// neurons are discrete. Range [1, 1000].
  double control_rate_hz = 60.0;
  /// tau, control steps: the CPGs of phase group g (the robot file's
  /// legs) start g tau steps after group 0's; on ALPHA, L1, R2, L3 start tau
  /// after R1, L2, R3 (paper: 70). As the authors' real-robot code does
  /// it, the leading modules run these steps at
  /// cpg.startup_modulatory_input before the first control step (nothing
  /// moves), and every CPG runs at cpg.modulatory_input from the first step
  /// on. validate() rejects a combination that does not leave two phase
  /// groups (the tripods, a quadruped's diagonal pairs) in anti-phase.
  /// Range [0, 10000].
  int tripod_delay_steps = 70;
  CpgParams cpg;
  PfnParams pfn;
  MotorParams motor;
  RocParams roc;
};

/// Lists every field once. The visitor V provides:
///   section(key, fn)               nested mapping; fn() visits its fields
///   number(key, double&, min, max) closed range
///   integer(key, int&, min, max)
///   boolean(key, bool&)
///   choice(key, Enum&, names)      one of a closed set of names
template <class V>
void visit_fields(V& v, LegGroupParams& g) {
  v.boolean("walk_backward", g.walk_backward);
  v.boolean("bc_from_p12", g.bc_from_p12);
  v.number("bc_bias_rad", g.bc_bias_rad, -3.1416, 3.1416);
  v.number("cf_bias_rad", g.cf_bias_rad, -3.1416, 3.1416);
  v.number("ft_bias_rad", g.ft_bias_rad, -3.1416, 3.1416);
  v.number("bc_amplitude", g.bc_amplitude, -3.0, 3.0);
  v.number("cf_amplitude", g.cf_amplitude, -3.0, 3.0);
  v.number("ft_amplitude", g.ft_amplitude, -3.0, 3.0);
}

template <class V>
void visit_fields(V& v, ControllerParams& p) {
  v.choice("variant", p.variant, kControllerVariantNames);
  v.number("control_rate_hz", p.control_rate_hz, 1.0, 1000.0);
  v.integer("tripod_delay_steps", p.tripod_delay_steps, 0, 10000);
  v.section("cpg", [&] {
    v.number("modulatory_input", p.cpg.modulatory_input, 0.0, 0.5);
    v.number("startup_modulatory_input", p.cpg.startup_modulatory_input, 0.0, 0.5);
    v.number("self_weight", p.cpg.self_weight, 1.0001, 3.0);
    v.number("cross_weight", p.cpg.cross_weight, 0.0001, 1.0);
    v.number("initial_output", p.cpg.initial_output, 0.0001, 0.9999);
  });
  v.section("pfn", [&] {
    v.choice("psn_input", p.pfn.psn_input, kPsnInputNames);
    v.number("pc1_threshold", p.pfn.pc1_threshold, -0.9999, 0.9999);
    v.number("pc2_threshold", p.pfn.pc2_threshold, -0.9999, 0.9999);
    v.integer("max_up_steps", p.pfn.max_up_steps, 1, 1000);
    v.integer("max_down_steps", p.pfn.max_down_steps, 1, 1000);
    v.integer("pc2_delay_steps", p.pfn.pc2_delay_steps, 0, static_cast<int>(kMaxPc2DelaySteps));
    v.number("vrn_input_weight", p.pfn.vrn_input_weight, 0.0, 10.0);
    v.number("vrn_drive", p.pfn.vrn_drive, 0.0, 5.0);
    v.number("psn_input_weight", p.pfn.psn_input_weight, 0.0, 10.0);
    v.number("psn_gate_weight", p.pfn.psn_gate_weight, -20.0, 0.0);
    v.number("psn_shift_weight", p.pfn.psn_shift_weight, -10.0, 10.0);
    v.number("psn_shift_bias", p.pfn.psn_shift_bias, -10.0, 10.0);
    v.number("psn_output_weight", p.pfn.psn_output_weight, -10.0, 10.0);
    v.number("psn_output_bias", p.pfn.psn_output_bias, -10.0, 10.0);
  });
  v.section("motor", [&] {
    v.number("overall_amplitude_rad", p.motor.overall_amplitude_rad, 0.0, 1.5);
    for (std::size_t g = 0; g < kLegGroupCount; ++g) {
      v.section(name(static_cast<LegGroup>(g)), [&] { visit_fields(v, p.motor.groups[g]); });
    }
  });
  v.section("roc", [&] {
    v.number("imu_filter_alpha", p.roc.imu_filter_alpha, 0.0001, 1.0);
    v.number("roll_reference_deg", p.roc.roll_reference_deg, -45.0, 45.0);
    v.number("roll_threshold_deg", p.roc.roll_threshold_deg, 0.0, 45.0);
    v.number("inhibition_threshold_deg", p.roc.inhibition_threshold_deg, 0.0, 45.0);
    v.number("k_cf_rad_per_deg", p.roc.k_cf_rad_per_deg, 0.0, 0.5);
    v.number("k_ft_rad_per_deg", p.roc.k_ft_rad_per_deg, 0.0, 1.0);
    v.boolean("inhibition_always", p.roc.inhibition_always);
    v.number("pitch_reference_deg", p.roc.pitch_reference_deg, -90.0, 90.0);
    v.number("pitch_range_deg", p.roc.pitch_range_deg, 0.0001, 90.0);
    v.number("pitch_alpha", p.roc.pitch_alpha, 0.0001, 1.0);
    v.number("pitch_active_below", p.roc.pitch_active_below, 0.0001, 1.0);
  });
}

/// Largest distance from pi of the tripods' steady phase offset that
/// validate() accepts, radians (an eighth of a cycle).
inline constexpr double kTripodPhaseToleranceRad = 0.785;

/// Checks that cross the fields' own ranges. Returns an empty string when the
/// parameters are consistent, else "key: what is wrong (allowed ...)".
std::string validate(const ControllerParams& params);

}  // namespace scarab
