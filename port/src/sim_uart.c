/* Simulated UART (sim_uart.h). */
#include "chutedyn/port/sim_uart.h"

#include <string.h>

void chutedyn_sim_uart_init(chutedyn_sim_uart* uart, uint32_t baud) {
  memset(uart, 0, sizeof *uart);
  uart->baud = baud;
}

size_t chutedyn_sim_uart_queued(const chutedyn_sim_uart* uart) {
  return (size_t)(uart->head - uart->tail);
}

size_t chutedyn_sim_uart_send(chutedyn_sim_uart* uart, const uint8_t* bytes, size_t count) {
  size_t i;
  for (i = 0; i < count; ++i) {
    if (uart->head - uart->tail == CHUTEDYN_SIM_UART_FIFO) {
      uart->overruns += (uint32_t)(count - i);
      return i;
    }
    uart->fifo[uart->head % CHUTEDYN_SIM_UART_FIFO] = bytes[i];
    ++uart->head;
  }
  return count;
}

size_t chutedyn_sim_uart_receive(chutedyn_sim_uart* uart, uint8_t* out, size_t max,
                                 uint32_t elapsed_us) {
  /* 10 bits per byte; credit in bit-microseconds: bits = credit * baud / 1e6. */
  const uint64_t per_byte = 10u * 1000000u;
  size_t n = 0;
  uart->credit_bit_us += (uint64_t)elapsed_us * uart->baud;
  while (n < max && uart->tail != uart->head && uart->credit_bit_us >= per_byte) {
    out[n++] = uart->fifo[uart->tail % CHUTEDYN_SIM_UART_FIFO];
    ++uart->tail;
    uart->credit_bit_us -= per_byte;
  }
  /* An idle line does not save up time for later bytes. */
  if (uart->tail == uart->head && uart->credit_bit_us > per_byte) uart->credit_bit_us = per_byte;
  return n;
}
