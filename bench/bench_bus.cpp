// Bus time of one control step on the real ALPHA's bus: one SYNC_WRITE of
// the 21 goal positions and one SYNC_READ of the 18 leg positions, through
// scarab's serial port and bus code, against the emulator with its replies
// delayed as a wire at 1 Mbaud and 3 Mbaud would (10 bits per byte, return
// delay 0 as on the lab's robot).
//   build/bin/bench_bus
// Compare real_time per iteration with the control period (16.7 ms); the
// counter wire_ms is the bytes' own time on the wire at that rate.
#include <benchmark/benchmark.h>

#include <chrono>

#include "config/robot_yaml.hpp"
#include "core/robot_description.hpp"
#include "hw/bus_emulator.hpp"
#include "hw/dynamixel_bus.hpp"
#include "hw/dynamixel_robot.hpp"
#include "hw/realtime_clock.hpp"
#include "hw/serial_port.hpp"

namespace {

using namespace scarab;

void BM_ControlStepBusTime(benchmark::State& state) {
  const long baud = state.range(0);
  hw::PtyBusEmulator emulator(baud);
  const RobotDescription robot = alpha_robot_description();
  emulator.with([&](hw::BusEmulator& e) {
    hw::add_robot_servos(e, robot);
    return 0;
  });
  hw::SerialPort port(emulator.device(), baud);
  hw::WallClock clock;
  hw::DynamixelBus bus(port, hw::BusOptions{std::chrono::milliseconds(50), 1, {}}, clock);
  hw::DynamixelRobot plant(bus, robot, nullptr, false, clock);
  JointArray goals{};
  for (std::size_t k = 0; k < robot.leg_joint_count(); ++k) goals[k] = 0.5 * (robot.leg_servos[k].min_rad + robot.leg_servos[k].max_rad);
  long bytes = 0;
  for (auto _ : state) {
    const long before = bus.stats().bytes_sent + bus.stats().bytes_received;
    plant.write(goals);
    benchmark::DoNotOptimize(plant.read_leg_angles());
    bytes = bus.stats().bytes_sent + bus.stats().bytes_received - before;
  }
  state.counters["bytes"] = static_cast<double>(bytes);
  state.counters["wire_ms"] = 1e3 * hw::wire_time_s(bytes, baud);
  state.counters["timeouts"] = static_cast<double>(bus.stats().timeouts);
}
BENCHMARK(BM_ControlStepBusTime)->Arg(1000000)->Arg(3000000)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
