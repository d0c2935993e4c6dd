// libFuzzer target (`make fuzz`): arbitrary bytes into the Protocol 2.0
// parser, as status packets (the bus side) and as instruction packets (the
// emulator side, which then executes them). No crash, no read outside a
// buffer (AddressSanitizer), and every accepted packet re-encodes to one
// that parses back to the same content.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <optional>

#include "hw/bus_emulator.hpp"
#include "hw/protocol2.hpp"

namespace p2 = scarab::hw::protocol2;

namespace {

void check_roundtrip(const p2::Packet& packet, bool status) {
  const p2::Bytes again = status ? p2::status_packet(packet.id, packet.error, packet.params)
                                 : p2::instruction_packet(packet.id, static_cast<p2::Instruction>(packet.instruction),
                                                          packet.params);
  const auto parsed = p2::parse_one(again, status);
  if (!parsed || parsed->id != packet.id || parsed->params != packet.params || parsed->error != packet.error) {
    std::abort();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::span<const std::uint8_t> bytes(data, size);
  // The first byte chooses how the stream is cut into reads.
  const std::size_t chunk = size > 0 ? 1 + data[0] % 17 : 1;
  for (bool status : {true, false}) {
    p2::PacketParser parser(status);
    scarab::hw::BusEmulator emulator;
    emulator.add_servo(1);
    emulator.add_servo(2);
    // Half the streams through the reused packet (the bus's next(Packet&)),
    // half through a fresh one each time.
    const bool reuse = size > 1 && (data[1] & 1) != 0;
    p2::Packet reused;
    for (std::size_t at = 0; at < size; at += chunk) {
      parser.feed(bytes.subspan(at, std::min(chunk, size - at)));
      while (true) {
        std::optional<p2::Packet> fresh;
        if (reuse ? !parser.next(reused) : !(fresh = parser.next())) break;
        const p2::Packet& packet = reuse ? reused : *fresh;
        check_roundtrip(packet, status);
        if (!status) (void)emulator.handle(packet);
      }
    }
    if (auto one = p2::parse_one(bytes, status)) check_roundtrip(*one, status);
  }
  return 0;
}
