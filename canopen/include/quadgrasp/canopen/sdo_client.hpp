#pragma once
// SDO client for expedited transfers (<= 4 bytes), one request at a time, stepped with time
// passed in. The caller sends the request frame it is handed and feeds back every frame seen on
// the server's response COB-ID; the client checks each answer the way a careful master must
// (DLC, echoed index and sub-index, abort, command specifier) and bounds the wait per request.
//
// One transfer in flight, always: a request the caller no longer wants is abandoned, not
// forgotten. The client keeps waiting for its answer (which it then drops) or its deadline, and
// only then accepts the next request. A request that times out is aborted towards the server
// (SDO abort 0x05040000) and remembered, so that its answer, should it still come, is
// recognised as late and dropped rather than taken for the answer to a later request.
// Limitation: SDO frames carry no transaction number; a late answer for the very object a new
// request asks again cannot be told from that request's own answer (docs/canopen.md).
#include <cstdint>

#include "quadgrasp/canopen/frames.hpp"
#include "quadgrasp/canopen/sdo_abort.hpp"

namespace quadgrasp::canopen {

enum class SdoError : std::uint8_t {
  None,
  Timeout,             // no answer within the request's timeout
  Abort,               // the server aborted (abort_code says why)
  MalformedResponse,   // the answer's DLC is not 8
  UnexpectedCommand,   // a command specifier that does not answer this request
  WrongObject,         // the answer (or abort) echoes another index or sub-index
  UnsupportedTransfer, // the server started a segmented transfer (objects > 4 bytes)
};

// "timeout", "abort", "malformed_response", ...
const char* sdo_error_name(SdoError error);

struct SdoResult {
  SdoError error = SdoError::None;
  std::uint16_t index = 0;
  std::uint8_t sub = 0;
  std::uint32_t value = 0;       // uploaded value (zero-extended), for uploads
  std::uint8_t size = 0;         // uploaded size in bytes (4 when the server did not say)
  SdoAbortCode abort_code{};     // for SdoError::Abort
};

// The uploaded value of a signed object: a short answer (size < 4) is sign-extended.
std::int32_t signed_value(const SdoResult& result);

// What a frame on the response COB-ID was to the client.
enum class SdoAnswer : std::uint8_t {
  Completed,  // it ended the pending request (successfully or not): take_result()
  Stray,      // no request it could answer (nothing pending, another node, not an SDO answer)
  Late,       // the answer to an abandoned or timed-out request: dropped
};

class SdoClient {
 public:
  explicit SdoClient(std::uint8_t node) : node_(node) {}

  // Each fills `request` with the frame to send and returns false when a request is still in
  // flight (abandoned ones included) or the size is not 1..4.
  bool start_download(std::uint16_t index, std::uint8_t sub, std::uint32_t value,
                      std::uint8_t size, std::uint64_t now_us, std::uint32_t timeout_us,
                      CanFrame& request);
  bool start_upload(std::uint16_t index, std::uint8_t sub, std::uint64_t now_us,
                    std::uint32_t timeout_us, CanFrame& request);

  SdoAnswer on_response(const CanFrame& frame);
  // Once the request in flight passed its deadline: ends it (Timeout, or dropped when it was
  // abandoned), fills `abort` with the SDO abort frame the caller must send, returns true.
  bool check_timeout(std::uint64_t now_us, CanFrame& abort);
  // The caller no longer wants the answer to the request in flight (see above).
  void abandon();
  // The request could not even be sent: there is no answer to wait for.
  void cancel();

  // A request is in flight (its answer or deadline is awaited), abandoned or not.
  bool pending() const { return phase_ == Phase::Waiting; }
  bool abandoned() const { return phase_ == Phase::Waiting && abandoned_; }
  bool finished() const { return phase_ == Phase::Finished; }
  // When the request in flight times out (meaningful while pending()).
  std::uint64_t deadline_us() const { return deadline_us_; }
  // The finished request's result; the client becomes idle.
  SdoResult take_result();

 private:
  // The bookkeeping every request starts with: what it asks, its deadline, waiting.
  void begin_request(std::uint16_t index, std::uint8_t sub, bool upload, std::uint64_t now_us,
                     std::uint32_t timeout_us);
  enum class Phase : std::uint8_t { Idle, Waiting, Finished };
  SdoAnswer finish(SdoError error);
  bool echoes_late(std::uint16_t index, std::uint8_t sub) const;
  void decode_upload(std::uint8_t command, std::uint32_t raw);

  std::uint8_t node_;
  Phase phase_ = Phase::Idle;
  bool upload_ = false;
  bool abandoned_ = false;
  std::uint64_t deadline_us_ = 0;
  SdoResult result_{};
  // The last request that timed out: its answer may still come.
  bool late_known_ = false;
  std::uint16_t late_index_ = 0;
  std::uint8_t late_sub_ = 0;
};

}  // namespace quadgrasp::canopen
