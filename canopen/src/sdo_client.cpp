// Expedited SDO client. The order of the checks matters: an answer of the wrong length is not
// read at all, an abort is reported as such whatever it echoes, and only an answer for this
// very object with the right specifier completes the request successfully.
#include "quadgrasp/canopen/sdo_client.hpp"

#include "quadgrasp/canopen/cob_id.hpp"

namespace quadgrasp::canopen {

const char* sdo_error_name(SdoError error) {
  switch (error) {
    case SdoError::None: return "none";
    case SdoError::Timeout: return "timeout";
    case SdoError::Abort: return "abort";
    case SdoError::MalformedResponse: return "malformed_response";
    case SdoError::UnexpectedCommand: return "unexpected_command";
    case SdoError::WrongObject: return "wrong_object";
    case SdoError::UnsupportedTransfer: return "unsupported_transfer";
  }
  return "unknown";
}

bool SdoClient::start_download(std::uint16_t index, std::uint8_t sub, std::uint32_t value,
                               std::uint8_t size, std::uint64_t now_us, std::uint32_t timeout_us,
                               CanFrame& request) {
  if (phase_ == Phase::Waiting || size < 1 || size > 4) return false;
  request = sdo_download_request(node_, index, sub, value, size);
  begin_request(index, sub, false, now_us, timeout_us);
  return true;
}

bool SdoClient::start_upload(std::uint16_t index, std::uint8_t sub, std::uint64_t now_us,
                             std::uint32_t timeout_us, CanFrame& request) {
  if (phase_ == Phase::Waiting) return false;
  request = sdo_upload_request(node_, index, sub);
  begin_request(index, sub, true, now_us, timeout_us);
  return true;
}

void SdoClient::begin_request(std::uint16_t index, std::uint8_t sub, bool upload,
                              std::uint64_t now_us, std::uint32_t timeout_us) {
  result_ = SdoResult{};
  result_.index = index;
  result_.sub = sub;
  upload_ = upload;
  deadline_us_ = now_us + timeout_us;
  phase_ = Phase::Waiting;
}

bool SdoClient::on_response(const CanFrame& frame) {
  if (phase_ != Phase::Waiting || frame.error || frame.rtr || frame.extended ||
      frame.id != sdo_response_cob_id(node_)) {
    return false;
  }
  if (frame.dlc != 8) {
    finish(SdoError::MalformedResponse);
    return true;
  }
  const std::uint8_t command = frame.data[0];
  if (command == sdo_cs::Abort) {
    result_.abort_code = read_u32_le(&frame.data[4]);
    finish(SdoError::Abort);
    return true;
  }
  if (read_u16_le(&frame.data[1]) != result_.index || frame.data[3] != result_.sub) {
    finish(SdoError::WrongObject);
    return true;
  }
  if (!upload_) {
    finish(command == sdo_cs::DownloadResponse ? SdoError::None : SdoError::UnexpectedCommand);
    return true;
  }
  if ((command & 0xE0) != 0x40) {  // scs = 2: upload response
    finish(SdoError::UnexpectedCommand);
    return true;
  }
  if ((command & 0x02) == 0) {  // e = 0: the server wants a segmented transfer
    finish(SdoError::UnsupportedTransfer);
    return true;
  }
  const std::uint32_t raw = read_u32_le(&frame.data[4]);
  if (command & 0x01) {
    result_.size = static_cast<std::uint8_t>(4 - ((command >> 2) & 0x3));
    result_.value = result_.size == 4 ? raw : raw & ((1u << (8 * result_.size)) - 1);
  } else {
    result_.size = 4;
    result_.value = raw;
  }
  finish(SdoError::None);
  return true;
}

void SdoClient::check_timeout(std::uint64_t now_us) {
  if (phase_ == Phase::Waiting && now_us >= deadline_us_) finish(SdoError::Timeout);
}

void SdoClient::cancel() { phase_ = Phase::Idle; }

SdoResult SdoClient::take_result() {
  phase_ = Phase::Idle;
  return result_;
}

void SdoClient::finish(SdoError error) {
  result_.error = error;
  phase_ = Phase::Finished;
}

}  // namespace quadgrasp::canopen
