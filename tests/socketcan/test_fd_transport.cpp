// The fd transport with real system calls: records over a socketpair, poll deadlines, error
// frames, malformed records, a closed peer; and opening SocketCAN on this machine's kernel.
#include <catch2/catch.hpp>

#include <sys/socket.h>
#include <unistd.h>

#include <linux/can.h>
#include <linux/can/error.h>

#include <cerrno>
#include <chrono>
#include <string>

#include "candump_text.hpp"
#include "quadgrasp/socketcan/can_gripper_session.hpp"
#include "transport_pair.hpp"
#include "quadgrasp/socketcan/socketcan_transport.hpp"

using namespace quadgrasp;
using hal::TransportStatus;
using socketcan::FdCanTransport;

namespace {

using Pair = test::TransportPair;

}  // namespace

TEST_CASE("frames cross a socketpair unchanged", "[transport]") {
  Pair pair;
  hal::CanFrame out = test::frame_from_text("60C#2B40600006000000");
  REQUIRE(pair.a.send(out, 1000) == TransportStatus::Ok);
  hal::CanFrame extended = test::frame_from_text("1ABCDEF0#0102");
  extended.extended = true;
  REQUIRE(pair.a.send(extended, 1000) == TransportStatus::Ok);
  hal::CanFrame rtr = test::frame_from_text("70C#");
  rtr.rtr = true;
  REQUIRE(pair.a.send(rtr, 1000) == TransportStatus::Ok);

  hal::CanFrame in;
  REQUIRE(pair.b.receive(in, 1000) == TransportStatus::Ok);
  CHECK(test::candump_text(in) == "60C#2B40600006000000");
  CHECK_FALSE(in.extended);
  REQUIRE(pair.b.receive(in, 1000) == TransportStatus::Ok);
  CHECK(in.extended);
  CHECK(in.id == 0x1ABCDEF0);
  CHECK(in.dlc == 2);
  REQUIRE(pair.b.receive(in, 1000) == TransportStatus::Ok);
  CHECK(in.rtr);
  CHECK(in.id == 0x70C);
}

TEST_CASE("receive waits for its deadline, and no longer than needed", "[transport]") {
  Pair pair;
  hal::CanFrame in;
  CHECK(pair.b.receive(in, 0) == TransportStatus::Timeout);
  const auto start = std::chrono::steady_clock::now();
  CHECK(pair.b.receive(in, 30000) == TransportStatus::Timeout);
  const auto waited = std::chrono::steady_clock::now() - start;
  CHECK(waited >= std::chrono::milliseconds(29));
  CHECK(waited < std::chrono::seconds(5));  // returned at all: no hang
  CHECK_FALSE(pair.b.wait_readable(1000));
  REQUIRE(pair.a.send(test::frame_from_text("70C#05"), 0) == TransportStatus::Ok);
  CHECK(pair.b.wait_readable(1000000));
}

TEST_CASE("records that are not a whole classic frame are counted and skipped", "[transport]") {
  Pair pair;
  const unsigned char garbage[5] = {1, 2, 3, 4, 5};
  REQUIRE(::send(pair.a.fd(), garbage, sizeof garbage, 0) == 5);
  struct can_frame too_long{};
  too_long.can_id = 0x58C;
  too_long.can_dlc = 12;  // a classic frame has at most 8 bytes: never read past that
  REQUIRE(::send(pair.a.fd(), &too_long, sizeof too_long, 0) == sizeof too_long);
  REQUIRE(pair.a.send(test::frame_from_text("70C#05"), 0) == TransportStatus::Ok);
  hal::CanFrame in;
  REQUIRE(pair.b.receive(in, 100000) == TransportStatus::Ok);
  CHECK(test::candump_text(in) == "70C#05");
  CHECK(pair.b.malformed_records() == 2);
}

TEST_CASE("bytes past the DLC are never delivered", "[transport]") {
  Pair pair;
  struct can_frame record{};
  record.can_id = 0x58C;
  record.can_dlc = 3;
  for (int i = 0; i < 8; ++i) record.data[i] = 0xEE;
  REQUIRE(::send(pair.a.fd(), &record, sizeof record, 0) == sizeof record);
  hal::CanFrame in;
  REQUIRE(pair.b.receive(in, 100000) == TransportStatus::Ok);
  CHECK(in.dlc == 3);
  CHECK(in.data[2] == 0xEE);
  CHECK(in.data[3] == 0);
  CHECK(in.data[7] == 0);
}

TEST_CASE("a closed peer is reported as closed", "[transport]") {
  Pair pair;
  ::close(pair.a.release());
  hal::CanFrame in;
  CHECK(pair.b.receive(in, 100000) == TransportStatus::Closed);
  CHECK(pair.b.send(test::frame_from_text("70C#05"), 1000) == TransportStatus::Closed);
}

TEST_CASE("Linux error frames decode to portable error bits", "[transport]") {
  struct can_frame f{};
  f.can_id = CAN_ERR_FLAG | CAN_ERR_BUSOFF;
  f.can_dlc = CAN_ERR_DLC;
  CHECK(socketcan::decode_error_frame(f) == hal::can_error::BusOff);
  f.can_id = CAN_ERR_FLAG | CAN_ERR_CRTL;
  f.data[1] = CAN_ERR_CRTL_RX_PASSIVE;
  CHECK(socketcan::decode_error_frame(f) == hal::can_error::ErrorPassive);
  f.data[1] = CAN_ERR_CRTL_RX_OVERFLOW;
  CHECK(socketcan::decode_error_frame(f) == hal::can_error::ReceiveOverflow);
  f.data[1] = CAN_ERR_CRTL_TX_OVERFLOW;
  CHECK(socketcan::decode_error_frame(f) == hal::can_error::Other);
  f.can_id = CAN_ERR_FLAG | CAN_ERR_ACK | CAN_ERR_PROT;
  CHECK(socketcan::decode_error_frame(f) == (hal::can_error::NoAck | hal::can_error::BusError));
  hal::CanFrame out;
  f.can_id = CAN_ERR_FLAG | CAN_ERR_BUSOFF;
  REQUIRE(socketcan::from_linux(f, out));
  CHECK(out.error);
  CHECK(out.id == hal::can_error::BusOff);
}

TEST_CASE("opening SocketCAN explains each failure in one line", "[transport]") {
  FdCanTransport transport;
  char error[200] = "";
  CHECK_FALSE(socketcan::open_socketcan("an-interface-name-too-long", 12, socketcan::CanRole::Master, transport,
                                        error, sizeof error));
  CHECK(std::string(error) == "CAN interface name 'an-interface-name-too-long' must be 1 to 15 characters");
  CHECK_FALSE(socketcan::open_socketcan("vcan0", 0, socketcan::CanRole::Master, transport, error, sizeof error));
  CHECK(std::string(error) == "CAN node id 0 is outside 1..127");

  const int probe = ::socket(PF_CAN, SOCK_RAW, CAN_RAW);
  const int probe_errno = errno;
  if (probe >= 0) ::close(probe);
  CHECK_FALSE(socketcan::open_socketcan("qgnosuchcan0", 12, socketcan::CanRole::Master, transport, error,
                                        sizeof error));
  const std::string text = error;
  INFO(text);
  CHECK(text.find('\n') == std::string::npos);
  if (probe < 0 && probe_errno == EAFNOSUPPORT) {
    CHECK(text.find("cannot open CAN interface 'qgnosuchcan0': this kernel has no CAN support") == 0);
  } else if (probe >= 0) {
    CHECK(text.find("no such network interface") != std::string::npos);
    CHECK_FALSE(socketcan::open_socketcan("lo", 12, socketcan::CanRole::Master, transport, error, sizeof error));
    CHECK(std::string(error).find("not a CAN interface") != std::string::npos);
  }
}

TEST_CASE("a session that cannot open its interface says why in one line", "[transport]") {
  socketcan::CanGripperSession session;
  canopen::MasterConfig config;
  CHECK_FALSE(session.open("qgnosuchcan0", config, 100));
  const std::string text = session.error();
  CHECK(text.find("cannot open CAN interface 'qgnosuchcan0': ") == 0);
  CHECK(text.find('\n') == std::string::npos);
  config.node = 0;
  CHECK_FALSE(session.open("vcan0", config, 100));
  CHECK(std::string(session.error()) == "CAN node id 0 is outside 1..127");
}

namespace {

// Whether the kernel's CAN_RAW filter list lets a standard data frame with `id` through.
bool passes(const struct can_filter* filters, int count, canid_t id) {
  for (int i = 0; i < count; ++i)
    if ((id & filters[i].can_mask) == (filters[i].can_id & filters[i].can_mask)) return true;
  return false;
}

}  // namespace

TEST_CASE("the master's receive filters pass every service it uses, for its node only", "[socketcan]") {
  struct can_filter filters[4];
  const int count = socketcan::receive_filters(12, socketcan::CanRole::Master, filters);
  CHECK(passes(filters, count, 0x58C));  // SDO answers
  CHECK(passes(filters, count, 0x08C));  // EMCY
  CHECK(passes(filters, count, 0x70C));  // heartbeat
  CHECK(passes(filters, count, 0x18C));  // TPDO1: statusword + position while idle
  CHECK_FALSE(passes(filters, count, 0x18D));
  CHECK_FALSE(passes(filters, count, 0x58D));
  CHECK_FALSE(passes(filters, count, 0x60C));  // our own requests are not echoed back
}
