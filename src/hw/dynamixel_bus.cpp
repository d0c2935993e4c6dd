#include "hw/dynamixel_bus.hpp"

#include <algorithm>
#include <array>
#include <memory>
#include <stdexcept>

namespace scarab::hw {
namespace {

using protocol2::Bytes;

Bytes little_endian(std::uint32_t value, std::size_t size) {
  Bytes out;
  for (std::size_t k = 0; k < size; ++k) out.push_back(static_cast<std::uint8_t>(value >> (8 * k)));
  return out;
}

std::string servo_text(std::uint8_t id) { return "servo " + std::to_string(id); }

}  // namespace

std::string model_name(std::uint16_t model) {
  return model == xm430::kModelXm430W350 ? "XM430-W350" : "model " + std::to_string(model);
}

DynamixelBus::DynamixelBus(ByteLink& link, BusOptions options, Clock& clock)
    : link_(link), options_(std::move(options)), clock_(clock) {}

double DynamixelBus::reply_deadline_s() {
  return clock_.now_s() + std::chrono::duration<double>(options_.reply_timeout).count();
}

void DynamixelBus::note(const std::string& line) {
  if (options_.log) options_.log(line);
}

void DynamixelBus::sync_crc_count() {
  if (parser_.crc_errors() != stats_.crc_errors) {
    note("bus: " + std::to_string(parser_.crc_errors() - stats_.crc_errors) +
         " status packet(s) with a wrong CRC dropped");
    stats_.crc_errors = parser_.crc_errors();
  }
}

void DynamixelBus::send(const Bytes& packet) {
  // A reply that arrived after its deadline must not be taken for the next.
  link_.discard_input();
  parser_.clear();
  link_.write(packet);
  ++stats_.instructions;
  stats_.bytes_sent += static_cast<long>(packet.size());
}

std::optional<protocol2::Packet> DynamixelBus::next_status(double deadline_s) {
  protocol2::Packet packet;
  if (!next_status(deadline_s, packet)) return std::nullopt;
  return packet;
}

bool DynamixelBus::next_status(double deadline_s, protocol2::Packet& packet) {
  std::array<std::uint8_t, 256> buffer{};
  while (true) {
    if (parser_.next(packet)) {
      sync_crc_count();
      ++stats_.replies;
      alerts_[packet.id] = (packet.error & protocol2::kAlertBit) != 0;
      if ((packet.error & static_cast<std::uint8_t>(~protocol2::kAlertBit)) != 0) ++stats_.status_errors;
      return true;
    }
    sync_crc_count();
    const double left_s = deadline_s - clock_.now_s();
    if (left_s <= 0.0) return false;
    // At least 1 us, so that every wait moves the clock on.
    const auto left = std::chrono::ceil<std::chrono::microseconds>(std::chrono::duration<double>(left_s));
    const std::size_t n = link_.read(buffer, left);
    stats_.bytes_received += static_cast<long>(n);
    parser_.feed(std::span(buffer).first(n));
  }
}

std::optional<protocol2::Packet> DynamixelBus::await(std::uint8_t id, double deadline_s) {
  while (auto packet = next_status(deadline_s)) {
    if (packet->id == id) return packet;  // others: late replies, ignored
  }
  return std::nullopt;
}

std::map<std::uint8_t, protocol2::Packet> DynamixelBus::collect(std::span<const std::uint8_t> ids) {
  // Replies come in the order of the request; each may take up to the reply
  // timeout after the previous one, and a missing one does not hide those
  // after it.
  std::map<std::uint8_t, protocol2::Packet> replies;
  double deadline_s = reply_deadline_s();
  while (replies.size() < ids.size()) {
    auto packet = next_status(deadline_s);
    if (!packet) break;
    if (std::find(ids.begin(), ids.end(), packet->id) == ids.end()) continue;
    replies[packet->id] = std::move(*packet);
    deadline_s = reply_deadline_s();
  }
  return replies;
}

std::optional<protocol2::Packet> DynamixelBus::transact(std::uint8_t id, const Bytes& packet,
                                                        const std::string& what, int attempts) {
  for (int attempt = 0; attempt < attempts; ++attempt) {
    if (attempt > 0) ++stats_.retries;
    send(packet);
    if (auto reply = await(id, reply_deadline_s())) return reply;
    ++stats_.timeouts;
    note("bus: " + servo_text(id) + ": no valid reply to " + what +
         (attempt + 1 < attempts ? ", retrying" : ""));
  }
  return std::nullopt;
}

std::optional<PingInfo> DynamixelBus::ping(std::uint8_t id) {
  auto reply = transact(id, protocol2::ping(id), "PING", 1);
  if (!reply || reply->params.size() < 3) return std::nullopt;
  return PingInfo{id, static_cast<std::uint16_t>(protocol2::read_le(reply->params, 2)), reply->params[2]};
}

std::uint32_t DynamixelBus::read(std::uint8_t id, const xm430::Entry& entry) {
  const std::string what = "READ " + std::string(entry.name);
  auto reply = transact(id, protocol2::read(id, entry.address, entry.size), what, 1 + options_.retries);
  if (!reply) {
    ++stats_.failures;
    throw HardwareFault(servo_text(id) + ": no reply to " + what);
  }
  if (reply->error & ~protocol2::kAlertBit) {
    throw HardwareFault(servo_text(id) + ": " + what + ": " + protocol2::describe_status_error(reply->error));
  }
  if (reply->params.size() != entry.size) {
    throw HardwareFault(servo_text(id) + ": " + what + ": reply of " +
                        std::to_string(reply->params.size()) + " bytes");
  }
  return protocol2::read_le(reply->params, entry.size);
}

void DynamixelBus::write(std::uint8_t id, const xm430::Entry& entry, std::uint32_t value) {
  const std::string what = "WRITE " + std::string(entry.name);
  const Bytes data = little_endian(value, entry.size);
  auto reply = transact(id, protocol2::write(id, entry.address, data), what, 1 + options_.retries);
  if (!reply) {
    ++stats_.failures;
    throw HardwareFault(servo_text(id) + ": no reply to " + what);
  }
  if (reply->error & ~protocol2::kAlertBit) {
    throw HardwareFault(servo_text(id) + ": " + what + " = " + std::to_string(value) + ": " +
                        protocol2::describe_status_error(reply->error));
  }
}

void DynamixelBus::reboot(std::uint8_t id) {
  if (!transact(id, protocol2::reboot(id), "REBOOT", 1 + options_.retries)) {
    ++stats_.failures;
    throw HardwareFault(servo_text(id) + ": no reply to REBOOT");
  }
}

void DynamixelBus::sync_write(const xm430::Entry& entry,
                              std::span<const std::pair<std::uint8_t, std::uint32_t>> values) {
  std::vector<std::uint8_t> ids;
  std::vector<std::uint32_t> counts;
  for (const auto& [id, value] : values) {
    ids.push_back(id);
    counts.push_back(value);
  }
  sync_write(entry, ids, counts);
}

void DynamixelBus::sync_write(const xm430::Entry& entry, std::span<const std::uint8_t> ids,
                              std::span<const std::uint32_t> values) {
  send(builder_.sync_write(entry.address, entry.size, ids, values));
}

void DynamixelBus::sync_read_into(const xm430::Entry& entry, std::span<const std::uint8_t> ids,
                                  std::span<std::uint32_t> values, std::span<bool> answered) {
  if (values.size() < ids.size() || answered.size() < ids.size()) {
    throw std::invalid_argument("sync_read_into: room for " + std::to_string(values.size()) + " values, " +
                                std::to_string(ids.size()) + " IDs");
  }
  slot_.fill(-1);
  for (std::size_t k = 0; k < ids.size(); ++k) {
    if (slot_[ids[k]] >= 0) throw std::invalid_argument("sync_read_into: servo " + std::to_string(ids[k]) + " asked twice");
    slot_[ids[k]] = static_cast<int>(k);
    answered[k] = false;
  }
  pending_.assign(ids.begin(), ids.end());
  for (int attempt = 0; attempt <= options_.retries && !pending_.empty(); ++attempt) {
    if (attempt > 0) ++stats_.retries;
    send(builder_.sync_read(entry.address, entry.size, pending_));
    for (std::uint8_t id : pending_) replied_[id] = false;
    // Replies come in the order of the request; each may take up to the
    // reply timeout after the previous one, and a missing one does not
    // hide those after it.
    std::size_t waiting = pending_.size();
    double deadline_s = reply_deadline_s();
    while (waiting > 0 && next_status(deadline_s, reply_)) {
      const int k = slot_[reply_.id];
      if (k < 0 || answered[static_cast<std::size_t>(k)] || replied_[reply_.id]) continue;  // not asked now
      replied_[reply_.id] = true;
      --waiting;
      deadline_s = reply_deadline_s();
      if ((reply_.error & ~protocol2::kAlertBit) == 0 && reply_.params.size() == entry.size) {
        values[static_cast<std::size_t>(k)] = protocol2::read_le(reply_.params, entry.size);
        answered[static_cast<std::size_t>(k)] = true;
      }
    }
    still_missing_.clear();
    for (std::uint8_t id : pending_) {
      if (answered[static_cast<std::size_t>(slot_[id])]) continue;
      if (!replied_[id]) ++stats_.timeouts;
      still_missing_.push_back(id);
      if (options_.log) {
        note("bus: " + servo_text(id) + ": no valid reply to SYNC_READ " + std::string(entry.name) +
             (attempt < options_.retries ? ", retrying" : ""));
      }
    }
    pending_.swap(still_missing_);
  }
  stats_.failures += static_cast<long>(pending_.size());
}

std::map<std::uint8_t, Bytes> DynamixelBus::read_each(std::vector<protocol2::BulkReadEntry> pending,
                                                     const RequestOf& request, const std::string& what) {
  std::map<std::uint8_t, Bytes> values;
  for (int attempt = 0; attempt <= options_.retries && !pending.empty(); ++attempt) {
    if (attempt > 0) ++stats_.retries;
    send(request(pending));
    std::vector<std::uint8_t> ids;
    for (const auto& entry : pending) ids.push_back(entry.id);
    const auto replies = collect(ids);
    std::vector<protocol2::BulkReadEntry> missing;
    for (const auto& entry : pending) {
      auto it = replies.find(entry.id);
      if (it != replies.end() && (it->second.error & ~protocol2::kAlertBit) == 0 &&
          it->second.params.size() == entry.length) {
        values[entry.id] = it->second.params;
        continue;
      }
      if (it == replies.end()) ++stats_.timeouts;
      missing.push_back(entry);
      note("bus: " + servo_text(entry.id) + ": no valid reply to " + what +
           (attempt < options_.retries ? ", retrying" : ""));
    }
    pending = missing;
  }
  stats_.failures += static_cast<long>(pending.size());
  return values;
}

std::map<std::uint8_t, std::uint32_t> DynamixelBus::sync_read(const xm430::Entry& entry,
                                                              std::span<const std::uint8_t> ids) {
  std::vector<std::uint32_t> counts(ids.size());
  std::unique_ptr<bool[]> answered(new bool[ids.size()]);
  sync_read_into(entry, ids, counts, std::span<bool>(answered.get(), ids.size()));
  std::map<std::uint8_t, std::uint32_t> values;
  for (std::size_t k = 0; k < ids.size(); ++k) {
    if (answered[k]) values[ids[k]] = counts[k];
  }
  return values;
}

std::map<std::uint8_t, Bytes> DynamixelBus::bulk_read(std::span<const protocol2::BulkReadEntry> entries) {
  const auto request = [](std::span<const protocol2::BulkReadEntry> pending) { return protocol2::bulk_read(pending); };
  return read_each({entries.begin(), entries.end()}, request, "BULK_READ");
}

bool DynamixelBus::alert(std::uint8_t id) const { return alerts_[id]; }

}  // namespace scarab::hw
