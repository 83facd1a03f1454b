/* Cortex-M backend: a monotonic tick source from SysTick.
 *
 * SysTick is a 24-bit down-counter clocked by the processor clock. The
 * backend runs it free (reload 2^24 - 1) and extends it to 64 bits: call
 * chutedyn_systick_now() at least once per wrap (2^24 cycles: 0.67 s at
 * 25 MHz, the MPS2 boards' clock). With QEMU's -icount shift=0 every
 * instruction takes 1 ns of virtual time, so on the emulated MPS2 boards one
 * tick is 40 instructions (state this with any figure derived from it).
 */
#ifndef CHUTEDYN_PORT_CORTEX_M_SYSTICK_H
#define CHUTEDYN_PORT_CORTEX_M_SYSTICK_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef struct chutedyn_systick {
  uint64_t ticks; /* ticks up to the last reading */
  uint32_t last;  /* counter value at the last reading */
} chutedyn_systick;

void chutedyn_systick_start(chutedyn_systick* clock);
/* Ticks since start, monotonic. */
uint64_t chutedyn_systick_now(chutedyn_systick* clock);
/* Ticks taken by a loop of exactly 2 * iterations instructions (iterations
 * >= 1; subs and bne per iteration), for calibrating the tick against an
 * instruction count: instructions per tick = 2 * iterations / ticks. The
 * figure includes the two readings of the clock (a few instructions). */
uint64_t chutedyn_systick_calibration_ticks(chutedyn_systick* clock, uint32_t iterations);

#ifdef __cplusplus
}
#endif

#endif /* CHUTEDYN_PORT_CORTEX_M_SYSTICK_H */
