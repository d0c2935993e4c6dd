#include "hw/dynamixel_robot.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/imu.hpp"

namespace scarab::hw {
namespace {

// Present Input Voltage (144, 2 bytes) and Present Temperature (146, 1 byte)
// are adjacent: one SYNC_READ of 3 bytes reads both.
constexpr xm430::Entry kVoltageAndTemperature{"Present Input Voltage and Temperature", 144, 3};
constexpr std::uint32_t kTemperatureShift = 16;


std::string servo_label(int id, const std::string& joint) {
  return "servo " + std::to_string(id) + " (" + joint + ")";
}

}  // namespace

std::string describe_hardware_error(std::uint8_t bits) {
  struct Bit {
    std::uint8_t mask;
    const char* name;
  };
  static constexpr Bit kBits[] = {{xm430::kInputVoltageError, "input voltage"},
                                  {xm430::kOverheatingError, "overheating"},
                                  {xm430::kMotorEncoderError, "motor encoder"},
                                  {xm430::kElectricalShockError, "electrical shock"},
                                  {xm430::kOverloadError, "overload"}};
  std::string text;
  for (const Bit& b : kBits) {
    if (bits & b.mask) text += (text.empty() ? "" : ", ") + std::string(b.name);
  }
  return text.empty() ? "error bits " + std::to_string(bits) : text;
}

std::vector<HealthProblem> health_problems(const std::vector<ServoHealth>& health, const SafetyLimits& limits) {
  std::vector<HealthProblem> problems;
  for (const ServoHealth& h : health) {
    // The label only for a problem: a healthy check allocates nothing.
    const auto who = [&h] { return servo_label(h.id, h.joint); };
    if (!h.answered) {
      problems.push_back({h.id, who() + ": no reply", false});
      continue;
    }
    if (h.hardware_error != 0) {
      problems.push_back({h.id, who() + ": hardware error (" + describe_hardware_error(h.hardware_error) + ")", true});
    }
    if (h.temperature_c > limits.temperature_limit_c) {
      problems.push_back({h.id, who() + ": temperature " + std::to_string(static_cast<int>(h.temperature_c)) +
                                    " degC above " + std::to_string(static_cast<int>(limits.temperature_limit_c)), false});
    }
    if (h.voltage_v < limits.min_voltage_v || h.voltage_v > limits.max_voltage_v) {
      char text[96];
      std::snprintf(text, sizeof text, ": input voltage %.1f V outside %.1f-%.1f V", h.voltage_v,
                    limits.min_voltage_v, limits.max_voltage_v);
      problems.push_back({h.id, who() + text, false});
    }
  }
  return problems;
}

std::int32_t present_count(const ServoJoint& joint, double joint_rad) {
  const double servo = servo_angle_rad(joint, joint_rad);
  const auto count = xm430::kCentreCount + static_cast<std::int32_t>(std::lround(servo * xm430::kCountsPerRad));
  return std::clamp(count, xm430::kMinPositionCount, xm430::kMaxPositionCount);
}

std::int32_t goal_count(const ServoJoint& joint, double joint_rad) {
  return present_count(joint, clamp_to_limits(joint, joint_rad));
}

double joint_rad_of_count(const ServoJoint& joint, std::int32_t count) {
  return joint_angle_rad(joint, static_cast<double>(count - xm430::kCentreCount) / xm430::kCountsPerRad);
}

DynamixelRobot::DynamixelRobot(DynamixelBus& bus, const RobotDescription& robot, ImuSource* imu, bool dry_run,
                               Clock& clock)
    : bus_(bus), robot_(robot), imu_(imu), dry_run_(dry_run), clock_(clock) {
  for (std::size_t k = 0; k < robot_.leg_joint_count(); ++k) leg_ids_.push_back(static_cast<std::uint8_t>(robot_.leg_servos[k].id));
  all_ids_ = leg_ids_;
  for (std::size_t k = 0; k < kBodyJointCount; ++k) {
    all_ids_.push_back(static_cast<std::uint8_t>(robot_.body[k].servo.id));
    body_goals_[k] = robot_.body[k].hold_rad;
  }
  leg_counts_.resize(leg_ids_.size());
  leg_answered_ = std::make_unique<bool[]>(leg_ids_.size());
  goal_counts_.resize(all_ids_.size());
  health_.resize(all_ids_.size());
  for (std::size_t k = 0; k < all_ids_.size(); ++k) {
    health_[k].id = all_ids_[k];
    joint_of_id(all_ids_[k], &health_[k].joint);
  }
  power_counts_.resize(all_ids_.size());
  error_counts_.resize(all_ids_.size());
  power_answered_ = std::make_unique<bool[]>(all_ids_.size());
  error_answered_ = std::make_unique<bool[]>(all_ids_.size());
}

const ServoJoint& DynamixelRobot::joint_of_id(int id, std::string* label) const {
  // Every ID the robot talks to comes from its description.
  if (const ServoJoint* joint = find_servo_joint(robot_, id, label)) return *joint;
  throw std::out_of_range("no joint has servo " + std::to_string(id));
}

std::vector<int> DynamixelRobot::missing_servos(std::vector<std::string>* wrong_model) {
  std::vector<int> missing;
  for (std::uint8_t id : all_ids_) {
    const auto info = bus_.ping(id);
    if (!info) {
      missing.push_back(id);
    } else if (info->model != xm430::kModelXm430W350 && wrong_model) {
      std::string joint;
      joint_of_id(id, &joint);
      wrong_model->push_back(servo_label(id, joint) + " is a " + model_name(info->model) + ", not an XM430-W350");
    }
  }
  return missing;
}

JointArray DynamixelRobot::read_leg_angles() {
  const std::span<bool> answered(leg_answered_.get(), leg_ids_.size());
  bus_.sync_read_into(xm430::kPresentPosition, leg_ids_, leg_counts_, answered);
  JointArray angles{};
  // Kept angles stand in for a few silent servos, not for a dead bus.
  if (keep_silent_ && std::none_of(answered.begin(), answered.end(), [](bool a) { return a; })) {
    throw HardwareFault("no leg servo answers SYNC_READ Present Position");
  }
  for (std::size_t k = 0; k < robot_.leg_joint_count(); ++k) {
    if (!answered[k] && keep_silent_) {
      angles[k] = last_angles_[k];
      continue;
    }
    if (!answered[k]) {
      throw HardwareFault(servo_label(leg_ids_[k], leg_joint_label(robot_, k)) + ": no reply to SYNC_READ Present Position");
    }
    angles[k] = joint_rad_of_count(robot_.leg_servos[k], static_cast<std::int32_t>(leg_counts_[k]));
  }
  legs_read_ = true;
  last_angles_ = angles;
  return angles;
}

std::array<double, kBodyJointCount> DynamixelRobot::read_body_angles() {
  std::array<double, kBodyJointCount> angles{};
  for (std::size_t k = 0; k < kBodyJointCount; ++k) {
    const ServoJoint& j = robot_.body[k].servo;
    angles[k] = joint_rad_of_count(j, static_cast<std::int32_t>(bus_.read(static_cast<std::uint8_t>(j.id),
                                                                          xm430::kPresentPosition)));
  }
  body_read_ = true;
  body_present_ = angles;
  return angles;
}

const std::vector<ServoHealth>& DynamixelRobot::read_health() {
  const std::size_t n = all_ids_.size();
  const std::span<bool> power_answered(power_answered_.get(), n), error_answered(error_answered_.get(), n);
  bus_.sync_read_into(kVoltageAndTemperature, all_ids_, power_counts_, power_answered);
  bus_.sync_read_into(xm430::kHardwareErrorStatus, all_ids_, error_counts_, error_answered);
  for (std::size_t k = 0; k < n; ++k) {
    ServoHealth& h = health_[k];
    h.answered = power_answered[k] && error_answered[k];
    h.voltage_v = h.answered ? xm430::kVoltsPerCount * static_cast<double>(power_counts_[k] & 0xFFFF) : 0.0;
    h.temperature_c = h.answered ? static_cast<double>(power_counts_[k] >> kTemperatureShift) : 0.0;
    h.hardware_error = h.answered ? static_cast<std::uint8_t>(error_counts_[k]) : 0;
  }
  return health_;
}

std::vector<DynamixelRobot::Setting> DynamixelRobot::settings_of(int id) const {
  const ServoSettings& s = robot_.servo_settings;
  const ServoJoint& joint = joint_of_id(id, nullptr);
  const auto count = [&](double rad) { return static_cast<std::uint32_t>(present_count(joint, rad)); };
  // A mirrored servo (direction -1) turns the joint's limits round.
  const std::uint32_t a = count(joint.min_rad), b = count(joint.max_rad);
  return {{&xm430::kOperatingMode, static_cast<std::uint32_t>(s.operating_mode)},
          {&xm430::kReturnDelayTime, static_cast<std::uint32_t>(s.return_delay_time)},
          {&xm430::kMinPositionLimit, std::min(a, b)},
          {&xm430::kMaxPositionLimit, std::max(a, b)},
          {&xm430::kProfileAcceleration, static_cast<std::uint32_t>(s.profile_acceleration)},
          {&xm430::kProfileVelocity, static_cast<std::uint32_t>(s.profile_velocity)}};
}

std::vector<SettingMismatch> DynamixelRobot::setting_mismatches() {
  std::vector<SettingMismatch> out;
  for (std::uint8_t id : all_ids_) {
    std::string joint;
    joint_of_id(id, &joint);
    for (const Setting& setting : settings_of(id)) {
      const std::uint32_t now = bus_.read(id, *setting.entry);
      if (now != setting.value) {
        out.push_back({id, servo_label(id, joint) + ": " + std::string(setting.entry->name) + " " + std::to_string(now) +
                               ", the robot file " + std::to_string(setting.value)});
      }
    }
  }
  return out;
}

std::vector<std::string> DynamixelRobot::status_return_problems(const std::vector<int>& skip) {
  std::vector<std::string> out;
  for (std::uint8_t id : all_ids_) {
    if (std::find(skip.begin(), skip.end(), static_cast<int>(id)) != skip.end()) continue;
    std::uint32_t level = 0;
    try {
      level = bus_.read(id, xm430::kStatusReturnLevel);
    } catch (const HardwareFault&) {
      level = 0;  // it answered PING (missing_servos) but not READ
    }
    if (level == xm430::kStatusReturnAll) continue;
    std::string joint;
    joint_of_id(id, &joint);
    out.push_back(servo_label(id, joint) + ": Status Return Level " + std::to_string(level) +
                  " (scarab needs 2, a reply to every instruction: set it with the Dynamixel Wizard)");
  }
  return out;
}

void DynamixelRobot::configure_servos() {
  for (std::uint8_t id : all_ids_) {
    const bool torque_on = bus_.read(id, xm430::kTorqueEnable) != 0;
    for (const Setting& setting : settings_of(id)) {
      // Only what differs: EEPROM wears, and is locked while torque is on
      // (a servo left holding its posture by `scarab robot pose`).
      if (bus_.read(id, *setting.entry) == setting.value) continue;
      if (torque_on && setting.entry->address < xm430::kRamStart) {
        std::string joint;
        joint_of_id(id, &joint);
        throw HardwareFault(servo_label(id, joint) + ": " + std::string(setting.entry->name) +
                            " differs from the robot file and its torque is on (EEPROM is locked then): switch the "
                            "robot off and on, or run `scarab robot check` to see what differs");
      }
      if (dry_run_) {
        ++writes_suppressed_;
      } else {
        bus_.write(id, *setting.entry, setting.value);
      }
    }
  }
  if (dry_run_) return;
  const std::vector<SettingMismatch> mismatches = setting_mismatches();
  if (!mismatches.empty()) throw HardwareFault(mismatches.front().text + " after writing it");
}

void DynamixelRobot::enable_torque() {
  if (!legs_read_ || !body_read_) {
    throw std::logic_error("DynamixelRobot: torque enabled before the present positions were read");
  }
  // Where the joints are, within the limits written to the servos (a goal
  // beyond them is refused in position mode; a joint a little outside them
  // at start moves to the limit, as the ramp's first goal would).
  JointArray legs = last_angles_;
  for (std::size_t k = 0; k < robot_.leg_joint_count(); ++k) {
    legs[k] = std::clamp(legs[k], robot_.leg_servos[k].min_rad, robot_.leg_servos[k].max_rad);
  }
  std::array<double, kBodyJointCount> body = body_present_;
  for (std::size_t k = 0; k < kBodyJointCount; ++k) {
    body[k] = std::clamp(body[k], robot_.body[k].servo.min_rad, robot_.body[k].servo.max_rad);
  }
  try {
    send_goals(legs, body);
    for (std::uint8_t id : all_ids_) {
      if (dry_run_) {
        ++writes_suppressed_;
      } else {
        bus_.write(id, xm430::kTorqueEnable, 1);
      }
    }
  } catch (const HardwareFault&) {
    torque_off_all();
    throw;
  }
}

bool DynamixelRobot::alert_raised() const {
  return std::any_of(all_ids_.begin(), all_ids_.end(), [this](std::uint8_t id) { return bus_.alert(id); });
}

void DynamixelRobot::torque_off(int id) noexcept {
  if (dry_run_) return;
  try {
    bus_.write(static_cast<std::uint8_t>(id), xm430::kTorqueEnable, 0);
  } catch (const std::exception&) {
    // Best effort: the servo may be the one that stopped answering.
  }
}

void DynamixelRobot::torque_off_all() noexcept {
  for (std::uint8_t id : all_ids_) torque_off(id);
}

void DynamixelRobot::send_goals(const JointArray& legs, const std::array<double, kBodyJointCount>& body) {
  // all_ids_: the legs' servos, then the body's.
  const std::size_t leg_joints = robot_.leg_joint_count();
  for (std::size_t k = 0; k < leg_joints; ++k) {
    goal_counts_[k] = static_cast<std::uint32_t>(goal_count(robot_.leg_servos[k], legs[k]));
  }
  for (std::size_t k = 0; k < kBodyJointCount; ++k) {
    goal_counts_[leg_joints + k] = static_cast<std::uint32_t>(goal_count(robot_.body[k].servo, body[k]));
  }
  if (dry_run_) {
    ++writes_suppressed_;
    return;
  }
  bus_.sync_write(xm430::kGoalPosition, all_ids_, goal_counts_);
}

double DynamixelRobot::imu_age_s() const {
  return last_imu_time_s_ ? clock_.now_s() - *last_imu_time_s_ : std::numeric_limits<double>::infinity();
}

PlantReading DynamixelRobot::read() {
  if (imu_) {
    if (auto sample = imu_->poll()) {
      // The feed is the sensor's getRPY; the robot file's mount maps it.
      const ImuAngles a = robot_angles_from_sensor_deg({sample->roll_deg, sample->pitch_deg}, robot_.imu);
      last_imu_ = {a.roll_deg, a.pitch_deg};
      last_imu_time_s_ = clock_.now_s();
    }
  }
  PlantReading reading;
  reading.imu = last_imu_;
  reading.imu_age_s = imu_age_s();
  reading.joint_angles_rad = read_leg_angles();
  return reading;
}

void DynamixelRobot::write(const JointArray& leg_goals_rad) { send_goals(leg_goals_rad, body_goals_); }

}  // namespace scarab::hw
