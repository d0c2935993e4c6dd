#pragma once
// Dynamixel Protocol 2.0 packets, as the ROBOTIS e-Manual specifies them
// (emanual.robotis.com/docs/en/dxl/protocol2/). Pure functions on bytes: no
// I/O, so the bus, the emulator and the tests share one implementation.
//
// Instruction packet: FF FF FD 00 | ID | LEN_L LEN_H | INST | PARAM... | CRC_L CRC_H
// Status packet:      FF FF FD 00 | ID | LEN_L LEN_H | 55 | ERR | PARAM... | CRC_L CRC_H
// LEN counts INST (+ ERR), the parameters after byte stuffing, and the CRC.
// CRC-16: polynomial 0x8005, initial value 0, no reflection, over every byte
// from the header to the last parameter (after stuffing). Byte stuffing: in
// the instruction and parameter bytes, every FF FF FD is followed by an
// extra FD, so that a header never appears inside a packet.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace scarab::hw::protocol2 {

using Bytes = std::vector<std::uint8_t>;

inline constexpr std::uint8_t kBroadcastId = 0xFE;
inline constexpr std::uint8_t kMaxServoId = 252;
inline constexpr std::size_t kHeaderSize = 4;       // FF FF FD 00
inline constexpr std::size_t kPrefixSize = 7;       // header, ID, LEN (2)
inline constexpr std::size_t kCrcSize = 2;
/// Upper bound on LEN that scarab accepts from a servo: larger than any reply
/// to the reads we issue, small enough that a corrupted length never makes
/// the parser wait for a megabyte.
inline constexpr std::size_t kMaxPacketLength = 1024;

enum class Instruction : std::uint8_t {
  Ping = 0x01,
  Read = 0x02,
  Write = 0x03,
  Reboot = 0x08,
  Status = 0x55,
  SyncRead = 0x82,
  SyncWrite = 0x83,
  BulkRead = 0x92,
};

/// The status packet's error byte: bit 7 = a hardware alert (read Hardware
/// Error Status, address 70), bits 0-6 a communication error number.
inline constexpr std::uint8_t kAlertBit = 0x80;
enum class StatusError : std::uint8_t {
  None = 0,
  ResultFail = 1,
  InstructionError = 2,
  CrcError = 3,
  DataRangeError = 4,
  DataLengthError = 5,
  DataLimitError = 6,
  AccessError = 7,
};
std::string describe_status_error(std::uint8_t error_byte);

std::uint16_t crc16(std::span<const std::uint8_t> bytes, std::uint16_t crc = 0);

/// Inserts FD after every FF FF FD (the stuffing rule).
Bytes stuff(std::span<const std::uint8_t> body);
/// Removes the FD after every FF FF FD FD... i.e. the inverse of stuff().
Bytes unstuff(std::span<const std::uint8_t> body);

/// One instruction packet for `id` with the given (unstuffed) parameters.
Bytes instruction_packet(std::uint8_t id, Instruction instruction,
                         std::span<const std::uint8_t> params = {});
/// One status packet (what a servo sends; used by the emulator and tests).
Bytes status_packet(std::uint8_t id, std::uint8_t error, std::span<const std::uint8_t> params = {});

// Little-endian helpers (the protocol's byte order).
void append_u16(Bytes& out, std::uint16_t value);
void append_u32(Bytes& out, std::uint32_t value);
/// Value of `size` (1, 2 or 4) little-endian bytes.
std::uint32_t read_le(std::span<const std::uint8_t> bytes, std::size_t size);

// Builders of the instructions scarab uses.
Bytes ping(std::uint8_t id);
Bytes read(std::uint8_t id, std::uint16_t address, std::uint16_t length);
Bytes write(std::uint8_t id, std::uint16_t address, std::span<const std::uint8_t> data);
Bytes reboot(std::uint8_t id);
Bytes sync_read(std::uint16_t address, std::uint16_t length, std::span<const std::uint8_t> ids);
struct ServoData {
  std::uint8_t id;
  Bytes data;  // exactly the sync write's length
};
/// Every entry's data must have `length` bytes (std::invalid_argument if not).
Bytes sync_write(std::uint16_t address, std::uint16_t length, std::span<const ServoData> entries);
struct BulkReadEntry {
  std::uint8_t id;
  std::uint16_t address;
  std::uint16_t length;
};
Bytes bulk_read(std::span<const BulkReadEntry> entries);

/// The control loop's instruction packets, built into buffers it keeps:
/// once they have grown to a packet's size, no call allocates. The packet
/// is valid until the next call.
class PacketBuilder {
 public:
  const Bytes& sync_read(std::uint16_t address, std::uint16_t length, std::span<const std::uint8_t> ids);
  /// values[k] to ids[k], `length` (1 to 4) little-endian bytes each
  /// (std::invalid_argument otherwise).
  const Bytes& sync_write(std::uint16_t address, std::uint16_t length, std::span<const std::uint8_t> ids,
                          std::span<const std::uint32_t> values);

 private:
  Bytes body_, packet_;
};

/// A packet as parsed: the instruction (0x55 for a status packet), the
/// error byte (status packets only) and the unstuffed parameters.
struct Packet {
  std::uint8_t id = 0;
  std::uint8_t instruction = 0;
  std::uint8_t error = 0;
  Bytes params;
};

/// Incremental parser of a byte stream into packets: feed bytes as they
/// arrive; next() returns each complete packet with a valid CRC. Bytes
/// before a header, packets with a bad CRC and impossible lengths are
/// dropped and counted; the parser then resynchronises on the next header.
class PacketParser {
 public:
  explicit PacketParser(bool status_packets) : status_packets_(status_packets) {}
  void feed(std::span<const std::uint8_t> bytes);
  std::optional<Packet> next();
  /// The same into `packet`, whose parameters keep their capacity (no
  /// allocation once it has held a packet as long); false if none is
  /// complete, and then `packet` holds nothing of use (it may have been
  /// overwritten by a skipped packet of the other kind).
  bool next(Packet& packet);
  void clear() { buffer_.clear(); }
  std::size_t buffered() const { return buffer_.size(); }
  long crc_errors() const { return crc_errors_; }
  long length_errors() const { return length_errors_; }
  long discarded_bytes() const { return discarded_bytes_; }

 private:
  bool status_packets_;
  Bytes buffer_;
  long crc_errors_ = 0, length_errors_ = 0, discarded_bytes_ = 0;
  void drop_front(std::size_t count);
};

/// Parses exactly one whole packet (tests and the fuzzer): nullopt if the
/// bytes are not one valid packet.
std::optional<Packet> parse_one(std::span<const std::uint8_t> bytes, bool status_packet);

}  // namespace scarab::hw::protocol2
