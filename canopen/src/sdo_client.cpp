// Expedited SDO client. The order of the checks matters: an answer of the wrong length is not
// read at all; then the echoed object decides whose answer it is (a late one is dropped, one
// for another object is wrong, aborts included); only then do abort and specifier count.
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

std::int32_t signed_value(const SdoResult& result) {
  if (result.size == 0 || result.size >= 4) return static_cast<std::int32_t>(result.value);
  const unsigned bits = 8u * result.size;
  const std::uint32_t sign = 1u << (bits - 1);
  const std::uint32_t value = result.value & ((1u << bits) - 1);
  return static_cast<std::int32_t>((value ^ sign) - sign);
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
  abandoned_ = false;
  deadline_us_ = now_us + timeout_us;
  phase_ = Phase::Waiting;
}

bool SdoClient::echoes_late(std::uint16_t index, std::uint8_t sub) const {
  return late_known_ && index == late_index_ && sub == late_sub_;
}

SdoAnswer SdoClient::on_response(const CanFrame& frame) {
  if (frame.error || frame.rtr || frame.extended || frame.id != sdo_response_cob_id(node_)) {
    return SdoAnswer::Stray;
  }
  const bool has_object = frame.dlc >= 4;
  const std::uint16_t index = has_object ? read_u16_le(&frame.data[1]) : 0;
  const std::uint8_t sub = has_object ? frame.data[3] : 0;
  const bool ours = phase_ == Phase::Waiting && has_object && index == result_.index && sub == result_.sub;
  if (!ours && has_object && echoes_late(index, sub)) return SdoAnswer::Late;
  if (phase_ != Phase::Waiting) return SdoAnswer::Stray;
  if (frame.dlc != 8) return finish(SdoError::MalformedResponse);
  if (!ours) return finish(SdoError::WrongObject);
  const std::uint8_t command = frame.data[0];
  if (command == sdo_cs::Abort) {
    result_.abort_code = static_cast<SdoAbortCode>(read_u32_le(&frame.data[4]));
    return finish(SdoError::Abort);
  }
  if (!upload_) return finish(command == sdo_cs::DownloadResponse ? SdoError::None : SdoError::UnexpectedCommand);
  if ((command & 0xE0) != 0x40) return finish(SdoError::UnexpectedCommand);  // scs = 2: upload response
  if ((command & 0x02) == 0) return finish(SdoError::UnsupportedTransfer);    // e = 0: segmented
  decode_upload(command, read_u32_le(&frame.data[4]));
  return finish(SdoError::None);
}

void SdoClient::decode_upload(std::uint8_t command, std::uint32_t raw) {
  if (command & 0x01) {
    result_.size = static_cast<std::uint8_t>(4 - ((command >> 2) & 0x3));
    result_.value = result_.size == 4 ? raw : raw & ((1u << (8 * result_.size)) - 1);
  } else {
    result_.size = 4;
    result_.value = raw;
  }
}

bool SdoClient::check_timeout(std::uint64_t now_us, CanFrame& abort) {
  if (phase_ != Phase::Waiting || now_us < deadline_us_) return false;
  abort = sdo_abort_request(node_, result_.index, result_.sub, static_cast<std::uint32_t>(SdoAbortCode::Timeout));
  late_known_ = true;
  late_index_ = result_.index;
  late_sub_ = result_.sub;
  finish(SdoError::Timeout);
  return true;
}

void SdoClient::abandon() {
  if (phase_ == Phase::Waiting) {
    abandoned_ = true;
  } else {
    phase_ = Phase::Idle;  // a finished result nobody took is dropped too
  }
}

void SdoClient::cancel() { phase_ = Phase::Idle; }

SdoResult SdoClient::take_result() {
  phase_ = Phase::Idle;
  return result_;
}

SdoAnswer SdoClient::finish(SdoError error) {
  result_.error = error;
  if (abandoned_) {
    phase_ = Phase::Idle;
    abandoned_ = false;
    return SdoAnswer::Late;
  }
  phase_ = Phase::Finished;
  return SdoAnswer::Completed;
}

}  // namespace quadgrasp::canopen
