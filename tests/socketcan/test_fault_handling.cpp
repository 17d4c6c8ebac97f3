// What the master does about a fault besides stopping: stop() in every state, the drive's own
// account read and named (0x603F, 0x1001, 0x1003), paced fault resets escalating to a node
// reset, and EMCY judged by its error register and code class.
#include <catch2/catch.hpp>

#include "bus_bench.hpp"

using namespace quadgrasp;
using canopen::cia402::DriveState;
using hal::GripperFault;
using test::BusBench;
using test::contains;

namespace {

constexpr const char* kQuickStop = "60C#2B40600002000000";
constexpr const char* kFaultReset = "60C#2B40600080000000";

bool sent(const std::vector<std::string>& frames, const char* frame) {
  return std::find(frames.begin(), frames.end(), frame) != frames.end();
}

}  // namespace

TEST_CASE("stop() after a fault still stops a drive that keeps moving", "[fault]") {
  BusBench bench;
  canopen::MasterConfig config;
  REQUIRE(bench.bring_up());
  REQUIRE(bench.master->move(10.0f, 40.0f));
  bench.run_for(100);
  bench.sim.faults().abort_index = 0x6064;  // a protocol fault; the drive itself runs on
  bench.run_until_idle();
  REQUIRE(bench.master->state().fault == GripperFault::Protocol);
  bench.sim.faults().abort_index = 0;
  // Whatever the master did, stop() is heard: it is never ignored for lack of a reference.
  const std::size_t from = bench.seen_by_sim.size();
  bench.master->stop();
  bench.run_until_idle();
  const std::vector<std::string> after = bench.master_requests_since(from);
  CHECK(sent(after, kQuickStop));
  const float width = bench.sim.width_mm();
  bench.run_for(500);
  CHECK(bench.sim.width_mm() == Approx(width));
}

TEST_CASE("stop() during bring-up ends it and puts the drive in quick stop", "[fault]") {
  BusBench bench;
  bench.sim.power_on(bench.now_us);
  REQUIRE(bench.master->reference());
  bench.run_for(3);
  REQUIRE(bench.master->busy());
  const std::size_t from = bench.seen_by_sim.size();
  bench.master->stop();
  bench.run_until_idle();
  CHECK_FALSE(bench.master->state().referenced);
  CHECK(sent(bench.master_requests_since(from), kQuickStop));
  CHECK(bench.sim.drive_state() != DriveState::OperationEnabled);
}

TEST_CASE("stop() while idle and referenced halts and keeps the drive enabled", "[fault]") {
  BusBench bench;
  REQUIRE(bench.bring_up());
  const std::size_t from = bench.seen_by_sim.size();
  bench.master->stop();
  bench.run_until_idle();
  CHECK(sent(bench.master_requests_since(from), "60C#2B4060000F010000"));
  CHECK(bench.master->state().referenced);
  CHECK(bench.sim.drive_state() == DriveState::OperationEnabled);
}

TEST_CASE("on a fault the master reads 0x603F, 0x1001 and the newest 0x1003 entries and names them", "[fault]") {
  BusBench bench;
  REQUIRE(bench.bring_up());
  bench.sim.faults().emcy_during_move = 0x2310;
  REQUIRE(bench.master->move(20.0f, 40.0f));
  bench.run_until_idle();
  REQUIRE(bench.master->state().fault == GripperFault::DeviceFault);
  const std::vector<std::string> frames = bench.master_requests_since(0);
  CHECK(sent(frames, "60C#403F600000000000"));  // error code
  CHECK(sent(frames, "60C#4001100000000000"));  // error register
  CHECK(sent(frames, "60C#4003100000000000"));  // number of errors in the history
  CHECK(sent(frames, "60C#4003100100000000"));  // the newest
  const canopen::DriveDiagnosis& d = bench.master->diagnosis();
  CHECK(d.read);
  CHECK(d.error_code == 0x2310);
  CHECK(d.error_register == 0x03);
  REQUIRE(d.history_count >= 1);
  CHECK(d.history[0] == 0x2310);
  INFO(bench.master->error());
  CHECK(contains(bench.master->error(), "error code 0x2310 (continuous over-current)"));
  CHECK(contains(bench.master->error(), "error register 0x03 (generic, current)"));
  CHECK(contains(bench.master->error(), "history 0x00002310"));
}

TEST_CASE("fault resets wait for the drive between tries", "[fault]") {
  canopen::MasterConfig config;
  config.fault_reset_wait_ms = 100;
  BusBench bench({}, config);
  bench.sim.faults().boot_fault_resets = 2;
  REQUIRE(bench.bring_up());
  std::vector<std::uint64_t> resets;
  for (std::size_t i = 0; i < bench.seen_by_sim.size(); ++i)
    if (bench.seen_by_sim[i] == kFaultReset) resets.push_back(bench.seen_at_us[i]);
  REQUIRE(resets.size() == 3);
  CHECK(resets[1] - resets[0] >= 100000u);
  CHECK(resets[2] - resets[1] >= 100000u);
}

TEST_CASE("a fault that resets do not clear escalates once to an NMT reset node", "[fault]") {
  BusBench bench;
  bench.sim.faults().boot_fault_resets = 255;
  bench.sim.faults().fault_survives_node_reset = false;
  REQUIRE(bench.bring_up());
  CHECK(std::count(bench.seen_by_sim.begin(), bench.seen_by_sim.end(), "000#810C") == 1);
  CHECK(bench.sim.drive_state() == DriveState::OperationEnabled);
}

TEST_CASE("a fault that survives the node reset too ends in a named device fault", "[fault]") {
  BusBench bench;
  bench.sim.faults().boot_fault_resets = 255;
  bench.sim.faults().boot_fault_code = 0x4310;
  CHECK_FALSE(bench.bring_up());
  CHECK(std::count(bench.seen_by_sim.begin(), bench.seen_by_sim.end(), "000#810C") == 1);
  CHECK(std::count(bench.seen_by_sim.begin(), bench.seen_by_sim.end(), kFaultReset) == 6);
  CHECK(bench.master->state().fault == GripperFault::DeviceFault);
  CHECK(bench.master->state().fault_code == 0x4310);
  CHECK(contains(bench.master->error(), "stays in fault after 3 resets and an NMT reset node"));
}

TEST_CASE("an EMCY warning (error register 0) is reported, not fatal", "[fault]") {
  BusBench bench;
  REQUIRE(bench.bring_up());
  REQUIRE(bench.master->move(20.0f, 40.0f));
  bench.run_for(200);
  bench.sim.send_emcy(0x4310, 0x00);  // temperature high, no error active
  bench.run_until_idle();
  CHECK(bench.master->state().fault == GripperFault::None);
  CHECK(bench.sim.width_mm() == Approx(20.0f).margin(0.01));
  CHECK(bench.master->counters().emcy_warnings == 1);
  CHECK(contains(bench.master->warning(), "EMCY 0x4310 (drive over-temperature)"));
}

TEST_CASE("CAN communication warnings (0x8110, 0x8120, 0x8140) are warnings whatever the register", "[fault]") {
  BusBench bench;
  REQUIRE(bench.bring_up());
  REQUIRE(bench.master->move(20.0f, 40.0f));
  bench.run_for(100);
  bench.sim.send_emcy(0x8120, 0x11);  // error passive
  bench.run_until_idle();
  CHECK(bench.master->state().fault == GripperFault::None);
  CHECK(bench.master->counters().emcy_warnings == 1);
}

TEST_CASE("EMCY warnings can be made fatal", "[fault]") {
  canopen::MasterConfig config;
  config.emcy_warnings_fatal = true;
  BusBench bench({}, config);
  REQUIRE(bench.bring_up());
  REQUIRE(bench.master->move(20.0f, 40.0f));
  bench.run_for(100);
  bench.sim.send_emcy(0x4310, 0x00);
  bench.run_until_idle();
  CHECK(bench.master->state().fault == GripperFault::DeviceFault);
}
