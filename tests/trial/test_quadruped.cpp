// The robot as data: a quadruped robot file (configs/robots/alpha-quadruped
// .yaml, ALPHA without its middle legs) runs through the same controller,
// trial, records and time series as ALPHA, rolling the ball or a cylinder;
// nothing in the code names its legs.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include "config/robot_yaml.hpp"
#include "config/yaml_io.hpp"
#include "core/controller.hpp"
#include "core/gait.hpp"
#include "trial/record.hpp"
#include "trial/results.hpp"
#include "trial/trial.hpp"
#include "support/temp_dir.hpp"

namespace scarab::experiments {
namespace {

const std::string kQuadrupedFile = std::string(SCARAB_SOURCE_DIR) + "/configs/robots/alpha-quadruped.yaml";

Scenario quadruped(sim::ObjectKind object, double seconds) {
  Scenario s = default_scenario();
  set_robot_file(s, kQuadrupedFile);
  s.world.object = object;
  s.trial.time_limit_s = seconds;
  check_scenario(s, "test");
  return s;
}

TEST(Quadruped, TheFileHasFourLegsInDiagonalPairsAndTwelveServos) {
  const RobotDescription r = config::load_robot_file(kQuadrupedFile);
  ASSERT_EQ(r.leg_count(), 4u);
  std::vector<std::string> names;
  for (const LegSpec& leg : r.legs) names.push_back(leg.name);
  EXPECT_EQ(names, (std::vector<std::string>{"L1", "L3", "R1", "R3"}));
  const LegLayout legs = leg_layout(r);
  EXPECT_EQ(legs.phase_group_count(), 2);
  // Diagonal pairs: the legs of a phase group are on opposite sides and ends.
  const SupportSets sets = support_sets(legs);
  for (int g = 0; g < 2; ++g) {
    std::set<Side> sides;
    std::set<LegGroup> roles;
    for (std::size_t l = 0; l < legs.count; ++l) {
      if (sets.phase_groups[g] & (LegMask{1} << l)) {
        sides.insert(legs.side[l]);
        roles.insert(legs.role[l]);
      }
    }
    EXPECT_EQ(sides.size(), 2u) << g;
    EXPECT_EQ(roles, (std::set<LegGroup>{LegGroup::Front, LegGroup::Hind})) << g;
  }
  EXPECT_EQ(sets.atypical_count, 0);
  std::set<int> ids;
  for (std::size_t k = 0; k < r.leg_joint_count(); ++k) ids.insert(r.leg_servos[k].id);
  EXPECT_EQ(ids.size(), 12u);
  EXPECT_FALSE(ids.count(31) || ids.count(41));  // ALPHA's middle-leg servos are gone
  // ALPHA less the middle legs' links, the same missing mass.
  const RobotDescription alpha = alpha_robot_description();
  EXPECT_NEAR(alpha.total_mass_kg - bodies_mass_kg(alpha), r.total_mass_kg - bodies_mass_kg(r), 1e-3);
  EXPECT_LT(r.bodies.size(), alpha.bodies.size());
}

TEST(Quadruped, TheControllerRunsOneModulePerLegDiagonalsInPhaseAndPairsInAntiPhase) {
  const LegLayout legs = leg_layout(config::load_robot_file(kQuadrupedFile));
  BallRollingController c(ControllerParams{}, legs);
  ASSERT_EQ(c.signals().size(), signal_count(4));
  EXPECT_EQ(c.signal_names()[leg_signal_index(1, 0)], "L3.cpg0");
  const std::size_t l1 = legs.find("L1"), l3 = legs.find("L3"), r1 = legs.find("R1"), r3 = legs.find("R3");
  double products = 0.0;
  for (int t = 0; t < 600; ++t) {
    const JointArray& q = c.step({});
    for (std::size_t k = legs.joint_count(); k < kMaxJoints; ++k) ASSERT_EQ(q[k], 0.0) << k;  // no fifth leg
    const auto& cpg = c.state().cpg;
    EXPECT_EQ(cpg[r1].output, cpg[l3].output) << t;  // one phase group, one phase
    EXPECT_EQ(cpg[l1].output, cpg[r3].output) << t;
    products += cpg[r1].output[0] * cpg[l1].output[0];
  }
  EXPECT_LT(products, 0.0);  // the pairs in anti-phase: mostly opposite signs
}

TEST(Quadruped, RollsTheBallAndTheCylinderWithoutAMujocoWarningAndWritesItsOwnLegs) {
  for (sim::ObjectKind object : {sim::ObjectKind::Ball, sim::ObjectKind::Cylinder}) {
    const std::string object_name(sim::kObjectKindNames[static_cast<std::size_t>(object)]);
    SCOPED_TRACE(object_name);
    const Scenario s = quadruped(object, 1.5);
    const TrialOutcome o = run_trial(s);
    EXPECT_NE(o.result.failure, Failure::SimUnstable) << o.result.failure_detail;
    ASSERT_FALSE(o.samples.empty());
    // It stood as rolling stands it: both front feet on the ground, a hind
    // foot on the object, and the object moved by it.
    const TrialSample& first = o.samples.front();
    EXPECT_EQ(first.contacts[0], sim::FootContact::Ground);  // L1
    EXPECT_EQ(first.contacts[2], sim::FootContact::Ground);  // R1
    EXPECT_TRUE(first.contacts[1] == sim::FootContact::Ball || first.contacts[3] == sim::FootContact::Ball);
    EXPECT_GT(o.result.ball_distance_m, 0.01);
    ASSERT_EQ(o.result.legs.size(), 4u);
    const TrialRecord record = make_record(o, 0.0);
    EXPECT_EQ(record.robot, "ALPHA-Q");
    EXPECT_EQ(record.condition.object, object_name);
    const nlohmann::json j = record_to_json(record);
    EXPECT_EQ(j["duty_factor"].size(), 4u);
    EXPECT_TRUE(j["duty_factor"].contains("R3"));
    EXPECT_FALSE(j["duty_factor"].contains("L2"));
    EXPECT_EQ(j["legs"][1]["name"], "L3");
    EXPECT_EQ(j["legs"][1]["role"], "hind");
    EXPECT_EQ(record_to_json(record_from_json(j, "test")).dump(), j.dump());  // reads back as written
    // The object is the one asked for: a cylinder lies across the rolling direction.
    const std::unique_ptr<sim::World> w = make_world(s);
    const int geom = mj_name2id(w->model(), mjOBJ_GEOM, sim::kBallGeom);
    EXPECT_EQ(w->model()->geom_type[geom], object == sim::ObjectKind::Ball ? mjGEOM_SPHERE : mjGEOM_CYLINDER);
    // The time series has the robot's legs' columns, no others.
    const auto dir = testing::make_temp_dir();
    write_timeseries_csv((dir / "timeseries.csv").string(), o);
    std::ifstream in(dir / "timeseries.csv");
    std::string header;
    std::getline(in, header);
    EXPECT_NE(header.find(",contact.R3,"), std::string::npos);
    EXPECT_EQ(header.find("L2"), std::string::npos);
    std::string row;
    std::getline(in, row);
    const auto columns = [](const std::string& line) { return std::count(line.begin(), line.end(), ',') + 1; };
    EXPECT_EQ(columns(row), columns(header));
  }
}

TEST(Quadruped, TheCylindersInertiaIsAThinTubesAndItMovesOnlyByContact) {
  const Scenario s = quadruped(sim::ObjectKind::Cylinder, 1.0);
  const std::unique_ptr<sim::World> w = make_world(s);
  const int body = mj_name2id(w->model(), mjOBJ_BODY, sim::kBallBody);
  const double m = s.world.ball.mass_kg, r = 0.5 * s.world.ball.diameter_m, l = s.world.cylinder_length_m;
  EXPECT_NEAR(w->model()->body_mass[body], m, 1e-9);
  // MuJoCo orders the principal moments itself: compare the set.
  std::vector<double> moments(w->model()->body_inertia + 3 * body, w->model()->body_inertia + 3 * body + 3);
  std::sort(moments.begin(), moments.end());
  std::vector<double> expected = {m * (0.5 * r * r + l * l / 12.0), m * (0.5 * r * r + l * l / 12.0), m * r * r};
  std::sort(expected.begin(), expected.end());
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(moments[k], expected[k], 1e-6 * expected[k]) << k;
  // It lies across the rolling direction (x): its axis (the geom's z)
  // horizontal, along y.
  const int geom = mj_name2id(w->model(), mjOBJ_GEOM, sim::kBallGeom);
  const mjtNum* axes = w->data()->geom_xmat + 9 * geom;  // row-major: column 2 is the geom's z in world
  EXPECT_NEAR(axes[2], 0.0, 1e-9);        // x component
  EXPECT_NEAR(std::abs(axes[5]), 1.0, 1e-9);  // y component
  EXPECT_NEAR(axes[8], 0.0, 1e-9);        // z component
  // Resting on the ground at its radius.
  EXPECT_NEAR(w->data()->xpos[3 * body + 2], r, 0.01);
}

TEST(Quadruped, RollingNeedsLegsOnTheGroundAndOnTheObjectAndAModelMustHaveTheFilesLegs) {
  Scenario s = default_scenario();
  set_robot_file(s, kQuadrupedFile);
  for (LegSpec& leg : s.robot.legs) leg.role = LegGroup::Hind;
  EXPECT_THROW(check_scenario(s, "test"), config::ConfigError);
  // ALPHA's saved model with the quadruped's robot file: refused, not run
  // with the legs mixed up.
  const auto dir = testing::make_temp_dir();
  Scenario alpha = default_scenario();
  make_world(alpha)->save_model((dir / "alpha.xml").string());
  Scenario mixed = quadruped(sim::ObjectKind::Ball, 1.0);
  mixed.world.model_file = (dir / "alpha.xml").string();
  try {
    make_world(mixed);
    FAIL() << "accepted";
  } catch (const config::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("its legs (L1 L2 L3 R1 R2 R3) are not the robot file's (L1 L3 R1 R3)"),
              std::string::npos) << e.what();
  }
  alpha.world.model_file = (dir / "alpha.xml").string();
  EXPECT_NO_THROW(make_world(alpha));
}

}  // namespace
}  // namespace scarab::experiments
