#pragma once
// The paper's claims (Leung, Gorb, Manoonpong 2024), each judged from a
// run's own trial records by the rules of one file, configs/paper/claims.yaml:
// the paper's numbers, the comparison and the rule per part, written before
// the run they judge. Its header states every rule; here they are computed.
// A part is reproduced, not reproduced, or inconclusive at this N (with the
// N that would decide it); a claim is reproduced when every part is, not
// reproduced when any part is, inconclusive otherwise.
#include <nlohmann/json.hpp>

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "trial/record.hpp"
#include "analysis/statistics.hpp"

namespace scarab::experiments {

/// An interval as summary.json and claims.json write it: estimate, lower,
/// upper, a non-finite edge as null.
nlohmann::json interval_json(const Interval& v);

enum class Verdict { Reproduced, NotReproduced, Inconclusive };
inline constexpr std::array<std::string_view, 3> kVerdictNames = {"reproduced", "not reproduced",
                                                                   "inconclusive at this N"};

/// The rules' numbers (claims.yaml "rules").
struct ClaimRules {
  double confidence = 0.95;  ///< only 0.95 (the intervals' z) is accepted
  double alpha = 0.05;       ///< the exact test's level
  double rate_margin = 0.2;  ///< around the paper's rate or rise, as a share
  double dominant_share = 0.5;
  int bootstrap_resamples = kBootstrapResamples;
  std::uint64_t bootstrap_seed = 20240101;
  int decide_up_to_trials = 2000;
  /// A difference needs at least this many trials on each side.
  int min_trials_per_group = 5;
};

enum class PartKind { Rate, Rise, LargestRise, FailureMode, Difference, SpeedRange };
inline constexpr std::array<std::string_view, 6> kPartKindNames = {"rate",         "rise",       "largest_rise",
                                                                   "failure_mode", "difference", "speed_range"};
enum class Direction { Larger, Smaller };

/// Which trials: an experiment's ("figure2" or "wall") with the given
/// condition levels ("" = any), and the metric taken of each.
struct TrialSelector {
  std::string experiment = "figure2";
  std::string ball, terrain, legs, controller;
  std::string metric;
};

/// One part of a claim as claims.yaml writes it.
struct PartSpec {
  std::string where;  ///< "FILE: claims[2].parts[1]", for messages
  PartKind kind = PartKind::Rate;
  std::string what;  ///< for differences; generated for the others
  std::string experiment = "figure2";
  // rate
  std::string condition;
  int paper_successes = 0, paper_trials = 0;
  // rise
  std::string from, to;
  // largest_rise: the (from, to) pairs whose largest rise is the paper's
  std::vector<std::array<std::string, 2>> rises;
  // rise, difference: the paper's size [lo, hi] (absent: a sign only)
  std::optional<std::array<double, 2>> paper_range;
  // failure_mode
  std::vector<std::string> conditions;
  std::string failure;
  // difference
  TrialSelector a, b;
  bool successes_only = false;
  Direction direction = Direction::Larger;
  std::vector<std::string> context;  ///< metrics reported beside it
  // speed_range
  std::array<double, 2> range_cm_per_s{10.0, 20.0};
  int min_successes = 2;
};

struct ClaimSpec {
  int number = 0;
  std::string id, figure, statement;
  std::size_t headline = 0;
  std::vector<PartSpec> parts;
};

struct ClaimsFile {
  std::string source;
  ClaimRules rules;
  std::vector<ClaimSpec> claims;
};

/// Reads claims.yaml; throws config::ConfigError naming the file and key
/// (unknown kinds, metrics, failure names or keys, a headline out of range).
ClaimsFile load_claims_file(const std::string& path);
/// The metrics a difference may take of a trial (name -> unit).
std::vector<std::pair<std::string, std::string>> claim_metrics();

/// One number behind a claim, judged.
struct ClaimPart {
  std::string what;
  std::string kind;
  std::string method;  // "wilson + fisher", "newcombe", "bootstrap by seed", ...
  std::string unit;
  int n = 0;  // trials (or the smaller group) behind the number
  Interval value;
  double band_lower = 0.0, band_upper = 0.0;  // what the value is judged against
  std::string band_reason;
  std::optional<double> p_value;  // the exact test's, for a rate
  Verdict verdict = Verdict::Inconclusive;
  std::string reason;  // one sentence: why this verdict
  /// Inconclusive: how large the part's n (trials, failures, or the
  /// smaller group, as `n` counts them) would have to be to decide it at
  /// the same estimate; none, with undecided_because saying why (the
  /// estimate on the band's edge, or too few trials to estimate it).
  std::optional<int> trials_to_decide;
  std::string undecided_because;
  std::string context;  // beside the number (e.g. contact shares)
};

struct Claim {
  int number = 0;
  std::string id, statement, figure;
  std::vector<ClaimPart> parts;
  std::size_t headline = 0;  // the part that stands for the claim
  Verdict verdict = Verdict::Inconclusive;
  std::string mechanism;  // what our records show, computed from them
};

/// The trial records of a `scarab paper` run: Fig. 2's matrix and the wall.
struct PaperRecords {
  std::vector<TrialRecord> figure2;
  std::vector<TrialRecord> wall;
};

/// Every claim of the file, judged. Deterministic (fixed bootstrap seeds;
/// the records are taken condition by condition, seed by seed, whatever
/// order they come in).
std::vector<Claim> judge_claims(const PaperRecords& records, const ClaimsFile& file);

/// claims.json: the rules, the counts and every claim with its parts.
/// claims.json's schema: raised whenever a key is added, renamed or removed.
/// 3: undecided_because, rules.min_trials_per_group and rules.groups;
/// 2: the rules from the claims file.
inline constexpr int kClaimsSchema = 3;
nlohmann::json claims_to_json(const std::vector<Claim>& claims, const ClaimsFile& file);

// ---- the rules, one function each (tested at their boundaries) ------------

/// Our k of n against the paper's k of n.
ClaimPart judge_rate(int successes, int trials, int paper_successes, int paper_trials, const ClaimRules& rules);
/// A difference (a rise of a rate, or of a mean) with its interval against
/// the paper's size [lo, hi] with margin: see claims.yaml.
Verdict judge_size(const Interval& value, double lo, double hi, double margin);
/// A difference against a sign only.
Verdict judge_direction(const Interval& value, Direction direction);
/// A share against "at least this share" (most of the failures).
Verdict judge_share_at_least(const Interval& value, double share);
/// Several verdicts as one.
Verdict combine(const std::vector<Verdict>& verdicts);

}  // namespace scarab::experiments
