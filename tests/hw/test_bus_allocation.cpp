// The robot's control step must not touch the heap either: this binary
// counts every allocation (tests/support/allocation_counter.cpp) made while
// the real robot's plant (hw::DynamixelRobot over hw::DynamixelBus) reads
// its joints and sends its goals, against a link that answers from replies
// built before the count starts (the emulator would allocate itself).
#include <gtest/gtest.h>

#include <array>
#include <chrono>
#include <cmath>
#include <cstring>

#include "config/robot_yaml.hpp"
#include "core/clock.hpp"
#include "hw/control_table.hpp"
#include "hw/dynamixel_bus.hpp"
#include "hw/dynamixel_robot.hpp"
#include "hw/protocol2.hpp"
#include "support/allocation_counter.hpp"


namespace scarab::hw {
namespace {

/// Answers every SYNC_READ with each asked servo's status packet for the
/// register read (built at construction): the present position, and the
/// health check's voltage and temperature (the n-th servo of the robot
/// file: 12.0 + 0.1 n V, 40 + n degC) and hardware error status (none;
/// `mute_errors_of`: that servo does not answer its read). Accepts writes.
/// A read with nothing to read waits out its timeout on the simulated clock,
/// as a silent wire does.
class CannedServos final : public ByteLink {
 public:
  CannedServos(const RobotDescription& robot, SimulatedClock& clock, int mute_errors_of = -1) : clock_(clock) {
    std::vector<int> ids;
    for (std::size_t k = 0; k < robot.leg_joint_count(); ++k) ids.push_back(robot.leg_servos[k].id);
    for (const auto& body : robot.body) ids.push_back(body.servo.id);
    for (std::size_t n = 0; n < ids.size(); ++n) {
      const auto id = static_cast<std::uint8_t>(ids[n]);
      const std::uint32_t count = 2048 + 10 * static_cast<std::uint32_t>(n);
      position_[id] = protocol2::status_packet(id, 0, le_bytes(count, xm430::kPresentPosition.size));
      const auto step = static_cast<std::uint32_t>(n);
      power_[id] = protocol2::status_packet(id, 0, le_bytes((kVoltageCounts + step) | (kTemperatureC + step) << 16, 3));
      if (ids[n] != mute_errors_of) error_[id] = protocol2::status_packet(id, 0, le_bytes(0, xm430::kHardwareErrorStatus.size));
    }
    incoming_.reserve(4096);
  }
  void write(std::span<const std::uint8_t> bytes) override {
    ++writes;
    constexpr std::size_t kInstructionAt = 7, kAddressAt = 8, kIdsAt = 12;
    if (bytes[kInstructionAt] != static_cast<std::uint8_t>(protocol2::Instruction::SyncRead)) return;
    const int address = bytes[kAddressAt] | bytes[kAddressAt + 1] << 8;
    const auto& replies = address == xm430::kPresentPosition.address      ? position_
                          : address == xm430::kHardwareErrorStatus.address ? error_
                                                                           : power_;
    for (std::size_t k = kIdsAt; k + protocol2::kCrcSize < bytes.size(); ++k) {
      const protocol2::Bytes& reply = replies[bytes[k]];
      incoming_.insert(incoming_.end(), reply.begin(), reply.end());
    }
  }
  std::size_t read(std::span<std::uint8_t> out, std::chrono::microseconds timeout) override {
    const std::size_t n = std::min(out.size(), incoming_.size() - read_at_);
    if (n == 0) clock_.advance(std::chrono::duration<double>(timeout).count());
    std::memcpy(out.data(), incoming_.data() + read_at_, n);
    read_at_ += n;
    if (read_at_ == incoming_.size()) discard_input();
    return n;
  }
  void discard_input() override {
    incoming_.clear();  // keeps its capacity
    read_at_ = 0;
  }
  long writes = 0;
  static constexpr std::uint32_t kVoltageCounts = 120;  // 12.0 V at 0.1 V per count, the first servo's
  static constexpr std::uint32_t kTemperatureC = 40;    // the first servo's

 private:
  static std::vector<std::uint8_t> le_bytes(std::uint32_t value, std::size_t size) {
    std::vector<std::uint8_t> out(size);
    for (std::size_t b = 0; b < size; ++b) out[b] = static_cast<std::uint8_t>(value >> (8 * b));
    return out;
  }
  SimulatedClock& clock_;
  std::array<protocol2::Bytes, 256> position_{}, power_{}, error_{};
  protocol2::Bytes incoming_;
  std::size_t read_at_ = 0;
};

/// The robot's plant over the canned servos, on simulated time.
struct CannedRobot {
  SimulatedClock clock;
  CannedServos link;
  DynamixelBus bus;
  DynamixelRobot plant;
  explicit CannedRobot(const RobotDescription& robot, int mute_errors_of = -1)
      : link(robot, clock, mute_errors_of),
        bus(link, BusOptions{std::chrono::milliseconds(5), 1, {}}, clock),
        plant(bus, robot, nullptr, /*dry_run=*/false, clock) {}
};

/// ALPHA and the quadruped (the file's path under the source tree; "" for ALPHA).
constexpr std::array<const char*, 2> kRobotFiles = {"", "/configs/robots/alpha-quadruped.yaml"};
RobotDescription robot_of(const char* file) {
  return *file ? config::load_robot_file(std::string(SCARAB_SOURCE_DIR) + file) : alpha_robot_description();
}

/// `test(robot, canned)` for ALPHA and for the quadruped.
template <class Test>
void for_each_robot(Test&& test) {
  for (const char* file : kRobotFiles) {
    SCOPED_TRACE(*file ? file : "ALPHA");
    const RobotDescription robot = robot_of(file);
    CannedRobot canned(robot);
    test(robot, canned);
  }
}

TEST(BusAllocation, TheRobotsReadAndWriteMakeNoHeapAllocation) {
  for_each_robot([](const RobotDescription& robot, CannedRobot& canned) {
    DynamixelBus& bus = canned.bus;
    DynamixelRobot& plant = canned.plant;
    JointArray goals{};
    for (std::size_t k = 0; k < robot.leg_joint_count(); ++k) {
      goals[k] = 0.5 * (robot.leg_servos[k].min_rad + robot.leg_servos[k].max_rad);
    }
    // The first ticks size the buffers.
    for (int t = 0; t < 3; ++t) {
      plant.read();
      plant.write(goals);
    }
    const long before = scarab::testing::allocation_count();
    double sum = 0.0;
    for (int t = 0; t < 2000; ++t) {
      const PlantReading reading = plant.read();
      sum += reading.joint_angles_rad[0];
      goals[0] += 1e-4;
      plant.write(goals);
    }
    const long allocations = scarab::testing::allocation_count() - before;
    EXPECT_EQ(allocations, 0);
    EXPECT_TRUE(std::isfinite(sum));
    // It did talk to the servos: every read answered, every write sent.
    EXPECT_EQ(bus.stats().timeouts, 0);
    EXPECT_EQ(bus.stats().replies, static_cast<long>(2003 * robot.leg_joint_count()));
    EXPECT_EQ(canned.link.writes, 2 * 2003);
    const JointArray q = plant.read().joint_angles_rad;
    EXPECT_NEAR(q[1], joint_rad_of_count(robot.leg_servos[1], 2058), 1e-12);
  });
}

TEST(BusAllocation, TheGaitsHealthCheckMakesNoHeapAllocation) {
  for_each_robot([](const RobotDescription& robot, CannedRobot& canned) {
    DynamixelBus& bus = canned.bus;
    DynamixelRobot& plant = canned.plant;
    ASSERT_TRUE(health_problems(plant.read_health(), robot.safety).empty());  // the first sizes the bus's buffers
    const long before = scarab::testing::allocation_count();
    std::size_t problems = 0;
    for (int t = 0; t < 200; ++t) problems += health_problems(plant.read_health(), robot.safety).size();
    EXPECT_EQ(scarab::testing::allocation_count() - before, 0);
    EXPECT_EQ(problems, 0u);
    EXPECT_EQ(bus.stats().timeouts, 0);
    // Each servo's own readings, in the robot file's order (legs, then body).
    const std::vector<ServoHealth>& health = plant.read_health();
    ASSERT_EQ(health.size(), robot.leg_joint_count() + kBodyJointCount);
    for (std::size_t n = 0; n < health.size(); ++n) {
      const ServoHealth& h = health[n];
      const int id = n < robot.leg_joint_count() ? robot.leg_servos[n].id
                                                 : robot.body[n - robot.leg_joint_count()].servo.id;
      EXPECT_EQ(h.id, id);
      EXPECT_TRUE(h.answered) << h.id;
      EXPECT_NEAR(h.voltage_v, 12.0 + 0.1 * static_cast<double>(n), 1e-9) << h.id;
      EXPECT_EQ(h.temperature_c, 40.0 + static_cast<double>(n)) << h.id;
      EXPECT_EQ(h.hardware_error, 0);
      EXPECT_FALSE(h.joint.empty());
    }
  });
}

TEST(BusAllocation, AServoThatAnswersOnlyOneHealthReadHasNotAnswered) {
  const RobotDescription robot = alpha_robot_description();
  const int mute = robot.leg_servos[4].id;
  CannedRobot canned(robot, mute);
  DynamixelRobot& plant = canned.plant;
  const std::vector<HealthProblem> problems = health_problems(plant.read_health(), robot.safety);
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0].id, mute);
  EXPECT_NE(problems[0].text.find(": no reply"), std::string::npos) << problems[0].text;
  EXPECT_FALSE(problems[0].hardware_error);
  EXPECT_FALSE(plant.read_health()[4].answered);
  EXPECT_EQ(plant.read_health()[4].voltage_v, 0.0);
  EXPECT_TRUE(plant.read_health()[3].answered);
}

TEST(BusAllocation, TheCounterSeesAllocations) {
  const long before = scarab::testing::allocation_count();
  void* p = ::operator new(16);
  ::operator delete(p);
  EXPECT_EQ(scarab::testing::allocation_count() - before, 1);
}

}  // namespace
}  // namespace scarab::hw
