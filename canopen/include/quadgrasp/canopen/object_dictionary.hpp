#pragma once
// The object-dictionary entries the gripper master reads and writes, by name: CiA 301
// communication objects and CiA 402 drive objects. One place for the numbers; the rest of the
// master and the simulator say what they mean.
#include <cstdint>

namespace quadgrasp::canopen::od {

struct Entry {
  std::uint16_t index;
  std::uint8_t sub;
};

// CiA 301.
constexpr Entry DeviceType{0x1000, 0};              // u32: low 16 bits = device profile (402)
constexpr Entry ErrorRegister{0x1001, 0};           // u8: bit 0 generic, 1 current, 2 voltage, ...
constexpr Entry ErrorHistoryCount{0x1003, 0};       // u8: entries in the pre-defined error field
constexpr std::uint16_t ErrorHistory = 0x1003;      // sub 1 = newest entry (u32)
constexpr Entry ConsumerHeartbeatTime{0x1016, 1};   // u32: (node << 16) | time in ms; 0 = off
constexpr Entry ProducerHeartbeatTime{0x1017, 0};   // u16: ms
constexpr Entry IdentityVendor{0x1018, 1};          // u32
constexpr Entry IdentityProduct{0x1018, 2};         // u32
constexpr std::uint16_t TpdoCommunication1 = 0x1800;  // sub 1 COB-ID, 2 type, 3 inhibit (100 us), 5 event timer
constexpr std::uint16_t TpdoMapping1 = 0x1A00;        // sub 0 count, sub 1.. (index << 16 | sub << 8 | bits)
constexpr std::uint32_t kPdoInvalid = 0x80000000u;    // COB-ID bit 31: the PDO does not exist

// CiA 402.
constexpr Entry AbortConnectionOption{0x6007, 0};   // i16: 0 no action, 1 fault, 2 disable voltage, 3 quick stop
constexpr Entry ErrorCode{0x603F, 0};               // u16: the drive's last error (EMCY code)
constexpr Entry Controlword{0x6040, 0};             // u16
constexpr Entry Statusword{0x6041, 0};              // u16
constexpr Entry ModesOfOperation{0x6060, 0};        // i8
constexpr Entry ModesOfOperationDisplay{0x6061, 0}; // i8
constexpr Entry PositionActual{0x6064, 0};          // i32, counts
constexpr Entry VelocityActual{0x606C, 0};          // i32, counts/s
constexpr Entry MaxTorque{0x6072, 0};               // u16, per mille of rated torque
constexpr Entry MaxCurrent{0x6073, 0};              // u16, per mille of rated current
constexpr Entry TargetPosition{0x607A, 0};          // i32, counts
constexpr Entry ProfileVelocity{0x6081, 0};         // u32, counts/s
constexpr Entry ProfileAcceleration{0x6083, 0};     // u32, counts/s^2
constexpr Entry ProfileDeceleration{0x6084, 0};     // u32, counts/s^2
constexpr Entry HomingMethod{0x6098, 0};            // i8
constexpr Entry HomingSpeedSwitch{0x6099, 1};       // u32, counts/s: search for the switch

constexpr std::uint16_t kProfileCiA402 = 402;       // DeviceType's low 16 bits

// A PDO mapping entry (CiA 301): index, sub-index and length in bits.
constexpr std::uint32_t pdo_mapping(Entry entry, std::uint8_t bits) {
  return (static_cast<std::uint32_t>(entry.index) << 16) | (static_cast<std::uint32_t>(entry.sub) << 8) | bits;
}

}  // namespace quadgrasp::canopen::od
