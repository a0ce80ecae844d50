#pragma once
// Test-bench glue for the PQR blocks: a thread that runs the test's body inside the simulation
// (the blocks' calls use sc_time_stamp() and b_transport), and a Point Memory + state memory
// pair laid out as the accelerator's (32 banks of 4-byte words; NodeState at slot * 16).
#include <cstring>
#include <functional>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include <systemc>

#include "arborist/vp/common/types.hpp"
#include "arborist/vp/memory/multibank_sram.hpp"
#include "arborist/vp/memory/point_memory.hpp"
#include "../support/sram_config.hpp"

namespace arborist::vp::pqr::test {

using arborist::vp::test::ns;
using arborist::vp::test::point_memory_config;
using arborist::vp::test::state_table_config;
using arborist::vp::test::run_in_thread;

struct MemoryBench {
  static constexpr uint64_t kPointBytes = 256 * 1024;
  MultiBankSram point_sram, state_sram, sysram;
  PointMemory points;

  static MultiBankSram::Config sys_config() {
    MultiBankSram::Config c;
    c.size_bytes = 4096;
    c.clock_period = ns(2);
    return c;
  }
  MemoryBench(const std::string& prefix, uint64_t slots)
      : point_sram((prefix + "_point_sram").c_str(), point_memory_config(kPointBytes)),
        state_sram((prefix + "_state_sram").c_str(), state_table_config(slots)),
        sysram((prefix + "_sysram").c_str(), sys_config()),
        points((prefix + "_points").c_str(), kPointBytes) {
    points.sram.bind(point_sram.socket);
    points.spill.bind(sysram.socket);
    point_sram.set_dmi_enabled(false);
    state_sram.set_dmi_enabled(false);
  }
  void set_point(accel::Slot s, int dims, const float* p) { std::memcpy(point_sram.data() + uint64_t(s) * dims * 4, p, dims * 4); }
  void set_state(accel::Slot s, const accel::NodeState& st) { std::memcpy(state_sram.data() + uint64_t(s) * 16, &st, 16); }
};

inline accel::NodeState state_in(accel::NodeSet set, uint32_t tree = 0, float g = 0.0f) {
  accel::NodeState s{};
  s.g = g;
  s.parent = accel::kNoSlot;
  s.id = 0;
  s.flags = accel::NodeState::make_flags(set, tree);
  return s;
}

}  // namespace arborist::vp::pqr::test
