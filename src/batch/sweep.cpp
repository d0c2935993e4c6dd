#include "batch/sweep.hpp"

#include <fcntl.h>
#include <cerrno>
#include <sys/file.h>
#include <unistd.h>

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <mutex>
#include <set>

#include "analysis/claims.hpp"
#include "analysis/statistics.hpp"
#include "config/yaml_io.hpp"
#include "trial/results.hpp"
#include "hw/realtime_clock.hpp"

namespace scarab::experiments {

using config::ConfigError;

namespace {

std::string scalar_text(const YAML::Node& node, const std::string& source, const std::string& where) {
  if (!node.IsScalar()) throw ConfigError(source + ": " + where + ": expected a single value");
  return node.Scalar();
}

std::vector<std::string> overrides_of(const YAML::Node& map, const std::string& source,
                                      const std::string& where) {
  std::vector<std::string> out;
  if (!map || map.IsNull()) return out;
  if (!map.IsMap()) throw ConfigError(source + ": " + where + ": expected a mapping of KEY: VALUE");
  config::check_keys(map, source, where);  // a key set twice would apply twice, the last winning unseen
  for (const auto& kv : map) {
    const std::string key = kv.first.as<std::string>();
    std::string value = scalar_text(kv.second, source, where + "." + key);
    if (key == "robot_file" && !value.empty() && std::filesystem::path(value).is_relative()) {
      // The experiment file's neighbour (as a scenario file's), made absolute
      // so that the resolved experiment resumes from anywhere.
      value = std::filesystem::absolute(std::filesystem::path(source).parent_path() / value).lexically_normal().string();
    }
    out.push_back(key + "=" + value);
  }
  return out;
}

/// The summary's mean: none (NaN, JSON null) for a condition without values
/// (e.g. no success, whose speed is not 0 but not there).
double mean_or_none(const std::vector<double>& v) {
  return v.empty() ? std::numeric_limits<double>::quiet_NaN() : mean(v);
}

double stddev(const std::vector<double>& v) {
  if (v.size() < 2) return 0.0;
  const double m = mean(v);
  double s = 0.0;
  for (double x : v) s += (x - m) * (x - m);
  return std::sqrt(s / (v.size() - 1));
}

nlohmann::json stats(const std::vector<double>& v) {
  // No value: neither mean nor spread (null); one value: no spread (0).
  const double spread = v.empty() ? std::numeric_limits<double>::quiet_NaN() : stddev(v);
  return {{"mean", mean_or_none(v)}, {"std", spread}, {"n", v.size()}};
}

}  // namespace

Experiment load_experiment(const std::string& path) {
  const YAML::Node doc = config::load_yaml_file(path);
  if (!doc.IsMap()) throw ConfigError(path + ": the file must hold a mapping");
  Experiment e;
  const std::set<std::string> known = {"name", "trials", "first_seed", "set", "factors"};
  config::check_keys(doc, path, "", &known);
  config::YamlReader reader(doc, path, "");
  reader.text("name", e.name);
  reader.integer("trials", e.trials, 1, kMaxTrialsPerCondition);
  reader.integer("first_seed", e.first_seed, 0L, kMaxSeed);
  check_trial_seeds(e.trials, e.first_seed, path);
  e.base = overrides_of(doc["set"], path, "set");
  const YAML::Node factors = doc["factors"];
  if (!factors || !factors.IsMap() || factors.size() == 0) {
    throw ConfigError(path + ": factors: expected a mapping of factors, each a mapping of levels");
  }
  config::check_keys(factors, path, "factors");
  std::vector<ExperimentCondition> conditions = {{"", {}, {}, {}}};
  for (const auto& factor : factors) {
    const std::string fname = factor.first.as<std::string>();
    if (!factor.second.IsMap() || factor.second.size() == 0) {
      throw ConfigError(path + ": factors." + fname + ": expected a mapping of levels");
    }
    config::check_keys(factor.second, path, "factors." + fname);  // a level twice: two conditions of one name
    std::vector<ExperimentCondition> next;
    for (const auto& partial : conditions) {
      for (const auto& level : factor.second) {
        const std::string lname = level.first.as<std::string>();
        // '#' joins a condition's name and a seed in a trial's id.
        if (lname.empty() || lname.find('#') != std::string::npos) {
          throw ConfigError(path + ": factors." + fname + ": level '" + lname + "': a name must be non-empty, without '#'");
        }
        ExperimentCondition c = partial;
        c.name += (c.name.empty() ? "" : "/") + lname;
        for (auto& o : overrides_of(level.second, path, "factors." + fname + "." + lname)) c.overrides.push_back(o);
        next.push_back(std::move(c));
      }
    }
    conditions = std::move(next);
  }
  // Level names may hold '/' (NL/LCPG), so two products can join to one name:
  // their trials would share ids.
  std::set<std::string> names;
  for (const ExperimentCondition& c : conditions) {
    if (!names.insert(c.name).second) {
      throw ConfigError(path + ": factors: two conditions are both named '" + c.name +
                        "' (the levels' names joined by '/'; rename a level)");
    }
  }
  e.conditions = std::move(conditions);
  // Resolve every condition now: a bad key or value fails before any trial.
  for (std::size_t c = 0; c < e.conditions.size(); ++c) {
    try {
      scenario_for(e, {c, e.first_seed});
    } catch (const ConfigError& err) {
      throw ConfigError(path + ": condition " + e.conditions[c].name + ": " + err.what());
    }
  }
  return e;
}

std::string experiment_to_yaml(const Experiment& e) {
  YAML::Emitter out;
  out << YAML::BeginMap;
  out << YAML::Key << "name" << YAML::Value << e.name;
  out << YAML::Key << "trials" << YAML::Value << e.trials;
  out << YAML::Key << "first_seed" << YAML::Value << e.first_seed;
  out << YAML::Key << "set" << YAML::Value << YAML::BeginSeq;
  for (const auto& o : e.base) out << o;
  out << YAML::EndSeq;
  out << YAML::Key << "conditions" << YAML::Value << YAML::BeginSeq;
  for (std::size_t k = 0; k < e.conditions.size(); ++k) {
    const ExperimentCondition& c = e.conditions[k];
    out << YAML::BeginMap << YAML::Key << "name" << YAML::Value << c.name;
    out << YAML::Key << "set" << YAML::Value << YAML::BeginSeq;
    for (const auto& o : c.overrides) out << o;
    out << YAML::EndSeq;
    if (!c.scenario_yaml.empty()) out << YAML::Key << "scenario" << YAML::Value << YAML::Literal << c.scenario_yaml;
    out << YAML::Key << "resolved" << YAML::Value << resolved_fingerprint(e, k);
    out << YAML::EndMap;
  }
  out << YAML::EndSeq << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

Experiment experiment_from_yaml(const std::string& text, const std::string& source) {
  try {
    const YAML::Node doc = config::parse_yaml(text, source);
    // Written by experiment_to_yaml, but a file a user may edit: its keys as load_experiment checks them.
    static const std::set<std::string> kKnown = {"name", "trials", "first_seed", "set", "conditions"};
    static const std::set<std::string> kConditionKnown = {"name", "set", "scenario", "resolved"};
    config::check_keys(doc, source, "", &kKnown);
    Experiment e;
    e.name = doc["name"].as<std::string>();
    e.trials = doc["trials"].as<int>();
    e.first_seed = doc["first_seed"].as<long>();
    for (const auto& o : doc["set"]) e.base.push_back(o.as<std::string>());
    check_trial_seeds(e.trials, e.first_seed, source);
    std::set<std::string> names;
    for (const auto& c : doc["conditions"]) {
      config::check_keys(c, source, "conditions[" + std::to_string(e.conditions.size()) + "]", &kConditionKnown);
      ExperimentCondition cond{c["name"].as<std::string>(), {}, {}, {}};
      if (!names.insert(cond.name).second) {
        throw ConfigError(source + ": conditions: '" + cond.name + "' given twice (each condition once)");
      }
      for (const auto& o : c["set"]) cond.overrides.push_back(o.as<std::string>());
      if (c["scenario"]) cond.scenario_yaml = c["scenario"].as<std::string>();
      if (c["resolved"]) cond.resolved = c["resolved"].as<std::string>();
      e.conditions.push_back(std::move(cond));
    }
    return e;
  } catch (const YAML::Exception& err) {
    throw ConfigError(source + ": not a resolved experiment (" + err.what() + ")");
  }
}

std::vector<TrialKey> all_trials(const Experiment& e) {
  std::vector<TrialKey> keys;
  for (std::size_t c = 0; c < e.conditions.size(); ++c) {
    for (int t = 0; t < e.trials; ++t) keys.push_back({c, e.first_seed + t});
  }
  return keys;
}

std::string trial_id(const Experiment& e, const TrialKey& key) {
  return e.conditions[key.condition].name + "#" + std::to_string(key.seed);
}

void check_trial_seeds(int trials, long first_seed, const std::string& source) {
  if (trials < 1 || trials > kMaxTrialsPerCondition) {
    throw ConfigError(source + ": trials " + std::to_string(trials) + " (allowed: 1 to " +
                      std::to_string(kMaxTrialsPerCondition) + ")");
  }
  if (first_seed < 0 || first_seed > kMaxSeed - (trials - 1)) {
    throw ConfigError(source + ": first_seed " + std::to_string(first_seed) + " (allowed: 0 to " +
                      std::to_string(kMaxSeed - trials + 1) + " for " + std::to_string(trials) + " trials)");
  }
}

Experiment experiment_of_scenarios(const std::vector<Scenario>& scenarios, const std::vector<std::string>& names,
                                   int trials, long first_seed, const std::string& name) {
  const std::string source = "experiment " + name;
  if (scenarios.empty()) throw ConfigError(source + ": no scenarios (allowed: one or more)");
  if (!names.empty() && names.size() != scenarios.size()) {
    throw ConfigError(source + ": " + std::to_string(names.size()) + " names for " + std::to_string(scenarios.size()) +
                      " scenarios (allowed: one name per scenario, or none)");
  }
  check_trial_seeds(trials, first_seed, source);
  Experiment e;
  e.name = name;
  e.trials = trials;
  e.first_seed = first_seed;
  std::set<std::string> seen;
  for (std::size_t k = 0; k < scenarios.size(); ++k) {
    ExperimentCondition c;
    c.name = names.empty() ? "scenario-" + std::to_string(k + 1) : names[k];
    if (c.name.empty() || c.name.find('#') != std::string::npos || !seen.insert(c.name).second) {
      throw ConfigError(source + ": condition name '" + c.name +
                        "' (allowed: a non-empty name without '#', each once)");
    }
    Scenario without_seed = scenarios[k];
    without_seed.seed = 0;  // each trial's own seed replaces it
    c.scenario_yaml = scenario_to_yaml(without_seed);
    e.conditions.push_back(std::move(c));
  }
  return e;
}

std::string resolved_fingerprint(const Experiment& e, std::size_t condition) {
  const std::string text = scenario_to_yaml(scenario_for(e, {condition, e.first_seed}));
  constexpr std::uint64_t kFnvOffset = 14695981039346656037ull, kFnvPrime = 1099511628211ull;
  std::uint64_t h = kFnvOffset;
  for (const unsigned char byte : text) h = (h ^ byte) * kFnvPrime;
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
  return hex;
}

bool same_plan(const Experiment& a, const Experiment& b) {
  if (a.name != b.name || a.trials != b.trials || a.first_seed != b.first_seed || a.base != b.base ||
      a.conditions.size() != b.conditions.size()) {
    return false;
  }
  for (std::size_t c = 0; c < a.conditions.size(); ++c) {
    const ExperimentCondition &x = a.conditions[c], &y = b.conditions[c];
    if (x.name != y.name || x.overrides != y.overrides || x.scenario_yaml != y.scenario_yaml) return false;
    if (!x.resolved.empty() && !y.resolved.empty() && x.resolved != y.resolved) return false;
  }
  return true;
}

Scenario scenario_for(const Experiment& e, const TrialKey& key) {
  if (key.seed < 0 || key.seed > kMaxSeed) {
    throw ConfigError("seed " + std::to_string(key.seed) + " (allowed: 0 to " + std::to_string(kMaxSeed) + ")");
  }
  const ExperimentCondition& condition = e.conditions[key.condition];
  Scenario s = condition.scenario_yaml.empty()
                   ? default_scenario()
                   : scenario_from_yaml(condition.scenario_yaml, "experiment condition " + condition.name);
  // A task's preset resets the controller and the body pose: it comes
  // first, wherever the experiment names it, so that no other value it set
  // is lost.
  const auto is_task = [](const std::string& o) { return o.rfind("task=", 0) == 0; };
  for (const auto* list : {&e.base, &e.conditions[key.condition].overrides}) {
    for (const auto& o : *list) {
      if (is_task(o)) apply_override(s, o);
    }
  }
  for (const auto* list : {&e.base, &e.conditions[key.condition].overrides}) {
    for (const auto& o : *list) {
      if (!is_task(o)) apply_override(s, o);
    }
  }
  s.seed = key.seed;
  return s;
}

TrialLog::Contents TrialLog::read() const {
  Contents out;
  std::ifstream in(path_);
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (line.empty()) continue;
    nlohmann::json j;
    try {
      j = nlohmann::json::parse(line);
    } catch (const std::exception&) {
      out.damaged_lines.push_back(n);
      continue;
    }
    const std::string where = path_ + ":" + std::to_string(n);
    try {
      TrialRecord r = record_from_json(j, where);
      if (r.id.empty()) throw RecordError(where + ": id: empty");
      out.records.push_back(std::move(r));
    } catch (const SchemaError&) {
      // A trial's record of another schema: the file is another scarab's, so
      // say so rather than run every trial again; without an id the line is
      // merely damaged.
      if (j.contains("id")) throw;
      out.damaged_lines.push_back(n);
    } catch (const RecordError&) {
      out.damaged_lines.push_back(n);
    }
  }
  return out;
}

void TrialLog::append(const TrialRecord& record) const {
  const std::string line = record_to_json(record).dump() + "\n";
  const int fd = ::open(path_.c_str(), O_RDWR | O_CREAT | O_APPEND, 0644);
  if (fd < 0) throw std::runtime_error(path_ + ": cannot open for appending");
  int locked = -1;
  do {
    locked = ::flock(fd, LOCK_EX);
  } while (locked != 0 && errno == EINTR);  // a signal (Ctrl-C in Python) while waiting: the record is still kept
  if (locked != 0) {
    ::close(fd);
    throw std::runtime_error(path_ + ": cannot lock");
  }
  // A record cut short by a crash has no newline: end it first, so that the
  // new record starts on its own line (the cut one is reported as damaged).
  const off_t size = ::lseek(fd, 0, SEEK_END);
  if (size > 0) {
    char last = '\n';
    if (::pread(fd, &last, 1, size - 1) == 1 && last != '\n') {
      if (::write(fd, "\n", 1) != 1) {
        ::close(fd);
        throw std::runtime_error(path_ + ": write failed");
      }
    }
  }
  const ssize_t written = ::write(fd, line.data(), line.size());
  ::fsync(fd);
  ::flock(fd, LOCK_UN);
  ::close(fd);
  if (written != static_cast<ssize_t>(line.size())) throw std::runtime_error(path_ + ": write failed");
}

TrialRecord trial_record(const Experiment& e, const TrialKey& key, const TrialOutcome& outcome, double wall_time_s) {
  TrialRecord r = make_record(outcome, wall_time_s);
  r.id = trial_id(e, key);
  r.condition_name = e.conditions[key.condition].name;
  return r;
}

/// The monitors' thresholds the trials ran with (the experiment's first
/// condition: no experiment varies them), for the report's words.
static nlohmann::json monitors_json(const Experiment& e) {
  if (e.conditions.empty()) return nlohmann::json::object();
  const TrialParams& t = scenario_for(e, {0, e.first_seed}).trial;
  return {{"success_distance_m", t.success_distance_m}, {"time_limit_s", t.time_limit_s},
          {"sideways_roll_deg", t.sideways_roll_deg},   {"lost_ball_time_s", t.lost_ball_time_s},
          {"fall_offset_ball_radii", t.fall_offset_ball_radii}, {"pitch_off_deg", t.pitch_off_deg},
          {"stall_distance_m", t.stall_distance_m},     {"stall_window_s", t.stall_window_s},
          {"parallel_tolerance_deg", t.parallel_tolerance_deg}, {"parallel_window_s", t.parallel_window_s},
          {"parallel_spread_deg", t.parallel_spread_deg},
          {"parallel_hold_s", t.parallel_hold_s}};
}

static nlohmann::json condition_json(const TrialCondition& c) {
  return {{"ball", c.ball}, {"terrain", c.terrain}, {"legs", c.legs}, {"controller", c.controller}, {"object", c.object}};
}

namespace {

/// One condition's trials as the summary counts them: every trial's
/// support, ROC activity and wall heading; speed, cost of transport and
/// Froude number over its successes only.
struct ConditionTally {
  static constexpr double kCmPerM = 100.0;
  static constexpr double kPercent = 100.0;  // per unit share
  std::vector<double> speed_cm_per_s, speed_leg_lengths_per_s, cot, froude, tripod, atypical, roll, pitch, wall_yaw;
  int trials = 0, successes = 0, parallel = 0, parallel_by_hold = 0, wall_trials = 0, met_wall = 0;
  std::map<std::string, int> failures;
  double size_ratio = 0.0, weight_ratio = 0.0, roughness_ratio = 0.0;
  TrialCondition condition;

  void add(const TrialRecord& rec) {
    const TrialResult& r = rec.result;
    ++trials;
    condition = rec.condition;
    size_ratio = r.size_ratio;
    weight_ratio = r.weight_ratio;
    roughness_ratio = r.terrain_roughness_ratio;
    if (r.success) {
      ++successes;
      speed_cm_per_s.push_back(kCmPerM * r.mean_speed_mps);
      speed_leg_lengths_per_s.push_back(r.mean_speed_leg_lengths_per_s);
      cot.push_back(r.cost_of_transport);
      froude.push_back(r.froude);
    } else {
      ++failures[std::string(kFailureNames[static_cast<std::size_t>(r.failure)])];
    }
    tripod.push_back(r.support.tripod);
    atypical.push_back(r.support.atypical_tripod);
    roll.push_back(kPercent * r.roll_activation);
    pitch.push_back(kPercent * r.pitch_activation);
    if (r.wall) {
      ++wall_trials;
      parallel += r.wall->parallel;
      parallel_by_hold += r.wall->parallel_by_hold;
      met_wall += r.wall->contact_time_s.has_value();
      wall_yaw.push_back(std::abs(r.wall->final_yaw_to_wall_deg));
    }
  }

  /// The Wilson interval; with no trial [0, 1] and no estimate (null).
  nlohmann::json success_interval_json() const {
    Interval w = wilson_interval(successes, trials);
    if (trials == 0) w.estimate = std::numeric_limits<double>::quiet_NaN();
    return interval_json(w);
  }

  nlohmann::json to_json(const std::string& name, int planned_trials) const {
    nlohmann::json cj = {{"name", name},
                         {"condition", condition_json(condition)},
                         {"trials", trials},
                         {"planned_trials", planned_trials},
                         {"successes", successes},
                         {"success_rate", trials ? static_cast<double>(successes) / trials
                                                 : std::numeric_limits<double>::quiet_NaN()},  // none yet: null
                         {"success_interval", success_interval_json()},
                         {"failures", failures},
                         {"speed_cm_per_s", stats(speed_cm_per_s)},
                         {"speed_leg_lengths_per_s", stats(speed_leg_lengths_per_s)},
                         {"cost_of_transport", stats(cot)},
                         {"froude", stats(froude)},
                         {"tripod_share", stats(tripod)},
                         {"atypical_tripod_share", stats(atypical)},
                         {"roll_activation_percent", stats(roll)},
                         {"pitch_activation_percent", stats(pitch)},
                         {"size_ratio", size_ratio},
                         {"weight_ratio", weight_ratio},
                         {"terrain_roughness_ratio", roughness_ratio}};
    if (wall_trials > 0) {
      cj["wall"] = {{"parallel", parallel},
                    {"parallel_by_hold", parallel_by_hold},
                    {"ball_met_wall", met_wall},
                    {"trials", wall_trials},
                    {"final_abs_yaw_to_wall_deg", stats(wall_yaw)}};
    }
    cj["speed_note"] = "speed, cost of transport and Froude number over successful trials";
    return cj;
  }
};

}  // namespace

std::vector<TrialRecord> planned_records(const Experiment& e, std::vector<TrialRecord> records) {
  std::map<std::string, TrialRecord*> by_id;
  for (auto& r : records) by_id.emplace(r.id, &r);
  std::vector<TrialRecord> out;
  for (const TrialKey& key : all_trials(e)) {
    const auto it = by_id.find(trial_id(e, key));
    if (it != by_id.end()) out.push_back(std::move(*it->second));
  }
  return out;
}

nlohmann::json summarize(const Experiment& e, const std::vector<TrialRecord>& records) {
  std::map<std::string, std::vector<const TrialRecord*>> by_condition;
  const std::vector<TrialRecord> planned_trials = planned_records(e, records);
  for (const TrialRecord& r : planned_trials) by_condition[r.condition_name].push_back(&r);
  nlohmann::json conditions = nlohmann::json::array();
  int done = 0;
  for (std::size_t c = 0; c < e.conditions.size(); ++c) {
    ConditionTally tally;
    for (const TrialRecord* r : by_condition[e.conditions[c].name]) tally.add(*r);
    done += tally.trials;
    conditions.push_back(tally.to_json(e.conditions[c].name, e.trials));
  }
  const int planned = static_cast<int>(e.conditions.size()) * e.trials;
  return {{"schema", kTrialRecordSchema},
          {"experiment", e.name},
          {"first_seed", e.first_seed},
          {"trials_done", done},
          {"trials_planned", planned},
          {"monitors", monitors_json(e)},
          {"conditions", conditions}};
}

namespace {

/// Creates out_dir and writes the resolved experiment.yaml (rank 0 only);
/// a directory holding another experiment's results is refused (resuming
/// may add trials per condition, nothing else).
void prepare_output_dir(const Experiment& e, const std::string& out_dir, int rank) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(out_dir, ec);
  if (ec) throw std::runtime_error(out_dir + ": cannot create the output directory: " + ec.message());
  const std::string exp_path = out_dir + "/experiment.yaml";
  if (fs::exists(exp_path)) {
    const Experiment old =
        experiment_from_yaml(config::read_text_file(exp_path, "the sweep's experiment.yaml"), exp_path);
    bool same = old.base == e.base && old.conditions.size() == e.conditions.size() && old.first_seed == e.first_seed;
    for (std::size_t c = 0; same && c < e.conditions.size(); ++c) {
      same = old.conditions[c].name == e.conditions[c].name && old.conditions[c].overrides == e.conditions[c].overrides &&
             old.conditions[c].scenario_yaml == e.conditions[c].scenario_yaml;
    }
    if (!same) throw ConfigError(out_dir + ": holds results of a different experiment (see its experiment.yaml)");
    for (std::size_t c = 0; c < e.conditions.size(); ++c) {
      const std::string& then = old.conditions[c].resolved;
      if (!then.empty() && then != resolved_fingerprint(e, c)) {
        throw ConfigError(out_dir + ": condition " + e.conditions[c].name +
                          " resolves to another scenario than when its trials ran (a changed default, robot file "
                          "or build): its trials would mix two models; run it into a new directory");
      }
    }
  }
  if (rank == 0) write_file_atomically(exp_path, experiment_to_yaml(e));
}

/// This shard's and rank's trials not yet in the log, in the experiment's
/// order. report.planned counts all of this shard's and rank's trials,
/// report.skipped those already in the log.
std::vector<TrialKey> trials_to_run(const Experiment& e, const std::vector<TrialRecord>& finished_records,
                                    const SweepOptions& o, SweepReport& report) {
  std::set<std::string> finished;
  for (const auto& r : finished_records) finished.insert(r.id);
  std::vector<TrialKey> todo;
  const auto keys = all_trials(e);
  for (std::size_t k = 0; k < keys.size(); ++k) {
    if (static_cast<int>(k % o.shard_count) != o.shard_index) continue;
    const std::size_t in_shard = k / o.shard_count;
    if (static_cast<int>(in_shard % o.ranks) != o.rank) continue;
    ++report.planned;
    if (finished.count(trial_id(e, keys[k]))) {
      ++report.skipped;
      continue;
    }
    todo.push_back(keys[k]);
  }
  return todo;
}

/// The progress line on stderr: trials done, successes, time left. Trials
/// finish in any order on several threads; the line shows the most done
/// so far, and ends once, when all are done or the sweep is stopped.
class Progress {
 public:
  Progress(std::size_t total, const SweepOptions& o)
      : total_(total), enabled_(o.progress), stop_(o.stop), start_(hw::RealTimeClock::now_s()) {}
  void done(int n, int successes) {
    if (!enabled_) return;
    std::lock_guard<std::mutex> lock(mutex_);
    if (ended_ || n < shown_) return;
    shown_ = n;
    const double elapsed = hw::RealTimeClock::now_s() - start_;
    const double left = elapsed / n * (static_cast<double>(total_) - n);
    std::fprintf(stderr, "\r%d/%zu trials done, %d successes, %.0f s elapsed, about %.0f s left   ", n, total_,
                 successes, elapsed, left);
    if (n == static_cast<int>(total_) || (stop_ && stop_->load())) {
      std::fputc('\n', stderr);
      ended_ = true;
    }
    std::fflush(stderr);
  }

 private:
  std::size_t total_;
  bool enabled_;
  const std::atomic<bool>* stop_;
  double start_;  // wall time for progress only
  std::mutex mutex_;
  int shown_ = 0;
  bool ended_ = false;
};

}  // namespace

SweepReport run_sweep(const Experiment& e, const std::string& out_dir, const SweepOptions& o) {
  check_trial_seeds(e.trials, e.first_seed, "experiment " + e.name);
  prepare_output_dir(e, out_dir, o.rank);
  const TrialLog log(out_dir + "/trials.jsonl");
  const TrialLog::Contents existing = log.read();
  SweepReport report;
  report.damaged_lines = existing.damaged_lines;
  const std::vector<TrialKey> todo = trials_to_run(e, existing.records, o, report);

  std::atomic<int> done{0}, successes{0};
  Progress progress(todo.size(), o);
  auto run_one = [&](std::size_t i) {
    if (o.stop && o.stop->load()) return;
    const TrialKey& key = todo[i];
    const double t0 = hw::RealTimeClock::now_s();  // wall time for the record only
    const TrialOutcome outcome = run_trial(scenario_for(e, key));
    log.append(trial_record(e, key, outcome, hw::RealTimeClock::now_s() - t0));
    const int n = ++done;
    progress.done(n, successes += outcome.result.success ? 1 : 0);
  };
  tbb::task_arena arena(std::max(1, o.jobs));
  arena.execute([&] {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, todo.size(), 1),
                      [&](const tbb::blocked_range<std::size_t>& r) {
                        for (std::size_t i = r.begin(); i != r.end(); ++i) run_one(i);
                      },
                      tbb::simple_partitioner());
  });
  report.ran = done;
  report.successes = successes;
  return report;
}

nlohmann::json write_summary(const Experiment& e, const std::string& out_dir) {
  const TrialLog log(out_dir + "/trials.jsonl");
  const auto contents = log.read();
  nlohmann::json summary = summarize(e, contents.records);
  summary["damaged_lines"] = contents.damaged_lines;
  write_json_file(out_dir + "/summary.json", summary);
  return summary;
}

}  // namespace scarab::experiments
