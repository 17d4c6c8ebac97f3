#pragma once
// CiA 301 predefined connection set: the CAN identifier of each service for node id 1..127.
#include <cstdint>

namespace quadgrasp::canopen {

constexpr std::uint32_t kNmtCobId = 0x000;
constexpr std::uint32_t kEmcyBase = 0x080;
constexpr std::uint32_t kTpdo1Base = 0x180;
constexpr std::uint32_t kSdoServerToClientBase = 0x580;
constexpr std::uint32_t kSdoClientToServerBase = 0x600;
constexpr std::uint32_t kHeartbeatBase = 0x700;

constexpr std::uint32_t emcy_cob_id(std::uint8_t node) { return kEmcyBase + node; }
constexpr std::uint32_t sdo_response_cob_id(std::uint8_t node) { return kSdoServerToClientBase + node; }
constexpr std::uint32_t sdo_request_cob_id(std::uint8_t node) { return kSdoClientToServerBase + node; }
constexpr std::uint32_t tpdo_cob_id(std::uint8_t node) { return kTpdo1Base + node; }
constexpr std::uint32_t heartbeat_cob_id(std::uint8_t node) { return kHeartbeatBase + node; }

constexpr bool valid_node_id(unsigned node) { return node >= 1 && node <= 127; }

}  // namespace quadgrasp::canopen
