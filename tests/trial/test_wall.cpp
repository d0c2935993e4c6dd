#include <gtest/gtest.h>

#include <cmath>

#include "trial/wall.hpp"
#include "core/units.hpp"

namespace scarab::experiments {
namespace {

constexpr double kStep = 1.0 / 60.0;

/// Feeds a scripted trace: yaw(t) and the ball on the wall from contact_s;
/// tolerance 10 degrees, window 5 s, the old rule's hold 2 s.
template <class Yaw>
WallMonitor replay(Yaw yaw, double contact_s, double duration_s) {
  WallMonitor m(WallRule{10.0, 5.0, 2.0, 20.0});
  for (int k = 0; k * kStep <= duration_s; ++k) m.add(k * kStep, yaw(k * kStep), k * kStep >= contact_s);
  return m;
}

TEST(WallMonitor, AHeadingThatSettlesOnTheWallIsParallelOnceAWholeWindowAveragesWithinTheTolerance) {
  // Yaw falls linearly from 40 to 0 degrees between 5 and 15 s: the 5 s
  // mean is the yaw 2.5 s before, within 10 degrees from 15 s on (yaw 10 at
  // 12.5 s). The old rule: within 10 degrees from 12.5 s, held 2 s at 14.5 s.
  const auto m = replay([](double t) { return t < 5 ? 40.0 : std::max(0.0, 40.0 - 4.0 * (t - 5.0)); }, 3.0, 30.0);
  ASSERT_TRUE(m.contact_time_s());
  EXPECT_NEAR(*m.contact_time_s(), 3.0, kStep);
  ASSERT_TRUE(m.parallel());
  EXPECT_NEAR(*m.parallel_time_s(), 15.0, 2 * kStep);
  ASSERT_TRUE(m.parallel_by_hold_time_s());
  EXPECT_NEAR(*m.parallel_by_hold_time_s(), 14.5, 2 * kStep);
}

TEST(WallMonitor, AHeadingThatWandersAboutTheWallIsParallelAsAnObserverSeesIt) {
  // +-18 degrees about the wall's direction with a 4.5 s period (what the
  // robot does at the wall): never 2 s within 10 degrees, but over any 5 s
  // window it averages within a few degrees of it.
  const auto m = replay([](double t) { return 18.0 * std::sin(2.0 * kPi * t / 4.5); }, 1.0, 30.0);
  EXPECT_FALSE(m.parallel_by_hold_time_s());
  ASSERT_TRUE(m.parallel());
  EXPECT_NEAR(*m.parallel_time_s(), 6.0, 2 * kStep);  // the first whole window after the contact
  ASSERT_TRUE(m.last_window());
  EXPECT_LT(std::abs(m.last_window()->mean_deg), 10.0);
  EXPECT_NEAR(m.last_window()->spread_deg, 18.0 / std::sqrt(2.0), 1.0);  // a sine's rms
}

TEST(WallMonitor, ABriefPassThroughTheToleranceIsNotParallel) {
  // Within 10 degrees only for 1.5 s (a swing through parallel), 30 degrees
  // the rest of the time: no window averages within the tolerance.
  const auto m = replay([](double t) { return (t > 8.0 && t < 9.5) ? 5.0 : 30.0; }, 2.0, 30.0);
  EXPECT_FALSE(m.parallel());
  EXPECT_FALSE(m.parallel_by_hold_time_s());
}

TEST(WallMonitor, ParallelBeforeTheBallMeetsTheWallDoesNotCount) {
  // Parallel from the start, but the ball reaches the wall only at 10 s:
  // the window counts from the contact.
  const auto m = replay([](double) { return 3.0; }, 10.0, 30.0);
  ASSERT_TRUE(m.parallel());
  EXPECT_NEAR(*m.parallel_time_s(), 15.0, 2 * kStep);
  EXPECT_NEAR(*m.parallel_by_hold_time_s(), 12.0, 2 * kStep);
  EXPECT_FALSE(replay([](double) { return 3.0; }, 1e9, 30.0).parallel());
  EXPECT_FALSE(replay([](double) { return 3.0; }, 1e9, 30.0).last_window());
}

TEST(WallMonitor, AHeadingSweepingThroughTheWallsDirectionIsNotParallel) {
  // A robot turning steadily, 18 degrees per second (a sawtooth from +90
  // to -90 every 10 s): a 5 s window centred on the wall's direction
  // averages 0 but spreads about 26 degrees (90 degrees of headings,
  // uniform), more than the 20 allowed.
  const auto sweep = replay([](double t) { return 90.0 - 18.0 * std::fmod(t, 10.0); }, 0.0, 30.0);
  EXPECT_FALSE(sweep.parallel());
  ASSERT_TRUE(sweep.last_window());
  EXPECT_GT(sweep.last_window()->spread_deg, 20.0);
}

TEST(WallMonitor, HeadOnEitherWayIsNotParallelOnAverage) {
  // Alternating between +85 and -85 degrees (both nearly head on): the
  // axial mean is 90, not the arithmetic 0.
  const auto m = replay([](double t) { return std::fmod(t, 1.0) < 0.5 ? 85.0 : -85.0; }, 0.0, 20.0);
  EXPECT_FALSE(m.parallel());
  ASSERT_TRUE(m.last_window());
  EXPECT_NEAR(std::abs(m.last_window()->mean_deg), 90.0, 0.5);
}

TEST(WallMonitor, EitherWayAlongTheWallIsParallel) {
  // The wall's face runs along world y turned by 30 degrees: a heading of
  // 120 degrees is along it, and so is -60 (the other way along it).
  EXPECT_NEAR(yaw_to_wall_deg(90.0 + 30.0, 30.0), 0.0, 1e-12);
  EXPECT_NEAR(yaw_to_wall_deg(-90.0 + 30.0, 30.0), 0.0, 1e-12);
  EXPECT_NEAR(yaw_to_wall_deg(90.0 + 30.0 + 25.0, 30.0), 25.0, 1e-12);
  EXPECT_NEAR(yaw_to_wall_deg(90.0 + 30.0 - 25.0, 30.0), -25.0, 1e-12);
  // The robot's start, heading 0 (rolling towards -x): 120 degrees from
  // the face's direction, i.e. 60 degrees from its other direction.
  EXPECT_NEAR(yaw_to_wall_deg(0.0, 30.0), 60.0, 1e-12);
  // 100 degrees past the face's direction is 80 degrees short of its other.
  EXPECT_NEAR(yaw_to_wall_deg(90.0 + 30.0 + 100.0, 30.0), -80.0, 1e-12);
  // Head on, 90 degrees from both directions: the tie goes to -90
  // (std::remainder rounds the quotient -0.5 to the even 0).
  EXPECT_EQ(yaw_to_wall_deg(0.0, 0.0), -90.0);
}

}  // namespace
}  // namespace scarab::experiments
