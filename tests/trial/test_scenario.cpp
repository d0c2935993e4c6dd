#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "config/yaml_io.hpp"
#include "support/temp_dir.hpp"
#include "trial/scenario.hpp"

namespace scarab::experiments {
namespace {

TEST(Scenario, StarFactorScalesTheCurrentValue) {
  Scenario s = default_scenario();
  const double noise = s.trial.imu_noise_deg;
  const double grip = s.world.friction.rubber.laminate;
  apply_override(s, "trial.imu_noise_deg=*2");
  apply_override(s, "world.friction.rubber.laminate=*0.7");
  EXPECT_DOUBLE_EQ(s.trial.imu_noise_deg, 2.0 * noise);
  EXPECT_DOUBLE_EQ(s.world.friction.rubber.laminate, 0.7 * grip);
  apply_override(s, "trial.imu_noise_deg=*2");  // relative to what it is now
  EXPECT_DOUBLE_EQ(s.trial.imu_noise_deg, 4.0 * noise);
}

TEST(Scenario, StarFactorRefusesWhatItCannotScale) {
  Scenario s = default_scenario();
  for (const char* bad : {"trial.imu_noise_deg=*", "trial.imu_noise_deg=*x", "trial.imu_noise_deg=*nan",
                          "trial.nope=*2", "world.ball=*2", "controller.cpg.modulatory_input=*100"}) {
    try {
      apply_override(s, bad);
      ADD_FAILURE() << bad << " was accepted";
    } catch (const config::ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(std::string(bad).substr(0, std::string(bad).find('='))), std::string::npos)
          << e.what();
    }
  }
}

// A relative robot_file is the scenario file's neighbour; the config.yaml a
// trial writes carries its absolute path, so it replays from any directory
// and a later task switch reads the same file.
TEST(Scenario, ARelativeRobotFileIsTheScenarioFilesNeighbourAndReplays) {
  namespace fs = std::filesystem;
  const fs::path dir = testing::make_temp_dir();
  fs::create_directories(dir / "robots");
  fs::create_directories(dir / "scenarios");
  fs::copy_file(SCARAB_SOURCE_DIR "/configs/robots/alpha-quadruped.yaml", dir / "robots/q.yaml");
  testing::write_file(dir / "scenarios/s.yaml", "robot_file: ../robots/q.yaml\n");
  const Scenario s = load_scenario((dir / "scenarios/s.yaml").string());
  const std::string absolute = fs::absolute(dir / "robots/q.yaml").lexically_normal().string();
  EXPECT_EQ(s.robot_file, absolute);
  EXPECT_EQ(s.robot.legs.size(), 4u);
  fs::create_directories(dir / "out/trial");
  testing::write_file(dir / "out/trial/config.yaml", scenario_to_yaml(s));
  const Scenario replayed = load_scenario((dir / "out/trial/config.yaml").string());
  EXPECT_EQ(replayed.robot_file, absolute);
  EXPECT_EQ(scenario_to_yaml(replayed), scenario_to_yaml(s));
}

// Each bad scenario file gives one ConfigError naming the file and what is
// wrong, not defaults, a silent no-op or an internal error.
TEST(Scenario, BadScenarioFilesAreRefusedWithTheirFault) {
  const std::filesystem::path dir = testing::make_temp_dir();
  const auto error_of = [&](const std::string& text) {
    const std::string file = (dir / "s.yaml").string();
    testing::write_file(file, text);
    try {
      load_scenario(file);
    } catch (const config::ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  const auto has = [](const std::string& error, const std::string& part) {
    return error.find(part) != std::string::npos;
  };
  std::string e = error_of("seed: 3\n---\nseed: 4\n");  // the second document was lost unread
  EXPECT_TRUE(has(e, "s.yaml: holds 2 YAML documents")) << e;
  e = error_of("# nothing but a comment\n");
  EXPECT_TRUE(has(e, "s.yaml: empty")) << e;
  e = error_of("trial:\n  ? [a, b]\n  : 1\n");
  EXPECT_TRUE(has(e, "s.yaml: trial: a key must be a single name")) << e;
  e = error_of("trial:\n  faults: {push_force_n: 300, push_duration_s: 0.005}\n");  // 0.3 of a 60 Hz step
  EXPECT_TRUE(has(e, "trial.faults.push_duration_s: 0.005")) << e;
  EXPECT_TRUE(has(e, "covers no control step")) << e;
  EXPECT_EQ(error_of("trial:\n  faults: {push_force_n: 300, push_duration_s: 0.02}\n"), "accepted");
  e = error_of("world:\n  gravity_mps2: 0\n");  // the cost of transport divides by the weight
  EXPECT_TRUE(has(e, "world.gravity_mps2")) << e;
  e = error_of("robot:\n  servo_settings: {operating_mode: 1}\n");  // velocity mode ignores goals
  EXPECT_TRUE(has(e, "robot.servo_settings.operating_mode")) << e;
  EXPECT_EQ(error_of("robot:\n  servo_settings: {operating_mode: 3}\n"), "accepted");
}

}  // namespace
}  // namespace scarab::experiments
