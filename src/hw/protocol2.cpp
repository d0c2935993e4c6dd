#include "hw/protocol2.hpp"

#include <algorithm>
#include <array>
#include <stdexcept>

namespace scarab::hw::protocol2 {
namespace {

constexpr std::array<std::uint8_t, kHeaderSize> kHeader = {0xFF, 0xFF, 0xFD, 0x00};
constexpr std::uint16_t kCrcPolynomial = 0x8005;
constexpr std::uint8_t kStuffByte = 0xFD;
/// LEN's smallest values: instruction + CRC, or instruction + error + CRC.
constexpr std::size_t kMinInstructionLength = 1 + kCrcSize;
constexpr std::size_t kMinStatusLength = 2 + kCrcSize;

std::array<std::uint16_t, 256> make_crc_table() {
  std::array<std::uint16_t, 256> table{};
  for (std::size_t byte = 0; byte < table.size(); ++byte) {
    auto crc = static_cast<std::uint16_t>(byte << 8);
    for (int bit = 0; bit < 8; ++bit) {
      crc = (crc & 0x8000) ? static_cast<std::uint16_t>((crc << 1) ^ kCrcPolynomial)
                           : static_cast<std::uint16_t>(crc << 1);
    }
    table[byte] = crc;
  }
  return table;
}

bool pattern_ends_at(std::span<const std::uint8_t> bytes, std::size_t last) {
  return last >= 2 && bytes[last - 2] == 0xFF && bytes[last - 1] == 0xFF && bytes[last] == 0xFD;
}

/// Header + ID + LEN + stuffed body + CRC.
/// Appends `body` with the stuffing rule applied (an FD after every FF FF FD).
void stuff_into(Bytes& out, std::span<const std::uint8_t> body);

/// The whole packet into `packet` (its capacity kept): header, ID, LEN, the
/// stuffed body, CRC.
void frame_into(Bytes& packet, std::uint8_t id, std::span<const std::uint8_t> unstuffed_body) {
  packet.assign(kHeader.begin(), kHeader.end());
  packet.push_back(id);
  append_u16(packet, 0);  // LEN, known once the body is stuffed
  stuff_into(packet, unstuffed_body);
  const auto length = static_cast<std::uint16_t>(packet.size() - kPrefixSize + kCrcSize);
  packet[5] = static_cast<std::uint8_t>(length & 0xFF);
  packet[6] = static_cast<std::uint8_t>(length >> 8);
  append_u16(packet, crc16(packet));
}

Bytes frame(std::uint8_t id, std::span<const std::uint8_t> unstuffed_body) {
  Bytes packet;
  frame_into(packet, id, unstuffed_body);
  return packet;
}

bool crc_matches(std::span<const std::uint8_t> frame) {
  const std::size_t crc_at = frame.size() - kCrcSize;
  return crc16(frame.first(crc_at)) == read_le(frame.subspan(crc_at), 2);
}

/// A whole frame (LEN at least kMinInstructionLength) whose instruction
/// byte says status but whose LEN has no room for the error byte.
bool is_short_status(std::span<const std::uint8_t> frame) {
  return frame[kPrefixSize] == static_cast<std::uint8_t>(Instruction::Status) &&
         frame.size() < kPrefixSize + kMinStatusLength;
}

/// The packet of a whole frame whose header, length and CRC are already
/// checked and which is not a short status; nullopt if it is of the other
/// kind (status / instruction).
/// Unstuffs `body` into `out` (its capacity kept).
void unstuff_into(Bytes& out, std::span<const std::uint8_t> body);

/// Decodes a whole frame into `packet` (its parameters' capacity kept);
/// false for a packet of the other kind.
bool decode_frame_into(std::span<const std::uint8_t> frame, bool status_packet, Packet& packet) {
  const std::size_t crc_at = frame.size() - kCrcSize;
  Bytes& body = packet.params;  // the body first; its instruction and error bytes then dropped
  unstuff_into(body, frame.subspan(kPrefixSize, crc_at - kPrefixSize));
  packet.id = frame[4];
  packet.instruction = body[0];
  packet.error = 0;
  const bool is_status = packet.instruction == static_cast<std::uint8_t>(Instruction::Status);
  if (status_packet != is_status) return false;
  std::size_t params_at = 1;
  if (is_status) {
    packet.error = body[1];
    params_at = 2;
  }
  body.erase(body.begin(), body.begin() + static_cast<std::ptrdiff_t>(params_at));
  return true;
}

std::optional<Packet> decode_frame(std::span<const std::uint8_t> frame, bool status_packet) {
  Packet packet;
  if (!decode_frame_into(frame, status_packet, packet)) return std::nullopt;
  return packet;
}

}  // namespace

std::string describe_status_error(std::uint8_t error_byte) {
  static constexpr std::array<const char*, 8> kNames = {
      "no error",          "result fail",       "instruction error", "CRC error",
      "data range error",  "data length error", "data limit error",  "access error"};
  const std::uint8_t code = error_byte & static_cast<std::uint8_t>(~kAlertBit);
  std::string text = code < kNames.size() ? kNames[code] : "unknown error " + std::to_string(code);
  if (error_byte & kAlertBit) text += ", hardware alert";
  return text;
}

std::uint16_t crc16(std::span<const std::uint8_t> bytes, std::uint16_t crc) {
  static const std::array<std::uint16_t, 256> kTable = make_crc_table();
  for (std::uint8_t byte : bytes) {
    const auto slot = static_cast<std::uint8_t>((crc >> 8) ^ byte);
    crc = static_cast<std::uint16_t>((crc << 8) ^ kTable[slot]);
  }
  return crc;
}

namespace {

void stuff_into(Bytes& out, std::span<const std::uint8_t> body) {
  for (std::size_t k = 0; k < body.size(); ++k) {
    out.push_back(body[k]);
    if (pattern_ends_at(body, k)) out.push_back(kStuffByte);
  }
}

void unstuff_into(Bytes& out, std::span<const std::uint8_t> body) {
  out.clear();
  for (std::size_t k = 0; k < body.size(); ++k) {
    out.push_back(body[k]);
    if (pattern_ends_at(body, k) && k + 1 < body.size() && body[k + 1] == kStuffByte) ++k;
  }
}

}  // namespace

Bytes stuff(std::span<const std::uint8_t> body) {
  Bytes out;
  out.reserve(body.size() + body.size() / 3);
  stuff_into(out, body);
  return out;
}

Bytes unstuff(std::span<const std::uint8_t> body) {
  Bytes out;
  out.reserve(body.size());
  unstuff_into(out, body);
  return out;
}

void append_u16(Bytes& out, std::uint16_t value) {
  out.push_back(static_cast<std::uint8_t>(value & 0xFF));
  out.push_back(static_cast<std::uint8_t>(value >> 8));
}

void append_u32(Bytes& out, std::uint32_t value) {
  for (int shift = 0; shift < 32; shift += 8) out.push_back(static_cast<std::uint8_t>(value >> shift));
}

std::uint32_t read_le(std::span<const std::uint8_t> bytes, std::size_t size) {
  if (size > 4 || bytes.size() < size) throw std::out_of_range("read_le: not enough bytes");
  std::uint32_t value = 0;
  for (std::size_t k = 0; k < size; ++k) value |= static_cast<std::uint32_t>(bytes[k]) << (8 * k);
  return value;
}

Bytes instruction_packet(std::uint8_t id, Instruction instruction,
                         std::span<const std::uint8_t> params) {
  Bytes body;
  body.reserve(params.size() + 1);
  body.push_back(static_cast<std::uint8_t>(instruction));
  body.insert(body.end(), params.begin(), params.end());
  return frame(id, body);
}

Bytes status_packet(std::uint8_t id, std::uint8_t error, std::span<const std::uint8_t> params) {
  Bytes body;
  body.reserve(params.size() + 2);
  body.push_back(static_cast<std::uint8_t>(Instruction::Status));
  body.push_back(error);
  body.insert(body.end(), params.begin(), params.end());
  return frame(id, body);
}

Bytes ping(std::uint8_t id) { return instruction_packet(id, Instruction::Ping); }

Bytes read(std::uint8_t id, std::uint16_t address, std::uint16_t length) {
  Bytes params;
  append_u16(params, address);
  append_u16(params, length);
  return instruction_packet(id, Instruction::Read, params);
}

Bytes write(std::uint8_t id, std::uint16_t address, std::span<const std::uint8_t> data) {
  Bytes params;
  append_u16(params, address);
  params.insert(params.end(), data.begin(), data.end());
  return instruction_packet(id, Instruction::Write, params);
}

Bytes reboot(std::uint8_t id) { return instruction_packet(id, Instruction::Reboot); }

Bytes sync_read(std::uint16_t address, std::uint16_t length, std::span<const std::uint8_t> ids) {
  PacketBuilder builder;
  return builder.sync_read(address, length, ids);
}

const Bytes& PacketBuilder::sync_read(std::uint16_t address, std::uint16_t length, std::span<const std::uint8_t> ids) {
  body_.assign(1, static_cast<std::uint8_t>(Instruction::SyncRead));
  append_u16(body_, address);
  append_u16(body_, length);
  body_.insert(body_.end(), ids.begin(), ids.end());
  frame_into(packet_, kBroadcastId, body_);
  return packet_;
}

const Bytes& PacketBuilder::sync_write(std::uint16_t address, std::uint16_t length, std::span<const std::uint8_t> ids,
                                       std::span<const std::uint32_t> values) {
  if (ids.size() != values.size() || length == 0 || length > 4) {
    throw std::invalid_argument("sync_write: " + std::to_string(ids.size()) + " IDs, " + std::to_string(values.size()) +
                                " values of " + std::to_string(length) + " bytes (one value of 1 to 4 bytes per ID)");
  }
  body_.assign(1, static_cast<std::uint8_t>(Instruction::SyncWrite));
  append_u16(body_, address);
  append_u16(body_, length);
  for (std::size_t k = 0; k < ids.size(); ++k) {
    body_.push_back(ids[k]);
    for (std::uint16_t b = 0; b < length; ++b) body_.push_back(static_cast<std::uint8_t>(values[k] >> (8 * b)));
  }
  frame_into(packet_, kBroadcastId, body_);
  return packet_;
}

Bytes sync_write(std::uint16_t address, std::uint16_t length, std::span<const ServoData> entries) {
  Bytes params;
  append_u16(params, address);
  append_u16(params, length);
  for (const ServoData& entry : entries) {
    if (entry.data.size() != length) {
      throw std::invalid_argument("sync_write: servo " + std::to_string(entry.id) + " has " +
                                  std::to_string(entry.data.size()) + " bytes, expected " +
                                  std::to_string(length));
    }
    params.push_back(entry.id);
    params.insert(params.end(), entry.data.begin(), entry.data.end());
  }
  return instruction_packet(kBroadcastId, Instruction::SyncWrite, params);
}

Bytes bulk_read(std::span<const BulkReadEntry> entries) {
  Bytes params;
  for (const BulkReadEntry& entry : entries) {
    params.push_back(entry.id);
    append_u16(params, entry.address);
    append_u16(params, entry.length);
  }
  return instruction_packet(kBroadcastId, Instruction::BulkRead, params);
}

void PacketParser::feed(std::span<const std::uint8_t> bytes) {
  buffer_.insert(buffer_.end(), bytes.begin(), bytes.end());
}

void PacketParser::drop_front(std::size_t count) {
  buffer_.erase(buffer_.begin(), buffer_.begin() + static_cast<std::ptrdiff_t>(count));
}

std::optional<Packet> PacketParser::next() {
  Packet packet;
  if (!next(packet)) return std::nullopt;
  return packet;
}

bool PacketParser::next(Packet& packet) {
  while (true) {
    const auto header = std::search(buffer_.begin(), buffer_.end(), kHeader.begin(), kHeader.end());
    const auto skipped = static_cast<std::size_t>(header - buffer_.begin());
    if (header == buffer_.end()) {
      // Keep up to three bytes: they may be the start of a header.
      const std::size_t keep = std::min<std::size_t>(buffer_.size(), kHeaderSize - 1);
      discarded_bytes_ += static_cast<long>(buffer_.size() - keep);
      drop_front(buffer_.size() - keep);
      return false;
    }
    discarded_bytes_ += static_cast<long>(skipped);
    drop_front(skipped);
    if (buffer_.size() < kPrefixSize) return false;
    // The shortest packet of either kind (an instruction with no
    // parameters): a shorter LEN is impossible on the bus. Packets of the
    // other kind are valid too and are skipped whole below.
    const std::size_t length = read_le(std::span(buffer_).subspan(5, 2), 2);
    if (length < kMinInstructionLength || length > kMaxPacketLength) {
      ++length_errors_;
      ++discarded_bytes_;
      drop_front(1);
      continue;
    }
    const std::size_t total = kPrefixSize + length;
    if (buffer_.size() < total) return false;
    const auto whole = std::span<const std::uint8_t>(buffer_).first(total);
    if (!crc_matches(whole)) {
      ++crc_errors_;
      ++discarded_bytes_;
      drop_front(1);
      continue;
    }
    if (is_short_status(whole)) {  // a status packet without its error byte
      ++length_errors_;
      discarded_bytes_ += static_cast<long>(total);
      drop_front(total);
      continue;
    }
    const bool decoded = decode_frame_into(whole, status_packets_, packet);
    drop_front(total);
    // A valid packet of the other kind (an echo of our own instruction on a
    // half-duplex adapter, or a reply seen by the emulator) is skipped.
    if (!decoded) {
      discarded_bytes_ += static_cast<long>(total);
      continue;
    }
    return true;
  }
}

std::optional<Packet> parse_one(std::span<const std::uint8_t> bytes, bool status_packet) {
  if (bytes.size() < kPrefixSize + kMinInstructionLength) return std::nullopt;
  if (!std::equal(kHeader.begin(), kHeader.end(), bytes.begin())) return std::nullopt;
  const std::size_t length = read_le(bytes.subspan(5, 2), 2);
  if (length < kMinInstructionLength || length > kMaxPacketLength || bytes.size() != kPrefixSize + length) {
    return std::nullopt;
  }
  if (!crc_matches(bytes) || is_short_status(bytes)) return std::nullopt;
  return decode_frame(bytes, status_packet);
}

}  // namespace scarab::hw::protocol2
