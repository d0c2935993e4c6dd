#include "sim/placement.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "core/units.hpp"
#include "sim/model_builder.hpp"

namespace scarab::sim {
namespace {

/// Lowest point of a foot geom (sphere or capsule) in world z.
double geom_bottom(const mjModel* m, const mjData* d, int geom) {
  const double r = m->geom_size[3 * geom];
  double z = d->geom_xpos[3 * geom + 2] - r;
  if (m->geom_type[geom] == mjGEOM_CAPSULE) {
    const double half = m->geom_size[3 * geom + 1];
    z -= std::abs(d->geom_xmat[9 * geom + 8]) * half;  // local z axis tilt
  }
  return z;
}

/// The robot approaches the ball along -x in steps of this, m.
constexpr double kApproachStepM = 0.002;
/// Start of the approach beyond the ball's radius, m.
constexpr double kApproachStartM = 1.2;
/// The ball is raised clear of the ground in steps of this, m, at most
/// kMaxBallRaiseSteps of them (0.4 m: far above any bump).
constexpr double kBallRaiseStepM = 0.001;
constexpr int kMaxBallRaiseSteps = 400;
/// Where the robot waits, along x, while the ball is placed, m: far from it.
constexpr double kParkedRobotXM = 50.0;

/// Whether a part of the robot (not the ground) comes within the gap of the
/// ball in the current state.
bool robot_within_gap_of_ball(const mjModel* m, mjData* d, int ball_body, double gap_m) {
  mj_forward(m, d);
  for (int c = 0; c < d->ncon; ++c) {
    const mjContact& con = d->contact[c];
    const int b1 = m->geom_bodyid[con.geom1], b2 = m->geom_bodyid[con.geom2];
    if ((b1 == ball_body) != (b2 == ball_body) && b1 != 0 && b2 != 0 && con.dist < gap_m) return true;
  }
  return false;
}

/// The first torso x, on the approach's 2 mm grid from r + 1.2 m towards
/// -r, at which a part of the robot comes within the gap of the ball; past
/// the grid's end if none does. Found in strides of `stride` steps, then
/// step by step within the stride: the same x as a scan of every step, since
/// the distance between two convex geoms shrinks and then grows as one
/// passes the other, and the robot leans on the ball long before anything
/// passes it (a test compares the two in every condition; Figure 2's 440
/// trials were unchanged bit for bit).
double first_touching_x(World& world, double gap_m, std::size_t stride) {
  const mjModel* m = world.model();
  mjData* d = world.data();
  std::vector<double> grid;  // accumulated as a stepping loop would, so equal bit for bit
  const double r = world.ball_radius();
  double x = r + kApproachStartM;
  for (; x > -r; x -= kApproachStepM) grid.push_back(x);
  mjtNum* torso = d->qpos + world.torso_qpos();
  const auto touching = [&](std::size_t k) {
    torso[0] = grid[k];
    return robot_within_gap_of_ball(m, d, world.ball_body(), gap_m);
  };
  std::size_t clear = 0;  // every step before this is clear of the ball
  for (std::size_t end = 0; clear < grid.size(); clear = end + 1) {
    end = std::min(clear + stride - 1, grid.size() - 1);
    if (!touching(end)) continue;
    for (std::size_t k = clear; k < end; ++k) {
      if (touching(k)) return grid[k];
    }
    return grid[end];
  }
  return x;
}

/// Raises the ball (at rest on the ground at its radius plus a step) in
/// steps of kBallRaiseStepM until none of its contacts remains: on uneven
/// ground it clears the bumps and then drops less than a step.
void raise_ball_until_clear(World& world, mjtNum* ball) {
  const mjModel* m = world.model();
  mjData* d = world.data();
  const auto touches_ball = [&](const mjContact& c) {
    return m->geom_bodyid[c.geom1] == world.ball_body() || m->geom_bodyid[c.geom2] == world.ball_body();
  };
  for (int iter = 0; iter < kMaxBallRaiseSteps; ++iter) {
    mj_forward(m, d);
    bool touching = false;
    for (int c = 0; c < d->ncon && !touching; ++c) touching = touches_ball(d->contact[c]);
    if (!touching) return;
    ball[2] += kBallRaiseStepM;
  }
  throw SimError("the ball cannot be placed clear of the ground within " +
                 std::to_string(kBallRaiseStepM * kMaxBallRaiseSteps) + " m");
}

}  // namespace

void place_robot(World& world, const JointArray& posture, const Placement& placement, const PerLeg<bool>& ground_feet) {
  if (!world.has_ball()) throw SimError("the rolling placement needs an object (world.object: ball or cylinder)");
  if (!std::isfinite(placement.initial_pitch_deg) || !std::isfinite(placement.gap_m)) {
    throw SimError("the rolling placement needs its initial pitch and gap (trial.initial_pitch_deg, trial.placement_gap_m)");
  }
  mjModel* m = world.model();
  mjData* d = world.data();
  mj_resetData(m, d);
  world.set_joint_angles(posture);

  // Ball resting on the ground at the origin (on uneven ground: raised in
  // 1 mm steps until it clears the terrain; it then drops less than 1 mm).
  const double r = world.ball_radius();
  mjtNum* ball = d->qpos + world.ball_qpos();
  ball[0] = 0.0;
  ball[1] = 0.0;
  ball[2] = r + kBallRaiseStepM;
  // Park the robot far away while the ball is placed.
  d->qpos[world.torso_qpos()] = kParkedRobotXM;
  raise_ball_until_clear(world, ball);
  // Torso pitched head down about y, head pointing +x (away from the ball).
  mjtNum* torso = d->qpos + world.torso_qpos();
  const double half = 0.5 * deg_to_rad(placement.initial_pitch_deg);
  torso[3] = std::cos(half);
  torso[4] = 0.0;
  torso[5] = std::sin(half);
  torso[6] = 0.0;
  torso[0] = r + 0.3;
  torso[1] = 0.0;
  torso[2] = 0.5;
  // Lower the torso until the lowest front foot touches the ground
  // (mean ground level; on uneven ground the loop below raises it clear).
  mj_kinematics(m, d);
  double lowest = 1e9;
  for (std::size_t leg = 0; leg < world.leg_count(); ++leg) {
    if (ground_feet[leg]) lowest = std::min(lowest, geom_bottom(m, d, world.foot_geom(leg)));
  }
  if (!(lowest < 1e9)) throw SimError("the rolling placement needs a leg on the ground (a front leg)");
  torso[2] -= lowest - placement.gap_m;
  // Then approach the ball from the robot's side until any part of the robot
  // comes within the gap of it: the posture leans on the ball as it is.
  const auto stride = static_cast<std::size_t>(std::max(1, placement.approach_stride));
  torso[0] = first_touching_x(world, placement.gap_m, stride) + kApproachStepM;
  // Nothing may start inside the ground either: raise until clear.
  world.raise_until_clear(World::ClearOf::Everything);
}

}  // namespace scarab::sim
