// `scarab robot scan | check | imu | pose | run | emulate`: the controller on a
// real ALPHA (or any Dynamixel hexapod its robot file, configs/robots/*.yaml, describes),
// and a bus emulator to try every command without one.
//
// Exit codes: 0 done; 2 bad configuration or options (nothing moved);
// 3 a hardware fault (a servo or the IMU), the robot left holding its
// posture where the bus still answers.
#include <cmath>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>

#include "apps/cli_checks.hpp"
#include "apps/commands.hpp"
#include "apps/scenario_options.hpp"
#include "config/robot_yaml.hpp"
#include "robot/hil_bridge.hpp"
#include "robot/imu_check.hpp"
#include "robot/robot_session.hpp"
#include "hw/bus_emulator.hpp"
#include "hw/dynamixel_bus.hpp"
#include "hw/dynamixel_robot.hpp"
#include "hw/imu_source.hpp"
#include "hw/realtime_clock.hpp"
#include "hw/serial_port.hpp"

namespace scarab::app {
namespace {

using experiments::kExitBadInput;
using experiments::kExitHardwareFault;
using experiments::kExitOk;

std::atomic<int> g_stop_requests{0};

extern "C" void on_stop_signal(int) { g_stop_requests.fetch_add(1); }

void install_stop_handlers() {
  struct sigaction action {};
  action.sa_handler = on_stop_signal;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

constexpr double kScanReplyTimeoutMs = 5.0;
constexpr int kDefaultImuPort = 5005;
constexpr double kMicrosPerMilli = 1000.0;
/// `robot emulate --seconds`: at most a day (0: until Ctrl-C).
constexpr double kMaxEmulateS = 86400.0;
/// How often `robot emulate` looks for a stop request or a failed bus, s.
constexpr double kEmulatePollS = 0.05;

struct RobotOptions {
  std::string port;
  long baud = 0;
  std::string robot_file;
  std::string imu;
  double duration_s = 0.0;
  std::string log_dir;
  bool dry_run = false;
  ScenarioOptions scenario;
  // emulate
  bool sim = false;
  int imu_port = kDefaultImuPort;
  long wire_baud = 0;
  double seconds = 0.0;
  double scan_timeout_ms = kScanReplyTimeoutMs;
  std::string scan_ids = "0-252";
  experiments::ImuCheckOptions imu_check;
};

/// "FIRST-LAST" (or one ID) of `robot scan --ids`, within 0..252.
std::pair<int, int> parse_id_range(const std::string& text) {
  const auto dash = text.find('-');
  int first = -1, last = -1;
  try {
    std::size_t used = 0;
    first = std::stoi(text.substr(0, dash), &used);
    if (used != (dash == std::string::npos ? text.size() : dash)) first = -1;
    last = first;
    if (dash != std::string::npos) {
      const std::string tail = text.substr(dash + 1);
      last = std::stoi(tail, &used);
      if (used != tail.size()) last = -1;
    }
  } catch (const std::exception&) {
    first = -1;
  }
  if (first < 0 || last < first || last > hw::protocol2::kMaxServoId) {
    throw UsageError("--ids " + text + ": expected FIRST-LAST within 0-252, e.g. 11-73");
  }
  return {first, last};
}

/// The robot's description: --robot (a whole robot file), else the
/// scenario's (the lab's ALPHA unless a --scenario file says otherwise);
/// --port and --baud win.
/// The scenario with the --robot file read first, so that a task's preset
/// (its body pose) and --set apply over it.
experiments::Scenario resolve_robot_scenario(const RobotOptions& o) {
  ScenarioOptions with_robot = o.scenario;
  if (!o.robot_file.empty()) with_robot.robot_file = o.robot_file;
  return resolve_scenario(with_robot);
}

RobotDescription resolve_robot(const RobotOptions& o, const experiments::Scenario& scenario) {
  RobotDescription robot = scenario.robot;
  if (!o.port.empty()) robot.port = o.port;
  if (o.baud > 0) robot.baud = o.baud;
  experiments::check_baud(robot.baud);
  return robot;
}

void log_to_stderr(const std::string& line) { std::fprintf(stderr, "%s\n", line.c_str()); }

hw::BusOptions bus_options(double reply_timeout_ms) {
  hw::BusOptions options;
  options.reply_timeout = std::chrono::microseconds(static_cast<long>(reply_timeout_ms * kMicrosPerMilli));
  options.log = log_to_stderr;
  return options;
}

std::unique_ptr<hw::SerialPort> open_port(const std::string& device, long baud) {
  try {
    return std::make_unique<hw::SerialPort>(device, baud);
  } catch (const hw::HardwareConfigError& e) {
    throw UsageError(e.what());
  }
}

int run_scan(const RobotOptions& o) {
  if (o.port.empty()) throw UsageError("robot scan: --port is required");
  const long baud = o.baud > 0 ? o.baud : alpha_robot_description().baud;
  experiments::check_baud(baud);
  auto port = open_port(o.port, baud);
  hw::BusOptions options = bus_options(o.scan_timeout_ms);
  options.log = {};  // silence is the normal answer of an absent ID
  hw::WallClock clock;
  hw::DynamixelBus bus(*port, options, clock);
  const auto [first_id, last_id] = parse_id_range(o.scan_ids);
  int found = 0;
  for (int id = first_id; id <= last_id; ++id) {
    if (const auto info = bus.ping(static_cast<std::uint8_t>(id))) {
      std::printf("ID %3d  %s (model %u)  firmware %u\n", id, hw::model_name(info->model).c_str(),
                  static_cast<unsigned>(info->model), static_cast<unsigned>(info->firmware));
      ++found;
    }
  }
  std::printf("%d servo(s) found on %s at %ld baud\n", found, o.port.c_str(), baud);
  return found > 0 ? kExitOk : kExitBadInput;  // a bus that does not answer
}

int run_check(const RobotOptions& o) {
  const experiments::Scenario scenario = resolve_robot_scenario(o);
  const RobotDescription robot = resolve_robot(o, scenario);
  auto port = open_port(robot.port, robot.baud);
  hw::WallClock clock;
  hw::DynamixelBus bus(*port, bus_options(robot.reply_timeout_ms), clock);
  hw::DynamixelRobot plant(bus, robot, nullptr, /*dry_run=*/true, clock);
  std::vector<std::string> problems;
  std::vector<std::string> wrong_model;
  const std::vector<int> missing = plant.missing_servos(&wrong_model);
  for (int id : missing) problems.push_back("servo " + std::to_string(id) + ": no reply");
  problems.insert(problems.end(), wrong_model.begin(), wrong_model.end());
  for (const std::string& p : plant.status_return_problems(missing)) problems.push_back(p);
  const auto health = plant.read_health();
  for (const auto& h : health) {
    if (!h.answered) continue;
    std::string label;
    const ServoJoint* joint = find_servo_joint(robot, h.id, &label);
    const auto count = static_cast<std::int32_t>(bus.read(static_cast<std::uint8_t>(h.id), hw::xm430::kPresentPosition));
    const double angle = hw::joint_rad_of_count(*joint, count);
    std::printf("ID %3d  %-18s  %+.3f rad (limits %+.3f..%+.3f)  %.1f V  %.0f degC  %s\n", h.id, label.c_str(),
                angle, joint->min_rad, joint->max_rad, h.voltage_v, h.temperature_c,
                h.hardware_error ? hw::describe_hardware_error(h.hardware_error).c_str() : "ok");
    if (angle < joint->min_rad || angle > joint->max_rad) {
      problems.push_back("servo " + std::to_string(h.id) + " (" + label + "): position " + std::to_string(angle) +
                         " rad outside its limits");
    }
  }
  for (const auto& p : hw::health_problems(health, robot.safety)) {
    if (p.text.find("no reply") == std::string::npos) problems.push_back(p.text);
  }
  std::size_t differing = 0;
  if (problems.empty()) {
    for (const auto& m : plant.setting_mismatches()) {
      std::printf("setting: %s (robot pose and robot run write it before torque on)\n", m.text.c_str());
      ++differing;
    }
  }
  for (const auto& p : problems) std::printf("problem: %s\n", p.c_str());
  std::printf("%s: %zu servo(s) configured, %zu problem(s), %zu setting(s) differ from the robot file\n",
              robot.port.c_str(), health.size(), problems.size(), differing);
  return problems.empty() ? kExitOk : kExitHardwareFault;
}

int run_imu_check(const RobotOptions& o) {
  const experiments::Scenario scenario = resolve_robot_scenario(o);
  const auto say = [](const std::string& line) {
    std::printf("%s\n", line.c_str());
    std::fflush(stdout);
  };
  const experiments::ImuCheckResult result = experiments::check_imu_mount_on(o.imu, scenario.robot.imu, o.imu_check, say);
  if (result.exit_code == kExitOk) {
    std::printf("%s\n", result.verdict.c_str());
  } else {
    std::fprintf(stderr, "scarab: %s\n", result.verdict.c_str());
  }
  return result.exit_code;
}

int run_on_robot(const RobotOptions& o, experiments::RobotTask task) {
  experiments::RobotPortSession session;
  session.scenario = resolve_robot_scenario(o);
  session.scenario.robot = resolve_robot(o, session.scenario);
  session.task = task;
  session.imu = o.imu;
  session.duration_s = o.duration_s;
  session.log_dir = o.log_dir;
  session.dry_run = o.dry_run;
  session.on_phase = [](std::string_view phase) {
    std::printf("phase:     %.*s\n", static_cast<int>(phase.size()), phase.data());
    std::fflush(stdout);
  };
  session.bus_log = log_to_stderr;
  install_stop_handlers();
  const experiments::RobotPortResult result = experiments::run_robot_on_port(session, g_stop_requests);
  const experiments::RobotRunReport& report = result.report;
  std::fputs(report.summary().c_str(), stdout);
  if (o.dry_run) std::printf("dry run: %ld writes to the servos suppressed\n", result.writes_suppressed);
  if (!o.log_dir.empty()) std::printf("log:       %s/{result.json,config.yaml,timeseries.csv}\n", o.log_dir.c_str());
  if (report.exit_code != kExitOk) {
    const char* what = report.exit_code == kExitBadInput ? "robot run refused" : "robot fault";
    std::fprintf(stderr, "scarab: %s: %s\n", what, report.reason.c_str());
  }
  return report.exit_code;
}

int run_emulate(const RobotOptions& o) {
  const experiments::Scenario scenario = resolve_robot_scenario(o);
  const RobotDescription robot = resolve_robot(o, scenario);
  install_stop_handlers();
  std::unique_ptr<experiments::HilBridge> bridge;
  std::unique_ptr<hw::PtyBusEmulator> bus;
  if (o.sim) {
    experiments::Scenario s = scenario;
    s.robot = robot;
    bridge = std::make_unique<experiments::HilBridge>(s, o.imu_port, o.wire_baud);
    std::printf("device: %s\nimu: udp:%d\n", bridge->device().c_str(), o.imu_port);
  } else {
    bus = std::make_unique<hw::PtyBusEmulator>(o.wire_baud);
    bus->with([&](hw::BusEmulator& e) {
      hw::add_robot_servos(e, robot);
      return 0;
    });
    std::printf("device: %s\n", bus->device().c_str());
  }
  std::fflush(stdout);
  const double start = hw::RealTimeClock::now_s();
  const auto failure = [&] { return bridge ? bridge->failure() : bus->failure(); };
  while (g_stop_requests.load() == 0 && (o.seconds <= 0.0 || hw::RealTimeClock::now_s() - start < o.seconds)) {
    if (const std::string why = failure(); !why.empty()) {
      std::fprintf(stderr, "scarab: robot emulate: the emulated bus stopped answering: %s\n", why.c_str());
      return kExitHardwareFault;
    }
    hw::RealTimeClock::sleep_until(hw::RealTimeClock::now_s() + kEmulatePollS);
  }
  if (bridge && std::isfinite(bridge->ball_distance_m())) {
    std::printf("ball rolled %.3f m since it was placed (the ramps and the pitch reference included), in %ld control steps\n",
                bridge->ball_distance_m(), bridge->control_steps());
  } else if (bridge) {
    std::printf("no ball (task %s): %ld control steps\n",
                std::string(config::kTaskNames[static_cast<std::size_t>(scenario.task)]).c_str(), bridge->control_steps());
  }
  return kExitOk;
}

/// with_robot_file: false where the scenario's options already take --robot.
void add_port_options(CLI::App* cmd, RobotOptions& o, bool with_robot_file = true) {
  cmd->add_option("--port", o.port, "Serial device of the bus (U2D2 or any USB-RS485 adapter), e.g. /dev/ttyUSB0");
  cmd->add_option("--baud", o.baud, "Baud rate (default: the robot file's, 4000000 for ALPHA)");
  if (!with_robot_file) return;
  cmd->add_option("--robot", o.robot_file, "Robot file (default: ALPHA's, configs/robots/alpha.yaml, built in)")
      ->check(CLI::ExistingFile);
}

void add_controller_options(CLI::App* cmd, ScenarioOptions& o) {
  cmd->add_option("--scenario", o.scenario_file, "Controller or scenario YAML, e.g. configs/controller/authors_simulation.yaml")
      ->check(CLI::ExistingFile);
  cmd->add_option("--task", o.task, "rolling | walking: the task's controller and body pose (configs/tasks/NAME.yaml)");
  cmd->add_option("--controller", o.controller, "lcpg | lcpg+roc | lcpg+roll | lcpg+pitch");
  cmd->add_option("--set", o.overrides, "KEY=VALUE for any controller or robot field (repeatable)");
}

}  // namespace

Command add_robot_command(CLI::App& app) {
  auto options = std::make_shared<RobotOptions>();
  RobotOptions& o = *options;
  CLI::App* robot = app.add_subcommand("robot", "The controller on a real robot over a Dynamixel bus");
  robot->require_subcommand(1);

  CLI::App* scan = robot->add_subcommand("scan", "Ping IDs (0-252 unless --ids); one line per servo found");
  scan->add_option("--port", o.port, "Serial device, e.g. /dev/ttyUSB0")->required();
  scan->add_option("--baud", o.baud, "Baud rate (default 4000000)");
  scan->add_option("--timeout-ms", o.scan_timeout_ms, "Reply timeout per ID")->check(finite_range(0.1, 1000.0));
  scan->add_option("--ids", o.scan_ids, "IDs to ping, FIRST-LAST (default 0-252)");
  scan->add_flag("--dry-run", o.dry_run, "Accepted for symmetry: scan only reads");

  CLI::App* check = robot->add_subcommand("check", "Read every configured servo; exit 0 only if all answer and are within limits");
  add_port_options(check, o);
  add_controller_options(check, o.scenario);
  check->add_flag("--dry-run", o.dry_run, "Accepted for symmetry: check only reads");

  CLI::App* imu = robot->add_subcommand("imu", "Tilt the robot by hand: does the IMU feed read as the robot file's mount? (moves nothing)");
  imu->add_option("--imu", o.imu, "IMU source: udp:PORT or serial:DEV[:BAUD], one 'ROLL_DEG PITCH_DEG' per sample")->required();
  imu->add_option("--robot", o.robot_file, "Robot file (default: ALPHA's, configs/robots/alpha.yaml, built in)")
      ->check(CLI::ExistingFile);
  imu->add_option("--set", o.scenario.overrides, "KEY=VALUE for any robot field, e.g. robot.imu.mount_yaw_deg=0 (repeatable)");
  imu->add_option("--min-tilt", o.imu_check.min_tilt_deg, "Degrees each tilt must reach (default 10)")->check(finite_range(3.0, 45.0));
  imu->add_option("--hold", o.imu_check.hold_s, "Seconds each pose is held still (default 1)")->check(finite_range(0.2, 10.0));
  imu->add_option("--timeout", o.imu_check.step_timeout_s, "Seconds for each step (default 30)")->check(finite_range(1.0, 600.0));

  CLI::App* pose = robot->add_subcommand("pose", "Torque on after reading the positions, then to the rolling posture");
  add_port_options(pose, o);
  add_controller_options(pose, o.scenario);
  pose->add_flag("--dry-run", o.dry_run, "Everything except writing to the servos");

  CLI::App* run = robot->add_subcommand("run", "Pose, the controller at 60 Hz, back to the posture and hold");
  add_port_options(run, o);
  add_controller_options(run, o.scenario);
  run->add_option("--imu", o.imu, "IMU source: udp:PORT or serial:DEV[:BAUD], one 'ROLL_DEG PITCH_DEG' per sample");
  run->add_option("--duration", o.duration_s, "Seconds of gait (default: until Ctrl-C)")->check(finite_range(0.0, experiments::kMaxRobotRunS));
  run->add_option("--log", o.log_dir, "Write timeseries.csv, config.yaml and result.json here");
  run->add_flag("--dry-run", o.dry_run, "Everything except writing to the servos");

  CLI::App* emulate = robot->add_subcommand("emulate", "A Dynamixel bus emulator on a pseudo-terminal (try the commands without a robot)");
  add_port_options(emulate, o, /*with_robot_file=*/false);
  add_scenario_options(emulate, o.scenario);
  emulate->add_flag("--sim", o.sim, "Hardware in the loop: the servos are the simulated ALPHA's, the IMU goes to --imu-port");
  emulate->add_option("--imu-port", o.imu_port, "UDP port the simulated IMU sends to")->check(CLI::Range(1, 65535));
  emulate->add_option("--wire-baud", o.wire_baud, "Delay replies as a wire at this baud rate would (0: no delay)")
      ->check(CLI::Range(0L, hw::kMaxEmulatedWireBaud));
  emulate->add_option("--seconds", o.seconds, "Serve this long (default, 0: until Ctrl-C)")
      ->check(finite_range(0.0, kMaxEmulateS));

  auto runner = [options, scan, check, imu, pose, run, emulate]() -> int {
    const RobotOptions& o = *options;
    // A bus or port that fails outside a run's own handling (scan, check,
    // the emulator's device) is a hardware fault: exit 3, in one line.
    try {
      if (scan->parsed()) return run_scan(o);
      if (check->parsed()) return run_check(o);
      if (imu->parsed()) return run_imu_check(o);
      if (pose->parsed()) return run_on_robot(o, experiments::RobotTask::Pose);
      if (run->parsed()) return run_on_robot(o, experiments::RobotTask::Run);
      if (emulate->parsed()) return run_emulate(o);
    } catch (const hw::HardwareFault& fault) {
      std::fprintf(stderr, "scarab: robot fault: %s\n", fault.what());
      return kExitHardwareFault;
    }
    return kExitBadInput;
  };
  return {robot, runner};
}

}  // namespace scarab::app
