#include <gtest/gtest.h>

#include "core/gait.hpp"

namespace scarab {
namespace {

StanceFlags stance_of(std::initializer_list<Leg> legs) {
  StanceFlags s{};
  for (Leg l : legs) s[index(l)] = true;
  return s;
}

TEST(Gait, OneTripodInStanceIsATripod) {
  EXPECT_EQ(classify_support(stance_of({Leg::L1, Leg::R2, Leg::L3})), SupportPattern::Tripod);
  EXPECT_EQ(classify_support(stance_of({Leg::R1, Leg::L2, Leg::R3, Leg::L1})), SupportPattern::Tripod);
}

TEST(Gait, AtypicalTripodsAndTheRest) {
  EXPECT_EQ(classify_support(stance_of({Leg::L1, Leg::L2, Leg::R3})), SupportPattern::AtypicalTripod);
  EXPECT_EQ(classify_support(stance_of({Leg::R1, Leg::R2, Leg::L3})), SupportPattern::AtypicalTripod);
  // All six in stance: both tripods, neither pattern.
  EXPECT_EQ(classify_support(stance_of({Leg::L1, Leg::L2, Leg::L3, Leg::R1, Leg::R2, Leg::R3})),
            SupportPattern::Other);
  EXPECT_EQ(classify_support(stance_of({Leg::L1, Leg::R1})), SupportPattern::Other);
}

TEST(Gait, TripodSetsPartitionTheLegs) {
  for (Leg leg : kAllLegs) EXPECT_NE(contains(kFirstTripod, leg), contains(kSecondTripod, leg)) << name(leg);
  static_assert(contains(kFirstTripod, Leg::R1) && !contains(kFirstTripod, Leg::L1));
}

TEST(Gait, CounterGivesDutyFactorsSharesAndActivity) {
  GaitCounter c;
  c.add(stance_of({Leg::L1, Leg::R2, Leg::L3}), true, false);
  c.add(stance_of({Leg::R1, Leg::L2, Leg::R3}), false, false);
  c.add(stance_of({Leg::L1, Leg::L2, Leg::R3}), false, true);
  c.add(stance_of({Leg::L1}), false, true);
  EXPECT_EQ(c.steps(), 4);
  EXPECT_DOUBLE_EQ(c.duty_factor(Leg::L1), 0.75);
  EXPECT_DOUBLE_EQ(c.duty_factor(Leg::R1), 0.25);
  EXPECT_DOUBLE_EQ(c.share(SupportPattern::Tripod), 0.5);
  EXPECT_DOUBLE_EQ(c.share(SupportPattern::AtypicalTripod), 0.25);
  EXPECT_DOUBLE_EQ(c.share(SupportPattern::Other), 0.25);
  EXPECT_DOUBLE_EQ(c.roll_activity(), 0.25);
  EXPECT_DOUBLE_EQ(c.pitch_activity(), 0.5);
}

}  // namespace
}  // namespace scarab
