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
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "config/field_list.hpp"
#include "config/task_files.hpp"
#include "config/yaml_io.hpp"
#include "trial/record.hpp"
#include "trial/results.hpp"
#include "trial/scenario.hpp"
#include "trial/trial.hpp"

namespace py = pybind11;
namespace ex = scarab::experiments;

namespace {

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

py::object lookup(const ex::Scenario& s, const std::string& key) {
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
};

Trial trial_of(const ex::TrialOutcome& outcome) {
  Trial t;
  const nlohmann::json record = ex::record_to_json(ex::make_record(outcome, 0.0));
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
  {
    py::gil_scoped_release free_python;  // a trial is seconds of C++: other Python threads run meanwhile
    outcome = ex::run_trial(s);
  }
  return trial_of(outcome);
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
py::dict observation_of(const scarab::sim::World& w, std::size_t joint_count) {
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
  py::dict obs;
  obs["orientation_deg"] = orientation;  // roll (right side down > 0), pitch (head up > 0), yaw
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
    a.kind = kind_;
    if (kind_ != scarab::ActionKind::None) {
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
    return trial_of(runner_->outcome());
  }
  std::size_t joint_count() const { return scenario_.robot.leg_joint_count(); }

 private:
  py::dict observation() const { return observation_of(runner_->world(), joint_count()); }
  py::dict info() const {
    py::dict d;
    const auto& samples = runner_->samples();
    d["time_s"] = samples.empty() ? 0.0 : samples.back().time_s;
    d["distance_m"] = runner_->task_distance_m();
    d["ended"] = runner_->finished();  // true already at reset if the settling failed (a MuJoCo warning)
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

py::list fields(ex::Scenario& s) {
  py::list out;
  for (const scarab::config::FieldInfo& f : scarab::config::list_fields(s)) {
    py::dict d;
    d["key"] = f.key;
    d["kind"] = f.kind;
    if (f.kind == "number" || f.kind == "integer" || f.kind == "vector") {
      d["min"] = f.min;
      d["max"] = f.max;
    }
    if (f.kind == "choice") d["choices"] = f.choices;
    out.append(d);
  }
  return out;
}

}  // namespace

PYBIND11_MODULE(scarab, m) {
  m.doc() = "scarab: the dung-beetle robot's neural loco-manipulation control (Leung, Gorb, Manoonpong 2024), "
            "its simulated trials and records, from Python over the C++ core.";
  // Every bad value the command line refuses with exit 2 raises this: the
  // message names the source, the field and its allowed range.
  py::register_exception<scarab::config::ConfigError>(m, "ConfigError", PyExc_ValueError);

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
      .def(
          "set", &set_value,
          py::arg("key"), py::arg("value"),
          "Sets one value by its dotted key, with the checks of `--set KEY=VALUE` (ConfigError naming the field "
          "and its range). A task (`task`) or robot file (`robot_file`) resets what it presets.")
      .def("__setitem__", &set_value)
      .def("__getitem__", [](const ex::Scenario& s, const std::string& key) { return lookup(s, key); })
      .def("to_yaml", [](const ex::Scenario& s) { return ex::scenario_to_yaml(s); },
           "The resolved scenario as config.yaml writes it (replays the trial).")
      .def("to_dict", [](const ex::Scenario& s) { return scenario_dict(s); }, "The resolved scenario as a dict.")
      .def("fields", &fields,
           "Every field: its dotted key, kind and allowed range or names (the list the YAML reader checks).")
      .def_property(
          "seed", [](const ex::Scenario& s) { return s.seed; }, [](ex::Scenario& s, const py::handle& seed) { set_seed(s, seed); })
      .def_property_readonly("task", [](const ex::Scenario& s) {
        return std::string(scarab::config::kTaskNames[static_cast<std::size_t>(s.task)]);
      })
      .def_property_readonly("robot", [](const ex::Scenario& s) { return s.robot.name; })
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
      .def("series", &series, py::arg("name"), "One column of the time series (a view, no copy).");

  py::class_<Env>(m, "Env",
                  "The trial one control step at a time (Gymnasium's conventions): reset(seed) -> (observation, "
                  "info); step(action) -> (observation, reward, terminated, truncated, info). action='offsets' adds "
                  "its values to the controller's joint targets, 'goals' replaces them, 'none' ignores them; the "
                  "safety guard passes every goal. Reward: the task's distance gained this step, m.")
      .def(py::init<const ex::Scenario&, const std::string&>(), py::arg("scenario"), py::arg("action") = "offsets")
      .def("reset", &Env::reset, py::arg("seed") = py::none())
      .def("step", &Env::step, py::arg("action") = py::none())
      .def("outcome", &Env::outcome, "The trial so far as run() gives it (record, time series).")
      .def_property_readonly("action_size", &Env::joint_count, "One value per joint (rad), leg-major.");

  m.def("run", &run, py::arg("scenario"), py::arg("seed") = py::none(),
        "Runs one trial of the scenario (at its seed, or this one): the trial `scarab run` runs.");
  m.attr("tasks") = std::vector<std::string>(scarab::config::kTaskNames.begin(), scarab::config::kTaskNames.end());
}
