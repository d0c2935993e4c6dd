#include "core/units.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace scarab {
namespace {

// The conversions are the same doubles as the literals every record was
// made with before core/units.hpp (0.017453292519943295, 57.29577951308232),
// so moving a file onto them leaves its trials bit for bit as they were.
static_assert(kRadPerDeg == 0.017453292519943295);
static_assert(kDegPerRad == 57.29577951308232);
static_assert(kPi == 3.14159265358979323846);

TEST(Units, AHalfTurnIsPiEitherWay) {
  EXPECT_EQ(deg_to_rad(180.0), kPi);
  EXPECT_EQ(rad_to_deg(kPi), 180.0);
  EXPECT_EQ(deg_to_rad(-90.0), -0.5 * kPi);
  EXPECT_EQ(deg_to_rad(0.0), 0.0);
}

TEST(Units, ARoundTripIsExactToAUnitInTheLastPlace) {
  for (double deg = -720.0; deg <= 720.0; deg += 0.37) {
    EXPECT_NEAR(rad_to_deg(deg_to_rad(deg)), deg, 2.0 * std::abs(deg) * 1.2e-16) << deg;
  }
}

}  // namespace
}  // namespace scarab
