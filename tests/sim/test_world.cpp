// The compiled model obeys the project's physics rules, for every variant.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iterator>

#include "experiments/scenario.hpp"
#include "sim/model_builder.hpp"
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
    World world(s.world, s.controller.motor.groups, 7);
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
    // Frictions within the range of real materials.
    for (int g = 0; g < m->ngeom; ++g) {
      EXPECT_GE(m->geom_friction[3 * g], 0.2) << mj_id2name(m, mjOBJ_GEOM, g);
      EXPECT_LE(m->geom_friction[3 * g], 1.5) << mj_id2name(m, mjOBJ_GEOM, g);
    }
    // Nothing is applied: the external force buffers stay zero while stepping.
    for (int k = 0; k < 200; ++k) world.step();
    for (int k = 0; k < 6 * m->nbody; ++k) EXPECT_EQ(world.data()->xfrc_applied[k], 0.0);
    for (int k = 0; k < m->nv; ++k) EXPECT_EQ(world.data()->qfrc_applied[k], 0.0);
    EXPECT_EQ(world.warning_count(), 0) << world.first_warning();
  }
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

TEST(WorldModel, SavedModelLoadsOnItsOwn) {
  const experiments::Scenario s = experiments::default_scenario();
  World world(s.world, s.controller.motor.groups, 1);
  const std::string path = ::testing::TempDir() + "/scarab_saved_model.xml";
  world.save_model(path);
  World loaded(path);
  EXPECT_EQ(loaded.model()->nbody, world.model()->nbody);
  EXPECT_EQ(loaded.model()->nu, 18);
  EXPECT_NEAR(loaded.model()->body_mass[loaded.ball_body()], 2.0, 1e-12);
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
  World world(s.world, s.controller.motor.groups, 1);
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
