#include "batch/sensitivity.hpp"

#include <cmath>

#include "config/yaml_io.hpp"

namespace scarab::experiments {

namespace {
/// "KEY=*FACTOR", the factor written exactly (%.17g): checked as it runs.
std::string scaling_override(const std::string& key, double factor) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.17g", factor);
  return key + "=*" + text;
}
}  // namespace

using config::ConfigError;
using nlohmann::json;

namespace {

constexpr double kMaxFactor = 10.0;

std::vector<std::pair<std::string, double>> read_factors(const YAML::Node& doc, const std::string& path) {
  const YAML::Node factors = doc["factors"];
  if (!factors || !factors.IsMap() || factors.size() == 0) {
    throw ConfigError(path + ": factors: expected a mapping of NAME: MULTIPLIER, e.g. {\"-30%\": 0.7}");
  }
  config::check_keys(factors, path, "factors");
  std::vector<std::pair<std::string, double>> out;
  for (const auto& kv : factors) {
    const std::string name = kv.first.as<std::string>();
    double f = 0.0;
    try {
      f = kv.second.as<double>();
    } catch (const YAML::Exception&) {
      f = std::nan("");
    }
    if (!(f > 0.0 && f <= kMaxFactor)) {
      throw ConfigError(path + ": factors." + name + ": expected a multiplier in (0, 10]");
    }
    out.emplace_back(name, f);
  }
  return out;
}

}  // namespace

std::vector<Variation> load_variations(const std::string& path) {
  const YAML::Node doc = config::load_yaml_file(path);
  if (!doc.IsMap()) throw ConfigError(path + ": the file must hold a mapping");
  const std::set<std::string> known = {"name", "factors", "parameters"};
  config::check_keys(doc, path, "", &known);
  const auto factors = read_factors(doc, path);
  const YAML::Node params = doc["parameters"];
  if (!params || !params.IsSequence() || params.size() == 0) {
    throw ConfigError(path + ": parameters: expected a list of scenario keys");
  }
  std::vector<Variation> out;
  std::set<std::string> listed;
  for (std::size_t k = 0; k < params.size(); ++k) {
    const std::string key = params[k].IsScalar() ? params[k].Scalar() : "";
    // Twice, its variations would share names and each collect both's records.
    if (!key.empty() && !listed.insert(key).second) {
      throw ConfigError(path + ": parameters[" + std::to_string(k) + "]: '" + key + "' given twice (each parameter once)");
    }
    for (const auto& [level, f] : factors) {
      Scenario check = default_scenario();
      try {
        apply_override(check, scaling_override(key, f));  // as the run will apply it
      } catch (const ConfigError& e) {
        throw ConfigError(path + ": parameters[" + std::to_string(k) + "]: " + e.what());
      }
      out.push_back({key, level, f});
    }
  }
  return out;
}

namespace {

/// The conditions of one variation (paper conditions with the variation's
/// override last: it scales the condition's own value, e.g. a ball preset's).
std::vector<ExperimentCondition> varied_conditions(const Experiment& figure2, const Experiment& wall,
                                                   const Variation& v) {
  const std::string scaled = scaling_override(v.parameter, v.factor);
  std::vector<ExperimentCondition> out;
  for (const auto* source : {&figure2, &wall}) {
    for (const ExperimentCondition& c : source->conditions) {
      ExperimentCondition vc;
      vc.name = v.name() + kVariationSeparator + (source == &wall ? kWallPrefix : "") + c.name;
      vc.overrides = source->base;
      vc.overrides.insert(vc.overrides.end(), c.overrides.begin(), c.overrides.end());
      vc.overrides.push_back(scaled);
      out.push_back(std::move(vc));
    }
  }
  return out;
}

}  // namespace

SensitivityPlan plan_sensitivity(const Experiment& figure2, const Experiment& wall,
                                 const std::vector<Variation>& variations, int trials, long first_seed) {
  SensitivityPlan plan;
  plan.experiment.name = "sensitivity";
  plan.experiment.trials = trials;
  plan.experiment.first_seed = first_seed;
  for (const Variation& v : variations) {
    Experiment one = plan.experiment;
    one.conditions = varied_conditions(figure2, wall, v);
    try {
      for (std::size_t c = 0; c < one.conditions.size(); ++c) scenario_for(one, {c, first_seed});
    } catch (const ConfigError& e) {
      plan.skipped.push_back({v, e.what()});
      continue;
    }
    plan.variations.push_back(v);
    plan.experiment.conditions.insert(plan.experiment.conditions.end(), one.conditions.begin(), one.conditions.end());
  }
  return plan;
}

PaperRecords records_of(const std::vector<TrialRecord>& records, const Variation& v) {
  const std::string prefix = v.name() + kVariationSeparator;
  const std::string wall_prefix = prefix + kWallPrefix;
  PaperRecords out;
  for (const TrialRecord& r : records) {
    const std::string& name = r.condition_name;
    if (name.rfind(prefix, 0) != 0) continue;
    TrialRecord renamed = r;
    const bool wall = name.rfind(wall_prefix, 0) == 0;
    renamed.condition_name = name.substr(wall ? wall_prefix.size() : prefix.size());
    (wall ? out.wall : out.figure2).push_back(std::move(renamed));
  }
  return out;
}

json sensitivity_summary(const std::vector<Claim>& nominal, const SensitivityPlan& plan,
                         const std::vector<std::vector<Claim>>& varied, int trials_per_condition) {
  const std::vector<Variation>& variations = plan.variations;
  json claims = json::array();
  int surviving = 0;
  for (std::size_t c = 0; c < nominal.size(); ++c) {
    const ClaimPart& head = nominal[c].parts.at(nominal[c].headline);
    json rows = json::array();
    bool survives = true;
    double largest = 0.0;
    for (std::size_t v = 0; v < variations.size(); ++v) {
      const Claim& vc = varied[v][c];
      const double estimate = vc.parts.at(vc.headline).value.estimate;
      const double change = estimate - head.value.estimate;
      if (std::isfinite(change)) largest = std::max(largest, std::abs(change));
      survives = survives && vc.verdict == nominal[c].verdict;
      rows.push_back({{"parameter", variations[v].parameter},
                      {"level", variations[v].level},
                      {"factor", variations[v].factor},
                      {"estimate", std::isfinite(estimate) ? json(estimate) : json(nullptr)},
                      {"verdict", std::string(kVerdictNames[static_cast<int>(vc.verdict)])}});
    }
    surviving += survives;
    claims.push_back({{"number", nominal[c].number},
                      {"id", nominal[c].id},
                      {"headline", head.what},
                      {"unit", head.unit},
                      {"nominal", {{"estimate", std::isfinite(head.value.estimate) ? json(head.value.estimate) : json(nullptr)},
                                   {"verdict", std::string(kVerdictNames[static_cast<int>(nominal[c].verdict)])}}},
                      {"largest_change", largest},
                      {"verdict_survives_every_variation", survives},
                      {"variations", rows}});
  }
  json skipped = json::array();
  for (const SkippedVariation& sv : plan.skipped) {
    skipped.push_back({{"parameter", sv.variation.parameter}, {"level", sv.variation.level}, {"reason", sv.reason}});
  }
  return {{"schema", 1},
          {"trials_per_condition", trials_per_condition},
          {"variations", static_cast<int>(variations.size())},
          {"skipped", skipped},
          {"claims_surviving", surviving},
          {"claims", claims}};
}

}  // namespace scarab::experiments
