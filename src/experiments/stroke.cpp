#include "experiments/stroke.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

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
    // Height above the surface, up to a constant: z, or the distance from the ball's centre.
    auto height = [&](const sim::Vec3& foot) {
      return group_of(leg) == LegGroup::Front ? foot.z : norm(minus(foot, ball));
    };
    double lowest_stance = std::numeric_limits<double>::infinity();
    double highest_swing = -std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < n; ++k) {
      if (cycle.stance[k][l]) lowest_stance = std::min(lowest_stance, height(feet[k][l]));
      else highest_swing = std::max(highest_swing, height(feet[k][l]));
      const std::size_t next = (k + 1) % n;
      if (!cycle.stance[k][l] || !cycle.stance[next][l]) continue;
      const FootFrame frame = foot_frame(leg, feet[k][l], ball, rolling);
      const sim::Vec3 step = minus(feet[next][l], feet[k][l]);
      s.along_m += dot(step, frame.along);
      s.normal_m += std::abs(dot(step, frame.normal));
    }
    s.speed_mps = cycle.period_s > 0.0 ? s.along_m / cycle.period_s : 0.0;
    if (std::isfinite(lowest_stance) && std::isfinite(highest_swing)) s.clearance_m = highest_swing - lowest_stance;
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

SettledPosture settled_posture(const sim::World& world) {
  SettledPosture p;
  p.feet = world.feet();
  p.body_on_ball = world.body_touches_ball();
  double roll = 0.0;
  world.imu_roll_pitch_deg(roll, p.pitch_deg);
  const double weight_n = world.robot_mass_kg() * -world.model()->opt.gravity[2];
  p.front_load_share =
      (p.feet.normal_force_n[index(Leg::L1)] + p.feet.normal_force_n[index(Leg::R1)]) / weight_n;
  return p;
}

StrokeReport measure_stance_strokes(const Scenario& scenario) {
  TrialRunner runner(scenario);
  const Scenario& resolved = runner.resolved();
  const ControllerCycle cycle =
      controller_cycle(resolved.controller, resolved.robot.legs, resolved.controller.roc.pitch_reference_deg);
  StrokeReport report;
  report.strokes[0] = stance_strokes(runner.world(), cycle);
  for (std::size_t k = 0; k < kAllJoints.size(); ++k) {
    report.strokes[k + 1] = stance_strokes(runner.world(), with_only_joint(cycle, kAllJoints[k]));
  }
  report.posture = settled_posture(runner.world());
  return report;
}

}  // namespace scarab::experiments
