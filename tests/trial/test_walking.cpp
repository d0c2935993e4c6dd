// The walking task (configs/tasks/walking.yaml): its preset is the authors'
// walking as their real-robot code runs it, the world has no ball, and the
// trial measures the body's forward travel with every foot's stance on the
// ground. The values below are the task file's, read from the authors'
// code (the file's comments); the measures are recomputed from the samples.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "config/yaml_io.hpp"
#include "core/units.hpp"
#include "trial/record.hpp"
#include "trial/results.hpp"
#include "trial/trial.hpp"
#include "support/temp_dir.hpp"
#include "support/alpha_legs.hpp"

namespace scarab::experiments {
namespace {
using namespace scarab::alpha;  // ALPHA's legs by name

Scenario walking(double seconds, sim::TerrainKind terrain = sim::TerrainKind::Flat) {
  Scenario s = default_scenario();
  set_task(s, TaskKind::Walking);
  s.world.terrain_kind = terrain;
  s.trial.time_limit_s = seconds;
  check_scenario(s, "test");
  return s;
}

TEST(Walking, ThePresetIsTheAuthorsWalkingAndRollingPutsTheDefaultsBack) {
  Scenario s = walking(1.0);
  EXPECT_EQ(s.world.object, sim::ObjectKind::None);
  EXPECT_EQ(s.world.leg_setup, sim::LegSetup::NL);
  EXPECT_EQ(s.controller.variant, ControllerVariant::Lcpg);
  EXPECT_DOUBLE_EQ(s.controller.cpg.modulatory_input, 0.01);
  const std::array<std::array<double, 6>, kLegGroupCount> expected = {{
      {0.2, -1.3, 0.0, 1.35, 0.825, 1.65},     // front: bias BC CF FT, factor BC CF FT
      {0.2, -0.4, -0.1, 0.6, -1.05, -1.05},    // middle
      {-0.1, -0.5, 0.0, 0.6, -1.05, -1.05}}};  // hind
  for (std::size_t g = 0; g < kLegGroupCount; ++g) {
    const LegGroupParams& p = s.controller.motor.groups[g];
    EXPECT_FALSE(p.walk_backward) << g;  // every leg forward
    EXPECT_EQ(p.bc_from_p12, g != index(LegGroup::Front)) << g;
    const std::array<double, 6> got = {p.bc_bias_rad, p.cf_bias_rad, p.ft_bias_rad,
                                       p.bc_amplitude, p.cf_amplitude, p.ft_amplitude};
    for (std::size_t k = 0; k < 6; ++k) EXPECT_DOUBLE_EQ(got[k], expected[g][k]) << g << " " << k;
  }
  EXPECT_DOUBLE_EQ(s.robot.body[0].hold_rad, -0.2885);
  EXPECT_DOUBLE_EQ(s.robot.body[1].hold_rad, -0.35);
  EXPECT_DOUBLE_EQ(s.robot.body[2].hold_rad, -0.1);
  // Back to rolling: the defaults and the robot file's body angles.
  set_task(s, TaskKind::Rolling);
  Scenario rolling = default_scenario();
  rolling.trial = s.trial;  // the time limit set above
  EXPECT_TRUE(config::write_document(s) == config::write_document(rolling));
}

TEST(Walking, TheMotorNeuronsGiveTheAuthorsWalkingFormulas) {
  // Their walking branch: front BC 1.35 lift + 0.2, CF 0.825 down - 1.3,
  // FT 1.65 down; middle BC 0.6 down + 0.2, CF -1.05 lift - 0.4, FT -1.05
  // lift - 0.1; hind BC 0.6 down - 0.1, CF -1.05 lift - 0.5, FT -1.05 lift
  // (lift = tanh P11, down = tanh P12), clipped to the joint limits.
  const Scenario s = walking(1.0);
  BallRollingController c(s.controller, leg_layout(s.robot));
  struct Formula {
    double bc_factor, bc_bias;
    bool bc_from_down;
    double cf_factor, cf_bias, ft_factor, ft_bias;
    bool cf_from_down;
  };
  const std::array<Formula, kLegGroupCount> f = {{{1.35, 0.2, false, 0.825, -1.3, 1.65, 0.0, true},
                                                 {0.6, 0.2, true, -1.05, -0.4, -1.05, -0.1, false},
                                                 {0.6, -0.1, true, -1.05, -0.5, -1.05, 0.0, false}}};
  for (int step = 0; step < 200; ++step) {
    const JointArray& q = c.step(Observation{3.0, -2.0});  // no ROC: the IMU changes nothing
    for (Leg leg : kAllLegs) {
      const PfnState& pfn = c.state().pfn[index(leg)];
      const Formula& g = f[index(group_of(leg))];
      const double lift = pfn.bc_drive, down = pfn.cf_drive;
      const double expected[3] = {g.bc_bias + g.bc_factor * (g.bc_from_down ? down : lift),
                                  g.cf_bias + g.cf_factor * (g.cf_from_down ? down : lift),
                                  g.ft_bias + g.ft_factor * (g.cf_from_down ? down : lift)};
      for (Joint j : kAllJoints) {
        const ServoJoint& limits = s.robot.leg_servos[joint_index(leg, j)];
        const double want = std::clamp(expected[index(j)], limits.min_rad, limits.max_rad);
        ASSERT_NEAR(q[joint_index(leg, j)], want, 1e-12) << step << " " << name(leg) << " " << name(j);
      }
    }
  }
}

TEST(Walking, NoProgressAlongTheStartHeadingIsAStall) {
  Scenario s = walking(5.0);
  s.trial.stall_window_s = 1.0;
  s.trial.stall_distance_m = 5.0;  // more than any robot walks in 1 s
  const TrialOutcome o = run_trial(s);
  EXPECT_EQ(o.result.failure, Failure::Stalled);
  EXPECT_NEAR(o.result.duration_s, 1.0, 0.02);
}

TEST(Walking, TheTaskAndItsObjectMustAgree) {
  Scenario s = default_scenario();
  EXPECT_THROW(apply_override(s, "world.object=none"), config::ConfigError);
  try {
    apply_override(s, "world.object=none");
  } catch (const config::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("world.object: none does not suit task rolling (allowed: ball, cylinder)"),
              std::string::npos)
        << e.what();
  }
  apply_override(s, "task=walking");  // the preset: no object
  EXPECT_EQ(s.task, TaskKind::Walking);
  EXPECT_THROW(apply_override(s, "world.object=ball"), config::ConfigError);
  EXPECT_THROW(apply_override(s, "task=swimming"), config::ConfigError);
}

TEST(Walking, TheWorldHasNoBallAndTheBodysForwardTravelIsTheDistance) {
  TrialRunner runner(walking(4.0));
  EXPECT_FALSE(runner.world().has_ball());
  EXPECT_TRUE(std::isnan(runner.world().ball_position().x));
  EXPECT_EQ(runner.world().ball_mass_kg(), 0.0);
  const sim::Vec3 start = runner.world().torso_position();
  const double heading = deg_to_rad(runner.world().torso_yaw_deg());
  std::vector<TrialSample> samples;
  while (!runner.finished()) samples.push_back(runner.step());
  ASSERT_FALSE(samples.empty());
  const TrialOutcome o = runner.outcome();
  const TrialSample& last = samples.back();
  const double forward = (last.body.x - start.x) * std::cos(heading) + (last.body.y - start.y) * std::sin(heading);
  EXPECT_NEAR(o.result.body_distance_m, forward, 1e-12);
  EXPECT_EQ(o.result.ball_distance_m, 0.0);
  EXPECT_NEAR(o.result.mean_speed_mps, forward / o.result.duration_s, 1e-12);
  EXPECT_EQ(o.result.size_ratio, 0.0);
  EXPECT_EQ(o.result.ball_mass_kg, 0.0);
  // Stance is a foot on the ground, for every leg: each duty factor is the
  // share of samples with that foot on the ground.
  for (Leg leg : kAllLegs) {
    long on_ground = 0;
    for (const TrialSample& s : samples) on_ground += s.contacts[index(leg)] == sim::FootContact::Ground;
    EXPECT_NEAR(o.result.duty_factor[index(leg)], static_cast<double>(on_ground) / samples.size(), 1e-12) << name(leg);
    EXPECT_GT(on_ground, 0) << name(leg);  // it stands on all six
    EXPECT_TRUE(std::isnan(o.result.stance_speed_mps[index(leg)]));  // no ball surface to stroke against
  }
  // The support patterns count the same stance: some tripods.
  EXPECT_GT(o.result.support.tripod, 0.0);
  // The walking failures are the task's own.
  EXPECT_TRUE(o.result.failure == Failure::Timeout || o.result.failure == Failure::FellOver ||
              o.result.failure == Failure::Stalled)
      << kFailureNames[static_cast<std::size_t>(o.result.failure)];
  // Standing on the ground is what walking is: the rolling task's rule that
  // a robot on the ground has lost the ball neither ends it nor is measured.
  EXPECT_NE(o.result.ended_by, TrialEnd::OnGround);
  EXPECT_TRUE(std::isnan(o.result.failure_signals.ball_legs_on_ground_share));
  EXPECT_TRUE(std::isnan(o.result.failure_signals.ball_legs_on_ball_share));
  EXPECT_EQ(make_record(o, 0.0).task, "walking");
}

TEST(Walking, RunsOnUnevenGroundWithoutAMujocoWarningAndReplaysBitForBit) {
  const Scenario s = walking(3.0, sim::TerrainKind::Uneven);
  const TrialOutcome a = run_trial(s);
  EXPECT_NE(a.result.failure, Failure::SimUnstable) << a.result.failure_detail;
  // The resolved scenario, written to a file and loaded, runs the same trial.
  const auto dir = testing::make_temp_dir();
  testing::write_file(dir / "config.yaml", scenario_to_yaml(a.resolved));
  const TrialOutcome b = run_trial(load_scenario((dir / "config.yaml").string()));
  EXPECT_EQ(result_to_json(a).dump(), result_to_json(b).dump());
}

TEST(Walking, ARobotFileReadAfterTheTaskKeepsTheTasksBodyPose) {
  Scenario s = walking(1.0);
  set_robot_file(s, std::string(SCARAB_SOURCE_DIR) + "/configs/robots/alpha.yaml");
  EXPECT_DOUBLE_EQ(s.robot.body[1].hold_rad, -0.35);
  set_task(s, TaskKind::Rolling);
  EXPECT_DOUBLE_EQ(s.robot.body[1].hold_rad, 0.16);  // the robot file's rolling angle
}

TEST(Walking, OnUnevenGroundItStartsClearOfTheBumps) {
  for (long seed : {1L, 2L, 3L}) {
    Scenario s = walking(1.0, sim::TerrainKind::Uneven);
    s.seed = seed;
    std::unique_ptr<sim::World> world = make_world(s);
    place_for_task(*world, s);
    const mjModel* m = world->model();
    const mjData* d = world->data();
    for (int c = 0; c < d->ncon; ++c) {
      const mjContact& con = d->contact[c];
      if (m->geom_bodyid[con.geom1] != 0 && m->geom_bodyid[con.geom2] != 0) continue;  // not the ground
      EXPECT_GT(con.dist, -sim::World::kStartPenetrationM - 1e-9) << seed;
    }
    // Raised no more than the bumps need: 4 deviations above the mean.
    const double standing_z = walking(1.0).robot.leg_length_m;  // a scale only
    EXPECT_LT(world->torso_position().z, standing_z + 4.0 * s.world.terrain.bump_height_m) << seed;
  }
}

}  // namespace
}  // namespace scarab::experiments
