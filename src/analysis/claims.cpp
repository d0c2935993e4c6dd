#include "analysis/claims.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <map>
#include <set>
#include <string_view>
#include <utility>

#include "config/yaml_io.hpp"

namespace scarab::experiments {
namespace {

using nlohmann::json;
using Records = std::vector<const TrialRecord*>;
using config::ConfigError;
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kCmPerM = 100.0;
constexpr double kPercent = 100.0;
/// The bootstrap seed of each part: the rules' seed plus the part's place,
/// so that no two parts share a stream and each replays.
constexpr std::uint64_t kSeedsPerClaim = 1000;  // more than any claim's parts
constexpr const char* kSeedBootstrap = "bootstrap by seed";

std::string fmt(const char* format, double a, double b = 0.0, double c = 0.0) {
  char buf[200];
  std::snprintf(buf, sizeof(buf), format, a, b, c);
  return buf;
}

std::string failure_name(Failure f) { return std::string(kFailureNames[static_cast<std::size_t>(f)]); }

// ---- metrics ---------------------------------------------------------------

/// Sum and mean of a per-leg value over the record's legs of one role (NaN
/// for the mean of a role the robot lacks).
long role_count(const TrialRecord& r, LegGroup role) {
  long count = 0;
  for (const LegSpec& leg : r.result.legs) count += leg.role == role;
  return count;
}
double role_sum(const TrialRecord& r, const PerLeg<double>& v, LegGroup role) {
  if (role_count(r, role) == 0) return kNaN;  // no such legs: no value, not 0
  double sum = 0.0;
  for (std::size_t l = 0; l < r.result.legs.size(); ++l) {
    if (r.result.legs[l].role == role) sum += v[l];
  }
  return sum;
}
double role_mean(const TrialRecord& r, const PerLeg<double>& v, LegGroup role) {
  const long count = role_count(r, role);
  return count > 0 ? role_sum(r, v, role) / static_cast<double>(count) : kNaN;
}

double wall_activity(const TrialRecord& r, bool roll) {
  if (!r.result.wall || !r.result.wall->activity) return kNaN;
  const ActivitySplit& a = *r.result.wall->activity;
  return kPercent * (roll ? a.roll_after : a.pitch_after);
}

struct Metric {
  std::string name, unit;
  std::function<double(const TrialRecord&)> of;
};

const std::vector<Metric>& metrics() {
  static const std::vector<Metric> all = {
      {"ball_speed_cm_per_s", "cm/s", [](const TrialRecord& r) { return kCmPerM * r.result.mean_speed_mps; }},
      {"tripod_percent", "% of steps", [](const TrialRecord& r) { return kPercent * r.result.support.tripod; }},
      {"atypical_tripod_percent", "% of steps",
       [](const TrialRecord& r) { return kPercent * r.result.support.atypical_tripod; }},
      {"middle_ball_load_n", "N", [](const TrialRecord& r) { return role_sum(r, r.result.loads.ball_load_n, LegGroup::Middle); }},
      {"hind_ball_load_n", "N", [](const TrialRecord& r) { return role_sum(r, r.result.loads.ball_load_n, LegGroup::Hind); }},
      {"front_ground_load_n", "N",
       [](const TrialRecord& r) { return role_sum(r, r.result.loads.ground_load_n, LegGroup::Front); }},
      {"middle_on_ball_share", "share of steps",
       [](const TrialRecord& r) { return role_mean(r, r.result.duty_factor, LegGroup::Middle); }},
      {"hind_on_ball_share", "share of steps",
       [](const TrialRecord& r) { return role_mean(r, r.result.duty_factor, LegGroup::Hind); }},
      {"roll_activity_percent", "% of steps", [](const TrialRecord& r) { return kPercent * r.result.roll_activation; }},
      {"pitch_activity_percent", "% of steps", [](const TrialRecord& r) { return kPercent * r.result.pitch_activation; }},
      {"roll_activity_after_wall_contact_percent", "% of steps",
       [](const TrialRecord& r) { return wall_activity(r, true); }},
      {"pitch_activity_after_wall_contact_percent", "% of steps",
       [](const TrialRecord& r) { return wall_activity(r, false); }},
  };
  return all;
}

const Metric* find_metric(const std::string& name) {
  for (const Metric& m : metrics()) {
    if (m.name == name) return &m;
  }
  return nullptr;
}

// ---- reading claims.yaml ---------------------------------------------------

struct Node {
  YAML::Node node;
  std::string where;  // "claims[2].parts[1]"
  const std::string& source;

  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    const std::string path = key.empty() ? where : where.empty() ? key : where + "." + key;
    throw ConfigError(source + ": " + path + ": " + what);
  }
  /// Refuses a key not in `known`, and a key given twice (yaml-cpp keeps
  /// both, and the first would silently win).
  /// A node written as a list or a single value where keys belong is named
  /// as such (else every key would read as "missing").
  void require_map() const {
    if (!node.IsMap()) fail("", node.IsSequence() ? "expected key: value lines, got a list" : "expected key: value lines");
  }
  void only(const std::set<std::string>& known) const {
    require_map();
    config::check_keys(node, source, where, &known);
  }
  bool has(const std::string& key) const { return node[key].IsDefined() && !node[key].IsNull(); }
  YAML::Node need(const std::string& key) const {
    if (!has(key)) fail(key, "missing");
    return node[key];
  }
  std::string text(const std::string& key) const {
    const YAML::Node n = need(key);
    if (!n.IsScalar()) fail(key, "expected a single value");
    return n.Scalar();
  }
  std::string text_or(const std::string& key, const std::string& fallback) const {
    return has(key) ? text(key) : fallback;
  }
  double number(const std::string& key, double lo, double hi) const {
    const YAML::Node n = need(key);
    double v = kNaN;
    try {
      v = n.as<double>();
    } catch (const YAML::Exception&) {
      fail(key, "expected a number");
    }
    if (!(v >= lo && v <= hi)) fail(key, fmt("%g is outside [%g, %g]", v, lo, hi));
    return v;
  }
  /// A whole number in [lo, hi], read as config::YamlReader::integer reads
  /// one: 2.5 trials is refused, not cut to 2.
  std::int64_t integer(const std::string& key, std::int64_t lo, std::int64_t hi) const {
    const YAML::Node n = need(key);
    if (!n.IsScalar()) fail(key, "expected a single value");
    const std::string range = "[" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
    std::int64_t v = 0;
    try {
      v = n.as<std::int64_t>();
    } catch (const YAML::Exception&) {
      fail(key, "expected an integer in " + range + ", got '" + n.Scalar() + "'");
    }
    if (v < lo || v > hi) fail(key, "value " + n.Scalar() + " is out of range (allowed: " + range + ")");
    return v;
  }
  /// A boolean, in the spellings config::YamlReader::boolean takes (YAML's:
  /// true/false, yes/no, on/off); absent or empty: fallback. Any other word
  /// is refused rather than read as false.
  bool flag_or(const std::string& key, bool fallback) const {
    if (!has(key)) return fallback;
    const YAML::Node n = need(key);
    bool v = fallback;
    if (!YAML::convert<bool>::decode(n, v)) {
      fail(key, "expected true or false, got '" + (n.IsScalar() ? n.Scalar() : std::string("a list or mapping")) + "'");
    }
    return v;
  }
  std::vector<double> numbers(const std::string& key, std::size_t count) const {
    const YAML::Node n = need(key);
    if (!n.IsSequence() || n.size() != count) fail(key, "expected a list of " + std::to_string(count) + " numbers");
    std::vector<double> out;
    for (const auto& x : n) {
      try {
        out.push_back(x.as<double>());
      } catch (const YAML::Exception&) {
        fail(key, "expected a list of numbers");
      }
      if (!std::isfinite(out.back())) fail(key, "expected finite numbers");
    }
    return out;
  }
  std::vector<std::string> texts(const std::string& key) const {
    const YAML::Node n = need(key);
    if (!n.IsSequence() || n.size() == 0) fail(key, "expected a list of names");
    std::vector<std::string> out;
    for (const auto& x : n) {
      if (!x.IsScalar()) fail(key, "expected a list of names");
      // Twice, a condition's trials would be counted twice.
      if (std::find(out.begin(), out.end(), x.Scalar()) != out.end()) fail(key, "'" + x.Scalar() + "' given twice");
      out.push_back(x.Scalar());
    }
    return out;
  }
  Node child(const std::string& key) const { return {need(key), where + "." + key, source}; }
};

// The ranges of the rules' counts: enough resamples for a 95 % interval's
// tails, a decision sought up to kMaxTrials trials per condition.
constexpr std::int64_t kMinResamples = 100, kMaxResamples = 1'000'000;
constexpr std::int64_t kMaxBootstrapSeed = 4'000'000'000;
constexpr std::int64_t kMinDecideTrials = 5, kMaxTrials = 100'000;
constexpr std::int64_t kMinGroupTrials = 2, kMaxGroupTrials = 10'000;
// A claim's number, and the successes a speed range needs, up to this.
constexpr std::int64_t kMaxCount = 1000;

ClaimRules read_rules(const Node& n) {
  n.only({"confidence", "alpha", "rate_margin", "dominant_share", "bootstrap_resamples", "bootstrap_seed",
          "decide_up_to_trials", "min_trials_per_group"});
  ClaimRules r;
  r.confidence = n.number("confidence", 0.95, 0.95);
  r.alpha = n.number("alpha", 1e-6, 0.5);
  r.rate_margin = n.number("rate_margin", 0.0, 1.0);
  r.dominant_share = n.number("dominant_share", 0.0, 1.0);
  r.bootstrap_resamples = static_cast<int>(n.integer("bootstrap_resamples", kMinResamples, kMaxResamples));
  r.bootstrap_seed = static_cast<std::uint64_t>(n.integer("bootstrap_seed", 0, kMaxBootstrapSeed));
  r.decide_up_to_trials = static_cast<int>(n.integer("decide_up_to_trials", kMinDecideTrials, kMaxTrials));
  r.min_trials_per_group = static_cast<int>(n.integer("min_trials_per_group", kMinGroupTrials, kMaxGroupTrials));
  return r;
}

std::string experiment_of(const Node& n) {
  const std::string e = n.text_or("experiment", "figure2");
  if (e != "figure2" && e != "wall") n.fail("experiment", "'" + e + "': expected figure2 or wall");
  return e;
}

TrialSelector read_selector(const Node& n, const std::string& default_metric) {
  n.only({"experiment", "ball", "terrain", "legs", "controller", "metric"});
  TrialSelector s;
  s.experiment = experiment_of(n);
  s.ball = n.text_or("ball", "");
  s.terrain = n.text_or("terrain", "");
  s.legs = n.text_or("legs", "");
  s.controller = n.text_or("controller", "");
  s.metric = n.text_or("metric", default_metric);
  if (s.metric.empty()) n.fail("metric", "missing (here or beside a and b)");
  if (!find_metric(s.metric)) n.fail("metric", "'" + s.metric + "': unknown");
  return s;
}

Direction read_direction(const Node& n) {
  const std::string d = n.text("direction");
  if (d == "larger") return Direction::Larger;
  if (d == "smaller") return Direction::Smaller;
  n.fail("direction", "'" + d + "': expected larger or smaller");
}

void read_paper_range(const Node& n, PartSpec& p) {
  if (!n.has("paper")) return;
  const std::vector<double> v = n.numbers("paper", 2);
  if (v[0] > v[1]) n.fail("paper", fmt("[%g, %g]: expected [low, high] with low <= high", v[0], v[1]));
  p.paper_range = std::array<double, 2>{v[0], v[1]};
}

void read_rate(const Node& n, PartSpec& p) {
  n.only({"kind", "experiment", "condition", "paper"});
  p.experiment = experiment_of(n);
  p.condition = n.text("condition");
  const std::vector<double> k = n.numbers("paper", 2);
  if (k[1] < 1 || k[0] < 0 || k[0] > k[1] || k[0] != std::floor(k[0]) || k[1] != std::floor(k[1])) {
    n.fail("paper", "expected [successes, trials] with 0 <= successes <= trials");
  }
  p.paper_successes = static_cast<int>(k[0]);
  p.paper_trials = static_cast<int>(k[1]);
}

void read_rise(const Node& n, PartSpec& p) {
  n.only({"kind", "experiment", "from", "to", "paper"});
  p.experiment = experiment_of(n);
  p.from = n.text("from");
  p.to = n.text("to");
  read_paper_range(n, p);
  if (!p.paper_range) n.fail("paper", "missing: the paper's rise [low, high]");
}

void read_largest_rise(const Node& n, PartSpec& p) {
  n.only({"kind", "experiment", "rises", "paper"});
  p.experiment = experiment_of(n);
  const YAML::Node rises = n.need("rises");
  if (!rises.IsSequence() || rises.size() == 0) n.fail("rises", "expected a list of [from, to] pairs");
  for (const auto& pair : rises) {
    if (!pair.IsSequence() || pair.size() != 2 || !pair[0].IsScalar() || !pair[1].IsScalar()) {
      n.fail("rises", "expected a list of [from, to] pairs of condition names");
    }
    p.rises.push_back({pair[0].Scalar(), pair[1].Scalar()});
  }
  read_paper_range(n, p);
  if (!p.paper_range) n.fail("paper", "missing: the paper's largest rise [low, high]");
}

void read_failure_mode(const Node& n, PartSpec& p) {
  n.only({"kind", "experiment", "conditions", "failure"});
  p.experiment = experiment_of(n);
  p.conditions = n.texts("conditions");
  p.failure = n.text("failure");
  if (std::find(kFailureNames.begin() + 1, kFailureNames.end(), p.failure) == kFailureNames.end()) {
    n.fail("failure", "'" + p.failure + "': not a failure kind");
  }
}

void read_difference(const Node& n, PartSpec& p) {
  n.only({"kind", "what", "metric", "successes_only", "a", "b", "direction", "paper", "context"});
  p.what = n.text("what");
  const std::string metric = n.text_or("metric", "");
  p.a = read_selector(n.child("a"), metric);
  p.b = read_selector(n.child("b"), metric);
  p.successes_only = n.flag_or("successes_only", false);
  p.direction = read_direction(n);
  read_paper_range(n, p);
  if (n.has("context")) {
    p.context = n.texts("context");
    for (const std::string& m : p.context) {
      if (!find_metric(m)) n.fail("context", "'" + m + "': unknown metric");
    }
  }
}

void read_speed_range(const Node& n, PartSpec& p) {
  n.only({"kind", "experiment", "range_cm_per_s", "min_successes"});
  p.experiment = experiment_of(n);
  const std::vector<double> r = n.numbers("range_cm_per_s", 2);
  if (r[0] > r[1]) n.fail("range_cm_per_s", fmt("[%g, %g]: expected [low, high] with low <= high", r[0], r[1]));
  p.range_cm_per_s = {r[0], r[1]};
  p.min_successes = static_cast<int>(n.integer("min_successes", 1, kMaxCount));
}

PartKind read_part_kind(const Node& n) {
  n.require_map();  // its keys depend on its kind: only() comes after
  const std::string kind = n.text("kind");
  const auto it = std::find(kPartKindNames.begin(), kPartKindNames.end(), kind);
  if (it == kPartKindNames.end()) {
    std::string allowed;
    for (std::string_view k : kPartKindNames) allowed += (allowed.empty() ? "" : ", ") + std::string(k);
    n.fail("kind", "'" + kind + "': expected one of " + allowed);
  }
  return static_cast<PartKind>(it - kPartKindNames.begin());
}

PartSpec read_part(const Node& n) {
  PartSpec p;
  p.where = n.source + ": " + n.where;
  p.kind = read_part_kind(n);
  switch (p.kind) {
    case PartKind::Rate: read_rate(n, p); break;
    case PartKind::Rise: read_rise(n, p); break;
    case PartKind::LargestRise: read_largest_rise(n, p); break;
    case PartKind::FailureMode: read_failure_mode(n, p); break;
    case PartKind::Difference: read_difference(n, p); break;
    case PartKind::SpeedRange: read_speed_range(n, p); break;
  }
  return p;
}

ClaimSpec read_claim(const Node& n) {
  n.only({"number", "id", "figure", "statement", "headline", "parts"});
  ClaimSpec c;
  c.number = static_cast<int>(n.integer("number", 1, kMaxCount));
  c.id = n.text("id");
  c.figure = n.text("figure");
  c.statement = n.text("statement");
  const YAML::Node parts = n.need("parts");
  if (!parts.IsSequence() || parts.size() == 0) n.fail("parts", "expected a list of parts");
  for (std::size_t k = 0; k < parts.size(); ++k) {
    c.parts.push_back(read_part({parts[k], n.where + ".parts[" + std::to_string(k) + "]", n.source}));
  }
  const auto last_part = static_cast<std::int64_t>(c.parts.size()) - 1;
  c.headline = n.has("headline") ? static_cast<std::size_t>(n.integer("headline", 0, last_part)) : 0;
  return c;
}

// ---- records ---------------------------------------------------------------

const std::vector<TrialRecord>& experiment_records(const PaperRecords& r, const std::string& experiment) {
  return experiment == "wall" ? r.wall : r.figure2;
}

Records condition(const std::vector<TrialRecord>& all, const std::string& name) {
  Records out;
  for (const TrialRecord& r : all) {
    if (r.condition_name == name) out.push_back(&r);
  }
  return out;
}

/// The records of a condition a part names: none is a claims file that
/// does not fit the run (a typo, or an experiment file without it).
Records named_condition(const std::vector<TrialRecord>& all, const std::string& name, const PartSpec& s) {
  Records rs = condition(all, name);
  if (rs.empty() && !all.empty()) {
    throw ConfigError(s.where + ": condition '" + name + "' has no trials in this run");
  }
  return rs;
}

Records select(const std::vector<TrialRecord>& all, const TrialSelector& s, bool successes_only) {
  Records out;
  for (const TrialRecord& r : all) {
    const TrialCondition& c = r.condition;
    if ((s.ball.empty() || c.ball == s.ball) && (s.terrain.empty() || c.terrain == s.terrain) &&
        (s.legs.empty() || c.legs == s.legs) && (s.controller.empty() || c.controller == s.controller) &&
        (!successes_only || r.result.success)) {
      out.push_back(&r);
    }
  }
  return out;
}

int successes(const Records& rs) {
  return static_cast<int>(std::count_if(rs.begin(), rs.end(), [](const TrialRecord* r) { return r->result.success; }));
}

std::vector<SeededValue> seeded_values(const Records& rs, const std::function<double(const TrialRecord&)>& of) {
  std::vector<SeededValue> out;
  for (const TrialRecord* r : rs) {
    const double v = of(*r);
    if (std::isfinite(v)) out.push_back({r->seed, v});
  }
  return out;
}

std::vector<double> values_of(const std::vector<SeededValue>& v) {
  std::vector<double> out;
  for (const SeededValue& x : v) out.push_back(x.value);
  return out;
}

double median_of(const Records& rs, const std::function<double(const TrialRecord&)>& of) {
  return quantile(values_of(seeded_values(rs, of)), 0.5);
}

/// "soft/flat/FL/LCPG: 0 of 20 succeeded; fell_off_pitch 18 (median 2.9 s, ball 0.83 m out, 30.2 cm/s,
/// ahead 0.41 m, aside 0.05 m)".
std::string describe(const std::string& name, const Records& rs) {
  std::map<std::string, Records> by_kind;
  for (const TrialRecord* r : rs) {
    if (!r->result.success) by_kind[failure_name(r->result.failure)].push_back(r);
  }
  std::string text = name + ": " + std::to_string(successes(rs)) + " of " + std::to_string(rs.size()) + " succeeded";
  for (const auto& [kind, these] : by_kind) {
    text += "; " + kind + " " + std::to_string(these.size()) +
            fmt(" (median %.1f s, ball %.2f m out, %.1f cm/s", median_of(these, [](const TrialRecord& r) { return r.result.duration_s; }),
                median_of(these, [](const TrialRecord& r) { return r.result.ball_distance_m; }),
                median_of(these, [](const TrialRecord& r) { return kCmPerM * r.result.mean_speed_mps; })) +
            fmt(", the ball %.2f m further ahead and %.2f m further aside",
                median_of(these, [](const TrialRecord& r) { return r.result.failure_signals.ball_ahead_m; }),
                median_of(these, [](const TrialRecord& r) { return r.result.failure_signals.ball_aside_m; })) +
            ")";
  }
  return text;
}

// ---- the rules ---------------------------------------------------------------

/// The interval with its half-widths shrunk as if n trials had been N.
Interval scaled(const Interval& v, int n, int big_n) {
  const double f = std::sqrt(static_cast<double>(n) / big_n);
  return {v.estimate, v.estimate - (v.estimate - v.lower) * f, v.estimate + (v.upper - v.estimate) * f};
}

/// The smallest N (trials per condition) up to the rules' limit at which
/// `decides(N)` holds; none if no N does.
std::optional<int> first_deciding(int n, const ClaimRules& rules, const std::function<bool(int)>& decides) {
  for (int big_n = std::max(n + 1, 2); big_n <= rules.decide_up_to_trials; ++big_n) {
    if (decides(big_n)) return big_n;
  }
  return std::nullopt;
}

Verdict rate_verdict(int k, int n, int paper_k, int paper_n, const ClaimRules& rules, double& p, Interval& value) {
  value = wilson_interval(k, n);
  p = fisher_exact_p(k, n, paper_k, paper_n);
  const double paper = static_cast<double>(paper_k) / paper_n;
  const double lo = paper - rules.rate_margin, hi = paper + rules.rate_margin;
  if (p < rules.alpha || value.upper < lo || value.lower > hi) return Verdict::NotReproduced;
  if (value.lower >= lo && value.upper <= hi) return Verdict::Reproduced;
  return Verdict::Inconclusive;
}

// "the paper's 0.8 +- 0.2" or "the paper's 0.6 to 0.8 +- 0.2".
std::string paper_size_text(double lo, double hi, double margin) {
  const std::string size = lo == hi ? fmt("the paper's %g", lo) : fmt("the paper's %g to %g", lo, hi);
  return margin > 0.0 ? size + fmt(" +- %g", margin) : size;
}

ClaimPart size_part(ClaimPart p, double lo, double hi, const ClaimRules& rules, double margin) {
  p.band_lower = lo - margin;
  p.band_upper = hi + margin;
  p.verdict = judge_size(p.value, lo, hi, margin);
  const bool outside = p.value.upper < p.band_lower || p.value.lower > p.band_upper;
  const std::string ours = fmt("our interval %.2f to %.2f", p.value.lower, p.value.upper);
  if (p.verdict == Verdict::NotReproduced) {
    p.reason = outside ? ours + " lies outside " + paper_size_text(lo, hi, margin)
                       : ours + " lies wholly below zero: the opposite of the paper's effect";
  } else if (p.verdict == Verdict::Reproduced) {
    p.reason = ours + " lies above zero and within " + paper_size_text(lo, hi, margin);
  } else {
    p.reason = "our interval reaches both inside and outside the paper's size (or zero)";
    p.trials_to_decide = first_deciding(p.n, rules, [&](int big_n) {
      return judge_size(scaled(p.value, p.n, big_n), lo, hi, margin) != Verdict::Inconclusive;
    });
    if (!p.trials_to_decide) p.undecided_because = "the estimate lies on the band's edge";
  }
  return p;
}

ClaimPart direction_part(ClaimPart p, Direction d, const ClaimRules& rules) {
  p.band_lower = d == Direction::Larger ? 0.0 : -kInf;
  p.band_upper = d == Direction::Larger ? kInf : 0.0;
  p.verdict = judge_direction(p.value, d);
  const char* way = d == Direction::Larger ? "above" : "below";
  if (p.verdict == Verdict::Reproduced) {
    p.reason = std::string("our interval lies wholly ") + way + " zero, as the paper says";
  } else if (p.verdict == Verdict::NotReproduced) {
    p.reason = std::string("our interval lies wholly on the other side of zero than the paper's ") + way;
  } else if (!std::isfinite(p.value.lower)) {
    p.reason = "too few trials to estimate it";
    p.undecided_because = p.reason;
  } else {
    p.reason = "our interval includes zero";
    p.trials_to_decide = first_deciding(p.n, rules, [&](int big_n) {
      return judge_direction(scaled(p.value, p.n, big_n), d) != Verdict::Inconclusive;
    });
    if (!p.trials_to_decide) p.undecided_because = "the estimate lies on zero";
  }
  return p;
}

// ---- the parts -------------------------------------------------------------

struct Context {
  const PaperRecords& records;
  const ClaimRules& rules;
  std::uint64_t seed;
  std::vector<std::string> mechanism;
  std::set<std::string> described;

  void describe_once(const std::string& experiment, const std::string& name) {
    if (!described.insert(experiment + ":" + name).second) return;
    mechanism.push_back(describe(experiment == "wall" ? "wall/" + name : name,
                                 condition(experiment_records(records, experiment), name)));
  }
};

ClaimPart rate_part(const PartSpec& s, Context& ctx) {
  const Records rs = named_condition(experiment_records(ctx.records, s.experiment), s.condition, s);
  ctx.describe_once(s.experiment, s.condition);
  ClaimPart p = judge_rate(successes(rs), static_cast<int>(rs.size()), s.paper_successes, s.paper_trials, ctx.rules);
  p.what = "success of " + (s.experiment == "wall" ? "wall/" : std::string()) + s.condition;
  return p;
}

ClaimPart rise_part(const PartSpec& s, Context& ctx) {
  const auto& all = experiment_records(ctx.records, s.experiment);
  const Records before = named_condition(all, s.from, s), after = named_condition(all, s.to, s);
  ctx.describe_once(s.experiment, s.from);
  ctx.describe_once(s.experiment, s.to);
  ClaimPart p;
  p.what = "rise of the success rate, " + s.from + " -> " + s.to;
  p.kind = "rise";
  p.method = "newcombe";
  p.unit = "share";
  p.n = static_cast<int>(std::min(before.size(), after.size()));
  p.value = rate_difference_interval(successes(before), static_cast<int>(before.size()), successes(after),
                                     static_cast<int>(after.size()));
  p.band_reason = fmt("the paper's rise, %.0f to %.0f points, +-", 100 * (*s.paper_range)[0], 100 * (*s.paper_range)[1]) +
                  fmt("%.0f points", 100 * ctx.rules.rate_margin);
  return size_part(p, (*s.paper_range)[0], (*s.paper_range)[1], ctx.rules, ctx.rules.rate_margin);
}

/// "Up to X points": the largest of the rises (the one with the larger
/// estimate) against the paper's X; each rise is judged on its own by its
/// own part beside this one.
ClaimPart largest_rise_part(const PartSpec& s, Context& ctx) {
  std::optional<ClaimPart> best;
  for (const auto& [from, to] : s.rises) {
    PartSpec one = s;
    one.kind = PartKind::Rise;
    one.from = from;
    one.to = to;
    ClaimPart p = rise_part(one, ctx);
    if (!best || p.value.estimate > best->value.estimate) best = p;
  }
  best->what = "the largest rise (" + best->what.substr(best->what.find(", ") + 2) + ")";
  best->kind = "largest_rise";
  return *best;
}

ClaimPart failure_mode_part(const PartSpec& s, Context& ctx) {
  Records failures;
  int trials = 0;
  for (const std::string& name : s.conditions) {
    ctx.describe_once(s.experiment, name);
    for (const TrialRecord* r : named_condition(experiment_records(ctx.records, s.experiment), name, s)) {
      ++trials;
      if (!r->result.success) failures.push_back(r);
    }
  }
  ClaimPart p;
  p.what = s.failure + " among the failures of " + std::to_string(s.conditions.size()) + " condition(s)";
  p.kind = "failure_mode";
  p.unit = "share of failures";
  p.n = static_cast<int>(failures.size());
  const int of_kind = static_cast<int>(std::count_if(failures.begin(), failures.end(), [&](const TrialRecord* r) {
    return failure_name(r->result.failure) == s.failure;
  }));
  if (s.conditions.size() == 1) {
    p.method = "wilson";
    p.value = wilson_interval(of_kind, p.n);
  } else {
    // Pooled over conditions, the trials of one seed share its draws: the
    // bootstrap by seed; it collapses to a point when every failure is of
    // one kind (or none is), so the interval spans it and Wilson's of the
    // pooled count.
    p.method = "bootstrap by seed, at least Wilson's";
    const Interval boot = seed_bootstrap_mean_interval(
        seeded_values(failures, [&](const TrialRecord& r) { return failure_name(r.result.failure) == s.failure ? 1.0 : 0.0; }),
        ctx.seed, ctx.rules.bootstrap_resamples);
    const Interval wilson = wilson_interval(of_kind, p.n);
    p.value = {wilson.estimate, std::fmin(boot.lower, wilson.lower), std::fmax(boot.upper, wilson.upper)};
  }
  p.band_lower = ctx.rules.dominant_share;
  p.band_upper = 1.0;
  p.band_reason = "the paper names it as the failure mode: most failures";
  p.context = fmt("%.0f failures of %.0f trials", p.n, trials);
  p.verdict = p.n == 0 ? Verdict::Inconclusive : judge_share_at_least(p.value, ctx.rules.dominant_share);
  p.reason = p.n == 0 ? "no trial failed"
             : p.verdict == Verdict::Reproduced ? "most of the failures are of this kind"
             : p.verdict == Verdict::NotReproduced ? "fewer than half of the failures are of this kind"
                                                   : "our interval reaches both sides of half the failures";
  if (p.verdict == Verdict::Inconclusive && p.n > 0) {
    p.trials_to_decide = first_deciding(p.n, ctx.rules, [&](int big_n) {
      return judge_share_at_least(scaled(p.value, p.n, big_n), ctx.rules.dominant_share) != Verdict::Inconclusive;
    });
    if (!p.trials_to_decide) p.undecided_because = "the estimate lies on the band's edge";
  } else if (p.n == 0) {
    p.undecided_because = "no trial failed";
  }
  return p;
}

std::string mean_text(const std::vector<SeededValue>& v) {
  return v.empty() ? std::string("no trial") : fmt("%.2f over %.0f trials", mean(values_of(v)), static_cast<double>(v.size()));
}

ClaimPart difference_part(const PartSpec& s, Context& ctx) {
  const Metric& ma = *find_metric(s.a.metric);
  const Metric& mb = *find_metric(s.b.metric);
  const Records a = select(experiment_records(ctx.records, s.a.experiment), s.a, s.successes_only);
  const Records b = select(experiment_records(ctx.records, s.b.experiment), s.b, s.successes_only);
  const std::vector<SeededValue> va = seeded_values(a, ma.of), vb = seeded_values(b, mb.of);
  ClaimPart p;
  p.what = s.what;
  p.kind = "difference";
  p.method = kSeedBootstrap;
  p.unit = mb.unit;
  p.n = static_cast<int>(std::min(va.size(), vb.size()));
  p.value = seed_bootstrap_difference_interval(va, vb, ctx.seed, ctx.rules.bootstrap_resamples);
  p.context = "a (" + ma.name + "): " + mean_text(va) + "; b (" + mb.name + "): " + mean_text(vb);
  for (const std::string& name : s.context) {
    const Metric& m = *find_metric(name);
    p.context += "; " + name + " " + fmt("%.2f", mean(values_of(seeded_values(select(experiment_records(ctx.records, s.b.experiment), s.b, s.successes_only), m.of))));
  }
  ctx.mechanism.push_back(p.what + ": " + p.context);
  if (p.n < ctx.rules.min_trials_per_group) {
    p.band_lower = s.direction == Direction::Larger ? 0.0 : -kInf;
    p.band_upper = s.direction == Direction::Larger ? kInf : 0.0;
    p.verdict = Verdict::Inconclusive;
    p.reason = std::string("too few ") + (s.successes_only ? "successful " : "") + "trials on one side to compare (" +
               std::to_string(p.n) + ", the rules ask for " + std::to_string(ctx.rules.min_trials_per_group) + ")";
    p.undecided_because = "too few trials to estimate it";
    return p;
  }
  if (s.paper_range) {
    p.band_reason = fmt("the paper's %g to %g", (*s.paper_range)[0], (*s.paper_range)[1]);
    // The range is in the difference's own unit (cm/s, N, % of steps): the
    // rate margin, a share of trials, does not apply to it.
    return size_part(p, (*s.paper_range)[0], (*s.paper_range)[1], ctx.rules, 0.0);
  }
  p.band_reason = s.direction == Direction::Larger ? "the paper: larger" : "the paper: smaller";
  return direction_part(p, s.direction, ctx.rules);
}

std::vector<ClaimPart> speed_parts(const PartSpec& s, Context& ctx) {
  const auto& all = experiment_records(ctx.records, s.experiment);
  std::vector<std::string> names;
  for (const TrialRecord& r : all) {
    if (std::find(names.begin(), names.end(), r.condition_name) == names.end()) names.push_back(r.condition_name);
  }
  std::vector<ClaimPart> parts;
  std::vector<std::string> unjudged;
  const auto speed = [](const TrialRecord& r) { return kCmPerM * r.result.mean_speed_mps; };
  for (const std::string& name : names) {
    Records ok;
    for (const TrialRecord* r : condition(all, name)) {
      if (r->result.success) ok.push_back(r);
    }
    if (static_cast<int>(ok.size()) < s.min_successes) {
      unjudged.push_back(name + " (" + std::to_string(ok.size()) + ")");
      continue;
    }
    ClaimPart p;
    p.what = "mean ball speed of the successful trials, " + name;
    p.kind = "speed_range";
    p.method = kSeedBootstrap;
    p.unit = "cm/s";
    p.n = static_cast<int>(ok.size());
    p.value = seed_bootstrap_mean_interval(seeded_values(ok, speed), ctx.seed + parts.size(), ctx.rules.bootstrap_resamples);
    p.band_reason = fmt("the paper's %g-%g cm/s", s.range_cm_per_s[0], s.range_cm_per_s[1]);
    p = size_part(p, s.range_cm_per_s[0], s.range_cm_per_s[1], ctx.rules, 0.0);
    parts.push_back(p);
  }
  std::string listed;
  for (const std::string& u : unjudged) listed += (listed.empty() ? "" : ", ") + u;
  ctx.mechanism.push_back(std::to_string(parts.size()) + " of " + std::to_string(names.size()) +
                          " conditions have at least " + std::to_string(s.min_successes) + " successes" +
                          (listed.empty() ? std::string() : "; not judged (successes): " + listed));
  if (parts.empty()) {
    ClaimPart p;
    p.what = "successful trials in any condition";
    p.kind = "speed_range";
    p.method = "count";
    p.unit = "trials";
    p.verdict = Verdict::NotReproduced;
    p.band_lower = s.min_successes;
    p.band_upper = kInf;
    p.value = {0.0, 0.0, 0.0};
    for (const TrialRecord& r : all) p.value.estimate += r.result.success ? 1.0 : 0.0;
    p.value.lower = p.value.upper = p.value.estimate;
    p.band_reason = "a condition with a speed to judge";
    p.reason = "no condition rolled the ball 3 m often enough for its speed to be judged";
    parts.push_back(p);
  }
  return parts;
}

Claim judge_claim(const ClaimSpec& spec, const PaperRecords& records, const ClaimRules& rules) {
  Claim c;
  c.number = spec.number;
  c.id = spec.id;
  c.statement = spec.statement;
  c.figure = spec.figure;
  Context ctx{records, rules, rules.bootstrap_seed + kSeedsPerClaim * static_cast<std::uint64_t>(spec.number), {}, {}};
  for (const PartSpec& s : spec.parts) {
    ++ctx.seed;
    switch (s.kind) {
      case PartKind::Rate: c.parts.push_back(rate_part(s, ctx)); break;
      case PartKind::Rise: c.parts.push_back(rise_part(s, ctx)); break;
      case PartKind::LargestRise: c.parts.push_back(largest_rise_part(s, ctx)); break;
      case PartKind::FailureMode: c.parts.push_back(failure_mode_part(s, ctx)); break;
      case PartKind::Difference: c.parts.push_back(difference_part(s, ctx)); break;
      case PartKind::SpeedRange: {
        // Its k-th condition resampled with seed ctx.seed + k: the parts
        // after it start beyond those, so no two parts share a stream.
        const std::vector<ClaimPart> more = speed_parts(s, ctx);
        c.parts.insert(c.parts.end(), more.begin(), more.end());
        if (!more.empty()) ctx.seed += more.size() - 1;
        break;
      }
    }
  }
  c.headline = std::min(spec.headline, c.parts.size() - 1);
  std::vector<Verdict> v;
  for (const ClaimPart& p : c.parts) v.push_back(p.verdict);
  c.verdict = combine(v);
  for (const std::string& m : ctx.mechanism) c.mechanism += (c.mechanism.empty() ? "" : "; ") + m;
  return c;
}

/// The records in one order, condition by condition and seed by seed,
/// whatever order the sweep's threads finished them in: the bootstrap adds
/// each seed's values in the order they come (and floating-point sums
/// depend on it), so claims.json is the same on every run of the same
/// trials.
std::vector<TrialRecord> in_canonical_order(std::vector<TrialRecord> records) {
  std::stable_sort(records.begin(), records.end(), [](const TrialRecord& a, const TrialRecord& b) {
    return std::tie(a.condition_name, a.seed) < std::tie(b.condition_name, b.seed);
  });
  return records;
}

json part_json(const ClaimPart& p) {
  const auto edge = [](double x) { return std::isfinite(x) ? json(x) : json(nullptr); };
  json j = {{"what", p.what},
            {"kind", p.kind},
            {"method", p.method},
            {"unit", p.unit},
            {"n", p.n},
            {"value", interval_json(p.value)},
            {"band", {{"lower", edge(p.band_lower)}, {"upper", edge(p.band_upper)}, {"reason", p.band_reason}}},
            {"verdict", std::string(kVerdictNames[static_cast<int>(p.verdict)])},
            {"reason", p.reason}};
  if (p.p_value) j["p_value"] = *p.p_value;
  if (p.verdict == Verdict::Inconclusive) {
    j["trials_to_decide"] = p.trials_to_decide ? json(*p.trials_to_decide) : json(nullptr);
    if (!p.trials_to_decide) j["undecided_because"] = p.undecided_because;
  }
  if (!p.context.empty()) j["context"] = p.context;
  return j;
}

json rules_json(const ClaimRules& r, const std::string& source) {
  return {{"source", source},
          {"confidence", r.confidence},
          {"alpha", r.alpha},
          {"rate_margin", r.rate_margin},
          {"dominant_share", r.dominant_share},
          {"bootstrap_resamples", r.bootstrap_resamples},
          {"bootstrap_seed", r.bootstrap_seed},
          {"decide_up_to_trials", r.decide_up_to_trials},
          {"min_trials_per_group", r.min_trials_per_group},
          {"trials_to_decide", "for an inconclusive part: how large its n (trials, failures or the smaller group) "
                               "would have to be to decide it at the same estimate"},
          {"rate", "not reproduced: Fisher's exact test (two-sided) p < alpha, or the Wilson interval wholly outside "
                   "the paper's rate +- rate_margin; reproduced: the interval wholly inside it"},
          {"size", "not reproduced: the interval wholly outside the paper's size +- margin, or wholly on the other "
                   "side of zero; reproduced: inside it and on the paper's side of zero"},
          {"direction", "reproduced: the interval wholly on the paper's side of zero; not reproduced: wholly on the "
                        "other"},
          {"groups", "a difference of means needs at least min_trials_per_group trials on each side; with fewer it "
                     "is inconclusive, and no N decides it (a difference of rates is judged at any n: Newcombe's "
                     "interval widens with fewer trials)"},
          {"intervals", "95 %: Wilson (a rate), Newcombe's hybrid score (a difference of rates), percentile bootstrap "
                        "by seed (means, differences of means, pooled shares: the trials of one seed share its "
                        "terrain and noise, so seeds are resampled, not trials)"}};
}

}  // namespace

namespace {

ClaimsFile read_claims_file(const std::string& path) {
  const YAML::Node doc = config::load_yaml_file(path);
  ClaimsFile f;
  f.source = path;
  const Node top{doc, "", path};
  if (!doc.IsMap()) throw ConfigError(path + ": expected a mapping with rules and claims");
  top.only({"rules", "claims"});
  f.rules = read_rules({top.need("rules"), "rules", path});
  const YAML::Node claims = top.need("claims");
  if (!claims.IsSequence() || claims.size() == 0) throw ConfigError(path + ": claims: expected a list of claims");
  std::set<std::string> ids;
  for (std::size_t k = 0; k < claims.size(); ++k) {
    f.claims.push_back(read_claim({claims[k], "claims[" + std::to_string(k) + "]", path}));
    if (!ids.insert(f.claims.back().id).second) {
      throw ConfigError(path + ": claims[" + std::to_string(k) + "].id: '" + f.claims.back().id + "' is used twice");
    }
  }
  return f;
}

}  // namespace

ClaimsFile load_claims_file(const std::string& path) {
  try {
    return read_claims_file(path);
  } catch (const YAML::Exception& e) {
    // What the checks above do not name (a key that is itself a list, ...):
    // still a one-line error naming the file and the place.
    throw ConfigError(path + ": " + e.what());
  }
}

std::vector<std::pair<std::string, std::string>> claim_metrics() {
  std::vector<std::pair<std::string, std::string>> out;
  for (const Metric& m : metrics()) out.emplace_back(m.name, m.unit);
  return out;
}

ClaimPart judge_rate(int k, int n, int paper_k, int paper_n, const ClaimRules& rules) {
  ClaimPart p;
  p.kind = "rate";
  p.method = "wilson + fisher";
  p.unit = "share";
  p.n = n;
  double pv = 1.0;
  p.verdict = rate_verdict(k, n, paper_k, paper_n, rules, pv, p.value);
  p.p_value = pv;
  const double paper = static_cast<double>(paper_k) / paper_n;
  p.band_lower = paper - rules.rate_margin;
  p.band_upper = paper + rules.rate_margin;
  p.band_reason = fmt("the paper's %.0f of %.0f, +-", paper_k, paper_n) + fmt("%.0f points", 100 * rules.rate_margin);
  if (p.verdict == Verdict::NotReproduced) {
    p.reason = pv < rules.alpha ? fmt("%.0f of %.0f against the paper's ", k, n) +
                                      fmt("%.0f of %.0f: Fisher's p = %.2g", paper_k, paper_n, pv)
                                : fmt("our interval %.2f-%.2f lies outside the paper's rate +- the margin", p.value.lower,
                                      p.value.upper);
  } else if (p.verdict == Verdict::Reproduced) {
    p.reason = fmt("our interval %.2f-%.2f lies within the paper's rate +- the margin", p.value.lower, p.value.upper);
  } else {
    p.reason = fmt("no contradiction (p = %.2f), but our interval %.2f-%.2f reaches beyond the margin", pv,
                   p.value.lower, p.value.upper);
    const double rate = n > 0 ? static_cast<double>(k) / n : 0.0;
    p.trials_to_decide = first_deciding(n, rules, [&](int big_n) {
      double p2 = 1.0;
      Interval v2;
      const int k2 = static_cast<int>(std::lround(rate * big_n));
      return rate_verdict(k2, big_n, paper_k, paper_n, rules, p2, v2) != Verdict::Inconclusive;
    });
    if (!p.trials_to_decide) p.undecided_because = "the estimate lies on the band's edge";
  }
  return p;
}

Verdict judge_size(const Interval& value, double lo, double hi, double margin) {
  if (!std::isfinite(value.lower) || !std::isfinite(value.upper)) return Verdict::Inconclusive;
  const double band_lo = lo - margin, band_hi = hi + margin;
  const bool directional = lo > 0.0;  // the paper claims an effect of that sign
  if (value.upper < band_lo || value.lower > band_hi || (directional && value.upper < 0.0)) return Verdict::NotReproduced;
  if (value.lower >= band_lo && value.upper <= band_hi && (!directional || value.lower > 0.0)) return Verdict::Reproduced;
  return Verdict::Inconclusive;
}

Verdict judge_direction(const Interval& value, Direction d) {
  if (!std::isfinite(value.lower) || !std::isfinite(value.upper)) return Verdict::Inconclusive;
  const bool above = value.lower > 0.0, below = value.upper < 0.0;
  if (d == Direction::Larger ? above : below) return Verdict::Reproduced;
  if (d == Direction::Larger ? below : above) return Verdict::NotReproduced;
  return Verdict::Inconclusive;
}

Verdict judge_share_at_least(const Interval& value, double share) {
  if (!std::isfinite(value.lower) || !std::isfinite(value.upper)) return Verdict::Inconclusive;
  if (value.lower >= share) return Verdict::Reproduced;
  if (value.upper < share) return Verdict::NotReproduced;
  return Verdict::Inconclusive;
}

Verdict combine(const std::vector<Verdict>& verdicts) {
  if (std::any_of(verdicts.begin(), verdicts.end(), [](Verdict v) { return v == Verdict::NotReproduced; })) {
    return Verdict::NotReproduced;
  }
  if (!verdicts.empty() &&
      std::all_of(verdicts.begin(), verdicts.end(), [](Verdict v) { return v == Verdict::Reproduced; })) {
    return Verdict::Reproduced;
  }
  return Verdict::Inconclusive;
}

std::vector<Claim> judge_claims(const PaperRecords& records, const ClaimsFile& file) {
  const PaperRecords r{in_canonical_order(records.figure2), in_canonical_order(records.wall)};
  std::vector<Claim> out;
  for (const ClaimSpec& spec : file.claims) out.push_back(judge_claim(spec, r, file.rules));
  return out;
}

json claims_to_json(const std::vector<Claim>& claims, const ClaimsFile& file) {
  json list = json::array();
  std::map<std::string, int> counts;
  for (std::string_view v : kVerdictNames) counts[std::string(v)] = 0;
  for (const Claim& c : claims) {
    json parts = json::array();
    for (const ClaimPart& p : c.parts) parts.push_back(part_json(p));
    const std::string verdict(kVerdictNames[static_cast<int>(c.verdict)]);
    list.push_back({{"number", c.number},
                    {"id", c.id},
                    {"headline", c.headline},
                    {"statement", c.statement},
                    {"figure", c.figure},
                    {"parts", parts},
                    {"verdict", verdict},
                    {"mechanism", c.mechanism}});
    ++counts[verdict];
  }
  return {{"schema", kClaimsSchema}, {"rules", rules_json(file.rules, file.source)}, {"counts", counts}, {"claims", list}};
}

nlohmann::json interval_json(const Interval& v) {
  const auto edge = [](double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr); };
  return {{"estimate", edge(v.estimate)}, {"lower", edge(v.lower)}, {"upper", edge(v.upper)}};
}

}  // namespace scarab::experiments
