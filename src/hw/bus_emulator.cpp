#include "hw/bus_emulator.hpp"

#include <fcntl.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <stdexcept>

#include "hw/serial_port.hpp"

namespace scarab::hw {
namespace {

using protocol2::Bytes;
using protocol2::Instruction;
using protocol2::StatusError;

// Factory values of an XM430-W350 (e-Manual), and an idle servo on 12 V.
constexpr std::uint8_t kFirmwareVersion = 46;
constexpr std::uint8_t kFactoryTemperatureLimitC = 80;
constexpr std::uint16_t kFactoryMaxVoltage = 160;  // 16.0 V
constexpr std::uint16_t kFactoryMinVoltage = 95;   // 9.5 V
constexpr std::uint16_t kFactoryPositionPGain = 800;
constexpr std::uint16_t kIdleVoltage = 120;        // 12.0 V
constexpr std::uint8_t kIdleTemperatureC = 35;
// Writable areas: EEPROM 7..63 with torque off; RAM 64..119 except the
// Hardware Error Status (70). Everything from 120 on is read-only.
constexpr std::uint16_t kFirstWritableEeprom = 7;
constexpr std::uint16_t kFirstRam = 64;
constexpr std::uint16_t kFirstReadOnlyRam = 120;
constexpr double kReturnDelayUnitUs = 2.0;   // Return Delay Time: 2 us per unit
constexpr int kPollIntervalMs = 5;
constexpr double kMicrosPerSecond = 1e6;
/// An instruction's bytes beyond its prefix and parameters: INST and CRC.
constexpr long kInstructionOverheadBytes = 3;

/// Seconds an instruction and its reply of `reply_bytes` take on a wire at
/// `baud`, with the addressed servo's Return Delay Time.
double transaction_wire_time_s(BusEmulator& emulator, const protocol2::Packet& request, std::size_t reply_bytes,
                               long baud) {
  double return_delay_us = 0.0;
  if (const EmulatedServo* s = emulator.servo(request.id)) {
    return_delay_us = kReturnDelayUnitUs * s->get(xm430::kReturnDelayTime);
  }
  const auto request_bytes =
      static_cast<long>(protocol2::kPrefixSize + request.params.size()) + kInstructionOverheadBytes;
  return wire_time_s(request_bytes + static_cast<long>(reply_bytes), baud) + return_delay_us / kMicrosPerSecond;
}

bool overlaps(std::uint16_t address, std::size_t length, const xm430::Entry& entry) {
  return address < entry.address + entry.size && entry.address < address + length;
}

std::int32_t position_count(double rad) {
  return xm430::kCentreCount + static_cast<std::int32_t>(std::lround(rad * xm430::kCountsPerRad));
}

void sleep_us(double us) {
  if (us <= 0) return;
  std::this_thread::sleep_for(std::chrono::nanoseconds(static_cast<long>(us * 1000.0)));
}

}  // namespace

std::uint32_t EmulatedServo::get(const xm430::Entry& entry) const {
  return protocol2::read_le(std::span(table).subspan(entry.address, entry.size), entry.size);
}

void EmulatedServo::set(const xm430::Entry& entry, std::uint32_t value) {
  for (std::size_t k = 0; k < entry.size; ++k) {
    table[entry.address + k] = static_cast<std::uint8_t>(value >> (8 * k));
  }
}

void EmulatedServo::raise_hardware_error(std::uint8_t bits) {
  set(xm430::kHardwareErrorStatus, get(xm430::kHardwareErrorStatus) | bits);
  set(xm430::kTorqueEnable, 0);
}

EmulatedServo& BusEmulator::add_servo(std::uint8_t id, double present_position_rad) {
  EmulatedServo s;
  s.id = id;
  s.set(xm430::kModelNumber, xm430::kModelXm430W350);
  s.set(xm430::kFirmwareVersion, kFirmwareVersion);
  s.set(xm430::kId, id);
  s.set(xm430::kBaudRate, static_cast<std::uint32_t>(xm430::baud_register(4000000)));
  s.set(xm430::kReturnDelayTime, 0);
  s.set(xm430::kOperatingMode, xm430::kPositionControlMode);
  s.set(xm430::kTemperatureLimit, kFactoryTemperatureLimitC);
  s.set(xm430::kMaxVoltageLimit, kFactoryMaxVoltage);
  s.set(xm430::kMinVoltageLimit, kFactoryMinVoltage);
  s.set(xm430::kMaxPositionLimit, xm430::kMaxPositionCount);
  s.set(xm430::kMinPositionLimit, xm430::kMinPositionCount);
  s.set(xm430::kPositionPGain, kFactoryPositionPGain);
  s.set(xm430::kStatusReturnLevel, xm430::kStatusReturnAll);
  const auto count = static_cast<std::uint32_t>(position_count(present_position_rad));
  s.set(xm430::kPresentPosition, count);
  s.set(xm430::kGoalPosition, count);
  s.set(xm430::kPresentInputVoltage, kIdleVoltage);
  s.set(xm430::kPresentTemperature, kIdleTemperatureC);
  return servos_[id] = s;
}

EmulatedServo* BusEmulator::servo(std::uint8_t id) {
  auto it = servos_.find(id);
  return it == servos_.end() ? nullptr : &it->second;
}

Bytes BusEmulator::reply(EmulatedServo& servo, std::uint8_t error, const Bytes& params) {
  if (servo.faults.drop_replies != 0) {
    if (servo.faults.drop_replies > 0) --servo.faults.drop_replies;
    return {};
  }
  if (servo.get(xm430::kHardwareErrorStatus) != 0) error |= protocol2::kAlertBit;
  Bytes packet = protocol2::status_packet(servo.id, error, params);
  if (servo.faults.corrupt_replies > 0) {
    --servo.faults.corrupt_replies;
    packet.back() ^= 0x5A;
  }
  return packet;
}

Bytes BusEmulator::read_reply(EmulatedServo& servo, std::uint16_t address, std::uint16_t length) {
  if (address + length > servo.table.size()) {
    return reply(servo, static_cast<std::uint8_t>(StatusError::DataRangeError), {});
  }
  return reply(servo, 0, Bytes(servo.table.begin() + address, servo.table.begin() + address + length));
}

std::uint8_t BusEmulator::write_data(EmulatedServo& servo, std::uint16_t address,
                                     std::span<const std::uint8_t> data) {
  const std::size_t end = address + data.size();
  if (end > servo.table.size()) return static_cast<std::uint8_t>(StatusError::DataRangeError);
  const bool eeprom = address < kFirstRam;
  const bool read_only = address < kFirstWritableEeprom || end > kFirstReadOnlyRam ||
                         overlaps(address, data.size(), xm430::kHardwareErrorStatus) ||
                         (eeprom && servo.torque_on());
  if (read_only) return static_cast<std::uint8_t>(StatusError::AccessError);
  EmulatedServo candidate = servo;
  std::copy(data.begin(), data.end(), candidate.table.begin() + address);
  // The position limits bound goals in Position Control Mode (3) only: the
  // e-Manual says they are not used in Extended Position (4) and
  // Current-based Position (5) Control Mode, ALPHA's. There, only scarab's
  // own guard keeps goals within the joint limits.
  const bool limits_bound_goals = servo.get(xm430::kOperatingMode) == xm430::kPositionControlMode;
  if (limits_bound_goals && overlaps(address, data.size(), xm430::kGoalPosition)) {
    const auto goal = static_cast<std::int32_t>(candidate.get(xm430::kGoalPosition));
    if (goal < static_cast<std::int32_t>(servo.get(xm430::kMinPositionLimit)) ||
        goal > static_cast<std::int32_t>(servo.get(xm430::kMaxPositionLimit))) {
      return static_cast<std::uint8_t>(StatusError::DataLimitError);
    }
  }
  // Torque cannot be enabled while a hardware error is latched (reboot first).
  if (candidate.torque_on() && servo.get(xm430::kHardwareErrorStatus) != 0) {
    return static_cast<std::uint8_t>(StatusError::ResultFail);
  }
  servo.table = candidate.table;
  if (overlaps(address, data.size(), xm430::kGoalPosition) && servo.torque_on()) {
    ++servo.goal_writes;
    if (on_goal_) {
      on_goal_(servo);
    } else {
      servo.set(xm430::kPresentPosition, servo.get(xm430::kGoalPosition));
    }
  }
  return 0;
}

Bytes BusEmulator::handle_sync_read(const protocol2::Packet& p) {
  if (p.params.size() < 4) return {};
  const auto address = static_cast<std::uint16_t>(protocol2::read_le(p.params, 2));
  const auto length = static_cast<std::uint16_t>(protocol2::read_le(std::span(p.params).subspan(2), 2));
  Bytes out;
  for (std::size_t k = 4; k < p.params.size(); ++k) {
    if (EmulatedServo* s = servo(p.params[k]); s && s->get(xm430::kStatusReturnLevel) > 0) {
      const Bytes r = read_reply(*s, address, length);
      out.insert(out.end(), r.begin(), r.end());
    }
  }
  return out;
}

Bytes BusEmulator::handle_bulk_read(const protocol2::Packet& p) {
  constexpr std::size_t kEntrySize = 5;  // ID, address (2), length (2)
  Bytes out;
  for (std::size_t k = 0; k + kEntrySize <= p.params.size(); k += kEntrySize) {
    const auto entry = std::span(p.params).subspan(k, kEntrySize);
    if (EmulatedServo* s = servo(entry[0]); s && s->get(xm430::kStatusReturnLevel) > 0) {
      const Bytes r = read_reply(*s, static_cast<std::uint16_t>(protocol2::read_le(entry.subspan(1), 2)),
                                 static_cast<std::uint16_t>(protocol2::read_le(entry.subspan(3), 2)));
      out.insert(out.end(), r.begin(), r.end());
    }
  }
  return out;
}

void BusEmulator::handle_sync_write(const protocol2::Packet& p) {
  if (p.params.size() < 4) return;
  const auto address = static_cast<std::uint16_t>(protocol2::read_le(p.params, 2));
  const std::size_t length = protocol2::read_le(std::span(p.params).subspan(2), 2);
  for (std::size_t k = 4; k + 1 + length <= p.params.size(); k += 1 + length) {
    if (EmulatedServo* s = servo(p.params[k])) {
      (void)write_data(*s, address, std::span(p.params).subspan(k + 1, length));
    }
  }
  if (on_sync_write_) on_sync_write_();
}

Bytes BusEmulator::handle(const protocol2::Packet& p) {
  if (record_) {
    const bool addressed = p.params.size() >= 2 && p.instruction != static_cast<std::uint8_t>(Instruction::BulkRead);
    journal_.push_back({p.id, p.instruction,
                        addressed ? static_cast<std::uint16_t>(protocol2::read_le(p.params, 2)) : std::uint16_t{0}});
  }
  const auto instruction = static_cast<Instruction>(p.instruction);
  if (p.id == protocol2::kBroadcastId) {
    if (instruction == Instruction::SyncRead) return handle_sync_read(p);
    if (instruction == Instruction::BulkRead) return handle_bulk_read(p);
    if (instruction == Instruction::SyncWrite) handle_sync_write(p);
    return {};  // broadcast writes get no reply
  }
  EmulatedServo* s = servo(p.id);
  if (!s) return {};
  switch (instruction) {
    case Instruction::Ping: {
      Bytes params;
      protocol2::append_u16(params, static_cast<std::uint16_t>(s->get(xm430::kModelNumber)));
      params.push_back(static_cast<std::uint8_t>(s->get(xm430::kFirmwareVersion)));
      return reply(*s, 0, params);
    }
    case Instruction::Read: {
      if (s->get(xm430::kStatusReturnLevel) == 0) return {};  // PING only
      if (p.params.size() != 4) return reply(*s, static_cast<std::uint8_t>(StatusError::DataLengthError), {});
      return read_reply(*s, static_cast<std::uint16_t>(protocol2::read_le(p.params, 2)),
                        static_cast<std::uint16_t>(protocol2::read_le(std::span(p.params).subspan(2), 2)));
    }
    case Instruction::Write: {
      if (p.params.size() < 3) return reply(*s, static_cast<std::uint8_t>(StatusError::DataLengthError), {});
      const auto address = static_cast<std::uint16_t>(protocol2::read_le(p.params, 2));
      const std::uint8_t error = write_data(*s, address, std::span(p.params).subspan(2));
      // Below level 2 a WRITE is done but not answered.
      return s->get(xm430::kStatusReturnLevel) >= xm430::kStatusReturnAll ? reply(*s, error, {}) : Bytes{};
    }
    case Instruction::Reboot: {
      Bytes r = reply(*s, 0, {});
      s->set(xm430::kHardwareErrorStatus, 0);
      s->set(xm430::kTorqueEnable, 0);
      return r;
    }
    default:
      return reply(*s, static_cast<std::uint8_t>(StatusError::InstructionError), {});
  }
}

void add_robot_servos(BusEmulator& bus, const RobotDescription& robot) {
  auto middle = [](const ServoJoint& j) { return servo_angle_rad(j, 0.5 * (j.min_rad + j.max_rad)); };
  for (std::size_t k = 0; k < robot.leg_joint_count(); ++k) {
    const ServoJoint& j = robot.leg_servos[k];
    bus.add_servo(static_cast<std::uint8_t>(j.id), middle(j));
  }
  for (const HeldJoint& b : robot.body) bus.add_servo(static_cast<std::uint8_t>(b.servo.id), middle(b.servo));
}

void EmulatorLink::write(std::span<const std::uint8_t> bytes) {
  parser_.feed(bytes);
  while (auto packet = parser_.next()) {
    const Bytes out = emulator_.handle(*packet);
    if (wire_baud_ > 0) clock_.advance(transaction_wire_time_s(emulator_, *packet, out.size(), wire_baud_));
    pending_.insert(pending_.end(), out.begin(), out.end());
  }
}

std::size_t EmulatorLink::read(std::span<std::uint8_t> out, std::chrono::microseconds timeout) {
  if (pending_.empty()) {
    // Nothing will arrive later: the whole timeout passes.
    clock_.advance(static_cast<double>(timeout.count()) / kMicrosPerSecond);
    return 0;
  }
  const std::size_t n = std::min(out.size(), pending_.size());
  std::copy_n(pending_.begin(), n, out.begin());
  pending_.erase(pending_.begin(), pending_.begin() + static_cast<std::ptrdiff_t>(n));
  return n;
}

PtyBusEmulator::PtyBusEmulator(long wire_baud) : wire_baud_(wire_baud) {
  master_fd_ = posix_openpt(O_RDWR | O_NOCTTY | O_CLOEXEC);
  if (master_fd_ < 0 || grantpt(master_fd_) != 0 || unlockpt(master_fd_) != 0) {
    throw std::runtime_error("bus emulator: cannot create a pseudo-terminal");
  }
  device_ = ptsname(master_fd_);
  // Hold the slave open and raw, so that the line discipline never echoes
  // and the master stays valid while clients open and close the device.
  slave_fd_ = ::open(device_.c_str(), O_RDWR | O_NOCTTY | O_CLOEXEC);
  termios tio{};
  if (slave_fd_ < 0 || tcgetattr(slave_fd_, &tio) != 0) {
    throw std::runtime_error("bus emulator: cannot open " + device_);
  }
  cfmakeraw(&tio);
  tcsetattr(slave_fd_, TCSANOW, &tio);
  thread_ = std::thread([this] { serve(); });
}

PtyBusEmulator::~PtyBusEmulator() {
  running_ = false;
  if (thread_.joinable()) thread_.join();
  if (slave_fd_ >= 0) ::close(slave_fd_);
  if (master_fd_ >= 0) ::close(master_fd_);
}

void PtyBusEmulator::serve() {
  protocol2::PacketParser parser(false);
  std::array<std::uint8_t, 512> buffer{};
  while (running_) {
    if (!wait_readable(master_fd_, std::chrono::milliseconds(kPollIntervalMs))) continue;
    const ssize_t n = ::read(master_fd_, buffer.data(), buffer.size());
    if (n <= 0) continue;
    parser.feed(std::span(buffer).first(static_cast<std::size_t>(n)));
    while (auto packet = parser.next()) {
      Bytes out;
      double wire_s = 0.0;
      {
        std::lock_guard<std::mutex> lock(mutex_);
        try {
          out = emulator_.handle(*packet);
        } catch (const std::exception& e) {
          failure_ = e.what();  // told by failure(); nothing more is answered
          running_ = false;
          return;
        }
        if (wire_baud_ > 0) wire_s = transaction_wire_time_s(emulator_, *packet, out.size(), wire_baud_);
      }
      if (wire_baud_ > 0) sleep_us(kMicrosPerSecond * wire_s);
      std::size_t done = 0;
      while (done < out.size() && running_) {
        const ssize_t w = ::write(master_fd_, out.data() + done, out.size() - done);
        if (w > 0) done += static_cast<std::size_t>(w);
      }
    }
  }
}

}  // namespace scarab::hw
