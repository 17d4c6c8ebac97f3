#pragma once
// Opens a Linux SocketCAN raw socket (PF_CAN, SOCK_RAW, CAN_RAW) on an interface by name, with
// receive filters for one node's COB-IDs and the error frames a master must know about.
#include <cstdint>

#include "quadgrasp/socketcan/fd_can_transport.hpp"

struct can_filter;

namespace quadgrasp::socketcan {

// Which frames a socket receives (besides error frames).
enum class CanRole : std::uint8_t {
  Master,  // a master of node N: its SDO answers, EMCY, heartbeat and TPDO1
  Device,  // node N itself: NMT, its SDO requests, and every heartbeat (to watch the master's)
  Monitor, // everything
};

// The CAN_RAW receive filters of `role` for node `node`, written into `filters` (room for 4);
// returns how many (0: receive everything).
int receive_filters(std::uint8_t node, CanRole role, struct can_filter* filters);

// Opens `iface` for `role` of node `node`. On failure returns false and writes one line for a
// person into `error` (no such interface; no CAN support in the kernel; permission denied ...).
bool open_socketcan(const char* iface, std::uint8_t node, CanRole role, FdCanTransport& transport,
                    char* error, std::uint32_t error_size);

}  // namespace quadgrasp::socketcan
