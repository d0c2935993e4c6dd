#pragma once
// Faults as plant decorators: each wraps a Plant and changes what the loop
// reads from it or what reaches it, so that every safety rule of the loop
// (the silent IMU, the limits, the rate) meets a fault in simulation exactly
// as it would meet it on the robot. Each is timed from its arm() (a
// simulated trial arms its faults as the gait begins), and none allocates
// after its construction.
#include <cstddef>
#include <vector>

#include "core/plant.hpp"

namespace scarab::runtime {

/// The IMU stops updating: from the first period after arm() on, for
/// `steps` reads at the start of every period the reading repeats the last
/// one before the dropout, its age growing by one control period a read, as
/// a sensor that stopped sending. Before arm() every reading passes.
class ImuDropout final : public PlantDecorator {
 public:
  ImuDropout(Plant& inner, int steps, long period_steps, double control_rate_hz);
  void arm() { armed_ = true; }
  PlantReading read() override;

 private:
  int steps_;
  long period_;
  double control_rate_hz_;
  bool armed_ = false;
  long reads_ = 0;  // since arm()
  Observation held_{};
};

/// Each goal written after arm() reaches the plant `steps` writes later;
/// until the first one does, the plant keeps the last goals written before
/// arm() (what the servos held).
class ControlLatency final : public PlantDecorator {
 public:
  ControlLatency(Plant& inner, int steps);
  void arm() { armed_ = steps_ > 0; }
  void write(const JointArray& leg_goals_rad) override;

 private:
  std::size_t steps_;
  bool armed_ = false;
  JointArray held_{};
  std::vector<JointArray> queue_;  // a ring of steps_ goals
  std::size_t queued_ = 0, next_ = 0;
};

}  // namespace scarab::runtime
