#pragma once
// Legs and joints as the robot file names them (core/robot_description.hpp:
// RobotDescription::legs): how many legs a robot has, their names, sides,
// roles and phase groups are data; only the capacity is compiled in, so the
// control step works on fixed arrays and allocates nothing.
//
// Every leg has three joints: BC body-coxa (protraction / retraction), CF
// coxa-femur (elevation / depression), FT femur-tibia. Joint arrays are
// leg-major in the robot file's leg order: joint_index(leg, joint).
//
// Joint angles are the servos' (the lab's convention, the robot file's
// direction and zero offset aside): each joint turns about its own frame's
// x axis, 0 at the servo's centre. On ALPHA, on either side, BC > 0 swings
// a foot towards the head, CF < 0 lifts it, FT > 0 moves it outwards
// (tests/sim/test_lab_alpha.cpp); the controller's factors carry the signs.
#include <array>
#include <cstddef>
#include <string>
#include <string_view>

namespace scarab {

enum class Joint : std::size_t { BC = 0, CF, FT };
/// A leg's role: which of the controller's motor groups drives it (front
/// legs on the ground, middle and hind legs on the object while rolling)
/// and how ROC treats it (Eq. 5-6 stretch the front legs; the hold acts on
/// the others).
enum class LegGroup : std::size_t { Front = 0, Middle, Hind };
enum class Side : std::size_t { Left = 0, Right };

/// The most legs a robot may have: insects' six. A capacity of the fixed
/// arrays, not a count: the robot file says how many legs there are.
inline constexpr std::size_t kMaxLegs = 6;
inline constexpr std::size_t kJointsPerLeg = 3;
inline constexpr std::size_t kMaxJoints = kMaxLegs * kJointsPerLeg;
inline constexpr std::size_t kLegGroupCount = 3;
/// Phase groups a robot may have: the controller's validate() checks that
/// tau leaves two groups in anti-phase, the only gait it knows to check.
inline constexpr std::size_t kMaxPhaseGroups = 2;
inline constexpr std::array<std::string_view, kLegGroupCount> kLegGroupNames = {"front", "middle", "hind"};
inline constexpr std::array<std::string_view, 2> kSideNames = {"left", "right"};

inline constexpr std::array<Joint, kJointsPerLeg> kAllJoints = {Joint::BC, Joint::CF, Joint::FT};

constexpr std::size_t index(Joint joint) { return static_cast<std::size_t>(joint); }
constexpr std::size_t index(LegGroup group) { return static_cast<std::size_t>(group); }
/// Flat index of a joint in a joint array: leg-major, then BC, CF, FT.
constexpr std::size_t joint_index(std::size_t leg, Joint joint) { return leg * kJointsPerLeg + index(joint); }

std::string_view name(Joint joint);
std::string_view name(LegGroup group);

/// One leg of the robot file. The file's order is the controller's: one
/// LCPG module per leg, its signals, every per-leg output.
struct LegSpec {
  std::string name;              // "L1": its joints are "<name>_BC" .. in the bodies
  Side side = Side::Left;
  LegGroup role = LegGroup::Front;
  /// The gait's phase group: group g's CPGs start g tripod-delays (tau)
  /// after group 0's (ALPHA's two tripods; a quadruped's diagonal pairs).
  /// Groups are numbered 0, 1, .. without gaps.
  int phase_group = 0;
  std::string foot;              // the body at the leg's end (its sphere is the foot)
};

/// A value per joint of every leg (only the first 3 x leg count are used).
using JointArray = std::array<double, kMaxJoints>;
/// A value per leg (only the first leg count are used).
template <class T>
using PerLeg = std::array<T, kMaxLegs>;

}  // namespace scarab
