// Each frame builder against the byte layouts written down in docs/canopen.md (node 0x0C,
// master heartbeat id 0x7F), and each parser against frames of the wrong shape.
#include <catch2/catch.hpp>

#include "candump_text.hpp"
#include "quadgrasp/canopen/frames.hpp"
#include "quadgrasp/canopen/sdo_abort.hpp"

using namespace quadgrasp::canopen;
using quadgrasp::test::candump_text;
using quadgrasp::test::frame_from_text;

TEST_CASE("NMT and heartbeat frames match the CiA 301 layout", "[frames]") {
  CHECK(candump_text(nmt_command_frame(NmtCommand::ResetCommunication, 0x0C)) == "000#820C");
  CHECK(candump_text(nmt_command_frame(NmtCommand::Start, 0x0C)) == "000#010C");
  CHECK(candump_text(nmt_command_frame(NmtCommand::ResetNode, 0x0C)) == "000#810C");
  CHECK(candump_text(nmt_command_frame(NmtCommand::Stop, 0x00)) == "000#0200");
  CHECK(candump_text(nmt_command_frame(NmtCommand::EnterPreOperational, 0x0C)) == "000#800C");
  CHECK(candump_text(heartbeat_frame(0x7F, NmtState::Operational)) == "77F#05");
  CHECK(candump_text(heartbeat_frame(0x0C, NmtState::BootUp)) == "70C#00");
}

TEST_CASE("SDO download requests carry size, index, sub-index and little-endian data", "[frames]") {
  CHECK(candump_text(sdo_download_request(0x0C, 0x1017, 0, 100, 2)) == "60C#2B17100064000000");
  CHECK(candump_text(sdo_download_request(0x0C, 0x1016, 1, 0x007F00FA, 4)) == "60C#23161001FA007F00");
  CHECK(candump_text(sdo_download_request(0x0C, 0x6007, 0, 3, 2)) == "60C#2B07600003000000");
  CHECK(candump_text(sdo_download_request(0x0C, 0x6060, 0, 1, 1)) == "60C#2F60600001000000");
  CHECK(candump_text(sdo_download_request(0x0C, 0x6040, 0, 0x06, 2)) == "60C#2B40600006000000");
  CHECK(candump_text(sdo_download_request(0x0C, 0x6040, 0, 0x1F, 2)) == "60C#2B4060001F000000");
  CHECK(candump_text(sdo_download_request(0x0C, 0x6040, 0, 0x80, 2)) == "60C#2B40600080000000");
  CHECK(candump_text(sdo_download_request(0x0C, 0x1003, 0, 0, 1)) == "60C#2F03100000000000");
  CHECK(candump_text(sdo_download_request(0x0C, 0x607A, 0, 0x12345678, 4)) == "60C#237A600078563412");
  // Bytes beyond the announced size are zero even when the value has more.
  CHECK(candump_text(sdo_download_request(0x0C, 0x6060, 0, 0xABCD01, 1)) == "60C#2F60600001000000");
  CHECK(candump_text(sdo_download_request(0x0C, 0x2000, 7, 0x00ABCDEF, 3)) == "60C#27002007EFCDAB00");
}

TEST_CASE("SDO upload requests and server answers", "[frames]") {
  CHECK(candump_text(sdo_upload_request(0x0C, 0x6061, 0)) == "60C#4061600000000000");
  CHECK(candump_text(sdo_upload_request(0x0C, 0x6041, 0)) == "60C#4041600000000000");
  CHECK(candump_text(sdo_download_response(0x0C, 0x1017, 0)) == "58C#6017100000000000");
  CHECK(candump_text(sdo_upload_response(0x0C, 0x6061, 0, 1, 1)) == "58C#4F61600001000000");
  CHECK(candump_text(sdo_upload_response(0x0C, 0x6041, 0, 0x0637, 2)) == "58C#4B41600037060000");
  CHECK(candump_text(sdo_upload_response(0x0C, 0x6064, 0, 0xFFFFFF9C, 4)) == "58C#436460009CFFFFFF");
  CHECK(candump_text(sdo_abort_frame(0x0C, 0x6073, 0, 0x06020000)) == "58C#8073600000000206");
}

TEST_CASE("expedited size is read from the download command specifier", "[frames]") {
  CHECK(expedited_size(0x2F) == 1);
  CHECK(expedited_size(0x2B) == 2);
  CHECK(expedited_size(0x27) == 3);
  CHECK(expedited_size(0x23) == 4);
  CHECK(expedited_size(0x21) == 0);  // segmented
  CHECK(expedited_size(0x40) == 0);  // an upload request
}

TEST_CASE("EMCY frames: error code, error register, manufacturer bytes", "[frames]") {
  Emcy emcy;
  emcy.error_code = 0x2310;
  emcy.error_register = 0x03;
  emcy.manufacturer[0] = 0xAA;
  emcy.manufacturer[4] = 0x55;
  CHECK(candump_text(emcy_frame(0x0C, emcy)) == "08C#102303AA00000055");

  Emcy parsed;
  REQUIRE(parse_emcy(frame_from_text("08C#1023030000000000"), parsed));
  CHECK(parsed.error_code == 0x2310);
  CHECK(parsed.error_register == 0x03);
  CHECK_FALSE(parse_emcy(frame_from_text("08C#102303"), parsed));  // short: not guessed at
  CHECK(std::string(emcy_code_text(0x2310)) == "continuous over-current");
  CHECK(std::string(emcy_code_text(0xFF01)) == "device-specific error");
}

TEST_CASE("heartbeat parser takes DLC 1 and the four NMT states only", "[frames]") {
  NmtState state;
  REQUIRE(parse_heartbeat(frame_from_text("70C#05"), state));
  CHECK(state == NmtState::Operational);
  REQUIRE(parse_heartbeat(frame_from_text("70C#7F"), state));
  CHECK(state == NmtState::PreOperational);
  CHECK_FALSE(parse_heartbeat(frame_from_text("70C#"), state));
  CHECK_FALSE(parse_heartbeat(frame_from_text("70C#0500"), state));
  CHECK_FALSE(parse_heartbeat(frame_from_text("70C#85"), state));  // toggle bit: node guarding
  quadgrasp::hal::CanFrame rtr = frame_from_text("70C#05");
  rtr.rtr = true;
  CHECK_FALSE(parse_heartbeat(rtr, state));
}

TEST_CASE("SDO request parser rejects frames shorter than 8 bytes", "[frames]") {
  SdoRequest request;
  REQUIRE(parse_sdo_request(frame_from_text("60C#2B17100064000000"), request));
  CHECK(request.command == 0x2B);
  CHECK(request.index == 0x1017);
  CHECK(request.sub == 0);
  CHECK(request.value == 100);
  CHECK_FALSE(parse_sdo_request(frame_from_text("60C#2B171000"), request));
}

TEST_CASE("abort codes have names", "[frames]") {
  CHECK(std::string(sdo_abort_text(0x06020000)) == "object does not exist");
  CHECK(std::string(sdo_abort_text(0x06090011)) == "sub-index does not exist");
  CHECK(std::string(sdo_abort_text(0x08000022)) == "not allowed in the present device state");
  CHECK(std::string(sdo_abort_text(0x12345678)) == "unknown abort code");
}
