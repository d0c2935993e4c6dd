#include "trial/stroke.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/controller.hpp"
#include "config/yaml_io.hpp"
#include "core/cpg.hpp"
#include "trial/trial.hpp"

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

FootFrame foot_frame(bool on_ground, const sim::Vec3& foot, const sim::Vec3& ball, const sim::Vec3& rolling) {
  if (on_ground) return {{-rolling.x, -rolling.y, 0.0}, {0.0, 0.0, 1.0}};
  const sim::Vec3 radial = unit(minus(foot, ball));
  const sim::Vec3 spin_axis = cross({0.0, 0.0, 1.0}, rolling);
  return {unit(cross(spin_axis, radial)), radial};
}

/// v rotated by the unit quaternion q (w x y z), or by its inverse.
sim::Vec3 rotate(const std::array<double, 4>& q, const sim::Vec3& v, bool inverse) {
  mjtNum quat[4] = {q[0], q[1], q[2], q[3]};
  if (inverse) mju_negQuat(quat, quat);
  const mjtNum in[3] = {v.x, v.y, v.z};
  mjtNum out[3];
  mju_rotVecQuat(out, in, quat);
  return {out[0], out[1], out[2]};
}

}  // namespace

ControllerCycle controller_cycle(const ControllerParams& params, const LegLayout& legs, double pitch_deg) {
  BallRollingController controller(params, legs);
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
    for (std::size_t leg = 0; leg < legs.count; ++leg) {
      stance[leg] = controller.signal_by_index(leg_signal_index(leg, kSwingLegSignal)) == 0.0;
    }
    cycle.stance.push_back(stance);
  }
  return cycle;
}

PerLeg<StanceStroke> stance_strokes(const sim::World& world, const ControllerCycle& cycle,
                                    const PerLeg<bool>& on_ground) {
  const auto feet = world.foot_positions_at(cycle.targets);
  const sim::Vec3 ball = world.ball_position();
  const sim::Vec3 torso = world.torso_position();
  const sim::Vec3 rolling = unit({ball.x - torso.x, ball.y - torso.y, 0.0});
  PerLeg<StanceStroke> strokes{};
  const std::size_t n = feet.size();
  for (std::size_t l = 0; l < world.leg_count(); ++l) {
    StanceStroke& s = strokes[l];
    // Height above the surface, up to a constant: z, or the distance from the ball's centre.
    auto height = [&](const sim::Vec3& foot) {
      return on_ground[l] ? foot.z : norm(minus(foot, ball));
    };
    double lowest_stance = std::numeric_limits<double>::infinity();
    double highest_swing = -std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < n; ++k) {
      if (cycle.stance[k][l]) lowest_stance = std::min(lowest_stance, height(feet[k][l]));
      else highest_swing = std::max(highest_swing, height(feet[k][l]));
      const std::size_t next = (k + 1) % n;
      if (!cycle.stance[k][l] || !cycle.stance[next][l]) continue;
      const FootFrame frame = foot_frame(on_ground[l], feet[k][l], ball, rolling);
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
  for (std::size_t j = 0; j < kMaxJoints; ++j) {
    if (j % kJointsPerLeg == index(moving)) continue;
    double mean = 0.0;
    for (const JointArray& t : cycle.targets) mean += t[j] / n;
    for (JointArray& t : held.targets) t[j] = mean;
  }
  return held;
}

FrontFeetStatics front_feet_statics(const sim::Vec3& com, const sim::Vec3& ball_contact,
                                    const sim::Vec3& left_front_foot, const sim::Vec3& right_front_foot) {
  const double px = left_front_foot.x, py = left_front_foot.y;
  const double ux = right_front_foot.x - px, uy = right_front_foot.y - py;
  double nx = 0.0, ny = 0.0;
  const double u = std::hypot(ux, uy);
  if (u > 0.0) {
    nx = -uy / u;
    ny = ux / u;
  } else {  // both feet in one place: the normal points at the ball
    const double b = std::hypot(ball_contact.x - px, ball_contact.y - py);
    nx = b > 0.0 ? (ball_contact.x - px) / b : 1.0;
    ny = b > 0.0 ? (ball_contact.y - py) / b : 0.0;
  }
  double ball_side = (ball_contact.x - px) * nx + (ball_contact.y - py) * ny;
  if (ball_side < 0.0) {
    nx = -nx;
    ny = -ny;
    ball_side = -ball_side;
  }
  const double com_side = (com.x - px) * nx + (com.y - py) * ny;
  FrontFeetStatics s;
  s.front_feet_m = ball_side;
  s.com_m = ball_side - com_side;
  s.front_share = ball_side > 0.0 ? s.com_m / ball_side : std::numeric_limits<double>::quiet_NaN();
  return s;
}

namespace {

/// The front leg on `side` (legs.count if none).
std::size_t front_leg(const LegLayout& legs, Side side) {
  for (std::size_t l = 0; l < legs.count; ++l) {
    if (legs.role[l] == LegGroup::Front && legs.side[l] == side) return l;
  }
  return legs.count;
}

}  // namespace

SettledPosture settled_posture(const sim::World& world, const LegLayout& legs) {
  const std::size_t left = front_leg(legs, Side::Left), right = front_leg(legs, Side::Right);
  if (left == legs.count || right == legs.count) {
    throw std::invalid_argument("the stroke's statics need a front leg on each side (robot.legs)");
  }
  SettledPosture p;
  p.feet = world.feet();
  p.body_on_ball = world.body_touches_ball();
  double roll = 0.0;
  world.torso_roll_pitch_deg(roll, p.pitch_deg);
  const double weight_n = world.robot_mass_kg() * -world.model()->opt.gravity[2];
  p.front_load_share = (p.feet.ground_load_n[left] + p.feet.ground_load_n[right]) / weight_n;
  const sim::Vec3 ball = world.ball_position();
  p.ball_drift_m = std::hypot(ball.x, ball.y);
  p.statics = front_feet_statics(world.robot_com(), {ball.x, ball.y, 0.0}, p.feet.ground_load_point[left],
                                 p.feet.ground_load_point[right]);
  return p;
}

StrokeReport measure_stance_strokes(const Scenario& scenario) {
  const LegLayout robot_legs = leg_layout(scenario.robot);
  if (front_leg(robot_legs, Side::Left) == robot_legs.count || front_leg(robot_legs, Side::Right) == robot_legs.count) {
    throw config::ConfigError("robot.legs: the stroke's statics need a front leg on each side; " + scenario.robot.name +
                              " has not");
  }
  TrialRunner runner(scenario);
  const Scenario& resolved = runner.resolved();
  const LegLayout legs = leg_layout(resolved.robot);
  const ControllerCycle cycle = controller_cycle(resolved.controller, legs, resolved.controller.roc.pitch_reference_deg);
  const PerLeg<bool> on_ground = ground_legs(supports_of(resolved.task, legs));
  StrokeReport report;
  report.legs = resolved.robot.legs;
  report.strokes[0] = stance_strokes(runner.world(), cycle, on_ground);
  for (std::size_t k = 0; k < kAllJoints.size(); ++k) {
    report.strokes[k + 1] = stance_strokes(runner.world(), with_only_joint(cycle, kAllJoints[k]), on_ground);
  }
  report.posture = settled_posture(runner.world(), legs);
  return report;
}

void RealizedStrokeMeter::add(const sim::Vec3& ball, const std::array<double, 4>& ball_quat, const sim::Vec3& torso,
                              const PerLeg<sim::Vec3>& feet, const StanceFlags& stance) {
  const Step now{ball, ball_quat, torso, feet, stance};
  if (has_previous_) {
    const Step& was = previous_;
    const sim::Vec3 rolling = unit({was.ball.x - was.torso.x, was.ball.y - was.torso.y, 0.0});
    for (std::size_t l = 0; l < leg_count_; ++l) {
      if (!was.stance[l] || !now.stance[l]) continue;
      const FootFrame frame = foot_frame(on_ground_[l], was.feet[l], was.ball, rolling);
      const sim::Vec3 relative = minus(minus(now.feet[l], now.torso), minus(was.feet[l], was.torso));
      along_m_[l] += dot(relative, frame.along);
      sim::Vec3 under = was.feet[l];  // the ground does not move
      if (!on_ground_[l]) {
        // The ball's material point that was under the foot, where the ball has carried it.
        const sim::Vec3 body = rotate(was.ball_quat, minus(was.feet[l], was.ball), true);
        const sim::Vec3 r = rotate(now.ball_quat, body, false);
        under = {now.ball.x + r.x, now.ball.y + r.y, now.ball.z + r.z};
      }
      slip_m_[l] += norm(minus(now.feet[l], under));
    }
  }
  previous_ = now;
  has_previous_ = true;
}

PerLeg<double> RealizedStrokeMeter::stance_speed_mps(double duration_s) const {
  PerLeg<double> v{};
  for (std::size_t l = 0; l < leg_count_; ++l) v[l] = duration_s > 0.0 ? along_m_[l] / duration_s : 0.0;
  return v;
}

PerLeg<double> RealizedStrokeMeter::slip_speed_mps(double duration_s) const {
  PerLeg<double> v{};
  for (std::size_t l = 0; l < leg_count_; ++l) v[l] = duration_s > 0.0 ? slip_m_[l] / duration_s : 0.0;
  return v;
}

}  // namespace scarab::experiments
