// End-to-end checks of `scarab run` through the built program.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdlib>
#include <string>

#include <mujoco/mujoco.h>

#include "trial/scenario.hpp"
#include "trial/trial.hpp"
#include "sim/world.hpp"
#include "support/cli.hpp"

namespace {

using scarab::testing::make_temp_dir;
using scarab::testing::run_scarab;
using scarab::testing::read_file;
using scarab::testing::write_file;
using scarab::testing::count_lines;
using Result = scarab::testing::CommandResult;



nlohmann::json without_wall_time(nlohmann::json j) {
  j.erase("wall_time_s");
  return j;
}

TEST(RunCommand, WritesResultConfigAndTimeseriesAndReplays) {
  const auto dir = make_temp_dir();
  const auto a = dir / "a", b = dir / "b";
  const Result r = run_scarab("run --seed 3 --set trial.time_limit_s=3 --out " + a.string(), dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("condition: ball soft, terrain flat, legs FL, controller lcpg+roc, seed 3"),
            std::string::npos)
      << r.out;
  const auto result = nlohmann::json::parse(read_file(a / "result.json"));
  for (const char* key : {"success", "failure", "ball_distance_m", "mean_speed_mps", "duration_s",
                          "cost_of_transport", "froude", "support_patterns", "roc_activation",
                          "robot_mass_kg", "ball_mass_kg", "leg_length_m", "seed", "condition",
                          "wall_time_s"}) {
    EXPECT_TRUE(result.contains(key)) << key;
  }
  EXPECT_EQ(result["seed"], 3);
  const std::string series = read_file(a / "timeseries.csv");
  EXPECT_GT(count_lines(series), 100);
  // Contact forces, the body's touch of the ball and the one definition of
  // ROC activity are logged per control step.
  const std::string header = series.substr(0, series.find('\n'));
  for (const char* column : {",force_n.L1,", ",force_n.R3,", ",body_on_ball,", ",roll_active,",
                             ",pitch_active,", ",contact.L2,"}) {
    EXPECT_NE(header.find(column), std::string::npos) << column;
  }
  // Replaying the saved configuration gives the same result.
  const Result replay = run_scarab("run --scenario " + (a / "config.yaml").string() + " --out " + b.string(), dir);
  ASSERT_EQ(replay.exit_code, 0) << replay.err;
  EXPECT_EQ(without_wall_time(result), without_wall_time(nlohmann::json::parse(read_file(b / "result.json"))));
  EXPECT_EQ(read_file(a / "timeseries.csv"), read_file(b / "timeseries.csv"));
}

TEST(RunCommand, ConditionOptionsReachTheResult) {
  const auto dir = make_temp_dir();
  const Result r = run_scarab("run --ball rigid --terrain uneven --legs FL+SM --controller lcpg "
                              "--set trial.time_limit_s=1 --out " + (dir / "o").string(),
                              dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(read_file(dir / "o" / "result.json"));
  EXPECT_EQ(j["condition"]["ball"], "rigid");
  EXPECT_EQ(j["condition"]["terrain"], "uneven");
  EXPECT_EQ(j["condition"]["legs"], "FL+SM");
  EXPECT_EQ(j["condition"]["controller"], "lcpg");
  EXPECT_DOUBLE_EQ(j["ball_mass_kg"].get<double>(), 4.6);
}

TEST(RunCommand, TheWalkingTaskWalksWithoutABallAndSaysSo) {
  const auto dir = make_temp_dir();
  const Result r = run_scarab("run --task walking --set trial.time_limit_s=1 --out " + (dir / "w").string(), dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("task:      walking, terrain flat, legs NL, controller lcpg, seed 1"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("body:      walked "), std::string::npos) << r.out;
  const auto j = nlohmann::json::parse(read_file(dir / "w" / "result.json"));
  EXPECT_EQ(j["task"], "walking");
  EXPECT_EQ(j["ball_mass_kg"], 0.0);
  // Its config.yaml replays it, and a scenario file read after --task keeps
  // its own values over the task's.
  const Result replay = run_scarab("run --scenario " + (dir / "w" / "config.yaml").string() + " --out " +
                                       (dir / "r").string(), dir);
  ASSERT_EQ(replay.exit_code, 0) << replay.err;
  EXPECT_EQ(without_wall_time(j), without_wall_time(nlohmann::json::parse(read_file(dir / "r" / "result.json"))));
  write_file(dir / "slower.yaml", "controller:\n  cpg: {modulatory_input: 0.02}\ntrial: {time_limit_s: 0.5}\n");
  const Result over = run_scarab("run --task walking --scenario " + (dir / "slower.yaml").string() + " --out " +
                                     (dir / "o").string(), dir);
  ASSERT_EQ(over.exit_code, 0) << over.err;
  const std::string config = read_file(dir / "o" / "config.yaml");
  EXPECT_NE(config.find("modulatory_input: 0.02"), std::string::npos);
  EXPECT_NE(config.find("task: walking"), std::string::npos);
  EXPECT_NE(config.find("walk_backward: false"), std::string::npos);
}

TEST(RunCommand, SaveModelWritesALoadableModel) {
  const auto dir = make_temp_dir();
  // Into the output directory before it exists (scarab creates that one).
  const auto model = dir / "o" / "model.xml";
  const Result r = run_scarab("run --set trial.time_limit_s=0.2 --save-model " + model.string() +
                                  " --out " + (dir / "o").string(),
                              dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // MuJoCo itself loads the file, and it is the model the trial ran: the
  // same bodies, joints, actuators, contact pairs and masses as the default
  // scenario's world built here.
  char error[1000] = "";
  mjModel* saved = mj_loadXML(model.c_str(), nullptr, error, sizeof error);
  ASSERT_NE(saved, nullptr) << error;
  const scarab::experiments::Scenario s = scarab::experiments::default_scenario();
  const scarab::sim::World world(s.world, s.robot, s.seed);
  const mjModel* built = world.model();
  EXPECT_EQ(saved->nbody, built->nbody);
  EXPECT_EQ(saved->njnt, built->njnt);
  EXPECT_EQ(saved->nu, built->nu);
  EXPECT_EQ(saved->ngeom, built->ngeom);
  EXPECT_EQ(saved->npair, built->npair);
  // MuJoCo 2.2.2 writes numbers with 6 significant digits: masses come
  // back to within 1e-5 of themselves (the lab's carry 7), the joints'
  // reference angles to within 1e-5 rad.
  for (int b = 0; b < built->nbody; ++b) {
    EXPECT_NEAR(saved->body_mass[b], built->body_mass[b], 1e-5 * built->body_mass[b]) << b;
  }
  for (int j = 0; j < built->njnt; ++j) {
    EXPECT_NEAR(saved->qpos0[built->jnt_qposadr[j]], built->qpos0[built->jnt_qposadr[j]], 1e-5) << j;
  }
  mj_deleteModel(saved);
  // A directory elsewhere that does not exist: one line, exit 2, as --video.
  const Result missing = run_scarab("run --set trial.time_limit_s=0.2 --save-model " + (dir / "none" / "m.xml").string() +
                                        " --out " + (dir / "o2").string(),
                                    dir);
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("m.xml: cannot save the model"), std::string::npos) << missing.err;
}

TEST(RunCommand, BadInputGivesOneLineAndExitCodeTwo) {
  const auto dir = make_temp_dir();
  write_file(dir / "bad.yaml", "world:\n  ball_params: {mass_kg: -2}\n");
  write_file(dir / "broken.yaml", "world: [\n");
  write_file(dir / "rolling.yaml", "task: rolling\n");
  const std::string out = " --out " + (dir / "o").string();
  const struct {
    std::string args, expected;
  } cases[] = {
      {"run --ball glass" + out, "--ball: unknown value 'glass' (allowed: soft|rigid)"},
      {"run --task swimming" + out, "--task: unknown value 'swimming' (allowed: rolling|walking)"},
      {"run --task walking --scenario " + (dir / "rolling.yaml").string() + out,
       "--task walking: the scenario file " + (dir / "rolling.yaml").string() + " names task rolling"},
      {"stroke --task walking", "--task rolling with the ball only"},
      {"run --set world.object=none" + out, "world.object: none does not suit task rolling (allowed: ball, cylinder)"},
      {"run --terrain moon" + out, "--terrain"},
      {"run --legs XL" + out, "--legs"},
      {"run --controller pid" + out, "--controller"},
      {"run --scenario " + (dir / "missing.yaml").string() + out, "missing.yaml"},
      {"run --scenario " + (dir / "bad.yaml").string() + out, "world.ball_params.mass_kg"},
      {"run --scenario " + (dir / "broken.yaml").string() + out, "malformed YAML"},
      {"run --set world.ball_params.mass_kg=.nan" + out, "world.ball_params.mass_kg"},
      {"run --set world.ball_params.friction=-0.5" + out, "world.ball_params.friction"},
      {"run --set world.ball_params.diameter_m=-1" + out, "world.ball_params.diameter_m"},
      {"run --set trial.time_limit=5" + out, "trial.time_limit: unknown key"},
      {"run --set controller.cpg.modulatory_input=2" + out, "allowed: [0, 0.5]"},
      {"run --set notakeyvalue" + out, "KEY=VALUE"},
      {"run --set robot.imu.mount_yaw_deg=45" + out, "imu.mount_yaw_deg: 45 (allowed: -90, 0, 90, 180)"},
      {"run --seed -4" + out, "--seed"},
      {"run --out /proc/scarab_cannot_write", "/proc/scarab_cannot_write"},
      // Every floating-point option refuses NaN, inf and a value outside its
      // range (CLI11's own range lets NaN through).
      {"run --frames-every nan" + out, "--frames-every: Value nan is not a finite number in [0.01, 1000]"},
      {"run --camera-elevation inf" + out, "--camera-elevation: Value inf is not a finite number in [-89, 89]"},
      {"signals --roll nan --out " + (dir / "s.csv").string(), "--roll: Value nan is not a finite number"},
      {"signals --profile sine --profile-period-s 0 --out " + (dir / "s.csv").string(), "--profile-period-s"},
      {"view --quit-after nan", "--quit-after: Value nan is not a finite number"},
      {"robot emulate --seconds -1", "--seconds: Value -1 is not a finite number in [0, 86400]"},
      // Without --quit-after the window is closed by hand and no frame is saved.
      {"view --screenshot " + (dir / "x.png").string(), "--screenshot requires --quit-after"},
      {"robot emulate --wire-baud 20000000", "--wire-baud"},
      {"robot emulate --seconds nan", "--seconds: Value nan"},
      {"robot emulate --wire-baud -5", "--wire-baud"},
      {"robot run --duration nan --imu udp:5", "--duration: Value nan"},
      {"robot scan --port /dev/null --timeout-ms x", "--timeout-ms: Value x is not a finite number"},
  };
  for (const auto& c : cases) {
    const Result r = run_scarab(c.args, dir);
    EXPECT_EQ(r.exit_code, 2) << c.args << "\n" << r.err;
    EXPECT_EQ(count_lines(r.err), 1) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.expected), std::string::npos) << c.args << "\n" << r.err;
  }
}

}  // namespace

namespace {

TEST(RunCommand, ModelFileRunsTheSavedModelAndBadOnesAreReported) {
  const auto dir = make_temp_dir();
  const auto model = dir / "model.xml";
  ASSERT_EQ(run_scarab("run --set trial.time_limit_s=1 --save-model " + model.string() + " --out " +
                           (dir / "a").string(), dir).exit_code, 0);
  const Result r = run_scarab("run --set trial.time_limit_s=1 --set world.model_file=" + model.string() +
                                  " --out " + (dir / "b").string(), dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // The saved file prints numbers with finite precision: close, not bit-equal.
  const auto a = nlohmann::json::parse(read_file(dir / "a" / "result.json"));
  const auto b = nlohmann::json::parse(read_file(dir / "b" / "result.json"));
  EXPECT_NEAR(a["ball_distance_m"].get<double>(), b["ball_distance_m"].get<double>(), 1e-3);
  write_file(dir / "bad.xml", "<mujoco><worldbody><geom type='sphere'/></worldbody>\n");
  for (const std::string& file : {(dir / "missing.xml").string(), (dir / "bad.xml").string()}) {
    const Result bad = run_scarab("run --set world.model_file=" + file + " --out " + (dir / "c").string(), dir);
    EXPECT_EQ(bad.exit_code, 2) << file;
    EXPECT_EQ(count_lines(bad.err), 1) << bad.err;
    EXPECT_NE(bad.err.find(file), std::string::npos) << bad.err;
  }
}

}  // namespace

namespace {

TEST(StrokeCommand, PrintsAndWritesEveryLegForEveryJointKindAndRefusesBadInput) {
  const auto dir = make_temp_dir();
  const Result r = run_scarab("stroke --ball rigid --json " + (dir / "s.json").string(), dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("kinematic stance stroke"), std::string::npos) << r.out;
  const auto j = nlohmann::json::parse(read_file(dir / "s.json"));
  for (const char* row : {"all", "BC", "CF", "FT"}) {
    for (const char* leg : {"L1", "L2", "L3", "R1", "R2", "R3"}) {
      ASSERT_TRUE(j[row][leg].contains("along_m")) << row << " " << leg;
      EXPECT_TRUE(std::isfinite(j[row][leg]["speed_mps"].get<double>()));
    }
  }
  // The two sides are mirror images (the posture noise aside).
  EXPECT_NEAR(j["all"]["L1"]["along_m"].get<double>(), j["all"]["R1"]["along_m"].get<double>(), 0.01);
  EXPECT_EQ(run_scarab("stroke --set trial.initial_pitch_deg=nan", dir).exit_code, 2);
  EXPECT_EQ(run_scarab("stroke --ball glass", dir).exit_code, 2);
}

}  // namespace
