#include <gtest/gtest.h>

#include <string>

#include "config/yaml_io.hpp"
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

}  // namespace
}  // namespace scarab::experiments
