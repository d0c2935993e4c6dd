#include "core/plant.hpp"

namespace scarab {

ControlStep::ControlStep(const ControllerParams& params, const LegLayout& legs, double max_step_rad)
    : controller_(params, legs), guard_(legs, max_step_rad), posture_(controller_.posture()) {}

ImuStatus imu_status(double imu_age_s, const SafetyLimits& limits) {
  // Written so that an age that is not a number counts as lost; an infinite
  // one (no sample yet) is lost too.
  if (!(imu_age_s <= limits.imu_lost_s)) return ImuStatus::Lost;
  return imu_age_s <= limits.imu_silence_s ? ImuStatus::Fresh : ImuStatus::Silent;
}

void ControlStep::start(const JointArray& present_rad) { guard_.start_from(present_rad); }

const JointArray& ControlStep::step(const PlantReading& reading, bool gait) {
  if (!gait) return guard_.apply(posture_);
  const JointArray& targets = controller_.step(reading.imu);
  switch (action_.kind) {
    case ActionKind::None: return guard_.apply(targets);
    case ActionKind::TargetOffsets:
      for (std::size_t k = 0; k < kMaxJoints; ++k) desired_[k] = targets[k] + action_.values[k];
      return guard_.apply(desired_);
    case ActionKind::JointGoals: return guard_.apply(action_.values);
  }
  return guard_.apply(targets);
}

}  // namespace scarab
