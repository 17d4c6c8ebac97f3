// Byte layouts of the CiA 301 frames (see docs/canopen.md): little-endian everywhere.
#include "quadgrasp/canopen/frames.hpp"

#include "quadgrasp/canopen/cob_id.hpp"

namespace quadgrasp::canopen {
namespace {

void write_u16_le(std::uint8_t* bytes, std::uint16_t value) {
  bytes[0] = static_cast<std::uint8_t>(value & 0xFF);
  bytes[1] = static_cast<std::uint8_t>(value >> 8);
}

void write_u32_le(std::uint8_t* bytes, std::uint32_t value) {
  for (int i = 0; i < 4; ++i) bytes[i] = static_cast<std::uint8_t>(value >> (8 * i));
}

CanFrame sdo_frame(std::uint32_t id, std::uint8_t command, std::uint16_t index, std::uint8_t sub) {
  CanFrame frame;
  frame.id = id;
  frame.dlc = 8;
  frame.data[0] = command;
  write_u16_le(&frame.data[1], index);
  frame.data[3] = sub;
  return frame;
}

std::uint32_t keep_low_bytes(std::uint32_t value, std::uint8_t size) {
  return size >= 4 ? value : value & ((1u << (8 * size)) - 1);
}

}  // namespace

std::uint16_t read_u16_le(const std::uint8_t* bytes) {
  return static_cast<std::uint16_t>(bytes[0] | (bytes[1] << 8));
}

std::uint32_t read_u32_le(const std::uint8_t* bytes) {
  return static_cast<std::uint32_t>(bytes[0]) | (static_cast<std::uint32_t>(bytes[1]) << 8) |
         (static_cast<std::uint32_t>(bytes[2]) << 16) | (static_cast<std::uint32_t>(bytes[3]) << 24);
}

CanFrame nmt_command_frame(NmtCommand command, std::uint8_t node) {
  CanFrame frame;
  frame.id = kNmtCobId;
  frame.dlc = 2;
  frame.data[0] = static_cast<std::uint8_t>(command);
  frame.data[1] = node;
  return frame;
}

CanFrame heartbeat_frame(std::uint8_t node, NmtState state) {
  CanFrame frame;
  frame.id = heartbeat_cob_id(node);
  frame.dlc = 1;
  frame.data[0] = static_cast<std::uint8_t>(state);
  return frame;
}

CanFrame sdo_download_request(std::uint8_t node, std::uint16_t index, std::uint8_t sub,
                              std::uint32_t value, std::uint8_t size) {
  CanFrame frame = sdo_frame(sdo_request_cob_id(node), sdo_cs::download_request(size), index, sub);
  write_u32_le(&frame.data[4], keep_low_bytes(value, size));
  return frame;
}

CanFrame sdo_upload_request(std::uint8_t node, std::uint16_t index, std::uint8_t sub) {
  return sdo_frame(sdo_request_cob_id(node), sdo_cs::UploadRequest, index, sub);
}

CanFrame sdo_download_response(std::uint8_t node, std::uint16_t index, std::uint8_t sub) {
  return sdo_frame(sdo_response_cob_id(node), sdo_cs::DownloadResponse, index, sub);
}

CanFrame sdo_upload_response(std::uint8_t node, std::uint16_t index, std::uint8_t sub,
                             std::uint32_t value, std::uint8_t size) {
  CanFrame frame = sdo_frame(sdo_response_cob_id(node), sdo_cs::upload_response(size), index, sub);
  write_u32_le(&frame.data[4], keep_low_bytes(value, size));
  return frame;
}

CanFrame sdo_abort_frame(std::uint8_t node, std::uint16_t index, std::uint8_t sub,
                         std::uint32_t abort_code) {
  CanFrame frame = sdo_frame(sdo_response_cob_id(node), sdo_cs::Abort, index, sub);
  write_u32_le(&frame.data[4], abort_code);
  return frame;
}

CanFrame sdo_abort_request(std::uint8_t node, std::uint16_t index, std::uint8_t sub, std::uint32_t abort_code) {
  CanFrame frame = sdo_frame(sdo_request_cob_id(node), sdo_cs::Abort, index, sub);
  write_u32_le(&frame.data[4], abort_code);
  return frame;
}

CanFrame emcy_frame(std::uint8_t node, const Emcy& emcy) {
  CanFrame frame;
  frame.id = emcy_cob_id(node);
  frame.dlc = 8;
  write_u16_le(&frame.data[0], emcy.error_code);
  frame.data[2] = emcy.error_register;
  for (int i = 0; i < 5; ++i) frame.data[3 + i] = emcy.manufacturer[i];
  return frame;
}

bool parse_heartbeat(const CanFrame& frame, NmtState& out) {
  if (frame.error || frame.rtr || frame.dlc != 1 || !valid_nmt_state(frame.data[0])) return false;
  out = static_cast<NmtState>(frame.data[0]);
  return true;
}

bool parse_emcy(const CanFrame& frame, Emcy& out) {
  if (frame.error || frame.rtr || frame.dlc != 8) return false;
  out.error_code = read_u16_le(&frame.data[0]);
  out.error_register = frame.data[2];
  for (int i = 0; i < 5; ++i) out.manufacturer[i] = frame.data[3 + i];
  return true;
}

bool parse_sdo_request(const CanFrame& frame, SdoRequest& out) {
  if (frame.error || frame.rtr || frame.dlc != 8) return false;
  out.command = frame.data[0];
  out.index = read_u16_le(&frame.data[1]);
  out.sub = frame.data[3];
  out.value = read_u32_le(&frame.data[4]);
  return true;
}

std::uint8_t expedited_size(std::uint8_t command) {
  // Download request: ccs = 1 (bits 5-7), e = 1 (bit 1), s = 1 (bit 0), n in bits 2-3.
  if ((command & 0xE3) != 0x23) return 0;
  return static_cast<std::uint8_t>(4 - ((command >> 2) & 0x3));
}

}  // namespace quadgrasp::canopen
