#include "core/controller.hpp"

#include <sstream>
#include <stdexcept>
#include <vector>

#include "core/gait.hpp"
#include "core/neurons.hpp"

namespace scarab {
namespace {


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
LegTargets motor_neurons(const ControllerParams& p, LegGroup group, Side side, const PfnState& pfn,
                         const RocOutput& roc) {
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
    const double m = side == Side::Left ? roc.m_left : roc.m_right;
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

std::string posture_problem(const ControllerParams& params, const LegLayout& legs) {
  for (std::size_t leg = 0; leg < legs.count; ++leg) {
    const LegGroupParams& g = params.motor.groups[index(legs.role[leg])];
    const std::array<double, kJointsPerLeg> bias = {g.bc_bias_rad, g.cf_bias_rad, g.ft_bias_rad};
    for (Joint joint : kAllJoints) {
      const ServoJoint& limits = legs.joints[joint_index(leg, joint)];
      const double bias_rad = bias[index(joint)];
      if (!(limits.min_rad <= bias_rad && bias_rad <= limits.max_rad)) {  // NaN too
        std::ostringstream msg;
        msg << "controller.motor." << name(legs.role[leg]) << "." << (joint == Joint::BC ? "bc" : joint == Joint::CF ? "cf" : "ft")
            << "_bias_rad: " << bias_rad << " rad lies outside " << legs.name[leg]
            << "." << name(joint) << "'s limits [" << limits.min_rad << ", " << limits.max_rad << "] rad";
        return msg.str();
      }
    }
  }
  return "";
}

namespace {

/// Start-up as the authors' real-robot code runs it: before the first
/// control step, the modules of phase group g run (groups - 1 - g) tau
/// steps at the walking MI, so that group g lags group 0 by g tau (with
/// ALPHA's two tripods: the first runs tau steps while the second stays at
/// its initial outputs, and they start in anti-phase; nothing moves).
void start_up(const ControllerParams& p, const LegLayout& legs, ControllerState& s) {
  const int groups = legs.phase_group_count();
  for (std::size_t leg = 0; leg < legs.count; ++leg) {
    const int lead_steps = (groups - 1 - legs.phase_group[leg]) * p.tripod_delay_steps;
    const bool backward = p.motor.groups[index(legs.role[leg])].walk_backward;
    for (int k = 0; k < lead_steps; ++k) {
      cpg_step(p.cpg, p.cpg.startup_modulatory_input, s.cpg[leg]);
      pfn_step(p.pfn, s.cpg[leg].output[0], backward, s.pfn[leg]);
    }
  }
}

/// The layout, once its leg count is checked (before anything indexes its
/// arrays by it).
const LegLayout& checked_layout(const LegLayout& legs) {
  if (legs.count == 0 || legs.count > kMaxLegs) {
    throw std::invalid_argument("robot.legs: " + std::to_string(legs.count) + " legs (allowed: 1 to " +
                                std::to_string(kMaxLegs) + ")");
  }
  return legs;
}

std::vector<std::string> signal_names_of(const LegLayout& legs) {
  std::vector<std::string> n;
  n.reserve(signal_count(legs.count));
  for (std::string_view s : kGlobalSignalNames) n.emplace_back(s);
  for (std::size_t leg = 0; leg < legs.count; ++leg) {
    for (std::string_view s : kLegSignalNames) n.push_back(legs.name[leg] + "." + std::string(s));
  }
  return n;
}

}  // namespace

BallRollingController::BallRollingController(const ControllerParams& params, const LegLayout& legs)
    : params_(params), legs_(checked_layout(legs)), signal_names_(signal_names_of(legs_)) {
  if (const std::string problem = validate(params_); !problem.empty()) {
    throw std::invalid_argument(problem);
  }
  if (const std::string problem = posture_problem(params_, legs_); !problem.empty()) {
    throw std::invalid_argument(problem);
  }
  ControllerState s;
  for (std::size_t leg = 0; leg < legs_.count; ++leg) {
    s.cpg[leg] = cpg_initial_state(params_.cpg);
    s.pfn[leg] = pfn_initial_state(params_.pfn, params_.cpg);
  }
  start_up(params_, legs_, s);
  s.roc = roc_initial_state();
  s.targets = posture();
  s.signals.fill(0.0);
  initial_state_ = s;
  reset();
}

void BallRollingController::reset() { state_ = initial_state_; }

JointArray rolling_posture(const ControllerParams& params, const LegLayout& legs) {
  JointArray q{};
  for (std::size_t leg = 0; leg < legs.count; ++leg) {
    const LegGroupParams& g = params.motor.groups[index(legs.role[leg])];
    const std::array<double, kJointsPerLeg> bias = {g.bc_bias_rad, g.cf_bias_rad, g.ft_bias_rad};
    for (Joint joint : kAllJoints) {
      const std::size_t k = joint_index(leg, joint);
      q[k] = clamp_to(bias[index(joint)], legs.joints[k]);
    }
  }
  return q;
}

JointArray BallRollingController::posture() const { return rolling_posture(params_, legs_); }

const JointArray& BallRollingController::step(const Observation& observation) {
  ControllerState& s = state_;
  const RocOutput roc = roc_step(params_.roc, roll_control_enabled(params_.variant),
                                 pitch_control_enabled(params_.variant), observation.roll_deg,
                                 observation.pitch_deg, s.roc);

  // Every CPG at the rolling MI (the start-up ran before the first step).
  for (std::size_t l = 0; l < legs_.count; ++l) {
    const LegGroupParams& g = params_.motor.groups[index(legs_.role[l])];
    cpg_step(params_.cpg, params_.cpg.modulatory_input, s.cpg[l]);
    PfnState& pfn = s.pfn[l];
    pfn_step(params_.pfn, s.cpg[l].output[0], g.walk_backward, pfn);
    const LegTargets t = motor_neurons(params_, legs_.role[l], legs_.side[l], pfn, roc);
    s.targets[joint_index(l, Joint::BC)] = clamp_to(t.bc, legs_.joints[joint_index(l, Joint::BC)]);
    s.targets[joint_index(l, Joint::CF)] = clamp_to(t.cf, legs_.joints[joint_index(l, Joint::CF)]);
    s.targets[joint_index(l, Joint::FT)] = clamp_to(t.ft, legs_.joints[joint_index(l, Joint::FT)]);
    write_leg_signals(s.signals.data() + leg_signal_index(l, 0), s.cpg[l], pfn, t, commanded_swing(g, pfn));
  }

  double* glob = s.signals.data();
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

double BallRollingController::signal(std::string_view signal_name) const {
  const auto names = signal_names();
  for (std::size_t k = 0; k < names.size(); ++k) {
    if (names[k] == signal_name) return state_.signals[k];
  }
  throw std::out_of_range("unknown controller signal '" + std::string(signal_name) + "'");
}

}  // namespace scarab
