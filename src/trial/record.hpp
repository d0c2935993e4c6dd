#pragma once
// One typed record of a trial (TrialRecord: its identity and its
// TrialResult), listed once by visit_fields and written and read through
// that list as result.json, as a line of a sweep's trials.jsonl, and by
// everything that reads them (summaries, claims). A key is spelled only in
// a visit_fields here; the Python report reads the keys through
// scripts/scarab_report/records.py, which a test checks against a record
// this code writes.
#include <nlohmann/json.hpp>

#include <array>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "trial/trial.hpp"

namespace scarab::experiments {

/// The record's schema: raised whenever a key is added, renamed or removed.
/// 6: ended_by (the monitor that ended the trial), failure_signals'
/// ball_legs_on_ground_share and ball_legs_on_ball_share (a robot standing
/// on the ground has lost the ball, 2026-12-18); 5: the
/// robot's name and legs (name, side, role, phase group: the keys of every
/// per-leg value), the condition's object; 4: the task and body_distance_m, the failures fell_over and stalled
/// (walking); 3: the wall's spread bound (parallel_spread_deg), imu_hold_steps and the
/// failure imu_lost; 2: failure_signals, the wall's window rule, schema and
/// identity in every record (2026-12-17); 1 (implicit): before.
inline constexpr int kTrialRecordSchema = 6;

/// The condition a trial ran in, by the names of its levels.
struct TrialCondition {
  /// ball: the object's kind (soft, rigid) or none; object: ball, cylinder
  /// or none.
  std::string ball, terrain, legs, controller, object = "ball";
};

struct TrialRecord {
  int schema = kTrialRecordSchema;
  /// A sweep's trial id ("condition#seed") and condition name; "" for a
  /// single run.
  std::string id;
  std::string condition_name;
  /// The task's name (config::kTaskNames).
  std::string task = "rolling";
  /// The robot file's robot (RobotDescription::name).
  std::string robot = "ALPHA";
  long seed = 0;
  TrialCondition condition;
  TrialResult result;
  /// Wall-clock seconds the trial took: the one value that does not replay.
  double wall_time_s = 0.0;
};

/// The record of a trial's outcome (id and condition name empty).
TrialRecord make_record(const TrialOutcome& outcome, double wall_time_s);

/// A record that does not follow the schema: names the key and what was
/// expected.
struct RecordError : std::runtime_error {
  using std::runtime_error::runtime_error;
};
/// A record of another schema (the whole file is another program's, not one
/// damaged line).
struct SchemaError : RecordError {
  using RecordError::RecordError;
};


nlohmann::json record_to_json(const TrialRecord& record);
/// Throws RecordError naming `source` and the key (a missing key, a wrong
/// type), SchemaError for another schema.
TrialRecord record_from_json(const nlohmann::json& j, const std::string& source);

// ---- the visitors (writer and reader of JSON) -----------------------------

class JsonRecordWriter {
 public:
  explicit JsonRecordWriter(nlohmann::json& out) : stack_{&out} {}
  void number(std::string_view key, const double& v);
  void integer(std::string_view key, const long& v) { top()[std::string(key)] = v; }
  void integer(std::string_view key, const int& v) { top()[std::string(key)] = v; }
  void boolean(std::string_view key, const bool& v) { top()[std::string(key)] = v; }
  void text(std::string_view key, const std::string& v) { top()[std::string(key)] = v; }
  void optional_number(std::string_view key, const std::optional<double>& v);
  /// The robot's legs, a list in its order; every legs() after it is keyed
  /// by their names.
  void leg_list(std::string_view key, const std::vector<LegSpec>& legs);
  void legs(std::string_view key, const PerLeg<double>& v);
  void numbers(std::string_view key, const std::vector<double>& v);
  void counts(std::string_view key, const std::vector<long>& v) { top()[std::string(key)] = v; }
  /// An enum by its names; `none` is written as null.
  template <class Enum, std::size_t N>
  void choice_or_null(std::string_view key, const Enum& v, const std::array<std::string_view, N>& names, Enum none) {
    top()[std::string(key)] = v == none ? nlohmann::json(nullptr)
                                        : nlohmann::json(std::string(names[static_cast<std::size_t>(v)]));
  }
  template <class Fn>
  void section(std::string_view key, Fn&& visit_children) {
    nlohmann::json& child = top()[std::string(key)] = nlohmann::json::object();
    stack_.push_back(&child);
    visit_children();
    stack_.pop_back();
  }
  /// A section present only when the value is (absent: no key at all).
  template <class T, class Fn>
  void optional_section(std::string_view key, std::optional<T>& v, Fn&& visit_children) {
    if (v) section(key, [&] { visit_children(*v); });
  }

 private:
  nlohmann::json& top() { return *stack_.back(); }
  std::vector<nlohmann::json*> stack_;
  std::vector<std::string> leg_names_;
};

class JsonRecordReader {
 public:
  JsonRecordReader(const nlohmann::json& in, std::string source) : source_(std::move(source)), stack_{&in} {}
  /// A number; null reads as NaN (JSON has no NaN: a NaN is written as null).
  void number(std::string_view key, double& v);
  void integer(std::string_view key, long& v);
  void integer(std::string_view key, int& v);
  void boolean(std::string_view key, bool& v);
  void text(std::string_view key, std::string& v);
  void optional_number(std::string_view key, std::optional<double>& v);
  void leg_list(std::string_view key, std::vector<LegSpec>& legs);
  void legs(std::string_view key, PerLeg<double>& v);
  void numbers(std::string_view key, std::vector<double>& v);
  void counts(std::string_view key, std::vector<long>& v);
  template <class Enum, std::size_t N>
  void choice_or_null(std::string_view key, Enum& v, const std::array<std::string_view, N>& names, Enum none) {
    const nlohmann::json& j = at(key);
    if (j.is_null()) {
      v = none;
      return;
    }
    if (j.is_string()) {
      for (std::size_t k = 0; k < N; ++k) {
        if (names[k] == j.get<std::string>()) {
          v = static_cast<Enum>(k);
          return;
        }
      }
    }
    fail(key, "expected null or one of the names");
  }
  template <class Fn>
  void section(std::string_view key, Fn&& visit_children) {
    const nlohmann::json& child = at(key);
    if (!child.is_object()) fail(key, "expected an object");
    path_.push_back(std::string(key));
    stack_.push_back(&child);
    visit_children();
    stack_.pop_back();
    path_.pop_back();
  }
  template <class T, class Fn>
  void optional_section(std::string_view key, std::optional<T>& v, Fn&& visit_children) {
    if (!top().contains(std::string(key))) {
      v.reset();
      return;
    }
    v.emplace();
    section(key, [&] { visit_children(*v); });
  }

 private:
  const nlohmann::json& top() const { return *stack_.back(); }
  const nlohmann::json& at(std::string_view key);
  [[noreturn]] void fail(std::string_view key, const std::string& what) const;
  std::string source_;
  std::vector<const nlohmann::json*> stack_;
  std::vector<std::string> path_;
  std::vector<std::string> leg_names_;
};

// ---- the field lists (the writer visits a copy) ---------------------------

template <class V>
void visit_fields(V& v, SupportPatterns& s) {
  v.number("tripod", s.tripod);
  v.number("atypical_tripod", s.atypical_tripod);
  v.number("other", s.other);
}

template <class V>
void visit_fields(V& v, FailureSignals& f) {
  v.number("max_abs_roll_deg", f.max_abs_roll_deg);
  v.number("end_roll_deg", f.end_roll_deg);
  v.number("end_pitch_deg", f.end_pitch_deg);
  v.number("pitch_change_deg", f.pitch_change_deg);
  v.number("ball_ahead_m", f.ball_ahead_m);
  v.number("ball_aside_m", f.ball_aside_m);
  v.number("time_off_ball_s", f.time_off_ball_s);
  v.number("ball_legs_on_ground_share", f.ball_legs_on_ground_share);
  v.number("ball_legs_on_ball_share", f.ball_legs_on_ball_share);
  v.boolean("body_on_ground", f.body_on_ground);
}

template <class V>
void visit_fields(V& v, ActivitySplit& a) {
  v.section("roc_activation_before_contact", [&] {
    v.number("roll", a.roll_before);
    v.number("pitch", a.pitch_before);
  });
  v.section("roc_activation_after_contact", [&] {
    v.number("roll", a.roll_after);
    v.number("pitch", a.pitch_after);
  });
}

template <class V>
void visit_fields(V& v, WallResult& w) {
  v.number("final_yaw_to_wall_deg", w.final_yaw_to_wall_deg);
  v.boolean("parallel", w.parallel);
  v.optional_number("parallel_time_s", w.parallel_time_s);
  v.boolean("parallel_by_hold", w.parallel_by_hold);
  v.optional_number("parallel_by_hold_time_s", w.parallel_by_hold_time_s);
  v.optional_number("contact_time_s", w.contact_time_s);
  v.number("window_s", w.window_s);
  v.number("hold_s", w.hold_s);
  v.number("parallel_tolerance_deg", w.tolerance_deg);
  v.number("parallel_spread_deg", w.max_spread_deg);
  v.optional_number("last_window_mean_deg", w.last_window_mean_deg);
  v.optional_number("last_window_spread_deg", w.last_window_spread_deg);
  v.numbers("yaw_to_wall_trace_deg", w.yaw_to_wall_trace_deg);
  v.number("trace_period_s", w.trace_period_s);
  v.optional_section("activity", w.activity, [&](auto& a) { visit_fields(v, a); });
}

/// The result's keys sit at the record's top level (result.json's layout).
template <class V>
void visit_fields(V& v, TrialResult& r) {
  v.boolean("success", r.success);
  v.choice_or_null("failure", r.failure, kFailureNames, Failure::None);
  v.choice_or_null("ended_by", r.ended_by, kTrialEndNames, TrialEnd::Running);
  v.text("failure_detail", r.failure_detail);
  v.section("failure_signals", [&] { visit_fields(v, r.failure_signals); });
  v.number("ball_distance_m", r.ball_distance_m);
  v.number("body_distance_m", r.body_distance_m);
  v.number("mean_speed_mps", r.mean_speed_mps);
  v.number("mean_speed_leg_lengths_per_s", r.mean_speed_leg_lengths_per_s);
  v.number("duration_s", r.duration_s);
  v.number("cost_of_transport", r.cost_of_transport);
  v.number("froude", r.froude);
  v.section("support_patterns", [&] { visit_fields(v, r.support); });
  v.section("roc_activation", [&] {
    v.number("roll", r.roll_activation);
    v.number("pitch", r.pitch_activation);
  });
  v.leg_list("legs", r.legs);
  v.legs("duty_factor", r.duty_factor);
  v.legs("stance_speed_mps", r.stance_speed_mps);
  v.legs("slip_speed_mps", r.slip_speed_mps);
  v.legs("ball_load_n", r.loads.ball_load_n);
  v.legs("ground_load_n", r.loads.ground_load_n);
  v.number("body_on_ball_share", r.loads.body_on_ball_share);
  v.legs("support_load_in_swing_n", r.loads.support_load_in_swing_n);
  v.legs("support_load_in_stance_n", r.loads.support_load_in_stance_n);
  v.section("orientation_histogram", [&] {
    v.number("bin_deg", r.orientation.bin_deg);
    v.number("low_deg", r.orientation.low_deg);
    v.counts("roll", r.orientation.roll);
    v.counts("pitch", r.orientation.pitch);
  });
  v.number("robot_mass_kg", r.robot_mass_kg);
  v.number("ball_mass_kg", r.ball_mass_kg);
  v.number("leg_length_m", r.leg_length_m);
  v.number("size_ratio", r.size_ratio);
  v.number("weight_ratio", r.weight_ratio);
  v.number("terrain_roughness_ratio", r.terrain_roughness_ratio);
  v.number("pitch_reference_deg", r.pitch_reference_deg);
  v.integer("imu_hold_steps", r.imu_hold_steps);
  v.optional_section("wall", r.wall, [&](auto& w) { visit_fields(v, w); });
}

template <class V>
void visit_fields(V& v, TrialRecord& t) {
  v.integer("schema", t.schema);
  v.text("id", t.id);
  v.text("condition_name", t.condition_name);
  v.text("task", t.task);
  v.text("robot", t.robot);
  v.integer("seed", t.seed);
  v.section("condition", [&] {
    v.text("ball", t.condition.ball);
    v.text("terrain", t.condition.terrain);
    v.text("legs", t.condition.legs);
    v.text("controller", t.condition.controller);
    v.text("object", t.condition.object);
  });
  visit_fields(v, t.result);
  v.number("wall_time_s", t.wall_time_s);
}

}  // namespace scarab::experiments
