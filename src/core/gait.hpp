#pragma once
// One definition each of the support sets, the support patterns (paper
// Fig. 1E) and the duty factor, used by the controller's start-up, the
// trial, `scarab signals`, the tests and (through result.json) the report.
// The sets follow the robot file's legs: its phase groups (ALPHA's two
// tripods, a quadruped's diagonal pairs) and, where the robot has middle
// legs, the atypical tripods.
#include <array>
#include <cstdint>

#include "core/legs.hpp"
#include "core/robot_description.hpp"

namespace scarab {

/// A set of legs as bits: bit l is leg l of the robot file.
using LegMask = std::uint32_t;
using StanceFlags = PerLeg<bool>;

/// The support sets of one robot, built once from its legs.
struct SupportSets {
  /// Each phase group's legs (the tripods, in the paper's words).
  std::array<LegMask, kMaxLegs> phase_groups{};
  int phase_group_count = 0;
  /// The atypical tripods: a front leg with the middle leg of its own side
  /// and the hind leg of the other (only where each side has one front,
  /// one middle and one hind leg; none otherwise).
  std::array<LegMask, 2> atypical{};
  int atypical_count = 0;
  std::size_t leg_count = 0;
};
SupportSets support_sets(const LegLayout& legs);

enum class SupportPattern { Tripod, AtypicalTripod, Other };

/// Tripod (phase-group support): exactly one phase group stands (all its
/// legs in stance); atypical tripod: no phase group stands and one atypical
/// set does; otherwise other.
SupportPattern classify_support(const StanceFlags& stance, const SupportSets& sets);

/// Counts stance per leg and support patterns and ROC activity over control
/// steps. Stance is what the caller measures: contact in a simulated trial
/// (a foot on what the task has it stand on), the commanded phase (not
/// swing) in `scarab signals`.
class GaitCounter {
 public:
  GaitCounter() = default;  // no legs: assign one built from a robot
  explicit GaitCounter(const LegLayout& legs) : sets_(support_sets(legs)) {}
  void add(const StanceFlags& stance, bool roll_active, bool pitch_active);
  long steps() const { return steps_; }
  /// Stance steps / steps of one leg: the duty factor (stance time over
  /// stride period, averaged over whole trials).
  double duty_factor(std::size_t leg) const;
  double share(SupportPattern pattern) const;
  double roll_activity() const { return fraction(roll_active_); }
  double pitch_activity() const { return fraction(pitch_active_); }

 private:
  double fraction(long count) const { return steps_ > 0 ? static_cast<double>(count) / steps_ : 0.0; }
  SupportSets sets_;
  long steps_ = 0;
  PerLeg<long> stance_{};
  std::array<long, 3> patterns_{};
  long roll_active_ = 0;
  long pitch_active_ = 0;
};

}  // namespace scarab
