#pragma once
// The simulated ALPHA as a Plant: read() is the IMU (with the trial's
// Gaussian noise, from its own seeded stream) and the joint angles; write()
// sets the servo targets and runs the physics at its own step until the
// next control instant.
#include <cstdint>
#include <random>

#include "core/plant.hpp"
#include "sim/world.hpp"

namespace scarab::sim {

class MujocoRobot final : public Plant {
 public:
  /// The control instants are start + k / control_rate_hz, start being the
  /// world's time now.
  MujocoRobot(World& world, double control_rate_hz, double imu_noise_deg, std::uint64_t imu_seed);

  PlantReading read() override;
  /// The joint angles alone (no IMU draw), rad.
  JointArray joint_angles() const;
  void write(const JointArray& leg_goals_rad) override;

  /// Positive mechanical work of all actuators since the start, J.
  double positive_work_j() const { return positive_work_j_; }
  long control_steps() const { return steps_; }

 private:
  World& world_;
  double control_rate_hz_;
  double imu_noise_deg_;
  double t0_;
  long steps_ = 0;
  double positive_work_j_ = 0.0;
  std::mt19937_64 imu_rng_;
  std::normal_distribution<double> imu_noise_{0.0, 1.0};
};

/// A push on the torso (the fault trial.faults.push_*): a horizontal force
/// along +y in the world frame, on during the writes [first_step, end_step)
/// counted from arm(), applied before the physics of each of them runs.
class TorsoPush final : public PlantDecorator {
 public:
  TorsoPush(Plant& inner, World& world, double force_n, long first_step, long end_step);
  void arm() { armed_ = force_n_ != 0.0; }
  void write(const JointArray& leg_goals_rad) override;

 private:
  World& world_;
  double force_n_;
  long first_, end_;
  bool armed_ = false;
  long writes_ = 0;  // since arm()
};

}  // namespace scarab::sim
