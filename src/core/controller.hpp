#pragma once
// The ball-rolling controller: one LCPG module (CPG + PFN + motor neurons)
// per leg, tripod coupling by delayed activation, and ROC (paper section 4).
//
//   BallRollingController c(params);
//   c.reset();
//   every 1/60 s: const JointArray& q = c.step({roll_deg, pitch_deg});
//
// step() allocates nothing and reads no clock; the same observations give
// the same targets bit for bit. Every internal signal is readable by name.
#include <array>
#include <cstddef>
#include <span>
#include <string>
#include <string_view>

#include "core/controller_params.hpp"
#include "core/robot_description.hpp"

namespace scarab {

/// What the controller senses: the IMU's roll and pitch, degrees, in the
/// sensor's axes; ControllerParams::imu maps them to the controller's
/// convention (roll > 0 with the right side down, pitch > 0 with the head
/// up; x forward, y left, z up). In the head-down rolling posture the pitch is negative; when the
/// ball runs away the body falls towards level, the pitch rises above
/// theta_r, e_theta < 0 and the middle and hind legs stop pushing (sf_B),
/// which is the paper's pitch response. Nothing else is sensed: the paper's
/// controller uses no joint feedback.
struct Observation {
  double roll_deg = 0.0;
  double pitch_deg = 0.0;
};

/// Per-leg signals, in this order, named "<leg>.<signal>": CPG outputs, PC
/// step neurons, the PC1 ramp and the delayed PC2 ramp, the PSN P1..P12, the
/// motor neurons (rad) and the commanded swing (1 while the PC neuron that
/// drives the leg's CF is high).
inline constexpr std::array<std::string_view, 22> kLegSignalNames = {
    "cpg0", "cpg1", "pc1", "pc2", "ramp_pc1", "ramp_pc2", "P1",    "P2",    "P3",    "P4",    "P5",
    "P6",   "P7",   "P8",  "P9",  "P10",      "P11",      "P12",   "mn_BC", "mn_CF", "mn_FT", "swing"};
inline constexpr std::size_t kSwingLegSignal = 21;
/// Whole-robot signals, after the per-leg ones. roll_active and pitch_active
/// are roll_control_active() and pitch_control_active() (core/roc.hpp), the
/// one definition every report uses.
inline constexpr std::array<std::string_view, 12> kGlobalSignalNames = {
    "roll_f_deg", "pitch_f_deg", "e_roll_deg",      "e_pitch_deg", "m_L",         "m_R",
    "sf_F",       "sf_B",        "roll_inhibition", "imu_fault",   "roll_active", "pitch_active"};
inline constexpr std::size_t kSignalCount =
    kLegCount * kLegSignalNames.size() + kGlobalSignalNames.size();

/// Index in signals() of a whole-robot signal (for loggers that read many
/// steps without looking names up).
constexpr std::size_t global_signal_index(std::size_t k) {
  return kLegCount * kLegSignalNames.size() + k;
}
inline constexpr std::size_t kMLeftSignal = global_signal_index(4);
inline constexpr std::size_t kMRightSignal = global_signal_index(5);
inline constexpr std::size_t kSfFrontSignal = global_signal_index(6);
inline constexpr std::size_t kSfBackSignal = global_signal_index(7);
inline constexpr std::size_t kRollInhibitionSignal = global_signal_index(8);
inline constexpr std::size_t kRollActiveSignal = global_signal_index(10);
inline constexpr std::size_t kPitchActiveSignal = global_signal_index(11);
/// Index in signals() of a per-leg signal.
constexpr std::size_t leg_signal_index(Leg leg, std::size_t k) {
  return index(leg) * kLegSignalNames.size() + k;
}


struct ControllerState {
  long step_count = 0;
  std::array<CpgState, kLegCount> cpg{};
  std::array<PfnState, kLegCount> pfn{};
  RocState roc{};
  JointArray targets{};
  std::array<double, kSignalCount> signals{};
};

/// "" if the rolling posture (the motor-neuron biases) lies inside the joint
/// limits, else which bias and which joint's limits.
std::string posture_problem(const ControllerParams& params, const std::array<ServoJoint, kJointCount>& limits);

/// The rolling posture the motor-neuron biases define, within the joint
/// limits, rad (what the motor neurons give with every drive at zero).
JointArray rolling_posture(const ControllerParams& params, const std::array<ServoJoint, kJointCount>& limits);

class BallRollingController {
 public:
  /// Throws std::invalid_argument when validate(params) finds a problem.
  /// The motor neurons saturate at the joint limits (the robot's
  /// description).
  explicit BallRollingController(const ControllerParams& params,
                                 const std::array<ServoJoint, kJointCount>& limits);

  /// Back to the state before the first step (CPGs at their initial outputs,
  /// filters empty, scale factors 1), targets at the rolling posture.
  void reset();

  /// One control step at the control rate. No allocation, no clock.
  const JointArray& step(const Observation& observation);

  const ControllerParams& params() const { return params_; }
  /// theta_r, deg, from the next step on (the control loop measures it
  /// before the first step; the state does not depend on it until then).
  void set_pitch_reference_deg(double theta_r_deg) { params_.roc.pitch_reference_deg = theta_r_deg; }
  const ControllerState& state() const { return state_; }
  const JointArray& targets() const { return state_.targets; }
  long step_count() const { return state_.step_count; }

  /// Targets of the posture the motor-neuron biases define (within the
  /// joint limits), radians.
  JointArray posture() const;
  const std::array<ServoJoint, kJointCount>& limits() const { return limits_; }

  std::span<const double> signals() const { return state_.signals; }
  double signal_by_index(std::size_t k) const { return state_.signals[k]; }
  /// Names of signals(), in the same order (built once, on first use).
  static std::span<const std::string> signal_names();
  /// Value of a signal by name; throws std::out_of_range for an unknown name.
  /// Linear search: for tools and tests, not for the control loop.
  double signal(std::string_view signal_name) const;

 private:
  ControllerParams params_;
  std::array<ServoJoint, kJointCount> limits_;
  ControllerState initial_state_;
  ControllerState state_;
};

}  // namespace scarab
