#include "batch/sensitivity.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "config/yaml_io.hpp"
#include "support/temp_dir.hpp"

namespace scarab::experiments {
namespace {

const std::string kData = std::string(SCARAB_SOURCE_DIR) + "/tests/data/";

Experiment two_conditions(const std::string& name, const std::vector<std::string>& base) {
  Experiment e;
  e.name = name;
  e.base = base;
  e.conditions = {{"FL/LCPG", {"world.legs=FL", "controller.variant=lcpg"}, {}, {}},
                  {"NL/LCPG", {"world.legs=NL", "controller.variant=lcpg"}, {}, {}}};
  return e;
}

TEST(Sensitivity, EveryParameterAtEveryFactor) {
  const auto v = load_variations(kData + "tiny_sensitivity.yaml");
  ASSERT_EQ(v.size(), 2u);
  EXPECT_EQ(v[0].name(), "world.friction.rubber.laminate@-30%");
  EXPECT_DOUBLE_EQ(v[0].factor, 0.7);
  EXPECT_DOUBLE_EQ(v[1].factor, 1.3);
  const auto all = load_variations(std::string(SCARAB_SOURCE_DIR) + "/configs/experiments/sensitivity.yaml");
  EXPECT_EQ(all.size() % 2, 0u);
  EXPECT_GE(all.size(), 60u);  // every friction pair, rolling resistance, servo, ball, terrain, IMU
}

TEST(Sensitivity, BadFilesAreRefusedWithTheEntry) {
  const auto dir = scarab::testing::make_temp_dir();
  const auto bad = [&](const std::string& text) {
    const auto path = dir / "s.yaml";
    std::ofstream(path) << text;
    try {
      load_variations(path.string());
    } catch (const config::ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(bad("factors: {a: 0}\nparameters: [trial.imu_noise_deg]\n").find("factors.a"), std::string::npos);
  EXPECT_NE(bad("factors: {a: 2}\nparameters: [trial.nope]\n").find("parameters[0]"), std::string::npos);
  EXPECT_NE(bad("factors: {a: 2}\nparameters: [world.ball]\n").find("parameters[0]"), std::string::npos);
  EXPECT_NE(bad("factors: {a: 2}\n").find("parameters"), std::string::npos);
  // A key twice, or one the file does not know, is refused, not read in part.
  EXPECT_NE(bad("factors: {a: 0.7, a: 1.3}\nparameters: [trial.imu_noise_deg]\n").find("factors.a: given twice"),
            std::string::npos);
  EXPECT_NE(bad("factor: {a: 0.7}\nfactors: {a: 0.7}\nparameters: [trial.imu_noise_deg]\n")
                .find("factor: unknown key (known here: factors, name, parameters)"),
            std::string::npos);
  EXPECT_NE(bad("factors: {a: 0.7}\nparameters: [trial.imu_noise_deg]\nparameters: [world.ball]\n")
                .find("parameters: given twice"),
            std::string::npos);
  EXPECT_NE(bad("factors: {a: 0.7}\nparameters: [trial.imu_noise_deg, trial.imu_noise_deg]\n")
                .find("parameters[1]: 'trial.imu_noise_deg' given twice"),
            std::string::npos);
  EXPECT_NE(bad("? [a, b]\n: 1\nfactors: {a: 0.7}\nparameters: [trial.imu_noise_deg]\n").find("a key must be a single name"),
            std::string::npos);
}

TEST(Sensitivity, VariationsScaleTheConditionsOwnValue) {
  const Experiment f2 = two_conditions("figure2", {"world.ball=rigid"});
  const Experiment wall = two_conditions("wall", {"world.terrain=wall"});
  const auto v = load_variations(kData + "tiny_sensitivity.yaml");
  const SensitivityPlan plan = plan_sensitivity(f2, wall, v, 3, 1001);
  EXPECT_TRUE(plan.skipped.empty());
  const Experiment& e = plan.experiment;
  ASSERT_EQ(e.conditions.size(), 8u);
  EXPECT_EQ(e.trials, 3);
  EXPECT_EQ(e.first_seed, 1001);
  EXPECT_EQ(e.conditions[0].name, "world.friction.rubber.laminate@-30%|FL/LCPG");
  EXPECT_EQ(e.conditions[2].name, "world.friction.rubber.laminate@-30%|wall/FL/LCPG");
  const Scenario varied = scenario_for(e, {1, 1001});   // -30 %, NL (rubber feet), rigid ball
  const Scenario nominal = scenario_for(f2, {1, 1001});
  EXPECT_DOUBLE_EQ(varied.world.friction.rubber.laminate, 0.7 * nominal.world.friction.rubber.laminate);
  EXPECT_EQ(varied.world.ball_kind, nominal.world.ball_kind);
  EXPECT_EQ(scenario_for(e, {2, 1001}).world.terrain_kind, sim::TerrainKind::Wall);
}

TEST(Sensitivity, AVariationSomeConditionRefusesIsLeftOutWhole) {
  // The rigid ball's contact time constant is the stiffest the solver takes
  // (two time steps): 30 % stiffer is refused there, 30 % softer is not.
  const Experiment f2 = two_conditions("figure2", {"world.ball=rigid"});
  const Experiment wall = two_conditions("wall", {"world.terrain=wall"});
  const std::vector<Variation> v = {{"world.ball_params.contact_timeconst_s", "-30%", 0.7},
                                    {"world.ball_params.contact_timeconst_s", "+30%", 1.3}};
  const SensitivityPlan plan = plan_sensitivity(f2, wall, v, 1, 1);
  ASSERT_EQ(plan.skipped.size(), 1u);
  EXPECT_EQ(plan.skipped[0].variation.level, "-30%");
  EXPECT_NE(plan.skipped[0].reason.find("contact_timeconst_s"), std::string::npos) << plan.skipped[0].reason;
  ASSERT_EQ(plan.variations.size(), 1u);
  EXPECT_EQ(plan.experiment.conditions.size(), 4u);
}

TEST(Sensitivity, RecordsOfAVariationAreRenamedBackAndSplit) {
  const auto v = load_variations(kData + "tiny_sensitivity.yaml");
  std::vector<TrialRecord> records(3);
  records[0].condition_name = v[0].name() + "|soft/flat/FL/LCPG";
  records[1].condition_name = v[0].name() + "|wall/soft";
  records[2].condition_name = v[1].name() + "|soft/flat/FL/LCPG";
  const PaperRecords r = records_of(records, v[0]);
  ASSERT_EQ(r.figure2.size(), 1u);
  ASSERT_EQ(r.wall.size(), 1u);
  EXPECT_EQ(r.figure2[0].condition_name, "soft/flat/FL/LCPG");
  EXPECT_EQ(r.wall[0].condition_name, "soft");
}

}  // namespace
}  // namespace scarab::experiments
