// Scenarios from Python: the struct the command line resolves, read and
// set by dotted key with the checks of --set, its field list (kind, unit,
// range) for the package's attributes (scarab/_params.py).
#include <sstream>
#include <string>
#include <vector>

#include "apps/python/module.hpp"
#include "config/field_list.hpp"
#include "config/yaml_io.hpp"

namespace scarab::python {
namespace {

/// A value for --set's KEY=VALUE from a Python scalar (bool before int:
/// Python's bool is an int; an int as Python writes it, of any size, so
/// that the range check names it).
std::string override_text(const py::handle& value) {
  if (py::isinstance<py::bool_>(value)) return value.cast<bool>() ? "true" : "false";
  if (py::isinstance<py::int_>(value)) return py::str(value).cast<std::string>();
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
void set_override(ex::Scenario& s, const std::string& key, const py::handle& value) {
  ex::Scenario changed = s;
  const std::string assignment = key + "=" + override_text(value);
  try {
    ex::apply_override(changed, assignment);
  } catch (const scarab::config::ConfigError& e) {
    // The command line's message begins "--set KEY=VALUE: "; from Python
    // the field and its range follow "Scenario.set: ".
    const std::string prefix = "--set " + assignment + ": ";
    const std::string message = e.what();
    if (message.rfind(prefix, 0) != 0) throw;
    throw scarab::config::ConfigError("Scenario.set: " + message.substr(prefix.size()));
  }
  s = std::move(changed);
}

void set_value(ex::Scenario& s, const std::string& key, const py::handle& value) {
  if (key == "seed") set_seed(s, value);
  else set_override(s, key, value);
}

ex::Scenario make_scenario(const std::string& task, const std::string& robot, const std::string& file) {
  ex::Scenario s = ex::default_scenario();
  if (!task.empty()) ex::apply_override(s, "task=" + task);
  if (!file.empty()) ex::read_scenario_file(s, file);
  if (!robot.empty()) ex::set_robot_file(s, robot);
  ex::check_scenario(s, "scarab.Scenario");
  return s;
}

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

py::list leg_specs(const ex::Scenario& s) {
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
}

std::vector<std::string> leg_names(const ex::Scenario& s) {
  std::vector<std::string> names;
  for (const scarab::LegSpec& leg : s.robot.legs) names.push_back(leg.name);
  return names;
}

ex::Scenario from_dict(const py::dict& d) {
  const std::string text = py::module_::import("yaml").attr("safe_dump")(d).cast<std::string>();
  return ex::scenario_from_yaml(text, "scarab.Scenario.from_dict");
}

}  // namespace

void set_seed(ex::Scenario& s, const py::handle& seed) {
  if (!py::isinstance<py::int_>(seed) || py::isinstance<py::bool_>(seed)) throw py::type_error("seed: an int");
  set_override(s, "seed", seed);
}

void bind_scenario(py::module_& m) {
  py::class_<ex::Scenario>(m, "Scenario",
                           "A whole trial's parameters (world, controller, trial, robot, task, seed): the struct the "
                           "command line resolves and config.yaml holds. Its fields are attributes (s.world.terrain).")
      .def(py::init(&make_scenario), py::arg("task") = "", py::arg("robot") = "", py::arg("file") = "",
           "The defaults, then the task's preset (rolling, walking), a scenario or controller file and a robot "
           "file, as `scarab run --task T --scenario F --robot R` reads them.")
      .def_static(
          "from_yaml", [](const std::string& text) { return ex::scenario_from_yaml(text, "scarab.Scenario.from_yaml"); },
          py::arg("text"), "A scenario from a config.yaml's text (over the defaults).")
      .def_static("from_dict", &from_dict, py::arg("values"),
                  "A scenario from a dict as to_dict() gives it, or any part of one (over the defaults).")
      .def("set", &set_value, py::arg("key"), py::arg("value"),
           "Sets one value by its dotted key, with the checks of `--set KEY=VALUE` (ConfigError naming the field "
           "and its range). A task (`task`) or robot file (`robot_file`) resets what it presets.")
      .def("__setitem__", &set_value)
      .def("__getitem__", &lookup)
      .def("copy", [](const ex::Scenario& s) { return s; }, "An independent copy.")
      .def("__copy__", [](const ex::Scenario& s) { return s; })
      .def("__deepcopy__", [](const ex::Scenario& s, const py::dict&) { return s; })
      .def("to_yaml", &ex::scenario_to_yaml, "The resolved scenario as config.yaml writes it (replays the trial).")
      .def("to_dict", &scenario_dict, "The resolved scenario as a dict.")
      .def("fields", &fields, py::arg("prefix") = "",
           "Every field (whose key begins with prefix): its dotted key, kind, unit and allowed range or names (the "
           "list the YAML reader checks).")
      // task, seed, world, controller, trial, robot: attributes from the
      // field list (scarab/_params.py).
      .def_property_readonly("legs", &leg_names,
                             "The robot file's legs, in its order (the joints' order: BC, CF, FT of each).")
      .def_property_readonly("leg_specs", &leg_specs, "Each leg's name, side, role (front, middle, hind) and phase group.")
      .def_property_readonly(
          "has_object", [](const ex::Scenario& s) { return s.world.object != scarab::sim::ObjectKind::None; },
          "Whether the world holds an object to roll (a ball or a cylinder; not in walking).");
}

}  // namespace scarab::python
