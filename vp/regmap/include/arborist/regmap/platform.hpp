#pragma once
// The platform's memory map (vp/regmap/platform.def) for the VP's bus decoder and the firmware
// HAL. Freestanding like arborist_regs.hpp: <stdint.h>/<stddef.h> only.
//
//   platform::RAM_BASE, RAM_SIZE, UART_BASE, CLINT_BASE, ACCEL_BASE, ...   regions
//   platform::UART_TXDATA, CLINT_MTIME_LO, ...                              device register offsets
//   platform::ARBORIST_CLINT_TIMEBASE_HZ, ARBORIST_IRQ_MTI, ...             constants
//   platform::kRegions[], kDeviceRegisters[]                                tables
#include <stddef.h>
#include <stdint.h>

#include "arborist/regmap/arborist_regs.hpp"

namespace arborist {
namespace regmap {
namespace platform {

#define ARBORIST_REGION(NAME, BASE, SIZE, DESC) \
  inline constexpr uint32_t NAME##_BASE = BASE; \
  inline constexpr uint32_t NAME##_SIZE = SIZE;
#define ARBORIST_DEVREG(DEVICE, NAME, OFFSET, ACCESS, DESC) inline constexpr uint32_t DEVICE##_##NAME = OFFSET;
#define ARBORIST_PCONST(NAME, VALUE, DESC) inline constexpr uint32_t NAME = VALUE;
#include "../../../platform.def"

struct Region {
  const char* name;
  uint32_t base;
  uint32_t size;
  const char* description;
};
inline constexpr Region kRegions[] = {
#define ARBORIST_REGION(NAME, BASE, SIZE, DESC) {#NAME, BASE, SIZE, DESC},
#include "../../../platform.def"
};
inline constexpr size_t kNumRegions = sizeof(kRegions) / sizeof(kRegions[0]);

struct DeviceRegister {
  const char* device;
  const char* name;
  uint32_t offset;
  Access access;
  const char* description;
};
inline constexpr DeviceRegister kDeviceRegisters[] = {
#define ARBORIST_DEVREG(DEVICE, NAME, OFFSET, ACCESS, DESC) {#DEVICE, #NAME, OFFSET, Access::ACCESS, DESC},
#include "../../../platform.def"
};
inline constexpr size_t kNumDeviceRegisters = sizeof(kDeviceRegisters) / sizeof(kDeviceRegisters[0]);

struct PlatformConstant {
  const char* name;
  uint32_t value;
  const char* description;
};
inline constexpr PlatformConstant kPlatformConstants[] = {
#define ARBORIST_PCONST(NAME, VALUE, DESC) {#NAME, VALUE, DESC},
#include "../../../platform.def"
};
inline constexpr size_t kNumPlatformConstants = sizeof(kPlatformConstants) / sizeof(kPlatformConstants[0]);

namespace check {
// Regions do not overlap (64-bit arithmetic: RAM ends at 2^32 - 2^26 + 2^26).
constexpr bool regions_disjoint() {
  for (size_t i = 0; i < kNumRegions; ++i) {
    for (size_t j = i + 1; j < kNumRegions; ++j) {
      const uint64_t a0 = kRegions[i].base, a1 = a0 + kRegions[i].size;
      const uint64_t b0 = kRegions[j].base, b1 = b0 + kRegions[j].size;
      if (a0 < b1 && b0 < a1) return false;
    }
  }
  return true;
}
}  // namespace check

#ifndef ARBORIST_REGMAP_NO_STATIC_CHECKS
static_assert(check::regions_disjoint(), "platform.def: two regions overlap");
static_assert(ACCEL_BASE == ARBORIST_ACCEL_BASE && ACCEL_SIZE == ARBORIST_ACCEL_SIZE,
              "platform.def: the ACCEL region disagrees with arborist_regs.def");
static_assert(ARBORIST_IRQ_MEI == ARBORIST_ACCEL_IRQ_CAUSE, "platform.def: the accelerator's interrupt cause disagrees");
static_assert(ARBORIST_RESET_PC == RAM_BASE, "platform.def: the reset vector is the start of RAM");
#endif

}  // namespace platform
}  // namespace regmap
}  // namespace arborist
