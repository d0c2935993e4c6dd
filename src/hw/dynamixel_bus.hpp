#pragma once
// Transactions on a Dynamixel Protocol 2.0 bus: one instruction, then the
// status packets it asks for, each awaited with a timeout. A missing or
// corrupted status packet is counted, logged and the instruction retried
// once; after that the caller gets a HardwareFault (single-servo calls) or
// the servo is missing from the result (SYNC_READ / BULK_READ).
#include <array>
#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "core/clock.hpp"
#include "hw/control_table.hpp"
#include "hw/protocol2.hpp"
#include "hw/serial_port.hpp"

namespace scarab::hw {

struct BusStats {
  long instructions = 0;
  long replies = 0;
  long timeouts = 0;       // a status packet that did not come in time
  long crc_errors = 0;     // status packets dropped for a wrong CRC
  long retries = 0;
  long failures = 0;       // still missing after the retry
  long status_errors = 0;  // replies whose error field was not 0
  long bytes_sent = 0;
  long bytes_received = 0;
};

struct PingInfo {
  std::uint8_t id = 0;
  std::uint16_t model = 0;
  std::uint8_t firmware = 0;
};
/// "XM430-W350" for 1020; "model N" for others.
std::string model_name(std::uint16_t model);

struct BusOptions {
  std::chrono::microseconds reply_timeout{5000};
  int retries = 1;
  /// Receives one line per bus error (which servo, which instruction, why).
  std::function<void(const std::string&)> log;
};

class DynamixelBus {
 public:
  /// Reply deadlines are taken on `clock` (the wall clock on a real bus, a
  /// simulated one against the in-process emulator).
  DynamixelBus(ByteLink& link, BusOptions options, Clock& clock);

  /// Ping without retry (for scans); nullopt if no valid reply.
  std::optional<PingInfo> ping(std::uint8_t id);
  /// One register; HardwareFault if the servo does not answer (after the
  /// retry) or answers with an error.
  std::uint32_t read(std::uint8_t id, const xm430::Entry& entry);
  void write(std::uint8_t id, const xm430::Entry& entry, std::uint32_t value);
  void reboot(std::uint8_t id);
  /// One SYNC_WRITE of the same register on many servos (no replies).
  void sync_write(const xm430::Entry& entry, std::span<const std::pair<std::uint8_t, std::uint32_t>> values);
  /// The same, values[k] to ids[k]: the control loop's, which allocates
  /// nothing once the bus has sent a packet as long.
  void sync_write(const xm430::Entry& entry, std::span<const std::uint8_t> ids, std::span<const std::uint32_t> values);
  /// One SYNC_READ; servos that did not answer after the retry are absent.
  std::map<std::uint8_t, std::uint32_t> sync_read(const xm430::Entry& entry,
                                                  std::span<const std::uint8_t> ids);
  /// The same into values[k] for ids[k] (answered[k] false: no valid reply
  /// after the retry): the control loop's, which allocates nothing once the
  /// bus has read as many servos (only a missing reply's log line does).
  void sync_read_into(const xm430::Entry& entry, std::span<const std::uint8_t> ids, std::span<std::uint32_t> values,
                      std::span<bool> answered);
  /// One BULK_READ; as sync_read, the raw bytes of each entry.
  std::map<std::uint8_t, protocol2::Bytes> bulk_read(std::span<const protocol2::BulkReadEntry> entries);

  const BusStats& stats() const { return stats_; }
  /// True if the servo's last status packet carried the hardware alert bit.
  bool alert(std::uint8_t id) const;

 private:
  ByteLink& link_;
  BusOptions options_;
  Clock& clock_;
  protocol2::PacketParser parser_{true};
  BusStats stats_;
  std::array<bool, 256> alerts_{};  // by ID: the last status packet's alert bit
  // The control loop's buffers (sync_read_into, sync_write): reused.
  protocol2::PacketBuilder builder_;
  protocol2::Packet reply_;
  std::vector<std::uint8_t> pending_, still_missing_;
  std::array<int, 256> slot_{};      // by ID: its index in the read's ids, -1 if none
  std::array<bool, 256> replied_{};  // by ID: a reply (valid or not) came in this attempt

  void send(const protocol2::Bytes& packet);
  /// The next valid status packet (any servo), or nullopt at the deadline.
  std::optional<protocol2::Packet> next_status(double deadline_s);
  /// The same into `packet` (its capacity kept); false at the deadline.
  bool next_status(double deadline_s, protocol2::Packet& packet);
  /// The next status packet from `id`, or nullopt at the deadline.
  std::optional<protocol2::Packet> await(std::uint8_t id, double deadline_s);
  double reply_deadline_s();
  /// The replies of several servos to one SYNC_READ / BULK_READ.
  std::map<std::uint8_t, protocol2::Packet> collect(std::span<const std::uint8_t> ids);
  std::optional<protocol2::Packet> transact(std::uint8_t id, const protocol2::Bytes& packet,
                                            const std::string& what, int attempts);
  /// One SYNC_READ / BULK_READ (the packet from `request` for the servos
  /// still missing) with its retry; the raw bytes of each servo that answered.
  using RequestOf = std::function<protocol2::Bytes(std::span<const protocol2::BulkReadEntry>)>;
  std::map<std::uint8_t, protocol2::Bytes> read_each(std::vector<protocol2::BulkReadEntry> pending,
                                                     const RequestOf& request, const std::string& what);
  void note(const std::string& line);
  void sync_crc_count();
};

}  // namespace scarab::hw
