/* SysTick tick source (cortex_m/systick.h). */
#include "chutedyn/port/cortex_m/systick.h"

/* System control space registers (ARMv7-M Architecture Reference Manual). */
#define SYST_CSR (*(volatile uint32_t*)0xE000E010u) /* control and status */
#define SYST_RVR (*(volatile uint32_t*)0xE000E014u) /* reload value */
#define SYST_CVR (*(volatile uint32_t*)0xE000E018u) /* current value */
#define SYST_CSR_ENABLE 1u
#define SYST_CSR_CLKSOURCE_CPU 4u
#define SYST_MASK 0x00FFFFFFu

void chutedyn_systick_start(chutedyn_systick* clock) {
  SYST_CSR = 0;
  SYST_RVR = SYST_MASK;
  SYST_CVR = 0; /* any write clears it; it reloads on the next tick */
  SYST_CSR = SYST_CSR_ENABLE | SYST_CSR_CLKSOURCE_CPU;
  clock->ticks = 0;
  clock->last = SYST_CVR & SYST_MASK;
}

uint64_t chutedyn_systick_now(chutedyn_systick* clock) {
  const uint32_t now = SYST_CVR & SYST_MASK;
  /* Down-counter: elapsed = last - now, modulo 2^24. */
  clock->ticks += (uint64_t)((clock->last - now) & SYST_MASK);
  clock->last = now;
  return clock->ticks;
}

/* Unified syntax: GCC hands Thumb-1 (ARMv6-M) inline assembly over in
 * divided syntax, where "subs" does not exist. noinline: the loop is the
 * only code between the readings. */
__attribute__((noinline)) static void spin(uint32_t n) {
  __asm__ volatile(".syntax unified\n1: subs %0, %0, #1\n\tbne 1b" : "+r"(n) : : "cc");
}

uint64_t chutedyn_systick_calibration_ticks(chutedyn_systick* clock, uint32_t iterations) {
  const uint64_t before = chutedyn_systick_now(clock);
  spin(iterations);
  return chutedyn_systick_now(clock) - before;
}
