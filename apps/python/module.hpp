#pragma once
// The extension _scarab (pybind11), split by what it binds: scenarios
// (py_scenario.cpp), trials and the environment (py_trial.cpp), sweeps and
// the report (py_sweep.cpp), the robot path (py_robot.cpp). Nothing is
// computed here: every call goes to the C++ the command line runs, so a
// seed gives the record `scarab run` writes, bit for bit.
#include <nlohmann/json.hpp>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <string>

#include "trial/scenario.hpp"

namespace scarab::python {

namespace py = pybind11;
namespace ex = scarab::experiments;

void bind_scenario(py::module_& m);
void bind_trial(py::module_& m);
void bind_sweep(py::module_& m);
void bind_robot(py::module_& m);

/// A seed through the scenario's own check (0 .. 2^31 - 1); TypeError for
/// anything but an int.
void set_seed(ex::Scenario& s, const py::handle& seed);

/// JSON (a record) as Python objects, and Python objects (dicts, lists,
/// numbers, text, None; NaN as null) as JSON; TypeError naming the key of
/// anything else.
py::object from_json(const nlohmann::json& j);
nlohmann::json to_json(const py::handle& value, const std::string& key);

/// An int argument of any size within [min, max]: TypeError for anything but
/// an int, config::ConfigError naming `name` and the range otherwise.
long long int_argument(const py::handle& value, const std::string& name, long long min, long long max);


}  // namespace scarab::python
