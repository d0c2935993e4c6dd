#include <gtest/gtest.h>

#include "config/robot_yaml.hpp"
#include "config/yaml_io.hpp"
#include "support/temp_dir.hpp"
#include "support/alpha_legs.hpp"

namespace scarab::config {
namespace {
using namespace scarab::alpha;  // ALPHA's legs by name

TEST(RobotYaml, TheBuiltInAlphaIsTheCommittedFile) {
  const RobotDescription file = load_robot_file(SCARAB_SOURCE_DIR "/configs/robots/alpha.yaml");
  EXPECT_EQ(robot_description_to_yaml(file), robot_description_to_yaml(alpha_robot_description()));
  EXPECT_EQ(file.name, "ALPHA");
  EXPECT_EQ(file.bodies.size(), 26u);  // 2 body segments, 6 x (coxa, femur, tibia, foot)
  EXPECT_EQ(file.bodies.front().name, "base_link");
}

TEST(RobotYaml, RoundTrip) {
  const auto dir = testing::make_temp_dir();
  RobotDescription r = alpha_robot_description();
  r.port = "/dev/ttyUSB3";
  r.leg_servos[4].direction = -1;
  r.bodies[3].mass_kg = 0.25;
  r.bodies[3].shapes[0].size_m[1] = 1.0 / 3.0;
  testing::write_file(dir / "robot.yaml", robot_description_to_yaml(r));
  EXPECT_EQ(robot_description_to_yaml(load_robot_file((dir / "robot.yaml").string())), robot_description_to_yaml(r));
}

TEST(RobotYaml, AFileThatChangesSomeFieldsKeepsTheRest) {
  const auto dir = testing::make_temp_dir();
  testing::write_file(dir / "wiring.yaml",
                      "robot:\n  joints:\n    L1:\n      BC: {id: 91}\n  bodies:\n    Thorax: {mass_kg: 0.5}\n");
  const RobotDescription r = load_robot_description((dir / "wiring.yaml").string(), alpha_robot_description());
  EXPECT_EQ(r.leg_servos[0].id, 91);
  EXPECT_EQ(r.leg_servos[1].id, alpha_robot_description().leg_servos[1].id);
  EXPECT_EQ(find_body(r, "Thorax")->mass_kg, 0.5);
  EXPECT_EQ(find_body(r, "Thorax")->shapes.size(), find_body(alpha_robot_description(), "Thorax")->shapes.size());
  EXPECT_EQ(r.bodies.size(), alpha_robot_description().bodies.size());
}

void expect_error(const std::string& text, const std::string& expected) {
  const auto dir = testing::make_temp_dir();
  testing::write_file(dir / "robot.yaml", text);
  try {
    load_robot_description((dir / "robot.yaml").string(), alpha_robot_description());
    FAIL() << "accepted: " << text;
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("robot.yaml"), std::string::npos) << e.what();
  }
}

void expect_error_over(const RobotDescription& base, const std::string& text, const std::string& expected) {
  const auto dir = testing::make_temp_dir();
  testing::write_file(dir / "robot.yaml", text);
  try {
    load_robot_description((dir / "robot.yaml").string(), base);
    FAIL() << "accepted: " << text;
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
  }
}

TEST(RobotYaml, ALegWithoutItsServosOrListedTwiceIsNamed) {
  // A middle leg over the quadruped's four with no servos: the missing
  // entry, not a repeated default ID, is the problem to name.
  const RobotDescription quadruped = load_robot_file(SCARAB_SOURCE_DIR "/configs/robots/alpha-quadruped.yaml");
  const std::string l2 = "robot:\n  legs:\n    L2: {side: left, role: middle, phase_group: 1, foot: L3_foot}\n";
  expect_error_over(quadruped, l2, "robot.joints.L2.BC: missing");
  expect_error_over(quadruped, l2 + "  joints:\n    L2:\n      BC: {id: 200}\n      CF: {id: 201}\n",
                    "robot.joints.L2.FT: missing");
  expect_error("robot:\n  joints:\n    L1:\n      BC: {id: 91}\n    L1:\n      CF: {id: 92}\n",
               "robot.joints.L1: given twice");
  expect_error("robot:\n  legs:\n    L1: {phase_group: 0}\n    L1: {phase_group: 1}\n",
               "robot.legs: 'L1' given twice");
}

TEST(RobotYaml, BadFilesNameFileAndField) {
  expect_error("robot:\n  joints:\n    R1:\n      BC: {id: 51}\n", "robot.joints.R1.BC.id: 51 is also joints.L1.BC");
  expect_error("robot:\n  baud: 9000000\n", "robot.baud");
  expect_error("robot:\n  joints:\n    L1:\n      XX: {id: 3}\n", "robot.joints.L1.XX: unknown key (known here: BC, CF, FT)");
  expect_error("robot:\n  joints:\n    L1:\n      BC: {min_rad: .nan}\n", "robot.joints.L1.BC.min_rad");
  expect_error("robot:\n  safety:\n    min_voltage_v: 15\n    max_voltage_v: 12\n", "min_voltage_v");
  expect_error("robot: [1, 2\n", "robot.yaml");
  expect_error("robot:\n  bodies:\n    Thorax: {parent: nowhere}\n",
               "robot.bodies.Thorax.parent: 'nowhere' is no body listed before it");
  expect_error("robot:\n  bodies:\n    Thorax: {joint_axis: [0, 0, 0]}\n", "robot.bodies.Thorax.joint_axis: zero");
  expect_error("robot:\n  bodies:\n    Tips0: {mass_kg: -1}\n", "robot.bodies.Tips0.mass_kg");
  expect_error("robot:\n  bodies:\n    Tips0: {com_m: [0, 0]}\n", "robot.bodies.Tips0.com_m: expected a list of 3 numbers");
  expect_error("robot:\n  legs:\n    L1: {foot: Tips9}\n", "robot.legs.L1.foot: 'Tips9' is no body");
  expect_error("robot:\n  legs:\n    L1: {side: up}\n", "robot.legs.L1.side");
  expect_error("robot:\n  legs:\n    L1: {role: tail}\n", "robot.legs.L1.role");
  expect_error("robot:\n  legs:\n    L1: {phase_group: 3}\n", "robot.legs: phase groups");
  expect_error("robot:\n  legs:\n    L4: {foot: Tips0}\n", "robot.legs: 7 legs (allowed: 1 to 6)");
  expect_error("robot:\n  joints:\n    L4:\n      BC: {id: 3}\n", "robot.joints.L4: unknown key");
  // A seventh leg with its joints: the leg count, not an unknown key.
  expect_error("robot:\n  legs:\n    L4: {foot: Tips0}\n  joints:\n    L4:\n      BC: {id: 91}\n      CF: {id: 92}\n"
               "      FT: {id: 93}\n", "robot.legs: 7 legs (allowed: 1 to 6)");
  expect_error("robot:\n  legs:\n    body: {foot: Tips0}\n", "robot.legs.body: 'body' names the body joints");
  expect_error("robot:\n  legs:\n    L.4: {foot: Tips0}\n", "robot.legs.L.4: a leg's name is letters and digits");
  expect_error("robot:\n  legs:\n    L1: {phase_group: 2}\n    L2: {phase_group: 1}\n",
               "robot.legs: 3 phase groups (allowed: 1 or 2");
  expect_error("robot:\n  total_mass_kg: 3\n", "robot.total_mass_kg: 3.000000 kg is not more than the bodies' 3.1596");
  expect_error("robot:\n  joints:\n    L2:\n      CF: {drawn_rad: 0.5}\n", "robot.joints.L2.CF.drawn_rad: outside");
  expect_error("robot:\n  imu:\n    mount_yaw_deg: 45\n", "imu.mount_yaw_deg: 45 (allowed: -90, 0, 90, 180)");
  expect_error("robot:\n  imu:\n    mount_yaw_deg: 270\n", "robot.imu.mount_yaw_deg");
  expect_error("robot:\n  imu:\n    yaw: -90\n", "robot.imu.yaw: unknown key");
  // A shape's rotation of zero and a size its kind uses of zero (a NaN in
  // the model, or a shape MuJoCo cannot build).
  expect_error("robot:\n  bodies:\n    base_link:\n      shapes:\n        visuals.mesh_1: {quat: [0, 0, 0, 0]}\n",
               "robot.bodies.base_link.shapes.visuals.mesh_1.quat: zero");
  expect_error("robot:\n  bodies:\n    base_link:\n      shapes:\n        visuals.mesh_1: {size_m: [0.01, 0, 0]}\n",
               "robot.bodies.base_link.shapes.visuals.mesh_1.size_m: the first 2 must be positive for a cylinder");
  // A key, or an entry's name, that is a list: named, not an internal error.
  expect_error("robot:\n  ? [a, b]\n  : 1\n", "robot: a key must be a single name");
  expect_error("robot:\n  legs:\n    ? [L1]\n    : {side: left}\n", "robot.legs: an entry's name must be a single name");
  expect_error("robot:\n  name: a\n---\nrobot:\n  name: b\n", "holds 2 YAML documents");
}

TEST(RobotYaml, AlphasLegsAreInTheOrderTheTestsNameThem) {
  const RobotDescription r = alpha_robot_description();
  ASSERT_EQ(r.leg_count(), kLegCount);
  for (Leg leg : kAllLegs) {
    const LegSpec& spec = r.legs[index(leg)];
    EXPECT_EQ(spec.name, name(leg));
    EXPECT_EQ(spec.role, group_of(leg)) << spec.name;
    EXPECT_EQ(spec.side, is_left(leg) ? Side::Left : Side::Right) << spec.name;
    EXPECT_EQ(spec.phase_group, contains(kFirstTripod, leg) ? 0 : 1) << spec.name;
  }
}

TEST(RobotYaml, AWholeRobotFileMustListEveryLegJoint) {
  const auto dir = testing::make_temp_dir();
  // ALPHA's servos and settings, but one body only.
  RobotDescription r = alpha_robot_description();
  Body base;
  base.name = "base";
  base.mass_kg = 1.0;
  base.inertia_kgm2 = {1.0, 1.0, 1.0};
  r.bodies = {base};
  testing::write_file(dir / "robot.yaml", robot_description_to_yaml(r));
  try {
    load_robot_file((dir / "robot.yaml").string());
    FAIL() << "a robot without legs was accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("no body is attached by the leg joint L1_BC"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace scarab::config
