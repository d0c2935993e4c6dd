#pragma once
// A byte link to the servo bus, and the POSIX serial port that implements it
// (termios raw 8N1, the Dynamixel baud rates, the kernel's low-latency flag
// where the driver has one, e.g. FTDI in a U2D2). Every read has a timeout.
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>

namespace scarab::hw {

/// A fault of the hardware or its link (a device that stops answering, a
/// servo error): the robot is made safe and the program exits 3.
class HardwareFault : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A configuration the hardware cannot be used with (no such port, a baud
/// rate the servos do not offer): exit 2 before anything moves.
class HardwareConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class ByteLink {
 public:
  virtual ~ByteLink() = default;
  /// Writes all bytes (HardwareFault if the device is gone).
  virtual void write(std::span<const std::uint8_t> bytes) = 0;
  /// Reads what has arrived, waiting at most `timeout` for the first byte;
  /// returns the count read, 0 on timeout.
  virtual std::size_t read(std::span<std::uint8_t> out, std::chrono::microseconds timeout) = 0;
  /// Drops bytes received and not yet read (stale replies).
  virtual void discard_input() = 0;
};

/// Baud rates the port accepts (the standard termios rates up to 4 Mbaud).
bool supported_baud(long baud);

class SerialPort final : public ByteLink {
 public:
  /// Opens `device` raw at `baud`; HardwareConfigError naming the device
  /// and the allowed rates if it cannot.
  SerialPort(const std::string& device, long baud);
  ~SerialPort() override;
  SerialPort(const SerialPort&) = delete;
  SerialPort& operator=(const SerialPort&) = delete;

  void write(std::span<const std::uint8_t> bytes) override;
  std::size_t read(std::span<std::uint8_t> out, std::chrono::microseconds timeout) override;
  void discard_input() override;
  const std::string& device() const { return device_; }

 private:
  std::string device_;
  int fd_ = -1;
};

/// Waits until `fd` is readable or `timeout` passed (EINTR restarts with the
/// remaining time). True if readable.
bool wait_readable(int fd, std::chrono::microseconds timeout);

/// Seconds the bytes take on a wire at `baud` (8N1: 10 bits per byte).
double wire_time_s(long bytes, long baud);

}  // namespace scarab::hw
