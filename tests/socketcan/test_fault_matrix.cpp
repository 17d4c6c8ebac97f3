// The fault matrix: the real master against the real simulator over a socketpair, one failure
// at a time. Each case must end in its named error within its deadline (bus time), never hang.
#include <catch2/catch.hpp>

#include <cmath>
#include <optional>
#include <stdexcept>

#include "bus_bench.hpp"

using namespace quadgrasp;
using hal::GraspOutcome;
using hal::GripperFault;
using test::BusBench;
using test::grasp_of;

using test::contains;

TEST_CASE("bring-up reaches operation enabled and reports the jaw width", "[matrix]") {
  BusBench bench;
  REQUIRE(bench.bring_up());
  CHECK(bench.sim.drive_state() == canopen::cia402::DriveState::OperationEnabled);
  CHECK(bench.sim.nmt_state() == canopen::NmtState::Operational);
  CHECK(bench.master->state().width_mm == Approx(70.0f));
  CHECK(bench.master->state().fault == GripperFault::None);
}

TEST_CASE("bring-up puts the documented frames on the bus, in order", "[matrix]") {
  BusBench bench;
  REQUIRE(bench.bring_up());
  std::vector<std::string> requests;
  for (const std::string& f : bench.seen_by_sim)
    if (f.rfind("77F#", 0) != 0) requests.push_back(f);  // leave out our periodic heartbeat
  const std::vector<std::string> expected = {
      "000#820C",              // reset communication
      "60C#4000100000000000",  // device type: must be a CiA 402 drive
      "60C#2B17100032000000",  // drive heartbeat every 50 ms
      "60C#23161001FA007F00",  // drive watches node 0x7F, 250 ms
      "60C#2B07600003000000",  // on loss of us: quick stop
      "60C#230018018C010080",  // TPDO1 (0x18C) invalid while it is mapped
      "60C#2F001A0000000000",  // mapping count 0
      "60C#23001A0110004160",  // statusword, 16 bits
      "60C#23001A0220006460",  // position actual, 32 bits
      "60C#2F001A0002000000",  // 2 entries
      "60C#2F001802FF000000",  // event-driven
      "60C#2B00180332000000",  // inhibit 5 ms
      "60C#2B00180564000000",  // and at least every 100 ms
      "60C#230018018C010000",  // valid
      "60C#2381600080380100",  // profile velocity 80 mm/s = 80000 counts/s
      "60C#23836000E0930400",  // acceleration 300 mm/s^2
      "60C#23846000E0930400",  // deceleration
      "60C#2B736000E8030000",  // current limit 1000 per mille
      "60C#4061600000000000",  // which mode? (0 after power-on)
      "60C#2F60600001000000",  // profile position
      "60C#4061600000000000",  // check the mode took
      "000#010C",              // NMT start
      "60C#4041600000000000", "60C#2B40600006000000",  // shutdown
      "60C#4041600000000000", "60C#2B40600007000000",  // switch on
      "60C#4041600000000000", "60C#2B4060000F000000",  // enable operation
      "60C#4041600000000000", "60C#4064600000000000",  // enabled; read the position
  };
  CHECK(requests == expected);
  // And our own heartbeat, once the drive watches it.
  CHECK(std::count(bench.seen_by_sim.begin(), bench.seen_by_sim.end(), "77F#05") >= 1);
}

TEST_CASE("no answer at all: no boot-up within the boot timeout", "[matrix]") {
  BusBench bench;
  bench.sim_powered = false;
  REQUIRE(bench.master->reference());
  const std::uint64_t took = bench.run_until_idle();
  CHECK(bench.master->state().fault == GripperFault::CommTimeout);
  CHECK(took <= bench.master_config.boot_timeout_ms + 5);
  CHECK(contains(bench.master->error(), "no boot-up"));
}

TEST_CASE("no SDO answer: the first request times out at its deadline", "[matrix]") {
  BusBench bench;
  bench.sim.faults().silent_sdo = true;
  bench.sim.power_on(bench.now_us);
  REQUIRE(bench.master->reference());
  const std::uint64_t took = bench.run_until_idle();
  CHECK(bench.master->state().fault == GripperFault::CommTimeout);
  CHECK(took <= bench.master_config.sdo_timeout_ms + 10);
  CHECK(contains(bench.master->error(), "no SDO answer for 0x1000/00"));
}

TEST_CASE("SDO abort: named with its code and object", "[matrix]") {
  BusBench bench;
  bench.sim.faults().abort_index = 0x6073;
  bench.sim.faults().abort_code = 0x06090031;
  CHECK_FALSE(bench.bring_up());
  CHECK(bench.master->state().fault == GripperFault::Protocol);
  CHECK(bench.master->state().fault_code == 0x06090031);
  CHECK(contains(bench.master->error(), "0x6073/00: 0x06090031 value of parameter too high"));
}

TEST_CASE("an abort of the optional abort-connection object is tolerated", "[matrix]") {
  BusBench bench;
  bench.sim.faults().abort_index = 0x6007;
  CHECK(bench.bring_up());
}

TEST_CASE("wrong echoed index is a protocol error", "[matrix]") {
  BusBench bench;
  bench.sim.faults().wrong_echo_index = 0x6061;
  CHECK_FALSE(bench.bring_up());
  CHECK(bench.master->state().fault == GripperFault::Protocol);
  CHECK(contains(bench.master->error(), "0x6061/00 answer rejected: wrong_object"));
}

TEST_CASE("short DLC answer is not read and counted", "[matrix]") {
  BusBench bench;
  bench.sim.faults().short_dlc_index = 0x6041;
  CHECK_FALSE(bench.bring_up());
  CHECK(bench.master->state().fault == GripperFault::Protocol);
  CHECK(contains(bench.master->error(), "malformed_response"));
  CHECK(bench.master->counters().malformed == 1);
}

TEST_CASE("fault bit at bring-up: reset once, then enabled", "[matrix]") {
  BusBench bench;
  bench.sim.faults().boot_fault_resets = 1;  // the first reset fails, the second clears it
  REQUIRE(bench.bring_up());
  CHECK(bench.sim.drive_state() == canopen::cia402::DriveState::OperationEnabled);
  CHECK(std::count(bench.seen_by_sim.begin(), bench.seen_by_sim.end(), "60C#2B40600080000000") == 2);
  // Nothing of the fault lingers: a long grasp runs with heartbeats flowing.
  REQUIRE(bench.master->grasp(grasp_of(30.0f)));
  bench.run_until_idle();
  CHECK(bench.master->state().grasp == GraspOutcome::NoPart);
  CHECK(bench.master->state().fault == GripperFault::None);
}

TEST_CASE("fault bit that never clears: bounded tries, a node reset, bounded tries, then device fault", "[matrix]") {
  BusBench bench;
  bench.sim.faults().boot_fault_resets = 255;
  bench.sim.faults().boot_fault_code = 0x4310;
  CHECK_FALSE(bench.bring_up());
  CHECK(bench.master->state().fault == GripperFault::DeviceFault);
  CHECK(bench.master->state().fault_code == 0x4310);
  CHECK(contains(bench.master->error(), "stays in fault after 3 resets"));
  CHECK(std::count(bench.seen_by_sim.begin(), bench.seen_by_sim.end(), "60C#2B40600080000000") == 6);
}

TEST_CASE("EMCY during a move: device fault with the EMCY code, then recovery", "[matrix]") {
  BusBench bench;
  REQUIRE(bench.bring_up());
  bench.sim.faults().emcy_during_move = 0x2310;
  REQUIRE(bench.master->move(20.0f, 40.0f));
  const std::uint64_t took = bench.run_until_idle();
  CHECK(took < 100);  // 1 mm at 40 mm/s is 25 ms; the EMCY is seen at the next step
  CHECK(bench.master->state().fault == GripperFault::DeviceFault);
  CHECK(bench.master->state().fault_code == 0x2310);
  CHECK(contains(bench.master->error(), "EMCY 0x2310 (continuous over-current)"));
  CHECK_FALSE(bench.master->move(30.0f, 40.0f));  // refused until bring-up again

  bench.sim.faults().emcy_during_move = 0;
  REQUIRE(bench.master->reference());
  bench.run_until_idle();
  CHECK(bench.master->state().referenced);
  REQUIRE(bench.master->move(30.0f, 40.0f));
  bench.run_until_idle();
  CHECK(bench.master->state().fault == GripperFault::None);
  CHECK(bench.master->state().width_mm == Approx(30.0f).margin(0.01));
}

TEST_CASE("heartbeat lost mid-grasp: comm lost within the consumer time", "[matrix]") {
  BusBench bench;
  REQUIRE(bench.bring_up());
  bench.sim.faults().heartbeat_stops_when_moving = true;
  REQUIRE(bench.master->grasp(grasp_of(30.0f)));
  const std::uint64_t took = bench.run_until_idle();
  // The last heartbeat comes at most 25 ms in (1 mm at 40 mm/s), plus one period of 50 ms.
  CHECK(took <= 25u + 50u + bench.master_config.drive_heartbeat_timeout_ms + 2u);
  CHECK(took >= bench.master_config.drive_heartbeat_timeout_ms - 50u);  // last beat up to 50 ms before
  CHECK(bench.master->state().fault == GripperFault::CommLost);
  CHECK(contains(bench.master->error(), "no heartbeat for 150 ms; motion stopped"));
  CHECK(bench.master->state().grasp == GraspOutcome::Failed);
  CHECK_FALSE(bench.master->state().moving);
  CHECK_FALSE(bench.master->grasp(grasp_of(30.0f)));
  // The master asked the drive to quick-stop, and it did.
  bench.run_for(5);
  CHECK(bench.sim.drive_state() == canopen::cia402::DriveState::QuickStopActive);
  // Recovery is a new bring-up.
  REQUIRE(bench.master->reference());
  bench.run_until_idle();
  CHECK(bench.master->state().referenced);
}

TEST_CASE("the drive dies mid-grasp: the pending SDO times out first", "[matrix]") {
  BusBench bench;
  REQUIRE(bench.bring_up());
  bench.sim.faults().dies_when_moving = true;
  REQUIRE(bench.master->grasp(grasp_of(30.0f)));
  const std::uint64_t took = bench.run_until_idle();
  // About 10 ms of set-up requests, 25 ms of travel, then one SDO deadline.
  CHECK(took <= 10u + 25u + bench.master_config.sdo_timeout_ms + bench.master_config.poll_interval_ms + 2u);
  CHECK(took >= bench.master_config.sdo_timeout_ms);
  CHECK(bench.master->state().fault == GripperFault::CommTimeout);
  CHECK(bench.master->state().grasp == GraspOutcome::Failed);
}

TEST_CASE("heartbeat lost while idle: comm lost, set-points refused", "[matrix]") {
  BusBench bench;
  REQUIRE(bench.bring_up());
  bench.run_for(100);
  bench.sim_powered = false;  // the drive dies quietly
  const std::uint64_t before = bench.now_us;
  while (bench.master->state().fault == GripperFault::None && bench.now_us - before < 1000000) bench.tick();
  CHECK(bench.master->state().fault == GripperFault::CommLost);
  CHECK((bench.now_us - before) / 1000 <= bench.master_config.drive_heartbeat_timeout_ms + 2u);
  CHECK(contains(bench.master->error(), "no heartbeat for 150 ms"));
  CHECK_FALSE(bench.master->move(10.0f, 10.0f));
}

TEST_CASE("bus-off error frame: bus off fault during a move", "[matrix]") {
  BusBench bench;
  REQUIRE(bench.bring_up());
  REQUIRE(bench.master->move(10.0f, 40.0f));
  bench.run_for(100);
  struct can_frame error{};
  error.can_id = CAN_ERR_FLAG | CAN_ERR_BUSOFF;
  error.can_dlc = CAN_ERR_DLC;
  bench.inject(error);
  bench.run_for(2);
  CHECK(bench.master->state().fault == GripperFault::BusOff);
  CHECK_FALSE(bench.master->busy());
  CHECK(contains(bench.master->error(), "bus-off"));
}

TEST_CASE("error-passive and no-ACK frames are counted, not fatal", "[matrix]") {
  BusBench bench;
  REQUIRE(bench.bring_up());
  struct can_frame passive{};
  passive.can_id = CAN_ERR_FLAG | CAN_ERR_CRTL;
  passive.can_dlc = CAN_ERR_DLC;
  passive.data[1] = CAN_ERR_CRTL_TX_PASSIVE;
  bench.inject(passive);
  struct can_frame no_ack{};
  no_ack.can_id = CAN_ERR_FLAG | CAN_ERR_ACK;
  no_ack.can_dlc = CAN_ERR_DLC;
  bench.inject(no_ack);
  bench.run_for(5);
  CHECK(bench.master->counters().error_passive == 1);
  CHECK(bench.master->counters().no_ack == 1);
  CHECK(bench.master->state().fault == GripperFault::None);
}

TEST_CASE("frames from other nodes are counted and ignored", "[matrix]") {
  BusBench bench;
  bench.sim.power_on(bench.now_us);
  REQUIRE(bench.master->reference());
  for (int i = 0; i < 30; ++i) {
    bench.inject("58D#4B41600008020000");  // node 13's SDO answer for the statusword: fault!
    bench.inject("08D#1023010000000000");  // node 13's EMCY
    bench.inject("70D#00");                // node 13 boots
    bench.inject("18C#3706000000000000");  // a TPDO we did not configure
    bench.tick();
  }
  bench.run_until_idle();
  CHECK(bench.master->state().referenced);
  CHECK(bench.master->state().fault == GripperFault::None);
  CHECK(bench.master->counters().foreign == 120);
  // An extended-id frame that happens to carry our SDO id is not an SDO answer either.
  hal::CanFrame extended = test::frame_from_text("58C#4B41600008020000");
  extended.extended = true;
  struct can_frame record;
  socketcan::to_linux(extended, record);
  bench.inject(record);
  bench.run_for(2);
  CHECK(bench.master->counters().foreign == 121);
  CHECK(bench.master->state().fault == GripperFault::None);
}

TEST_CASE("a drive reboot (boot-up while operational) is comm lost", "[matrix]") {
  BusBench bench;
  REQUIRE(bench.bring_up());
  bench.sim.power_on(bench.now_us);
  bench.run_for(3);
  CHECK(bench.master->state().fault == GripperFault::CommLost);
  CHECK(contains(bench.master->error(), "boot-up"));
}

TEST_CASE("commands before bring-up, during it, or out of range are refused", "[matrix]") {
  BusBench bench;
  CHECK_FALSE(bench.master->move(10.0f, 10.0f));
  CHECK(bench.master->state().fault == GripperFault::NotReferenced);
  bench.sim.power_on(bench.now_us);
  REQUIRE(bench.master->reference());
  bench.tick();
  CHECK_FALSE(bench.master->grasp(grasp_of(30.0f)));
  CHECK(bench.master->state().fault == GripperFault::Busy);
  bench.run_until_idle();
  CHECK(bench.master->state().fault == GripperFault::None);
  CHECK_FALSE(bench.master->move(71.0f, 10.0f));
  CHECK(bench.master->state().fault == GripperFault::InvalidArgument);
  CHECK_FALSE(bench.master->grasp(hal::GraspRequest{30.0f, 10.0f, 1.5f, 1.0f, 1.0f, 1000}));
  CHECK(contains(bench.master->error(), "force 1.500"));
  REQUIRE(bench.master->move(10.0f, 40.0f));  // an argument error does not stick
  bench.run_until_idle();
  CHECK(bench.master->state().width_mm == Approx(10.0f).margin(0.01));
}

TEST_CASE("the simulated drive stops when the master falls silent", "[matrix]") {
  BusBench bench;
  REQUIRE(bench.bring_up());
  REQUIRE(bench.master->move(5.0f, 20.0f));
  bench.run_for(100);
  // The master process dies: nothing steps it any more, the drive's consumer time (250 ms) runs.
  for (int i = 0; i < 400; ++i) {
    bench.now_us += 1000;
    hal::CanFrame f;
    while (bench.sim_end.receive(f, 0) == hal::TransportStatus::Ok) bench.sim.on_frame(f, bench.now_us);
    bench.sim.step(bench.now_us);
    while (bench.sim.pop(f)) bench.sim_end.send(f, 0);
  }
  CHECK(bench.sim.drive_state() == canopen::cia402::DriveState::QuickStopActive);
  const float width = bench.sim.width_mm();
  CHECK(width > 5.0f);
  CHECK(width < 70.0f);
}

// ---------------------------------------------------------------------------------------------
// Every fault leaves the drive safe. A move from 70 to 10 mm at 40 mm/s is hit at 50 mm; the
// simulated jaws must stop within the stated distance of where they were when the fault came
// (40 mm/s times the detection time, plus one poll), the master must have sent the configured
// safe-state command (quick stop, controlword 0x0002) after the fault, and the fault must not
// be reported before that command was on the bus.
namespace {

constexpr const char* kQuickStop = "60C#2B40600002000000";

struct FaultWitness {
  float width_at_fault = 0;
  float width_after = 0;
  std::vector<std::string> sent_after;  // candump text of the master's frames after the fault
  bool safe_before_report = false;      // the quick stop was sent no later than the step that reported
  GripperFault fault = GripperFault::None;
};

template <class Inject>
FaultWitness fault_mid_move(BusBench& bench, Inject inject) {
  FaultWitness w;
  REQUIRE(bench.bring_up());
  REQUIRE(bench.master->move(10.0f, 40.0f));
  while (bench.sim.width_mm() > 50.0f && bench.master->busy()) bench.tick();
  w.width_at_fault = bench.sim.width_mm();
  const std::size_t from = bench.seen_by_sim.size();
  inject();
  for (int i = 0; i < 2000 && bench.master->state().fault == GripperFault::None; ++i) bench.tick();
  const std::uint64_t reported_us = bench.now_us;
  bench.run_until_idle();
  bench.run_for(300);
  // The drive reads the master's frames one tick after the master's step sent them.
  for (std::size_t i = from; i < bench.seen_by_sim.size(); ++i)
    if (bench.seen_by_sim[i] == kQuickStop && bench.seen_at_us[i] <= reported_us + 1000) w.safe_before_report = true;
  w.width_after = bench.sim.width_mm();
  w.sent_after = bench.master_requests_since(from);
  w.fault = bench.master->state().fault;
  return w;
}

void check_stopped(const FaultWitness& w, float within_mm) {
  std::string evidence;
  for (const std::string& f : w.sent_after) evidence += f + " ";
  INFO("frames the master sent after the fault: " << evidence);
  INFO("jaws at " << w.width_at_fault << " mm at the fault, " << w.width_after << " mm after");
  CHECK(w.safe_before_report);
  CHECK(std::find(w.sent_after.begin(), w.sent_after.end(), kQuickStop) != w.sent_after.end());
  CHECK(std::fabs(w.width_after - w.width_at_fault) <= within_mm);
}

}  // namespace

TEST_CASE("safe state: an EMCY from a drive that keeps running quick-stops it within 1 mm", "[matrix][safe]") {
  BusBench bench;
  const FaultWitness w = fault_mid_move(bench, [&] { bench.sim.send_emcy(0x4310, 0x09); });
  check_stopped(w, 1.0f);
  CHECK(w.fault == GripperFault::DeviceFault);
  CHECK(bench.sim.drive_state() == canopen::cia402::DriveState::QuickStopActive);
}

TEST_CASE("safe state: an SDO abort mid-move stops the jaws within 1 mm", "[matrix][safe]") {
  BusBench bench;
  const FaultWitness w = fault_mid_move(bench, [&] { bench.sim.faults().abort_index = 0x6064; });
  check_stopped(w, 1.0f);
  CHECK(w.fault == GripperFault::Protocol);
}

TEST_CASE("safe state: an SDO timeout mid-move stops the jaws within 3 mm", "[matrix][safe]") {
  BusBench bench;  // 50 ms without an answer at 40 mm/s is 2 mm, plus a poll
  const FaultWitness w = fault_mid_move(bench, [&] {
    bench.sim.faults().drop_answers_index = 0x6041;
    bench.sim.faults().drop_answers_count = 1;
  });
  check_stopped(w, 3.0f);
  CHECK(w.fault == GripperFault::CommTimeout);
}

TEST_CASE("safe state: a protocol error mid-move stops the jaws within 1 mm", "[matrix][safe]") {
  BusBench bench;
  const FaultWitness w = fault_mid_move(bench, [&] { bench.sim.faults().wrong_echo_index = 0x6041; });
  check_stopped(w, 1.0f);
  CHECK(w.fault == GripperFault::Protocol);
}

TEST_CASE("safe state: heartbeat loss mid-move stops the jaws within 9 mm", "[matrix][safe]") {
  BusBench bench;  // the last beat up to 50 ms before the loss, then 150 ms of silence: 8 mm
  const FaultWitness w = fault_mid_move(bench, [&] { bench.sim.faults().heartbeat_stops_when_moving = true; });
  check_stopped(w, 9.0f);
  CHECK(w.fault == GripperFault::CommLost);
}

TEST_CASE("safe state: bus-off mid-move stops the jaws within 1 mm once frames pass again", "[matrix][safe]") {
  BusBench bench;
  const FaultWitness w = fault_mid_move(bench, [&] {
    struct can_frame error{};
    error.can_id = CAN_ERR_FLAG | CAN_ERR_BUSOFF;
    error.can_dlc = CAN_ERR_DLC;
    bench.inject(error);
  });
  check_stopped(w, 1.0f);
  CHECK(w.fault == GripperFault::BusOff);
}

TEST_CASE("safe state: a grasp that times out is quick-stopped where the time ran out", "[matrix][safe]") {
  BusBench bench;
  REQUIRE(bench.bring_up());
  const std::size_t from = bench.seen_by_sim.size();
  REQUIRE(bench.master->grasp(grasp_of(30.0f, 500)));  // 70 -> 0 mm at 40 mm/s needs 1.75 s
  bench.run_until_idle();
  CHECK(bench.master->state().fault == GripperFault::MotionTimeout);
  const float at_timeout = bench.sim.width_mm();
  bench.run_for(500);
  CHECK(bench.sim.width_mm() == Approx(at_timeout).margin(0.05));
  CHECK(at_timeout > 40.0f);
  const std::vector<std::string> sent = bench.master_requests_since(from);
  CHECK(std::find(sent.begin(), sent.end(), kQuickStop) != sent.end());
}

TEST_CASE("safe state: halt then disable, when configured", "[matrix][safe]") {
  canopen::MasterConfig config;
  config.safe_stop = canopen::SafeStop::HaltThenDisable;
  BusBench bench({}, config);
  REQUIRE(bench.bring_up());
  REQUIRE(bench.master->move(10.0f, 40.0f));
  while (bench.sim.width_mm() > 50.0f) bench.tick();
  const float at_fault = bench.sim.width_mm();
  const std::size_t from = bench.seen_by_sim.size();
  bench.sim.send_emcy(0x4310, 0x09);
  bench.run_until_idle();
  bench.run_for(300);
  CHECK(bench.master->state().fault == GripperFault::DeviceFault);
  CHECK(bench.sim.width_mm() == Approx(at_fault).margin(1.0));
  CHECK(bench.sim.drive_state() == canopen::cia402::DriveState::ReadyToSwitchOn);
  const std::vector<std::string> sent = bench.master_requests_since(from);
  const auto halt = std::find(sent.begin(), sent.end(), "60C#2B4060000F010000");
  REQUIRE(halt != sent.end());
  CHECK(std::find(halt, sent.end(), "60C#2B40600006000000") != sent.end());  // then Shutdown
}
