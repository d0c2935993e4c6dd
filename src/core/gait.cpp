#include "core/gait.hpp"

#include <algorithm>

namespace scarab {
namespace {

bool all_in_stance(const StanceFlags& stance, const LegSet& legs) {
  return std::all_of(legs.begin(), legs.end(), [&](Leg l) { return stance[index(l)]; });
}

}  // namespace

SupportPattern classify_support(const StanceFlags& stance) {
  const bool first = all_in_stance(stance, kFirstTripod);
  const bool second = all_in_stance(stance, kSecondTripod);
  if (first != second) return SupportPattern::Tripod;
  if (!first && (all_in_stance(stance, kFirstAtypicalTripod) ||
                 all_in_stance(stance, kSecondAtypicalTripod))) {
    return SupportPattern::AtypicalTripod;
  }
  return SupportPattern::Other;
}

void GaitCounter::add(const StanceFlags& stance, bool roll_active, bool pitch_active) {
  ++steps_;
  for (std::size_t l = 0; l < kLegCount; ++l) stance_[l] += stance[l];
  ++patterns_[static_cast<std::size_t>(classify_support(stance))];
  roll_active_ += roll_active;
  pitch_active_ += pitch_active;
}

double GaitCounter::duty_factor(Leg leg) const { return fraction(stance_[index(leg)]); }

double GaitCounter::share(SupportPattern pattern) const {
  return fraction(patterns_[static_cast<std::size_t>(pattern)]);
}

}  // namespace scarab
