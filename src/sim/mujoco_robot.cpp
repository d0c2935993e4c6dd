#include "sim/mujoco_robot.hpp"

namespace scarab::sim {
namespace {
/// Physics steps end at the control instant up to this rounding slack, s.
constexpr double kInstantSlackS = 1e-9;
}  // namespace

MujocoRobot::MujocoRobot(World& world, double control_rate_hz, double imu_noise_deg, std::uint64_t imu_seed)
    : world_(world),
      control_rate_hz_(control_rate_hz),
      imu_noise_deg_(imu_noise_deg),
      t0_(world.time()),
      imu_rng_(imu_seed) {}

PlantReading MujocoRobot::read() {
  PlantReading reading;
  const ImuAngles imu = world_.imu_angles_deg();
  // Roll's noise is drawn before pitch's: the order is part of the replay.
  reading.imu.roll_deg = imu.roll_deg + imu_noise_deg_ * imu_noise_(imu_rng_);
  reading.imu.pitch_deg = imu.pitch_deg + imu_noise_deg_ * imu_noise_(imu_rng_);
  reading.joint_angles_rad = joint_angles();
  return reading;
}

JointArray MujocoRobot::joint_angles() const {
  JointArray q{};
  for (std::size_t leg = 0; leg < world_.leg_count(); ++leg) {
    for (Joint j : kAllJoints) q[joint_index(leg, j)] = world_.joint_angle(leg, j);
  }
  return q;
}

void MujocoRobot::write(const JointArray& leg_goals_rad) {
  world_.set_joint_targets(leg_goals_rad);
  const double next = t0_ + static_cast<double>(steps_ + 1) / control_rate_hz_;
  const double dt = world_.model()->opt.timestep;
  const int warnings_before = world_.warning_count();
  while (world_.time() < next - kInstantSlackS) {
    world_.step();
    positive_work_j_ += world_.actuator_positive_power_w() * dt;
    // A warning ends the trial on this step. A bad state's warning has also
    // reset the data (time 0, the model's pose): stepping on would replay
    // the trial's time from there.
    if (world_.warning_count() > warnings_before) break;
  }
  ++steps_;
}

TorsoPush::TorsoPush(Plant& inner, World& world, double force_n, long first_step, long end_step)
    : PlantDecorator(inner), world_(world), force_n_(force_n), first_(first_step), end_(end_step) {}

void TorsoPush::write(const JointArray& leg_goals_rad) {
  if (armed_) {
    const long step = writes_++;
    const bool on = step >= first_ && step < end_;
    world_.set_torso_push({0.0, on ? force_n_ : 0.0, 0.0});
  }
  inner_.write(leg_goals_rad);
}

}  // namespace scarab::sim
