// The robot path from Python: `scarab robot run | pose` (dry run: every
// write to the servos suppressed), `scarab robot imu` (the feed's mount
// from two hand tilts) and the bus emulator to try it without a robot.
#include <atomic>
#include <csignal>
#include <memory>
#include <string>
#include <vector>

#include "apps/python/module.hpp"
#include "config/yaml_io.hpp"
#include "hw/bus_emulator.hpp"
#include "robot/imu_check.hpp"
#include "robot/robot_session.hpp"

namespace scarab::python {
namespace {

/// The bus emulator of `scarab robot emulate`: the robot file's servos on a
/// pseudo-terminal, served from a thread while the object lives.
class BusEmulator {
 public:
  BusEmulator(const ex::Scenario& scenario, const py::handle& wire_baud) {
    // 0: no wire delay; else a Dynamixel rate's delays.
    bus_ = std::make_unique<scarab::hw::PtyBusEmulator>(
        static_cast<long>(int_argument(wire_baud, "wire_baud", 0, scarab::hw::kMaxEmulatedWireBaud)));
    bus_->with([&](scarab::hw::BusEmulator& e) {
      scarab::hw::add_robot_servos(e, scenario.robot);
      return 0;
    });
  }
  const std::string& device() const {
    if (!bus_) throw py::value_error("the emulator was closed");
    return bus_->device();
  }
  void close() { bus_.reset(); }

 private:
  std::unique_ptr<scarab::hw::PtyBusEmulator> bus_;
};

std::atomic<int> g_robot_stop_requests{0};
std::atomic<bool> g_robot_session_running{false};
extern "C" void on_robot_stop_signal(int) { g_robot_stop_requests.fetch_add(1); }

/// SIGINT and SIGTERM ask the session to stop (back to the posture, hold),
/// as in `scarab robot run`, while it runs; Python's handlers come back after.
class StopSignals {
 public:
  StopSignals() {
    if (g_robot_session_running.exchange(true)) {
      throw scarab::config::ConfigError("robot_run: another robot session runs in this process (one at a time)");
    }
    g_robot_stop_requests.store(0);
    struct sigaction action {};
    action.sa_handler = on_robot_stop_signal;
    sigemptyset(&action.sa_mask);
    sigaction(SIGINT, &action, &old_int_);
    sigaction(SIGTERM, &action, &old_term_);
  }
  ~StopSignals() {
    sigaction(SIGINT, &old_int_, nullptr);
    sigaction(SIGTERM, &old_term_, nullptr);
    g_robot_session_running.store(false);
  }
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

 private:
  struct sigaction old_int_ {}, old_term_ {};
};

/// `scarab robot run | pose` (dry_run: every write to the servos
/// suppressed) on the bus at `port`; the report as a dict.
py::dict robot_run(const ex::Scenario& scenario, const std::string& port, const std::string& imu, double duration_s,
                   const std::string& task, const std::string& log_dir, bool dry_run) {
  ex::RobotPortSession session;
  session.scenario = scenario;
  if (!port.empty()) session.scenario.robot.port = port;
  if (task == "run") session.task = ex::RobotTask::Run;
  else if (task == "pose") session.task = ex::RobotTask::Pose;
  else throw py::value_error("task: '" + task + "' (allowed: run, pose)");
  session.imu = imu;
  session.duration_s = duration_s;
  session.log_dir = log_dir;
  session.dry_run = dry_run;
  std::vector<std::string> phases, bus_errors;
  session.on_phase = [&](std::string_view phase) { phases.emplace_back(phase); };
  session.bus_log = [&](const std::string& line) { bus_errors.push_back(line); };
  ex::RobotPortResult result;
  {
    py::gil_scoped_release free_python;
    StopSignals stop_signals;  // one session at a time: the signals and the robot are the process's
    result = ex::run_robot_on_port(session, g_robot_stop_requests);
  }
  const ex::RobotRunReport& r = result.report;
  py::dict d;
  d["exit_code"] = r.exit_code;
  d["reason"] = r.reason;
  d["gait_steps"] = r.gait_steps;
  d["imu_hold_steps"] = r.imu_hold_steps;
  d["rate_limited_steps"] = r.rate_limited_steps;
  d["writes_suppressed"] = result.writes_suppressed;
  d["phases"] = phases;
  d["bus_errors"] = bus_errors;
  d["summary"] = r.summary();
  if (!log_dir.empty()) {
    d["record"] = py::module_::import("json").attr("loads")(scarab::config::read_text_file(log_dir + "/result.json", "the run's log"));
  }
  return d;
}

py::dict sensor_dict(const scarab::SensorRpy& s) {
  py::dict d;
  d["roll_deg"] = s.roll_deg;
  d["pitch_deg"] = s.pitch_deg;
  return d;
}

/// `scarab robot imu`: `say` (a callable, default print) gets each step.
py::dict robot_imu_check(const ex::Scenario& scenario, const std::string& imu, double min_tilt_deg, double hold_s,
                         double timeout_s, const py::object& say) {
  ex::ImuCheckOptions options;
  options.min_tilt_deg = min_tilt_deg;
  options.hold_s = hold_s;
  options.step_timeout_s = timeout_s;
  const py::object print = say.is_none() ? py::module_::import("builtins").attr("print") : say;
  const auto tell = [&print](const std::string& line) {
    py::gil_scoped_acquire with_python;
    print(line);
  };
  ex::ImuCheckResult result;
  {
    py::gil_scoped_release free_python;
    result = ex::check_imu_mount_on(imu, scenario.robot.imu, options, tell);
  }
  py::dict d;
  d["exit_code"] = result.exit_code;
  d["verdict"] = result.verdict;
  d["mount_yaw_deg"] = result.found ? py::object(py::int_(result.found->yaw_deg)) : py::object(py::none());
  d["level"] = sensor_dict(result.tilts.level);
  d["right_side_down"] = sensor_dict(result.tilts.right_side_down);
  d["head_down"] = sensor_dict(result.tilts.head_down);
  return d;
}

}  // namespace

void bind_robot(py::module_& m) {
  py::class_<BusEmulator>(m, "BusEmulator",
                          "`scarab robot emulate`: the robot file's servos (XM430, Protocol 2.0) on a "
                          "pseudo-terminal, to try the hardware path without a robot. A context manager.")
      .def(py::init<const ex::Scenario&, const py::handle&>(), py::arg("scenario"), py::arg("wire_baud") = py::int_(0))
      .def_property_readonly("device", &BusEmulator::device, "The device to open, e.g. /dev/pts/7.")
      .def("close", &BusEmulator::close)
      .def("__enter__", [](BusEmulator& b) -> BusEmulator& { return b; }, py::return_value_policy::reference)
      .def("__exit__", [](BusEmulator& b, py::args) { b.close(); });
  m.def("robot_run", &robot_run, py::arg("scenario"), py::arg("port") = "", py::arg("imu") = "",
        py::arg("duration_s") = 0.0, py::arg("task") = "run", py::arg("log_dir") = "", py::arg("dry_run") = false,
        "`scarab robot run` (task='pose': `robot pose`) on the bus at port (default: the robot file's), the IMU "
        "from imu (udp:PORT or serial:DEV[:BAUD]): settings written and read back, torque on, the posture, the "
        "60 Hz gait for duration_s (0: until Ctrl-C), back to the posture. dry_run suppresses every write to the "
        "servos. Returns the report (exit_code 0; 2 when the posture's mean roll while theta_r is measured passes 20 "
        "degrees, no gait run and the posture held; 3 on a hardware fault; each with its reason; the log's "
        "record when log_dir is given). Bad input raises ConfigError before anything moves.");
  m.def("robot_imu_check", &robot_imu_check, py::arg("scenario"), py::arg("imu"), py::arg("min_tilt_deg") = 10.0,
        py::arg("hold_s") = 1.0, py::arg("timeout_s") = 30.0, py::arg("say") = py::none(),
        "`scarab robot imu`: hold the robot level, tilt it right side down, level it, tilt it head down (each by "
        "min_tilt_deg or more, held still for hold_s; say(line), default print, tells each step). Returns "
        "exit_code (0: the feed, imu, reads as the scenario's robot.imu.mount_yaw_deg; 2: another mount or none, a "
        "feed that sends nothing readable or a pose not held within timeout_s; 3: the IMU's port failed), the "
        "verdict line, the mount found (mount_yaw_deg, None if none fits) and the three held readings in the "
        "sensor's axes. Moves nothing. Bad options or imu text raise ConfigError.");

}

}  // namespace scarab::python
