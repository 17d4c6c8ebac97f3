// The SDO client alone, with scripted answers and a fake clock: every way an answer can be wrong
// ends the request with its own error, and silence ends it at its deadline, not later.
#include <catch2/catch.hpp>

#include "candump_text.hpp"
#include "quadgrasp/canopen/sdo_client.hpp"

using namespace quadgrasp::canopen;
using quadgrasp::test::candump_text;
using quadgrasp::test::frame_from_text;

namespace {

SdoResult answer(SdoClient& client, const char* text) {
  REQUIRE(client.on_response(frame_from_text(text)) == SdoAnswer::Completed);
  REQUIRE(client.finished());
  return client.take_result();
}

}  // namespace

TEST_CASE("an upload decodes the size the server indicates", "[sdo]") {
  SdoClient client(0x0C);
  CanFrame request;
  REQUIRE(client.start_upload(0x6041, 0, 1000, 50000, request));
  CHECK(candump_text(request) == "60C#4041600000000000");
  const SdoResult r = answer(client, "58C#4B41600037069999");  // bytes past the size are ignored
  CHECK(r.error == SdoError::None);
  CHECK(r.size == 2);
  CHECK(r.value == 0x0637);
}

TEST_CASE("a download completes on 0x60 echoing the object", "[sdo]") {
  SdoClient client(0x0C);
  CanFrame request;
  REQUIRE(client.start_download(0x1017, 0, 100, 2, 0, 50000, request));
  CHECK(candump_text(request) == "60C#2B17100064000000");
  CHECK(answer(client, "58C#6017100000000000").error == SdoError::None);
}

TEST_CASE("one request at a time; bad sizes are refused", "[sdo]") {
  SdoClient client(0x0C);
  CanFrame request;
  CHECK_FALSE(client.start_download(0x6040, 0, 6, 0, 0, 50000, request));
  CHECK_FALSE(client.start_download(0x6040, 0, 6, 5, 0, 50000, request));
  REQUIRE(client.start_upload(0x6041, 0, 0, 50000, request));
  CHECK_FALSE(client.start_upload(0x6064, 0, 0, 50000, request));
}

TEST_CASE("no answer ends the request exactly at its deadline", "[sdo]") {
  SdoClient client(0x0C);
  CanFrame request;
  REQUIRE(client.start_upload(0x6041, 0, 1000, 50000, request));
  CanFrame abort;
  CHECK_FALSE(client.check_timeout(50999, abort));
  CHECK(client.pending());
  REQUIRE(client.check_timeout(51000, abort));
  REQUIRE(client.finished());
  CHECK(client.take_result().error == SdoError::Timeout);
  // The server is told: abort 0x05040000 "SDO protocol timed out" for 0x6041/00.
  CHECK(candump_text(abort) == "60C#8041600000000405");
}

TEST_CASE("a late answer to a timed-out request is dropped, also while the next one waits", "[sdo]") {
  SdoClient client(0x0C);
  CanFrame request;
  CanFrame abort;
  REQUIRE(client.start_upload(0x6064, 0, 0, 50000, request));
  REQUIRE(client.check_timeout(50000, abort));
  client.take_result();
  CHECK(client.on_response(frame_from_text("58C#4364600010270000")) == SdoAnswer::Late);  // nothing pending
  REQUIRE(client.start_upload(0x6041, 0, 60000, 50000, request));
  CHECK(client.on_response(frame_from_text("58C#4364600010270000")) == SdoAnswer::Late);
  CHECK(client.pending());  // still waiting for the statusword
  const SdoResult r = answer(client, "58C#4B41600037060000");
  CHECK(r.value == 0x0637);
}

TEST_CASE("an abandoned request is waited for and its answer dropped before the next starts", "[sdo]") {
  SdoClient client(0x0C);
  CanFrame request;
  REQUIRE(client.start_upload(0x6041, 0, 0, 50000, request));
  client.abandon();
  CHECK(client.pending());
  CHECK_FALSE(client.start_download(0x6040, 0, 0x010F, 2, 10, 50000, request));  // one in flight
  CHECK(client.on_response(frame_from_text("58C#4B41600037060000")) == SdoAnswer::Late);
  CHECK_FALSE(client.pending());
  CHECK_FALSE(client.finished());
  REQUIRE(client.start_download(0x6040, 0, 0x010F, 2, 10, 50000, request));
  CHECK(answer(client, "58C#6040600000000000").error == SdoError::None);
}

TEST_CASE("an abandoned request that times out is aborted and forgotten", "[sdo]") {
  SdoClient client(0x0C);
  CanFrame request;
  CanFrame abort;
  REQUIRE(client.start_download(0x607A, 0, 1000, 4, 0, 50000, request));
  client.abandon();
  REQUIRE(client.check_timeout(50000, abort));
  CHECK(candump_text(abort) == "60C#807A600000000405");
  CHECK_FALSE(client.pending());
  CHECK_FALSE(client.finished());
}

TEST_CASE("short answers of signed objects are sign-extended", "[sdo]") {
  SdoClient client(0x0C);
  CanFrame request;
  REQUIRE(client.start_upload(0x6064, 0, 0, 50000, request));
  SdoResult r = answer(client, "58C#4B64600030F80000");  // 2 bytes: 0xF830
  CHECK(r.value == 0xF830);
  CHECK(signed_value(r) == -2000);
  REQUIRE(client.start_upload(0x6061, 0, 0, 50000, request));
  r = answer(client, "58C#4F616000FF000000");  // 1 byte: -1
  CHECK(signed_value(r) == -1);
  REQUIRE(client.start_upload(0x6064, 0, 0, 50000, request));
  r = answer(client, "58C#4364600030F8FFFF");
  CHECK(signed_value(r) == -2000);
}

TEST_CASE("wrong answers end the request with named errors", "[sdo]") {
  SdoClient client(0x0C);
  CanFrame request;
  SECTION("abort with its code") {
    REQUIRE(client.start_download(0x6073, 0, 500, 2, 0, 50000, request));
    const SdoResult r = answer(client, "58C#8073600000000206");
    CHECK(r.error == SdoError::Abort);
    CHECK(r.abort_code == SdoAbortCode::NoSuchObject);
  }
  SECTION("an abort for another object is no abort of ours") {
    REQUIRE(client.start_download(0x6073, 0, 500, 2, 0, 50000, request));
    CHECK(answer(client, "58C#8081600000000206").error == SdoError::WrongObject);
  }
  SECTION("wrong echoed index") {
    REQUIRE(client.start_upload(0x6061, 0, 0, 50000, request));
    CHECK(answer(client, "58C#4F62600001000000").error == SdoError::WrongObject);
  }
  SECTION("wrong echoed sub-index") {
    REQUIRE(client.start_download(0x1016, 1, 0x7F00FA, 4, 0, 50000, request));
    CHECK(answer(client, "58C#6016100200000000").error == SdoError::WrongObject);
  }
  SECTION("short DLC is not read") {
    REQUIRE(client.start_upload(0x6041, 0, 0, 50000, request));
    CHECK(answer(client, "58C#4B416000").error == SdoError::MalformedResponse);
  }
  SECTION("a download answered like an upload") {
    REQUIRE(client.start_download(0x6040, 0, 6, 2, 0, 50000, request));
    CHECK(answer(client, "58C#4B40600006000000").error == SdoError::UnexpectedCommand);
  }
  SECTION("an upload answered like a download") {
    REQUIRE(client.start_upload(0x6041, 0, 0, 50000, request));
    CHECK(answer(client, "58C#6041600000000000").error == SdoError::UnexpectedCommand);
  }
  SECTION("a segmented upload is refused") {
    REQUIRE(client.start_upload(0x1008, 0, 0, 50000, request));
    CHECK(answer(client, "58C#4108100010000000").error == SdoError::UnsupportedTransfer);
  }
}

TEST_CASE("answers from other nodes and stray answers do not complete anything", "[sdo]") {
  SdoClient client(0x0C);
  CHECK(client.on_response(frame_from_text("58C#6017100000000000")) == SdoAnswer::Stray);  // nothing pending
  CanFrame request;
  REQUIRE(client.start_upload(0x6041, 0, 0, 50000, request));
  CHECK(client.on_response(frame_from_text("58D#4B41600037060000")) == SdoAnswer::Stray);  // node 13
  CHECK(client.pending());
  const SdoResult r = answer(client, "58C#4341600037060000");
  CHECK(r.size == 4);
  CHECK(r.value == 0x0637);
}
