// Example firmware: the project's flat-circular-still-air case, its numbers
// compiled in (drop_case.hpp is generated from the case file at build time),
// flown at 100 Hz on a Cortex-M, the CSV of MODEL.md section 7 printed over
// semihosting, exit status 0 on success.
//
// The wind comes the way flight software gets it: an anemometer (simulated)
// sends NMEA 0183 MWV sentences over a 4800 baud UART (simulated, a FIFO),
// the firmware drains the bytes every step into the NMEA sensor backend, and
// the simulator reads it through the checked port::SensorWind adapter. The case is
// still air, so the sensor reports calm, and the trajectory must be the host
// CLI's still-air run (CI compares them).
//
// After the CSV, lines starting with '#' report the cost per step measured
// with SysTick (under QEMU's -icount shift=0: 1 ns per instruction) and the
// stack high-water mark of step() (stack painting).
#include <cstdint>
#include <cstdio>
#include <cstring>

#include "case_structs.hpp"
#include "chutedyn/chutedyn.hpp"
#include "chutedyn/port/cortex_m/systick.h"
#include "chutedyn/port/nmea_mwv.h"
#include "chutedyn/port/sensor_wind.hpp"
#include "chutedyn/port/sim_uart.h"
#include "csv_row.hpp"

namespace {

using S = chutedyn::Real;
using Wind = chutedyn::port::SensorWind<S>;

// Static storage: the simulator is the firmware's largest object and does not
// belong on the stack.
chutedyn::Simulator<S, Wind> g_sim;
chutedyn_nmea_wind_sensor g_anemometer;
chutedyn_sim_uart g_uart;

constexpr S c(double x) {
  return static_cast<S>(x);
}

void print_row(double t) {
  drop_case::print_csv_row(t, g_sim);
}

// Stack painting: fill the 16 KiB below the current stack pointer with a
// pattern (or less, down to the end of the program's data and bss, on a
// part with little RAM: picolibc's linker-script symbol __end), run a
// step, and find the deepest word overwritten. No interrupt uses this
// stack (SysTick runs without its interrupt).
constexpr std::uint32_t kPaint = 0xC0FFEE11u;
constexpr std::uintptr_t kPaintBytes = 16 * 1024;
constexpr std::uintptr_t kPaintGap = 64;  // clear of this frame's calls
extern "C" char __end[];                  // NOLINT: the linker script's name

inline std::uintptr_t stack_pointer() {
  std::uintptr_t sp;
  __asm__ volatile("mov %0, sp" : "=r"(sp));
  return sp;
}

std::uintptr_t paint_bottom(std::uintptr_t top) {
  const std::uintptr_t end = (reinterpret_cast<std::uintptr_t>(__end) + 3u) & ~std::uintptr_t{3};
  return top - end > kPaintBytes ? top - kPaintBytes : end;
}

void paint_stack(std::uintptr_t top) {
  auto* p = reinterpret_cast<volatile std::uint32_t*>(paint_bottom(top));
  auto* end = reinterpret_cast<volatile std::uint32_t*>(top - kPaintGap);
  for (; p < end; ++p)
    *p = kPaint;
}

std::size_t painted_depth_bytes(std::uintptr_t top) {
  auto* p = reinterpret_cast<volatile std::uint32_t*>(paint_bottom(top));
  auto* end = reinterpret_cast<volatile std::uint32_t*>(top - kPaintGap);
  while (p < end && *p == kPaint)
    ++p;
  return top - reinterpret_cast<std::uintptr_t>(p);
}

__attribute__((noinline)) chutedyn::StepResult<S> one_step() {
  return g_sim.step();
}

// Calibration of the tick source (the port's loop of known length).
constexpr std::uint32_t kSpinIterations = 100000;

}  // namespace

int main() {
  using namespace chutedyn;
  chutedyn_systick clock;
  chutedyn_systick_start(&clock);

  AeroTableData<S> table;
  if (drop_case::aero_table(table) != Status::ok) return 2;
  chutedyn_nmea_wind_sensor_init(&g_anemometer, 0.0f);
  chutedyn_sim_uart_init(&g_uart, 4800);
  const S h = c(drop_case::step_s);
  const Status s =
      g_sim.init(drop_case::parameters<S>(), table, drop_case::initial_state<S>(), h,
                 Wind(chutedyn_nmea_wind_sensor_hook(&g_anemometer), port::SensorWindConfig<S>()));
  if (s != Status::ok) {
    std::printf("# init failed: %s\n", status_name(s));
    return 2;
  }
  const long steps = static_cast<long>(drop_case::duration_s / drop_case::step_s + 0.5);
  const long every = static_cast<long>(drop_case::output_interval_s / drop_case::step_s + 0.5);
  const auto step_us = static_cast<std::uint32_t>(drop_case::step_s * 1e6 + 0.5);
  // The anemometer's sentence for calm air, sent at 10 Hz.
  const char* calm = "$WIMWV,000.0,T,0.00,M,A*00\r\n";
  char sentence[40];
  std::strcpy(sentence, calm);
  unsigned sum = 0;
  for (const char* p = sentence + 1; *p != '*'; ++p)
    sum ^= static_cast<unsigned char>(*p);
  std::snprintf(sentence + std::strlen(sentence) - 4, 5, "%02X\r\n", sum & 0xffu);

  std::puts("t,x1,y1,z1,u,v,w,p,q,r,theta,phi,psi,attitude,alpha_c,airspeed_c");
  print_row(0.0);
  std::uint64_t total = 0, worst = 0, best = ~0ull;
  std::size_t stack_bytes = 0;
  for (long n = 1; n <= steps; ++n) {
    if (n % 10 == 1)
      chutedyn_sim_uart_send(&g_uart, reinterpret_cast<const std::uint8_t*>(sentence),
                             std::strlen(sentence));
    std::uint8_t bytes[16];
    const std::size_t got = chutedyn_sim_uart_receive(&g_uart, bytes, sizeof bytes, step_us);
    chutedyn_nmea_wind_sensor_feed(&g_anemometer, bytes, got,
                                   static_cast<std::uint64_t>(n - 1) * step_us);
    // The stack of the first step (an RK4 start-up step) and of one in
    // mid-run (an Adams step): the deeper of the two.
    const std::uintptr_t top = stack_pointer();
    const bool painted = n == 1 || n == steps / 2;
    if (painted) paint_stack(top);
    const std::uint64_t t0 = chutedyn_systick_now(&clock);
    const StepResult<S> r = one_step();
    const std::uint64_t dt = chutedyn_systick_now(&clock) - t0;
    if (painted) {
      const std::size_t depth = painted_depth_bytes(top);
      stack_bytes = depth > stack_bytes ? depth : stack_bytes;
    }
    if (!r.ok()) {
      std::printf("# step %ld failed: %s\n", n, status_name(r.status));
      return 3;
    }
    total += dt;
    worst = dt > worst ? dt : worst;
    best = dt < best ? dt : best;
    if (n % every == 0) print_row(static_cast<double>(n) * drop_case::step_s);
  }
  std::printf("# scalar %s, %ld steps, sizeof(Simulator) %u bytes\n",
              sizeof(S) == 4 ? "float" : "double", steps, static_cast<unsigned>(sizeof(g_sim)));
  std::printf("# SysTick ticks per step: mean %.2f, min %llu, max %llu\n",
              static_cast<double>(total) / static_cast<double>(steps),
              static_cast<unsigned long long>(best), static_cast<unsigned long long>(worst));
  std::printf("# stack of one step (painted): %u bytes\n", static_cast<unsigned>(stack_bytes));
  const std::uint64_t calibration = chutedyn_systick_calibration_ticks(&clock, kSpinIterations);
  std::printf("# calibration: %lu instructions in %llu ticks\n",
              static_cast<unsigned long>(2 * kSpinIterations),
              static_cast<unsigned long long>(calibration));
  std::printf("# NMEA sentences %lu, wind samples accepted %lu\n",
              static_cast<unsigned long>(g_anemometer.parser.counters.mwv),
              static_cast<unsigned long>(g_sim.wind().health().samples_accepted));
  return 0;
}
