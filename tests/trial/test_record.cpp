// The one typed trial record (record.hpp): written and read through the
// same field list, so a record survives JSON unchanged, and a record that
// does not follow the schema is refused with the key named.
#include <gtest/gtest.h>

#include <cmath>

#include "trial/record.hpp"
#include "trial/results.hpp"
#include "trial/trial.hpp"

namespace scarab::experiments {
namespace {

TrialOutcome short_wall_trial() {
  Scenario s = default_scenario();
  s.world.terrain_kind = sim::TerrainKind::Wall;
  s.trial.time_limit_s = 1.0;
  return run_trial(s);
}

TEST(Record, ATrialsRecordReadsBackAsItWasWritten) {
  TrialRecord r = make_record(short_wall_trial(), 1.25);
  r.id = "soft/wall/FL/LCPG+ROC#1";
  r.condition_name = "soft/wall/FL/LCPG+ROC";
  ASSERT_TRUE(r.result.wall.has_value());
  const nlohmann::json j = record_to_json(r);
  const TrialRecord back = record_from_json(j, "test");
  EXPECT_EQ(record_to_json(back).dump(), j.dump());
  EXPECT_EQ(back.id, r.id);
  EXPECT_EQ(back.seed, r.seed);
  EXPECT_EQ(back.condition.terrain, "wall");
  EXPECT_EQ(back.result.failure, r.result.failure);
  // 1 s of gait, no monitor: the time limit ended it, and the record says so.
  EXPECT_EQ(r.result.ended_by, TrialEnd::TimeLimit);
  EXPECT_EQ(j["ended_by"], "time_limit");
  EXPECT_EQ(back.result.ended_by, TrialEnd::TimeLimit);
  EXPECT_EQ(back.result.duty_factor, r.result.duty_factor);
  EXPECT_EQ(back.result.orientation.roll, r.result.orientation.roll);
  EXPECT_EQ(back.result.wall->yaw_to_wall_trace_deg, r.result.wall->yaw_to_wall_trace_deg);
  EXPECT_EQ(back.wall_time_s, 1.25);
  EXPECT_EQ(j["schema"], kTrialRecordSchema);
}

TEST(Record, ANaNIsWrittenAsNullAndReadBackAsNaN) {
  TrialRecord r = make_record(short_wall_trial(), 0.0);
  r.result.loads.body_on_ball_share = std::nan("");
  r.result.loads.ball_load_n[2] = std::nan("");
  const nlohmann::json j = record_to_json(r);
  EXPECT_TRUE(j["body_on_ball_share"].is_null());
  EXPECT_TRUE(j["ball_load_n"]["L3"].is_null());
  const TrialRecord back = record_from_json(j, "test");
  EXPECT_TRUE(std::isnan(back.result.loads.body_on_ball_share));
  EXPECT_TRUE(std::isnan(back.result.loads.ball_load_n[2]));
}

TEST(Record, ARecordOffTheSchemaIsRefusedWithTheKeyNamed) {
  const nlohmann::json good = record_to_json(make_record(short_wall_trial(), 0.0));
  const auto error_of = [](const nlohmann::json& j) {
    try {
      record_from_json(j, "trials.jsonl:3");
    } catch (const RecordError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  nlohmann::json missing = good;
  missing["failure_signals"].erase("ball_ahead_m");
  EXPECT_EQ(error_of(missing), "trials.jsonl:3: failure_signals.ball_ahead_m: missing");
  nlohmann::json wrong = good;
  wrong["duty_factor"]["R2"] = "a lot";
  EXPECT_EQ(error_of(wrong), "trials.jsonl:3: duty_factor: expected a number for leg R2");
  nlohmann::json bad_failure = good;
  bad_failure["failure"] = "exploded";
  EXPECT_EQ(error_of(bad_failure), "trials.jsonl:3: failure: expected null or one of the names");
  nlohmann::json old = good;
  old.erase("schema");
  EXPECT_NE(error_of(old).find("schema 1 (none given), this program reads schema " + std::to_string(kTrialRecordSchema)), std::string::npos) << error_of(old);
}

}  // namespace
}  // namespace scarab::experiments
