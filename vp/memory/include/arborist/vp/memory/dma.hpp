#pragma once
// The accelerator's DMA engine: the one master on the system bus that moves a query's data.
// It copies samples into Point Memory and the map into map memory at LOAD, and writes the
// result (path ids and states) and the counter snapshot to system RAM at WRITEBACK. Transfers
// run in bursts of `burst_bytes`; the read of burst k+1 overlaps the write of burst k (a
// two-stage pipeline), so a copy costs about max(read, write) per burst.
#include <cstdint>
#include <vector>

#include <systemc>

#include "arborist/vp/common/mem_port.hpp"
#include "arborist/vp/common/types.hpp"
#include "arborist/vp/common/counter_list.hpp"
#include "arborist/vp/common/params.hpp"
#include "arborist/vp/common/timeline.hpp"
#include "arborist/vp/memory/dma_if.hpp"

namespace arborist::vp {

class Dma : public sc_core::sc_module, public DmaIf {
 public:
  struct Config {
    uint32_t burst_bytes = 64;
    unsigned setup_cycles = 4;  // descriptor set-up per transfer
    accel::Clock clock;
  };

  // Its parameters under `prefix`, their defaults this Config's (docs/accelerator.md).
  static void declare_params(ParamSet& p, const std::string& prefix);
  static Config read_params(const ParamSet& p, const std::string& prefix, const accel::Clock& clock);

  accel::MemPort bus;  // -> system bus

  Dma(sc_core::sc_module_name name, const Config& cfg);

  // System RAM [src, src + bytes) -> dst at dst_addr. False on an error response (either side).
  bool copy_in(uint64_t src, accel::MemPort& dst, uint64_t dst_addr, uint64_t bytes, sc_core::sc_time& t) override;
  // data -> system RAM at dst. False on an error response.
  bool write_out(uint64_t dst, const void* data, uint64_t bytes, sc_core::sc_time& t) override;
  // copy_in or write_out per request, in index order.
  void transfer_batch(const std::vector<DmaRequest>& in, std::vector<DmaResponse>& out) override;

  void add_counters(CounterList& list, const std::string& prefix) const;
  // Zeroes what add_counters lists (at START: the counter window is one query).
  void reset_counters();
  // Records each transfer ("copy in", "write out") on `tl` (null: none).
  void set_timeline(Timeline* tl) {
    tl_ = tl;
    if (tl) track_ = tl->track("dma", "dma");
  }

 private:
  Timeline* tl_ = nullptr;
  Timeline::Track track_ = 0;
  Config cfg_;
  std::vector<uint8_t> buf_;
  uint64_t bytes_in_ = 0, bytes_out_ = 0, bursts_ = 0, transfers_ = 0, busy_cycles_ = 0;
};

}  // namespace arborist::vp
