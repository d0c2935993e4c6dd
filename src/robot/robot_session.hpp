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
#include "hw/realtime_clock.hpp"
#include "runtime/control_loop.hpp"

namespace scarab::experiments {

using runtime::kPitchReferenceHoldS;

inline constexpr int kExitOk = 0;
inline constexpr int kExitHardwareFault = 3;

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

}  // namespace scarab::experiments
