#include "hw/serial_port.hpp"

#include <fcntl.h>
#include <linux/serial.h>
#include <poll.h>
#include <sys/ioctl.h>
#include <termios.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <ctime>

namespace scarab::hw {
namespace {

struct BaudCode {
  long baud;
  speed_t code;
};
constexpr BaudCode kBauds[] = {{9600, B9600},       {19200, B19200},     {38400, B38400},
                               {57600, B57600},     {115200, B115200},   {230400, B230400},
                               {460800, B460800},   {921600, B921600},   {1000000, B1000000},
                               {2000000, B2000000}, {3000000, B3000000}, {4000000, B4000000}};

speed_t baud_code(long baud) {
  for (const BaudCode& b : kBauds) {
    if (b.baud == baud) return b.code;
  }
  return B0;
}

std::string errno_text() { return std::strerror(errno); }

/// The kernel's low-latency flag (FTDI's 16 ms latency timer otherwise adds
/// up to a control period per reply). Not every driver has it (a pty has
/// not): then the port is used as it is.
void request_low_latency(int fd) {
  serial_struct serial{};
  if (ioctl(fd, TIOCGSERIAL, &serial) != 0) return;
  serial.flags |= ASYNC_LOW_LATENCY;
  (void)ioctl(fd, TIOCSSERIAL, &serial);
}

}  // namespace

bool supported_baud(long baud) { return baud_code(baud) != B0; }

bool wait_readable(int fd, std::chrono::microseconds timeout) {
  using Clock = std::chrono::steady_clock;
  const auto deadline = Clock::now() + timeout;
  while (true) {
    // A timeout of zero (or one that has run out) still looks once.
    const auto left = std::max(std::chrono::nanoseconds(0),
                               std::chrono::duration_cast<std::chrono::nanoseconds>(deadline - Clock::now()));
    pollfd p{fd, POLLIN, 0};
    timespec ts{static_cast<time_t>(left.count() / 1000000000),
                static_cast<long>(left.count() % 1000000000)};
    const int ready = ppoll(&p, 1, &ts, nullptr);
    if (ready > 0) return true;
    if (ready == 0 || errno != EINTR || left.count() == 0) return false;
  }
}

SerialPort::SerialPort(const std::string& device, long baud) : device_(device) {
  const speed_t code = baud_code(baud);
  if (code == B0) {
    throw HardwareConfigError(device + ": baud rate " + std::to_string(baud) +
                              " not supported (allowed: 9600 ... 921600, 1000000, 2000000, 3000000, 4000000)");
  }
  fd_ = ::open(device.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd_ < 0) throw HardwareConfigError(device + ": cannot open serial port (" + errno_text() + ")");
  termios tio{};
  if (tcgetattr(fd_, &tio) != 0) {
    const std::string why = errno_text();
    ::close(fd_);
    throw HardwareConfigError(device + ": not a serial port (" + why + ")");
  }
  cfmakeraw(&tio);
  tio.c_cflag |= CLOCAL | CREAD;
  tio.c_cflag &= ~static_cast<tcflag_t>(CSTOPB | CRTSCTS);
  tio.c_cc[VMIN] = 0;
  tio.c_cc[VTIME] = 0;
  cfsetispeed(&tio, code);
  cfsetospeed(&tio, code);
  if (tcsetattr(fd_, TCSANOW, &tio) != 0) {
    const std::string why = errno_text();
    ::close(fd_);
    throw HardwareConfigError(device + ": cannot set " + std::to_string(baud) + " baud (" + why + ")");
  }
  request_low_latency(fd_);
  tcflush(fd_, TCIOFLUSH);
}

SerialPort::~SerialPort() {
  if (fd_ >= 0) ::close(fd_);
}

void SerialPort::write(std::span<const std::uint8_t> bytes) {
  using Clock = std::chrono::steady_clock;
  // A device that takes no byte for this long has stopped draining its
  // output (a packet is at most a few hundred bytes, under 1 ms on the
  // wire): a fault, not a wait that Ctrl-C could not end.
  constexpr auto kStall = std::chrono::seconds(1);
  constexpr int kPollMs = 100;
  std::size_t done = 0;
  auto last_progress = Clock::now();
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd_, bytes.data() + done, bytes.size() - done);
    if (n > 0) {
      done += static_cast<std::size_t>(n);
      last_progress = Clock::now();
      continue;
    }
    if (n < 0 && errno == EINTR) continue;
    if (n < 0 && errno != EAGAIN) throw HardwareFault(device_ + ": write failed (" + errno_text() + ")");
    if (Clock::now() - last_progress > kStall) {
      throw HardwareFault(device_ + ": write stalled (the device took no byte for 1 s)");
    }
    pollfd p{fd_, POLLOUT, 0};
    (void)poll(&p, 1, kPollMs);
  }
}

std::size_t SerialPort::read(std::span<std::uint8_t> out, std::chrono::microseconds timeout) {
  if (!wait_readable(fd_, timeout)) return 0;
  const ssize_t n = ::read(fd_, out.data(), out.size());
  if (n < 0) {
    if (errno == EAGAIN || errno == EINTR) return 0;
    throw HardwareFault(device_ + ": read failed (" + errno_text() + ")");
  }
  return static_cast<std::size_t>(n);
}

void SerialPort::discard_input() { tcflush(fd_, TCIFLUSH); }

double wire_time_s(long bytes, long baud) {
  constexpr double kBitsPerByte = 10.0;  // 8N1: start + 8 data + stop
  return kBitsPerByte * static_cast<double>(bytes) / static_cast<double>(baud);
}

}  // namespace scarab::hw
