// Protocol 2.0 packets against byte sequences worked out from the ROBOTIS
// e-Manual's protocol page (its examples for ID 1 / ID 2, CRC-16 0x8005).
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <sstream>

#include "hw/control_table.hpp"
#include "hw/protocol2.hpp"

namespace scarab::hw::protocol2 {
namespace {

Bytes hex(const std::string& text) {
  Bytes out;
  std::istringstream in(text);
  std::string byte;
  while (in >> byte) out.push_back(static_cast<std::uint8_t>(std::stoul(byte, nullptr, 16)));
  return out;
}

TEST(Protocol2, CrcOfTheManualsPing) {
  // PING to ID 1: FF FF FD 00 01 03 00 01, CRC 0x4E19 sent low byte first.
  EXPECT_EQ(crc16(hex("FF FF FD 00 01 03 00 01")), 0x4E19);
  // The empty message and the running form.
  EXPECT_EQ(crc16({}), 0);
  const Bytes a = hex("FF FF FD 00"), b = hex("01 03 00 01");
  EXPECT_EQ(crc16(b, crc16(a)), 0x4E19);
}

TEST(Protocol2, PingReadWriteRebootPackets) {
  EXPECT_EQ(ping(1), hex("FF FF FD 00 01 03 00 01 19 4E"));
  // READ ID 1, Present Position (132 = 0x84), 4 bytes.
  EXPECT_EQ(read(1, xm430::kPresentPosition.address, 4), hex("FF FF FD 00 01 07 00 02 84 00 04 00 1D 15"));
  // WRITE ID 1, Goal Position (116 = 0x74) = 512.
  Bytes value;
  append_u32(value, 512);
  EXPECT_EQ(write(1, xm430::kGoalPosition.address, value),
            hex("FF FF FD 00 01 09 00 03 74 00 00 02 00 00 CA 89"));
  EXPECT_EQ(reboot(1), hex("FF FF FD 00 01 03 00 08 2F 4E"));
}

TEST(Protocol2, SyncAndBulkPackets) {
  const std::uint8_t ids[] = {1, 2};
  EXPECT_EQ(sync_read(132, 4, ids), hex("FF FF FD 00 FE 09 00 82 84 00 04 00 01 02 CE FA"));
  // SYNC_WRITE Goal Position: ID 1 = 150 (0x96), ID 2 = 170 (0xAA).
  std::vector<ServoData> entries(2);
  entries[0].id = 1;
  append_u32(entries[0].data, 150);
  entries[1].id = 2;
  append_u32(entries[1].data, 170);
  EXPECT_EQ(sync_write(116, 4, entries),
            hex("FF FF FD 00 FE 11 00 83 74 00 04 00 01 96 00 00 00 02 AA 00 00 00 82 87"));
  entries[1].data.pop_back();
  EXPECT_THROW(sync_write(116, 4, entries), std::invalid_argument);
  // BULK_READ: ID 1 Present Input Voltage (144, 2 bytes), ID 2 Present Temperature (146, 1 byte).
  const BulkReadEntry bulk[] = {{1, 144, 2}, {2, 146, 1}};
  EXPECT_EQ(bulk_read(bulk), hex("FF FF FD 00 FE 0D 00 92 01 90 00 02 00 02 92 00 01 00 1A 05"));
}

TEST(Protocol2, TheBuildersSyncWriteIsTheSyncWriteOfServoData) {
  // Values whose bytes hold the header pattern FF FF FD: stuffed alike.
  const std::vector<std::uint8_t> ids = {1, 2, 0xFD};
  const std::vector<std::uint32_t> values = {0x00FDFFFFu, 2048u, 0xFFFFFFFFu};
  std::vector<ServoData> entries;
  for (std::size_t k = 0; k < ids.size(); ++k) {
    Bytes data;
    append_u32(data, values[k]);
    entries.push_back({ids[k], data});
  }
  PacketBuilder builder;
  EXPECT_EQ(builder.sync_write(116, 4, ids, values), sync_write(116, 4, entries));
  EXPECT_EQ(builder.sync_read(132, 4, ids), sync_read(132, 4, ids));
  // Built again into the same buffers: the same bytes.
  builder.sync_read(132, 4, std::vector<std::uint8_t>{7});
  EXPECT_EQ(builder.sync_write(116, 4, ids, values), sync_write(116, 4, entries));
  EXPECT_THROW(builder.sync_write(116, 4, ids, std::vector<std::uint32_t>{1}), std::invalid_argument);
  // The parser's reused packet holds each packet whole.
  PacketParser parser(false);
  Packet packet;
  parser.feed(sync_write(116, 4, entries));
  parser.feed(ping(3));
  ASSERT_TRUE(parser.next(packet));
  EXPECT_EQ(packet.params.size(), 4u + 3u * 5u);
  ASSERT_TRUE(parser.next(packet));
  EXPECT_EQ(packet.id, 3);
  EXPECT_TRUE(packet.params.empty());
  EXPECT_FALSE(parser.next(packet));
}

TEST(Protocol2, StatusPacketsOfTheManual) {
  // Ping reply of ID 1: model 0x0406, firmware 0x26.
  const Bytes ping_reply = hex("FF FF FD 00 01 07 00 55 00 06 04 26 65 5D");
  EXPECT_EQ(status_packet(1, 0, hex("06 04 26")), ping_reply);
  const auto parsed = parse_one(ping_reply, true);
  ASSERT_TRUE(parsed);
  EXPECT_EQ(parsed->id, 1);
  EXPECT_EQ(parsed->error, 0);
  EXPECT_EQ(read_le(parsed->params, 2), 0x0406u);
  // Read reply: Present Position 166 (0xA6).
  const auto position = parse_one(hex("FF FF FD 00 01 08 00 55 00 A6 00 00 00 8C C0"), true);
  ASSERT_TRUE(position);
  EXPECT_EQ(read_le(position->params, 4), 166u);
  // The empty reply of a WRITE.
  EXPECT_EQ(status_packet(1, 0), hex("FF FF FD 00 01 04 00 55 00 A1 0C"));
}

TEST(Protocol2, ByteStuffing) {
  EXPECT_EQ(stuff(hex("FF FF FD")), hex("FF FF FD FD"));
  EXPECT_EQ(stuff(hex("01 FF FF FD 02 FF FF FD")), hex("01 FF FF FD FD 02 FF FF FD FD"));
  EXPECT_EQ(stuff(hex("FF FD FF FF")), hex("FF FD FF FF"));
  EXPECT_EQ(unstuff(hex("FF FF FD FD")), hex("FF FF FD"));
  EXPECT_EQ(unstuff(stuff(hex("FF FF FD FD FF FF FD"))), hex("FF FF FD FD FF FF FD"));
  // A write whose data contains the header pattern: LEN counts the stuffed
  // bytes, the CRC covers them, and parsing gives the data back.
  const Bytes data = hex("FF FF FD 00");
  const Bytes packet = write(7, 116, data);
  EXPECT_EQ(read_le(std::span(packet).subspan(5, 2), 2), 1u + 2u + 5u + 2u);
  const auto parsed = parse_one(packet, false);
  ASSERT_TRUE(parsed);
  EXPECT_EQ(parsed->instruction, static_cast<std::uint8_t>(Instruction::Write));
  EXPECT_EQ(Bytes(parsed->params.begin() + 2, parsed->params.end()), data);
}

TEST(Protocol2, RejectsCorruptedPackets) {
  Bytes packet = hex("FF FF FD 00 01 08 00 55 00 A6 00 00 00 8C C0");
  EXPECT_TRUE(parse_one(packet, true));
  EXPECT_FALSE(parse_one(packet, false));  // a status packet is not an instruction
  for (std::size_t k = 0; k < packet.size(); ++k) {
    Bytes bad = packet;
    bad[k] ^= 0x01;
    EXPECT_FALSE(parse_one(bad, true)) << "byte " << k;
  }
  EXPECT_FALSE(parse_one(std::span(packet).first(packet.size() - 1), true));
}

TEST(Protocol2, ParserResynchronisesAndCounts) {
  PacketParser parser(true);
  const Bytes good = status_packet(3, 0, hex("11 22"));
  Bytes bad = status_packet(4, 0, hex("33"));
  bad.back() ^= 0xFF;
  Bytes stream = hex("00 13 FF");
  stream.insert(stream.end(), bad.begin(), bad.end());
  stream.insert(stream.end(), good.begin(), good.end());
  // Feed one byte at a time, as a serial port may deliver them.
  std::vector<Packet> packets;
  for (std::uint8_t byte : stream) {
    parser.feed(std::span(&byte, 1));
    while (auto p = parser.next()) packets.push_back(*p);
  }
  ASSERT_EQ(packets.size(), 1u);
  EXPECT_EQ(packets[0].id, 3);
  EXPECT_EQ(packets[0].params, hex("11 22"));
  EXPECT_EQ(parser.crc_errors(), 1);
  EXPECT_EQ(parser.buffered(), 0u);
  // Discarded: the 3 bytes before the first header and the whole bad packet
  // (7 + LEN 5 = 12 bytes: its first byte for the CRC, the rest while
  // looking for the next header).
  ASSERT_EQ(bad.size(), 12u);
  EXPECT_EQ(parser.discarded_bytes(), 3 + 12);
}

TEST(Protocol2, ParserSkipsAValidPacketOfTheOtherKind) {
  // A half-duplex adapter echoes our own instruction before the reply: the
  // status parser skips the whole valid instruction and counts its bytes.
  const Bytes echo = ping(5);  // 10 bytes
  const Bytes reply = status_packet(5, 0, hex("CC 03 2E"));
  Bytes stream = echo;
  stream.insert(stream.end(), reply.begin(), reply.end());
  PacketParser status(true);
  status.feed(stream);
  const auto got = status.next();
  ASSERT_TRUE(got);
  EXPECT_EQ(got->instruction, 0x55);
  EXPECT_EQ(got->params, hex("CC 03 2E"));
  EXPECT_EQ(status.discarded_bytes(), 10);
  EXPECT_EQ(status.crc_errors(), 0);
  EXPECT_EQ(status.length_errors(), 0);
  EXPECT_FALSE(status.next());
  // And the other way: the emulator's instruction parser skips a reply.
  PacketParser instructions(false);
  Bytes back = reply;
  back.insert(back.end(), echo.begin(), echo.end());
  instructions.feed(back);
  const auto inst = instructions.next();
  ASSERT_TRUE(inst);
  EXPECT_EQ(inst->instruction, static_cast<std::uint8_t>(Instruction::Ping));
  EXPECT_EQ(instructions.discarded_bytes(), static_cast<long>(reply.size()));
}

TEST(Protocol2, ParserRejectsALengthBelowTheMinimum) {
  // The shortest packet is an instruction without parameters: LEN 3
  // (instruction, CRC). LEN 2 is a length error for either parser, which
  // then resynchronises one byte on and finds the valid reply after it.
  for (bool status_packets : {true, false}) {
    PacketParser parser(status_packets);
    Bytes stream = hex("FF FF FD 00 01 02 00 01 19");
    const Bytes good = status_packets ? status_packet(1, 0) : ping(1);
    stream.insert(stream.end(), good.begin(), good.end());
    parser.feed(stream);
    const auto got = parser.next();
    ASSERT_TRUE(got) << status_packets;
    EXPECT_EQ(got->id, 1);
    EXPECT_EQ(parser.length_errors(), 1);
    EXPECT_EQ(parser.discarded_bytes(), 9);
    EXPECT_EQ(parser.crc_errors(), 0);
  }
  EXPECT_FALSE(parse_one(hex("FF FF FD 00 01 02 00 01 19"), false));
  // A status packet needs LEN 4 (instruction, error, CRC): one of LEN 3
  // with a valid CRC is dropped whole as a length error, not read past.
  Bytes short_status = hex("FF FF FD 00 01 03 00 55");
  append_u16(short_status, crc16(short_status));
  PacketParser parser(true);
  parser.feed(short_status);
  EXPECT_FALSE(parser.next());
  EXPECT_EQ(parser.length_errors(), 1);
  EXPECT_EQ(parser.discarded_bytes(), 10);
  EXPECT_EQ(parser.buffered(), 0u);
  EXPECT_FALSE(parse_one(short_status, true));
  EXPECT_FALSE(parse_one(short_status, false));
  EXPECT_TRUE(parse_one(ping(1), false));
}

TEST(Protocol2, ParserDropsImpossibleLengths) {
  PacketParser parser(true);
  parser.feed(hex("FF FF FD 00 01 FF FF"));  // LEN 65535
  EXPECT_FALSE(parser.next());
  EXPECT_EQ(parser.length_errors(), 1);
  const Bytes good = status_packet(1, 0);
  parser.feed(good);
  EXPECT_TRUE(parser.next());
}

TEST(Protocol2, StatusErrorText) {
  // The e-Manual's error numbers 0x01-0x07, and bit 7 the alert.
  const char* expected[] = {"no error",         "result fail",       "instruction error", "CRC error",
                            "data range error", "data length error", "data limit error",  "access error"};
  for (std::uint8_t code = 0; code < 8; ++code) EXPECT_EQ(describe_status_error(code), expected[code]);
  EXPECT_EQ(describe_status_error(0x83), "CRC error, hardware alert");
  EXPECT_EQ(describe_status_error(0x80), "no error, hardware alert");
  EXPECT_EQ(describe_status_error(0x09), "unknown error 9");
  EXPECT_EQ(describe_status_error(0xFF), "unknown error 127, hardware alert");
}

TEST(Protocol2, StuffingOfOverlappingPatternsAndUnstuffingWithoutTheExtraByte) {
  // FF FF FF FD: the pattern FF FF FD ends at the last byte, once.
  EXPECT_EQ(stuff(hex("FF FF FF FD")), hex("FF FF FF FD FD"));
  EXPECT_EQ(stuff(hex("FF FF FF FF FD 00")), hex("FF FF FF FF FD FD 00"));
  // FF FF FD FF FF FD: two patterns, each stuffed.
  EXPECT_EQ(stuff(hex("FF FF FD FF FF FD")), hex("FF FF FD FD FF FF FD FD"));
  // FF FF FD FD: the stuffed FD does not start a new pattern.
  EXPECT_EQ(stuff(hex("FF FF FD FD")), hex("FF FF FD FD FD"));
  for (const char* text : {"FF FF FF FD", "FF FF FF FF FD 00", "FF FF FD FF FF FD", "FF FF FD FD"}) {
    EXPECT_EQ(unstuff(stuff(hex(text))), hex(text)) << text;
  }
  // A pattern with no FD after it (not stuffed, or the body ends there) is
  // left as it is: only an FD after FF FF FD is removed.
  EXPECT_EQ(unstuff(hex("FF FF FD 01")), hex("FF FF FD 01"));
  EXPECT_EQ(unstuff(hex("01 FF FF FD")), hex("01 FF FF FD"));
  EXPECT_EQ(unstuff(hex("FF FF FD FD FD")), hex("FF FF FD FD"));
}

TEST(Protocol2, ReadLeTakesOneTwoOrFourBytesAndThrowsOtherwise) {
  EXPECT_EQ(read_le(hex("34 12 00 80"), 1), 0x34u);
  EXPECT_EQ(read_le(hex("34 12 00 80"), 2), 0x1234u);
  EXPECT_EQ(read_le(hex("34 12 00 80"), 4), 0x80001234u);
  EXPECT_EQ(read_le(hex("34"), 0), 0u);
  EXPECT_THROW(read_le(hex("34 12 00 80 01"), 5), std::out_of_range);
  EXPECT_THROW(read_le(hex("34 12 00"), 4), std::out_of_range);
  EXPECT_THROW(read_le({}, 1), std::out_of_range);
}

// Seeded random bytes (the fuzz test that runs in CTest; fuzz/ has the
// libFuzzer target): no crash, and whatever the parser accepts has a valid
// CRC and re-encodes to exactly the bytes it came from.
TEST(Protocol2, RandomBytesNeverCrashAndEveryAcceptedPacketIsValid) {
  std::mt19937 rng(20261213);
  std::uniform_int_distribution<int> byte(0, 255), length(0, 80);
  long accepted = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    Bytes bytes(static_cast<std::size_t>(length(rng)));
    for (auto& b : bytes) b = static_cast<std::uint8_t>(byte(rng));
    // Half the inputs start as a real packet with some bytes changed.
    if (trial % 2 == 0) {
      Bytes real = status_packet(static_cast<std::uint8_t>(byte(rng) % 253), 0, bytes);
      if (!real.empty()) real[static_cast<std::size_t>(byte(rng)) % real.size()] ^= static_cast<std::uint8_t>(trial % 3);
      bytes = real;
    }
    PacketParser parser(true);
    parser.feed(bytes);
    while (auto p = parser.next()) {
      ++accepted;
      // The packet re-encoded (header, LEN, stuffing, CRC) stands in the
      // input as it is: the parser took bytes with a valid CRC, whole.
      const Bytes again = status_packet(p->id, p->error, p->params);
      EXPECT_NE(std::search(bytes.begin(), bytes.end(), again.begin(), again.end()), bytes.end());
    }
    if (auto one = parse_one(bytes, true)) {
      EXPECT_EQ(status_packet(one->id, one->error, one->params), bytes);
    }
  }
  EXPECT_GT(accepted, 1000);  // the unchanged real packets got through
}

}  // namespace
}  // namespace scarab::hw::protocol2
