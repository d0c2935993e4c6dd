#include "core/legs.hpp"

namespace scarab {

std::string_view name(Joint joint) {
  static constexpr std::array<std::string_view, kJointsPerLeg> names = {"BC", "CF", "FT"};
  return names[index(joint)];
}

std::string_view name(LegGroup group) { return kLegGroupNames[index(group)]; }

}  // namespace scarab
