#include "core/controller.hpp"

#include <sstream>
#include <stdexcept>
#include <vector>

#include "core/gait.hpp"
#include "core/neurons.hpp"

namespace scarab {
namespace {

constexpr std::size_t kLegSignals = kLegSignalNames.size();
constexpr std::size_t kGlobalBase = kLegCount * kLegSignals;

/// The motor neuron's piecewise-linear transfer: saturation at the joint's limits.
double clamp_to(double value, const ServoJoint& limits) {
  return neuron::piecewise_linear(value, limits.min_rad, limits.max_rad);
}

struct LegTargets {
  double bc, cf, ft;  // motor-neuron activities before the joint limits, rad
};

/// Motor neurons of one leg: bias + weight * premotor output; ROC scales the
/// BC amplitude (Eq. 10-11), stretches the low side's front leg (Eq. 5-6)
/// and holds the middle and hind legs while tilted.
LegTargets motor_neurons(const ControllerParams& p, Leg leg, const PfnState& pfn, const RocOutput& roc) {
  const LegGroup group = group_of(leg);
  const LegGroupParams& g = p.motor.groups[index(group)];
  const double bc_drive = g.bc_from_p12 ? pfn.cf_drive : pfn.bc_drive;
  const double cf_drive = g.bc_from_p12 ? pfn.bc_drive : pfn.cf_drive;
  const LegTargets bias{g.bc_bias_rad, g.cf_bias_rad, g.ft_bias_rad};
  const double overall = p.motor.overall_amplitude_rad;
  const double scale = group == LegGroup::Front ? roc.sf_front : roc.sf_back;
  LegTargets t{bias.bc + scale * overall * g.bc_amplitude * bc_drive,
               bias.cf + overall * g.cf_amplitude * cf_drive,
               bias.ft + overall * g.ft_amplitude * cf_drive};
  if (group == LegGroup::Front) {
    // The low side's front leg stretches (Eq. 5-6; +CF, +FT in the lab's
    // convention).
    const double m = is_left(leg) ? roc.m_left : roc.m_right;
    t.cf += p.roc.k_cf_rad_per_deg * m;
    t.ft += p.roc.k_ft_rad_per_deg * m;
  } else if (roc.roll_inhibition) {
    t = bias;  // shunting inhibition
  }
  return t;
}

/// The leg's commanded swing: the PC neuron whose ramp drives its CF is high
/// (PC1 for every leg in the authors' rolling; PC2's undelayed step where CF
/// follows PC2, as the front legs' in their walking).
bool commanded_swing(const LegGroupParams& g, const PfnState& pfn) {
  return (g.bc_from_p12 == g.walk_backward ? pfn.pc2 : pfn.pc1) > 0.0;
}

void write_leg_signals(double* sig, const CpgState& cpg, const PfnState& pfn, const LegTargets& t,
                       bool swing) {
  sig[0] = cpg.output[0];
  sig[1] = cpg.output[1];
  sig[2] = pfn.pc1;
  sig[3] = pfn.pc2;
  sig[4] = pfn.ramp1.value;
  sig[5] = pfn.pc2_ramp_delayed;
  for (std::size_t k = 0; k < kPsnNeuronCount; ++k) sig[6 + k] = pfn.psn[k];
  sig[18] = t.bc;
  sig[19] = t.cf;
  sig[20] = t.ft;
  sig[kSwingLegSignal] = swing ? 1.0 : 0.0;
}

}  // namespace

std::string posture_problem(const ControllerParams& params, const std::array<ServoJoint, kJointCount>& limits_of) {
  for (Leg leg : kAllLegs) {
    const LegGroupParams& g = params.motor.groups[index(group_of(leg))];
    const std::array<double, kJointsPerLeg> bias = {g.bc_bias_rad, g.cf_bias_rad, g.ft_bias_rad};
    for (Joint joint : kAllJoints) {
      const ServoJoint& limits = limits_of[joint_index(leg, joint)];
      const double bias_rad = bias[index(joint)];
      if (bias_rad < limits.min_rad || bias_rad > limits.max_rad) {
        std::ostringstream msg;
        msg << "controller.motor." << name(group_of(leg)) << "." << (joint == Joint::BC ? "bc" : joint == Joint::CF ? "cf" : "ft")
            << "_bias_rad: " << bias_rad << " rad lies outside " << name(leg)
            << "." << name(joint) << "'s limits [" << limits.min_rad << ", " << limits.max_rad << "] rad";
        return msg.str();
      }
    }
  }
  return "";
}

BallRollingController::BallRollingController(const ControllerParams& params,
                                             const std::array<ServoJoint, kJointCount>& limits)
    : params_(params), limits_(limits) {
  if (const std::string problem = validate(params_); !problem.empty()) {
    throw std::invalid_argument(problem);
  }
  if (const std::string problem = posture_problem(params_, limits_); !problem.empty()) {
    throw std::invalid_argument(problem);
  }
  ControllerState s;
  for (std::size_t leg = 0; leg < kLegCount; ++leg) {
    s.cpg[leg] = cpg_initial_state(params_.cpg);
    s.pfn[leg] = pfn_initial_state(params_.pfn, params_.cpg);
  }
  // Start-up as the authors' real-robot code runs it: before the first
  // control step, the first tripod's modules run tau steps at the walking
  // MI while the second's stay at their initial outputs, so that the
  // robot starts with the tripods in anti-phase (no motion during them).
  for (int k = 0; k < params_.tripod_delay_steps; ++k) {
    for (Leg leg : kFirstTripod) {
      const std::size_t l = index(leg);
      cpg_step(params_.cpg, params_.cpg.startup_modulatory_input, s.cpg[l]);
      pfn_step(params_.pfn, s.cpg[l].output[0], params_.motor.groups[index(group_of(leg))].walk_backward, s.pfn[l]);
    }
  }
  s.roc = roc_initial_state();
  s.targets = posture();
  s.signals.fill(0.0);
  initial_state_ = s;
  reset();
}

void BallRollingController::reset() { state_ = initial_state_; }

JointArray rolling_posture(const ControllerParams& params, const std::array<ServoJoint, kJointCount>& limits) {
  JointArray q{};
  for (Leg leg : kAllLegs) {
    const LegGroupParams& g = params.motor.groups[index(group_of(leg))];
    q[joint_index(leg, Joint::BC)] = clamp_to(g.bc_bias_rad, limits[joint_index(leg, Joint::BC)]);
    q[joint_index(leg, Joint::CF)] = clamp_to(g.cf_bias_rad, limits[joint_index(leg, Joint::CF)]);
    q[joint_index(leg, Joint::FT)] = clamp_to(g.ft_bias_rad, limits[joint_index(leg, Joint::FT)]);
  }
  return q;
}

JointArray BallRollingController::posture() const { return rolling_posture(params_, limits_); }

const JointArray& BallRollingController::step(const Observation& observation) {
  ControllerState& s = state_;
  double roll = 0.0, pitch = 0.0;
  map_imu(params_.imu, observation.roll_deg, observation.pitch_deg, roll, pitch);
  const RocOutput roc = roc_step(params_.roc, roll_control_enabled(params_.variant),
                                 pitch_control_enabled(params_.variant), roll, pitch, s.roc);

  // Every CPG at the rolling MI (the start-up ran before the first step).
  for (Leg leg : kAllLegs) {
    const std::size_t l = index(leg);
    const LegGroupParams& g = params_.motor.groups[index(group_of(leg))];
    cpg_step(params_.cpg, params_.cpg.modulatory_input, s.cpg[l]);
    PfnState& pfn = s.pfn[l];
    pfn_step(params_.pfn, s.cpg[l].output[0], g.walk_backward, pfn);
    const LegTargets t = motor_neurons(params_, leg, pfn, roc);
    s.targets[joint_index(leg, Joint::BC)] = clamp_to(t.bc, limits_[joint_index(leg, Joint::BC)]);
    s.targets[joint_index(leg, Joint::CF)] = clamp_to(t.cf, limits_[joint_index(leg, Joint::CF)]);
    s.targets[joint_index(leg, Joint::FT)] = clamp_to(t.ft, limits_[joint_index(leg, Joint::FT)]);
    write_leg_signals(s.signals.data() + l * kLegSignals, s.cpg[l], pfn, t, commanded_swing(g, pfn));
  }

  double* glob = s.signals.data() + kGlobalBase;
  glob[0] = s.roc.has_sample ? s.roc.roll_filtered_deg : params_.roc.roll_reference_deg;
  glob[1] = s.roc.has_sample ? s.roc.pitch_filtered_deg : params_.roc.pitch_reference_deg;
  glob[2] = roc.roll_error_deg;
  glob[3] = roc.pitch_error_deg;
  glob[4] = roc.m_left;
  glob[5] = roc.m_right;
  glob[6] = roc.sf_front;
  glob[7] = roc.sf_back;
  glob[8] = roc.roll_inhibition ? 1.0 : 0.0;
  glob[9] = roc.imu_fault ? 1.0 : 0.0;
  glob[10] = roll_control_active(roc) ? 1.0 : 0.0;
  glob[11] = pitch_control_active(params_.roc, roc) ? 1.0 : 0.0;

  ++s.step_count;
  return s.targets;
}

std::span<const std::string> BallRollingController::signal_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    n.reserve(kSignalCount);
    for (Leg leg : kAllLegs) {
      for (std::string_view s : kLegSignalNames) n.push_back(std::string(name(leg)) + "." + std::string(s));
    }
    for (std::string_view s : kGlobalSignalNames) n.emplace_back(s);
    return n;
  }();
  return names;
}

double BallRollingController::signal(std::string_view signal_name) const {
  const auto names = signal_names();
  for (std::size_t k = 0; k < names.size(); ++k) {
    if (names[k] == signal_name) return state_.signals[k];
  }
  throw std::out_of_range("unknown controller signal '" + std::string(signal_name) + "'");
}

}  // namespace scarab
