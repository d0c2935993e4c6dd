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

Trial run(const ex::Scenario& scenario, py::object seed) {
  ex::Scenario s = scenario;
  if (!seed.is_none()) s.seed = seed.cast<long>();
  ex::TrialOutcome outcome;
  {
    py::gil_scoped_release free_python;  // a trial is seconds of C++: other Python threads run meanwhile
    outcome = ex::run_trial(s);
  }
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
  t.summary = ex::trial_summary(outcome);
  t.resolved = outcome.resolved;
  return t;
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
          "set", [](ex::Scenario& s, const std::string& key, const py::handle& value) {
            ex::apply_override(s, key + "=" + override_text(value));
          },
          py::arg("key"), py::arg("value"),
          "Sets one value by its dotted key, with the checks of `--set KEY=VALUE` (ConfigError naming the field "
          "and its range). A task (`task`) or robot file (`robot_file`) resets what it presets.")
      .def("__setitem__", [](ex::Scenario& s, const std::string& key, const py::handle& value) {
        ex::apply_override(s, key + "=" + override_text(value));
      })
      .def("__getitem__", [](const ex::Scenario& s, const std::string& key) { return lookup(s, key); })
      .def("to_yaml", [](const ex::Scenario& s) { return ex::scenario_to_yaml(s); },
           "The resolved scenario as config.yaml writes it (replays the trial).")
      .def("to_dict", [](const ex::Scenario& s) { return scenario_dict(s); }, "The resolved scenario as a dict.")
      .def("fields", &fields,
           "Every field: its dotted key, kind and allowed range or names (the list the YAML reader checks).")
      .def_property(
          "seed", [](const ex::Scenario& s) { return s.seed; }, [](ex::Scenario& s, long seed) { s.seed = seed; })
      .def_property_readonly("task", [](const ex::Scenario& s) {
        return std::string(scarab::config::kTaskNames[static_cast<std::size_t>(s.task)]);
      })
      .def_property_readonly("robot", [](const ex::Scenario& s) { return s.robot.name; })
      .def_property_readonly("legs", [](const ex::Scenario& s) {
        std::vector<std::string> names;
        for (const scarab::LegSpec& leg : s.robot.legs) names.push_back(leg.name);
        return names;
      });

  py::class_<Trial>(m, "Trial", "A finished trial: its record and its time series.")
      .def_readonly("record", &Trial::record, "result.json's content as a dict (wall_time_s 0).")
      .def_readonly("columns", &Trial::columns, "The time series' column names (timeseries.csv's header).")
      .def_readonly("table", &Trial::table, "The time series, samples x columns, float64 (contacts as codes: "
                                            "0 none, 1 ground, 2 ball).")
      .def_readonly("summary", &Trial::summary, "The lines `scarab run` prints.")
      .def_readonly("scenario", &Trial::resolved, "The resolved scenario (config.yaml's).")
      .def("series", &series, py::arg("name"), "One column of the time series (a view, no copy).");

  m.def("run", &run, py::arg("scenario"), py::arg("seed") = py::none(),
        "Runs one trial of the scenario (at its seed, or this one): the trial `scarab run` runs.");
  m.attr("tasks") = std::vector<std::string>(scarab::config::kTaskNames.begin(), scarab::config::kTaskNames.end());
}
