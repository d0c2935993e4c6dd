// The extension _scarab of the Python package `scarab` (pybind11): the same
// scenario, checks, trial, sweep, report and robot session as the command
// line, from Python. Nothing is computed here: every call goes to the C++
// the command line runs, so a seed gives the record `scarab run` writes,
// bit for bit.
//
//   import scarab
//   s = scarab.Scenario(task="rolling")
//   s.world.terrain = "uneven"                # the checks of --set; scarab.ConfigError if bad
//   t = scarab.run(s, seed=1001)
//   t.record["success"], t.series("roll_deg")  # result.json's dict, numpy columns
//
// The package (apps/python/scarab/__init__.py) adds the parameters as
// attributes (scarab/_params.py) and gymnasium's registration (_gym.py);
// both only present what this module computes.
#include <cmath>
#include <string>
#include <vector>

#include "apps/commands.hpp"
#include "apps/python/module.hpp"
#include "config/task_files.hpp"
#include "config/yaml_io.hpp"
#include "sim/world.hpp"
#include "trial/record.hpp"

namespace scarab::python {

py::object from_json(const nlohmann::json& j) { return py::module_::import("json").attr("loads")(j.dump()); }

nlohmann::json to_json(const py::handle& value, const std::string& key) {
  if (value.is_none()) return nullptr;
  if (py::isinstance<py::bool_>(value)) return value.cast<bool>();
  if (py::isinstance<py::int_>(value)) {
    try {
      return value.cast<long long>();
    } catch (const py::cast_error&) {
      return value.cast<double>();  // beyond 64 bits
    }
  }
  if (py::isinstance<py::float_>(value)) {
    const double x = value.cast<double>();
    return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr);  // NaN as the records write it: null
  }
  if (py::isinstance<py::str>(value)) return value.cast<std::string>();
  if (py::isinstance<py::dict>(value)) {
    nlohmann::json out = nlohmann::json::object();
    for (const auto& [k, v] : value.cast<py::dict>()) {
      const std::string name = py::str(k).cast<std::string>();
      out[name] = to_json(v, key + "." + name);
    }
    return out;
  }
  if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value)) {
    nlohmann::json out = nlohmann::json::array();
    std::size_t k = 0;
    for (const py::handle& v : value) out.push_back(to_json(v, key + "[" + std::to_string(k++) + "]"));
    return out;
  }
  throw py::type_error(key + ": a record holds dicts, lists, numbers, text and None, not " +
                       py::str(value.get_type()).cast<std::string>());
}

long long int_argument(const py::handle& value, const std::string& name, long long min, long long max) {
  if (!py::isinstance<py::int_>(value) || py::isinstance<py::bool_>(value)) {
    throw py::type_error(name + ": an int, not " + py::str(value.get_type()).cast<std::string>());
  }
  const py::int_ number = py::reinterpret_borrow<py::int_>(value);
  const bool within = number >= py::int_(min) && number <= py::int_(max);  // Python's comparison: any size
  if (!within) {
    throw scarab::config::ConfigError(name + ": " + py::str(value).cast<std::string>() + " (allowed: " +
                                      std::to_string(min) + " to " + std::to_string(max) + ")");
  }
  return number.cast<long long>();
}

}  // namespace scarab::python

PYBIND11_MODULE(_scarab, m) {
  namespace sp = scarab::python;
  m.doc() = "scarab: the dung-beetle robot's neural loco-manipulation control (Leung, Gorb, Manoonpong 2024), "
            "its simulated trials, sweeps, records and robot path, from Python over the C++ core.";
  // Every bad value the command line refuses with exit 2 raises this: the
  // message names the source, the field and its allowed range.
  sp::py::register_exception<scarab::config::ConfigError>(m, "ConfigError", PyExc_ValueError);
  // What `scarab` refuses with exit 2 outside a parameter (a report's
  // directory without experiment.yaml, a trial id it does not have).
  sp::py::register_exception<scarab::app::UsageError>(m, "UsageError", PyExc_ValueError);
  // A results file that is not scarab's records (another schema).
  sp::py::register_exception<sp::ex::RecordError>(m, "RecordError", PyExc_ValueError);
  // MuJoCo refused the model or warned in a trial.
  sp::py::register_exception<scarab::sim::SimError>(m, "SimError", PyExc_RuntimeError);
  sp::bind_scenario(m);
  sp::bind_trial(m);
  sp::bind_sweep(m);
  sp::bind_robot(m);
  m.attr("tasks") = std::vector<std::string>(scarab::config::kTaskNames.begin(), scarab::config::kTaskNames.end());
  // What a foot touches, by its code (obs["contacts"], Trial.table).
  m.attr("foot_contacts") =
      std::vector<std::string>(scarab::sim::kFootContactNames.begin(), scarab::sim::kFootContactNames.end());
}
