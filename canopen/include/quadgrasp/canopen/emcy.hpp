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
}  // namespace emcy_code

// A short phrase ("continuous over-current"), or "device-specific error" for codes not listed.
const char* emcy_code_text(std::uint16_t code);

}  // namespace quadgrasp::canopen
