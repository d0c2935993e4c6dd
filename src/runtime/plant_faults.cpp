#include "runtime/plant_faults.hpp"

#include <algorithm>

namespace scarab::runtime {

ImuDropout::ImuDropout(Plant& inner, int steps, long period_steps, double control_rate_hz)
    : PlantDecorator(inner), steps_(steps), period_(std::max(1L, period_steps)), control_rate_hz_(control_rate_hz) {}

PlantReading ImuDropout::read() {
  PlantReading reading = inner_.read();
  if (!armed_) {
    held_ = reading.imu;
    return reading;
  }
  const long read = reads_++;
  const long into = read % period_;
  if (steps_ > 0 && read >= period_ && into < steps_) {
    reading.imu = held_;
    reading.imu_age_s = static_cast<double>(into + 1) / control_rate_hz_;
  } else {
    held_ = reading.imu;
  }
  return reading;
}

ControlLatency::ControlLatency(Plant& inner, int steps)
    : PlantDecorator(inner), steps_(static_cast<std::size_t>(std::max(0, steps))), queue_(steps_) {}

void ControlLatency::write(const JointArray& leg_goals_rad) {
  if (!armed_) {
    held_ = leg_goals_rad;
    inner_.write(leg_goals_rad);
    return;
  }
  // queue_[next_] is the oldest goal once the ring is full.
  if (queued_ < steps_) {
    queue_[(next_ + queued_) % steps_] = leg_goals_rad;
    ++queued_;
    inner_.write(held_);
    return;
  }
  const JointArray due = queue_[next_];
  queue_[next_] = leg_goals_rad;
  next_ = (next_ + 1) % steps_;
  inner_.write(due);
}

}  // namespace scarab::runtime
