#pragma once
// CiA 301 emergency object: error code (CiA 402 lists the drive codes), error register (0x1001)
// and five manufacturer bytes. Error code 0x0000 announces that the error was reset.
#include <cstdint>

namespace quadgrasp::canopen {

struct Emcy {
  std::uint16_t error_code = 0;
  std::uint8_t error_register = 0;
  std::uint8_t manufacturer[5] = {};
};

namespace emcy_code {
constexpr std::uint16_t ErrorReset = 0x0000;
constexpr std::uint16_t OverCurrent = 0x2310;
constexpr std::uint16_t OverVoltage = 0x3210;
constexpr std::uint16_t UnderVoltage = 0x3220;
constexpr std::uint16_t DriveOverTemperature = 0x4310;
constexpr std::uint16_t MotorBlocked = 0x7121;
constexpr std::uint16_t Sensor = 0x7300;
constexpr std::uint16_t HeartbeatError = 0x8130;
constexpr std::uint16_t FollowingError = 0x8611;
constexpr std::uint16_t CanOverrun = 0x8110;
constexpr std::uint16_t CanErrorPassive = 0x8120;
constexpr std::uint16_t CanRecoveredFromBusOff = 0x8140;
}  // namespace emcy_code

// How the master takes an EMCY: an error reset, a warning (reported, the drive runs on), or a
// fault. A warning is an EMCY whose error register shows no error (0x1001 = 0), or one of the
// CAN communication warnings (overrun, error passive, recovered from bus-off) whatever the
// register says: they tell of the bus, not of the drive. Everything else is a fault.
enum class EmcySeverity : std::uint8_t { Reset, Warning, Fault };
EmcySeverity judge_emcy(const Emcy& emcy);

// A short phrase ("continuous over-current"), or "device-specific error" for codes not listed.
const char* emcy_code_text(std::uint16_t code);

}  // namespace quadgrasp::canopen
