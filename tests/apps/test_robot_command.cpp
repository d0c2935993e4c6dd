// `scarab robot ...` end to end against the bus emulator, and hardware in
// the loop: `scarab robot run` driving the simulated ALPHA through the
// emulated bus and the UDP IMU.
#include <gtest/gtest.h>


#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <optional>
#include <thread>

#include "core/imu.hpp"
#include "core/units.hpp"
#include "robot/hil_bridge.hpp"
#include "robot/robot_session.hpp"
#include "trial/scenario.hpp"
#include "trial/trial.hpp"
#include "hw/bus_emulator.hpp"
#include "hw/imu_source.hpp"
#include "support/cli.hpp"

namespace scarab::testing {
namespace {

/// The emulator is a thread on a machine that may be busy with other tests:
/// replies get more time than a real bus needs (5 ms), so that a slow
/// scheduler never looks like a silent servo.
const std::string kPatientBus = " --set robot.reply_timeout_ms=50";

/// A UDP port that was free a moment ago: bound as port 0 (the kernel
/// picks one) and read back, then released for the program under test.
int free_udp_port() {
  const hw::UdpImuSource probe(0);
  return probe.bound_port();
}

/// An emulated ALPHA, every joint in the middle of its limits.
struct EmulatedAlpha {
  hw::PtyBusEmulator bus;
  EmulatedAlpha() {
    bus.with([](hw::BusEmulator& e) {
      hw::add_robot_servos(e, alpha_robot_description());
      return 0;
    });
  }
};

TEST(RobotCommand, ScanListsEveryServo) {
  const auto dir = make_temp_dir();
  EmulatedAlpha alpha;
  // IDs 10-75 hold all 21 of ALPHA's (11-73); each absent ID costs the
  // whole timeout, which is patient for the serving thread (kPatientBus).
  const auto r = run_scarab("robot scan --ids 10-75 --timeout-ms 50 --port " + alpha.bus.device(), dir);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("ID  51  XM430-W350 (model 1020)  firmware 46"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("21 servo(s) found"), std::string::npos) << r.out;
  EXPECT_EQ(count_lines(r.out), 22) << r.out;  // one per servo and the total
  const auto bad = run_scarab("robot scan --ids 7-300 --port " + alpha.bus.device(), dir);
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("--ids 7-300: expected FIRST-LAST within 0-252"), std::string::npos) << bad.err;
}

TEST(RobotCommand, CheckSaysWhatIsOutsideItsLimits) {
  const auto dir = make_temp_dir();
  EmulatedAlpha alpha;
  auto r = run_scarab("robot check --port " + alpha.bus.device() + kPatientBus, dir);
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  // The emulated servos come with their factory settings (but the return
  // delay, 0 as on the lab's ALPHA), which the robot file changes: each
  // difference is named (5 per servo, 21 servos).
  EXPECT_NE(r.out.find("21 servo(s) configured, 0 problem(s), 105 setting(s) differ from the robot file"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("setting: servo 51 (L1.BC): Operating Mode 3, the robot file 5"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("setting: servo 73 (body.head): Profile Velocity 0, the robot file 200"), std::string::npos)
      << r.out;
  alpha.bus.with([](hw::BusEmulator& e) {
    e.servo(33)->set(hw::xm430::kPresentTemperature, 77);
    return e.servo(62)->faults.drop_replies = -1;
  });
  r = run_scarab("robot check --port " + alpha.bus.device() + kPatientBus, dir);
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_NE(r.out.find("problem: servo 62: no reply"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("servo 33 (L2.FT): temperature 77 degC above 70"), std::string::npos) << r.out;
}

TEST(RobotCommand, PoseDryRunMovesNothing) {
  const auto dir = make_temp_dir();
  EmulatedAlpha alpha;
  const auto r = run_scarab("robot pose --dry-run --port " + alpha.bus.device() + kPatientBus, dir);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("writes to the servos suppressed"), std::string::npos) << r.out;
  alpha.bus.with([](hw::BusEmulator& e) {
    for (const auto& [id, s] : e.servos()) EXPECT_FALSE(s.torque_on()) << int(id);
    return 0;
  });
}

TEST(RobotCommand, BadConfigurationExits2BeforeAnythingMoves) {
  const auto dir = make_temp_dir();
  EmulatedAlpha alpha;
  // ALPHA's robot file with one servo ID changed to another's.
  std::string text = read_file(std::filesystem::path(SCARAB_SOURCE_DIR) / "configs" / "robots" / "alpha.yaml");
  const std::string r2_ft = "FT: {id: 43,";
  ASSERT_NE(text.find(r2_ft), std::string::npos);
  text.replace(text.find(r2_ft), r2_ft.size(), "FT: {id: 11,");
  write_file(dir / "robot.yaml", text);
  auto r = run_scarab("robot pose --port " + alpha.bus.device() + " --robot " + (dir / "robot.yaml").string(), dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(count_lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("robot.yaml: robot.joints.R2.FT.id: 11 is also joints.L3.BC's servo"), std::string::npos) << r.err;
  r = run_scarab("robot pose --port /dev/scarab-no-such-port", dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("/dev/scarab-no-such-port: cannot open serial port"), std::string::npos) << r.err;
  r = run_scarab("robot run --port " + alpha.bus.device(), dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--imu is required"), std::string::npos) << r.err;
  r = run_scarab("robot run --port " + alpha.bus.device() + " --imu tcp:1", dir);
  EXPECT_EQ(r.exit_code, 2);
  r = run_scarab("robot pose --port " + alpha.bus.device() + " --baud 12345", dir);
  EXPECT_EQ(r.exit_code, 2);
  alpha.bus.with([](hw::BusEmulator& e) {
    for (const auto& [id, s] : e.servos()) EXPECT_FALSE(s.torque_on()) << int(id);
    return 0;
  });
}

// `robot imu` on the wall clock: a feed that sends nothing is said so in
// one line, exit 2, after a second; a bad source is refused at once.
TEST(RobotCommand, TheImuCheckRefusesASilentFeedAndABadSource) {
  const auto dir = make_temp_dir();
  const auto silent = run_scarab("robot imu --imu udp:" + std::to_string(free_udp_port()), dir);
  EXPECT_EQ(silent.exit_code, 2) << silent.out << silent.err;
  EXPECT_EQ(silent.err,
            "scarab: imu: the feed sent nothing readable for 1.0 s (0 sample(s) received, 0 unreadable; check --imu and the sender)\n");
  EXPECT_EQ(silent.out.rfind("hold the robot level and still\n", 0), 0u) << silent.out;
  const auto bad = run_scarab("robot imu --imu tcp:5", dir);
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_EQ(std::count(bad.err.begin(), bad.err.end(), '\n'), 1) << bad.err;
  const auto small = run_scarab("robot imu --imu udp:5 --min-tilt 1", dir);  // below the 3 degrees allowed
  EXPECT_EQ(small.exit_code, 2);
  EXPECT_NE(small.err.find("--min-tilt"), std::string::npos) << small.err;
  const auto nan = run_scarab("robot imu --imu udp:5 --timeout nan", dir);  // CLI11's own range lets NaN through
  EXPECT_EQ(nan.exit_code, 2);
  EXPECT_EQ(nan.err, "scarab: --timeout: Value nan is not a finite number in [1, 600] (see scarab --help)\n");
}

TEST(RobotCommand, CtrlCReturnsToThePostureHoldsAndExits0) {
  const auto dir = make_temp_dir();
  EmulatedAlpha alpha;
  const int port = free_udp_port();
  // The IMU: one sample every 10 ms from a thread.
  std::atomic<bool> done{false};
  // The rolling posture's pitch, as ALPHA's mounted sensor reports it.
  const SensorRpy feed = sensor_from_robot_angles_deg({0.0, -70.0}, alpha_robot_description().imu);
  std::thread imu([&] {
    hw::UdpImuSender sender(port);
    while (!done) {
      sender.send({feed.roll_deg, feed.pitch_deg});
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
  });
  // Ctrl-C once the gait has begun (the command says so), however long
  // the machine took to get there.
  const std::string out_file = (dir / "out.txt").string();
  const std::string cmd = scarab_path() + " robot run" + kPatientBus + " --port " + alpha.bus.device() + " --imu udp:" +
                          std::to_string(port) + " >" + out_file + " 2>&1 & pid=$!; until grep -q \"phase:     gait\" " +
                          out_file + "; do sleep 0.05; done; kill -INT $pid; wait $pid";
  const int code = shell("timeout 60 bash -c '" + cmd + "'");
  done = true;
  imu.join();
  const std::string out = read_file(dir / "out.txt");
  EXPECT_EQ(code, 0) << out;
  EXPECT_NE(out.find("robot:     done (stopped by a signal)"), std::string::npos) << out;
  const auto reference = out.find("phase:     pitch reference"), gait = out.find("phase:     gait"),
             back = out.find("phase:     back to the posture");
  ASSERT_NE(back, std::string::npos) << out;
  EXPECT_LT(reference, gait) << out;
  EXPECT_LT(gait, back) << out;
  alpha.bus.with([](hw::BusEmulator& e) {
    EXPECT_TRUE(e.servo(51)->torque_on());  // holding the posture
    return 0;
  });
}

// The test that the hardware path is right: a trial run through `scarab
// robot run` on the emulated bus whose servos are the simulated robot's
// covers at least 90 % of the distance of the same trial run directly, and
// at most 110 %. Both run the one control loop with the same phases (the
// trial's ramp set to the robot file's pose_duration_s, then theta_r over
// 1 s); what differs is the path: servo counts, the IMU over UDP, the bus.
struct HilComparison {
  double direct_m = 0.0, through_robot_m = 0.0;
  std::string out;
};

HilComparison hil_against_direct(experiments::TaskKind task, long seed, double gait_s,
                                 const std::string& robot_file = "") {
  const auto dir = make_temp_dir();
  const RobotDescription robot = robot_file.empty() ? alpha_robot_description() : config::load_robot_file(robot_file);
  const double robot_start_s = robot.safety.pose_duration_s + experiments::kPitchReferenceHoldS;
  experiments::Scenario scenario = experiments::default_scenario();
  experiments::set_task(scenario, task);
  if (!robot_file.empty()) experiments::set_robot_file(scenario, robot_file);
  scenario.seed = seed;
  scenario.trial.time_limit_s = gait_s;
  scenario.trial.settle_time_s = robot.safety.pose_duration_s;
  const bool walking = task == experiments::TaskKind::Walking;
  const experiments::TrialOutcome direct_trial = experiments::run_trial(scenario);
  HilComparison c;
  c.direct_m = walking ? direct_trial.result.body_distance_m : direct_trial.result.ball_distance_m;
  // The comparison needs the whole gait time on both paths.
  if (direct_trial.result.failure != experiments::Failure::Timeout) {
    ADD_FAILURE() << "the direct trial ended before its gait time";
    return c;
  }

  const int imu_port = free_udp_port();
  experiments::HilBridge bridge(scenario, imu_port);
  // The gait's distance, as the trial's: from the gait's first control
  // period to its last (the robot's loop then ramps back for 3 s).
  const long gait_start_step = std::lround(robot_start_s * scenario.controller.control_rate_hz);
  const long gait_end_step = gait_start_step + std::lround(gait_s * scenario.controller.control_rate_hz);
  bridge.keep_positions_after({gait_start_step, gait_end_step});
  const auto r = run_scarab("robot run" + kPatientBus + " --task " + std::string(config::kTaskNames[static_cast<std::size_t>(task)]) +
                                (robot_file.empty() ? "" : " --robot " + robot_file) +
                                " --port " + bridge.device() + " --imu udp:" + std::to_string(imu_port) +
                                " --duration " + std::to_string(gait_s) + " --log " + (dir / "log").string(),
                            dir);
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(read_file(dir / "log" / "result.json").find("\"reason\": \"duration reached\""), std::string::npos);
  const auto start = bridge.positions_at(gait_start_step), end = bridge.positions_at(gait_end_step);
  EXPECT_TRUE(start && end);
  if (!start || !end) return c;
  if (walking) {
    // The torso's travel along its heading as the gait began.
    const double heading = deg_to_rad(start->yaw_deg);
    c.through_robot_m = (end->body.x - start->body.x) * std::cos(heading) + (end->body.y - start->body.y) * std::sin(heading);
  } else {
    c.through_robot_m = std::hypot(end->ball.x - start->ball.x, end->ball.y - start->ball.y);
  }
  c.out = r.out;
  return c;
}

/// The distance through the robot's path within 10 % of the direct one,
/// which must be at least min_direct_m (a trial that went somewhere).
void expect_within_a_tenth(const HilComparison& c, const char* task, double min_direct_m) {
  std::printf("%s: direct %.3f m, through scarab robot run %.3f m (%.0f %%)\n%s", task, c.direct_m, c.through_robot_m,
              100.0 * c.through_robot_m / c.direct_m, c.out.c_str());
  ASSERT_GT(c.direct_m, min_direct_m);
  EXPECT_GE(c.through_robot_m, 0.9 * c.direct_m);
  EXPECT_LE(c.through_robot_m, 1.1 * c.direct_m);
}

// The bridge's IMU is the mounted sensor's getRPY, as the real feed is:
// with the robot placed head down (about -49 degrees) and level sideways,
// the Phidget's mount (-90) reads the head-down pitch as its roll, a
// sensor along the torso as its pitch, positive head down.
TEST(RobotCommand, TheBridgeSendsTheMountedSensorsReading) {
  for (int mount : {-90, 0}) {
    experiments::Scenario scenario = experiments::default_scenario();
    scenario.trial.imu_noise_deg = 0.0;
    scenario.robot.imu.yaw_deg = mount;
    hw::UdpImuSource source(0);
    experiments::HilBridge bridge(scenario, source.bound_port());  // sends the placed robot's first sample
    std::optional<hw::ImuSample> sample;
    for (int k = 0; k < 200 && !sample; ++k) {
      sample = source.poll();
      if (!sample) std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    ASSERT_TRUE(sample) << mount;
    const double head_down = mount == -90 ? -sample->roll_deg : sample->pitch_deg;
    const double sideways = mount == -90 ? sample->pitch_deg : sample->roll_deg;
    EXPECT_GT(head_down, 30.0) << mount;
    EXPECT_LT(std::fabs(sideways), 5.0) << mount;
  }
}

// The simulated robot's sensor along its torso (mount 0), the robot file
// run against it the Phidget's (-90): `robot run` reads the posture's head-down
// pitch as a roll, refuses the gait after the pitch reference's hold, goes
// back to the posture and exits 2 with one line naming the field.
TEST(RobotCommand, ARobotFileWhoseImuMountIsNotTheSensorsStartsNoGait) {
  const auto dir = make_temp_dir();
  experiments::Scenario scenario = experiments::default_scenario();
  scenario.seed = 1003;
  scenario.robot.imu.yaw_deg = 0;  // the emulated robot's sensor, along its torso
  const int imu_port = free_udp_port();
  experiments::HilBridge bridge(scenario, imu_port);
  const auto r = run_scarab("robot run" + kPatientBus + " --port " + bridge.device() + " --imu udp:" +
                                std::to_string(imu_port) + " --duration 1 --log " + (dir / "log").string(),
                            dir);
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  // One line, the last on stderr (a bus retry under load may log before it).
  const std::size_t refused = r.err.find("scarab: robot run refused: the IMU reads a mean roll of ");
  ASSERT_NE(refused, std::string::npos) << r.err;
  EXPECT_EQ(r.err.find('\n', refused), r.err.size() - 1) << r.err;
  EXPECT_NE(r.err.find("robot.imu.mount_yaw_deg (-90) is a quarter turn off the sensor's mount"), std::string::npos) << r.err;
  EXPECT_NE(r.out.find("phase:     back to the posture"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("robot:     REFUSED (the IMU reads a mean roll of "), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("phase:     gait"), std::string::npos) << r.out;
  EXPECT_NE(read_file(dir / "log" / "result.json").find("\"exit_code\": 2"), std::string::npos);
}

// Rolling: seed 1003 (never used to calibrate); the lab's ALPHA loses the
// ball after 2-3 s of gait on every seed, so the comparison ends at 1.5 s.
TEST(RobotCommand, HardwareInTheLoopRollsTheBallAsFarAsTheDirectTrial) {
  expect_within_a_tenth(hil_against_direct(experiments::TaskKind::Rolling, 1003, 1.5), "rolling", 0.1);
}

// Walking: seed 1003; 5 s of gait, before the robot's right turn has taken
// much of its heading (docs/results/walking.md).
TEST(RobotCommand, HardwareInTheLoopWalksAsFarAsTheDirectTrial) {
  expect_within_a_tenth(hil_against_direct(experiments::TaskKind::Walking, 1003, 5.0), "walking", 0.05);
}

// The quadruped (its 12 leg servos from its robot file): seed 1003 rolling
// the ball; it falls sideways after about 1 s of gait, so 0.7 s.
TEST(RobotCommand, HardwareInTheLoopDrivesTheQuadrupedAsTheDirectTrial) {
  expect_within_a_tenth(hil_against_direct(experiments::TaskKind::Rolling, 1003, 0.7,
                                           std::string(SCARAB_SOURCE_DIR) + "/configs/robots/alpha-quadruped.yaml"),
                        "quadruped rolling", 0.03);
}

}  // namespace
}  // namespace scarab::testing
