// The compiled model obeys the project's physics rules, for every variant.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

#include <unistd.h>

#include "config/robot_yaml.hpp"
#include "core/units.hpp"
#include "config/yaml_io.hpp"
#include "trial/scenario.hpp"
#include "trial/trial.hpp"
#include "sim/model_builder.hpp"
#include "sim/mujoco_robot.hpp"
#include "sim/placement.hpp"
#include "sim/world.hpp"

namespace scarab::sim {
namespace {

struct Variant {
  BallKind ball;
  TerrainKind terrain;
  LegSetup legs;
};

std::vector<Variant> all_variants() {
  std::vector<Variant> v;
  for (BallKind b : {BallKind::Soft, BallKind::Rigid}) {
    for (TerrainKind t : {TerrainKind::Flat, TerrainKind::Uneven, TerrainKind::Wall}) {
      for (LegSetup l : {LegSetup::NL, LegSetup::FL, LegSetup::FLSM}) v.push_back({b, t, l});
    }
  }
  return v;
}

experiments::Scenario scenario_for(const Variant& v) {
  experiments::Scenario s = experiments::default_scenario();
  experiments::set_ball(s, v.ball);
  s.world.terrain_kind = v.terrain;
  s.world.leg_setup = v.legs;
  return s;
}

bool in_robot(const mjModel* m, int body, int torso) { return body > 0 && m->body_rootid[body] == torso; }

TEST(WorldModel, ObeysThePhysicsRulesInEveryVariant) {
  for (const Variant& v : all_variants()) {
    const experiments::Scenario s = scenario_for(v);
    World world(s.world, s.robot, 7);
    const mjModel* m = world.model();
    SCOPED_TRACE(std::string(kBallKindNames[static_cast<int>(v.ball)]) + "/" +
                 std::string(kTerrainKindNames[static_cast<int>(v.terrain)]) + "/" +
                 std::string(kLegSetupNames[static_cast<int>(v.legs)]));
    const int torso = world.torso_body();
    const int ball = world.ball_body();

    // Masses: the robot 4.7 kg in every leg setup, the balls as in the paper.
    double robot_mass = 0.0;
    for (int b = 1; b < m->nbody; ++b) {
      if (in_robot(m, b, torso)) robot_mass += m->body_mass[b];
    }
    EXPECT_NEAR(robot_mass, 4.7, 1e-9);
    EXPECT_NEAR(m->body_mass[ball], v.ball == BallKind::Soft ? 2.0 : 4.6, 1e-12);
    // A thin shell: I = 2/3 m r^2 about every axis.
    const double r = world.ball_radius();
    EXPECT_NEAR(r, 0.3, 1e-12);
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(m->body_inertia[3 * ball + k], 2.0 / 3.0 * m->body_mass[ball] * r * r, 1e-9);
    }
    EXPECT_DOUBLE_EQ(m->opt.gravity[2], -9.81);
    EXPECT_LE(m->opt.timestep, 0.002);

    // Nothing ties the robot to the ball: no equality constraints, the ball
    // is a free body with no children, no actuator acts on it.
    EXPECT_EQ(m->neq, 0);
    EXPECT_EQ(m->body_jntnum[ball], 1);
    EXPECT_EQ(m->jnt_type[m->body_jntadr[ball]], mjJNT_FREE);
    for (int b = 0; b < m->nbody; ++b) {
      if (b != ball) {
        EXPECT_NE(m->body_parentid[b], ball);
      }
    }
    // Servos: 18 position actuators on robot joints, torque limited to the
    // XM430-W350's 4.1 N m or less.
    EXPECT_EQ(m->nu, 18);
    for (int a = 0; a < m->nu; ++a) {
      EXPECT_EQ(m->actuator_trntype[a], mjTRN_JOINT);
      const int joint = m->actuator_trnid[2 * a];
      EXPECT_TRUE(in_robot(m, m->jnt_bodyid[joint], torso));
      EXPECT_TRUE(m->actuator_forcelimited[a]);
      EXPECT_GE(m->actuator_forcerange[2 * a], -4.1);
      EXPECT_LE(m->actuator_forcerange[2 * a + 1], 4.1);
    }
    // No contact from contype/conaffinity ("larger of the two"): every pair
    // is explicit, with a friction within the range of real materials.
    for (int g = 0; g < m->ngeom; ++g) {
      EXPECT_EQ(m->geom_contype[g], 0) << mj_id2name(m, mjOBJ_GEOM, g);
      EXPECT_EQ(m->geom_conaffinity[g], 0) << mj_id2name(m, mjOBJ_GEOM, g);
    }
    EXPECT_GT(m->npair, 100);
    for (int k = 0; k < m->npair; ++k) {
      EXPECT_GE(m->pair_friction[5 * k], 0.2) << k;
      EXPECT_LE(m->pair_friction[5 * k], 1.5) << k;
    }
    // Nothing is applied: the external force buffers stay zero while stepping.
    for (int k = 0; k < 200; ++k) world.step();
    for (int k = 0; k < 6 * m->nbody; ++k) EXPECT_EQ(world.data()->xfrc_applied[k], 0.0);
    for (int k = 0; k < m->nv; ++k) EXPECT_EQ(world.data()->qfrc_applied[k], 0.0);
    EXPECT_EQ(world.warning_count(), 0) << world.first_warning();
  }
}

/// Friction and rolling coefficients of the explicit pair of two named geoms.
const mjtNum* pair_friction(const mjModel* m, const char* a, const char* b) {
  const int ga = mj_name2id(m, mjOBJ_GEOM, a), gb = mj_name2id(m, mjOBJ_GEOM, b);
  for (int k = 0; k < m->npair; ++k) {
    if ((m->pair_geom1[k] == ga && m->pair_geom2[k] == gb) || (m->pair_geom1[k] == gb && m->pair_geom2[k] == ga)) {
      return m->pair_friction + 5 * k;
    }
  }
  return nullptr;
}

/// The model's name of the first colliding shape of body `name` (the robot
/// file's root is the model's torso).
std::string body_geom(const std::string& name) {
  const RobotDescription robot = alpha_robot_description();
  const Body* b = find_body(robot, name);
  for (const Shape& shape : b->shapes) {
    if (shape.collides) return (b->parent.empty() ? std::string(kTorsoBody) : b->name) + ":" + shape.name;
  }
  return "";
}

/// The same of the leg segment that `joint` ("L1_CF": the femur) moves.
std::string segment_geom(const std::string& joint) {
  for (const Body& b : alpha_robot_description().bodies) {
    if (b.joint == joint) return body_geom(b.name);
  }
  return "";
}

World make(BallKind ball, TerrainKind terrain, LegSetup legs) {
  const experiments::Scenario s = scenario_for({ball, terrain, legs});
  return World(s.world, s.robot, 7);
}

// Every MuJoCo warning fails a trial: those mjData counts, and one the
// engine raises through mju_warning alone within a step; a full scene is
// the renderer's (a video's), not the physics', and fails nothing, though
// MuJoCo also passes it to mju_warning.
TEST(WorldModel, EveryPhysicsWarningCountsAndARenderersDoesNot) {
  World world(experiments::default_scenario().world, alpha_robot_description(), 1);
  EXPECT_EQ(world.warning_count(), 0);
  mj_warning(world.data(), mjWARN_VGEOMFULL, 2000);  // as mjv_updateScene does
  EXPECT_EQ(world.warning_count(), 0);
  EXPECT_EQ(world.first_warning(), "");
  mju_warning("a warning of another World or of no step");
  world.step();
  EXPECT_EQ(world.warning_count(), 0);
  // A warning the engine raises directly in this World's step: a user
  // callback stands in for it (MuJoCo calls it from mj_step).
  mjcb_control = [](const mjModel*, mjData*) { mju_warning("an engine warning\nwith two lines"); };
  world.step();
  mjcb_control = nullptr;
  EXPECT_EQ(world.warning_count(), 1);
  EXPECT_EQ(world.first_warning(), "MuJoCo warning: an engine warning with two lines");
  World other(experiments::default_scenario().world, alpha_robot_description(), 1);
  EXPECT_EQ(other.warning_count(), 0);  // another World's warnings are not its own
  other.data()->warning[mjWARN_BADQACC].number = 1;
  EXPECT_EQ(other.first_warning(), "MuJoCo warning: bad qacc");
}

TEST(WorldModel, FootFrictionDependsOnWhatItTouches) {
  World soft = make(BallKind::Soft, TerrainKind::Flat, LegSetup::FLSM);
  World rigid = make(BallKind::Rigid, TerrainKind::Uneven, LegSetup::FLSM);
  for (const char* foot : {"L2_foot", "L3_foot", "L1_foot"}) {
    SCOPED_TRACE(foot);
    const mjtNum* laminate = pair_friction(soft.model(), foot, kFloorGeom);
    const mjtNum* soft_ball = pair_friction(soft.model(), foot, kBallGeom);
    const mjtNum* rigid_ball = pair_friction(rigid.model(), foot, kBallGeom);
    const mjtNum* soil = pair_friction(rigid.model(), foot, kFloorGeom);
    ASSERT_TRUE(laminate && soft_ball && rigid_ball && soil);
    EXPECT_NE(laminate[0], soft_ball[0]);
    EXPECT_NE(laminate[0], rigid_ball[0]);
    EXPECT_NE(soft_ball[0], rigid_ball[0]);
    EXPECT_LT(rigid_ball[0], soft_ball[0]);  // the fibreglass ball is more slippery
    EXPECT_LT(soil[0], laminate[0]);         // sand: less grip
  }
  // Rolling resistance on the ball-ground pair: more on soil with sand.
  const mjtNum* on_laminate = pair_friction(soft.model(), kBallGeom, kFloorGeom);
  World soft_soil = make(BallKind::Soft, TerrainKind::Uneven, LegSetup::FL);
  const mjtNum* on_soil = pair_friction(soft_soil.model(), kBallGeom, kFloorGeom);
  ASSERT_TRUE(on_laminate && on_soil);
  EXPECT_NEAR(on_laminate[3], 0.051832 * 0.3, 1e-12);           // c_rr x radius
  EXPECT_NEAR(on_soil[3] - on_laminate[3], 0.04 * 0.3, 1e-12);  // what the sand adds
}

TEST(WorldModel, EveryPairHasTheFrictionOfItsTwoMaterials) {
  // One pair per row and column of the friction table, each value worked
  // out from ARCHITECTURE "Materials": a swapped row or column changes one
  // of them.
  struct Expected {
    BallKind ball;
    TerrainKind terrain;
    LegSetup legs;
    std::string a;
    std::string b;
    double sliding;
  };
  const std::string femur = segment_geom("L2_CF"), tibia = segment_geom("L1_FT");
  const std::string rear_body = body_geom("base_link"), front_body = body_geom("Thorax");
  const Expected cases[] = {
      {BallKind::Soft, TerrainKind::Flat, LegSetup::NL, "L2_foot", kFloorGeom, 0.8},     // rubber, laminate
      {BallKind::Soft, TerrainKind::Uneven, LegSetup::NL, "L2_foot", kFloorGeom, 0.55},  // rubber, soil
      {BallKind::Soft, TerrainKind::Flat, LegSetup::NL, "L2_foot", kBallGeom, 0.88271},  // rubber, PVC
      {BallKind::Rigid, TerrainKind::Flat, LegSetup::NL, "L2_foot", kBallGeom, 0.4},     // rubber, fibreglass
      {BallKind::Soft, TerrainKind::Wall, LegSetup::NL, "L2_foot", kWallGeom, 0.5},      // rubber, wall
      {BallKind::Soft, TerrainKind::Flat, LegSetup::FL, "L1_foot", kFloorGeom, 1.0605},  // fin-ray, laminate
      {BallKind::Soft, TerrainKind::Uneven, LegSetup::FL, "R1_foot", kFloorGeom, 0.75},  // fin-ray, soil
      {BallKind::Soft, TerrainKind::Flat, LegSetup::FL, "L1_tarsus", kBallGeom, 0.8},    // fin-ray, PVC
      {BallKind::Rigid, TerrainKind::Flat, LegSetup::FL, "L1_foot", kBallGeom, 0.5},     // fin-ray, fibreglass
      {BallKind::Soft, TerrainKind::Wall, LegSetup::FL, "R1_foot", kWallGeom, 0.6},      // fin-ray, wall
      {BallKind::Soft, TerrainKind::Flat, LegSetup::FLSM, "L3_foot", kFloorGeom, 1.1},   // silicone, laminate
      {BallKind::Soft, TerrainKind::Uneven, LegSetup::FLSM, "R3_foot", kFloorGeom, 0.6}, // silicone, soil
      {BallKind::Soft, TerrainKind::Flat, LegSetup::FLSM, "L3_foot", kBallGeom, 1.0},    // silicone, PVC
      {BallKind::Rigid, TerrainKind::Flat, LegSetup::FLSM, "R3_foot", kBallGeom, 0.8},   // silicone, fibreglass
      {BallKind::Soft, TerrainKind::Wall, LegSetup::FLSM, "L3_foot", kWallGeom, 0.7},    // silicone, wall
      {BallKind::Soft, TerrainKind::Flat, LegSetup::NL, femur, kFloorGeom, 0.3},         // shell, laminate
      {BallKind::Soft, TerrainKind::Uneven, LegSetup::NL, front_body, kFloorGeom, 0.4},  // shell, soil
      {BallKind::Soft, TerrainKind::Flat, LegSetup::NL, rear_body, kBallGeom, 0.4},      // shell, PVC
      {BallKind::Rigid, TerrainKind::Flat, LegSetup::NL, rear_body, kBallGeom, 0.25},    // shell, fibreglass
      {BallKind::Soft, TerrainKind::Wall, LegSetup::NL, front_body, kWallGeom, 0.3},     // shell, wall
      {BallKind::Soft, TerrainKind::Flat, LegSetup::NL, tibia, femur, 0.3},              // shell on shell
      {BallKind::Soft, TerrainKind::Flat, LegSetup::NL, kBallGeom, kFloorGeom, 0.6},     // PVC, laminate
      {BallKind::Soft, TerrainKind::Uneven, LegSetup::NL, kBallGeom, kFloorGeom, 0.6},   // PVC, soil
      {BallKind::Soft, TerrainKind::Wall, LegSetup::NL, kBallGeom, kWallGeom, 0.5},      // PVC, wall
      {BallKind::Rigid, TerrainKind::Flat, LegSetup::NL, kBallGeom, kFloorGeom, 0.35},   // fibreglass, laminate
      {BallKind::Rigid, TerrainKind::Uneven, LegSetup::NL, kBallGeom, kFloorGeom, 0.5},  // fibreglass, soil
      {BallKind::Rigid, TerrainKind::Wall, LegSetup::NL, kBallGeom, kWallGeom, 0.3},     // fibreglass, wall
  };
  for (const Expected& e : cases) {
    SCOPED_TRACE(e.a + " / " + e.b);
    World w = make(e.ball, e.terrain, e.legs);
    const mjtNum* f = pair_friction(w.model(), e.a.c_str(), e.b.c_str());
    ASSERT_NE(f, nullptr);
    EXPECT_DOUBLE_EQ(f[0], e.sliding);
    EXPECT_DOUBLE_EQ(f[1], e.sliding);  // isotropic
  }
}

TEST(WorldModel, TheBallsRollingResistanceIsItsCoefficientTimesItsRadius) {
  // MuJoCo's rolling friction is a length: c_rr x r, on the ball-ground
  // pair only (condim 6). c_rr: PVC 0.051832 (calibrated), fibreglass
  // 0.002 on laminate, and 0.04 more on soil; r = 0.3 m.
  const struct {
    BallKind ball;
    TerrainKind terrain;
    double rolling_m;
  } cases[] = {{BallKind::Soft, TerrainKind::Flat, 0.0155496},
               {BallKind::Soft, TerrainKind::Uneven, 0.0275496},
               {BallKind::Rigid, TerrainKind::Flat, 0.0006},
               {BallKind::Rigid, TerrainKind::Uneven, 0.0126}};
  for (const auto& c : cases) {
    World w = make(c.ball, c.terrain, LegSetup::FL);
    const int ball = mj_name2id(w.model(), mjOBJ_GEOM, kBallGeom), floor = mj_name2id(w.model(), mjOBJ_GEOM, kFloorGeom);
    for (int k = 0; k < w.model()->npair; ++k) {
      const bool ball_floor = (w.model()->pair_geom1[k] == ball && w.model()->pair_geom2[k] == floor) ||
                              (w.model()->pair_geom1[k] == floor && w.model()->pair_geom2[k] == ball);
      EXPECT_EQ(w.model()->pair_dim[k], ball_floor ? 6 : 3) << k;
      if (ball_floor) {
        EXPECT_NEAR(w.model()->pair_friction[5 * k + 3], c.rolling_m, 1e-12);
        EXPECT_NEAR(w.model()->pair_friction[5 * k + 4], c.rolling_m, 1e-12);
      }
    }
  }
}

TEST(WorldModel, TheWallStandsWhereItsParametersPutIt) {
  // Face 1.2 m from the ball's start along the rolling direction (-x), its
  // normal turned 30 degrees about z: a 5 cm thick box whose centre lies
  // 1.2 + 0.3 (radius) + 0.025 m from the ball's centre, 0.8 m high.
  World w = make(BallKind::Soft, TerrainKind::Wall, LegSetup::FL);
  const mjModel* m = w.model();
  const int wall = mj_name2id(m, mjOBJ_GEOM, kWallGeom);
  ASSERT_GE(wall, 0);
  EXPECT_EQ(m->geom_bodyid[wall], 0);  // fixed in the world
  EXPECT_NEAR(m->geom_pos[3 * wall + 0], -1.525, 1e-9);
  EXPECT_NEAR(m->geom_pos[3 * wall + 1], 0.0, 1e-12);
  EXPECT_NEAR(m->geom_pos[3 * wall + 2], 0.4, 1e-12);
  EXPECT_NEAR(m->geom_size[3 * wall + 0], 0.025, 1e-12);
  EXPECT_NEAR(m->geom_size[3 * wall + 2], 0.4, 1e-12);
  const double half = 0.5 * deg_to_rad(30.0);
  EXPECT_NEAR(m->geom_quat[4 * wall + 0], std::cos(half), 1e-9);
  EXPECT_NEAR(m->geom_quat[4 * wall + 3], std::sin(half), 1e-9);
  // The ball and every robot geom that can touch the ground can touch the
  // wall; without the wall, nothing names it.
  int ground_pairs = 0, wall_pairs = 0;
  const int floor = mj_name2id(m, mjOBJ_GEOM, kFloorGeom);
  for (int k = 0; k < m->npair; ++k) {
    ground_pairs += m->pair_geom1[k] == floor || m->pair_geom2[k] == floor;
    wall_pairs += m->pair_geom1[k] == wall || m->pair_geom2[k] == wall;
  }
  EXPECT_EQ(wall_pairs, ground_pairs);
  World flat = make(BallKind::Soft, TerrainKind::Flat, LegSetup::FL);
  EXPECT_EQ(mj_name2id(flat.model(), mjOBJ_GEOM, kWallGeom), -1);
}

TEST(WorldModel, TheBallTouchesTheWallOnlyWhenItMeetsIt) {
  // The ball on the ground, moved along the wall face's normal: pressed
  // 2 mm into the face it touches the wall, 5 cm off it (and wherever it
  // starts) it does not; the robot parked far away. The wall trials'
  // contact time and so their success rest on this.
  World w = make(BallKind::Soft, TerrainKind::Wall, LegSetup::FL);
  const mjModel* m = w.model();
  mjData* d = w.data();
  const int wall = mj_name2id(m, mjOBJ_GEOM, kWallGeom);
  ASSERT_GE(wall, 0);
  const mjtNum* q = m->geom_quat + 4 * wall;  // the face's normal: the box's local x axis
  const double normal[2] = {1.0 - 2.0 * (q[2] * q[2] + q[3] * q[3]), 2.0 * (q[1] * q[2] + q[0] * q[3])};
  const double thickness = m->geom_size[3 * wall];
  const double r = w.ball_radius();
  d->qpos[w.torso_qpos()] = 50.0;
  mj_forward(m, d);
  EXPECT_FALSE(w.ball_touches_wall());
  for (double gap_m : {-0.002, 0.05}) {
    mjtNum* ball = d->qpos + w.ball_qpos();
    for (int axis = 0; axis < 2; ++axis) ball[axis] = m->geom_pos[3 * wall + axis] + (thickness + r + gap_m) * normal[axis];
    ball[2] = r;
    mj_forward(m, d);
    EXPECT_EQ(w.ball_touches_wall(), gap_m < 0.0) << gap_m;
  }
  World flat = make(BallKind::Soft, TerrainKind::Flat, LegSetup::FL);
  EXPECT_FALSE(flat.ball_touches_wall());
}

TEST(WorldModel, ActuatorPowerCountsPositiveWorkOnly) {
  // The cost of transport's power: the sum over joints of torque times
  // joint speed where the servo does work, none where the joint drives
  // it back. One joint pulled 0.1 rad from its goal (2.11 N m at the
  // position gain 21.1 N m/rad), the others at their goals and at rest.
  World w = make(BallKind::Soft, TerrainKind::Flat, LegSetup::FL);
  const mjModel* m = w.model();
  mjData* d = w.data();
  const int actuator = mj_name2id(m, mjOBJ_ACTUATOR, "L1_BC");
  ASSERT_GE(actuator, 0);
  const int joint = m->actuator_trnid[2 * actuator];
  for (int a = 0; a < m->nu; ++a) d->ctrl[a] = d->qpos[m->jnt_qposadr[m->actuator_trnid[2 * a]]];
  const double gain = m->actuator_gainprm[mjNGAIN * actuator];
  d->ctrl[actuator] = d->qpos[m->jnt_qposadr[joint]] + 0.1;
  for (double speed : {0.5, -0.5}) {
    mju_zero(d->qvel, m->nv);
    d->qvel[m->jnt_dofadr[joint]] = speed;
    mj_forward(m, d);
    ASSERT_NEAR(d->actuator_force[actuator], 0.1 * gain, 1e-9);
    EXPECT_NEAR(w.actuator_positive_power_w(), speed > 0 ? 0.1 * gain * speed : 0.0, 1e-9) << speed;
  }
}

/// The robot standing in its drawn (walking) pose, facing +x, moved back
/// 5 mm at a time towards the wall behind it until `touching` holds; false
/// if it never does within 1 m.
template <typename Touching>
bool back_until(World& w, Touching touching) {
  const RobotDescription robot = alpha_robot_description();
  JointArray drawn{};
  for (std::size_t k = 0; k < robot.leg_joint_count(); ++k) drawn[k] = robot.leg_servos[k].drawn_rad;
  constexpr double kStartXm = -0.8, kStepM = 0.005, kTravelM = 1.0;
  for (double x = kStartXm; x > kStartXm - kTravelM; x -= kStepM) {
    w.stand_on_ground(drawn, x);  // the lowest point kStandGapM above the floor: nothing on the ground yet
    if (touching()) return true;
  }
  return false;
}

TEST(WorldModel, AFootAgainstTheWallStandsOnNothing) {
  // The wall is not ground: a foot that touches only the wall has no
  // stance and no ground load (the rolling monitors count a middle or
  // hind foot on the ground as the robot standing off the ball).
  World w = make(BallKind::Soft, TerrainKind::Wall, LegSetup::FL);
  const int wall = mj_name2id(w.model(), mjOBJ_GEOM, kWallGeom);
  const RobotDescription robot = alpha_robot_description();
  std::vector<int> foot_geoms;
  for (const auto& spec : robot.legs) foot_geoms.push_back(mj_name2id(w.model(), mjOBJ_GEOM, foot_geom_name(spec.name).c_str()));
  std::size_t leg = foot_geoms.size();
  const auto touches = [&](int g, int other) {
    for (int c = 0; c < w.data()->ncon; ++c) {
      const mjContact& con = w.data()->contact[c];
      if ((con.geom1 == g && con.geom2 == other) || (con.geom1 == other && con.geom2 == g)) return true;
    }
    return false;
  };
  const auto a_foot_touches_the_wall = [&] {
    for (leg = 0; leg < foot_geoms.size(); ++leg) {
      if (touches(foot_geoms[leg], wall)) return true;
    }
    return false;
  };
  ASSERT_TRUE(back_until(w, a_foot_touches_the_wall));
  ASSERT_FALSE(touches(foot_geoms[leg], mj_name2id(w.model(), mjOBJ_GEOM, kFloorGeom)));
  const FeetReading feet = w.feet();
  EXPECT_EQ(feet.contact[leg], FootContact::Wall) << robot.legs[leg].name;
  EXPECT_GT(feet.normal_force_n[leg], 0.0);
  EXPECT_EQ(feet.ground_load_n[leg], 0.0);
  EXPECT_EQ(feet.ball_load_n[leg], 0.0);
  EXPECT_EQ(kFootContactNames[static_cast<std::size_t>(FootContact::Wall)], "wall");
}

TEST(WorldModel, AFootTouchingSeveralSurfacesCountsOnTheBallFirstThenTheGroundThenTheWall) {
  using C = FootContact;
  const std::array<C, 4> all = {C::None, C::Ground, C::Ball, C::Wall};
  for (C c : all) {
    EXPECT_EQ(foot_contact_of(C::None, c), c);
    EXPECT_EQ(foot_contact_of(c, C::None), c);
    EXPECT_EQ(foot_contact_of(c, C::Ball), C::Ball);
    EXPECT_EQ(foot_contact_of(C::Ball, c), C::Ball);
    EXPECT_EQ(foot_contact_of(c, c), c);
  }
  // A foot in the corner of the wall and the floor stands on the floor,
  // in whichever order its contacts come.
  EXPECT_EQ(foot_contact_of(C::Wall, C::Ground), C::Ground);
  EXPECT_EQ(foot_contact_of(C::Ground, C::Wall), C::Ground);
}

TEST(WorldModel, ABodyAgainstTheWallIsNotOnTheGround) {
  World w = make(BallKind::Soft, TerrainKind::Wall, LegSetup::FL);
  const mjModel* m = w.model();
  const int wall = mj_name2id(m, mjOBJ_GEOM, kWallGeom);
  const int torso = mj_name2id(m, mjOBJ_BODY, kTorsoBody);
  const auto the_body_touches_the_wall = [&] {
    for (int c = 0; c < w.data()->ncon; ++c) {
      const mjContact& con = w.data()->contact[c];
      const int other = con.geom1 == wall ? con.geom2 : con.geom2 == wall ? con.geom1 : -1;
      if (other >= 0 && m->geom_bodyid[other] == torso) return true;
    }
    return false;
  };
  ASSERT_TRUE(back_until(w, the_body_touches_the_wall));
  EXPECT_FALSE(w.body_touches_ground());
}

TEST(WorldModel, TheHeightfieldsMeanSurfaceLiesAtZero) {
  // Elevations are stored in [0, 1] of a range of 8 bump deviations; the
  // field is lowered by half of it (4 deviations), so the mean surface is
  // the plane's z = 0.
  const experiments::Scenario s = scenario_for({BallKind::Soft, TerrainKind::Uneven, LegSetup::FL});
  World w(s.world, s.robot, 7);
  const mjModel* m = w.model();
  const int floor = mj_name2id(m, mjOBJ_GEOM, kFloorGeom);
  const double bump = s.world.terrain.bump_height_m;
  EXPECT_NEAR(m->geom_pos[3 * floor + 2], -4.0 * bump, 1e-12);
  const int field = m->geom_dataid[floor];
  EXPECT_NEAR(m->hfield_size[4 * field + 2], 8.0 * bump + 1e-4, 1e-12);
  double mean = 0.0;
  const int cells = m->hfield_nrow[field] * m->hfield_ncol[field];
  for (int k = 0; k < cells; ++k) mean += m->hfield_data[m->hfield_adr[field] + k];
  mean /= cells;
  EXPECT_NEAR(mean * m->hfield_size[4 * field + 2] + m->geom_pos[3 * floor + 2], 0.0, 2e-4);
}

TEST(WorldModel, TheRobotWeighsItsTotalAndTheMissingMassIsWhatTheBodiesLeave) {
  // The lab's bodies weigh 3.1597 kg; the fin-ray tarsi add 2 x 0.03 kg (FL)
  // and the silicone pads 2 x 0.005 kg (FL+SM); the missing mass block is
  // the rest of the paper's 4.7 kg, so the robot weighs 4.7 kg in every leg
  // setup.
  const double bodies = bodies_mass_kg(alpha_robot_description());
  EXPECT_NEAR(bodies, 3.1597, 1e-4);
  const struct {
    LegSetup legs;
    double added;
  } cases[] = {{LegSetup::NL, 0.0}, {LegSetup::FL, 0.06}, {LegSetup::FLSM, 0.07}};
  for (const auto& c : cases) {
    World w = make(BallKind::Soft, TerrainKind::Flat, c.legs);
    EXPECT_NEAR(w.robot_mass_kg(), 4.7, 1e-9);
    const int block = mj_name2id(w.model(), mjOBJ_BODY, "missing_mass");
    ASSERT_GE(block, 0);
    EXPECT_NEAR(w.model()->body_mass[block], 4.7 - bodies - c.added, 1e-9);
    EXPECT_EQ(w.model()->body_parentid[block], w.torso_body());  // on the rear body, as the file says
  }
  // A total the bodies outweigh is refused with the field named.
  experiments::Scenario s = experiments::default_scenario();
  try {
    experiments::apply_override(s, "robot.total_mass_kg=3.1");
    FAIL() << "a negative missing mass was accepted";
  } catch (const config::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("robot.total_mass_kg: 3.1"), std::string::npos) << e.what();
  }
}

TEST(WorldModel, OnlyLegsThatCanMeetCollide) {
  World w = make(BallKind::Soft, TerrainKind::Flat, LegSetup::FL);
  const mjModel* m = w.model();
  // The coxae and femora sit at the body: they touch nothing of the robot
  // itself but neighbouring legs' femora.
  for (const char* leg : {"L1", "L2", "L3", "R1", "R2", "R3"}) {
    const std::string coxa = segment_geom(std::string(leg) + "_BC");
    for (const std::string& other : {segment_geom("L1_CF"), segment_geom("L2_FT"), std::string("R3_foot"),
                                     body_geom("base_link"), body_geom("Thorax")}) {
      EXPECT_EQ(pair_friction(m, coxa.c_str(), other.c_str()), nullptr) << coxa << " " << other;
    }
  }
  // Front and hind legs of one side are not neighbours; no leg pairs with
  // itself or with one of the other side.
  EXPECT_EQ(pair_friction(m, segment_geom("L1_FT").c_str(), segment_geom("L3_FT").c_str()), nullptr);
  EXPECT_EQ(pair_friction(m, segment_geom("L2_CF").c_str(), segment_geom("L2_FT").c_str()), nullptr);
  EXPECT_EQ(pair_friction(m, segment_geom("R2_CF").c_str(), segment_geom("L2_CF").c_str()), nullptr);
  EXPECT_EQ(pair_friction(m, segment_geom("L2_CF").c_str(), body_geom("base_link").c_str()), nullptr);
  // Pairs among the robot's own geoms: the tibia and foot colliders of
  // every leg with the 13 body colliders (8 on the rear body, 5 on the
  // thorax), and the femur, tibia and foot colliders of neighbouring legs.
  // FL: a front leg has 3 femur colliders (its servo and two plates), the
  // tibia and a foot of two (the fin-ray tarsus and its pad); a middle or
  // hind leg the femur's 3, the tibia and the foot sphere. Per side: body
  // pairs (3 + 2 + 2) x 13 = 91, neighbours 6 x 5 + 5 x 5 = 55: 292 in all.
  int self_pairs = 0;
  const int torso = w.torso_body();
  for (int k = 0; k < m->npair; ++k) {
    const int b1 = m->geom_bodyid[m->pair_geom1[k]], b2 = m->geom_bodyid[m->pair_geom2[k]];
    self_pairs += b1 > 0 && b2 > 0 && m->body_rootid[b1] == torso && m->body_rootid[b2] == torso;
  }
  EXPECT_EQ(self_pairs, 292);
}

TEST(WorldModel, NeighbouringLegsAndTheBodyCollide) {
  World w = make(BallKind::Soft, TerrainKind::Flat, LegSetup::FL);
  EXPECT_NE(pair_friction(w.model(), segment_geom("L1_FT").c_str(), segment_geom("L2_FT").c_str()), nullptr);
  EXPECT_NE(pair_friction(w.model(), segment_geom("R2_CF").c_str(), "R3_foot"), nullptr);
  EXPECT_NE(pair_friction(w.model(), segment_geom("L3_FT").c_str(), body_geom("base_link").c_str()), nullptr);
  // Across the body they cannot meet.
  EXPECT_EQ(pair_friction(w.model(), segment_geom("L1_FT").c_str(), segment_geom("R1_FT").c_str()), nullptr);
}

/// Largest joint speed when each servo in turn is commanded from the model's
/// reference posture to the far end of its range, gravity off and the robot
/// lifted clear (as ../shared/tools/physics_check speed does).
double fastest_commanded_joint(World& w) {
  mjModel* m = w.model();
  mjData* d = w.data();
  m->opt.gravity[2] = 0.0;
  double fastest = 0.0;
  for (int a = 0; a < m->nu; ++a) {
    mj_resetData(m, d);
    d->qpos[w.torso_qpos() + 2] += 3.0;
    d->qpos[w.ball_qpos()] += 20.0;
    mj_forward(m, d);
    for (int k = 0; k < m->nu; ++k) d->ctrl[k] = d->qpos[m->jnt_qposadr[m->actuator_trnid[2 * k]]];
    const int j = m->actuator_trnid[2 * a];
    const double q0 = d->qpos[m->jnt_qposadr[j]];
    const double lo = m->actuator_ctrlrange[2 * a], hi = m->actuator_ctrlrange[2 * a + 1];
    d->ctrl[a] = std::abs(hi - q0) > std::abs(q0 - lo) ? hi : lo;
    for (int k = 0; k < 200; ++k) {
      mj_step(m, d);
      fastest = std::max(fastest, std::abs(d->qvel[m->jnt_dofadr[j]]));
    }
  }
  return fastest;
}

TEST(WorldModel, ServosKeepTheXm430TorqueSpeedLimit) {
  World w = make(BallKind::Soft, TerrainKind::Flat, LegSetup::FL);
  const double fastest = fastest_commanded_joint(w);
  EXPECT_LT(fastest, 6.0);  // XM430-W350: 4.8 rad/s unloaded at 12 V
  EXPECT_GT(fastest, 4.0);
}

/// How far the ball alone sinks into the floor after 2 s, m.
double ball_sag_m(World& w) {
  mjModel* m = w.model();
  mjData* d = w.data();
  mj_resetData(m, d);
  d->qpos[w.torso_qpos()] += 20.0;
  d->qpos[w.torso_qpos() + 2] += 3.0;
  d->qpos[w.ball_qpos() + 2] = w.ball_radius() + 0.002;
  for (int k = 0; k < m->nu; ++k) d->ctrl[k] = d->qpos[m->jnt_qposadr[m->actuator_trnid[2 * k]]];
  for (int k = 0; k < 1000; ++k) mj_step(m, d);
  return w.ball_radius() - d->qpos[w.ball_qpos() + 2];
}

TEST(WorldModel, SoftBallFlattensAndFibreglassBarely) {
  World soft = make(BallKind::Soft, TerrainKind::Flat, LegSetup::FL);
  World rigid = make(BallKind::Rigid, TerrainKind::Flat, LegSetup::FL);
  const double soft_sag = ball_sag_m(soft);
  const double rigid_sag = ball_sag_m(rigid);
  // MuJoCo's static sag (1 - d) g / (d k_ref) with k_ref = 1 / (d T^2):
  // (1 - d) g T^2 = 8.0 mm at the calibrated T = 0.090 s, d = 0.9. An
  // inflated ball's k = 2 pi p R: 2.5 kN/m under its 19.6 N, about 1.3 kPa
  // (the 3 kPa first estimated would give 3.5 mm).
  EXPECT_NEAR(soft_sag, 0.1 * 9.81 * 0.090013 * 0.090013, 0.001);
  EXPECT_LT(rigid_sag, 0.0005);
}

TEST(WorldModel, UnevenTerrainComesFromTheSeed) {
  TerrainParams t;
  const auto a = terrain_elevations(t, 1), b = terrain_elevations(t, 1), c = terrain_elevations(t, 2);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
  // Bump height: the standard deviation of the elevations is bump_height_m.
  const double range = terrain_elevation_range_m(t);
  double mean = 0.0, var = 0.0;
  for (float v : a) mean += v;
  mean /= a.size();
  for (float v : a) var += (v - mean) * (v - mean);
  EXPECT_NEAR(std::sqrt(var / a.size()) * range, t.bump_height_m, 0.1 * t.bump_height_m);
}

TEST(Placement, StridesFindTheSameStartAsAStepByStepApproach) {
  for (const Variant& v : all_variants()) {
    const experiments::Scenario s = scenario_for(v);
    SCOPED_TRACE(std::string(kBallKindNames[static_cast<int>(v.ball)]) + "/" +
                 std::string(kTerrainKindNames[static_cast<int>(v.terrain)]) + "/" +
                 std::string(kLegSetupNames[static_cast<int>(v.legs)]));
    const JointArray posture = rolling_posture(s.controller, leg_layout(s.robot));
    PerLeg<bool> front{};
    for (std::size_t l = 0; l < s.robot.leg_count(); ++l) front[l] = s.robot.legs[l].role == LegGroup::Front;
    const auto placed = [&](int stride, double pitch_deg) {
      World world(s.world, s.robot, 3);
      place_robot(world, posture, {pitch_deg, s.trial.placement_gap_m, stride}, front);
      const mjModel* m = world.model();
      return std::vector<double>(world.data()->qpos, world.data()->qpos + m->nq);
    };
    for (double pitch_deg : {s.trial.initial_pitch_deg, 50.0}) {
      const std::vector<double> step_by_step = placed(1, pitch_deg);
      EXPECT_EQ(placed(10, pitch_deg), step_by_step);
      EXPECT_EQ(placed(37, pitch_deg), step_by_step);
    }
  }
}

TEST(Placement, NeedsTheScenariosPitchAndGap) {
  const experiments::Scenario s = experiments::default_scenario();
  const JointArray posture = rolling_posture(s.controller, leg_layout(s.robot));
  PerLeg<bool> front{};
  for (std::size_t l = 0; l < s.robot.leg_count(); ++l) front[l] = s.robot.legs[l].role == LegGroup::Front;
  World world(s.world, s.robot, 3);
  EXPECT_THROW(place_robot(world, posture, Placement{}, front), SimError);
  Placement no_gap;
  no_gap.initial_pitch_deg = s.trial.initial_pitch_deg;
  EXPECT_THROW(place_robot(world, posture, no_gap, front), SimError);
  Placement no_pitch;
  no_pitch.gap_m = s.trial.placement_gap_m;
  EXPECT_THROW(place_robot(world, posture, no_pitch, front), SimError);
  EXPECT_NO_THROW(place_robot(world, posture, {s.trial.initial_pitch_deg, s.trial.placement_gap_m}, front));
}

TEST(World, RaisesTheRobotClearOfTheGroundOrOfEverything) {
  const experiments::Scenario s = experiments::default_scenario();
  World world(s.world, s.robot, 3);
  // Standing where the ball is: clear of the ground, inside the ball.
  world.stand_on_ground(rolling_posture(s.controller, leg_layout(s.robot)), 0.0);
  const auto torso_z = [&] { return world.data()->qpos[world.torso_qpos() + 2]; };
  const double standing_z = torso_z();
  world.raise_until_clear(World::ClearOf::Ground);
  EXPECT_EQ(torso_z(), standing_z);
  world.raise_until_clear(World::ClearOf::Everything);
  EXPECT_GT(torso_z(), standing_z + 10 * World::kRaiseStepM);  // up and out of the ball
  EXPECT_LE(torso_z(), standing_z + World::kMaxRaiseSteps * World::kRaiseStepM + 1e-9);
}

// The simulated IMU reads the robot file's mount (core/imu.hpp); the
// records' torso angles stay the torso's own, whatever the mount.
TEST(World, TheImuReadsTheRobotFilesMountAndTheTorsoAnglesStayItsOwn) {
  experiments::Scenario s = experiments::default_scenario();
  s.robot.imu.yaw_deg = -90;  // the real ALPHA's Phidget
  World world(s.world, s.robot, 3);
  // Head down 40 degrees (a turn about y), then turned 6 degrees in its own plane (about its z).
  constexpr double kHalfRad = 0.5 * kRadPerDeg;
  const double qy[4] = {std::cos(40 * kHalfRad), 0.0, std::sin(40 * kHalfRad), 0.0};
  const double qz[4] = {std::cos(6 * kHalfRad), 0.0, 0.0, std::sin(6 * kHalfRad)};
  mjtNum* q = world.data()->qpos + world.torso_qpos() + 3;
  mju_mulQuat(q, qy, qz);
  mj_forward(world.model(), world.data());
  const mjtNum* R = world.data()->xmat + 9 * world.torso_body();
  double roll = 0.0, pitch = 0.0;
  world.torso_roll_pitch_deg(roll, pitch);
  EXPECT_NEAR(roll, std::atan2(R[7], R[8]) * kDegPerRad, 1e-9);
  EXPECT_NEAR(pitch, std::asin(R[6]) * kDegPerRad, 1e-9);
  const ImuAngles imu = world.imu_angles_deg();
  EXPECT_NEAR(imu.roll_deg, std::asin(R[7]) * kDegPerRad, 1e-9);  // the lateral axis's height
  EXPECT_NEAR(imu.pitch_deg, std::atan2(R[6], R[8]) * kDegPerRad, 1e-9);
  EXPECT_GT(std::fabs(roll - imu.roll_deg), 0.5);  // the two rolls differ at this pitch
  // The simulated plant reports the mounted IMU's reading (no noise here).
  MujocoRobot plant(world, 60.0, 0.0, 1);
  const PlantReading reading = plant.read();
  EXPECT_EQ(reading.imu.roll_deg, imu.roll_deg);
  EXPECT_EQ(reading.imu.pitch_deg, imu.pitch_deg);
  // A world from a saved model file (which has no mount) takes the robot file's.
  const auto model = std::filesystem::temp_directory_path() /
                     ("scarab_imu_mount_" + std::to_string(::getpid()) + ".xml");
  world.save_model(model.string());
  s.world.model_file = model.string();
  const auto loaded = experiments::make_world(s);
  mju_copy(loaded->data()->qpos, world.data()->qpos, world.model()->nq);
  mj_forward(loaded->model(), loaded->data());
  EXPECT_NEAR(loaded->imu_angles_deg().roll_deg, imu.roll_deg, 1e-6);
  std::filesystem::remove(model);
  EXPECT_THROW(loaded->set_imu_mount(ImuMount{45}), SimError);
}

TEST(WorldModel, CompiledModelsAreReusedAsExactCopies) {
  const experiments::Scenario s = experiments::default_scenario();
  World first(s.world, s.robot, 1);
  first.scale_servo_torque(0, 0.5);  // a change to one world's model stays there
  World second(s.world, s.robot, 1);
  const mjModel* a = first.model();
  const mjModel* b = second.model();
  ASSERT_NE(a, b);
  ASSERT_EQ(a->nbuffer, b->nbuffer);
  EXPECT_EQ(a->actuator_forcerange[0], 0.5 * b->actuator_forcerange[0]);
  second.scale_servo_torque(0, 0.5);
  EXPECT_EQ(std::memcmp(a->buffer, b->buffer, static_cast<std::size_t>(a->nbuffer)), 0);
}

TEST(WorldModel, SavedModelLoadsOnItsOwn) {
  const experiments::Scenario s = experiments::default_scenario();
  World world(s.world, s.robot, 1);
  const std::string path = ::testing::TempDir() + "/scarab_saved_model.xml";
  world.save_model(path);
  World loaded(path);
  EXPECT_EQ(loaded.model()->nbody, world.model()->nbody);
  EXPECT_EQ(loaded.model()->nu, 18);
  EXPECT_NEAR(loaded.model()->body_mass[loaded.ball_body()], 2.0, 1e-12);
}

TEST(WorldModel, SolverSettingsReachTheCompiledModel) {
  experiments::Scenario s = experiments::default_scenario();
  {
    World world(s.world, s.robot, 1);
    EXPECT_EQ(world.model()->opt.jacobian, mjJAC_SPARSE);
    EXPECT_EQ(world.model()->opt.cone, mjCONE_ELLIPTIC);
    EXPECT_EQ(world.model()->opt.iterations, 100);
    EXPECT_DOUBLE_EQ(world.model()->opt.tolerance, 1e-8);
  }
  s.world.solver = {ConstraintJacobian::Dense, 40, 1e-6};
  World world(s.world, s.robot, 1);
  EXPECT_EQ(world.model()->opt.jacobian, mjJAC_DENSE);
  EXPECT_EQ(world.model()->opt.iterations, 40);
  EXPECT_DOUBLE_EQ(world.model()->opt.tolerance, 1e-6);
}

TEST(WorldModel, MissingModelFileIsAnError) {
  EXPECT_THROW(World("/nonexistent/model.xml"), SimError);
}

}  // namespace
}  // namespace scarab::sim

namespace scarab::sim {
namespace {

TEST(WorldModel, CommittedDefaultModelIsUpToDate) {
  const experiments::Scenario s = experiments::default_scenario();
  World world(s.world, s.robot, 1);
  const std::string path = ::testing::TempDir() + "/scarab_default_model.xml";
  world.save_model(path);
  std::ifstream fresh(path), committed(std::string(SCARAB_SOURCE_DIR) + "/models/alpha_soft_flat_FL.xml");
  const std::string a((std::istreambuf_iterator<char>(fresh)), std::istreambuf_iterator<char>());
  const std::string b((std::istreambuf_iterator<char>(committed)), std::istreambuf_iterator<char>());
  EXPECT_FALSE(b.empty());
  EXPECT_TRUE(a == b) << "models/alpha_soft_flat_FL.xml is out of date; see models/README.md";
}

}  // namespace
}  // namespace scarab::sim
