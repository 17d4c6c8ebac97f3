#pragma once
// Two FdCanTransports joined by a socketpair: the real frame and wait code of the SocketCAN
// port over stand-in file descriptors, for a kernel without CAN.
#include <catch2/catch.hpp>

#include <sys/socket.h>

#include "quadgrasp/socketcan/fd_can_transport.hpp"

namespace quadgrasp::test {

struct TransportPair {
  TransportPair() {
    int fds[2];
    REQUIRE(socketpair(AF_UNIX, SOCK_SEQPACKET, 0, fds) == 0);
    a.reset(fds[0]);
    b.reset(fds[1]);
  }
  socketcan::FdCanTransport a, b;
};

}  // namespace quadgrasp::test
