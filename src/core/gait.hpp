#pragma once
// One definition each of the tripod sets, the support patterns (paper
// Fig. 1E) and the duty factor, used by the controller's start-up, the
// trial, `scarab signals`, the tests and (through result.json) the report.
#include <array>

#include "core/legs.hpp"

namespace scarab {

using LegSet = std::array<Leg, 3>;
/// The tripods (paper-facts): the second starts tau steps after the first.
inline constexpr LegSet kFirstTripod = {Leg::R1, Leg::L2, Leg::R3};
inline constexpr LegSet kSecondTripod = {Leg::L1, Leg::R2, Leg::L3};
/// The atypical tripods: a front leg with the middle leg of its own side and
/// the opposite hind leg.
inline constexpr LegSet kFirstAtypicalTripod = {Leg::L1, Leg::L2, Leg::R3};
inline constexpr LegSet kSecondAtypicalTripod = {Leg::R1, Leg::R2, Leg::L3};

constexpr bool contains(const LegSet& set, Leg leg) {
  return set[0] == leg || set[1] == leg || set[2] == leg;
}

using StanceFlags = std::array<bool, kLegCount>;

enum class SupportPattern { Tripod, AtypicalTripod, Other };

/// Tripod: exactly one tripod is in stance (all three of its legs); atypical
/// tripod: not a tripod, and one atypical set is in stance; otherwise other.
SupportPattern classify_support(const StanceFlags& stance);

/// Counts stance per leg and support patterns and ROC activity over control
/// steps. Stance is what the caller measures: contact in a simulated trial
/// (front foot on the ground, middle/hind foot on the ball), the commanded
/// phase (not swing) in `scarab signals`.
class GaitCounter {
 public:
  void add(const StanceFlags& stance, bool roll_active, bool pitch_active);
  long steps() const { return steps_; }
  /// Stance steps / steps of one leg: the duty factor (stance time over
  /// stride period, averaged over whole trials).
  double duty_factor(Leg leg) const;
  double share(SupportPattern pattern) const;
  double roll_activity() const { return fraction(roll_active_); }
  double pitch_activity() const { return fraction(pitch_active_); }

 private:
  double fraction(long count) const { return steps_ > 0 ? static_cast<double>(count) / steps_ : 0.0; }
  long steps_ = 0;
  std::array<long, kLegCount> stance_{};
  std::array<long, 3> patterns_{};
  long roll_active_ = 0;
  long pitch_active_ = 0;
};

}  // namespace scarab
