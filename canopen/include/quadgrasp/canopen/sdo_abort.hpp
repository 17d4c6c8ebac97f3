#pragma once
// CiA 301 SDO abort codes: the reason a server (or client) gives for refusing a transfer.
#include <cstdint>

namespace quadgrasp::canopen {

enum class SdoAbortCode : std::uint32_t {
  ToggleBit = 0x05030000,
  Timeout = 0x05040000,
  BadCommandSpecifier = 0x05040001,
  OutOfMemory = 0x05040005,
  UnsupportedAccess = 0x06010000,
  WriteOnly = 0x06010001,
  ReadOnly = 0x06010002,
  NoSuchObject = 0x06020000,
  NotMappable = 0x06040041,
  HardwareError = 0x06060000,
  TypeMismatch = 0x06070010,
  TypeTooLong = 0x06070012,
  TypeTooShort = 0x06070013,
  NoSuchSubIndex = 0x06090011,
  InvalidValue = 0x06090030,
  ValueTooHigh = 0x06090031,
  ValueTooLow = 0x06090032,
  General = 0x08000000,
  CannotStore = 0x08000020,
  LocalControl = 0x08000021,
  DeviceState = 0x08000022,
  NoDataAvailable = 0x08000024,
};

// A short phrase for a person ("object does not exist"); "unknown abort code" for the rest.
const char* sdo_abort_text(std::uint32_t code);

}  // namespace quadgrasp::canopen
