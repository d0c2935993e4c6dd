#include "robot/hil_bridge.hpp"

#include <cmath>

#include "core/imu.hpp"

#include "hw/dynamixel_robot.hpp"

namespace scarab::experiments {

HilBridge::HilBridge(const Scenario& scenario, int imu_port, long wire_baud)
    : scenario_(scenario), world_(make_world(scenario_)), imu_(imu_port) {
  // Placed as a trial places the robot; the robot's loop then ramps to the
  // posture and measures theta_r, as the trial's loop does.
  sim::World& world = *world_;
  place_for_task(world, scenario_);
  plant_ = std::make_unique<sim::MujocoRobot>(world, scenario_.controller.control_rate_hz,
                                              scenario_.trial.imu_noise_deg,
                                              stream_seed(scenario_.seed, kImuNoiseStream));
  ball_start_ = world.ball_position();
  warnings_after_placing_ = world.warning_count();
  bus_ = std::make_unique<hw::PtyBusEmulator>(wire_baud);
  bus_->with([&](hw::BusEmulator& bus) {
    const RobotDescription& robot = scenario_.robot;
    for (std::size_t k = 0; k < robot.leg_joint_count(); ++k) bus.add_servo(static_cast<std::uint8_t>(robot.leg_servos[k].id));
    for (const HeldJoint& b : robot.body) {
      bus.add_servo(static_cast<std::uint8_t>(b.servo.id), servo_angle_rad(b.servo, b.hold_rad));
    }
    report_joints(bus);
    // Leg goals wait for the SYNC_WRITE (the physics moves the joints);
    // the body joints are fixed in the model, their servos ideal.
    bus.on_goal([&robot](hw::EmulatedServo& servo) {
      for (const HeldJoint& b : robot.body) {
        if (b.servo.id == servo.id) servo.set(hw::xm430::kPresentPosition, servo.get(hw::xm430::kGoalPosition));
      }
    });
    bus.on_sync_write([this, &bus] { advance(bus); });
    return 0;
  });
  send_imu();
}

HilBridge::~HilBridge() { bus_.reset(); }

const std::string& HilBridge::device() const { return bus_->device(); }

void HilBridge::report_joints(hw::BusEmulator& bus) {
  const JointArray q = plant_->joint_angles();
  for (std::size_t k = 0; k < scenario_.robot.leg_joint_count(); ++k) {
    const ServoJoint& j = scenario_.robot.leg_servos[k];
    bus.servo(static_cast<std::uint8_t>(j.id))
        ->set(hw::xm430::kPresentPosition, static_cast<std::uint32_t>(hw::present_count(j, q[k])));
  }
}

void HilBridge::send_imu() {
  // The simulated IMU's reading (its noise included), sent as the mounted
  // sensor's getRPY, which the robot's plant maps back by the same mount.
  const PlantReading reading = plant_->read();
  const SensorRpy sensor = sensor_from_robot_angles_deg({reading.imu.roll_deg, reading.imu.pitch_deg}, scenario_.robot.imu);
  imu_.send({sensor.roll_deg, sensor.pitch_deg});
}

void HilBridge::advance(hw::BusEmulator& bus) {
  // The physics steps with the control loop's ticks, which begin with
  // torque on: the Goal Position written before it (the present positions,
  // DynamixelRobot::enable_torque) is no tick.
  bool any_torque = false;
  for (std::size_t k = 0; k < scenario_.robot.leg_joint_count(); ++k) {
    any_torque = any_torque || bus.servo(static_cast<std::uint8_t>(scenario_.robot.leg_servos[k].id))->torque_on();
  }
  if (!any_torque) return;
  JointArray targets = plant_->joint_angles();
  for (std::size_t k = 0; k < scenario_.robot.leg_joint_count(); ++k) {
    const ServoJoint& j = scenario_.robot.leg_servos[k];
    const hw::EmulatedServo* servo = bus.servo(static_cast<std::uint8_t>(j.id));
    // A servo without torque holds nothing: its joint keeps its angle as target.
    if (servo->torque_on()) {
      targets[k] = hw::joint_rad_of_count(j, static_cast<std::int32_t>(servo->get(hw::xm430::kGoalPosition)));
    }
  }
  plant_->write(targets);
  // A MuJoCo warning ends a trial; here it ends the emulated bus (which then
  // answers nothing, and `robot emulate` exits 3 with it): the write has
  // stopped its physics at the warning, so stepping on would run the robot
  // in slow motion, or replay time after a bad state's reset.
  if (world_->warning_count() > warnings_after_placing_) throw sim::SimError(world_->first_warning());
  for (auto& [step, position] : kept_) {
    if (step == plant_->control_steps()) position = KeptPositions{world_->ball_position(), world_->torso_position(), world_->torso_yaw_deg()};
  }
  report_joints(bus);
  send_imu();
}

double HilBridge::ball_distance_m() {
  return bus_->with([&](hw::BusEmulator&) {
    const sim::Vec3 b = world_->ball_position();
    return std::hypot(b.x - ball_start_.x, b.y - ball_start_.y);
  });
}

void HilBridge::keep_positions_after(std::vector<long> control_steps) {
  bus_->with([&](hw::BusEmulator&) {
    kept_.clear();
    for (long step : control_steps) kept_.emplace_back(step, std::nullopt);
    return 0;
  });
}

std::optional<HilBridge::KeptPositions> HilBridge::positions_at(long control_step) {
  return bus_->with([&](hw::BusEmulator&) -> std::optional<KeptPositions> {
    for (const auto& [step, position] : kept_) {
      if (step == control_step) return position;
    }
    return std::nullopt;
  });
}

long HilBridge::control_steps() {
  return bus_->with([&](hw::BusEmulator&) { return plant_->control_steps(); });
}

}  // namespace scarab::experiments
