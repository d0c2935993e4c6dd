#pragma once
// The real robot as a Plant: its leg servos (ALPHA's 18) and 3 body servos on one
// Dynamixel bus, and an IMU source. One SYNC_WRITE of every goal and one
// SYNC_READ of every position per control step; health (voltage,
// temperature, hardware error) on request, every Nth step in the loop.
// With dry_run nothing is written to a servo (torque and goals are counted,
// not sent); everything else happens.
#include <array>
#include <memory>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/clock.hpp"
#include "core/plant.hpp"
#include "core/robot_description.hpp"
#include "hw/dynamixel_bus.hpp"
#include "hw/imu_source.hpp"

namespace scarab::hw {

struct ServoHealth {
  int id = 0;
  std::string joint;  // "L1.BC", "body.head"
  bool answered = false;
  double voltage_v = 0.0;
  double temperature_c = 0.0;
  std::uint8_t hardware_error = 0;
};

struct HealthProblem {
  int id = 0;
  std::string text;          // "servo 52 (L1.CF): temperature 74 degC above 70"
  bool hardware_error = false;
};

/// One servo setting that differs from the robot file's.
struct SettingMismatch {
  int id = 0;
  std::string text;  // "servo 51 (L1.BC): Operating Mode 3, the robot file 5"
};

/// What is outside the limits in a health reading (empty: all well).
std::vector<HealthProblem> health_problems(const std::vector<ServoHealth>& health, const SafetyLimits& limits);
/// "input voltage, overheating, ..." of a Hardware Error Status byte.
std::string describe_hardware_error(std::uint8_t bits);

/// Servo counts <-> joint angles. A goal is clamped to the joint's limits;
/// a present position only to the servo's 0..4095.
std::int32_t goal_count(const ServoJoint& joint, double joint_rad);
std::int32_t present_count(const ServoJoint& joint, double joint_rad);
double joint_rad_of_count(const ServoJoint& joint, std::int32_t count);

class DynamixelRobot final : public Plant {
 public:
  /// The IMU's age is measured on `clock`.
  DynamixelRobot(DynamixelBus& bus, const RobotDescription& robot, ImuSource* imu, bool dry_run, Clock& clock);

  /// Configured servos that do not answer a PING (or are not XM430s:
  /// reported in `wrong_model`).
  std::vector<int> missing_servos(std::vector<std::string>* wrong_model = nullptr);
  JointArray read_leg_angles();
  std::array<double, kBodyJointCount> read_body_angles();
  /// Every servo's voltage, temperature and error bits (two SYNC_READs),
  /// in the robot file's order, legs then body: the gait's periodic check,
  /// which allocates nothing (tests/hw/test_bus_allocation.cpp). The
  /// next call overwrites what it returns.
  const std::vector<ServoHealth>& read_health();
  /// The settings every servo gets before torque on, from the robot file:
  /// Operating Mode, Return Delay Time, the position limits (the joint's,
  /// in counts), then Profile Acceleration and Profile Velocity (after the
  /// mode: changing the mode resets the profile). Written with torque off
  /// (EEPROM) and read back: HardwareFault naming the first servo whose
  /// value did not stick. Reads every setting first and writes only those
  /// that differ; one in EEPROM that differs while the servo's torque is on
  /// is a HardwareFault (EEPROM is locked then). With dry_run the settings
  /// are read and the writes they would need counted.
  void configure_servos();
  /// Every setting that differs from the robot file's now (reads only).
  std::vector<SettingMismatch> setting_mismatches();
  /// Servos whose Status Return Level is not 2 (every instruction answered),
  /// one line each: scarab waits for each WRITE's reply, so a servo at 1
  /// would time out on the first setting written and one at 0 on any READ.
  /// Reads only (a READ that gets no reply is read as level 0); the ids in
  /// `skip` (servos already known not to answer) are not read.
  std::vector<std::string> status_return_problems(const std::vector<int>& skip = {});
  /// Torque on for every servo; only after read_leg_angles() and
  /// read_body_angles() succeeded (std::logic_error otherwise), so that the
  /// first goals can start where the joints are. Goal Position is first
  /// set to those present positions (a servo drives to whatever its
  /// register holds the moment its torque comes on, say an earlier run's
  /// posture after the robot was moved by hand). A write that fails on the
  /// way turns torque off on every servo again before the HardwareFault
  /// goes on (none is left torqued with no one holding it).
  void enable_torque();
  /// After a fault: a servo that does not answer a position read keeps its
  /// last angle instead of ending the read (HardwareFault), so that the way
  /// back can still command the servos that answer; goals go out by
  /// SYNC_WRITE, which needs no reply.
  void keep_last_angles_of_silent_servos() { keep_silent_ = true; }
  /// Whether a servo's last status packet (each tick's position read
  /// answers for the legs) carried the hardware alert bit: the servo has
  /// latched an error and turned its own torque off.
  bool alert_raised() const;
  /// Torque off, best effort (used on the way out of a fault).
  void torque_off(int id) noexcept;
  void torque_off_all() noexcept;
  /// One SYNC_WRITE of the leg goals and the 3 body goals (no allocation).
  void send_goals(const JointArray& legs, const std::array<double, kBodyJointCount>& body);

  PlantReading read() override;
  void write(const JointArray& leg_goals_rad) override;

  void set_body_goals(const BodyGoals& body) override { body_goals_ = body; }
  bool dry_run() const { return dry_run_; }
  long writes_suppressed() const { return writes_suppressed_; }
  /// Seconds since the IMU's last sample; infinite before the first.
  double imu_age_s() const;

 private:
  DynamixelBus& bus_;
  RobotDescription robot_;
  ImuSource* imu_;
  bool dry_run_;
  Clock& clock_;
  std::vector<std::uint8_t> leg_ids_, all_ids_;
  // The control loop's buffers, sized once: a read and a write allocate
  // nothing (tests/hw/test_bus_allocation.cpp).
  std::vector<std::uint32_t> leg_counts_, goal_counts_;
  std::unique_ptr<bool[]> leg_answered_;
  // The health check's, sized once: each servo's ID and joint set at
  // construction, its readings by read_health().
  std::vector<ServoHealth> health_;
  std::vector<std::uint32_t> power_counts_, error_counts_;
  std::unique_ptr<bool[]> power_answered_, error_answered_;
  std::array<double, kBodyJointCount> body_goals_{};
  Observation last_imu_{};
  std::optional<double> last_imu_time_s_;  // none before the first sample
  bool legs_read_ = false, body_read_ = false;
  long writes_suppressed_ = 0;
  JointArray last_angles_{};
  bool keep_silent_ = false;  // keep_last_angles_of_silent_servos()
  std::array<double, kBodyJointCount> body_present_{};  // the last read_body_angles()

  const ServoJoint& joint_of_id(int id, std::string* label) const;
  struct Setting {
    const xm430::Entry* entry;
    std::uint32_t value;
  };
  /// The robot file's settings of one servo, in the order they are written.
  std::vector<Setting> settings_of(int id) const;
};

}  // namespace scarab::hw
