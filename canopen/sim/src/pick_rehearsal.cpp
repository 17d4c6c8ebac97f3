#include "quadgrasp/gripper_sim/pick_rehearsal.hpp"

#include <cmath>

#include "quadgrasp/canopen/cob_id.hpp"

namespace quadgrasp::gripper_sim {
namespace {

// Longer than any action of a parallel gripper: past it the rehearsal reports a hang.
constexpr std::uint64_t kActionLimitUs = 130ull * 1000 * 1000;

// One transcript line, formatted without the C library: the firmware has no printf that
// works without a heap, and the host must print the very same characters.
class Line {
 public:
  Line& text(const char* s) {
    while (*s != '\0') put(*s++);
    return *this;
  }
  Line& number(unsigned long value, int width = 0) {
    char digits[24];
    int count = 0;
    do {
      digits[count++] = static_cast<char>('0' + value % 10);
      value /= 10;
    } while (value != 0);
    for (int pad = width - count; pad > 0; --pad) put(' ');
    while (count > 0) put(digits[--count]);
    return *this;
  }
  Line& hex(unsigned long value, int digits) {
    for (int shift = (digits - 1) * 4; shift >= 0; shift -= 4) put("0123456789ABCDEF"[(value >> shift) & 0xF]);
    return *this;
  }
  // A value with `decimals` digits after the point, rounded half away from zero.
  Line& fixed(float value, int decimals) {
    long scale = 1;
    for (int i = 0; i < decimals; ++i) scale *= 10;
    long scaled = std::lround(value * static_cast<float>(scale));
    if (scaled < 0) {
      put('-');
      scaled = -scaled;
    }
    number(static_cast<unsigned long>(scaled / scale));
    put('.');
    long rest = scaled % scale;
    for (long unit = scale / 10; unit > 0; unit /= 10) {
      put(static_cast<char>('0' + rest / unit));
      rest %= unit;
    }
    return *this;
  }
  Line& frame(const hal::CanFrame& f) {
    hex(f.id, 3).put('#');
    for (int i = 0; i < f.dlc && i < 8; ++i) hex(f.data[i], 2);
    return *this;
  }
  const char* c_str() const { return text_; }

 private:
  Line& put(char c) {
    if (length_ + 1 < sizeof text_) {
      text_[length_++] = c;
      text_[length_] = '\0';
    }
    return *this;
  }
  char text_[160] = "";
  unsigned length_ = 0;
};

}  // namespace

PickRehearsal::PickRehearsal(const canopen::MasterConfig& master, const SimConfig& drive)
    : drive_(drive), master_(bus_.master_end(), master), drive_node_(drive.node) {}

void PickRehearsal::on_frame(Station sender, const hal::CanFrame& frame) {
  if (master_gone_ && sender == Station::Device && frame.id == canopen::emcy_cob_id(drive_node_)) ++emcy_after_exit_;
  Line line;
  line.number(static_cast<unsigned long>(now_us_ / 1000), 7).text(" ms ");
  line.text(sender == Station::Master ? "master " : "drive  ").frame(frame);
  transcript_->line(line.c_str());
}

void PickRehearsal::tick(bool master_present) {
  now_us_ += 1000;
  hal::CanFrame frame;
  while (bus_.device_end().receive(frame, 0) == hal::TransportStatus::Ok) drive_.on_frame(frame, now_us_);
  drive_.step(now_us_);
  while (drive_.pop(frame)) bus_.device_end().send(frame, 0);
  if (master_present) {
    master_.step(now_us_);
  } else {
    while (bus_.master_end().receive(frame, 0) == hal::TransportStatus::Ok) {
    }  // the bus still delivers; nobody reads
  }
}

bool PickRehearsal::finish(bool accepted, const char* step) {
  if (!accepted) {
    Line line;
    line.number(static_cast<unsigned long>(now_us_ / 1000), 7).text(" ms ").text(step).text(" refused: ");
    line.text(hal::fault_name(master_.state().fault));
    transcript_->line(line.c_str());
    return false;
  }
  const std::uint64_t start = now_us_;
  while (master_.busy() && now_us_ - start < kActionLimitUs) tick(true);
  const hal::GripperState state = master_.state();
  if (!master_.busy() && state.fault == hal::GripperFault::None) return true;
  Line line;
  line.number(static_cast<unsigned long>(now_us_ / 1000), 7).text(" ms ").text(step).text(" failed: ");
  line.text(master_.busy() ? "did not finish" : hal::fault_name(state.fault)).text(" code 0x").hex(state.fault_code, 8);
  transcript_->line(line.c_str());
  return false;
}

void PickRehearsal::write_step(const char* step, float width_mm) {
  Line line;
  line.number(static_cast<unsigned long>(now_us_ / 1000), 7).text(" ms step ").text(step);
  if (width_mm >= 0) line.text(" ").fixed(width_mm, 2).text(" mm");
  transcript_->line(line.c_str());
}

void PickRehearsal::write_outcome(const RehearsalOutcome& outcome) {
  Line grasp;
  grasp.number(static_cast<unsigned long>(now_us_ / 1000), 7).text(" ms outcome: grasp ");
  grasp.text(hal::outcome_name(outcome.state.grasp)).text(" at ").fixed(outcome.state.width_mm, 2).text(" mm, fault ");
  grasp.text(hal::fault_name(outcome.state.fault));
  transcript_->line(grasp.c_str());
  Line after;
  after.number(static_cast<unsigned long>(now_us_ / 1000), 7).text(" ms after exit: drive ");
  after.text(canopen::cia402::drive_state_name(outcome.drive_after_exit)).text(", jaws at ");
  after.fixed(outcome.jaws_after_exit_mm, 2).text(" mm, ").number(outcome.emcy_after_exit).text(" EMCY");
  transcript_->line(after.c_str());
  transcript_->line(outcome.completed ? "end: completed" : "end: NOT completed");
}

RehearsalOutcome PickRehearsal::run(const RehearsedPick& pick, TranscriptSink& transcript) {
  transcript_ = &transcript;
  bus_.set_witness(this);
  Line header;
  header.text("rehearsal: open ").fixed(pick.approach_width_mm, 2).text(" mm, grasp ").fixed(pick.grasp.width_mm, 2);
  header.text(" mm at ").fixed(pick.grasp.speed_mm_s, 2).text(" mm/s, force ").fixed(pick.grasp.force_limit, 3);
  header.text(", on exit ").text(canopen::exit_policy_name(pick.on_exit));
  transcript.line(header.c_str());

  RehearsalOutcome outcome;
  drive_.power_on(now_us_);
  write_step("bring-up", -1);
  bool ok = finish(master_.reference(), "bring-up");
  if (ok) {
    write_step("open", pick.approach_width_mm);
    ok = finish(master_.move(pick.approach_width_mm, pick.grasp.speed_mm_s), "open");
  }
  if (ok) {
    write_step("grasp", pick.grasp.width_mm);
    ok = finish(master_.grasp(pick.grasp), "grasp");
  }
  outcome.state = master_.state();
  write_step(pick.on_exit == canopen::ExitPolicy::Hold ? "leave hold" : "leave release",
             pick.on_exit == canopen::ExitPolicy::Hold ? -1.0f : pick.release_width_mm);
  // Leaving is rehearsed whatever came before: a faulted pick ends its session too.
  const bool left = finish(master_.leave(pick.on_exit, pick.release_width_mm, pick.grasp.speed_mm_s), "leave");
  write_step("exit: the master is gone", -1);
  master_gone_ = true;
  for (std::uint32_t ms = 0; ms < pick.after_exit_ms; ++ms) tick(false);
  outcome.completed = ok && left;
  outcome.drive_after_exit = drive_.drive_state();
  outcome.jaws_after_exit_mm = drive_.width_mm();
  outcome.emcy_after_exit = emcy_after_exit_;
  write_outcome(outcome);
  bus_.set_witness(nullptr);
  transcript_ = nullptr;
  return outcome;
}

}  // namespace quadgrasp::gripper_sim
