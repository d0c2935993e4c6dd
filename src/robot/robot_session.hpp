#pragma once
// The controller on the real robot: pose, the 60 Hz gait on the wall clock,
// back to the posture and hold, with the safety rules of the issue "The
// real ALPHA" (each tested against the bus emulator):
//  - goals only inside the joint limits and rate-limited (TargetGuard);
//  - the servos' settings (mode, limits, profile) written and read back
//    with torque off; torque on only after that and after the present
//    positions were read; the first goals start there and ramp to the
//    posture over pose_duration_s;
//  - a servo's hardware error, temperature or voltage out of range: stop the
//    gait, hold the posture, torque off on that servo's error, exit 3;
//  - IMU silent for imu_silence_s: hold the posture; for imu_lost_s: exit 3;
//  - a mean roll, or a mean pitch head up, beyond core's kLevelLimitDeg
//    while theta_r is measured (a tilted robot, or an IMU mounted a quarter
//    turn, or in a head-down posture half a turn, otherwise than the robot
//    file says): no gait, back to the posture and hold, exit 2;
//  - one stop request (SIGINT/SIGTERM): back to the posture, hold, exit 0;
//    a second: torque off at once.
// The log (timeseries.csv, config.yaml, result.json) has the schema of a
// simulated trial; what the robot cannot measure (the ball, contacts) is NaN
// or "none".
#include <atomic>
#include <functional>
#include <string_view>
#include <string>

#include "core/clock.hpp"
#include "core/controller_params.hpp"
#include "core/robot_description.hpp"
#include "trial/scenario.hpp"
#include "hw/dynamixel_robot.hpp"
#include "hw/imu_source.hpp"
#include "hw/realtime_clock.hpp"
#include "hw/serial_port.hpp"
#include "robot/exit_codes.hpp"
#include "runtime/control_loop.hpp"

namespace scarab::experiments {

using runtime::kPitchReferenceHoldS;


enum class RobotTask { Pose, Run };

struct RobotRunOptions {
  ControllerParams controller;
  RobotDescription robot;
  RobotTask task = RobotTask::Run;
  /// The scenario's task (its controller and body pose are already in
  /// controller and robot): named in the log, so that it replays.
  TaskKind scenario_task = TaskKind::Rolling;
  /// Seconds of gait; 0 runs until a stop request.
  double duration_s = 0.0;
  /// Directory for the log; empty writes none.
  std::string log_dir;
  /// Before the gait, hold the posture for 1 s and take its mean IMU pitch
  /// as theta_r (the one control loop's phase, as in a simulated trial); false
  /// keeps the controller's roc.pitch_reference_deg.
  bool measure_pitch_reference = true;
  /// Told as each phase begins: "to the posture", "pitch reference",
  /// "gait (a stop request: back to the posture and hold)", "back to the
  /// posture", "holding after a fault". Empty: nothing is told.
  std::function<void(std::string_view)> on_phase;
};

struct RobotRunReport {
  int exit_code = kExitOk;
  std::string reason;
  /// The run ended on a lost IMU (imu_status): the record's failure is
  /// imu_lost, as a simulated trial's would be.
  bool imu_lost = false;
  hw::LoopTiming timing{1.0 / 60.0};
  hw::BusStats bus;
  long gait_steps = 0;
  long imu_hold_steps = 0;
  long rate_limited_steps = 0;
  /// Lines for the terminal: timing, bus errors, reason.
  std::string summary() const;
};

/// Runs the task, its 60 Hz ticks on `clock` (hw::WallClock on the robot;
/// a simulated clock in tests). stop_requests is incremented by the
/// caller's signal handler. HardwareFault never escapes: it becomes exit 3
/// with its reason.
RobotRunReport run_robot(hw::DynamixelRobot& robot, const hw::DynamixelBus& bus, const RobotRunOptions& options,
                         const std::atomic<int>& stop_requests, Clock& clock);

/// The longest run asked for at once: a day of gait, s.
inline constexpr double kMaxRobotRunS = 86400.0;

/// A baud rate the servos and the port both offer; throws config::ConfigError
/// naming the rates allowed.
void check_baud(long baud);

/// `scarab robot pose | run` once its options are resolved, for the command
/// and the Python module alike: the bus at the robot file's port and baud,
/// the IMU, the plant (dry run: every write to the servos suppressed), the
/// session on the wall clock.
struct RobotPortSession {
  Scenario scenario;  ///< resolved: controller, robot (port, baud), task
  RobotTask task = RobotTask::Run;
  std::string imu;    ///< udp:PORT or serial:DEV[:BAUD]; the run needs one
  double duration_s = 0.0;  ///< seconds of gait, [0, kMaxRobotRunS]; 0 until a stop request
  std::string log_dir;      ///< empty: no log
  bool dry_run = false;
  std::function<void(std::string_view)> on_phase;  ///< RobotRunOptions::on_phase
  std::function<void(const std::string&)> bus_log;  ///< one line per bus error
};

struct RobotPortResult {
  RobotRunReport report;
  long writes_suppressed = 0;  ///< a dry run's writes not sent
};

/// Bad input (a baud rate the servos do not offer, a duration out of range,
/// a posture outside the joint limits, no or a malformed IMU source, a log
/// directory that cannot be written, a port that does not open) throws
/// config::ConfigError before anything moves; a hardware fault
/// is the report's exit 3; a servo that does not answer at the start
/// (nothing moved), or a gait refused for the posture's roll or head-up
/// pitch (the robot holding its posture, torque on), the report's exit 2.
RobotPortResult run_robot_on_port(const RobotPortSession& session, const std::atomic<int>& stop_requests);

}  // namespace scarab::experiments
