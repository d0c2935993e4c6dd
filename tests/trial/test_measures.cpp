#include "trial/measures.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "trial/trial.hpp"
#include "support/alpha_legs.hpp"

namespace scarab::experiments {
namespace {
using namespace scarab::alpha;  // ALPHA's legs by name

TrialSample sample(double t, double roll, double pitch, bool roll_active, bool pitch_active) {
  TrialSample s{};
  s.time_s = t;
  s.roll_deg = roll;
  s.pitch_deg = pitch;
  s.roll_active = roll_active;
  s.pitch_active = pitch_active;
  return s;
}

TEST(Measures, LoadsAreMeansOverEveryStep) {
  std::vector<TrialSample> v(4, sample(0, 0, 0, false, false));
  v[0].ball_load_n[index(Leg::L3)] = 8.0;  // touching in one step of four
  v[1].ground_load_n[index(Leg::R1)] = 4.0;
  v[2].ground_load_n[index(Leg::R1)] = 4.0;
  v[3].body_on_ball = true;
  const LoadShares m = mean_loads(v, supports_of(TaskKind::Rolling, alpha::layout()), kLegCount);
  EXPECT_DOUBLE_EQ(m.ball_load_n[index(Leg::L3)], 2.0);
  EXPECT_DOUBLE_EQ(m.ground_load_n[index(Leg::R1)], 2.0);
  EXPECT_DOUBLE_EQ(m.body_on_ball_share, 0.25);
  EXPECT_DOUBLE_EQ(mean_loads({}, supports_of(TaskKind::Rolling, alpha::layout()), kLegCount).body_on_ball_share, 0.0);
}

TEST(Measures, SupportLoadsSplitByTheCommandedPhase) {
  std::vector<TrialSample> v(4, sample(0, 0, 0, false, false));
  // L1 stands on the ground: 30 N in its one commanded swing step, 10 N in
  // the other three. L3's support is the ball, not the ground it grazes.
  v[0].commanded_swing[index(Leg::L1)] = true;
  v[0].ground_load_n[index(Leg::L1)] = 30.0;
  for (int k = 1; k < 4; ++k) v[k].ground_load_n[index(Leg::L1)] = 10.0;
  v[0].commanded_swing[index(Leg::L3)] = true;
  v[0].ground_load_n[index(Leg::L3)] = 5.0;
  v[1].ball_load_n[index(Leg::L3)] = 6.0;
  const LoadShares m = mean_loads(v, supports_of(TaskKind::Rolling, alpha::layout()), kLegCount);
  EXPECT_DOUBLE_EQ(m.support_load_in_swing_n[index(Leg::L1)], 30.0);
  EXPECT_DOUBLE_EQ(m.support_load_in_stance_n[index(Leg::L1)], 10.0);
  EXPECT_DOUBLE_EQ(m.support_load_in_swing_n[index(Leg::L3)], 0.0);
  EXPECT_DOUBLE_EQ(m.support_load_in_stance_n[index(Leg::L3)], 2.0);
  // A leg never commanded to swing has no swing mean.
  EXPECT_TRUE(std::isnan(m.support_load_in_swing_n[index(Leg::R1)]));
  EXPECT_DOUBLE_EQ(m.support_load_in_stance_n[index(Leg::R1)], 0.0);
  EXPECT_TRUE(std::isnan(mean_loads({}, supports_of(TaskKind::Rolling, alpha::layout()), kLegCount).support_load_in_stance_n[index(Leg::L1)]));
}

TEST(Measures, ActivitySplitsAtTheMoment) {
  std::vector<TrialSample> v;
  for (int k = 0; k < 10; ++k) v.push_back(sample(k, 0, 0, k >= 8, k % 2 == 0));
  const ActivitySplit a = activity_around(v, 5.0);  // steps 0-4 before, 5-9 after
  EXPECT_DOUBLE_EQ(a.roll_before, 0.0);
  EXPECT_DOUBLE_EQ(a.roll_after, 0.4);
  EXPECT_DOUBLE_EQ(a.pitch_before, 0.6);
  EXPECT_DOUBLE_EQ(a.pitch_after, 0.4);
}

TEST(Measures, OrientationHistogramBinsEveryStepOnce) {
  const std::vector<TrialSample> v = {sample(0, -90.0, 0.0, false, false), sample(1, 2.5, -62.0, false, false),
                                      sample(2, 120.0, std::nan(""), false, false)};
  const OrientationHistogram h = orientation_histogram(v);
  ASSERT_EQ(h.roll.size(), 36u);
  EXPECT_EQ(h.roll[0], 1);   // -90 opens the first bin
  EXPECT_EQ(h.roll[18], 1);  // [0, 5)
  EXPECT_EQ(h.roll[35], 1);  // beyond +90: the last bin
  EXPECT_EQ(h.pitch[18], 1);
  EXPECT_EQ(h.pitch[5], 1);  // [-65, -60)
  EXPECT_EQ(h.pitch[0], 1);  // NaN counts in the first bin
}

}  // namespace
}  // namespace scarab::experiments
