// The paper's claims judged by the rules of configs/paper/claims.yaml: the
// rules at their boundaries (the cases a reviewer would check), then the
// claims on constructed trial records.
#include "analysis/claims.hpp"
#include "analysis/statistics.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "config/yaml_io.hpp"
#include "support/temp_dir.hpp"
#include "support/alpha_legs.hpp"

namespace scarab::experiments {
namespace {
using namespace scarab::alpha;  // ALPHA's legs by name

using nlohmann::json;

const ClaimsFile& paper_claims() {
  static const ClaimsFile f = load_claims_file(std::string(SCARAB_SOURCE_DIR) + "/configs/paper/claims.yaml");
  return f;
}
const ClaimRules& rules() { return paper_claims().rules; }

// ---- the rules at their boundaries ------------------------------------------

TEST(ClaimRules, OneOfTwentyAgainstThreeOfFiveIsNotReproduced) {
  const ClaimPart p = judge_rate(1, 20, 3, 5, rules());
  EXPECT_EQ(p.verdict, Verdict::NotReproduced);
  EXPECT_NEAR(*p.p_value, 0.0162, 5e-4);  // Fisher, two-sided
}

TEST(ClaimRules, TenOfTwentyAgainstNoneOfFiveIsNotReproduced) {
  // Fisher cannot tell (p = 0.061), but our interval 0.30-0.70 lies wholly
  // outside 0 +- 0.2.
  const ClaimPart p = judge_rate(10, 20, 0, 5, rules());
  EXPECT_NEAR(*p.p_value, 0.0613, 5e-4);
  EXPECT_GT(*p.p_value, rules().alpha);
  EXPECT_GT(p.value.lower, 0.2);
  EXPECT_EQ(p.verdict, Verdict::NotReproduced);
}

TEST(ClaimRules, FiveOfTwentyAgainstFiveOfFiveIsNotReproduced) {
  const ClaimPart p = judge_rate(5, 20, 5, 5, rules());
  EXPECT_EQ(p.verdict, Verdict::NotReproduced);
  EXPECT_NEAR(*p.p_value, 0.0047, 2e-4);
}

TEST(ClaimRules, TwentyOfTwentyAgainstFiveOfFiveIsReproduced) {
  const ClaimPart p = judge_rate(20, 20, 5, 5, rules());
  EXPECT_EQ(p.verdict, Verdict::Reproduced);
  EXPECT_NEAR(p.value.lower, 0.8389, 1e-4);  // Wilson 20/20, inside 1 - 0.2
}

TEST(ClaimRules, TwentyOfTwentyAgainstFourOfFiveIsNotContradicted) {
  const ClaimPart p = judge_rate(20, 20, 4, 5, rules());
  EXPECT_NE(p.verdict, Verdict::NotReproduced);
  EXPECT_NEAR(*p.p_value, 0.2, 1e-6);
  EXPECT_EQ(p.verdict, Verdict::Reproduced);  // within 0.8 +- 0.2
}

TEST(ClaimRules, ARateReachingAboveThePapersNoneOfFivePlusTheMarginIsNotReproducedYet) {
  // 3 of 20 against 0 of 5: no contradiction (p = 1, and 0.05-0.36 is not
  // wholly above 0.2), but no equivalence either: it reaches above 0.2.
  const ClaimPart p = judge_rate(3, 20, 0, 5, rules());
  EXPECT_GT(*p.p_value, rules().alpha);
  EXPECT_LT(p.value.lower, 0.2);
  EXPECT_GT(p.value.upper, 0.2);
  EXPECT_EQ(p.verdict, Verdict::Inconclusive);
  EXPECT_EQ(judge_rate(0, 20, 0, 5, rules()).verdict, Verdict::Reproduced);  // 0-0.16 within 0 +- 0.2
}

TEST(ClaimRules, ARiseOfFivePointsAgainstTheSixtyThePaperShowsIsNotReproduced) {
  // +5 (-12, +24) against +60: its upper bound excludes 60 - 20.
  EXPECT_EQ(judge_size({0.05, -0.12, 0.24}, 0.6, 0.6, rules().rate_margin), Verdict::NotReproduced);
  EXPECT_EQ(judge_size({0.05, -0.12, 0.24}, 0.6, 0.8, rules().rate_margin), Verdict::NotReproduced);
  // A rise the size of the paper's is reproduced; one straddling the band's
  // edge is not decided.
  EXPECT_EQ(judge_size({0.7, 0.5, 0.85}, 0.6, 0.8, rules().rate_margin), Verdict::Reproduced);
  EXPECT_EQ(judge_size({0.5, 0.3, 0.7}, 0.6, 0.8, rules().rate_margin), Verdict::Inconclusive);
  // Against "up to 80 points" (20 to 80): no rise at all is not a
  // contradiction of a small rise, but a fall is.
  EXPECT_EQ(judge_size({0.0, -0.16, 0.16}, 0.2, 0.8, rules().rate_margin), Verdict::Inconclusive);
  EXPECT_EQ(judge_size({-0.3, -0.5, -0.1}, 0.2, 0.8, rules().rate_margin), Verdict::NotReproduced);
}

TEST(ClaimRules, SignsAndSharesAreJudgedByWhereTheWholeIntervalLies) {
  EXPECT_EQ(judge_direction({1.0, 0.2, 1.8}, Direction::Larger), Verdict::Reproduced);
  EXPECT_EQ(judge_direction({-1.0, -1.8, -0.2}, Direction::Larger), Verdict::NotReproduced);
  EXPECT_EQ(judge_direction({-1.0, -1.8, -0.2}, Direction::Smaller), Verdict::Reproduced);
  EXPECT_EQ(judge_direction({0.1, -0.5, 0.7}, Direction::Larger), Verdict::Inconclusive);
  EXPECT_EQ(judge_direction({0.0, std::nan(""), std::nan("")}, Direction::Larger), Verdict::Inconclusive);
  EXPECT_EQ(judge_share_at_least({0.7, 0.55, 0.85}, 0.5), Verdict::Reproduced);
  EXPECT_EQ(judge_share_at_least({0.3, 0.15, 0.45}, 0.5), Verdict::NotReproduced);
  EXPECT_EQ(judge_share_at_least({0.5, 0.3, 0.7}, 0.5), Verdict::Inconclusive);
  EXPECT_EQ(combine({Verdict::Reproduced, Verdict::Reproduced}), Verdict::Reproduced);
  EXPECT_EQ(combine({Verdict::Reproduced, Verdict::Inconclusive}), Verdict::Inconclusive);
  EXPECT_EQ(combine({Verdict::Inconclusive, Verdict::NotReproduced}), Verdict::NotReproduced);
  EXPECT_EQ(combine({}), Verdict::Inconclusive);
}

TEST(ClaimRules, AnUndecidedRateSaysWhatNWouldDecideIt) {
  // 14 of 20 against 5 of 5: p = 0.27 and 0.48-0.85 reaches below 0.8.
  const ClaimPart p = judge_rate(14, 20, 5, 5, rules());
  ASSERT_EQ(p.verdict, Verdict::Inconclusive);
  ASSERT_TRUE(p.trials_to_decide.has_value());
  // At 70 % the Wilson interval falls wholly below 0.8 once N is large
  // enough (Fisher alone never rejects 5 of 5 here: 0.7^5 = 0.17), and not
  // before.
  const int n = *p.trials_to_decide;
  EXPECT_NE(judge_rate(static_cast<int>(std::lround(0.7 * n)), n, 5, 5, rules()).verdict, Verdict::Inconclusive);
  EXPECT_EQ(judge_rate(static_cast<int>(std::lround(0.7 * (n - 1))), n - 1, 5, 5, rules()).verdict, Verdict::Inconclusive);
  // 16 of 20 (80 %) against 5 of 5 lies on the band's edge: no N decides.
  EXPECT_FALSE(judge_rate(16, 20, 5, 5, rules()).trials_to_decide.has_value());
}

TEST(ClaimRules, TheFileIsReadAndABadOneIsRefusedWithTheKeyNamed) {
  const ClaimsFile& f = paper_claims();
  EXPECT_EQ(f.claims.size(), 11u);
  EXPECT_EQ(f.rules.alpha, 0.05);
  EXPECT_EQ(f.rules.rate_margin, 0.2);
  const auto dir = testing::make_temp_dir();
  const auto error_of = [&](const std::string& text) {
    testing::write_file(dir / "claims.yaml", text);
    try {
      load_claims_file((dir / "claims.yaml").string());
    } catch (const config::ConfigError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  const std::string head = "rules: {confidence: 0.95, alpha: 0.05, rate_margin: 0.2, dominant_share: 0.5, "
                           "min_trials_per_group: 5, bootstrap_resamples: 4000, bootstrap_seed: 1, decide_up_to_trials: 100}\n";
  const std::string claim = "claims:\n  - {number: 1, id: a, figure: F, statement: S, parts: [";
  EXPECT_NE(error_of(head + claim + "{kind: guess}]}\n").find("claims[0].parts[0].kind: 'guess'"), std::string::npos);
  EXPECT_NE(error_of(head + claim + "{kind: rate, condition: x, paper: [6, 5]}]}\n").find("claims[0].parts[0].paper"),
            std::string::npos);
  EXPECT_NE(error_of(head + claim +
                     "{kind: difference, what: w, a: {metric: height}, b: {metric: tripod_percent}, direction: larger}]}\n")
                .find("claims[0].parts[0].a.metric: 'height': unknown"),
            std::string::npos);
  EXPECT_NE(error_of(head + claim + "{kind: failure_mode, conditions: [x], failure: exploded}]}\n")
                .find("failure: 'exploded': not a failure kind"),
            std::string::npos);
  EXPECT_NE(error_of("rules: {confidence: 0.9}\nclaims: []\n").find("rules.confidence: 0.9 is outside [0.95, 0.95]"),
            std::string::npos);
  EXPECT_NE(error_of(head + claim + "{kind: rate, condition: x, paper: [1, 5], extra: 2}]}\n").find("extra: unknown key"),
            std::string::npos);
  // A list where a name belongs: named, not a crash.
  EXPECT_NE(error_of(head + claim + "{kind: largest_rise, rises: [[{a: 1}, b]], paper: [0.8, 0.8]}]}\n")
                .find("claims[0].parts[0].rises: expected a list of [from, to] pairs of condition names"),
            std::string::npos);
  EXPECT_NE(error_of(head + claim + "{kind: failure_mode, conditions: [[x]], failure: fell_sideways}]}\n")
                .find("claims[0].parts[0].conditions: expected a list of names"),
            std::string::npos);
  // A claim, a part or a selector written as a list or a single value is
  // named as such, not reported as every key "missing".
  EXPECT_NE(error_of(head + "claims:\n  - [1, a, F, S]\n").find("claims[0]: expected key: value lines, got a list"),
            std::string::npos);
  EXPECT_NE(error_of(head + claim + "[rate, x, [1, 5]]]}\n").find("claims[0].parts[0]: expected key: value lines, got a list"),
            std::string::npos);
  EXPECT_NE(error_of(head + claim + "{kind: difference, what: w, metric: tripod_percent, a: soft, b: {}, direction: larger}]}\n")
                .find("claims[0].parts[0].a: expected key: value lines"),
            std::string::npos);
  EXPECT_NE(error_of("rules: [0.95]\nclaims: []\n").find("rules: expected key: value lines, got a list"), std::string::npos);
  // A condition named twice would have its trials counted twice.
  EXPECT_NE(error_of(head + claim + "{kind: failure_mode, conditions: [x, y, x], failure: fell_sideways}]}\n")
                .find("claims[0].parts[0].conditions: 'x' given twice"),
            std::string::npos);
  // A word that is neither true nor false is refused, not read as false;
  // YAML's spellings of the two are read as every config file reads them.
  const std::string difference = "{kind: difference, what: w, metric: tripod_percent, a: {}, b: {}, direction: larger";
  EXPECT_NE(error_of(head + claim + difference + ", successes_only: maybe}]}\n")
                .find("claims[0].parts[0].successes_only: expected true or false, got 'maybe'"),
            std::string::npos);
  const auto successes_only = [&](const std::string& word) {
    testing::write_file(dir / "claims.yaml", head + claim + difference + ", successes_only: " + word + "}]}\n");
    return load_claims_file((dir / "claims.yaml").string()).claims.at(0).parts.at(0).successes_only;
  };
  EXPECT_TRUE(successes_only("true"));
  EXPECT_TRUE(successes_only("True"));
  EXPECT_FALSE(successes_only("false"));
  EXPECT_FALSE(successes_only("no"));
  // A count must be whole, and a key once.
  EXPECT_NE(error_of(head + claim + "{kind: speed_range, range_cm_per_s: [10, 20], min_successes: 2.5}]}\n")
                .find("claims[0].parts[0].min_successes: expected an integer in [1, 1000], got '2.5'"),
            std::string::npos);
  EXPECT_NE(error_of(head + claim + "{kind: speed_range, range_cm_per_s: [10, 20], min_successes: 1001}]}\n")
                .find("claims[0].parts[0].min_successes: value 1001 is out of range (allowed: [1, 1000])"),
            std::string::npos);
  EXPECT_NE(error_of(head + claim + "{kind: speed_range, range_cm_per_s: [20, 10], min_successes: 2}]}\n")
                .find("claims[0].parts[0].range_cm_per_s: [20, 10]: expected [low, high] with low <= high"),
            std::string::npos);
  EXPECT_NE(error_of(head + claim + "{kind: rate, kind: rise, condition: x, paper: [1, 5]}]}\n")
                .find("claims[0].parts[0].kind: given twice"),
            std::string::npos);
  EXPECT_NE(error_of(head + claim + "{kind: guess}]}\n").find("expected one of rate, rise, largest_rise"),
            std::string::npos);
  // A key at the top level is named without a leading dot.
  const std::string top = error_of("claims: []\n");
  EXPECT_NE(top.find("claims.yaml: rules: missing"), std::string::npos) << top;
  EXPECT_EQ(top.find(": .rules"), std::string::npos) << top;
}

// ---- the claims on constructed records --------------------------------------

const std::vector<std::string> kSetups = {"NL/LCPG", "NL/LCPG+ROC", "FL/LCPG", "FL/LCPG+ROC", "FL+SM/LCPG+ROC"};

TrialRecord record(const std::string& ball, const std::string& terrain, const std::string& setup, bool success,
                   long seed, double speed_mps = 0.12, Failure failure = Failure::PushedInPlace) {
  const auto slash = setup.find('/');
  std::string controller = setup.substr(slash + 1);
  for (char& ch : controller) ch = static_cast<char>(std::tolower(ch));
  TrialRecord r;
  r.condition_name = (terrain == "wall" ? ball : ball + "/" + terrain + "/" + setup);
  r.id = r.condition_name + "#" + std::to_string(seed);
  r.condition = {ball, terrain, setup.substr(0, slash), controller};
  r.seed = seed;
  TrialResult& t = r.result;
  t.legs = alpha_robot_description().legs;
  t.success = success;
  t.failure = success ? Failure::None : failure;
  t.duration_s = 20.0;
  t.ball_distance_m = success ? 3.0 : 0.5;
  t.mean_speed_mps = speed_mps;
  t.support = {0.6, 0.1, 0.3};
  t.roll_activation = 0.2;
  t.pitch_activation = 0.3;
  t.loads.ball_load_n = {0.0, 2.0, 6.0, 0.0, 2.5, 5.5};
  t.loads.ground_load_n = {9.0, 0.0, 0.0, 9.0, 0.0, 0.0};
  t.duty_factor = {0.6, 0.4, 0.8, 0.6, 0.4, 0.8};
  return r;
}

/// Every Fig. 2 condition with `successes` of `trials` successful.
std::vector<TrialRecord> figure2(int trials, int successes) {
  std::vector<TrialRecord> out;
  for (const char* ball : {"soft", "rigid"}) {
    for (const char* terrain : {"flat", "uneven"}) {
      for (const std::string& setup : kSetups) {
        for (int t = 0; t < trials; ++t) out.push_back(record(ball, terrain, setup, t < successes, 1001 + t));
      }
    }
  }
  return out;
}

void set_successes(std::vector<TrialRecord>& all, const std::string& condition_name, int successes) {
  int k = 0;
  for (TrialRecord& r : all) {
    if (r.condition_name != condition_name) continue;
    r.result.success = k++ < successes;
    r.result.failure = r.result.success ? Failure::None : Failure::FellOffPitch;
  }
}

Claim claim(const PaperRecords& records, const std::string& id) {
  for (const Claim& c : judge_claims(records, paper_claims())) {
    if (c.id == id) return c;
  }
  throw std::runtime_error("no claim " + id);
}

const ClaimPart& part(const Claim& c, const std::string& what_contains) {
  for (const ClaimPart& p : c.parts) {
    if (p.what.find(what_contains) != std::string::npos) return p;
  }
  throw std::runtime_error("no part " + what_contains + " in " + c.id);
}

TEST(Claims, SoftFlatSuccessIsJudgedAgainstThePapersFiveOfFive) {
  PaperRecords all;
  all.figure2 = figure2(20, 20);
  EXPECT_EQ(claim(all, "soft_flat_all_setups").verdict, Verdict::Reproduced);
  all.figure2 = figure2(20, 0);
  const Claim none = claim(all, "soft_flat_all_setups");
  EXPECT_EQ(none.verdict, Verdict::NotReproduced);
  EXPECT_NEAR(none.parts[0].value.upper, 0.16113, 1e-5);  // Wilson 0/20
  EXPECT_NEAR(none.parts[0].band_lower, 0.8, 1e-12);      // 5 of 5, less the margin
  EXPECT_NE(none.mechanism.find("pushed_in_place 20"), std::string::npos) << none.mechanism;
  all.figure2 = figure2(20, 16);  // 80 %: 0.58-0.92, no contradiction, no equivalence
  const Claim edge = claim(all, "soft_flat_all_setups");
  EXPECT_EQ(edge.verdict, Verdict::Inconclusive);
  EXPECT_FALSE(edge.parts[0].trials_to_decide.has_value());
}

TEST(Claims, EachLegSetupsRiseByRocIsJudgedOnItsOwn) {
  // FL rises from 0 to 16 of 20 with ROC, NL not at all: the larger rise
  // no longer hides the smaller.
  PaperRecords all;
  all.figure2 = figure2(20, 0);
  set_successes(all.figure2, "rigid/flat/FL/LCPG+ROC", 16);
  const Claim c = claim(all, "rigid_flat_roc");
  EXPECT_EQ(part(c, "rigid/flat/FL/LCPG -> ").verdict, Verdict::Reproduced);
  const ClaimPart& nl = part(c, "rigid/flat/NL/LCPG -> ");
  EXPECT_EQ(nl.verdict, Verdict::Inconclusive);
  EXPECT_NEAR(nl.value.estimate, 0.0, 1e-12);
  EXPECT_NE(c.verdict, Verdict::Reproduced);
  // And the failures of LCPG alone must be falls off in pitch.
  EXPECT_EQ(part(c, "fell_off_pitch among").verdict, Verdict::NotReproduced);  // all pushed in place
  // "Up to 80 points": the larger rise is FL's, and it is the size of the paper's.
  const ClaimPart& largest = part(c, "the largest rise");
  EXPECT_NEAR(largest.value.estimate, 0.8, 1e-12);
  EXPECT_NE(largest.verdict, Verdict::NotReproduced);
  // With no rise in either setup, the 80 points are contradicted.
  all.figure2 = figure2(20, 0);
  const Claim none = claim(all, "rigid_flat_roc");
  EXPECT_EQ(part(none, "the largest rise").verdict, Verdict::NotReproduced);
  EXPECT_EQ(none.verdict, Verdict::NotReproduced);
}

TEST(Claims, TheTarsiRiseIsJudgedAgainstThePapersSize) {
  PaperRecords all;
  all.figure2 = figure2(20, 0);
  set_successes(all.figure2, "soft/uneven/NL/LCPG+ROC", 2);
  set_successes(all.figure2, "soft/uneven/FL/LCPG+ROC", 3);  // +5 points
  const Claim small = claim(all, "tarsi_uneven_soft");
  EXPECT_EQ(small.verdict, Verdict::NotReproduced) << claims_to_json({small}, paper_claims()).dump(1);
  set_successes(all.figure2, "soft/uneven/FL/LCPG+ROC", 18);  // +80 points
  EXPECT_EQ(claim(all, "tarsi_uneven_soft").verdict, Verdict::Reproduced);
}

TEST(Claims, TheSpeedRangeIsJudgedPerConditionOnItsSuccesses) {
  PaperRecords all;
  all.figure2 = figure2(20, 20);
  EXPECT_EQ(claim(all, "speed_10_20").verdict, Verdict::Reproduced);
  EXPECT_EQ(claim(all, "speed_10_20").parts.size(), 20u);
  for (TrialRecord& r : all.figure2) {
    if (r.condition_name == "rigid/flat/NL/LCPG") r.result.mean_speed_mps = 0.25;  // one condition too fast
  }
  const Claim fast = claim(all, "speed_10_20");
  EXPECT_EQ(fast.verdict, Verdict::NotReproduced);
  EXPECT_EQ(part(fast, "rigid/flat/NL/LCPG").verdict, Verdict::NotReproduced);
  // With no success anywhere, the robot did not roll the ball: not reproduced.
  all.figure2 = figure2(20, 0);
  const Claim none = claim(all, "speed_10_20");
  EXPECT_EQ(none.verdict, Verdict::NotReproduced);
  EXPECT_EQ(none.parts.size(), 1u);
}

TEST(Claims, TheSoftMaterialsSpeedComesFromFlatSuccessesOnly) {
  PaperRecords all;
  all.figure2 = figure2(20, 20);
  for (TrialRecord& r : all.figure2) {
    if (r.condition_name == "rigid/flat/FL+SM/LCPG+ROC") r.result.mean_speed_mps = 0.10;
    // Failed uneven trials, however slow, do not count.
    if (r.condition.terrain == "uneven" && r.condition.legs == "FL") {
      r.result.success = false;
      r.result.mean_speed_mps = 0.01;
    }
  }
  const Claim c = claim(all, "soft_material_rigid_ball");
  const ClaimPart& slower = part(c, "FL+SM - FL");
  EXPECT_NEAR(slower.value.estimate, 100.0 * (0.10 - 0.12), 1e-9);
  EXPECT_EQ(slower.verdict, Verdict::Reproduced);
  EXPECT_EQ(c.verdict, Verdict::Reproduced);
}

TEST(Claims, TheLoadClaimShowsEachPairsContactBesideIt) {
  PaperRecords all;
  all.figure2 = figure2(5, 5);
  const Claim hind = claim(all, "hind_carry_more");
  EXPECT_EQ(hind.verdict, Verdict::Reproduced);
  EXPECT_NEAR(hind.parts[0].value.estimate, 11.5 - 4.5, 1e-9);
  EXPECT_NE(hind.parts[0].context.find("middle_on_ball_share 0.40"), std::string::npos) << hind.parts[0].context;
  EXPECT_NE(hind.parts[0].context.find("hind_on_ball_share 0.80"), std::string::npos) << hind.parts[0].context;
  for (TrialRecord& r : all.figure2) r.result.loads.ball_load_n[index(Leg::L2)] = 12.0;  // middle carries more
  EXPECT_EQ(claim(all, "hind_carry_more").verdict, Verdict::NotReproduced);
}

TEST(Claims, TheWallClaimCountsTrialsParallelByTheWindowRule) {
  PaperRecords all;
  all.figure2 = figure2(5, 5);
  for (const char* ball : {"soft", "rigid"}) {
    const int parallel = std::string(ball) == "soft" ? 17 : 12;  // against the paper's 80 % and 60 %
    for (int t = 0; t < 20; ++t) {
      TrialRecord r = record(ball, "wall", "FL+SM/LCPG+ROC", t < parallel, 1001 + t);
      WallResult w;
      w.contact_time_s = 5.0;
      w.parallel = r.result.success;
      w.activity = ActivitySplit{0.2, 0.3, 0.6, 0.7};
      r.result.wall = w;
      all.wall.push_back(r);
    }
  }
  const Claim wall = claim(all, "wall_parallel");
  EXPECT_EQ(part(wall, "success of wall/soft").verdict, Verdict::Reproduced);  // 0.64-0.95 within 0.8 +- 0.2
  // 12 of 20 is the paper's 60 %, but 0.39-0.78 reaches below 0.6 - 0.2:
  // more trials decide it.
  const ClaimPart& rigid = part(wall, "success of wall/rigid");
  EXPECT_EQ(rigid.verdict, Verdict::Inconclusive);
  ASSERT_TRUE(rigid.trials_to_decide.has_value());
  EXPECT_EQ(judge_rate(static_cast<int>(std::lround(0.6 * *rigid.trials_to_decide)), *rigid.trials_to_decide, 3, 5,
                       rules()).verdict,
            Verdict::Reproduced);
  EXPECT_EQ(part(wall, "roll control").verdict, Verdict::Reproduced);  // 60 % against 20 %
  EXPECT_EQ(wall.verdict, Verdict::Inconclusive) << claims_to_json({wall}, paper_claims()).dump(1);
  for (TrialRecord& r : all.wall) r.result.success = false;
  EXPECT_EQ(claim(all, "wall_parallel").verdict, Verdict::NotReproduced);
}

TEST(Claims, SharesPooledOverConditionsResampleSeeds) {
  // The NL/uneven failure mode pools four conditions, whose trials share
  // their seeds: its interval is the bootstrap by seed, widened to Wilson's
  // where that is wider.
  PaperRecords all;
  all.figure2 = figure2(20, 0);
  const Claim c = claim(all, "normal_legs_uneven");
  const ClaimPart& mode = part(c, "fell_sideways among");
  EXPECT_EQ(mode.method, "bootstrap by seed, at least Wilson's");
  EXPECT_EQ(mode.n, 80);
  EXPECT_EQ(mode.verdict, Verdict::NotReproduced);  // every failure pushed in place
}

TEST(Claims, APooledShareOfAFewFailuresAllOfOneKindIsNotCertain) {
  // Three failures over the four NL/uneven conditions, all sideways: the
  // bootstrap by seed alone would give [1, 1]; with Wilson's interval of
  // 3 of 3 (0.44-1) beside it the share is not yet "most".
  PaperRecords all;
  all.figure2 = figure2(20, 20);
  int failed = 0;
  for (TrialRecord& r : all.figure2) {
    if (r.condition.terrain == "uneven" && r.condition.legs == "NL" && failed < 3 && r.seed == 1001 + 5 * failed) {
      r.result.success = false;
      r.result.failure = Failure::FellSideways;
      ++failed;
    }
  }
  ASSERT_EQ(failed, 3);
  const Claim judged = claim(all, "normal_legs_uneven");
  const ClaimPart& mode = part(judged, "fell_sideways among");
  EXPECT_EQ(mode.n, 3);
  EXPECT_NEAR(mode.value.estimate, 1.0, 1e-12);
  EXPECT_LT(mode.value.lower, 0.5);
  EXPECT_EQ(mode.verdict, Verdict::Inconclusive);
}

TEST(Claims, ADifferenceNeedsFiveTrialsOnEachSide) {
  // The soft material's slowing with four rigid-ball successes on flat
  // ground per setup: too few to compare, whatever they show.
  PaperRecords all;
  all.figure2 = figure2(20, 0);
  set_successes(all.figure2, "rigid/flat/FL/LCPG+ROC", 4);
  set_successes(all.figure2, "rigid/flat/FL+SM/LCPG+ROC", 4);
  const Claim judged = claim(all, "soft_material_rigid_ball");
  const ClaimPart& slower = part(judged, "FL+SM - FL");
  EXPECT_EQ(slower.verdict, Verdict::Inconclusive);
  EXPECT_NE(slower.reason.find("the rules ask for 5"), std::string::npos) << slower.reason;
  EXPECT_FALSE(slower.trials_to_decide.has_value());
  EXPECT_EQ(slower.undecided_because, "too few trials to estimate it");
}

TEST(Claims, AConditionTheFileNamesButTheRunLacksIsAnError) {
  PaperRecords all;
  all.figure2 = figure2(5, 5);
  std::erase_if(all.figure2, [](const TrialRecord& r) { return r.condition_name == "rigid/flat/NL/LCPG"; });
  try {
    judge_claims(all, paper_claims());
    FAIL() << "judged a run without rigid/flat/NL/LCPG";
  } catch (const config::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("claims.yaml: claims[1].parts[0]: condition 'rigid/flat/NL/LCPG' has no trials "
                                         "in this run"),
              std::string::npos)
        << e.what();
  }
}

TEST(Claims, DoNotDependOnTheOrderInWhichTheTrialsFinished) {
  PaperRecords all;
  all.figure2 = figure2(10, 6);
  for (std::size_t k = 0; k < all.figure2.size(); k += 3) all.figure2[k].result.mean_speed_mps += 0.001 * k;
  const std::string once = claims_to_json(judge_claims(all, paper_claims()), paper_claims()).dump();
  PaperRecords shuffled = all;
  std::mt19937 rng(7);
  std::shuffle(shuffled.figure2.begin(), shuffled.figure2.end(), rng);
  EXPECT_EQ(claims_to_json(judge_claims(shuffled, paper_claims()), paper_claims()).dump(), once);
}

TEST(Claims, FileCarriesTheRulesAndEveryPartsReason) {
  PaperRecords all;
  all.figure2 = figure2(20, 14);
  const json j = claims_to_json(judge_claims(all, paper_claims()), paper_claims());
  EXPECT_EQ(j["schema"], kClaimsSchema);
  EXPECT_EQ(j["rules"]["alpha"], 0.05);
  EXPECT_EQ(j["rules"]["rate_margin"], 0.2);
  EXPECT_EQ(j["claims"].size(), 11u);
  int counted = 0;
  for (const auto& [verdict, n] : j["counts"].items()) counted += n.get<int>();
  EXPECT_EQ(counted, 11);
  for (const json& c : j["claims"]) {
    for (const json& p : c["parts"]) {
      EXPECT_FALSE(p["reason"].get<std::string>().empty()) << p.dump();
      if (p["verdict"] == "inconclusive at this N") {
        EXPECT_TRUE(p.contains("trials_to_decide")) << p.dump();
      }
      if (p["kind"] == "rate") {
        EXPECT_TRUE(p.contains("p_value")) << p.dump();
      }
    }
  }
}

}  // namespace
}  // namespace scarab::experiments
