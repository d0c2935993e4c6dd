#include "experiments/stroke.hpp"

#include <cmath>

#include "core/controller.hpp"
#include "core/cpg.hpp"
#include "experiments/trial.hpp"

namespace scarab::experiments {
namespace {

sim::Vec3 minus(const sim::Vec3& a, const sim::Vec3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
double dot(const sim::Vec3& a, const sim::Vec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
sim::Vec3 cross(const sim::Vec3& a, const sim::Vec3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
double norm(const sim::Vec3& a) { return std::sqrt(dot(a, a)); }
sim::Vec3 unit(const sim::Vec3& a) {
  const double n = norm(a);
  return n > 0.0 ? sim::Vec3{a.x / n, a.y / n, a.z / n} : sim::Vec3{};
}

/// Unit directions at a foot: where it must move (relative to the torso)
/// and the surface normal there.
struct FootFrame {
  sim::Vec3 along, normal;
};

FootFrame foot_frame(Leg leg, const sim::Vec3& foot, const sim::Vec3& ball, const sim::Vec3& rolling) {
  if (group_of(leg) == LegGroup::Front) return {{-rolling.x, -rolling.y, 0.0}, {0.0, 0.0, 1.0}};
  const sim::Vec3 radial = unit(minus(foot, ball));
  const sim::Vec3 spin_axis = cross({0.0, 0.0, 1.0}, rolling);
  return {unit(cross(spin_axis, radial)), radial};
}

}  // namespace

ControllerCycle controller_cycle(const ControllerParams& params, const std::array<ServoJoint, kJointCount>& limits,
                                 double pitch_deg) {
  BallRollingController controller(params, limits);
  const double period_steps = cpg_period_steps(params.cpg);
  const long cycle_steps = std::lround(period_steps);
  const long warm_up = params.tripod_delay_steps + 2 * cycle_steps;
  const Observation imu{0.0, pitch_deg};
  for (long k = 0; k < warm_up; ++k) controller.step(imu);
  ControllerCycle cycle;
  cycle.period_s = period_steps / params.control_rate_hz;
  for (long k = 0; k < cycle_steps; ++k) {
    cycle.targets.push_back(controller.step(imu));
    StanceFlags stance{};
    for (Leg leg : kAllLegs) {
      stance[index(leg)] = controller.signal_by_index(leg_signal_index(leg, kSwingLegSignal)) == 0.0;
    }
    cycle.stance.push_back(stance);
  }
  return cycle;
}

std::array<StanceStroke, kLegCount> stance_strokes(const sim::World& world, const ControllerCycle& cycle) {
  const auto feet = world.foot_positions_at(cycle.targets);
  const sim::Vec3 ball = world.ball_position();
  const sim::Vec3 torso = world.torso_position();
  const sim::Vec3 rolling = unit({ball.x - torso.x, ball.y - torso.y, 0.0});
  std::array<StanceStroke, kLegCount> strokes{};
  const std::size_t n = feet.size();
  for (Leg leg : kAllLegs) {
    const std::size_t l = index(leg);
    StanceStroke& s = strokes[l];
    for (std::size_t k = 0; k < n; ++k) {
      const std::size_t next = (k + 1) % n;
      if (!cycle.stance[k][l] || !cycle.stance[next][l]) continue;
      const FootFrame frame = foot_frame(leg, feet[k][l], ball, rolling);
      const sim::Vec3 step = minus(feet[next][l], feet[k][l]);
      s.along_m += dot(step, frame.along);
      s.normal_m += std::abs(dot(step, frame.normal));
    }
    s.speed_mps = cycle.period_s > 0.0 ? s.along_m / cycle.period_s : 0.0;
  }
  return strokes;
}

ControllerCycle with_only_joint(const ControllerCycle& cycle, Joint moving) {
  ControllerCycle held = cycle;
  const double n = static_cast<double>(cycle.targets.size());
  for (std::size_t j = 0; j < kJointCount; ++j) {
    if (j % kJointsPerLeg == index(moving)) continue;
    double mean = 0.0;
    for (const JointArray& t : cycle.targets) mean += t[j] / n;
    for (JointArray& t : held.targets) t[j] = mean;
  }
  return held;
}

StrokeTable measure_stance_strokes(const Scenario& scenario) {
  TrialRunner runner(scenario);
  const Scenario& resolved = runner.resolved();
  const ControllerCycle cycle =
      controller_cycle(resolved.controller, resolved.robot.legs, resolved.controller.roc.pitch_reference_deg);
  StrokeTable rows{};
  rows[0] = stance_strokes(runner.world(), cycle);
  for (std::size_t k = 0; k < kAllJoints.size(); ++k) {
    rows[k + 1] = stance_strokes(runner.world(), with_only_joint(cycle, kAllJoints[k]));
  }
  return rows;
}

}  // namespace scarab::experiments
