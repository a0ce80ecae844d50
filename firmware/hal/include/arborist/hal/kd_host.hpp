#pragma once
// The firmware's side of the host build (PLANNER_OPTS.KD_HOST_BUILD): the chip writes its
// request to HOST_KD_ADDR, enters STATUS.STATE HOST_BUILD and sets IRQ_STATUS.HOST_BUILD; the
// firmware builds the tree there (arborist/hal/kd_build.hpp) and writes CTRL.KD_READY.
//
//   if (accel::host_build_pending()) accel::serve_host_build(buf, bytes);
//   const uint32_t st = accel::wait_serving(buf, bytes);   // polls, serving every request
#include <stdint.h>

#include "arborist/hal/accel.hpp"
#include "arborist/hal/kd_build.hpp"

namespace arborist {
namespace hal {
namespace accel {

// A request is waiting: IRQ_STATUS.HOST_BUILD latched and not yet taken.
inline bool host_build_pending() { return (read(Reg::IRQ_STATUS) & field::IRQ_STATUS_HOST_BUILD::mask) != 0; }

// Takes the request (clears IRQ_STATUS.HOST_BUILD), builds the tree in the buffer and hands it
// back with CTRL.KD_READY. False when the buffer holds no request the builder accepts: the
// query is then aborted (the chip would wait for ever).
inline bool serve_host_build(void* buf, uint32_t bytes) {
  write(Reg::IRQ_STATUS, field::IRQ_STATUS_HOST_BUILD::mask);
  fence_device_to_ram();
  const bool ok = kd::build(static_cast<uint8_t*>(buf), bytes);
  fence_ram_to_device();
  if (!ok) {
    abort();
    return false;
  }
  write(Reg::CTRL, regmap::make<field::CTRL_KD_READY>(1));
  return true;
}

// accel::wait() for a query that may ask for host builds: polls until the query ends, serving
// each request on the way; returns the final STATUS.
inline uint32_t wait_serving(void* buf, uint32_t bytes) {
  uint32_t st;
  for (;;) {
    st = status();
    if (finished(st)) break;
    if (host_build_pending()) serve_host_build(buf, bytes);
  }
  fence_device_to_ram();
  return st;
}

}  // namespace accel
}  // namespace hal
}  // namespace arborist
