// The faults of trial.faults: each does what it says, and none is on by
// default.
#include <gtest/gtest.h>

#include <algorithm>
#include <deque>
#include <regex>
#include <string>
#include <vector>

#include "config/yaml_io.hpp"
#include "support/temp_dir.hpp"
#include "trial/trial.hpp"

namespace scarab::experiments {
namespace {

Scenario short_default(double seconds) {
  Scenario s = default_scenario();
  s.trial.time_limit_s = seconds;
  return s;
}

TEST(Faults, ASilentImuHoldsThePostureAndALostOneEndsTheTrialWithTheFault) {
  // A dropout of 90 steps (1.5 s) from 1.6 s (step 96): the reading's age
  // is (k + 1) / 60 s at its k-th step. Up to 0.1 s (k <= 5) the gait
  // runs, then the robot file's silence holds the posture until 1 s
  // (k = 59), and at k = 60 (61/60 s > imu_lost_s) the trial ends as
  // imu_lost, as the robot's loop would (exit 3). Development seed 1, on
  // which the held robot stays on the ball that long.
  Scenario s = short_default(4.0);
  s.seed = 1;
  s.trial.faults.imu_dropout_steps = 90;
  s.trial.faults.imu_dropout_period_s = 1.6;
  ASSERT_EQ(s.robot.safety.imu_silence_s, 0.1);
  ASSERT_EQ(s.robot.safety.imu_lost_s, 1.0);
  TrialRunner runner(s);
  const JointArray posture = ControlStep(s.controller, leg_layout(s.robot), s.robot.safety.max_step_rad).posture();
  constexpr long kFirst = 96, kSilentFrom = kFirst + 6, kLostAt = kFirst + 60;
  std::vector<TrialSample> samples;
  while (!runner.finished()) samples.push_back(runner.step());
  ASSERT_EQ(static_cast<long>(samples.size()), kLostAt + 1) << "the trial ended otherwise";
  const TrialOutcome o = runner.outcome();
  EXPECT_EQ(o.result.failure, Failure::ImuLost);
  EXPECT_EQ(o.result.ended_by, TrialEnd::ImuLost);
  EXPECT_NE(o.result.failure_detail.find("IMU silent for 1.0166"), std::string::npos) << o.result.failure_detail;
  EXPECT_EQ(o.result.imu_hold_steps, kLostAt - kSilentFrom);
  // While held the controller is not stepped: its CPG stands still, and the
  // goals reach the posture (rate-limited) and stay there.
  for (long k = kSilentFrom + 1; k <= kLostAt; ++k) {
    EXPECT_EQ(samples[k].neural, samples[kSilentFrom].neural) << k;
  }
  EXPECT_NE(samples[kSilentFrom - 1].neural, samples[kSilentFrom - 2].neural);  // the gait ran before
  for (long k = kSilentFrom + 5; k <= kLostAt; ++k) EXPECT_EQ(samples[k].targets, posture) << k;
}

TEST(Faults, ADropoutWithinTheSilenceKeepsTheGaitGoing) {
  Scenario s = short_default(1.5);
  s.trial.faults.imu_dropout_steps = 5;  // 83 ms < imu_silence_s
  s.trial.faults.imu_dropout_period_s = 0.5;
  TrialRunner runner(s);
  std::vector<TrialSample> samples;
  while (!runner.finished()) samples.push_back(runner.step());
  ASSERT_GT(samples.size(), 36u);
  // The dropout of steps 30-34: the CPG goes on every step.
  for (std::size_t k = 30; k <= 35; ++k) EXPECT_NE(samples[k].neural, samples[k - 1].neural) << k;
  EXPECT_EQ(runner.outcome().result.imu_hold_steps, 0);
  EXPECT_NE(runner.outcome().result.failure, Failure::ImuLost);
}

TEST(Faults, ControlLatencyDeliversEachTargetThatManyStepsLate) {
  Scenario s = short_default(1.0);
  s.trial.faults.control_latency_steps = 3;
  TrialRunner runner(s);
  std::deque<JointArray> sent;
  for (int k = 0; k < 20 && !runner.finished(); ++k) {
    sent.push_back(runner.step().targets);
    if (sent.size() > 3) {
      // The servos' goals (their profiles then follow them).
      EXPECT_EQ(runner.world().servo_goals(), sent[sent.size() - 4]) << k;
    }
  }
}

TEST(Faults, ALimpServoHasNoTorqueAndTheOthersKeepTheirs) {
  Scenario s = short_default(0.5);
  s.trial.faults.servo = "L3.CF";
  s.trial.faults.servo_torque_factor = 0.0;
  TrialRunner runner(s);
  const mjModel* m = runner.world().model();
  int limp = 0;
  for (int a = 0; a < m->nu; ++a) {
    if (m->actuator_forcerange[2 * a + 1] == 0.0) {
      ++limp;
      EXPECT_STREQ(mj_id2name(m, mjOBJ_ACTUATOR, a), "L3_CF");
    } else {
      EXPECT_NEAR(m->actuator_forcerange[2 * a + 1], s.robot.actuator.torque_limit_nm, 1e-9);
    }
  }
  EXPECT_EQ(limp, 1);
  Scenario bad = default_scenario();
  bad.trial.faults.servo = "L7.CF";
  EXPECT_THROW(check_scenario(bad, "test"), scarab::config::ConfigError);
}

TEST(Faults, ADropoutAsLongAsItsPeriodIsRefused) {
  Scenario s = default_scenario();
  s.trial.faults.imu_dropout_period_s = 0.5;  // 30 control steps
  s.trial.faults.imu_dropout_steps = 29;
  EXPECT_NO_THROW(check_scenario(s, "test"));
  s.trial.faults.imu_dropout_steps = 30;
  try {
    check_scenario(s, "test");
    ADD_FAILURE() << "accepted";
  } catch (const scarab::config::ConfigError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("test: trial.faults.imu_dropout_steps: 30 must be below the period's 30", 0),
              0u) << e.what();
  }
}

TEST(Faults, ThePushActsOnTheTorsoOnlyInItsWindowAndNeverOnTheBall) {
  Scenario s = short_default(1.0);
  s.trial.faults.push_force_n = 30.0;
  s.trial.faults.push_time_s = 0.2;
  s.trial.faults.push_duration_s = 0.1;
  TrialRunner runner(s);
  const sim::World& w = runner.world();
  int pushed = 0;
  while (!runner.finished()) {
    const double t = runner.step().time_s;  // the end of the control period just run
    const double fy = w.data()->xfrc_applied[6 * w.torso_body() + 1];
    for (int k = 0; k < 6; ++k) EXPECT_EQ(w.data()->xfrc_applied[6 * w.ball_body() + k], 0.0);
    if (fy != 0.0) {
      ++pushed;
      EXPECT_EQ(fy, 30.0);
      EXPECT_GT(t, 0.2);
      EXPECT_LT(t, 0.2 + 0.1 + 1.5 / 60.0);
    }
  }
  EXPECT_EQ(pushed, 6);  // 0.1 s at 60 Hz
}

TEST(Faults, NoneIsOnByDefault) {
  const FaultParams f = default_scenario().trial.faults;
  EXPECT_EQ(f.imu_dropout_steps, 0);
  EXPECT_EQ(f.control_latency_steps, 0);
  EXPECT_TRUE(f.servo.empty());
  EXPECT_EQ(f.push_force_n, 0.0);
}

// A MuJoCo error (not a warning) in the physics, here its stack outgrown by
// a model given too small a one, ends the trial as unstable with its
// record, whether it strikes while placing the robot, while settling or in
// the gait: a trial that throws would stop a sweep, and stop it again on
// every resume. The stack sizes are scanned, since where each stage
// outgrows it moves with the model; a stack too small to compile is the
// model file's error.
TEST(Faults, AMujocoErrorEndsTheTrialAsUnstableWithItsRecord) {
  const auto dir = testing::make_temp_dir();
  Scenario s = short_default(0.5);
  const std::string model = (dir / "model.xml").string();
  make_world(s)->save_model(model);
  const std::string xml = testing::read_file(model);
  const std::regex stack("nstack=\"[0-9]+\"");
  ASSERT_TRUE(std::regex_search(xml, stack));
  int placing = 0, settling = 0, gait = 0, whole = 0;
  for (int words = 4000; words <= 7000; words += 40) {
    const std::string file = (dir / ("m" + std::to_string(words) + ".xml")).string();
    testing::write_file(file, std::regex_replace(xml, stack, "nstack=\"" + std::to_string(words) + "\""));
    s.world.model_file = file;
    TrialOutcome out;
    try {
      out = run_trial(s);
    } catch (const sim::SimError& e) {
      // Only the model's loading may throw: it does not compile.
      ASSERT_NE(std::string(e.what()).find(": malformed model: "), std::string::npos) << words << ": " << e.what();
      continue;
    }
    const TrialResult& r = out.result;
    if (r.failure != Failure::SimUnstable) {
      ++whole;
      continue;
    }
    ASSERT_EQ(r.failure_detail.rfind("MuJoCo error: ", 0), 0u) << words << ": " << r.failure_detail;
    const bool before_gait = out.samples.empty();
    if (r.failure_detail.find("while placing the robot") != std::string::npos) ++placing;
    else if (r.failure_detail.find("while settling") != std::string::npos) ++settling;
    else ++gait;
    EXPECT_EQ(before_gait, r.failure_detail.find("while") != std::string::npos) << words << ": " << r.failure_detail;
  }
  EXPECT_GT(placing, 0);
  EXPECT_GT(settling, 0);
  EXPECT_GT(gait, 0);
  EXPECT_GT(whole, 0);  // a stack large enough runs the trial
}

}  // namespace
}  // namespace scarab::experiments
