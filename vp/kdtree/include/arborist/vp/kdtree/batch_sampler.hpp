#pragma once
// The batch sampler (IAFMT*/IABFMT*; docs/accel/kdtree.md, "The batch sampler"): the block
// that re-samples Point Memory between two iterations, so that the on-chip constructor can
// rebuild the KD-tree. Its parts:
//  - the informed-set test: |s - q| + |q - g| < c_best, two binary32 distance pipelines
//    (Metric<float>, the datapath's distance unit) then the add and the compare, one point a
//    cycle after test_cycles of latency;
//  - the prune engine: streams Point Memory and the index memory in bursts (burst_bytes, one
//    per issue_interval cycles), tests every sample and writes the kept ones back compacted in
//    slot order (a burst of kept records that is already in place is not rewritten), setting
//    their bits in a keep bitmap by old id; then a prefix count over the bitmap (rank_cycles
//    per 32-id word) and a second stream over the kept slots' index entries rewrites each old
//    id to its new one (1 + the kept samples of lower old id: the golden planner's order);
//  - the generator: xoshiro256** seeded through splitmix64 from SEED and the iteration, the
//    integer algorithm of workloads/rng.hpp implemented here; a coordinate is
//    lo + (hi - lo) * (53 bits * 2^-53) in binary64 rounded to binary32 (kept below hi), one
//    coordinate per coord_cycles;
//  - the append port: an accepted sample's record to Point Memory and its id to the index.
#include <cstdint>
#include <string>
#include <vector>

#include <systemc>

#include "arborist/vp/common/mem_port.hpp"
#include "arborist/vp/kdtree/batch_sampler_if.hpp"

namespace arborist::vp {
class CounterList;
class ParamSet;
}

namespace arborist::vp::kdtree {

class BatchSampler : public sc_core::sc_module, public BatchSamplerIf {
 public:
  struct Config {
    uint32_t burst_bytes = 128;   // bytes per prune stream burst (>= 4, a multiple of 4)
    unsigned issue_interval = 1;  // cycles between two bursts of a prune stream
    unsigned test_cycles = 4;     // latency of the informed-set test (one point per cycle)
    unsigned coord_cycles = 1;    // cycles per coordinate the generator draws
    unsigned rank_cycles = 1;     // cycles per 32-id word of the keep bitmap's prefix count
    accel::Clock clock;
    sc_core::sc_time sync_quantum = sc_core::sc_time(1, sc_core::SC_US);  // host speed only
  };
  static constexpr const char* kMsgType = "arborist/vp/kdtree/sampler";

  accel::MemPort point_port;  // Point Memory
  accel::MemPort index_port;  // the KD index memory (slot -> id)

  BatchSampler(sc_core::sc_module_name name, const Config& config);

  // The sampler's parameters under prefix (accel.sampler): declared with Config's defaults, read back checked.
  static void declare_params(ParamSet& p, const std::string& prefix);
  static Config read_params(const ParamSet& p, const std::string& prefix, const accel::Clock& clock);

  void configure(const SamplerSetup& setup) override;
  void begin_iteration(uint32_t k, float c_best, uint32_t batch) override;
  bool informed_nonempty() const override;
  Status prune(uint32_t nodes, uint32_t& kept, sc_core::sc_time& t, accel::Waiter* waiter) override;
  bool draw(uint32_t want, uint32_t max_draws, std::vector<SampleCandidate>& out, sc_core::sc_time& t) override;
  Status append(const float* q, uint32_t slot, uint32_t id, sc_core::sc_time& t) override;
  Status close(uint32_t n, sc_core::sc_time& t) override;

  // prefix.{prunes,scanned,kept,draws,informed,appended,bound_hits,prune_cycles,draw_cycles}
  void add_counters(CounterList& list, const std::string& prefix) const;
  // Zeroes what add_counters lists (at START: the counter window is one query).
  void reset_counters();

 private:
  // xoshiro256** with splitmix64 seeding (the algorithm of workloads/rng.hpp).
  struct Generator {
    uint64_t s[4] = {};
    void seed(uint64_t seed);
    uint64_t next();
  };
  bool informed(const float* q) const;
  float coordinate(int d);
  sc_core::sc_time cycles(uint64_t n) const { return cfg_.clock.cycles(n); }

  Config cfg_;
  SamplerSetup su_;
  float c_best_ = 0.0f;
  Generator gen_;
  uint64_t drawn_ = 0, bound_ = 0;  // this iteration's draws and their bound
  std::vector<float> rec_;
  std::vector<uint32_t> ids_, new_id_;
  std::vector<uint8_t> keep_;  // by old id
  uint64_t prunes_ = 0, scanned_ = 0, kept_ = 0, draws_ = 0, informed_ = 0, appended_ = 0, bound_hits_ = 0,
           prune_cycles_ = 0, draw_cycles_ = 0;
};

}  // namespace arborist::vp::kdtree
