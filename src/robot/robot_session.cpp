#include "robot/robot_session.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <new>
#include <limits>
#include <optional>
#include <sstream>
#include <vector>

#include "core/imu.hpp"
#include "core/plant.hpp"
#include "core/roc.hpp"
#include "config/yaml_io.hpp"
#include "trial/results.hpp"
#include "trial/scenario.hpp"
#include "trial/trial.hpp"

namespace scarab::experiments {
namespace {

/// What the robot cannot measure (the ball, the body's position, the loads).
constexpr double kNotMeasured = std::numeric_limits<double>::quiet_NaN();

/// The longest run whose log is reserved before it starts, s (10 min: some
/// tens of MB of samples).
constexpr double kReservedLogS = 600.0;

/// Thrown inside the session when a second stop request asks for torque off.
struct EmergencyStop {};

/// Thrown before anything moved when the bus does not hold the robot file's
/// servos (one that does not answer, another model): bad input, exit 2.
struct NotTheRobotFilesServos {
  std::string reason;
};

/// Why the gait was refused: the posture's mean roll or head-up pitch, and
/// what to check.
std::string tilted_reason(double roll_deg, double pitch_deg, double mount_yaw_deg) {
  char text[400];
  if (!(std::fabs(roll_deg) <= kLevelLimitDeg)) {
    std::snprintf(text, sizeof text,
                  "the IMU reads a mean roll of %+.1f deg in the posture (at most %.0f to start the gait): the robot "
                  "is tilted, or robot.imu.mount_yaw_deg (%g) is a quarter turn off the sensor's mount (check it "
                  "with scarab robot imu)",
                  roll_deg, kLevelLimitDeg, mount_yaw_deg);
  } else {
    std::snprintf(text, sizeof text,
                  "the IMU reads a mean pitch of %+.1f deg (head up) in the posture (a posture is level or head down; "
                  "at most %.0f head up to start the gait): the robot is placed head up, or robot.imu.mount_yaw_deg "
                  "(%g) is a half turn off the sensor's mount (check it with scarab robot imu)",
                  pitch_deg, kLevelLimitDeg, mount_yaw_deg);
  }
  return text;
}

runtime::LoopPlan robot_loop_plan(const RobotRunOptions& o) {
  runtime::LoopPlan plan;
  plan.control_rate_hz = o.controller.control_rate_hz;
  plan.ramp_s = o.robot.safety.pose_duration_s;
  plan.pitch_reference_s = o.task == RobotTask::Run && o.measure_pitch_reference ? runtime::kPitchReferenceHoldS : 0.0;
  // A tilted robot, or an IMU mounted otherwise, starts no gait.
  plan.max_reference_roll_deg = kLevelLimitDeg;
  plan.max_reference_head_up_deg = kLevelLimitDeg;
  if (o.task == RobotTask::Pose) {
    plan.gait_steps = 0;  // once in the posture, done (holding it)
    plan.return_after_gait = false;
  } else {
    plan.gait_steps = o.duration_s > 0.0 ? std::lround(o.duration_s * o.controller.control_rate_hz) : -1;
  }
  return plan;
}

class RobotSession {
 public:
  RobotSession(hw::DynamixelRobot& robot, const RobotRunOptions& options, const std::atomic<int>& stop,
               Clock& clock)
      : robot_(robot),
        clock_(clock),
        options_(options),
        stop_(stop),
        safety_(options.robot.safety),
        loop_(options.controller, options.robot, robot_loop_plan(options)),
        report_{} {
    report_.timing = hw::LoopTiming(1.0 / options.controller.control_rate_hz);
    // A run of known length records its ticks without allocating: the
    // ramps, the pitch hold and the gait, with a second's margin. Up to
    // kReservedLogS of them: a longer run's log grows as it goes (a day's
    // reserved up front would be gigabytes before anything moved).
    const runtime::LoopPlan plan = robot_loop_plan(options);
    if (plan.gait_steps >= 0) {
      const double rate = plan.control_rate_hz;
      const double ticks = std::ceil((2.0 * plan.ramp_s + plan.pitch_reference_s + 1.0) * rate) +
                           static_cast<double>(plan.gait_steps);
      const auto reserved = static_cast<std::size_t>(std::min(ticks, kReservedLogS * rate));
      report_.timing.reserve(reserved);
      if (!options.log_dir.empty()) samples_.reserve(reserved);
    }
  }

  RobotRunReport run();
  /// Writes the log (if a directory was given) with the report's figures.
  void write_log(const RobotRunReport& report) const;

 private:
  /// The report with the loop's counts.
  RobotRunReport finish_report();

  bool log_full_ = false;  // out of memory: no more samples

  hw::DynamixelRobot& robot_;
  Clock& clock_;
  const RobotRunOptions& options_;
  const std::atomic<int>& stop_;
  const SafetyLimits& safety_;
  runtime::ControlLoop loop_;
  RobotRunReport report_;
  double start_s_ = 0.0;
  bool stop_seen_ = false, loop_fault_seen_ = false;
  std::optional<runtime::Phase> told_;
  std::array<double, kBodyJointCount> body_present_{};
  std::vector<TrialSample> samples_;

  void check_servos();
  void check_start_positions(const JointArray& present) const;
  void check_health();
  /// Ticks the loop until it is done (the pose task: until the posture is
  /// reached), with the session's rules around each tick: stop requests,
  /// phases told, the log, the loop's timing, the servos' health.
  void run_ticks();
  /// A fault the loop met, the loop already on its way back: the IMU's,
  /// exit 3; a roll beyond the level limit in the posture, exit 2.
  void note_loop_fault();
  void hold_after_fault();
  void tell_phase();
  void log_sample(const PlantReading& reading, const JointArray& goals);
  void tell(std::string_view phase) const {
    if (options_.on_phase) options_.on_phase(phase);
  }
  void check_emergency() const {
    if (stop_.load() >= 2) throw EmergencyStop{};
  }
};

void RobotSession::check_servos() {
  std::vector<std::string> wrong_model;
  const std::vector<int> missing = robot_.missing_servos(&wrong_model);
  if (!missing.empty()) {
    std::string ids;
    for (int id : missing) ids += (ids.empty() ? "" : ", ") + std::to_string(id);
    throw NotTheRobotFilesServos{"servo(s) " + ids + " do not answer (check wiring, power, IDs and baud rate)"};
  }
  if (!wrong_model.empty()) throw NotTheRobotFilesServos{wrong_model.front()};
  if (const auto silent = robot_.status_return_problems(); !silent.empty()) throw NotTheRobotFilesServos{silent.front()};
}

/// The first goal may lie at most one rate-limit step from where a joint
/// is: a joint further outside its limits would jump into them.
void check_start_position(const ServoJoint& j, const std::string& label, double angle, double max_step_rad) {
  const double outside = std::max(j.min_rad - angle, angle - j.max_rad);
  if (outside <= max_step_rad) return;
  char text[200];
  std::snprintf(text, sizeof text,
                "servo %d (%s) is at %.3f rad, %.3f rad outside its limits [%.3f, %.3f]: move it into "
                "range by hand (torque is off) and start again",
                j.id, label.c_str(), angle, outside, j.min_rad, j.max_rad);
  throw hw::HardwareFault(text);
}

void RobotSession::check_start_positions(const JointArray& present) const {
  for (std::size_t k = 0; k < options_.robot.leg_joint_count(); ++k) {
    check_start_position(options_.robot.leg_servos[k], leg_joint_label(options_.robot, k), present[k], safety_.max_step_rad);
  }
  for (std::size_t k = 0; k < kBodyJointCount; ++k) {
    check_start_position(options_.robot.body[k].servo, "body." + std::string(kBodyJointNames[k]), body_present_[k],
                         safety_.max_step_rad);
  }
}

void RobotSession::check_health() {
  const auto problems = hw::health_problems(robot_.read_health(), safety_);
  if (problems.empty()) return;
  for (const auto& p : problems) {
    if (p.hardware_error) robot_.torque_off(p.id);
  }
  throw hw::HardwareFault(problems.front().text);
}

void RobotSession::tell_phase() {
  const runtime::Phase phase = loop_.phase();
  if (told_ == phase) return;
  told_ = phase;
  switch (phase) {
    case runtime::Phase::Gait: tell("gait (a stop request: back to the posture and hold)"); return;
    case runtime::Phase::BackToPosture:
      tell(report_.exit_code == kExitHardwareFault ? "holding after a fault" : "back to the posture");
      return;
    case runtime::Phase::Done: return;
    default: tell(runtime::name(phase));
  }
}

void RobotSession::note_loop_fault() {
  if (loop_fault_seen_ || loop_.fault() == runtime::LoopFault::None) return;
  loop_fault_seen_ = true;
  if (loop_.fault() == runtime::LoopFault::TiltedForPitchReference) {
    report_.exit_code = kExitBadInput;
    report_.reason =
        tilted_reason(loop_.reference_roll_deg(), loop_.reference_mean_pitch_deg(), options_.robot.imu.yaw_deg);
    return;
  }
  report_.exit_code = kExitHardwareFault;
  report_.imu_lost = true;
  if (loop_.fault() == runtime::LoopFault::NoImuForPitchReference) {
    report_.reason = "no sample from the IMU while measuring the pitch reference";
  } else {
    const double age = loop_.lost_imu_age_s();
    report_.reason = std::isinf(age) ? "no sample from the IMU" : "IMU silent for " + std::to_string(age) + " s";
  }
}

void RobotSession::run_ticks() {
  const int health_every = safety_.health_every_steps;
  while (!loop_.done()) {
    check_emergency();
    if (stop_.load() >= 1 && !stop_seen_) {
      stop_seen_ = true;
      if (loop_.phase() != runtime::Phase::BackToPosture) report_.reason = "stopped by a signal";
      loop_.stop();
    }
    tell_phase();
    const runtime::Tick& tick = loop_.tick(robot_, clock_);
    log_sample(tick.reading, tick.goals);
    note_loop_fault();
    // The health read every health_every steps, and at once when a servo's
    // reply carries the alert bit (its own torque already off).
    if (tick.phase == runtime::Phase::Gait && (loop_.gait_steps() % health_every == 0 || robot_.alert_raised())) {
      check_health();
    }
    report_.timing.record(tick.start_s, clock_.now_s());  // the health check's reads included
  }
}

void RobotSession::hold_after_fault() {
  // Hold the posture if the bus still answers; a servo torqued off by its
  // own error stays off.
  try {
    robot_.keep_last_angles_of_silent_servos();  // the servos that answer still ramp back
    loop_.return_after_fault();
    told_.reset();
    run_ticks();
  } catch (const hw::HardwareFault&) {
    // The bus no longer answers: nothing more can be commanded.
  } catch (const std::bad_alloc&) {
    // Out of memory on the way back: the robot holds its last goals.
  } catch (const EmergencyStop&) {
    robot_.torque_off_all();
  }
}

void RobotSession::log_sample(const PlantReading& reading, const JointArray& goals) {
  TrialSample s{};
  s.time_s = clock_.now_s() - start_s_;
  s.ball = {kNotMeasured, kNotMeasured, kNotMeasured};
  s.ball_quat = {kNotMeasured, kNotMeasured, kNotMeasured, kNotMeasured};
  s.body = {kNotMeasured, kNotMeasured, kNotMeasured};
  s.roll_deg = reading.imu.roll_deg;  // the controller's convention (DynamixelRobot maps the feed)
  s.pitch_deg = reading.imu.pitch_deg;
  s.yaw_deg = kNotMeasured;
  s.joint_angles = reading.joint_angles_rad;
  s.targets = goals;
  s.contacts.fill(sim::FootContact::None);
  record_controller(s, loop_.control().controller());
  s.foot_normal_force_n.fill(kNotMeasured);
  s.ball_load_n.fill(kNotMeasured);
  s.ground_load_n.fill(kNotMeasured);
  s.feet.fill({kNotMeasured, kNotMeasured, kNotMeasured});
  s.ball_distance_m = kNotMeasured;
  s.body_distance_m = kNotMeasured;
  if (!options_.log_dir.empty() && !log_full_) samples_.push_back(s);
}

void RobotSession::write_log(const RobotRunReport& report) const {
  if (options_.log_dir.empty()) return;
  TrialOutcome outcome;
  set_task(outcome.resolved, options_.scenario_task);
  outcome.resolved.controller = options_.controller;
  outcome.resolved.controller.roc.pitch_reference_deg = loop_.pitch_reference_deg();
  outcome.resolved.robot = options_.robot;
  outcome.samples = samples_;
  TrialResult& r = outcome.result;
  r.duration_s = samples_.empty() ? 0.0 : samples_.back().time_s;
  r.ball_distance_m = kNotMeasured;
  r.body_distance_m = kNotMeasured;
  r.stance_speed_mps.fill(kNotMeasured);  // the robot senses no foot positions
  r.slip_speed_mps.fill(kNotMeasured);
  r.loads.ball_load_n.fill(kNotMeasured);  // nor the feet's forces
  r.loads.ground_load_n.fill(kNotMeasured);
  r.loads.body_on_ball_share = kNotMeasured;
  r.loads.support_load_in_swing_n.fill(kNotMeasured);
  r.loads.support_load_in_stance_n.fill(kNotMeasured);
  r.orientation = orientation_histogram(samples_);
  r.failure = report.imu_lost ? Failure::ImuLost : Failure::None;
  // The robot runs no task monitor: only its IMU fault is one; otherwise
  // the run ended as `reason` says (duration, stop request, fault), null.
  r.ended_by = report.imu_lost ? TrialEnd::ImuLost : TrialEnd::Running;
  r.failure_detail = report.reason;
  // Nor does it sense what the failure signals measure against the ball.
  r.failure_signals.ball_legs_on_ground_share = r.failure_signals.ball_legs_on_ball_share = kNotMeasured;
  r.pitch_reference_deg = loop_.pitch_reference_deg();
  r.imu_hold_steps = report.imu_hold_steps;
  GaitCounter counter;
  // The robot senses no foot contacts: no stance is counted.
  for (const TrialSample& s : samples_) counter.add(StanceFlags{}, s.roll_active, s.pitch_active);
  r.roll_activation = counter.roll_activity();
  r.pitch_activation = counter.pitch_activity();
  nlohmann::json hardware = {
      {"plant", "dynamixel"},
      {"dry_run", robot_.dry_run()},
      {"exit_code", report.exit_code},
      {"reason", report.reason},
      {"gait_steps", report.gait_steps},
      {"loop_period_mean_s", report.timing.mean_period_s()},
      {"loop_period_p99_s", report.timing.p99_period_s()},
      {"loop_period_max_s", report.timing.max_period_s()},
      {"loop_overruns", report.timing.overruns()},
      {"bus", {{"instructions", report.bus.instructions}, {"timeouts", report.bus.timeouts},
               {"crc_errors", report.bus.crc_errors}, {"retries", report.bus.retries},
               {"failures", report.bus.failures}, {"status_errors", report.bus.status_errors}}}};
  write_trial_outputs(options_.log_dir, outcome, r.duration_s, {{"hardware", hardware}});
}

RobotRunReport RobotSession::run() {
  start_s_ = clock_.now_s();
  bool torque_on = false;
  // A stop request before torque on ends the run there: nothing has moved
  // (setting up may take seconds on a slow bus).
  const auto stopped_before_torque = [this] {
    if (stop_.load() < 1) return false;
    report_.reason = "stopped by a signal before torque on: nothing moved";
    return true;
  };
  try {
    check_servos();
    check_health();
    if (stopped_before_torque()) return finish_report();
    robot_.configure_servos();  // torque is off: mode, limits, profile, read back
    const JointArray present = robot_.read_leg_angles();
    body_present_ = robot_.read_body_angles();
    check_start_positions(present);
    if (stopped_before_torque()) return finish_report();
    loop_.start(present, body_present_, clock_.now_s());
    robot_.enable_torque();
    torque_on = true;
    run_ticks();
    if (report_.reason.empty()) {
      report_.reason = options_.task == RobotTask::Pose ? "in the rolling posture" : "duration reached";
    }
  } catch (const hw::HardwareFault& fault) {
    // On the way back after the loop's own fault, the bus failing too ends
    // the run. An IMU fault (exit 3 already) stays the reason; after a
    // refused gait (exit 2) the bus fault is the reason, the refusal told
    // after it.
    const bool returning = loop_fault_seen_;
    if (!returning) {
      report_.reason = fault.what();
    } else if (report_.exit_code == kExitBadInput) {
      report_.reason = std::string(fault.what()) + " (on the way back: " + report_.reason + ")";
    }
    report_.exit_code = kExitHardwareFault;
    if (torque_on && !returning) hold_after_fault();
  } catch (const std::bad_alloc&) {
    // The log outgrew memory: it takes no more samples, and the robot is
    // brought back as after a fault (the way back allocates nothing more).
    log_full_ = true;
    report_.reason = "out of memory (the log of a long run; run shorter, or without --log)";
    report_.exit_code = kExitHardwareFault;
    if (torque_on) hold_after_fault();
  } catch (const NotTheRobotFilesServos& refused) {
    report_.reason = refused.reason;  // nothing has moved
    report_.exit_code = kExitBadInput;
  } catch (const EmergencyStop&) {
    robot_.torque_off_all();
    // The loop's own fault (a refused gait, the IMU) stays the reason, the torque-off told after it.
    report_.reason = loop_fault_seen_ ? report_.reason + "; then a second stop request: torque off"
                                      : "second stop request: torque off";
  }
  return finish_report();
}

RobotRunReport RobotSession::finish_report() {
  report_.gait_steps = loop_.gait_steps();
  report_.imu_hold_steps = loop_.imu_hold_steps();
  report_.rate_limited_steps = loop_.control().guard().limited_steps();
  return report_;
}

}  // namespace

std::string RobotRunReport::summary() const {
  std::ostringstream s;
  const char* verdict = exit_code == kExitOk ? "done" : exit_code == kExitBadInput ? "REFUSED" : "FAULT";
  s << "robot:     " << verdict << " (" << reason << ")\n";
  s << "gait:      " << gait_steps << " control steps, " << imu_hold_steps << " held for a silent IMU, "
    << rate_limited_steps << " rate- or limit-clamped\n";
  s << "loop:      " << timing.summary() << "\n";
  s << "bus:       " << bus.instructions << " instructions, " << bus.timeouts << " timeouts, " << bus.crc_errors
    << " CRC errors, " << bus.retries << " retries, " << bus.failures << " failures, " << bus.status_errors
    << " status errors\n";
  return s.str();
}

RobotRunReport run_robot(hw::DynamixelRobot& robot, const hw::DynamixelBus& bus, const RobotRunOptions& options,
                         const std::atomic<int>& stop_requests, Clock& clock) {
  RobotSession session(robot, options, stop_requests, clock);
  RobotRunReport report = session.run();
  report.bus = bus.stats();
  try {
    session.write_log(report);
  } catch (const std::bad_alloc&) {
    report.reason += "; the log could not be written (out of memory)";
  }
  return report;
}

namespace {

constexpr double kMicrosPerMilli = 1000.0;

/// The log directory, checked before anything moves so that a run's log
/// is never lost.
void check_log_dir(const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  const auto probe = std::filesystem::path(dir) / ".scarab-write-test";
  if (ec || !std::ofstream(probe)) throw config::ConfigError("--log " + dir + ": cannot write there (Python: log_dir=)");
  std::filesystem::remove(probe, ec);
}

}  // namespace

void check_baud(long baud) {
  if (hw::xm430::baud_register(baud) < 0 || !hw::supported_baud(baud)) {
    throw config::ConfigError("baud " + std::to_string(baud) +
                              ": not a Dynamixel rate this port offers (allowed: 9600, 57600, 115200, 1000000, 2000000, 3000000, 4000000)");
  }
}

RobotPortResult run_robot_on_port(const RobotPortSession& session, const std::atomic<int>& stop_requests) {
  const RobotDescription& robot = session.scenario.robot;
  check_baud(robot.baud);
  if (!(session.duration_s >= 0.0 && session.duration_s <= kMaxRobotRunS)) {
    throw config::ConfigError("duration " + std::to_string(session.duration_s) +
                              " s (allowed: 0, until a stop request, to " +
                              std::to_string(static_cast<long>(kMaxRobotRunS)) + ")");
  }
  if (const std::string problem = posture_problem(session.scenario.controller, leg_layout(robot)); !problem.empty()) {
    throw config::ConfigError(problem);
  }
  std::unique_ptr<hw::ImuSource> imu;
  std::unique_ptr<hw::SerialPort> port;
  try {
    if (session.task == RobotTask::Run) {
      if (session.imu.empty()) {
        throw config::ConfigError("robot run: --imu is required (Python: imu=; udp:PORT or serial:DEV[:BAUD])");
      }
      imu = hw::open_imu_source(session.imu);
    }
    if (!session.log_dir.empty()) check_log_dir(session.log_dir);
    port = std::make_unique<hw::SerialPort>(robot.port, robot.baud);
  } catch (const hw::HardwareConfigError& e) {
    throw config::ConfigError(e.what());
  }
  hw::WallClock clock;
  hw::BusOptions bus_options;
  bus_options.reply_timeout = std::chrono::microseconds(static_cast<long>(robot.reply_timeout_ms * kMicrosPerMilli));
  bus_options.log = session.bus_log;
  hw::DynamixelBus bus(*port, bus_options, clock);
  hw::DynamixelRobot plant(bus, robot, imu.get(), session.dry_run, clock);
  RobotRunOptions options;
  options.controller = session.scenario.controller;
  options.robot = robot;
  options.scenario_task = session.scenario.task;
  options.task = session.task;
  options.duration_s = session.duration_s;
  options.log_dir = session.log_dir;
  options.on_phase = session.on_phase;
  RobotPortResult result;
  result.report = run_robot(plant, bus, options, stop_requests, clock);
  result.writes_suppressed = plant.writes_suppressed();
  return result;
}

}  // namespace scarab::experiments
