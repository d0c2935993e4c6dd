// The bus against the emulator: in the test's own thread on a simulated
// clock (exact counts, timeouts that cost no wall time, the same on every
// machine), and once on a pseudo-terminal through scarab's real serial
// port code.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <stdlib.h>
#include <unistd.h>

#include <stdexcept>
#include <vector>

#include <chrono>

#include "hw/bus_emulator.hpp"
#include "hw/dynamixel_bus.hpp"
#include "hw/realtime_clock.hpp"
#include "hw/serial_port.hpp"

namespace scarab::hw {
namespace {

using namespace std::chrono_literals;

/// The reply timeout of these tests: 5 ms, the robot file's.
constexpr auto kReplyTimeout = 5ms;
constexpr double kReplyTimeoutS = 0.005;

struct BusInProcess {
  BusEmulator emulator;
  SimulatedClock clock;
  EmulatorLink link{emulator, clock};
  std::vector<std::string> log;
  DynamixelBus bus;
  explicit BusInProcess(std::vector<std::uint8_t> ids)
      : bus(link, BusOptions{kReplyTimeout, 1, [this](const std::string& line) { log.push_back(line); }}, clock) {
    for (std::uint8_t id : ids) emulator.add_servo(id);
  }
};

TEST(Bus, PingFindsServosAndTheirModel) {
  BusInProcess b({11, 12});
  const auto info = b.bus.ping(11);
  ASSERT_TRUE(info);
  EXPECT_EQ(info->model, xm430::kModelXm430W350);
  EXPECT_EQ(model_name(info->model), "XM430-W350");
  EXPECT_FALSE(b.bus.ping(13));
  EXPECT_EQ(b.bus.stats().timeouts, 1);
}

TEST(Bus, ReadWriteAndTheEmulatorsControlTable) {
  BusInProcess b({21});
  EXPECT_EQ(b.bus.read(21, xm430::kPresentPosition), 2048u);
  EXPECT_EQ(b.bus.read(21, xm430::kPresentInputVoltage), 120u);
  b.bus.write(21, xm430::kTorqueEnable, 1);
  b.bus.write(21, xm430::kGoalPosition, 3000);
  EXPECT_EQ(b.bus.read(21, xm430::kPresentPosition), 3000u);  // the ideal servo
  // EEPROM is locked while torque is on; present values are read-only;
  // a goal beyond the position limits is refused.
  EXPECT_THROW(b.bus.write(21, xm430::kOperatingMode, 5), HardwareFault);
  EXPECT_THROW(b.bus.write(21, xm430::kPresentTemperature, 1), HardwareFault);
  EXPECT_THROW(b.bus.write(21, xm430::kGoalPosition, 5000), HardwareFault);
  EXPECT_EQ(b.bus.stats().status_errors, 3);
  // In Current-based Position Control Mode (5, ALPHA's) the position limits
  // bound no goal (the e-Manual: not used in modes 4 and 5).
  b.bus.write(21, xm430::kTorqueEnable, 0);
  b.bus.write(21, xm430::kOperatingMode, 5);
  b.bus.write(21, xm430::kTorqueEnable, 1);
  b.bus.write(21, xm430::kGoalPosition, 5000);
  EXPECT_EQ(b.bus.read(21, xm430::kPresentPosition), 5000u);
}

// The emulator answers as its Status Return Level says: 2 every
// instruction, 1 PING and READs (a WRITE is done, unanswered), 0 PING only.
TEST(Bus, TheEmulatorAnswersAsItsStatusReturnLevelSays) {
  BusInProcess b({21});
  EXPECT_EQ(b.bus.read(21, xm430::kStatusReturnLevel), 2u);  // the factory's
  b.emulator.servo(21)->set(xm430::kStatusReturnLevel, 1);
  EXPECT_EQ(b.bus.read(21, xm430::kStatusReturnLevel), 1u);
  EXPECT_THROW(b.bus.write(21, xm430::kTorqueEnable, 1), HardwareFault);  // done, but no reply
  EXPECT_EQ(b.bus.read(21, xm430::kTorqueEnable), 1u);
  b.emulator.servo(21)->set(xm430::kStatusReturnLevel, 0);
  EXPECT_TRUE(b.bus.ping(21));
  EXPECT_THROW(b.bus.read(21, xm430::kStatusReturnLevel), HardwareFault);
}

TEST(Bus, SyncWriteThenSyncReadOfEveryServo) {
  BusInProcess b({11, 12, 13});
  for (std::uint8_t id : {11, 12, 13}) b.bus.write(id, xm430::kTorqueEnable, 1);
  const std::pair<std::uint8_t, std::uint32_t> goals[] = {{11, 1000}, {12, 2000}, {13, 3000}};
  b.bus.sync_write(xm430::kGoalPosition, goals);
  const std::uint8_t ids[] = {11, 12, 13};
  const auto positions = b.bus.sync_read(xm430::kPresentPosition, ids);
  ASSERT_EQ(positions.size(), 3u);
  EXPECT_EQ(positions.at(11), 1000u);
  EXPECT_EQ(positions.at(13), 3000u);
  const protocol2::BulkReadEntry bulk[] = {{11, 144, 2}, {12, 146, 1}};
  const auto health = b.bus.bulk_read(bulk);
  EXPECT_EQ(protocol2::read_le(health.at(11), 2), 120u);
  EXPECT_EQ(health.at(12).at(0), 35);
  EXPECT_EQ(b.bus.stats().retries, 0);
}

TEST(Bus, ACorruptedReplyIsCountedLoggedAndRetriedOnce) {
  BusInProcess b({11, 12, 13});
  b.emulator.servo(12)->faults.corrupt_replies = 1;
  const std::uint8_t ids[] = {11, 12, 13};
  const auto positions = b.bus.sync_read(xm430::kPresentPosition, ids);
  EXPECT_EQ(positions.size(), 3u);  // 13's reply after the bad one was not lost
  EXPECT_EQ(b.bus.stats().crc_errors, 1);
  EXPECT_EQ(b.bus.stats().retries, 1);
  EXPECT_EQ(b.bus.stats().failures, 0);
  EXPECT_FALSE(b.log.empty());
}

TEST(Bus, ASilentServoIsRetriedOnceThenReportedNeverHangs) {
  BusInProcess b({11, 12});
  b.emulator.servo(12)->faults.drop_replies = -1;
  const std::uint8_t ids[] = {11, 12};
  const double start_s = b.clock.now_s();
  const auto positions = b.bus.sync_read(xm430::kPresentPosition, ids);
  EXPECT_EQ(positions.count(11), 1u);
  EXPECT_EQ(positions.count(12), 0u);
  EXPECT_EQ(b.bus.stats().retries, 1);
  EXPECT_EQ(b.bus.stats().failures, 1);
  EXPECT_EQ(b.bus.stats().timeouts, 2);
  // Each attempt waits one reply timeout for the missing servo, no more.
  EXPECT_NEAR(b.clock.now_s() - start_s, 2 * kReplyTimeoutS, 1e-5);
  EXPECT_THROW(b.bus.read(12, xm430::kPresentPosition), HardwareFault);
  EXPECT_EQ(b.bus.stats().timeouts, 4);
  EXPECT_NEAR(b.clock.now_s() - start_s, 4 * kReplyTimeoutS, 1e-5);
  ASSERT_EQ(b.log.size(), 4u);
  EXPECT_EQ(b.log[0], "bus: servo 12: no valid reply to SYNC_READ Present Position, retrying");
  EXPECT_EQ(b.log[3], "bus: servo 12: no valid reply to READ Present Position");
  // One dropped reply only: the retry gets it.
  b.emulator.servo(12)->faults.drop_replies = 1;
  EXPECT_EQ(b.bus.read(12, xm430::kPresentPosition), 2048u);
  EXPECT_EQ(b.bus.stats().retries, 3);
}

TEST(Bus, AHardwareErrorRaisesTheAlertBitAndTurnsTorqueOff) {
  BusInProcess b({11});
  b.bus.write(11, xm430::kTorqueEnable, 1);
  b.emulator.servo(11)->raise_hardware_error(xm430::kOverheatingError);
  EXPECT_EQ(b.bus.read(11, xm430::kHardwareErrorStatus), xm430::kOverheatingError);
  EXPECT_TRUE(b.bus.alert(11));
  EXPECT_EQ(b.bus.read(11, xm430::kTorqueEnable), 0u);
  EXPECT_THROW(b.bus.write(11, xm430::kTorqueEnable, 1), HardwareFault);  // latched until reboot
  b.bus.reboot(11);
  EXPECT_EQ(b.bus.read(11, xm430::kHardwareErrorStatus), 0u);
  EXPECT_FALSE(b.bus.alert(11));
}

TEST(Bus, TheSerialPortCodeTalksToTheEmulatorOnAPseudoTerminal) {
  // The same transactions through termios and a pty served by a thread.
  // Only answers are checked, no counts or times: a busy machine may delay
  // the serving thread, and the timeout is generous for that reason.
  PtyBusEmulator emulator;
  emulator.with([](BusEmulator& e) {
    e.add_servo(11);
    e.add_servo(12);
    return 0;
  });
  SerialPort port(emulator.device(), 4000000);
  WallClock clock;
  DynamixelBus bus(port, BusOptions{1000ms, 1, {}}, clock);
  const auto info = bus.ping(11);
  ASSERT_TRUE(info);
  EXPECT_EQ(info->model, xm430::kModelXm430W350);
  bus.write(12, xm430::kTorqueEnable, 1);
  const std::pair<std::uint8_t, std::uint32_t> goals[] = {{12, 3000}};
  bus.sync_write(xm430::kGoalPosition, goals);
  const std::uint8_t ids[] = {11, 12};
  const auto positions = bus.sync_read(xm430::kPresentPosition, ids);
  ASSERT_EQ(positions.size(), 2u);
  EXPECT_EQ(positions.at(11), 2048u);
  EXPECT_EQ(positions.at(12), 3000u);
  EXPECT_THROW(bus.write(12, xm430::kOperatingMode, 5), HardwareFault);  // EEPROM locked, torque on
}

// What behind a servo throws (the simulation of `robot emulate --sim`)
// stops the serving thread, which cannot throw to its owner: it answers
// nothing more, and says why (failure()), instead of ending the process.
TEST(Bus, AnEmulatorWhoseServoThrowsStopsAnsweringAndSaysWhy) {
  PtyBusEmulator emulator;
  emulator.with([](BusEmulator& e) {
    e.add_servo(12);
    e.on_sync_write([] { throw std::runtime_error("MuJoCo error: Stack overflow"); });
    return 0;
  });
  SerialPort port(emulator.device(), 4000000);
  WallClock clock;
  DynamixelBus bus(port, BusOptions{200ms, 1, {}}, clock);
  ASSERT_TRUE(bus.ping(12));
  EXPECT_EQ(emulator.failure(), "");
  const std::pair<std::uint8_t, std::uint32_t> goals[] = {{12, 3000}};
  bus.sync_write(xm430::kGoalPosition, goals);  // no reply is expected to it
  EXPECT_FALSE(bus.ping(12));
  EXPECT_EQ(emulator.failure(), "MuJoCo error: Stack overflow");
}

// A device that stops draining its output (a pseudo-terminal nobody reads)
// is a HardwareFault after a second without progress, not a write that
// spins for ever where Ctrl-C cannot end it.
TEST(Bus, AWriteThatMakesNoProgressForASecondIsAFault) {
  const int master = ::posix_openpt(O_RDWR | O_NOCTTY);
  ASSERT_GE(master, 0);
  ASSERT_EQ(::grantpt(master), 0);
  ASSERT_EQ(::unlockpt(master), 0);
  SerialPort port(::ptsname(master), 4000000);
  const std::vector<std::uint8_t> bytes(1 << 20, 0xFF);  // far more than the terminal buffers
  try {
    port.write(bytes);
    ADD_FAILURE() << "a megabyte went into a pseudo-terminal nobody reads";
  } catch (const HardwareFault& e) {
    EXPECT_NE(std::string(e.what()).find("write stalled"), std::string::npos) << e.what();
  }
  ::close(master);
}

TEST(Bus, WireTimeOnTheSimulatedClock) {
  // At 1 Mbaud a PING (10 bytes) and its reply (14 bytes) take 240 us on
  // the wire (10 bits a byte); the servo's Return Delay Time is 0.
  BusEmulator emulator;
  emulator.add_servo(7);
  SimulatedClock clock;
  EmulatorLink link(emulator, clock, 1000000);
  DynamixelBus bus(link, BusOptions{kReplyTimeout, 1, {}}, clock);
  ASSERT_TRUE(bus.ping(7));
  EXPECT_NEAR(clock.now_s(), 240e-6, 1e-12);
}

TEST(Bus, WireTime) {
  EXPECT_DOUBLE_EQ(wire_time_s(100, 1000000), 1e-3);
  EXPECT_THROW(SerialPort("/dev/scarab-no-such-port", 4000000), HardwareConfigError);
  EXPECT_THROW(SerialPort("/dev/null", 12345), HardwareConfigError);
  EXPECT_THROW(SerialPort("/dev/null", 4000000), HardwareConfigError);  // not a tty
}

}  // namespace
}  // namespace scarab::hw
