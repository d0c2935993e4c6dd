// The Python module `scarab` (pybind11): the same scenario, checks, trial
// and records as the command line, from Python. Nothing is computed here:
// every call goes to the C++ the command line runs (trial/, config/), so a
// seed gives the record `scarab run` writes, bit for bit.
//
//   import scarab
//   s = scarab.Scenario(task="rolling")
//   s["world.terrain"] = "uneven"          # the checks of --set; scarab.ConfigError if bad
//   t = scarab.run(s, seed=1001)
//   t.record["success"], t.series("roll_deg")   # result.json's dict, numpy columns
//
// The package (apps/python/scarab/__init__.py) adds the parameters as
// attributes (scarab/_params.py) and gymnasium's registration; both only
// present what this module computes.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <csignal>
#include <fstream>
#include <functional>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "apps/commands.hpp"
#include "apps/report_replay.hpp"
#include "batch/sweep.hpp"
#include "config/field_list.hpp"
#include "config/task_files.hpp"
#include "config/yaml_io.hpp"
#include "trial/record.hpp"
#include "trial/results.hpp"
#include "trial/scenario.hpp"
#include "trial/trial.hpp"
#include "hw/bus_emulator.hpp"
#include "hw/realtime_clock.hpp"
#include "robot/robot_session.hpp"

namespace py = pybind11;
namespace ex = scarab::experiments;

namespace {

constexpr double kMaxRobotRunS = 86400.0;  // a day: `scarab robot run --duration`'s range

/// A value for --set's KEY=VALUE from a Python scalar (bool before int:
/// Python's bool is an int).
std::string override_text(const py::handle& value) {
  if (py::isinstance<py::bool_>(value)) return value.cast<bool>() ? "true" : "false";
  if (py::isinstance<py::int_>(value)) return std::to_string(value.cast<long long>());
  if (py::isinstance<py::float_>(value)) {
    std::ostringstream text;
    text.precision(17);
    text << value.cast<double>();
    return text.str();
  }
  if (py::isinstance<py::str>(value)) return value.cast<std::string>();
  throw py::type_error("a scenario value is a bool, int, float or str, not " +
                       py::str(value.get_type()).cast<std::string>());
}

/// The scenario's resolved YAML as Python objects (through python3-yaml).
py::object scenario_dict(const ex::Scenario& s) {
  return py::module_::import("yaml").attr("safe_load")(ex::scenario_to_yaml(s));
}

/// One field's value by its dotted key, through the scenario's own
/// visit_fields (the list the YAML reader and writer walk): a number as a
/// float, a choice as its name, a vector as a tuple. None: not a field.
class FieldGetter {
 public:
  explicit FieldGetter(std::string key) : key_(std::move(key)) {}
  template <class Fn>
  void section(std::string_view key, Fn&& visit_children) {
    path_.emplace_back(key);
    visit_children();
    path_.pop_back();
  }
  void number(std::string_view key, double& v, double, double) { found(key, [&] { return py::float_(v); }); }
  template <class Int>
  void integer(std::string_view key, Int& v, Int, Int) { found(key, [&] { return py::int_(v); }); }
  void boolean(std::string_view key, bool& v) { found(key, [&] { return py::bool_(v); }); }
  void text(std::string_view key, std::string& v) { found(key, [&] { return py::str(v); }); }
  template <class Enum, std::size_t N>
  void choice(std::string_view key, Enum& v, const std::array<std::string_view, N>& names) {
    found(key, [&] { return py::str(std::string(names[static_cast<std::size_t>(v)])); });
  }
  template <std::size_t N>
  void vector(std::string_view key, std::array<double, N>& v, double, double) {
    found(key, [&] { return py::tuple(py::cast(v)); });
  }
  template <class T>
  void entries(std::string_view key, std::vector<T>& items) {
    for (T& item : items) {
      section(key, [&] { section(item.name, [&] { visit_fields(*this, item); }); });
    }
  }
  py::object value = py::none();

 private:
  template <class Make>
  void found(std::string_view key, Make&& make) {
    if (!value.is_none()) return;
    std::string full;
    for (const std::string& p : path_) full += p + ".";
    full += key;
    if (full == key_) value = make();
  }
  std::string key_;
  std::vector<std::string> path_;
};

py::object lookup(const ex::Scenario& s, const std::string& key) {
  FieldGetter getter(key);
  visit_fields(getter, const_cast<ex::Scenario&>(s));  // the getter only reads
  if (!getter.value.is_none()) return getter.value;
  // A section ("world.ball_params"): its part of the resolved scenario.
  py::object node = scenario_dict(s);
  std::size_t start = 0;
  while (true) {
    const std::size_t dot = key.find('.', start);
    const std::string part = key.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    if (!py::isinstance<py::dict>(node) || !node.contains(py::str(part))) {
      throw py::key_error("no scenario key '" + key + "' (Scenario.fields() lists them)");
    }
    node = node[py::str(part)];
    if (dot == std::string::npos) return node;
    start = dot + 1;
  }
}

/// One --set on a copy, kept only if every check passes: a refused value
/// leaves the scenario as it was.
void set_value(ex::Scenario& s, const std::string& key, const py::handle& value) {
  ex::Scenario changed = s;
  ex::apply_override(changed, key + "=" + override_text(value));
  s = std::move(changed);
}

/// A seed through the scenario's own check (0 .. 2^31 - 1).
void set_seed(ex::Scenario& s, const py::handle& seed) {
  if (!py::isinstance<py::int_>(seed) || py::isinstance<py::bool_>(seed)) throw py::type_error("seed: an int");
  set_value(s, "seed", seed);
}

ex::Scenario make_scenario(const std::string& task, const std::string& robot, const std::string& file) {
  ex::Scenario s = ex::default_scenario();
  if (!task.empty()) ex::apply_override(s, "task=" + task);
  if (!file.empty()) ex::read_scenario_file(s, file);
  if (!robot.empty()) ex::set_robot_file(s, robot);
  ex::check_scenario(s, "scarab.Scenario");
  return s;
}

/// A finished trial: its record (result.json's dict) and its time series
/// (timeseries.csv's columns as one samples x columns float64 array).
struct Trial {
  py::dict record;
  std::vector<std::string> columns;
  py::array_t<double> table;
  std::string summary;
  ex::Scenario resolved;
  std::shared_ptr<const ex::TrialOutcome> outcome;  // for save()
  double wall_time_s = 0.0;
};

Trial trial_of(const ex::TrialOutcome& outcome, double wall_time_s) {
  Trial t;
  t.outcome = std::make_shared<const ex::TrialOutcome>(outcome);
  t.wall_time_s = wall_time_s;
  const nlohmann::json record = ex::record_to_json(ex::make_record(outcome, wall_time_s));
  t.record = py::module_::import("json").attr("loads")(record.dump());
  ex::TimeSeriesTable table = ex::timeseries_table(outcome);
  t.columns = table.columns;
  const auto rows = static_cast<py::ssize_t>(outcome.samples.size());
  const auto cols = static_cast<py::ssize_t>(table.columns.size());
  // The table's buffer moves into the array: no copy per sample.
  auto* values = new std::vector<double>(std::move(table.values));
  py::capsule owner(values, [](void* p) { delete static_cast<std::vector<double>*>(p); });
  t.table = py::array_t<double>({rows, cols}, {static_cast<py::ssize_t>(cols * sizeof(double)), static_cast<py::ssize_t>(sizeof(double))},
                                values->data(), owner);
  t.table.attr("setflags")(py::arg("write") = false);  // the record's data: its views must not change it
  t.summary = ex::trial_summary(outcome);
  t.resolved = outcome.resolved;
  return t;
}

Trial run(const ex::Scenario& scenario, py::object seed) {
  ex::Scenario s = scenario;
  if (!seed.is_none()) set_seed(s, seed);
  ex::TrialOutcome outcome;
  double wall_time_s = 0.0;
  {
    py::gil_scoped_release free_python;  // a trial is seconds of C++: other Python threads run meanwhile
    const double start = scarab::hw::RealTimeClock::now_s();  // the record's wall_time_s only
    outcome = ex::run_trial(s);
    wall_time_s = scarab::hw::RealTimeClock::now_s() - start;
  }
  return trial_of(outcome, wall_time_s);
}

/// result.json, config.yaml and timeseries.csv, as `scarab run --out DIR`
/// writes them.
void save(const Trial& t, const std::string& dir) {
  py::gil_scoped_release free_python;
  ex::write_trial_outputs(dir, *t.outcome, t.wall_time_s);
}

py::array series(const Trial& t, const std::string& name) {
  for (std::size_t k = 0; k < t.columns.size(); ++k) {
    if (t.columns[k] == name) {
      // A strided view into the table: no copy.
      py::object column = t.table[py::make_tuple(py::slice(py::none(), py::none(), py::none()), py::int_(k))];
      return column.cast<py::array>();
    }
  }
  throw py::key_error("no time-series column '" + name + "' (Trial.columns lists them)");
}

/// The observation of the world as it is: orientation, joints, contacts,
/// the object and the body (simulation truth, as the record logs them).
py::dict observation_of(const scarab::sim::World& w, const scarab::runtime::Tick& tick, std::size_t joint_count) {
  double roll = 0.0, pitch = 0.0;
  w.imu_roll_pitch_deg(roll, pitch);
  py::array_t<double> orientation(3), joints(static_cast<py::ssize_t>(joint_count));
  orientation.mutable_at(0) = roll;
  orientation.mutable_at(1) = pitch;
  orientation.mutable_at(2) = w.torso_yaw_deg();
  for (std::size_t k = 0; k < joint_count; ++k) {
    joints.mutable_at(static_cast<py::ssize_t>(k)) =
        w.joint_angle(k / scarab::kJointsPerLeg, scarab::kAllJoints[k % scarab::kJointsPerLeg]);
  }
  const scarab::sim::FeetReading feet = w.feet();
  py::array_t<int> contacts(static_cast<py::ssize_t>(w.leg_count()));
  for (std::size_t l = 0; l < w.leg_count(); ++l) contacts.mutable_at(static_cast<py::ssize_t>(l)) = static_cast<int>(feet.contact[l]);
  const auto vec = [](const scarab::sim::Vec3& v) {
    py::array_t<double> a(3);
    a.mutable_at(0) = v.x;
    a.mutable_at(1) = v.y;
    a.mutable_at(2) = v.z;
    return a;
  };
  py::array_t<double> imu(2);
  imu.mutable_at(0) = tick.reading.imu.roll_deg;
  imu.mutable_at(1) = tick.reading.imu.pitch_deg;
  py::dict obs;
  obs["orientation_deg"] = orientation;  // roll (right side down > 0), pitch (head up > 0), yaw
  obs["imu_deg"] = imu;                  // roll, pitch as the controller read them (the simulated IMU: noise, filter, axes)
  obs["joint_angles"] = joints;          // rad, leg-major in the robot file's order
  obs["contacts"] = contacts;            // per leg: 0 none, 1 ground, 2 the object
  obs["object_position"] = vec(w.ball_position());  // NaN without an object
  obs["body_position"] = vec(w.torso_position());
  return obs;
}

/// The trial stepped one control step at a time, with Gymnasium's
/// conventions: reset(seed) -> (observation, info); step(action) ->
/// (observation, reward, terminated, truncated, info). The action is on top
/// of the paper's controller (ControlStep's GaitAction): "offsets" to its
/// joint targets, "goals" in their place, or "none"; the safety guard
/// (limits, rate) passes every goal. Reward: the task's distance gained
/// this step, m (the ball's rolling, the body's walking).
class Env {
 public:
  Env(const ex::Scenario& scenario, const std::string& action) : scenario_(scenario) {
    if (action == "offsets") kind_ = scarab::ActionKind::TargetOffsets;
    else if (action == "goals") kind_ = scarab::ActionKind::JointGoals;
    else if (action == "none") kind_ = scarab::ActionKind::None;
    else throw py::value_error("action: '" + action + "' (allowed: offsets, goals, none)");
  }

  py::tuple reset(py::object seed) {
    ex::Scenario s = scenario_;
    if (!seed.is_none()) set_seed(s, seed);
    auto runner = std::make_unique<ex::TrialRunner>(s);  // a throw leaves the environment as it was
    scenario_ = std::move(s);
    runner_ = std::move(runner);
    last_distance_m_ = 0.0;
    return py::make_tuple(observation(), info());
  }

  py::tuple step(py::object action) {
    if (!runner_) throw py::value_error("step() before reset()");
    if (runner_->finished()) throw py::value_error("step() after the trial ended: reset() first");
    scarab::GaitAction a;
    a.kind = action.is_none() ? scarab::ActionKind::None : kind_;  // None: the controller alone this step
    if (a.kind != scarab::ActionKind::None) {
      py::array_t<double, py::array::c_style | py::array::forcecast> values;
      try {
        values = action.cast<py::array_t<double, py::array::c_style | py::array::forcecast>>();
      } catch (const py::cast_error&) {
        throw py::type_error("action: one number per joint (" + std::to_string(joint_count()) + "), not " +
                             py::str(action.get_type()).cast<std::string>());
      }
      if (values.ndim() != 1 || static_cast<std::size_t>(values.size()) != joint_count()) {
        throw py::value_error("action: " + std::to_string(values.size()) + " values (allowed: one per joint, " +
                              std::to_string(joint_count()) + ")");
      }
      for (std::size_t k = 0; k < joint_count(); ++k) {
        a.values[k] = values.at(static_cast<py::ssize_t>(k));
        if (!std::isfinite(a.values[k])) throw py::value_error("action: value " + std::to_string(k) + " is not finite");
      }
    }
    runner_->set_action(a);
    runner_->step();
    const double distance = runner_->task_distance_m();
    const double reward = distance - last_distance_m_;
    last_distance_m_ = distance;
    const bool terminated = runner_->ended_by_monitor();
    const bool truncated = !terminated && runner_->finished();
    return py::make_tuple(observation(), reward, terminated, truncated, info());
  }

  Trial outcome() const {
    if (!runner_) throw py::value_error("outcome() before reset()");
    return trial_of(runner_->outcome(), 0.0);
  }
  std::size_t joint_count() const { return scenario_.robot.leg_joint_count(); }

 private:
  py::dict observation() const { return observation_of(runner_->world(), runner_->last_tick(), joint_count()); }
  py::dict info() const {
    py::dict d;
    const auto& samples = runner_->samples();
    d["time_s"] = samples.empty() ? 0.0 : samples.back().time_s;
    d["distance_m"] = runner_->task_distance_m();
    d["ended"] = runner_->finished();  // true already at reset if the settling failed (a MuJoCo warning)
    const scarab::runtime::Tick& tick = runner_->last_tick();
    d["phase"] = std::string(scarab::runtime::name(tick.phase));
    // The action acts only in the gait with a fresh IMU: not in the ramps,
    // nor while a silent IMU holds the posture.
    d["action_applied"] = tick.phase == scarab::runtime::Phase::Gait && tick.imu == scarab::ImuStatus::Fresh;
    if (runner_->finished()) {  // the outcome once, at the end (it copies the samples)
      const ex::TrialOutcome o = runner_->outcome();
      d["success"] = o.result.success;
      d["failure"] = o.result.failure == ex::Failure::None
                         ? std::string()
                         : std::string(ex::kFailureNames[static_cast<std::size_t>(o.result.failure)]);
    }
    return d;
  }

  ex::Scenario scenario_;
  scarab::ActionKind kind_ = scarab::ActionKind::None;
  std::unique_ptr<ex::TrialRunner> runner_;
  double last_distance_m_ = 0.0;
};

py::list fields(ex::Scenario& s, const std::string& prefix) {
  py::list out;
  for (const scarab::config::FieldInfo& f : scarab::config::list_fields(s)) {
    if (f.key.compare(0, prefix.size(), prefix) != 0) continue;
    py::dict d;
    d["key"] = f.key;
    d["kind"] = f.kind;
    d["unit"] = f.unit;
    if (f.kind == "number" || f.kind == "integer" || f.kind == "vector") {
      d["min"] = f.min;
      d["max"] = f.max;
    }
    if (f.kind == "choice") d["choices"] = f.choices;
    out.append(d);
  }
  return out;
}

/// JSON (a record's dict) as Python objects.
py::object from_json(const nlohmann::json& j) { return py::module_::import("json").attr("loads")(j.dump()); }

/// Records as columns: every scalar of the records' dicts under its dotted
/// key ("condition.ball", "duty_factor.L1"), in first-seen order; numbers
/// (null: NaN) as float64, booleans present in every record as bool, text
/// as str. Lists (the record's legs) are left out: the records keep them.
py::dict records_table(const std::vector<nlohmann::json>& records) {
  struct Column {
    std::string key;
    nlohmann::json::value_t type = nlohmann::json::value_t::null;
    std::vector<const nlohmann::json*> cells;
  };
  std::vector<Column> columns;
  std::map<std::string, std::size_t> index;
  std::function<void(const nlohmann::json&, const std::string&, std::size_t)> walk =
      [&](const nlohmann::json& node, const std::string& key, std::size_t row) {
        if (node.is_object()) {
          for (const auto& [name, child] : node.items()) walk(child, key.empty() ? name : key + "." + name, row);
          return;
        }
        if (node.is_array()) return;
        auto [it, added] = index.emplace(key, columns.size());
        if (added) columns.push_back({key, nlohmann::json::value_t::null, {}});
        Column& c = columns[it->second];
        c.cells.resize(records.size(), nullptr);
        c.cells[row] = &node;
        const auto type = node.is_number() ? nlohmann::json::value_t::number_float : node.type();
        if (type == nlohmann::json::value_t::null) return;
        if (c.type == nlohmann::json::value_t::null) c.type = type;
        else if (c.type != type) c.type = nlohmann::json::value_t::discarded;  // mixed: Python objects
      };
  for (std::size_t row = 0; row < records.size(); ++row) walk(records[row], "", row);
  py::dict table;
  py::object numpy = py::module_::import("numpy");
  for (Column& c : columns) {
    c.cells.resize(records.size(), nullptr);
    const bool everywhere = std::all_of(c.cells.begin(), c.cells.end(), [](const nlohmann::json* j) { return j && !j->is_null(); });
    py::list values;
    if (c.type == nlohmann::json::value_t::boolean && everywhere) {
      for (const nlohmann::json* j : c.cells) values.append(py::bool_(j->get<bool>()));
      table[py::str(c.key)] = numpy.attr("array")(values, py::arg("dtype") = "bool");
    } else if (c.type == nlohmann::json::value_t::number_float || c.type == nlohmann::json::value_t::null ||
               c.type == nlohmann::json::value_t::boolean) {
      for (const nlohmann::json* j : c.cells) {
        values.append(j && !j->is_null() ? (j->is_boolean() ? (j->get<bool>() ? 1.0 : 0.0) : j->get<double>()) : NAN);
      }
      table[py::str(c.key)] = numpy.attr("array")(values, py::arg("dtype") = "float64");
    } else if (c.type == nlohmann::json::value_t::string) {
      for (const nlohmann::json* j : c.cells) values.append(j && j->is_string() ? j->get<std::string>() : std::string());
      table[py::str(c.key)] = numpy.attr("array")(values, py::arg("dtype") = "str");
    } else {
      for (const nlohmann::json* j : c.cells) values.append(j ? from_json(*j) : py::none());
      table[py::str(c.key)] = numpy.attr("array")(values, py::arg("dtype") = "object");
    }
  }
  return table;
}

py::dict records_table_of_dicts(const py::list& records) {
  std::vector<nlohmann::json> parsed;
  py::object dumps = py::module_::import("json").attr("dumps");
  for (const py::handle& r : records) {
    if (!py::isinstance<py::dict>(r)) throw py::type_error("records_table: a list of records (dicts)");
    parsed.push_back(nlohmann::json::parse(dumps(r).cast<std::string>()));
  }
  return records_table(parsed);
}

/// A sweep's directory as it stands: its records (trials.jsonl, file
/// order), the same as columns, its per-condition summary.
struct Sweep {
  std::string out;
  py::list records;
  py::dict table;
  py::dict summary;
  int planned = 0, skipped = 0, ran = 0;
  std::vector<int> damaged_lines;
};

Sweep sweep_of(const std::string& out, const nlohmann::json& summary) {
  Sweep s;
  s.out = out;
  const ex::TrialLog::Contents contents = ex::TrialLog(out + "/trials.jsonl").read();
  std::vector<nlohmann::json> records;
  for (const ex::TrialRecord& r : contents.records) {
    records.push_back(ex::record_to_json(r));
    s.records.append(from_json(records.back()));
  }
  s.table = records_table(records);
  s.summary = from_json(summary);
  s.damaged_lines = contents.damaged_lines;
  return s;
}

std::string read_text_file(const std::string& path, const std::string& what) {
  std::ifstream in(path);
  if (!in) throw scarab::config::ConfigError(path + ": cannot read " + what);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

/// `scarab sweep`: this process's unfinished trials of the experiment into
/// out (trials.jsonl, experiment.yaml, summary.json) on `jobs` threads (0:
/// every core); what is already there is kept and not run again.
Sweep run_sweep(const ex::Experiment& e, const std::string& out, int jobs, bool progress) {
  if (jobs < 0) throw py::value_error("jobs: " + std::to_string(jobs) + " (allowed: 0 for every core, or 1 and more)");
  ex::SweepOptions options;
  options.jobs = jobs > 0 ? jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  options.progress = progress;
  ex::SweepReport report;
  nlohmann::json summary;
  {
    py::gil_scoped_release free_python;
    report = ex::run_sweep(e, out, options);
    summary = ex::write_summary(e, out);
  }
  Sweep s = sweep_of(out, summary);
  s.planned = report.planned;
  s.skipped = report.skipped;
  s.ran = report.ran;
  return s;
}

/// A sweep's directory read back (nothing runs, nothing is written).
Sweep load_sweep(const std::string& out) {
  const std::string path = out + "/experiment.yaml";
  const ex::Experiment e = ex::experiment_from_yaml(read_text_file(path, "a sweep's experiment.yaml"), path);
  const ex::TrialLog::Contents contents = ex::TrialLog(out + "/trials.jsonl").read();
  return sweep_of(out, ex::summarize(e, contents.records));
}

/// The bus emulator of `scarab robot emulate`: the robot file's servos on a
/// pseudo-terminal, served from a thread while the object lives.
class BusEmulator {
 public:
  BusEmulator(const ex::Scenario& scenario, long wire_baud) {
    if (wire_baud < 0) throw py::value_error("wire_baud: " + std::to_string(wire_baud) + " (allowed: 0 or more)");
    bus_ = std::make_unique<scarab::hw::PtyBusEmulator>(wire_baud);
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
extern "C" void on_robot_stop_signal(int) { g_robot_stop_requests.fetch_add(1); }

/// SIGINT and SIGTERM ask the session to stop (back to the posture, hold),
/// as in `scarab robot run`, while it runs; Python's handlers come back after.
class StopSignals {
 public:
  StopSignals() {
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
  if (!(duration_s >= 0.0 && duration_s <= kMaxRobotRunS)) {
    throw py::value_error("duration_s: " + std::to_string(duration_s) + " (allowed: 0 (until Ctrl-C) to 86400)");
  }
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
    StopSignals stop_signals;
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
    d["record"] = py::module_::import("json").attr("loads")(read_text_file(log_dir + "/result.json", "the run's log"));
  }
  return d;
}

}  // namespace

PYBIND11_MODULE(_scarab, m) {
  m.doc() = "scarab: the dung-beetle robot's neural loco-manipulation control (Leung, Gorb, Manoonpong 2024), "
            "its simulated trials and records, from Python over the C++ core.";
  // Every bad value the command line refuses with exit 2 raises this: the
  // message names the source, the field and its allowed range.
  py::register_exception<scarab::config::ConfigError>(m, "ConfigError", PyExc_ValueError);
  // What `scarab` refuses with exit 2 outside a parameter (a report's
  // directory without experiment.yaml, a trial id it does not have).
  py::register_exception<scarab::app::UsageError>(m, "UsageError", PyExc_ValueError);
  // A results file that is not scarab's records (another schema).
  py::register_exception<ex::RecordError>(m, "RecordError", PyExc_ValueError);
  // MuJoCo refused the model or warned in a trial.
  py::register_exception<scarab::sim::SimError>(m, "SimError", PyExc_RuntimeError);

  py::class_<ex::Scenario>(m, "Scenario",
                           "A whole trial's parameters (world, controller, trial, robot, task, seed): the struct the "
                           "command line resolves and config.yaml holds.")
      .def(py::init(&make_scenario), py::arg("task") = "", py::arg("robot") = "", py::arg("file") = "",
           "The defaults, then the task's preset (rolling, walking), a scenario file and a robot file, as "
           "`scarab run --task T --scenario F --robot R` reads them.")
      .def_static(
          "from_yaml",
          [](const std::string& text) { return ex::scenario_from_yaml(text, "scarab.Scenario.from_yaml"); },
          py::arg("text"), "A scenario from a config.yaml's text (over the defaults).")
      .def_static(
          "from_dict",
          [](const py::dict& d) {
            const std::string text = py::module_::import("yaml").attr("safe_dump")(d).cast<std::string>();
            return ex::scenario_from_yaml(text, "scarab.Scenario.from_dict");
          },
          py::arg("values"), "A scenario from a dict as to_dict() gives it, or any part of one (over the defaults).")
      .def(
          "set", [](ex::Scenario& s, const std::string& key, const py::handle& value) {
            if (key == "seed") set_seed(s, value);
            else set_value(s, key, value);
          },
          py::arg("key"), py::arg("value"),
          "Sets one value by its dotted key, with the checks of `--set KEY=VALUE` (ConfigError naming the field "
          "and its range). A task (`task`) or robot file (`robot_file`) resets what it presets.")
      .def("__setitem__", [](ex::Scenario& s, const std::string& key, const py::handle& value) {
        if (key == "seed") set_seed(s, value);
        else set_value(s, key, value);
      })
      .def("__getitem__", [](const ex::Scenario& s, const std::string& key) { return lookup(s, key); })
      .def("to_yaml", [](const ex::Scenario& s) { return ex::scenario_to_yaml(s); },
           "The resolved scenario as config.yaml writes it (replays the trial).")
      .def("to_dict", [](const ex::Scenario& s) { return scenario_dict(s); }, "The resolved scenario as a dict.")
      .def("fields", &fields, py::arg("prefix") = "",
           "Every field (whose key begins with prefix): its dotted key, kind, unit and allowed range or names (the "
           "list the YAML reader checks).")
      // task, seed, world, controller, trial, robot: attributes from the
      // field list (scarab/_params.py); seed keeps its own type check.
      .def_property_readonly("legs", [](const ex::Scenario& s) {
        std::vector<std::string> names;
        for (const scarab::LegSpec& leg : s.robot.legs) names.push_back(leg.name);
        return names;
      }, "The robot file's legs, in its order (the joints' order: BC, CF, FT of each).")
      .def_property_readonly("leg_specs", [](const ex::Scenario& s) {
        py::list out;
        for (const scarab::LegSpec& leg : s.robot.legs) {
          py::dict d;
          d["name"] = leg.name;
          d["side"] = std::string(scarab::kSideNames[static_cast<std::size_t>(leg.side)]);
          d["role"] = std::string(scarab::name(leg.role));
          d["phase_group"] = leg.phase_group;
          out.append(d);
        }
        return out;
      }, "Each leg's name, side, role (front, middle, hind) and phase group.");

  py::class_<Trial>(m, "Trial", "A finished trial: its record and its time series.")
      .def_readonly("record", &Trial::record, "result.json's content as a dict (wall_time_s 0).")
      .def_readonly("columns", &Trial::columns, "The time series' column names (timeseries.csv's header).")
      .def_readonly("table", &Trial::table, "The time series, samples x columns, float64 (contacts as codes: "
                                            "0 none, 1 ground, 2 ball).")
      .def_readonly("summary", &Trial::summary, "The lines `scarab run` prints.")
      .def_readonly("scenario", &Trial::resolved, "The resolved scenario (config.yaml's).")
      .def_readonly("wall_time_s", &Trial::wall_time_s, "Seconds the trial took (the record's wall_time_s).")
      .def("series", &series, py::arg("name"), "One column of the time series (a view, no copy).")
      .def("save", &save, py::arg("dir"),
           "Writes result.json, config.yaml and timeseries.csv into dir, as `scarab run --out DIR` does.");

  py::class_<Env>(m, "Env",
                  "The trial one control step at a time (Gymnasium's conventions): reset(seed) -> (observation, "
                  "info); step(action) -> (observation, reward, terminated, truncated, info). action='offsets' adds "
                  "its values to the controller's joint targets, 'goals' replaces them, 'none' ignores them; the "
                  "safety guard passes every goal. Reward: the task's distance gained this step, m.")
      .def(py::init<const ex::Scenario&, const std::string&>(), py::arg("scenario"), py::arg("action") = "offsets")
      .def("reset", &Env::reset, py::arg("seed") = py::none())
      .def("step", &Env::step, py::arg("action") = py::none(),
           "One control step with the action (one value per joint, rad; None: the controller alone this step).")
      .def("outcome", &Env::outcome, "The trial so far as run() gives it (record, time series).")
      .def_property_readonly("action_size", &Env::joint_count, "One value per joint (rad), leg-major.");

  py::class_<ex::Experiment>(m, "Experiment",
                             "A matrix of conditions x seeds, as `scarab sweep` runs it: from an experiment file "
                             "(configs/experiments/*.yaml) or from scenarios (Experiment.of).")
      .def(py::init(&ex::load_experiment), py::arg("file"),
           "Reads an experiment file; every condition is resolved at once (ConfigError naming the file and key).")
      .def_static("of", &ex::experiment_of_scenarios, py::arg("scenarios"), py::arg("names") = std::vector<std::string>{},
                  py::arg("trials") = 1, py::arg("first_seed") = 1, py::arg("name") = "python",
                  "One condition per scenario (named by names, default scenario-1, ...), each run at seeds "
                  "first_seed .. first_seed + trials - 1 (the scenarios' own seeds are not used).")
      .def_readonly("name", &ex::Experiment::name)
      .def_property(
          "trials", [](const ex::Experiment& e) { return e.trials; },
          [](ex::Experiment& e, int trials) {
            if (trials < 1 || trials > ex::kMaxTrialsPerCondition) {
              throw scarab::config::ConfigError("trials: " + std::to_string(trials) + " (allowed: 1 to " +
                                                std::to_string(ex::kMaxTrialsPerCondition) + ")");
            }
            e.trials = trials;
          },
          "Trials per condition (seeds first_seed ...); more may be added to a sweep that ran.")
      .def_readonly("first_seed", &ex::Experiment::first_seed)
      .def_property_readonly("conditions", [](const ex::Experiment& e) {
        std::vector<std::string> names;
        for (const auto& c : e.conditions) names.push_back(c.name);
        return names;
      }, "The conditions' names, in the experiment's order.")
      .def(
          "scenario",
          [](const ex::Experiment& e, const std::string& condition, long seed) {
            for (std::size_t c = 0; c < e.conditions.size(); ++c) {
              if (e.conditions[c].name == condition) return ex::scenario_for(e, {c, seed});
            }
            throw py::key_error("no condition '" + condition + "' (Experiment.conditions lists them)");
          },
          py::arg("condition"), py::arg("seed"), "The scenario of one trial of the experiment.")
      .def("to_yaml", &ex::experiment_to_yaml, "The resolved experiment (the sweep's experiment.yaml).");

  py::class_<Sweep>(m, "Sweep", "A sweep's directory: its records, their columns and its summary.")
      .def_readonly("out", &Sweep::out, "The directory (trials.jsonl, experiment.yaml, summary.json).")
      .def_readonly("records", &Sweep::records, "Every finished trial's record (trials.jsonl's dicts, file order).")
      .def_readonly("table", &Sweep::table,
                    "The records as numpy columns by dotted key ('id', 'condition.ball', 'success', "
                    "'duty_factor.L1'): numbers float64 (NaN where absent), flags bool, names str.")
      .def_readonly("summary", &Sweep::summary, "summary.json: per condition, successes and their interval, speeds.")
      .def_readonly("planned", &Sweep::planned, "Trials of this run's share (0 when read back).")
      .def_readonly("skipped", &Sweep::skipped, "Trials already in the directory, not run again.")
      .def_readonly("ran", &Sweep::ran, "Trials this call ran.")
      .def_readonly("damaged_lines", &Sweep::damaged_lines, "trials.jsonl's lines that were not whole records.");

  m.def("sweep", &run_sweep, py::arg("experiment"), py::arg("out"), py::arg("jobs") = 0, py::arg("progress") = false,
        "Runs the experiment's unfinished trials into out on jobs threads (0: every core), as `scarab sweep "
        "FILE --out DIR --jobs N` does: an interrupted sweep resumes, a directory of another experiment is refused.");
  m.def("load_sweep", &load_sweep, py::arg("out"), "A sweep's directory read back: nothing runs, nothing is written.");
  m.def("records_table", &records_table_of_dicts, py::arg("records"),
        "Records (dicts as Sweep.records or Trial.record) as numpy columns by dotted key.");
  m.def(
      "report",
      [](const std::string& dir, const std::string& trial) {
        py::gil_scoped_release free_python;
        return scarab::app::write_report(dir, trial);
      },
      py::arg("dir"), py::arg("trial") = "",
      "`scarab report DIR [--trial ID]`: dir/report/ (index.html, report.md, figures) beside the paper's numbers; "
      "returns the replayed trial's id.");

  py::class_<BusEmulator>(m, "BusEmulator",
                          "`scarab robot emulate`: the robot file's servos (XM430, Protocol 2.0) on a "
                          "pseudo-terminal, to try the hardware path without a robot. A context manager.")
      .def(py::init<const ex::Scenario&, long>(), py::arg("scenario"), py::arg("wire_baud") = 0)
      .def_property_readonly("device", &BusEmulator::device, "The device to open, e.g. /dev/pts/7.")
      .def("close", &BusEmulator::close)
      .def("__enter__", [](BusEmulator& b) -> BusEmulator& { return b; }, py::return_value_policy::reference)
      .def("__exit__", [](BusEmulator& b, py::args) { b.close(); });
  m.def("robot_run", &robot_run, py::arg("scenario"), py::arg("port") = "", py::arg("imu") = "",
        py::arg("duration_s") = 0.0, py::arg("task") = "run", py::arg("log_dir") = "", py::arg("dry_run") = false,
        "`scarab robot run` (task='pose': `robot pose`) on the bus at port (default: the robot file's), the IMU "
        "from imu (udp:PORT or serial:DEV[:BAUD]): settings written and read back, torque on, the posture, the "
        "60 Hz gait for duration_s (0: until Ctrl-C), back to the posture. dry_run suppresses every write to the "
        "servos. Returns the report (exit_code 0, or 3 on a hardware fault with its reason; the log's record when "
        "log_dir is given). Bad input raises ConfigError before anything moves.");

  m.def("run", &run, py::arg("scenario"), py::arg("seed") = py::none(),
        "Runs one trial of the scenario (at its seed, or this one): the trial `scarab run` runs.");
  m.attr("tasks") = std::vector<std::string>(scarab::config::kTaskNames.begin(), scarab::config::kTaskNames.end());
}
