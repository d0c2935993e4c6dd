#include <gtest/gtest.h>

#include "core/gait.hpp"
#include "support/alpha_legs.hpp"

namespace scarab {
namespace {
using namespace scarab::alpha;  // ALPHA's legs by name

StanceFlags stance_of(std::initializer_list<Leg> legs) {
  StanceFlags s{};
  for (Leg l : legs) s[index(l)] = true;
  return s;
}

SupportPattern alpha_support(std::initializer_list<Leg> legs) {
  static const SupportSets sets = support_sets(alpha::layout());
  return classify_support(stance_of(legs), sets);
}

/// A quadruped: L1 R1 front, L2 R2 hind; diagonal pairs L1+R2, R1+L2.
LegLayout quadruped() {
  LegLayout q;
  q.count = 4;
  q.name = {"LF", "RF", "LH", "RH"};
  q.side = {Side::Left, Side::Right, Side::Left, Side::Right};
  q.role = {LegGroup::Front, LegGroup::Front, LegGroup::Hind, LegGroup::Hind};
  q.phase_group = {0, 1, 1, 0};
  return q;
}

TEST(Gait, OneTripodInStanceIsATripod) {
  EXPECT_EQ(alpha_support({Leg::L1, Leg::R2, Leg::L3}), SupportPattern::Tripod);
  EXPECT_EQ(alpha_support({Leg::R1, Leg::L2, Leg::R3, Leg::L1}), SupportPattern::Tripod);
}

TEST(Gait, AtypicalTripodsAndTheRest) {
  EXPECT_EQ(alpha_support({Leg::L1, Leg::L2, Leg::R3}), SupportPattern::AtypicalTripod);
  EXPECT_EQ(alpha_support({Leg::R1, Leg::R2, Leg::L3}), SupportPattern::AtypicalTripod);
  // All six in stance: both tripods, neither pattern.
  EXPECT_EQ(alpha_support({Leg::L1, Leg::L2, Leg::L3, Leg::R1, Leg::R2, Leg::R3}), SupportPattern::Other);
  EXPECT_EQ(alpha_support({Leg::L1, Leg::R1}), SupportPattern::Other);
}

TEST(Gait, AlphasPhaseGroupsAreItsTripodsAndPartitionTheLegs) {
  const SupportSets sets = support_sets(alpha::layout());
  ASSERT_EQ(sets.phase_group_count, 2);
  LegMask first = 0, second = 0;
  for (Leg leg : kFirstTripod) first |= LegMask{1} << index(leg);
  for (Leg leg : kSecondTripod) second |= LegMask{1} << index(leg);
  EXPECT_EQ(sets.phase_groups[0], first);
  EXPECT_EQ(sets.phase_groups[1], second);
  EXPECT_EQ(first & second, 0u);
  EXPECT_EQ(first | second, 0x3Fu);
  EXPECT_EQ(sets.atypical_count, 2);
}

TEST(Gait, AQuadrupedsDiagonalPairsAreItsPhaseGroupsAndItHasNoAtypicalTripod) {
  const SupportSets sets = support_sets(quadruped());
  EXPECT_EQ(sets.phase_group_count, 2);
  EXPECT_EQ(sets.phase_groups[0], 0b1001u);  // LF + RH
  EXPECT_EQ(sets.phase_groups[1], 0b0110u);  // RF + LH
  EXPECT_EQ(sets.atypical_count, 0);
  StanceFlags diagonal{};
  diagonal[0] = diagonal[3] = true;
  EXPECT_EQ(classify_support(diagonal, sets), SupportPattern::Tripod);
  StanceFlags all{};
  all[0] = all[1] = all[2] = all[3] = true;
  EXPECT_EQ(classify_support(all, sets), SupportPattern::Other);
  StanceFlags side{};
  side[0] = side[2] = true;  // both left legs: no phase group
  EXPECT_EQ(classify_support(side, sets), SupportPattern::Other);
  // Flags beyond the robot's legs are not its legs.
  StanceFlags beyond = diagonal;
  beyond[4] = beyond[5] = true;
  EXPECT_EQ(classify_support(beyond, sets), SupportPattern::Tripod);
}

TEST(Gait, CounterGivesDutyFactorsSharesAndActivity) {
  GaitCounter c(alpha::layout());
  c.add(stance_of({Leg::L1, Leg::R2, Leg::L3}), true, false);
  c.add(stance_of({Leg::R1, Leg::L2, Leg::R3}), false, false);
  c.add(stance_of({Leg::L1, Leg::L2, Leg::R3}), false, true);
  c.add(stance_of({Leg::L1}), false, true);
  EXPECT_EQ(c.steps(), 4);
  EXPECT_DOUBLE_EQ(c.duty_factor(index(Leg::L1)), 0.75);
  EXPECT_DOUBLE_EQ(c.duty_factor(index(Leg::R1)), 0.25);
  EXPECT_DOUBLE_EQ(c.share(SupportPattern::Tripod), 0.5);
  EXPECT_DOUBLE_EQ(c.share(SupportPattern::AtypicalTripod), 0.25);
  EXPECT_DOUBLE_EQ(c.share(SupportPattern::Other), 0.25);
  EXPECT_DOUBLE_EQ(c.roll_activity(), 0.25);
  EXPECT_DOUBLE_EQ(c.pitch_activity(), 0.5);
}

}  // namespace
}  // namespace scarab
