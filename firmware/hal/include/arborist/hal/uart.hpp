#pragma once
// The console UART (vp/regmap/platform.def): TXDATA at +0x0 (bits 7:0), STATUS at +0x4
// (bit 0: ready). Bytes go out as they are: no "\n" -> "\r\n" translation. (Not putc/puts:
// <stdio.h> defines those as macros.)
#include <stddef.h>
#include <stdint.h>

#include "arborist/hal/mmio.hpp"
#include "arborist/regmap/platform.hpp"

namespace arborist {
namespace hal {
namespace uart {

namespace pf = ::arborist::regmap::platform;
inline constexpr uint32_t STATUS_TX_READY = 1u << 0;

inline bool tx_ready() { return (read32(pf::UART_BASE + pf::UART_STATUS) & STATUS_TX_READY) != 0; }
inline void put_char(char c) {
  while (!tx_ready()) {
  }
  write32(pf::UART_BASE + pf::UART_TXDATA, static_cast<uint8_t>(c));
}
inline void write(const char* data, size_t n) {
  for (size_t i = 0; i < n; ++i) put_char(data[i]);
}
inline void put_string(const char* s) {
  while (*s != '\0') put_char(*s++);
}

}  // namespace uart
}  // namespace hal
}  // namespace arborist
