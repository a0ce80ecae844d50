// picolibc tinystdio on the UART: stdin, stdout and stderr are one write-only stream whose
// put function is the UART's putc. printf/puts/putchar then go to the console.
#include <stdio.h>

#include "arborist/hal/uart.hpp"

namespace {

int uart_put(char c, FILE*) {
  arborist::hal::uart::put_char(c);
  return static_cast<unsigned char>(c);
}

FILE g_uart_stream = FDEV_SETUP_STREAM(uart_put, nullptr, nullptr, _FDEV_SETUP_WRITE);

}  // namespace

// Declared by <stdio.h> as `extern FILE *const stdout;` (C names: not mangled).
FILE* const stdin = &g_uart_stream;
FILE* const stdout = &g_uart_stream;
FILE* const stderr = &g_uart_stream;
