#pragma once
// Local-time helpers shared by the PQR blocks (private to vp/pqr).
#include <cstdint>

#include <systemc>

#include "arborist/vp/accel/types.hpp"

namespace arborist::vp::pqr::detail {

// The local time (offset from sc_time_stamp()) of the first clock edge at or after local time t.
inline sc_core::sc_time edge_offset(const accel::Clock& clk, const sc_core::sc_time& t) {
  const sc_core::sc_time now = sc_core::sc_time_stamp();
  return clk.edge(now + t) - now;
}

// Whole cycles between two local times (b >= a), rounded up.
inline uint64_t cycles_between(const accel::Clock& clk, const sc_core::sc_time& a, const sc_core::sc_time& b) {
  if (b <= a) return 0;
  const uint64_t p = clk.period.value(), d = (b - a).value();
  return d / p + (d % p != 0);
}

}  // namespace arborist::vp::pqr::detail
