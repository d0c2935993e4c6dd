// Every safety rule of the hardware loop against the bus emulator, on a
// simulated clock: the emulator answers in the test's own thread
// (hw::EmulatorLink), faults and stop requests happen at set times of that
// clock, and the IMU falls silent for a set number of polls. No test waits
// on the wall clock, so every count is the same on any machine.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <functional>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "config/robot_yaml.hpp"
#include "core/imu.hpp"
#include "config/yaml_io.hpp"
#include "robot/robot_session.hpp"
#include "hw/bus_emulator.hpp"
#include "hw/dynamixel_bus.hpp"
#include "hw/dynamixel_robot.hpp"
#include "support/temp_dir.hpp"
#include "support/alpha_legs.hpp"

namespace scarab::experiments {
namespace {
using namespace scarab::alpha;  // ALPHA's legs by name

using namespace std::chrono_literals;

constexpr double kTickS = 1.0 / 60.0;
/// The session's ramp (pose_duration_s 0.25 s = 15 ticks) and its 1 s
/// pitch-reference hold (60 ticks) come before the gait, which so starts
/// at tick 75 (1.25 s) on a clock that starts at 0.
constexpr int kGaitStartTick = 75;
/// A time half a tick after tick k: events set there never coincide with
/// a tick.
constexpr double between_ticks(int k) { return (k + 0.5) * kTickS; }

/// Simulated time that runs the test's events once it passes their times.
class ScriptedClock final : public SimulatedClock {
 public:
  void at(double time_s, std::function<void()> event) { events_.emplace_back(time_s, std::move(event)); }
  void sleep_until(double deadline_s) override {
    SimulatedClock::sleep_until(deadline_s);
    for (auto& [time_s, event] : events_) {
      if (event && time_s <= now_s()) std::exchange(event, nullptr)();
    }
  }

 private:
  std::vector<std::pair<double, std::function<void()>>> events_;
};

std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  for (char c : line) {
    if (c == ',') {
      cells.push_back(cell);
      cell.clear();
    } else if (c != '\n' && c != '\r') {
      cell += c;
    }
  }
  cells.push_back(cell);
  return cells;
}

/// An IMU that gives the rolling posture's pitch (or `sample`, if set) as
/// a sensor at `mount` reports it, and is silent for the polls
/// [silent_from, silent_until).
class ScriptedImu final : public hw::ImuSource {
 public:
  long silent_from = -1, silent_until = -1;
  ImuMount mount;
  std::optional<hw::ImuSample> sample;
  std::optional<hw::ImuSample> poll() override {
    const long n = polls_++;
    if (n >= silent_from && n < silent_until) return std::nullopt;
    if (sample) return sample;
    const SensorRpy s = sensor_from_robot_angles_deg({0.0, -70.0}, mount);
    return hw::ImuSample{s.roll_deg, s.pitch_deg};
  }

 private:
  long polls_ = 0;
};

struct Rig {
  hw::BusEmulator emulator;
  ScriptedClock clock;
  hw::EmulatorLink link{emulator, clock};
  RobotDescription robot = alpha_robot_description();
  hw::DynamixelBus bus;
  ScriptedImu imu;
  std::unique_ptr<hw::DynamixelRobot> plant;
  RobotRunOptions options;
  std::atomic<int> stop{0};

  explicit Rig(bool dry_run = false) : bus(link, hw::BusOptions{5ms, 1, {}}, clock) {
    emulator.record(true);
    // Each joint a little off the middle of its limits, as laid down.
    for (std::size_t k = 0; k < robot.leg_joint_count(); ++k) {
      const ServoJoint& j = robot.leg_servos[k];
      emulator.add_servo(static_cast<std::uint8_t>(j.id), servo_angle_rad(j, 0.4 * j.min_rad + 0.6 * j.max_rad));
    }
    for (const HeldJoint& b : robot.body) emulator.add_servo(static_cast<std::uint8_t>(b.servo.id), 0.0);
    robot.safety.pose_duration_s = 15 * kTickS;  // short ramps keep the tests quick
    imu.mount = robot.imu;
    plant = std::make_unique<hw::DynamixelRobot>(bus, robot, &imu, dry_run, clock);
    options.robot = robot;
    options.duration_s = 0.5;
  }

  RobotRunReport run() { return run_robot(*plant, bus, options, stop, clock); }

  template <class Fn>
  auto on_emulator(Fn&& fn) {
    return fn(emulator);
  }
  /// Runs fn on the emulator at `time_s` of the session's clock.
  void at(double time_s, std::function<void(hw::BusEmulator&)> fn) {
    clock.at(time_s, [this, fn] { fn(emulator); });
  }
};

// The feed is the sensor's getRPY; the plant hands the controller the
// robot's roll and pitch, mapped by the robot file's mount with the map the
// simulated IMU uses (core/imu.hpp).
TEST(RobotSession, ThePlantMapsTheImuFeedByTheRobotFilesMount) {
  Rig rig;
  rig.imu.sample = hw::ImuSample{3.0, 7.0};  // the sensor's roll 3, pitch 7
  ASSERT_EQ(rig.robot.imu.yaw_deg, -90);     // the Phidget's, its x axis to the robot's right
  PlantReading r = rig.plant->read();
  EXPECT_EQ(r.imu.roll_deg, 7.0);  // the robot's roll: the sensor's pitch
  EXPECT_EQ(r.imu.pitch_deg, 3.0);  // its pitch, head up: the sensor's roll
  RobotDescription along = rig.robot;
  along.imu.yaw_deg = 0;  // along the torso: its pitch is positive head down, ours head up
  hw::DynamixelRobot plant(rig.bus, along, &rig.imu, false, rig.clock);
  r = plant.read();
  EXPECT_EQ(r.imu.roll_deg, 3.0);
  EXPECT_EQ(r.imu.pitch_deg, -7.0);
}

TEST(RobotSession, GoalsNeverLeaveTheLimitsAndNeverJump) {
  // Record every goal a servo receives.
  std::map<std::uint8_t, std::vector<double>> goals;
  Rig rig;
  rig.on_emulator([&](hw::BusEmulator& e) {
    e.on_goal([&](hw::EmulatedServo& s) {
      s.set(hw::xm430::kPresentPosition, s.get(hw::xm430::kGoalPosition));
      goals[s.id].push_back(static_cast<double>(static_cast<std::int32_t>(s.get(hw::xm430::kGoalPosition))));
    });
    return 0;
  });
  // A controller that would slam the joints: huge amplitudes.
  rig.options.controller.motor.overall_amplitude_rad = 1.5;
  rig.options.robot.safety.max_step_rad = 0.05;
  rig.options.duration_s = 1.0;
  const RobotRunReport report = rig.run();
  EXPECT_EQ(report.exit_code, kExitOk) << report.reason;
  EXPECT_GT(report.rate_limited_steps, 0);
  const double max_step_counts = rig.options.robot.safety.max_step_rad * hw::xm430::kCountsPerRad + 1.0;
  for (std::size_t k = 0; k < kJointCount; ++k) {
    const ServoJoint& j = rig.robot.leg_servos[k];
    const auto& g = rig.on_emulator([&](hw::BusEmulator&) { return goals[static_cast<std::uint8_t>(j.id)]; });
    ASSERT_GT(g.size(), 60u);
    for (std::size_t n = 0; n < g.size(); ++n) {
      const double rad = hw::joint_rad_of_count(j, static_cast<std::int32_t>(g[n]));
      EXPECT_GE(rad, j.min_rad - 1e-3) << j.id;
      EXPECT_LE(rad, j.max_rad + 1e-3) << j.id;
      if (n > 0) {
        EXPECT_LE(std::fabs(g[n] - g[n - 1]), max_step_counts) << j.id;
      }
    }
  }
}

TEST(RobotSession, TorqueOnlyAfterPositionsAndTheFirstGoalsStartThere) {
  std::map<std::uint8_t, std::int32_t> start, first_goal;
  Rig rig;
  rig.options.task = RobotTask::Pose;
  rig.on_emulator([&](hw::BusEmulator& e) {
    for (const auto& [id, s] : e.servos()) start[id] = static_cast<std::int32_t>(s.get(hw::xm430::kPresentPosition));
    e.on_goal([&](hw::EmulatedServo& s) {
      if (!first_goal.count(s.id)) first_goal[s.id] = static_cast<std::int32_t>(s.get(hw::xm430::kGoalPosition));
      s.set(hw::xm430::kPresentPosition, s.get(hw::xm430::kGoalPosition));
    });
    return 0;
  });
  EXPECT_EQ(rig.run().exit_code, kExitOk);
  const auto journal = rig.on_emulator([](hw::BusEmulator& e) { return e.journal(); });
  std::size_t first_position_read = journal.size(), first_torque_on = journal.size();
  for (std::size_t k = 0; k < journal.size(); ++k) {
    const auto& j = journal[k];
    if (j.address == hw::xm430::kPresentPosition.address && first_position_read == journal.size()) first_position_read = k;
    if (j.address == hw::xm430::kTorqueEnable.address && first_torque_on == journal.size() &&
        j.instruction == static_cast<std::uint8_t>(hw::protocol2::Instruction::Write)) {
      first_torque_on = k;
    }
  }
  ASSERT_LT(first_torque_on, journal.size());
  EXPECT_LT(first_position_read, first_torque_on);
  // Goal Position holds the present positions before any torque comes on:
  // a servo drives to its register's goal the moment it is torqued.
  std::size_t first_goal_write = journal.size();
  for (std::size_t k = 0; k < journal.size() && first_goal_write == journal.size(); ++k) {
    if (journal[k].address == hw::xm430::kGoalPosition.address) first_goal_write = k;
  }
  EXPECT_LT(first_position_read, first_goal_write);
  EXPECT_LT(first_goal_write, first_torque_on);
  // The first goal of every leg servo is within one ramp step of its start.
  const double ramp_steps = rig.robot.safety.pose_duration_s * 60.0;
  for (std::size_t k = 0; k < rig.robot.leg_joint_count(); ++k) {
    const ServoJoint& j = rig.robot.leg_servos[k];
    const auto id = static_cast<std::uint8_t>(j.id);
    EXPECT_LE(std::abs(first_goal.at(id) - start.at(id)), 2048.0 / ramp_steps + 2) << int(id);
  }
  // And the servos end in the rolling posture.
  const JointArray posture = BallRollingController(rig.options.controller, leg_layout(rig.robot)).posture();
  rig.on_emulator([&](hw::BusEmulator& e) {
    for (std::size_t k = 0; k < kJointCount; ++k) {
      const ServoJoint& j = rig.robot.leg_servos[k];
      const auto count = static_cast<std::int32_t>(e.servo(static_cast<std::uint8_t>(j.id))->get(hw::xm430::kPresentPosition));
      EXPECT_NEAR(hw::joint_rad_of_count(j, count), posture[k], 2e-3) << j.id;
    }
    return 0;
  });
}

// The first Goal Position each servo holds when torqued is its present
// position, read before; a torque write that fails on the way turns every
// servo off again (none left torqued with no loop holding it), exit 3.
TEST(RobotSession, TorqueComesOnAtThePresentPositionsOrNotAtAll) {
  {
    Rig rig;
    rig.options.task = RobotTask::Pose;
    std::map<std::uint8_t, std::uint32_t> start, goal_at_torque_on;
    rig.on_emulator([&](hw::BusEmulator& e) {
      for (const auto& [id, s] : e.servos()) start[id] = s.get(hw::xm430::kPresentPosition);
      e.on_sync_write([&] {
        if (!goal_at_torque_on.empty()) return;
        for (const auto& [id, s] : e.servos()) goal_at_torque_on[id] = s.get(hw::xm430::kGoalPosition);
      });
      return 0;
    });
    EXPECT_EQ(rig.run().exit_code, kExitOk);
    ASSERT_FALSE(goal_at_torque_on.empty());
    for (const auto& [id, count] : start) EXPECT_EQ(goal_at_torque_on.at(id), count) << int(id);
  }
  {
    Rig rig;
    rig.options.task = RobotTask::Pose;
    rig.on_emulator([&](hw::BusEmulator& e) {
      // After the goals' write, servo 62 (R1.CF) stops answering: the
      // torque writes to the servos before it went through.
      e.on_sync_write([&e] { e.servo(62)->faults.drop_replies = -1; });
      return 0;
    });
    const RobotRunReport report = rig.run();
    EXPECT_EQ(report.exit_code, kExitHardwareFault);
    EXPECT_EQ(report.reason.rfind("servo 62", 0), 0u) << report.reason;
    rig.on_emulator([](hw::BusEmulator& e) {
      for (const auto& [id, s] : e.servos()) EXPECT_FALSE(s.torque_on()) << int(id);
      return 0;
    });
  }
}

// Ctrl-C while the servos are checked and set (seconds on a slow bus): the
// run ends there, torque never on, no goal written, exit 0.
TEST(RobotSession, AStopRequestBeforeTorqueOnMovesNothing) {
  Rig rig;
  rig.stop = 1;
  const RobotRunReport report = rig.run();
  EXPECT_EQ(report.exit_code, kExitOk);
  EXPECT_EQ(report.reason, "stopped by a signal before torque on: nothing moved");
  EXPECT_EQ(report.gait_steps, 0);
  const auto journal = rig.on_emulator([](hw::BusEmulator& e) { return e.journal(); });
  for (const auto& j : journal) {
    EXPECT_NE(j.address, hw::xm430::kTorqueEnable.address);
    EXPECT_NE(j.address, hw::xm430::kGoalPosition.address);
  }
}

TEST(RobotSession, TheServosAreSetAsTheRobotFileSaysAndReadBackBeforeTorqueOn) {
  Rig rig;
  rig.options.task = RobotTask::Pose;
  // Servos at the factory's Return Delay Time, 250 (500 us; e-Manual), so
  // that every one of the six settings differs from the robot file's.
  for (const auto& [id, servo] : rig.emulator.servos()) rig.emulator.servo(id)->set(hw::xm430::kReturnDelayTime, 250);
  ASSERT_EQ(rig.run().exit_code, kExitOk);
  const auto& journal = rig.emulator.journal();
  const auto first_torque_write = std::find_if(journal.begin(), journal.end(), [](const hw::BusEmulator::Logged& j) {
    return j.address == hw::xm430::kTorqueEnable.address &&
           j.instruction == static_cast<std::uint8_t>(hw::protocol2::Instruction::Write);
  });
  ASSERT_NE(first_torque_write, journal.end());
  // Before it, for every servo: the writes in the order of the e-Manual's
  // caveat (the mode first: changing it resets the profile), then a read
  // of each.
  const std::uint16_t order[] = {hw::xm430::kOperatingMode.address,      hw::xm430::kReturnDelayTime.address,
                                 hw::xm430::kMinPositionLimit.address,   hw::xm430::kMaxPositionLimit.address,
                                 hw::xm430::kProfileAcceleration.address, hw::xm430::kProfileVelocity.address};
  for (const auto& [id, servo] : rig.emulator.servos()) {
    std::vector<std::uint16_t> written, read;
    for (auto it = journal.begin(); it != first_torque_write; ++it) {
      if (it->id != id) continue;
      if (it->instruction == static_cast<std::uint8_t>(hw::protocol2::Instruction::Write)) written.push_back(it->address);
      if (it->instruction == static_cast<std::uint8_t>(hw::protocol2::Instruction::Read)) read.push_back(it->address);
    }
    EXPECT_EQ(written, std::vector<std::uint16_t>(std::begin(order), std::end(order))) << int(id);
    for (std::uint16_t address : order) {
      EXPECT_NE(std::find(read.begin(), read.end(), address), read.end()) << int(id) << " " << address;
    }
    EXPECT_EQ(servo.get(hw::xm430::kOperatingMode), 5u);
    EXPECT_EQ(servo.get(hw::xm430::kProfileVelocity), 200u);
    EXPECT_EQ(servo.get(hw::xm430::kProfileAcceleration), 50u);
    EXPECT_EQ(servo.get(hw::xm430::kReturnDelayTime), 0u);
  }
  // The limits in counts: L1.CF's -1.8078 .. -0.5494 rad are 2048 + rad
  // 4096 / (2 pi), rounded: 2048 - 1178.51 = 869 .. 2048 - 358.15 = 1690.
  const hw::EmulatedServo& l1_cf = rig.emulator.servos().at(52);
  EXPECT_EQ(l1_cf.get(hw::xm430::kMinPositionLimit), 869u);
  EXPECT_EQ(l1_cf.get(hw::xm430::kMaxPositionLimit), 1690u);
}

TEST(RobotSession, AServoThatRefusesItsSettingsMovesNothing) {
  // A servo left with torque on whose EEPROM settings differ cannot take
  // them (EEPROM is locked): the session stops with exit 3 before any
  // torque is switched on, saying so.
  Rig rig;
  rig.emulator.servo(33)->set(hw::xm430::kTorqueEnable, 1);
  const RobotRunReport report = rig.run();
  EXPECT_EQ(report.exit_code, kExitHardwareFault);
  EXPECT_NE(report.reason.find("servo 33 (L2.FT): Operating Mode differs from the robot file and its torque is on"),
            std::string::npos)
      << report.reason;
  for (const auto& j : rig.emulator.journal()) {
    if (j.address == hw::xm430::kTorqueEnable.address &&
        j.instruction == static_cast<std::uint8_t>(hw::protocol2::Instruction::Write)) {
      ADD_FAILURE() << "torque written on servo " << int(j.id);
    }
  }
}

TEST(RobotSession, ServosThatHoldTheirSettingsAreNotWrittenAgainEvenWithTorqueOn) {
  // As after `scarab robot pose`: every servo set as the robot file says
  // and holding its posture. `scarab robot run` then writes no setting
  // (EEPROM would refuse it, and wears) and runs.
  Rig rig;
  rig.options.task = RobotTask::Pose;
  ASSERT_EQ(rig.run().exit_code, kExitOk);
  rig.emulator.clear_journal();
  rig.options.task = RobotTask::Run;
  EXPECT_EQ(rig.run().exit_code, kExitOk);
  for (const auto& j : rig.emulator.journal()) {
    if (j.instruction != static_cast<std::uint8_t>(hw::protocol2::Instruction::Write)) continue;
    for (const hw::xm430::Entry* e : {&hw::xm430::kOperatingMode, &hw::xm430::kReturnDelayTime,
                                      &hw::xm430::kMinPositionLimit, &hw::xm430::kMaxPositionLimit,
                                      &hw::xm430::kProfileAcceleration, &hw::xm430::kProfileVelocity}) {
      EXPECT_NE(j.address, e->address) << "servo " << int(j.id) << ": " << e->name << " written again";
    }
  }
}

TEST(RobotSession, AServoHardwareErrorStopsHoldsTurnsThatServoOffAndExits3) {
  Rig rig;
  rig.options.duration_s = 3.0;
  // Raised between gait ticks 40 and 41; the alert bit of the next tick's
  // position reply calls the health check at once, not after step 60 (the
  // health check every 30th step): at 600 steps it would be 10 s of gait
  // with that joint limp.
  rig.options.robot.safety.health_every_steps = 600;
  rig.at(between_ticks(kGaitStartTick + 40),
         [](hw::BusEmulator& e) { e.servo(52)->raise_hardware_error(hw::xm430::kOverloadError); });
  const RobotRunReport report = rig.run();
  EXPECT_EQ(report.exit_code, kExitHardwareFault);
  EXPECT_NE(report.reason.find("servo 52 (L1.CF): hardware error (overload)"), std::string::npos) << report.reason;
  EXPECT_EQ(report.gait_steps, 42);
  rig.on_emulator([](hw::BusEmulator& e) {
    EXPECT_FALSE(e.servo(52)->torque_on());
    EXPECT_TRUE(e.servo(51)->torque_on());  // the others hold the posture
    return 0;
  });
}

TEST(RobotSession, OverheatingAndBadVoltageStopTheGait) {
  for (int fault = 0; fault < 2; ++fault) {
    Rig rig;
    rig.options.duration_s = 3.0;
    rig.at(between_ticks(kGaitStartTick + 40), [fault](hw::BusEmulator& e) {
      if (fault == 0) e.servo(23)->set(hw::xm430::kPresentTemperature, 75);
      if (fault == 1) e.servo(71)->set(hw::xm430::kPresentInputVoltage, 92);
    });
    const RobotRunReport report = rig.run();
    EXPECT_EQ(report.exit_code, kExitHardwareFault);
    EXPECT_EQ(report.gait_steps, 60);
    EXPECT_NE(report.reason.find(fault == 0 ? "servo 23 (R3.FT): temperature 75 degC above 70"
                                            : "servo 71 (body.longitudinal): input voltage 9.2 V"),
              std::string::npos)
        << report.reason;
    rig.on_emulator([](hw::BusEmulator& e) {
      EXPECT_TRUE(e.servo(23)->torque_on());  // no servo error: all hold
      return 0;
    });
  }
}

TEST(RobotSession, ASilentImuHoldsThePostureThenExits3) {
  // The IMU is polled once a tick. The limits are set half a tick off a
  // tick boundary so that the counts below are exact: the posture is held
  // once the last sample is more than 6.5 ticks old, the run ends once it
  // is more than 60.5 ticks old.
  constexpr long kSilentFrom = kGaitStartTick + 75;  // poll 150, gait step 76
  {
    Rig rig;  // silent for 18 polls (0.3 s): held for 12 of them, then the gait goes on
    rig.options.robot.safety.imu_silence_s = 6.5 * kTickS;
    rig.options.duration_s = 3.0;
    rig.imu.silent_from = kSilentFrom;
    rig.imu.silent_until = kSilentFrom + 18;
    const RobotRunReport report = rig.run();
    EXPECT_EQ(report.exit_code, kExitOk) << report.reason;
    EXPECT_EQ(report.imu_hold_steps, 18 - 6);
    EXPECT_EQ(report.gait_steps, 180);
    EXPECT_FALSE(report.imu_lost);
  }
  {
    Rig rig;  // silent for good: exit 3 once the last sample is older than imu_lost_s
    rig.options.robot.safety.imu_silence_s = 6.5 * kTickS;
    rig.options.robot.safety.imu_lost_s = 60.5 * kTickS;
    rig.options.duration_s = 5.0;
    rig.imu.silent_from = kSilentFrom;
    rig.imu.silent_until = 1L << 40;
    const auto dir = testing::make_temp_dir();
    rig.options.log_dir = dir.string();
    const RobotRunReport report = rig.run();
    EXPECT_EQ(report.exit_code, kExitHardwareFault);
    // The log's record says so as a simulated trial's would.
    const auto record = nlohmann::json::parse(testing::read_file(dir / "result.json"));
    EXPECT_EQ(record["failure"], "imu_lost");
    EXPECT_EQ(record["ended_by"], "imu_lost");
    EXPECT_NE(report.reason.find("IMU silent"), std::string::npos) << report.reason;
    // 75 gait steps before the silence, 60 in it (54 of them held).
    EXPECT_EQ(report.gait_steps, 75 + 60);
    EXPECT_EQ(report.imu_hold_steps, 60 - 6);
    EXPECT_TRUE(report.imu_lost);
  }
}

TEST(RobotSession, ThePhasesAreToldInTheLoopsOrder) {
  Rig rig;
  std::vector<std::string> told;
  rig.options.on_phase = [&](std::string_view phase) { told.emplace_back(phase); };
  ASSERT_EQ(rig.run().exit_code, kExitOk);
  EXPECT_EQ(told, (std::vector<std::string>{"to the posture", "pitch reference",
                                            "gait (a stop request: back to the posture and hold)",
                                            "back to the posture"}));
}

/// Whether every leg servo's last goal is the rolling posture's.
bool goals_are_the_posture(Rig& rig) {
  const JointArray posture = rolling_posture(rig.options.controller, leg_layout(rig.robot));
  return rig.on_emulator([&](hw::BusEmulator& e) {
    for (std::size_t k = 0; k < kJointCount; ++k) {
      const ServoJoint& j = rig.robot.leg_servos[k];
      if (e.servo(static_cast<std::uint8_t>(j.id))->get(hw::xm430::kGoalPosition) !=
          static_cast<std::uint32_t>(hw::goal_count(j, posture[k]))) {
        return false;
      }
    }
    return true;
  });
}

// A leg servo that stops answering in the gait: exit 3, and the others
// ramp back to the posture and hold it (the way back writes by SYNC_WRITE,
// which needs no reply; the silent servo's joint keeps its last angle),
// instead of stopping mid-stride with a leg in the air.
TEST(RobotSession, AServoThatStopsAnsweringLeavesTheOthersHoldingThePosture) {
  Rig rig;
  rig.options.duration_s = 3.0;
  rig.at(between_ticks(kGaitStartTick + 20), [](hw::BusEmulator& e) { e.servo(43)->faults.drop_replies = -1; });
  const RobotRunReport report = rig.run();
  EXPECT_EQ(report.exit_code, kExitHardwareFault);
  EXPECT_EQ(report.reason.rfind("servo 43 (R2.FT): no reply", 0), 0u) << report.reason;
  EXPECT_LT(report.gait_steps, 30);
  EXPECT_TRUE(goals_are_the_posture(rig));  // the silent servo's too: its goal was written, unanswered
  rig.on_emulator([](hw::BusEmulator& e) {
    EXPECT_TRUE(e.servo(51)->torque_on());
    return 0;
  });
}

// A robot file whose IMU mount is not the sensor's: a sensor turned a
// quarter reads the posture's 70 degrees head down as a roll, so the gait is
// refused after the pitch reference's hold, the robot goes back to its
// posture and holds it, and the run exits 2 naming the field to check.
TEST(RobotSession, ARollBeyondTheLevelLimitInThePostureRefusesTheGaitAndExits2) {
  for (const int sensor_mount : {0, 180}) {
    Rig rig;
    ASSERT_EQ(rig.robot.imu.yaw_deg, -90);
    rig.imu.mount.yaw_deg = sensor_mount;  // the sensor sits otherwise than the file says
    const auto dir = testing::make_temp_dir();
    rig.options.log_dir = dir.string();
    std::vector<std::string> told;
    rig.options.on_phase = [&](std::string_view phase) { told.emplace_back(phase); };
    const RobotRunReport report = rig.run();
    EXPECT_EQ(report.exit_code, kExitBadInput) << sensor_mount;
    EXPECT_EQ(report.gait_steps, 0);
    EXPECT_FALSE(report.imu_lost);
    EXPECT_NE(report.reason.find("mean roll of "), std::string::npos) << report.reason;
    EXPECT_NE(report.reason.find("robot.imu.mount_yaw_deg (-90)"), std::string::npos) << report.reason;
    EXPECT_NE(report.reason.find("scarab robot imu"), std::string::npos) << report.reason;
    EXPECT_EQ(told, (std::vector<std::string>{"to the posture", "pitch reference", "back to the posture"}));
    EXPECT_TRUE(goals_are_the_posture(rig));
    rig.on_emulator([](hw::BusEmulator& e) {
      EXPECT_TRUE(e.servo(51)->torque_on());  // holding the posture, not limp
      return 0;
    });
    const auto record = nlohmann::json::parse(testing::read_file(dir / "result.json"));
    EXPECT_EQ(record["failure_detail"], report.reason);
    EXPECT_EQ(record["hardware"]["exit_code"], kExitBadInput);
  }
}

// A sensor mounted half a turn off the file's reads the head-down posture as
// head up: refused as a roll is, its reason naming the half turn. A robot
// placed head up beyond the level limit at the file's own mount likewise; a
// level posture reads level at any mount, so the half turn passes there
// (only `scarab robot imu` tells it).
TEST(RobotSession, AHeadDownPostureReadHeadUpRefusesTheGaitAndExits2) {
  {
    Rig rig;
    rig.imu.mount.yaw_deg = 90;  // half a turn off the file's -90
    const RobotRunReport report = rig.run();
    EXPECT_EQ(report.exit_code, kExitBadInput);
    EXPECT_EQ(report.gait_steps, 0);
    EXPECT_EQ(report.reason.rfind("the IMU reads a mean pitch of +70.0 deg (head up) in the posture", 0), 0u)
        << report.reason;
    EXPECT_NE(report.reason.find("robot.imu.mount_yaw_deg (-90) is a half turn off"), std::string::npos)
        << report.reason;
    EXPECT_TRUE(goals_are_the_posture(rig));
  }
  for (const double pitch : {15.0, 25.0}) {
    Rig rig;
    const SensorRpy s = sensor_from_robot_angles_deg({0.0, pitch}, rig.robot.imu);
    rig.imu.sample = hw::ImuSample{s.roll_deg, s.pitch_deg};
    const RobotRunReport report = rig.run();
    EXPECT_EQ(report.exit_code, pitch <= kLevelLimitDeg ? kExitOk : kExitBadInput) << pitch << ": " << report.reason;
  }
  {
    Rig rig;
    ImuMount half_turn = rig.robot.imu;
    half_turn.yaw_deg = 90;
    const SensorRpy s = sensor_from_robot_angles_deg({0.0, 0.0}, half_turn);
    rig.imu.sample = hw::ImuSample{s.roll_deg, s.pitch_deg};
    EXPECT_EQ(rig.run().exit_code, kExitOk);
  }
}

// After a refused gait, on the way back to the posture: a servo that stops
// answering is a hardware fault (exit 3) whose reason comes first, the
// refusal after it; a second stop request turns torque off and keeps the
// refusal as the reason (exit 2).
TEST(RobotSession, WhatHappensOnTheWayBackAfterARefusalIsToldWithTheRefusal) {
  {
    Rig rig;
    rig.imu.mount.yaw_deg = 0;  // a quarter turn off the file's -90
    rig.at(between_ticks(kGaitStartTick + 5), [](hw::BusEmulator& e) { e.servo(43)->faults.drop_replies = -1; });
    const RobotRunReport report = rig.run();
    EXPECT_EQ(report.exit_code, kExitHardwareFault);
    EXPECT_EQ(report.reason.rfind("servo 43 (R2.FT): no reply", 0), 0u) << report.reason;  // the fault first
    EXPECT_NE(report.reason.find("(on the way back: the IMU reads a mean roll of "), std::string::npos) << report.reason;
    EXPECT_EQ(report.gait_steps, 0);
  }
  {
    Rig rig;
    rig.imu.mount.yaw_deg = 0;
    rig.clock.at(between_ticks(kGaitStartTick + 5), [&] { rig.stop = 2; });
    const RobotRunReport report = rig.run();
    EXPECT_EQ(report.exit_code, kExitBadInput);
    EXPECT_EQ(report.reason.rfind("the IMU reads a mean roll of ", 0), 0u) << report.reason;
    EXPECT_NE(report.reason.find("; then a second stop request: torque off"), std::string::npos) << report.reason;
    rig.on_emulator([](hw::BusEmulator& e) {
      for (const auto& [id, s] : e.servos()) EXPECT_FALSE(s.torque_on()) << int(id);
      return 0;
    });
  }
}

// The limit is the roll itself, at the file's own mount: a robot tilted 25
// degrees in its posture starts no gait, one tilted 15 walks on.
TEST(RobotSession, TheGaitStartsWithinTheLevelLimitOfRoll) {
  for (const double roll : {15.0, -15.0, 25.0, -25.0}) {
    Rig rig;
    const SensorRpy s = sensor_from_robot_angles_deg({roll, -45.0}, rig.robot.imu);
    rig.imu.sample = hw::ImuSample{s.roll_deg, s.pitch_deg};
    const RobotRunReport report = rig.run();
    const bool within = std::fabs(roll) <= kLevelLimitDeg;
    EXPECT_EQ(report.exit_code, within ? kExitOk : kExitBadInput) << roll << ": " << report.reason;
    EXPECT_EQ(report.gait_steps, within ? 30 : 0) << roll;
  }
}

TEST(RobotSession, APoseEndsInThePostureEvenWhenStoppedOnTheWay) {
  {
    Rig rig;
    rig.options.task = RobotTask::Pose;
    const RobotRunReport report = rig.run();
    EXPECT_EQ(report.exit_code, kExitOk);
    EXPECT_EQ(report.reason, "in the rolling posture");
    EXPECT_EQ(report.gait_steps, 0);
    EXPECT_TRUE(goals_are_the_posture(rig));
  }
  {
    Rig rig;  // a first stop request in the middle of the 15-tick ramp
    rig.options.task = RobotTask::Pose;
    rig.clock.at(between_ticks(6), [&] { rig.stop = 1; });
    const RobotRunReport report = rig.run();
    EXPECT_EQ(report.exit_code, kExitOk);
    EXPECT_EQ(report.reason, "stopped by a signal");
    EXPECT_TRUE(goals_are_the_posture(rig));
    rig.on_emulator([](hw::BusEmulator& e) {
      EXPECT_TRUE(e.servo(51)->torque_on());  // holding
      return 0;
    });
  }
}

TEST(RobotSession, OneStopRequestReturnsToThePostureASecondTurnsTorqueOff) {
  {
    Rig rig;
    rig.options.duration_s = 0.0;  // until stopped
    rig.clock.at(between_ticks(kGaitStartTick + 45), [&] { rig.stop = 1; });
    const RobotRunReport report = rig.run();
    EXPECT_EQ(report.exit_code, kExitOk);
    EXPECT_EQ(report.reason, "stopped by a signal");
    EXPECT_EQ(report.gait_steps, 47);  // arrives while step 46 waits for its tick; step 47 sees it
    rig.on_emulator([](hw::BusEmulator& e) {
      EXPECT_TRUE(e.servo(51)->torque_on());  // holding
      return 0;
    });
  }
  {
    Rig rig;
    rig.options.duration_s = 0.0;
    rig.clock.at(between_ticks(kGaitStartTick + 45), [&] { rig.stop = 2; });
    const RobotRunReport report = rig.run();
    EXPECT_EQ(report.exit_code, kExitOk);
    EXPECT_NE(report.reason.find("torque off"), std::string::npos);
    EXPECT_EQ(report.gait_steps, 47);  // arrives while step 46 waits for its tick; step 47 sees it
    rig.on_emulator([](hw::BusEmulator& e) {
      for (const auto& [id, s] : e.servos()) EXPECT_FALSE(s.torque_on()) << int(id);
      return 0;
    });
  }
}

bool torque_ever_enabled(Rig& rig) {
  return rig.on_emulator([](hw::BusEmulator& e) {
    for (const auto& j : e.journal()) {
      if (j.address == hw::xm430::kTorqueEnable.address &&
          j.instruction == static_cast<std::uint8_t>(hw::protocol2::Instruction::Write)) {
        return true;
      }
    }
    return false;
  });
}

// A servo that answers PING but not every instruction (Status Return Level
// 1 or 0, a common tweak for speed) would time out on the first setting
// written, its cause hidden: refused at the start, nothing moved, exit 2.
TEST(RobotSession, AServoThatDoesNotAnswerEveryInstructionIsRefusedAtTheStart) {
  for (const std::uint32_t level : {1u, 0u}) {
    Rig rig;
    rig.on_emulator([level](hw::BusEmulator& e) {
      e.servo(33)->set(hw::xm430::kStatusReturnLevel, level);
      return 0;
    });
    const RobotRunReport report = rig.run();
    EXPECT_EQ(report.exit_code, kExitBadInput) << level;
    EXPECT_NE(report.reason.find("servo 33 (L2.FT): Status Return Level " + std::to_string(level)), std::string::npos)
        << report.reason;
    EXPECT_FALSE(torque_ever_enabled(rig));
  }
}

TEST(RobotSession, AMissingServoOrAJointFarOutsideItsLimitsMovesNothing) {
  {
    Rig rig;
    rig.on_emulator([](hw::BusEmulator& e) { return e.servo(43)->faults.drop_replies = -1; });
    const RobotRunReport report = rig.run();
    EXPECT_EQ(report.exit_code, kExitBadInput);  // a device that does not answer at the start
    EXPECT_NE(report.reason.find("43 do not answer"), std::string::npos) << report.reason;
    EXPECT_FALSE(torque_ever_enabled(rig));
  }
  {
    Rig rig;
    rig.on_emulator([](hw::BusEmulator& e) {
      e.servo(12)->set(hw::xm430::kPresentPosition, 2048 + 1000);  // L3.CF at +1.5 rad
      return 0;
    });
    const RobotRunReport report = rig.run();
    EXPECT_EQ(report.exit_code, kExitHardwareFault);
    EXPECT_NE(report.reason.find("servo 12 (L3.CF)"), std::string::npos) << report.reason;
    EXPECT_FALSE(torque_ever_enabled(rig));
  }
}

TEST(RobotSession, DryRunWritesNothingAndLogsTheTrialSchema) {
  Rig rig(/*dry_run=*/true);
  const auto dir = testing::make_temp_dir();
  rig.options.log_dir = dir.string();
  const RobotRunReport report = rig.run();
  EXPECT_EQ(report.exit_code, kExitOk) << report.reason;
  EXPECT_GT(rig.plant->writes_suppressed(), 60);
  rig.on_emulator([](hw::BusEmulator& e) {
    for (const auto& j : e.journal()) {
      EXPECT_NE(j.instruction, static_cast<std::uint8_t>(hw::protocol2::Instruction::Write));
      EXPECT_NE(j.instruction, static_cast<std::uint8_t>(hw::protocol2::Instruction::SyncWrite));
    }
    return 0;
  });
  const std::string csv = testing::read_file(dir / "timeseries.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')).rfind("time_s,ball_x", 0), 0u);
  // The log's roll and pitch are the robot's, as the controller saw them:
  // the feed (the scripted IMU at the robot's mount) mapped back.
  const std::vector<std::string> header = split_csv_line(csv.substr(0, csv.find('\n')));
  const std::string last_row = csv.substr(csv.rfind('\n', csv.size() - 2) + 1);
  const std::vector<std::string> last = split_csv_line(last_row);
  const auto column = [&](const std::string& name) {
    return std::stod(last.at(std::find(header.begin(), header.end(), name) - header.begin()));
  };
  EXPECT_EQ(column("roll_deg"), 0.0);
  EXPECT_EQ(column("pitch_deg"), -70.0);
  const std::string json = testing::read_file(dir / "result.json");
  EXPECT_NE(json.find("\"plant\": \"dynamixel\""), std::string::npos);
  EXPECT_NE(testing::read_file(dir / "config.yaml").find("robot:"), std::string::npos);
}

TEST(RobotSession, TheLogNamesTheTaskItRanSoThatItReplays) {
  Rig rig(/*dry_run=*/true);
  const auto dir = testing::make_temp_dir();
  Scenario walking = default_scenario();
  set_task(walking, TaskKind::Walking);
  rig.options.controller = walking.controller;
  rig.options.scenario_task = TaskKind::Walking;
  rig.options.robot.safety.pose_duration_s = 2.0;  // the robot file's least, so that the log loads
  rig.options.log_dir = dir.string();
  ASSERT_EQ(rig.run().exit_code, kExitOk);
  const auto record = nlohmann::json::parse(testing::read_file(dir / "result.json"));
  EXPECT_EQ(record["task"], "walking");
  EXPECT_TRUE(record["body_distance_m"].is_null());  // the robot does not sense where it is
  EXPECT_TRUE(record["ended_by"].is_null());         // it ran its duration: no monitor ended it
  // Nor what its feet touch.
  EXPECT_TRUE(record["failure_signals"]["ball_legs_on_ground_share"].is_null());
  EXPECT_TRUE(record["failure_signals"]["ball_legs_on_ball_share"].is_null());
  const Scenario replayed = load_scenario((dir / "config.yaml").string());
  EXPECT_EQ(replayed.task, TaskKind::Walking);
  EXPECT_EQ(replayed.world.object, sim::ObjectKind::None);
  EXPECT_DOUBLE_EQ(replayed.controller.roc.pitch_reference_deg, -70.0);  // measured: the scripted IMU's pitch
  walking.controller.roc.pitch_reference_deg = -70.0;
  EXPECT_EQ(config::write_document(replayed.controller), config::write_document(walking.controller));
}

}  // namespace
}  // namespace scarab::experiments
