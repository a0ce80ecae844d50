#pragma once
// SRAM configurations for the block test benches: one geometry helper, and the layouts the
// accelerator gives its memories (so a bench sees the same bank mapping as the chip).
#include <algorithm>
#include <cstdint>

#include "arborist/vp/common/types.hpp"
#include "arborist/vp/memory/multibank_sram.hpp"
#include "run_in_thread.hpp"

namespace arborist::vp::test {

// `banks` x `width`-byte rows, word-interleaved, one port, `latency` cycles a row, 2 ns
// (500 MHz); the size is rounded up to whole rows (at least one).
inline MultiBankSram::Config sram_config(uint64_t bytes, unsigned banks, unsigned width, unsigned latency = 1) {
  MultiBankSram::Config c;
  c.banks = banks;
  c.bank_width_bytes = width;
  const uint64_t row = uint64_t(banks) * width;
  c.size_bytes = std::max<uint64_t>(row, (bytes + row - 1) / row * row);
  c.read_latency_cycles = latency;
  c.write_latency_cycles = latency;
  c.clock_period = ns(2);
  return c;
}

// The node state table as the chip lays it out: 32 banks of 16 bytes, NodeState at slot * 16.
inline MultiBankSram::Config state_table_config(uint64_t slots) {
  return sram_config(slots * accel::kNodeStateBytes, 32, 16);
}

// Point Memory as the chip lays it out: 32 banks of 4-byte rows.
inline MultiBankSram::Config point_memory_config(uint64_t bytes, unsigned latency = 1) {
  return sram_config(bytes, 32, 4, latency);
}

}  // namespace arborist::vp::test
