/* A simulated UART: a byte FIFO between a simulated device (the
 * transmitter, e.g. an anemometer sending NMEA sentences) and the firmware
 * (the receiver), paced at a baud rate. On hardware the receiver side is
 * the UART's data register drained by an interrupt; here it is a ring
 * buffer, so the same firmware code path (bytes arriving a few at a time,
 * in any split) runs on the host, in QEMU and on a board.
 *
 * Fixed storage, no heap, C99. Pacing: receive(..., elapsed_us) releases at
 * most the bytes the line could have carried in elapsed_us at the baud rate
 * (10 bits per byte: start, 8 data, stop), carrying the remainder over.
 */
#ifndef CHUTEDYN_PORT_SIM_UART_H
#define CHUTEDYN_PORT_SIM_UART_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define CHUTEDYN_SIM_UART_FIFO 512u /* a power of two */

typedef struct chutedyn_sim_uart {
  uint8_t fifo[CHUTEDYN_SIM_UART_FIFO];
  uint32_t head, tail; /* free-running indices: head - tail bytes queued */
  uint32_t baud;
  uint64_t credit_bit_us; /* line time not yet used, in bit-microseconds */
  uint32_t overruns;      /* bytes the transmitter lost to a full FIFO */
} chutedyn_sim_uart;

void chutedyn_sim_uart_init(chutedyn_sim_uart* uart, uint32_t baud);
/* Transmitter side: queues bytes; returns how many fitted (the rest are
 * counted as overruns, as a real receiver would lose them). */
size_t chutedyn_sim_uart_send(chutedyn_sim_uart* uart, const uint8_t* bytes, size_t count);
/* Receiver side: up to max bytes that have arrived in elapsed_us. */
size_t chutedyn_sim_uart_receive(chutedyn_sim_uart* uart, uint8_t* out, size_t max,
                                 uint32_t elapsed_us);
size_t chutedyn_sim_uart_queued(const chutedyn_sim_uart* uart);

#ifdef __cplusplus
}
#endif

#endif /* CHUTEDYN_PORT_SIM_UART_H */
