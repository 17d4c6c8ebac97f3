// How the master judges an EMCY (see emcy.hpp): by its code class and its error register.
#include "quadgrasp/canopen/emcy.hpp"

namespace quadgrasp::canopen {

EmcySeverity judge_emcy(const Emcy& emcy) {
  switch (emcy.error_code) {
    case emcy_code::ErrorReset: return EmcySeverity::Reset;
    case emcy_code::CanOverrun:
    case emcy_code::CanErrorPassive:
    case emcy_code::CanRecoveredFromBusOff: return EmcySeverity::Warning;
    default: return emcy.error_register == 0 ? EmcySeverity::Warning : EmcySeverity::Fault;
  }
}

}  // namespace quadgrasp::canopen
