#include "core/gait.hpp"

namespace scarab {
namespace {

constexpr LegMask bit(std::size_t leg) { return LegMask{1} << leg; }

LegMask stance_mask(const StanceFlags& stance, std::size_t leg_count) {
  LegMask m = 0;
  for (std::size_t leg = 0; leg < leg_count; ++leg) {
    if (stance[leg]) m |= bit(leg);
  }
  return m;
}

bool stands(LegMask stance, LegMask set) { return set != 0 && (stance & set) == set; }

/// The one leg of `role` on `side`, or kMaxLegs if none or several.
std::size_t only_leg(const LegLayout& legs, LegGroup role, Side side) {
  std::size_t found = kMaxLegs;
  for (std::size_t leg = 0; leg < legs.count; ++leg) {
    if (legs.role[leg] != role || legs.side[leg] != side) continue;
    if (found != kMaxLegs) return kMaxLegs;
    found = leg;
  }
  return found;
}

}  // namespace

SupportSets support_sets(const LegLayout& legs) {
  SupportSets s;
  s.leg_count = legs.count;
  s.phase_group_count = legs.phase_group_count();
  for (std::size_t leg = 0; leg < legs.count; ++leg) s.phase_groups[legs.phase_group[leg]] |= bit(leg);
  for (Side side : {Side::Left, Side::Right}) {
    const Side other = side == Side::Left ? Side::Right : Side::Left;
    const std::size_t front = only_leg(legs, LegGroup::Front, side);
    const std::size_t middle = only_leg(legs, LegGroup::Middle, side);
    const std::size_t hind = only_leg(legs, LegGroup::Hind, other);
    if (front == kMaxLegs || middle == kMaxLegs || hind == kMaxLegs) continue;
    s.atypical[s.atypical_count++] = bit(front) | bit(middle) | bit(hind);
  }
  return s;
}

SupportPattern classify_support(const StanceFlags& stance, const SupportSets& sets) {
  const LegMask m = stance_mask(stance, sets.leg_count);
  int standing = 0;
  for (int g = 0; g < sets.phase_group_count; ++g) standing += stands(m, sets.phase_groups[g]);
  if (standing == 1) return SupportPattern::Tripod;
  if (standing == 0) {
    for (int a = 0; a < sets.atypical_count; ++a) {
      if (stands(m, sets.atypical[a])) return SupportPattern::AtypicalTripod;
    }
  }
  return SupportPattern::Other;
}

void GaitCounter::add(const StanceFlags& stance, bool roll_active, bool pitch_active) {
  ++steps_;
  for (std::size_t l = 0; l < sets_.leg_count; ++l) stance_[l] += stance[l];
  ++patterns_[static_cast<std::size_t>(classify_support(stance, sets_))];
  roll_active_ += roll_active;
  pitch_active_ += pitch_active;
}

double GaitCounter::duty_factor(std::size_t leg) const { return fraction(stance_[leg]); }

double GaitCounter::share(SupportPattern pattern) const {
  return fraction(patterns_[static_cast<std::size_t>(pattern)]);
}

}  // namespace scarab
