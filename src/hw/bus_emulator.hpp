#pragma once
// A Dynamixel bus emulator: XM430-W350 servos with a control table that
// answer Protocol 2.0 instruction packets as the e-Manual describes, with
// injectable faults. BusEmulator is the pure part (bytes in, bytes out);
// PtyBusEmulator serves it on a pseudo-terminal, so that scarab's real
// serial code, and `scarab robot ...`, talk to it as to a U2D2.
#include <array>
#include <atomic>
#include <cstdint>
#include <functional>
#include <map>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "core/clock.hpp"
#include "core/robot_description.hpp"
#include "hw/control_table.hpp"
#include "hw/protocol2.hpp"
#include "hw/serial_port.hpp"

namespace scarab::hw {

/// Faults a test can inject into one emulated servo.
struct ServoFaults {
  int drop_replies = 0;     // the next N replies are not sent (-1: never reply)
  int corrupt_replies = 0;  // the next N replies have a wrong CRC
};

struct EmulatedServo {
  std::uint8_t id = 1;
  std::array<std::uint8_t, xm430::kTableSize> table{};
  ServoFaults faults;
  long goal_writes = 0;

  std::uint32_t get(const xm430::Entry& entry) const;
  void set(const xm430::Entry& entry, std::uint32_t value);
  bool torque_on() const { return get(xm430::kTorqueEnable) != 0; }
  /// A hardware error as the servo reports it: the Hardware Error Status
  /// bit, the alert bit in every status packet, and torque off (the XM430's
  /// default Shutdown setting).
  void raise_hardware_error(std::uint8_t bits);
};

/// Called with a servo after its goal position was written (with torque on).
/// The default makes the servo ideal (present position = goal); the
/// hardware-in-the-loop bridge drives the simulation instead.
using GoalHandler = std::function<void(EmulatedServo&)>;
/// Called once after each SYNC_WRITE has been applied (e.g. to advance the
/// simulation by one control step).
using SyncWriteHandler = std::function<void()>;

class BusEmulator {
 public:
  /// An XM430-W350 with factory values, except the return delay (0, as the
  /// lab's ALPHA is set up) and present values of an idle servo at 12 V.
  EmulatedServo& add_servo(std::uint8_t id, double present_position_rad = 0.0);
  EmulatedServo* servo(std::uint8_t id);
  const std::map<std::uint8_t, EmulatedServo>& servos() const { return servos_; }

  /// Handles one instruction packet; returns the bytes the bus carries back
  /// (possibly several status packets, possibly none).
  protocol2::Bytes handle(const protocol2::Packet& instruction);

  /// What the bus carried, in order (for tests of the order of operations).
  struct Logged {
    std::uint8_t id;
    std::uint8_t instruction;
    std::uint16_t address;  // READ / WRITE / SYNC_* only
  };
  void record(bool on) { record_ = on; }
  const std::vector<Logged>& journal() const { return journal_; }
  void clear_journal() { journal_.clear(); }

  void on_goal(GoalHandler handler) { on_goal_ = std::move(handler); }
  void on_sync_write(SyncWriteHandler handler) { on_sync_write_ = std::move(handler); }

 private:
  std::map<std::uint8_t, EmulatedServo> servos_;
  GoalHandler on_goal_;
  SyncWriteHandler on_sync_write_;
  bool record_ = false;
  std::vector<Logged> journal_;

  protocol2::Bytes reply(EmulatedServo& servo, std::uint8_t error, const protocol2::Bytes& params);
  protocol2::Bytes read_reply(EmulatedServo& servo, std::uint16_t address, std::uint16_t length);
  std::uint8_t write_data(EmulatedServo& servo, std::uint16_t address,
                          std::span<const std::uint8_t> data);
  protocol2::Bytes handle_sync_read(const protocol2::Packet& p);
  protocol2::Bytes handle_bulk_read(const protocol2::Packet& p);
  void handle_sync_write(const protocol2::Packet& p);
};

/// Adds a servo for every joint of the robot (its leg joints and the 3
/// body joints), each resting in the middle of its limits, as a robot laid
/// down by hand would roughly be.
void add_robot_servos(BusEmulator& bus, const RobotDescription& robot);

/// A BusEmulator as the byte link itself, in the caller's thread, on a
/// simulated clock: each instruction is answered as soon as it is
/// written, a read with nothing to read lets its whole timeout pass on the
/// clock, and with `wire_baud` > 0 each request and its reply take their
/// wire time on it (10 bits per byte, plus the servo's Return Delay Time).
/// So the bus's timeouts, retries and counts, and the loop's timing on the
/// same clock, are the same on every machine.
class EmulatorLink final : public ByteLink {
 public:
  EmulatorLink(BusEmulator& emulator, SimulatedClock& clock, long wire_baud = 0)
      : emulator_(emulator), clock_(clock), wire_baud_(wire_baud) {}
  void write(std::span<const std::uint8_t> bytes) override;
  std::size_t read(std::span<std::uint8_t> out, std::chrono::microseconds timeout) override;
  void discard_input() override { pending_.clear(); }

 private:
  BusEmulator& emulator_;
  SimulatedClock& clock_;
  long wire_baud_;
  protocol2::PacketParser parser_{false};
  protocol2::Bytes pending_;  // replies not read yet
};

/// The fastest wire an emulator paces its replies by, baud: above the
/// XM430's fastest rate (4.5 Mbaud), so that any bus rate can be emulated.
inline constexpr long kMaxEmulatedWireBaud = 10'000'000;

/// Serves a BusEmulator on a pseudo-terminal from a thread. With
/// `wire_baud` > 0 each reply is delayed by the time its request and its
/// bytes take on a wire at that rate (10 bits per byte) plus the servo's
/// Return Delay Time, so that bus timings measured against it are those of
/// a real bus at that rate.
class PtyBusEmulator {
 public:
  explicit PtyBusEmulator(long wire_baud = 0);
  ~PtyBusEmulator();
  PtyBusEmulator(const PtyBusEmulator&) = delete;
  PtyBusEmulator& operator=(const PtyBusEmulator&) = delete;

  /// The device to open, e.g. /dev/pts/7.
  const std::string& device() const { return device_; }
  /// Runs `fn` on the emulator with the serving thread held off.
  template <class Fn>
  auto with(Fn&& fn) {
    std::lock_guard<std::mutex> lock(mutex_);
    return fn(emulator_);
  }
  /// Why the serving thread stopped answering, empty while it serves: an
  /// exception from handling a packet (the simulation behind the servos,
  /// say), which a thread cannot throw to its owner. The client then times
  /// out as on a dead bus.
  std::string failure() {
    std::lock_guard<std::mutex> lock(mutex_);
    return failure_;
  }

 private:
  BusEmulator emulator_;
  long wire_baud_;
  int master_fd_ = -1, slave_fd_ = -1;
  std::string device_;
  std::mutex mutex_;
  std::atomic<bool> running_{true};
  std::string failure_;  // under mutex_
  std::thread thread_;
  void serve();
};

}  // namespace scarab::hw
