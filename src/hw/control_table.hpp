#pragma once
// The XM430-W350 control table entries scarab uses: address, size in bytes
// and the unit of one raw count, as the ROBOTIS e-Manual lists them
// (emanual.robotis.com/docs/en/dxl/x/xm430-w350/, "Control Table").
#include <cstdint>
#include <string_view>

#include "core/units.hpp"

namespace scarab::hw::xm430 {

struct Entry {
  std::string_view name;
  std::uint16_t address;
  std::uint16_t size;  // bytes
};

// EEPROM area (written only with torque off).
inline constexpr Entry kModelNumber{"Model Number", 0, 2};
inline constexpr Entry kFirmwareVersion{"Firmware Version", 6, 1};
inline constexpr Entry kId{"ID", 7, 1};
inline constexpr Entry kBaudRate{"Baud Rate", 8, 1};
inline constexpr Entry kReturnDelayTime{"Return Delay Time", 9, 1};  // 2 us per unit
inline constexpr Entry kOperatingMode{"Operating Mode", 11, 1};
inline constexpr Entry kTemperatureLimit{"Temperature Limit", 31, 1};   // 1 degC, default 80
inline constexpr Entry kMaxVoltageLimit{"Max Voltage Limit", 32, 2};    // 0.1 V, default 160
inline constexpr Entry kMinVoltageLimit{"Min Voltage Limit", 34, 2};    // 0.1 V, default 95
inline constexpr Entry kMaxPositionLimit{"Max Position Limit", 48, 4};  // default 4095
inline constexpr Entry kMinPositionLimit{"Min Position Limit", 52, 4};  // default 0
// RAM area.
inline constexpr Entry kTorqueEnable{"Torque Enable", 64, 1};
/// Entries below this address are EEPROM: locked while torque is on.
inline constexpr std::uint16_t kRamStart = kTorqueEnable.address;
/// Which instructions a servo answers: 0 PING only, 1 PING and READs, 2
/// every one (the factory's; scarab waits for a reply to each WRITE).
inline constexpr Entry kStatusReturnLevel{"Status Return Level", 68, 1};
inline constexpr std::uint32_t kStatusReturnAll = 2;
inline constexpr Entry kHardwareErrorStatus{"Hardware Error Status", 70, 1};
inline constexpr Entry kPositionDGain{"Position D Gain", 80, 2};
inline constexpr Entry kPositionIGain{"Position I Gain", 82, 2};
inline constexpr Entry kPositionPGain{"Position P Gain", 84, 2};
inline constexpr Entry kProfileAcceleration{"Profile Acceleration", 108, 4};  // 214.577 rev/min^2
inline constexpr Entry kProfileVelocity{"Profile Velocity", 112, 4};          // 0.229 rev/min
inline constexpr Entry kGoalPosition{"Goal Position", 116, 4};
inline constexpr Entry kPresentCurrent{"Present Current", 126, 2};    // 2.69 mA, signed
inline constexpr Entry kPresentVelocity{"Present Velocity", 128, 4};  // 0.229 rev/min, signed
inline constexpr Entry kPresentPosition{"Present Position", 132, 4};  // signed
inline constexpr Entry kPresentInputVoltage{"Present Input Voltage", 144, 2};  // 0.1 V
inline constexpr Entry kPresentTemperature{"Present Temperature", 146, 1};     // 1 degC
/// One past the last byte scarab's emulator models.
inline constexpr std::uint16_t kTableSize = 147;

/// XM430-W350's Model Number (e-Manual).
inline constexpr std::uint16_t kModelXm430W350 = 1020;
/// Operating Mode values.
inline constexpr std::uint8_t kPositionControlMode = 3;
inline constexpr std::uint8_t kCurrentBasedPositionMode = 5;

/// Position: 4096 counts per turn, 2048 at the horn's centre (0 rad).
inline constexpr double kCountsPerRad = 4096.0 / (2.0 * kPi);
inline constexpr std::int32_t kCentreCount = 2048;
inline constexpr std::int32_t kMinPositionCount = 0;
inline constexpr std::int32_t kMaxPositionCount = 4095;
inline constexpr double kVoltsPerCount = 0.1;
inline constexpr double kMilliampsPerCount = 2.69;

/// Hardware Error Status bits (e-Manual).
inline constexpr std::uint8_t kInputVoltageError = 1 << 0;
inline constexpr std::uint8_t kOverheatingError = 1 << 2;
inline constexpr std::uint8_t kMotorEncoderError = 1 << 3;
inline constexpr std::uint8_t kElectricalShockError = 1 << 4;
inline constexpr std::uint8_t kOverloadError = 1 << 5;

/// Baud Rate register value (address 8) of a baud rate, or -1 if the XM430
/// does not offer it.
constexpr int baud_register(long baud) {
  switch (baud) {
    case 9600: return 0;
    case 57600: return 1;
    case 115200: return 2;
    case 1000000: return 3;
    case 2000000: return 4;
    case 3000000: return 5;
    case 4000000: return 6;
    case 4500000: return 7;
    default: return -1;
  }
}

}  // namespace scarab::hw::xm430
