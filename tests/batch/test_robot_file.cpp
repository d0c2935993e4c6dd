// A robot file set from the command line (`--set robot_file=`) or in an
// experiment file (relative to the file) is the robot of every trial.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "batch/sweep.hpp"
#include "config/yaml_io.hpp"
#include "support/temp_dir.hpp"

namespace scarab::experiments {
namespace {

const std::string kQuadrupedFile = std::string(SCARAB_SOURCE_DIR) + "/configs/robots/alpha-quadruped.yaml";

}  // namespace
}  // namespace scarab::experiments

namespace scarab::experiments {
namespace {

TEST(Quadruped, ARobotFileSetOnTheCommandLineOrInAnExperimentIsTheRobot) {
  Scenario s = default_scenario();
  apply_override(s, "robot_file=" + kQuadrupedFile);
  EXPECT_EQ(s.robot.leg_count(), 4u);
  EXPECT_THROW(apply_override(s, "robot_file=/nonexistent/robot.yaml"), config::ConfigError);
  // In an experiment file, a relative path is the file's neighbour.
  const auto dir = testing::make_temp_dir();
  std::filesystem::copy_file(kQuadrupedFile, dir / "four.yaml");
  testing::write_file(dir / "experiment.yaml",
                      "name: q\ntrials: 1\nfirst_seed: 1001\nset: {robot_file: four.yaml}\n"
                      "factors:\n  object:\n    cylinder: {world.object: cylinder}\n");
  const Experiment e = load_experiment((dir / "experiment.yaml").string());
  const Scenario q = scenario_for(e, all_trials(e).front());
  EXPECT_EQ(q.robot.leg_count(), 4u);
  EXPECT_EQ(q.world.object, sim::ObjectKind::Cylinder);
  EXPECT_TRUE(std::filesystem::path(q.robot_file).is_absolute()) << q.robot_file;
}

}  // namespace
}  // namespace scarab::experiments
