#pragma once
// ALPHA's legs by name, for tests that check ALPHA itself: the order of
// configs/robots/alpha.yaml's legs (tests/config/test_robot_yaml.cpp checks
// that the file still lists them so). Code under test names no leg.
#include <array>
#include <cstddef>
#include <string_view>

#include "config/robot_yaml.hpp"
#include "core/controller.hpp"
#include "core/legs.hpp"
#include "core/robot_description.hpp"

namespace scarab::alpha {

enum class Leg : std::size_t { L1 = 0, L2, L3, R1, R2, R3 };
inline constexpr std::size_t kLegCount = 6;
inline constexpr std::size_t kJointCount = kLegCount * kJointsPerLeg;
inline constexpr std::array<Leg, kLegCount> kAllLegs = {Leg::L1, Leg::L2, Leg::L3, Leg::R1, Leg::R2, Leg::R3};

constexpr std::size_t index(Leg leg) { return static_cast<std::size_t>(leg); }
constexpr std::size_t joint_index(Leg leg, Joint joint) { return scarab::joint_index(index(leg), joint); }
constexpr LegGroup group_of(Leg leg) { return static_cast<LegGroup>(index(leg) % 3); }
constexpr bool is_left(Leg leg) { return index(leg) < 3; }
inline std::string_view name(Leg leg) {
  static constexpr std::array<std::string_view, kLegCount> names = {"L1", "L2", "L3", "R1", "R2", "R3"};
  return names[index(leg)];
}

constexpr std::size_t leg_signal_index(Leg leg, std::size_t k) { return scarab::leg_signal_index(index(leg), k); }

using LegSet = std::array<Leg, 3>;
/// The tripods (paper): the first starts tau steps before the second.
inline constexpr LegSet kFirstTripod = {Leg::R1, Leg::L2, Leg::R3};
inline constexpr LegSet kSecondTripod = {Leg::L1, Leg::R2, Leg::L3};
constexpr bool contains(const LegSet& set, Leg leg) { return set[0] == leg || set[1] == leg || set[2] == leg; }

/// ALPHA's legs as the controller sees them.
inline const LegLayout& layout() {
  static const LegLayout legs = leg_layout(alpha_robot_description());
  return legs;
}

}  // namespace scarab::alpha
