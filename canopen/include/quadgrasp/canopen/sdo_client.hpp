#pragma once
// SDO client for expedited transfers (<= 4 bytes), one request at a time, stepped with time
// passed in. The caller sends the request frame it is handed and feeds back every frame seen on
// the server's response COB-ID; the client checks each answer the way a careful master must
// (DLC, command specifier, echoed index and sub-index, abort) and bounds the wait per request.
#include <cstdint>

#include "quadgrasp/canopen/frames.hpp"

namespace quadgrasp::canopen {

enum class SdoError : std::uint8_t {
  None,
  Timeout,             // no answer within the request's timeout
  Abort,               // the server aborted (abort_code says why)
  MalformedResponse,   // the answer's DLC is not 8
  UnexpectedCommand,   // a command specifier that does not answer this request
  WrongObject,         // the answer echoes another index or sub-index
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
  std::uint32_t abort_code = 0;  // for SdoError::Abort
};

class SdoClient {
 public:
  explicit SdoClient(std::uint8_t node) : node_(node) {}

  // Each fills `request` with the frame to send and returns false when a request is still
  // pending (one at a time) or the size is not 1..4.
  bool start_download(std::uint16_t index, std::uint8_t sub, std::uint32_t value,
                      std::uint8_t size, std::uint64_t now_us, std::uint32_t timeout_us,
                      CanFrame& request);
  bool start_upload(std::uint16_t index, std::uint8_t sub, std::uint64_t now_us,
                    std::uint32_t timeout_us, CanFrame& request);

  // A frame from the server's response COB-ID. Returns true when it completed the pending
  // request (successfully or not); false when no request was pending (a stray answer).
  bool on_response(const CanFrame& frame);
  // Completes the pending request with Timeout once its deadline passed.
  void check_timeout(std::uint64_t now_us);
  // Forgets the pending request (its late answer, if any, will be a stray).
  void cancel();

  bool pending() const { return phase_ == Phase::Waiting; }
  bool finished() const { return phase_ == Phase::Finished; }
  // When the pending request times out (meaningful while pending()).
  std::uint64_t deadline_us() const { return deadline_us_; }
  // The finished request's result; the client becomes idle.
  SdoResult take_result();

 private:
  // The bookkeeping every request starts with: what it asks, its deadline, waiting.
  void begin_request(std::uint16_t index, std::uint8_t sub, bool upload, std::uint64_t now_us,
                     std::uint32_t timeout_us);
  enum class Phase : std::uint8_t { Idle, Waiting, Finished };
  void finish(SdoError error);

  std::uint8_t node_;
  Phase phase_ = Phase::Idle;
  bool upload_ = false;
  std::uint64_t deadline_us_ = 0;
  SdoResult result_{};
};

}  // namespace quadgrasp::canopen
