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

}  // namespace

PlanOutcome outcome_of(const PlanRecord& record) {
  if (!record.read) return {"error", read_detail(record.read_status), kExitBadInput};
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
