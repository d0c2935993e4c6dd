#include "core/legs.hpp"

namespace scarab {

std::string_view name(Leg leg) {
  static constexpr std::array<std::string_view, kLegCount> names = {"L1", "L2", "L3",
                                                                    "R1", "R2", "R3"};
  return names[index(leg)];
}

std::string_view name(Joint joint) {
  static constexpr std::array<std::string_view, kJointsPerLeg> names = {"BC", "CF", "FT"};
  return names[index(joint)];
}

std::string_view name(LegGroup group) {
  static constexpr std::array<std::string_view, kLegGroupCount> names = {"front", "middle",
                                                                         "hind"};
  return names[index(group)];
}

}  // namespace scarab
