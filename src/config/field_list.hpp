#pragma once
// Every field of a parameter struct, as its visit_fields() lists it: the
// dotted key, its kind and its allowed range or names. The same list the
// YAML reader checks against, so a tool (the Python module's docstrings,
// its `fields()`) shows exactly the ranges a file is held to.
#include <array>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace scarab::config {

/// A field's unit from its key's suffix, the project's naming rule (a
/// length is `_m`, a stiffness `_nm_per_rad`): "" for a count, a name, a
/// weight or a servo's raw register value.
inline std::string_view unit_of_field(std::string_view key) {
  // Longest suffixes first: "_nm_per_rad" before "_rad".
  static constexpr std::array<std::pair<std::string_view, std::string_view>, 20> kUnits = {{
      {"_nms_per_rad", "N m s/rad"}, {"_nm_per_rad", "N m/rad"}, {"_rad_per_deg", "rad/deg"},
      {"_kgm2", "kg m^2"},           {"_radps", "rad/s"},        {"_mps2", "m/s^2"},
      {"_radii", "ball radii"},      {"_steps", "control steps"}, {"_mps", "m/s"},
      {"_rad", "rad"},               {"_deg", "deg"},            {"_kg", "kg"},
      {"_hz", "Hz"},                 {"_ms", "ms"},              {"_nm", "N m"},
      {"_m", "m"},                   {"_s", "s"},                {"_n", "N"},
      {"_v", "V"},                   {"_c", "degC"},
  }};
  for (const auto& [suffix, unit] : kUnits) {
    if (key.size() > suffix.size() && key.substr(key.size() - suffix.size()) == suffix) return unit;
  }
  return {};
}

struct FieldInfo {
  std::string key;                   // "world.ball_params.mass_kg"
  std::string kind;                  // number, integer, boolean, text, choice, vector
  double min = 0.0, max = 0.0;       // number, integer, vector: the closed range
  std::vector<std::string> choices;  // choice: the allowed names
  std::string unit;                  // unit_of_field(key): "m", "rad/deg", "" (none)
};

class FieldLister {
 public:
  template <class Fn>
  void section(std::string_view key, Fn&& visit_children) {
    path_.emplace_back(key);
    visit_children();
    path_.pop_back();
  }
  void number(std::string_view key, double&, double min, double max) { add(key, "number", min, max); }
  void integer(std::string_view key, int&, int min, int max) { add(key, "integer", min, max); }
  void integer(std::string_view key, long&, long min, long max) {
    add(key, "integer", static_cast<double>(min), static_cast<double>(max));
  }
  void boolean(std::string_view key, bool&) { add(key, "boolean", 0, 1); }
  void text(std::string_view key, std::string&) { add(key, "text", 0, 0); }
  template <class Enum, std::size_t N>
  void choice(std::string_view key, Enum&, const std::array<std::string_view, N>& names) {
    add(key, "choice", 0, 0);
    for (std::string_view n : names) fields.back().choices.emplace_back(n);
  }
  template <std::size_t N>
  void vector(std::string_view key, std::array<double, N>&, double min, double max) {
    add(key, "vector", min, max);
  }
  template <class T>
  void entries(std::string_view key, std::vector<T>& items) {
    for (T& item : items) {
      section(key, [&] { section(item.name, [&] { visit_fields(*this, item); }); });
    }
  }

  std::vector<FieldInfo> fields;

 private:
  void add(std::string_view key, const char* kind, double min, double max) {
    std::string full;
    for (const std::string& p : path_) full += p + ".";
    fields.push_back({full + std::string(key), kind, min, max, {}, std::string(unit_of_field(key))});
  }
  std::vector<std::string> path_;
};

/// The fields of `value` (a struct with visit_fields), in their order.
template <class T>
std::vector<FieldInfo> list_fields(T& value) {
  FieldLister lister;
  visit_fields(lister, value);
  return lister.fields;
}

}  // namespace scarab::config
