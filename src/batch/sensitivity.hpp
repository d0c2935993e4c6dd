#pragma once
// Sensitivity of the paper's claims to the physical parameters we had to
// choose (issue "scarab paper"): every trial of the paper's experiments
// again with one parameter scaled (by default to 70 % and 130 % of its
// value), judged claim by claim, so that a reader sees which verdicts hold
// whatever the uncertain values are. The variations run as one experiment
// (conditions "VARIATION|CONDITION"), so they resume and parallelise like
// any sweep.
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "analysis/claims.hpp"
#include "batch/sweep.hpp"

namespace scarab::experiments {

/// One parameter scaled by one factor: the override KEY=*FACTOR.
struct Variation {
  std::string parameter;  // a scenario key, e.g. world.friction.rubber.laminate
  std::string level;      // the factor's name, e.g. "-30%"
  double factor = 1.0;
  std::string name() const { return parameter + "@" + level; }
};

/// Reads a sensitivity file (configs/experiments/sensitivity.yaml): its
/// factors (name: multiplier in (0, 10]) and parameters (scenario keys
/// holding numbers); every parameter x factor. Throws ConfigError naming
/// the file and the entry.
std::vector<Variation> load_variations(const std::string& path);

/// Separator of the variation's and the paper condition's names.
inline constexpr char kVariationSeparator = '|';
/// The wall experiment's conditions carry this prefix inside the combined
/// experiment, so that its records can be told from Fig. 2's.
inline constexpr const char* kWallPrefix = "wall/";

/// A variation some condition's model cannot take (the scaled value is
/// outside the field's allowed range there), with the reason.
struct SkippedVariation {
  Variation variation;
  std::string reason;
};

struct SensitivityPlan {
  Experiment experiment;                 // the variations that every condition takes
  std::vector<Variation> variations;     // those, in order
  std::vector<SkippedVariation> skipped;
};

/// Every condition of Fig. 2 and the wall experiment under every variation,
/// as one experiment with the given trials and first seed. Every condition
/// is resolved here, so nothing fails once trials run; a variation that
/// any condition refuses is left out whole (a claim judged without some of
/// its conditions would mislead) and listed with the reason.
SensitivityPlan plan_sensitivity(const Experiment& figure2, const Experiment& wall,
                                 const std::vector<Variation>& variations, int trials, long first_seed);

/// The records of one variation, renamed back to the paper's conditions.
PaperRecords records_of(const std::vector<TrialRecord>& records, const Variation& v);

/// sensitivity.json: per claim its headline number and verdict with the
/// nominal parameters and under each variation, the largest change, and
/// whether the verdict survives every variation.
nlohmann::json sensitivity_summary(const std::vector<Claim>& nominal, const SensitivityPlan& plan,
                                   const std::vector<std::vector<Claim>>& varied, int trials_per_condition);

}  // namespace scarab::experiments
