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
  return guard_.apply(gait ? controller_.step(reading.imu) : posture_);
}

}  // namespace scarab
