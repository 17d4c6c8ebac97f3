#pragma once
// Builders and parsers for the CiA 301 frames the gripper master and the simulator exchange.
// Byte layouts follow docs/canopen.md. Parsers read nothing at or past a frame's DLC: a frame
// too short for its service is rejected, never padded with guesses.
#include <cstdint>

#include "quadgrasp/canopen/emcy.hpp"
#include "quadgrasp/canopen/nmt.hpp"
#include "quadgrasp/hal/can_transport.hpp"

namespace quadgrasp::canopen {

using hal::CanFrame;

// SDO command specifiers (byte 0) of the expedited transfers.
namespace sdo_cs {
constexpr std::uint8_t UploadRequest = 0x40;
constexpr std::uint8_t DownloadResponse = 0x60;
constexpr std::uint8_t Abort = 0x80;
// Expedited download request / upload response for 1..4 bytes (n = 4 - size in bits 2-3,
// e = 1, s = 1): 0x2F/0x2B/0x27/0x23 and 0x4F/0x4B/0x47/0x43.
constexpr std::uint8_t download_request(std::uint8_t size) {
  return static_cast<std::uint8_t>(0x23 | ((4 - size) << 2));
}
constexpr std::uint8_t upload_response(std::uint8_t size) {
  return static_cast<std::uint8_t>(0x43 | ((4 - size) << 2));
}
constexpr std::uint8_t UploadResponseSizeUnknown = 0x42;  // expedited, size not indicated
}  // namespace sdo_cs

// Master -> node.
CanFrame nmt_command_frame(NmtCommand command, std::uint8_t node);  // node 0 = all nodes
CanFrame heartbeat_frame(std::uint8_t node, NmtState state);
// size 1..4 bytes; value little-endian in bytes 4-7, unused bytes zero.
CanFrame sdo_download_request(std::uint8_t node, std::uint16_t index, std::uint8_t sub,
                              std::uint32_t value, std::uint8_t size);
CanFrame sdo_upload_request(std::uint8_t node, std::uint16_t index, std::uint8_t sub);
// The client ends a transfer (on 0x600 + node): command 0x80, the object, the code.
CanFrame sdo_abort_request(std::uint8_t node, std::uint16_t index, std::uint8_t sub, std::uint32_t abort_code);

// Node -> master (the simulator builds these; tests use them to script answers).
CanFrame sdo_download_response(std::uint8_t node, std::uint16_t index, std::uint8_t sub);
CanFrame sdo_upload_response(std::uint8_t node, std::uint16_t index, std::uint8_t sub,
                             std::uint32_t value, std::uint8_t size);
CanFrame sdo_abort_frame(std::uint8_t node, std::uint16_t index, std::uint8_t sub,
                         std::uint32_t abort_code);
CanFrame emcy_frame(std::uint8_t node, const Emcy& emcy);

// Parsers: true and `out` filled when the frame is well formed for its service.
bool parse_heartbeat(const CanFrame& frame, NmtState& out);  // DLC 1, a valid state
bool parse_emcy(const CanFrame& frame, Emcy& out);           // DLC 8

// An SDO request as a server sees it (DLC 8).
struct SdoRequest {
  std::uint8_t command = 0;
  std::uint16_t index = 0;
  std::uint8_t sub = 0;
  std::uint32_t value = 0;
};
bool parse_sdo_request(const CanFrame& frame, SdoRequest& out);

// The data size (1..4) an expedited download request announces, 0 when it announces none.
std::uint8_t expedited_size(std::uint8_t command);

std::uint16_t read_u16_le(const std::uint8_t* bytes);
std::uint32_t read_u32_le(const std::uint8_t* bytes);

}  // namespace quadgrasp::canopen
