#include "plan_outcome.hpp"

#include "cli_error.hpp"

namespace quadgrasp::cli {
namespace {

const char* read_detail(host::PgmStatus status) {
  switch (status) {
    case host::PgmStatus::Ok: return "ok";
    case host::PgmStatus::CannotOpen: return "cannot_open";
    case host::PgmStatus::NotPgm: return "not_pgm";
    case host::PgmStatus::BadHeader: return "bad_header";
    case host::PgmStatus::BadMaxval: return "bad_maxval";
    case host::PgmStatus::TooLarge: return "frame_too_large";
    case host::PgmStatus::Truncated: return "truncated";
    case host::PgmStatus::BadSample: return "bad_sample";
  }
  return "bad_image";
}

// A live camera's failure, which has no file reader's status.
const char* capture_detail(hal::CaptureStatus status) {
  switch (status) {
    case hal::CaptureStatus::Ok: return "ok";
    case hal::CaptureStatus::EndOfStream: return "end_of_stream";
    case hal::CaptureStatus::FrameTooLarge: return "frame_too_large";
    case hal::CaptureStatus::BadFrame: return "bad_frame";
    case hal::CaptureStatus::DeviceError: return "device_error";
    case hal::CaptureStatus::Timeout: return "timeout";
  }
  return "camera_error";
}

}  // namespace

PlanOutcome outcome_of(const PlanRecord& record) {
  if (!record.read) {
    const bool file_failed = record.read_status != host::PgmStatus::Ok;
    return {"error",
            file_failed ? read_detail(record.read_status) : capture_detail(record.capture_status),
            kExitBadInput};
  }
  const Status status = record.result.status;
  const char* detail = status_name(status);
  switch (status) {
    case Status::Ok: return {"ok", detail, kExitGrasp};
    case Status::NoGrasp:
    case Status::PoolFull:
    case Status::BudgetSpent:
    case Status::BoundaryFull:
    case Status::PartsFull:
    case Status::CandidatesDropped: return {"no_grasp", detail, kExitNoGrasp};
    case Status::RunsFull: return {"no_part", detail, kExitNoGrasp};
    case Status::NoPart: return {"no_part", detail, kExitNoGrasp};
    case Status::PartClipped: return {"clipped", detail, kExitNoGrasp};
    case Status::FrameTooLarge:
    case Status::InvalidImage:
    case Status::InvalidConfig: return {"error", detail, kExitBadInput};
  }
  return {"error", detail, kExitBadInput};
}

}  // namespace quadgrasp::cli
