// The paper's headline outcomes on flat ground, with the one model and the
// one controller parameter set (nothing here is tuned per condition).
#include <gtest/gtest.h>

#include "experiments/results.hpp"
#include "experiments/trial.hpp"

namespace scarab::experiments {
namespace {

TEST(Outcomes, DefaultScenarioSucceedsForSeedsOneToFiveAtTheRobotsSpeed) {
  for (long seed = 1; seed <= 5; ++seed) {
    Scenario s = default_scenario();  // soft ball, flat, FL, LCPG+ROC
    s.seed = seed;
    const TrialOutcome o = run_trial(s);
    EXPECT_TRUE(o.result.success) << "seed " << seed << ": " << result_to_json(o).dump();
    EXPECT_GE(o.result.ball_distance_m, 3.0) << "seed " << seed;
    EXPECT_GE(o.result.mean_speed_mps, 0.10) << "seed " << seed;
    EXPECT_LE(o.result.mean_speed_mps, 0.20) << "seed " << seed;
  }
}

TEST(Outcomes, RigidBallWithSoftHindFeetAndRocSucceedsForSeedsOneToFive) {
  for (long seed = 1; seed <= 5; ++seed) {
    Scenario s = default_scenario();
    set_ball(s, sim::BallKind::Rigid);
    s.world.leg_setup = sim::LegSetup::FLSM;
    s.seed = seed;
    const TrialOutcome o = run_trial(s);
    EXPECT_TRUE(o.result.success) << "seed " << seed << ": " << result_to_json(o).dump();
  }
}

}  // namespace
}  // namespace scarab::experiments
