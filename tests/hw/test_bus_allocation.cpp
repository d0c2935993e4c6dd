// The robot's control step must not touch the heap either: this binary
// counts every allocation (tests/support/allocation_counter.cpp) made while
// the real robot's plant (hw::DynamixelRobot over hw::DynamixelBus) reads
// its joints and sends its goals, against a link that answers from replies
// built before the count starts (the emulator would allocate itself).
#include <gtest/gtest.h>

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

/// Answers every SYNC_READ of the present position with each asked
/// servo's status packet (built at construction), accepts writes.
class CannedServos final : public ByteLink {
 public:
  explicit CannedServos(const RobotDescription& robot) {
    for (std::size_t k = 0; k < robot.leg_joint_count(); ++k) {
      const auto id = static_cast<std::uint8_t>(robot.leg_servos[k].id);
      std::array<std::uint8_t, 4> position{};
      const std::uint32_t count = 2048 + 10 * static_cast<std::uint32_t>(k);
      for (int b = 0; b < 4; ++b) position[b] = static_cast<std::uint8_t>(count >> (8 * b));
      replies_[id] = protocol2::status_packet(id, 0, position);
    }
    incoming_.reserve(4096);
  }
  void write(std::span<const std::uint8_t> bytes) override {
    ++writes;
    constexpr std::size_t kInstructionAt = 7, kIdsAt = 12;
    if (bytes[kInstructionAt] != static_cast<std::uint8_t>(protocol2::Instruction::SyncRead)) return;
    for (std::size_t k = kIdsAt; k + protocol2::kCrcSize < bytes.size(); ++k) {
      const protocol2::Bytes& reply = replies_[bytes[k]];
      incoming_.insert(incoming_.end(), reply.begin(), reply.end());
    }
  }
  std::size_t read(std::span<std::uint8_t> out, std::chrono::microseconds) override {
    const std::size_t n = std::min(out.size(), incoming_.size() - read_at_);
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

 private:
  std::array<protocol2::Bytes, 256> replies_{};
  protocol2::Bytes incoming_;
  std::size_t read_at_ = 0;
};

TEST(BusAllocation, TheRobotsReadAndWriteMakeNoHeapAllocation) {
  for (const char* file : {"", "/configs/robots/alpha-quadruped.yaml"}) {
    SCOPED_TRACE(*file ? file : "ALPHA");
    const RobotDescription robot =
        *file ? config::load_robot_file(std::string(SCARAB_SOURCE_DIR) + file) : alpha_robot_description();
    CannedServos link(robot);
    SimulatedClock clock;
    DynamixelBus bus(link, BusOptions{std::chrono::milliseconds(5), 1, {}}, clock);
    DynamixelRobot plant(bus, robot, nullptr, /*dry_run=*/false, clock);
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
    EXPECT_EQ(link.writes, 2 * 2003);
    const JointArray q = plant.read().joint_angles_rad;
    EXPECT_NEAR(q[1], joint_rad_of_count(robot.leg_servos[1], 2058), 1e-12);
  }
}

TEST(BusAllocation, TheCounterSeesAllocations) {
  const long before = scarab::testing::allocation_count();
  void* p = ::operator new(16);
  ::operator delete(p);
  EXPECT_EQ(scarab::testing::allocation_count() - before, 1);
}

}  // namespace
}  // namespace scarab::hw
