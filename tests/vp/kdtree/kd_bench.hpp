#pragma once
// A test bench for the KD-tree subsystem: Point Memory (a 32-bank SRAM behind the PointMemory
// front, no spill), the subsystem, and an SC_THREAD that runs the test body. Several benches
// may live in one simulation (independent hierarchies: same inputs, different timing knobs).
#include <cstdint>
#include <cstring>
#include <functional>
#include <random>
#include <vector>

#include <systemc>

#include "arborist/vp/kdtree/kd_subsystem.hpp"
#include "arborist/vp/memory/multibank_sram.hpp"
#include "arborist/vp/memory/point_memory.hpp"
#include "../support/sram_config.hpp"
#include "arborist/workloads/space.hpp"

namespace kdtest {

using arborist::vp::MultiBankSram;
using arborist::vp::PointMemory;
using arborist::vp::kdtree::KdSubsystem;

// A large macro: slower than the caches' small arrays. The write latency stays 1.
inline MultiBankSram::Config point_sram_config(uint64_t bytes = 256 * 1024) {
  MultiBankSram::Config c = arborist::vp::test::point_memory_config(bytes, 2);
  c.write_latency_cycles = 1;
  return c;
}

struct Bench : sc_core::sc_module {
  MultiBankSram point_sram;
  MultiBankSram spill_ram;
  PointMemory pm;
  KdSubsystem kd;
  std::function<void(Bench&)> body;

  SC_HAS_PROCESS(Bench);
  Bench(sc_core::sc_module_name name, const KdSubsystem::Config& cfg, std::function<void(Bench&)> f,
        uint64_t point_bytes = 256 * 1024)
      : sc_module(name),
        point_sram("point_sram", point_sram_config(point_bytes)),
        spill_ram("spill_ram", point_sram_config(4096)),
        pm("pm", point_bytes),
        kd("kd", cfg),
        body(std::move(f)) {
    pm.sram.bind(point_sram.socket);
    pm.spill.bind(spill_ram.socket);
    kd.bind_point_memory(pm);
    SC_THREAD(run);
  }
  void run() { body(*this); }

  // Backdoor: the points of ids 0..n-1 into slots 0..n-1.
  void load(const std::vector<float>& pts) {
    if (!pts.empty()) std::memcpy(point_sram.data(), pts.data(), pts.size() * sizeof(float));
  }
  const float* slot_point(uint32_t slot, int D) const {
    return reinterpret_cast<const float*>(point_sram.data()) + size_t(slot) * D;
  }
  uint32_t slot_id(uint32_t slot) const {
    uint32_t v;
    std::memcpy(&v, kd.index_memory.data() + size_t(slot) * 4, 4);
    return v;
  }
};

inline std::vector<float> random_points(uint32_t n, int D, uint32_t seed, float lo = 0.0f, float hi = 1.0f,
                                        int levels = 0) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(lo, hi);
  std::uniform_int_distribution<int> q(0, levels > 0 ? levels - 1 : 0);
  std::vector<float> p(size_t(n) * D);
  for (float& v : p) v = levels > 0 ? lo + (hi - lo) * float(q(rng)) / float(levels) : u(rng);
  return p;
}

inline arborist::Metric<float> metric(int D, bool wrap, double lo = 0.0, double hi = 1.0) {
  arborist::Space s;
  s.dims = D;
  s.lo.assign(D, lo);
  s.hi.assign(D, hi);
  s.wrap.assign(D, wrap);
  return arborist::Metric<float>(s);
}

}  // namespace kdtest
