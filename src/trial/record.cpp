#include "trial/record.hpp"

#include <cmath>

namespace scarab::experiments {

TrialRecord make_record(const TrialOutcome& o, double wall_time_s) {
  const Scenario& s = o.resolved;
  TrialRecord r;
  r.seed = s.seed;
  r.task = std::string(config::kTaskNames[static_cast<std::size_t>(s.task)]);
  r.robot = s.robot.name;
  const bool object = s.world.object != sim::ObjectKind::None;
  r.condition = {object ? std::string(sim::kBallKindNames[static_cast<std::size_t>(s.world.ball_kind)]) : "none",
                 std::string(sim::kTerrainKindNames[static_cast<std::size_t>(s.world.terrain_kind)]),
                 std::string(sim::kLegSetupNames[static_cast<std::size_t>(s.world.leg_setup)]),
                 std::string(kControllerVariantNames[static_cast<std::size_t>(s.controller.variant)]),
                 std::string(sim::kObjectKindNames[static_cast<std::size_t>(s.world.object)])};
  r.result = o.result;
  r.wall_time_s = wall_time_s;
  return r;
}

nlohmann::json record_to_json(const TrialRecord& record) {
  nlohmann::json j = nlohmann::json::object();
  TrialRecord copy = record;
  JsonRecordWriter writer(j);
  visit_fields(writer, copy);
  return j;
}


TrialRecord record_from_json(const nlohmann::json& j, const std::string& source) {
  if (!j.is_object()) throw RecordError(source + ": a trial record must be a JSON object");
  if (!j.contains("schema") || !j["schema"].is_number_integer() || j["schema"] != kTrialRecordSchema) {
    throw SchemaError(source + ": schema " + (j.contains("schema") ? j["schema"].dump() : std::string("1 (none given)")) +
                      ", this program reads schema " + std::to_string(kTrialRecordSchema) +
                      " (rerun the trials, or use the scarab that wrote them)");
  }
  TrialRecord r;
  JsonRecordReader reader(j, source);
  visit_fields(reader, r);
  return r;
}

void JsonRecordWriter::number(std::string_view key, const double& v) {
  top()[std::string(key)] = std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
}

void JsonRecordWriter::optional_number(std::string_view key, const std::optional<double>& v) {
  top()[std::string(key)] = v && std::isfinite(*v) ? nlohmann::json(*v) : nlohmann::json(nullptr);
}

void JsonRecordWriter::leg_list(std::string_view key, const std::vector<LegSpec>& legs) {
  nlohmann::json list = nlohmann::json::array();
  leg_names_.clear();
  for (const LegSpec& leg : legs) {
    list.push_back({{"name", leg.name},
                    {"side", std::string(kSideNames[static_cast<std::size_t>(leg.side)])},
                    {"role", std::string(name(leg.role))},
                    {"phase_group", leg.phase_group}});
    leg_names_.push_back(leg.name);
  }
  top()[std::string(key)] = list;
}

void JsonRecordWriter::legs(std::string_view key, const PerLeg<double>& v) {
  nlohmann::json legs = nlohmann::json::object();
  for (std::size_t l = 0; l < leg_names_.size() && l < kMaxLegs; ++l) {
    legs[leg_names_[l]] = std::isfinite(v[l]) ? nlohmann::json(v[l]) : nlohmann::json(nullptr);
  }
  top()[std::string(key)] = legs;
}

void JsonRecordWriter::numbers(std::string_view key, const std::vector<double>& v) {
  nlohmann::json list = nlohmann::json::array();
  for (double x : v) list.push_back(std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr));
  top()[std::string(key)] = list;
}

const nlohmann::json& JsonRecordReader::at(std::string_view key) {
  const auto it = top().find(std::string(key));
  if (it == top().end()) fail(key, "missing");
  return *it;
}

void JsonRecordReader::fail(std::string_view key, const std::string& what) const {
  std::string where;
  for (const std::string& p : path_) where += p + ".";
  throw RecordError(source_ + ": " + where + std::string(key) + ": " + what);
}

namespace {
double number_or_nan(const nlohmann::json& j, bool& ok) {
  ok = j.is_number() || j.is_null();
  return j.is_number() ? j.get<double>() : std::nan("");
}
}  // namespace

void JsonRecordReader::number(std::string_view key, double& v) {
  bool ok = false;
  v = number_or_nan(at(key), ok);
  if (!ok) fail(key, "expected a number");
}

void JsonRecordReader::integer(std::string_view key, long& v) {
  const nlohmann::json& j = at(key);
  if (!j.is_number_integer()) fail(key, "expected an integer");
  v = j.get<long>();
}

void JsonRecordReader::integer(std::string_view key, int& v) {
  long wide = 0;
  integer(key, wide);
  v = static_cast<int>(wide);
}

void JsonRecordReader::boolean(std::string_view key, bool& v) {
  const nlohmann::json& j = at(key);
  if (!j.is_boolean()) fail(key, "expected true or false");
  v = j.get<bool>();
}

void JsonRecordReader::text(std::string_view key, std::string& v) {
  const nlohmann::json& j = at(key);
  if (!j.is_string()) fail(key, "expected a string");
  v = j.get<std::string>();
}

void JsonRecordReader::optional_number(std::string_view key, std::optional<double>& v) {
  const nlohmann::json& j = at(key);
  if (j.is_null()) {
    v.reset();
  } else if (j.is_number()) {
    v = j.get<double>();
  } else {
    fail(key, "expected a number or null");
  }
}

namespace {
template <class Enum, std::size_t N>
bool enum_of(const nlohmann::json& j, const std::array<std::string_view, N>& names, Enum& out) {
  if (!j.is_string()) return false;
  for (std::size_t k = 0; k < N; ++k) {
    if (names[k] == j.get<std::string>()) {
      out = static_cast<Enum>(k);
      return true;
    }
  }
  return false;
}
}  // namespace

void JsonRecordReader::leg_list(std::string_view key, std::vector<LegSpec>& legs) {
  const nlohmann::json& j = at(key);
  if (!j.is_array() || j.empty() || j.size() > kMaxLegs) {
    fail(key, "expected a list of 1 to " + std::to_string(kMaxLegs) + " legs");
  }
  legs.clear();
  leg_names_.clear();
  for (const nlohmann::json& e : j) {
    LegSpec leg;
    const bool ok = e.is_object() && e.contains("name") && e["name"].is_string() && e.contains("side") &&
                    enum_of(e["side"], kSideNames, leg.side) && e.contains("role") &&
                    enum_of(e["role"], kLegGroupNames, leg.role) && e.contains("phase_group") &&
                    e["phase_group"].is_number_integer();
    if (!ok) fail(key, "expected {name, side (left|right), role (front|middle|hind), phase_group} per leg");
    leg.name = e["name"].get<std::string>();
    leg.phase_group = e["phase_group"].get<int>();
    legs.push_back(leg);
    leg_names_.push_back(leg.name);
  }
}

void JsonRecordReader::legs(std::string_view key, PerLeg<double>& v) {
  const nlohmann::json& j = at(key);
  if (!j.is_object()) fail(key, "expected an object of the robot's legs");
  for (std::size_t l = 0; l < leg_names_.size(); ++l) {
    const auto it = j.find(leg_names_[l]);
    bool ok = false;
    if (it != j.end()) v[l] = number_or_nan(*it, ok);
    if (!ok) fail(key, "expected a number for leg " + leg_names_[l]);
  }
}

void JsonRecordReader::numbers(std::string_view key, std::vector<double>& v) {
  const nlohmann::json& j = at(key);
  if (!j.is_array()) fail(key, "expected a list of numbers");
  v.clear();
  for (const nlohmann::json& x : j) {
    bool ok = false;
    v.push_back(number_or_nan(x, ok));
    if (!ok) fail(key, "expected a list of numbers");
  }
}

void JsonRecordReader::counts(std::string_view key, std::vector<long>& v) {
  const nlohmann::json& j = at(key);
  if (!j.is_array()) fail(key, "expected a list of counts");
  v.clear();
  for (const nlohmann::json& x : j) {
    if (!x.is_number_integer()) fail(key, "expected a list of counts");
    v.push_back(x.get<long>());
  }
}

}  // namespace scarab::experiments
