// The simulated ALPHA is its robot file's, and the robot file the lab's
// 1:1 model: the compiled model against the file (1 mm, 1 degree, 1 g) and
// against the lab's numbers as ARCHITECTURE.md "The lab's ALPHA" gives
// them; the authors' poses on it; the servos' profile.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numbers>
#include <vector>

#include "config/robot_yaml.hpp"
#include "core/units.hpp"
#include "trial/scenario.hpp"
#include "trial/trial.hpp"
#include "sim/model_builder.hpp"
#include "sim/world.hpp"
#include "support/alpha_legs.hpp"

namespace scarab::sim {
namespace {
using namespace scarab::alpha;  // ALPHA's legs by name
std::string joint_name(Leg leg, Joint joint) { return sim::joint_name(std::string(name(leg)), joint); }
std::string foot_geom_name(Leg leg) { return sim::foot_geom_name(std::string(name(leg))); }

using Vec = std::array<double, 3>;
using Quat = std::array<double, 4>;

Quat multiply(const Quat& a, const Quat& b) {
  return {a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3], a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2],
          a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1], a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0]};
}
Vec rotate(const Quat& q, const Vec& v) {
  const Quat p = multiply(multiply(q, {0.0, v[0], v[1], v[2]}), {q[0], -q[1], -q[2], -q[3]});
  return {p[1], p[2], p[3]};
}
Quat unit(Quat q) {
  const double n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  for (double& c : q) c /= n;
  return q;
}
double distance(const Vec& a, const Vec& b) { return std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]); }

struct Frame {
  Vec pos;
  Quat quat;
};

/// Each body's frame in the root's, composed from the robot file alone.
std::map<std::string, Frame> frames_of(const RobotDescription& r) {
  std::map<std::string, Frame> f;
  for (const Body& b : r.bodies) {
    if (b.parent.empty()) {
      f[b.name] = {{0, 0, 0}, {1, 0, 0, 0}};
      continue;
    }
    const Frame& p = f.at(b.parent);
    const Vec at = rotate(p.quat, b.pos_m);
    f[b.name] = {{p.pos[0] + at[0], p.pos[1] + at[1], p.pos[2] + at[2]}, unit(multiply(p.quat, b.quat))};
  }
  return f;
}

/// A direction of the model's world in its torso's frame.
Vec direction_in_torso(const World& w, const Vec& d) {
  const mjtNum* R = w.data()->xmat + 9 * w.torso_body();
  return {R[0] * d[0] + R[3] * d[1] + R[6] * d[2], R[1] * d[0] + R[4] * d[1] + R[7] * d[2],
          R[2] * d[0] + R[5] * d[1] + R[8] * d[2]};
}

/// A point of the model's world in its torso's frame.
Vec in_torso(const World& w, const mjtNum* world_point) {
  const mjtNum* p = w.data()->xpos + 3 * w.torso_body();
  return direction_in_torso(w, {world_point[0] - p[0], world_point[1] - p[1], world_point[2] - p[2]});
}

/// ALPHA's world; `drawn`: the thorax-abdomen joint at its drawn angle
/// (0) instead of the rolling pose's held one, so that every body is where
/// the robot file draws it.
World alpha_world(bool drawn = true) {
  experiments::Scenario s = experiments::default_scenario();
  s.world.leg_setup = LegSetup::NL;
  if (drawn) s.robot.body[static_cast<std::size_t>(BodyJoint::Transversal)].hold_rad = 0.0;
  return World(s.world, s.robot, 1);
}

TEST(LabAlpha, TheModelHasTheRobotFilesJointsAxesAndMasses) {
  const RobotDescription robot = alpha_robot_description();
  World w = alpha_world();
  const mjModel* m = w.model();
  mjData* d = w.data();
  mj_resetData(m, d);  // qpos0: every joint at its drawn angle
  mj_forward(m, d);
  const auto frames = frames_of(robot);
  int joints = 0;
  for (const Body& b : robot.bodies) {
    const int body = b.parent.empty() ? w.torso_body() : mj_name2id(m, mjOBJ_BODY, b.name.c_str());
    ASSERT_GE(body, 0) << b.name;
    EXPECT_NEAR(m->body_mass[body], b.mass_kg, 0.001) << b.name;  // 1 g
    if (b.joint.empty() || b.joint == "TA") continue;
    const int j = mj_name2id(m, mjOBJ_JOINT, b.joint.c_str());
    ASSERT_GE(j, 0) << b.joint;
    ++joints;
    const Frame& f = frames.at(b.name);
    const Vec at = rotate(f.quat, b.joint_pos_m);
    const Vec expected_pos{f.pos[0] + at[0], f.pos[1] + at[1], f.pos[2] + at[2]};
    EXPECT_LT(distance(in_torso(w, d->xanchor + 3 * j), expected_pos), 0.001) << b.joint;  // 1 mm
    const Vec axis = rotate(f.quat, b.joint_axis);
    const Vec model_axis = direction_in_torso(w, {d->xaxis[3 * j], d->xaxis[3 * j + 1], d->xaxis[3 * j + 2]});
    const Vec origin{0.0, 0.0, 0.0};
    const double cosine = (axis[0] * model_axis[0] + axis[1] * model_axis[1] + axis[2] * model_axis[2]) /
                          (distance(axis, origin) * distance(model_axis, origin));
    EXPECT_GT(cosine, std::cos(kRadPerDeg)) << b.joint;  // within 1 degree
  }
  EXPECT_EQ(joints, 18);
}

/// The model's anchor of a joint, in its torso's frame, at qpos0.
Vec anchor(World& w, const std::string& joint) {
  return in_torso(w, w.data()->xanchor + 3 * mj_name2id(w.model(), mjOBJ_JOINT, joint.c_str()));
}

TEST(LabAlpha, TheModelHasTheLabsSegmentsAndLegPositions) {
  // The lab's numbers (ARCHITECTURE.md "The lab's ALPHA", from the joints'
  // frames of dbalpha.usd): coxa 39.4-41.4 mm, femur 180.0 mm, tibia (FT to
  // the foot sphere's centre) 182.6 mm, foot radius 12.5 mm; BC joints
  // L2-L3 108.8, L1-R1 120.1, L2-R2 89.5, L3-R3 116.4 mm apart.
  World w = alpha_world();
  mj_resetData(w.model(), w.data());
  mj_forward(w.model(), w.data());
  for (Leg leg : kAllLegs) {
    SCOPED_TRACE(std::string(name(leg)));
    const Vec bc = anchor(w, joint_name(leg, Joint::BC)), cf = anchor(w, joint_name(leg, Joint::CF)),
              ft = anchor(w, joint_name(leg, Joint::FT));
    const int foot = mj_name2id(w.model(), mjOBJ_GEOM, foot_geom_name(leg).c_str());
    const Vec centre = in_torso(w, w.data()->geom_xpos + 3 * foot);
    EXPECT_GT(1000 * distance(bc, cf), 39.0);
    EXPECT_LT(1000 * distance(bc, cf), 41.8);
    EXPECT_NEAR(1000 * distance(cf, ft), 180.0, 0.2);
    EXPECT_NEAR(1000 * distance(ft, centre), 182.6, 0.5);
    EXPECT_NEAR(1000 * w.model()->geom_size[3 * foot], 12.5, 0.05);
  }
  const auto bc = [&](Leg l) { return anchor(w, joint_name(l, Joint::BC)); };
  EXPECT_NEAR(1000 * distance(bc(Leg::L2), bc(Leg::L3)), 108.8, 0.3);
  EXPECT_NEAR(1000 * distance(bc(Leg::L1), bc(Leg::R1)), 120.1, 0.3);
  EXPECT_NEAR(1000 * distance(bc(Leg::L2), bc(Leg::R2)), 89.5, 0.3);
  EXPECT_NEAR(1000 * distance(bc(Leg::L3), bc(Leg::R3)), 116.4, 0.3);
  EXPECT_NEAR(1000 * distance(bc(Leg::L1), bc(Leg::L2)), 138.9, 0.3);
}

TEST(LabAlpha, TheThoraxIsHeldAtTheTransversalServosRollingAngle) {
  // The lab's TA hinge (base_link -> Thorax) is the transversal servo,
  // held at 0.16 rad while rolling: the front legs' hips turn about TA's
  // axis by that angle, at the same distance from it.
  World drawn = alpha_world(true), held = alpha_world(false);
  for (World* w : {&drawn, &held}) {
    mj_resetData(w->model(), w->data());
    mj_forward(w->model(), w->data());
  }
  const RobotDescription description = alpha_robot_description();  // outlives `thorax`
  const Body* thorax = find_body(description, "Thorax");
  ASSERT_NE(thorax, nullptr);
  ASSERT_EQ(thorax->joint, "TA");
  const Vec axis = rotate(thorax->quat, thorax->joint_axis);  // the rear body's frame = the torso's
  const Vec at = rotate(thorax->quat, thorax->joint_pos_m);
  const Vec pivot{thorax->pos_m[0] + at[0], thorax->pos_m[1] + at[1], thorax->pos_m[2] + at[2]};
  for (Leg leg : {Leg::L1, Leg::R1}) {
    const Vec a = anchor(drawn, joint_name(leg, Joint::BC)), b = anchor(held, joint_name(leg, Joint::BC));
    EXPECT_NEAR(distance(a, pivot), distance(b, pivot), 1e-6);
    // The turn about the axis: the component along it unchanged, the rest
    // turned by 0.16 rad.
    const Vec ra{a[0] - pivot[0], a[1] - pivot[1], a[2] - pivot[2]}, rb{b[0] - pivot[0], b[1] - pivot[1], b[2] - pivot[2]};
    const double along_a = ra[0] * axis[0] + ra[1] * axis[1] + ra[2] * axis[2];
    const double along_b = rb[0] * axis[0] + rb[1] * axis[1] + rb[2] * axis[2];
    EXPECT_NEAR(along_a, along_b, 1e-6);
    const Vec pa{ra[0] - along_a * axis[0], ra[1] - along_a * axis[1], ra[2] - along_a * axis[2]};
    const Vec pb{rb[0] - along_b * axis[0], rb[1] - along_b * axis[1], rb[2] - along_b * axis[2]};
    const Vec zero{0, 0, 0};
    const double cosine = (pa[0] * pb[0] + pa[1] * pb[1] + pa[2] * pb[2]) / (distance(pa, zero) * distance(pb, zero));
    EXPECT_NEAR(std::acos(std::min(1.0, cosine)), 0.16, 1e-6) << name(leg);
    // And turned the right way: +0.16 rad about the axis (right-handed).
    const Vec cross{pa[1] * pb[2] - pa[2] * pb[1], pa[2] * pb[0] - pa[0] * pb[2], pa[0] * pb[1] - pa[1] * pb[0]};
    EXPECT_GT(cross[0] * axis[0] + cross[1] * axis[1] + cross[2] * axis[2], 0.0) << name(leg);
  }
  // The middle and hind legs hang on the rear body and do not move.
  EXPECT_LT(distance(anchor(drawn, "L3_BC"), anchor(held, "L3_BC")), 1e-9);
}

TEST(LabAlpha, TheAuthorsRollingPosePutsTheFrontFeetOnTheGroundAndTheOthersOnTheBallsUpperHalf) {
  // The default trial's placement and settling, then its first sample.
  experiments::Scenario s = experiments::default_scenario();
  s.trial.time_limit_s = 1.0 / 60.0;
  const experiments::TrialOutcome o = experiments::run_trial(s);
  ASSERT_FALSE(o.samples.empty());
  const experiments::TrialSample& first = o.samples.front();
  for (Leg leg : kAllLegs) {
    SCOPED_TRACE(std::string(name(leg)));
    if (group_of(leg) == LegGroup::Front) {
      EXPECT_EQ(first.contacts[index(leg)], FootContact::Ground);
    } else {
      EXPECT_EQ(first.contacts[index(leg)], FootContact::Ball);
      EXPECT_GT(first.feet[index(leg)].z, first.ball.z);  // above the ball's equator
    }
  }
}

TEST(LabAlpha, TheAuthorsWalkingPoseStandsTheRobotOnSixFeet) {
  // The walking pose (hind -0.1 / -0.5 / 0, middle 0.2 / -0.4 / -0.1,
  // front 0.2 / -1.3 / 0 rad), the pose the robot file's bodies are drawn
  // in, held for 2 s with the robot put down upright 2 m from the ball:
  // six feet on the ground, nothing else.
  World w = alpha_world(false);
  mjData* d = w.data();
  JointArray walking{};
  const double pose[kLegGroupCount][kJointsPerLeg] = {{0.2, -1.3, 0.0}, {0.2, -0.4, -0.1}, {-0.1, -0.5, 0.0}};
  const RobotDescription robot = alpha_robot_description();
  for (Leg leg : kAllLegs) {
    for (Joint j : kAllJoints) {
      walking[joint_index(leg, j)] = pose[index(group_of(leg))][index(j)];
      EXPECT_EQ(robot.leg_servos[joint_index(leg, j)].drawn_rad, walking[joint_index(leg, j)]) << joint_name(leg, j);
    }
  }
  w.stand_on_ground(walking, 2.0);
  for (int k = 0; k < 1000; ++k) w.step();
  const FeetReading feet = w.feet();
  for (Leg leg : kAllLegs) EXPECT_EQ(feet.contact[index(leg)], FootContact::Ground) << name(leg);
  EXPECT_FALSE(w.body_touches_ground());
  // Standing: the hips 0.23 m above the feet's centres as drawn, less what
  // the servos give under the robot's weight.
  for (Leg leg : kAllLegs) {
    const int j = mj_name2id(w.model(), mjOBJ_JOINT, joint_name(leg, Joint::BC).c_str());
    EXPECT_GT(d->xanchor[3 * j + 2], 0.18) << name(leg);
  }
  double roll = 0.0, pitch = 0.0;
  w.torso_roll_pitch_deg(roll, pitch);
  EXPECT_LT(std::fabs(roll), 3.0);
  EXPECT_LT(std::fabs(pitch), 6.0);
  EXPECT_EQ(w.warning_count(), 0);
}

TEST(LabAlpha, TheThoraxOnTheFloorIsTheBodyOnTheGround) {
  // The robot on its back, head down, lowered 5 mm at a time until it
  // first touches the floor: its thorax does (the legs point up), and that
  // is the body on the ground, though the thorax is a body of its own,
  // welded to the rear body at the held thorax-abdomen angle.
  World w = alpha_world(false);
  const mjModel* m = w.model();
  mjData* d = w.data();
  const int thorax = mj_name2id(m, mjOBJ_BODY, "Thorax");
  const int floor = mj_name2id(m, mjOBJ_GEOM, kFloorGeom);
  ASSERT_GE(thorax, 0);
  ASSERT_GE(floor, 0);
  constexpr double kHeadDownRad = deg_to_rad(20.0), kStartZm = 1.5, kStepM = 0.005, kAwayFromBallXm = -1.5;
  const mjtNum on_back[4] = {0.0, 1.0, 0.0, 0.0};  // half a turn about x
  const mjtNum head_down[4] = {std::cos(kHeadDownRad / 2), 0.0, std::sin(kHeadDownRad / 2), 0.0};  // about y: +x down
  mjtNum* torso = d->qpos + m->jnt_qposadr[m->body_jntadr[w.torso_body()]];
  mju_mulQuat(torso + 3, head_down, on_back);
  torso[0] = kAwayFromBallXm;
  // The robot's geoms on the floor at the present height (not the ball's).
  const auto robot_on_floor = [&] {
    std::vector<int> geoms;
    for (int c = 0; c < d->ncon; ++c) {
      const mjContact& con = d->contact[c];
      const int other = con.geom1 == floor ? con.geom2 : con.geom2 == floor ? con.geom1 : -1;
      if (other >= 0 && m->body_rootid[m->geom_bodyid[other]] == w.torso_body()) geoms.push_back(other);
    }
    return geoms;
  };
  double z = kStartZm;
  for (; z > 0.0; z -= kStepM) {
    torso[2] = z;
    mj_forward(m, d);
    if (!robot_on_floor().empty()) break;
  }
  const std::vector<int> touching = robot_on_floor();
  ASSERT_FALSE(touching.empty());
  for (int g : touching) EXPECT_EQ(m->geom_bodyid[g], thorax) << mj_id2name(m, mjOBJ_GEOM, g);  // the thorax alone
  EXPECT_TRUE(w.body_touches_ground());
  torso[2] = z + kStepM;  // a step higher nothing touches
  mj_forward(m, d);
  EXPECT_TRUE(robot_on_floor().empty());
  EXPECT_FALSE(w.body_touches_ground());
}

TEST(LabAlpha, TheJointsTurnTheSameWayOnEitherSide) {
  // Standing in the walking pose (facing +x, left legs at +y): BC > 0
  // swings every foot towards the head, CF < 0 lifts it, FT > 0 moves it
  // outwards: one convention for both sides, as the lab's driver sends
  // the same angle to mirrored servos.
  World w = alpha_world(false);
  const RobotDescription robot = alpha_robot_description();
  JointArray drawn{};
  for (std::size_t j = 0; j < kJointCount; ++j) drawn[j] = robot.leg_servos[j].drawn_rad;
  w.stand_on_ground(drawn, 2.0);
  constexpr double kTurnRad = 0.1;
  for (Leg leg : kAllLegs) {
    SCOPED_TRACE(std::string(name(leg)));
    std::vector<JointArray> sets = {drawn, drawn, drawn, drawn};
    sets[1][joint_index(leg, Joint::BC)] += kTurnRad;
    sets[2][joint_index(leg, Joint::CF)] -= kTurnRad;
    sets[3][joint_index(leg, Joint::FT)] += kTurnRad;
    const auto feet = w.foot_positions_at(sets);
    const std::size_t l = index(leg);
    const double outwards = feet[0][l].y > 0.0 ? 1.0 : -1.0;
    EXPECT_EQ(outwards, is_left(leg) ? 1.0 : -1.0);
    EXPECT_GT(feet[1][l].x - feet[0][l].x, 0.01);                  // BC: towards the head
    EXPECT_GT(feet[2][l].z - feet[0][l].z, 0.005);                 // CF < 0: up
    EXPECT_GT(outwards * (feet[3][l].y - feet[0][l].y), 0.01);     // FT: outwards
  }
}

TEST(LabAlpha, NoJointOutrunsTheServosProfile) {
  // The lab's driver sets Profile Velocity 200 (4.80 rad/s) and Profile
  // Acceleration 50 (18.7 rad/s^2); the simulated servo follows the same
  // profile, so no leg joint turns faster in a trial.
  // The gait for 4 s with the robot in the air (gravity off, the monitors
  // that would end the trial off), so that every leg swings its full range.
  experiments::Scenario s = experiments::default_scenario();
  s.trial.time_limit_s = 4.0;
  s.world.gravity_mps2 = 0.0;
  s.trial.lost_ball_time_s = 60.0;
  s.trial.sideways_roll_deg = 180.0;
  s.trial.stall_window_s = 100.0;
  experiments::TrialRunner runner(s);
  const mjModel* m = runner.world().model();
  const double limit = profile_velocity_radps(s.robot.servo_settings);
  double fastest = 0.0;
  while (!runner.finished()) {
    runner.step();
    for (int a = 0; a < m->nu; ++a) {
      const int j = m->actuator_trnid[2 * a];
      fastest = std::max(fastest, std::fabs(runner.world().data()->qvel[m->jnt_dofadr[j]]));
    }
  }
  EXPECT_GT(fastest, 1.0);  // the gait moved
  EXPECT_LE(fastest, limit);
  // The set points themselves never change faster than the profile allows.
  experiments::TrialRunner again(s);
  JointArray previous = again.world().servo_set_points();
  double previous_time = again.world().time();
  while (!again.finished()) {
    again.step();
    const JointArray& now = again.world().servo_set_points();
    const double elapsed = again.world().time() - previous_time;  // 8 or 9 physics steps of 2 ms
    for (std::size_t k = 0; k < kJointCount; ++k) EXPECT_LE(std::fabs(now[k] - previous[k]), limit * elapsed + 1e-9);
    previous = now;
    previous_time = again.world().time();
  }
}

}  // namespace
}  // namespace scarab::sim
