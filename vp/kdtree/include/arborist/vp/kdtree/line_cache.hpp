#pragma once
// A read-only, set-associative line cache: the top-tree cache (in front of the tree memory)
// and the bucket cache (in front of Point Memory). The tags and LRU state are C++; the data
// array is a MultiBankSram, so hits pay its latency and bank conflicts. A hit reads the line's
// bytes from the data array; a miss reads the whole line from the backing memory through
// `backing` (the requester gets the data when that read completes: critical-word forwarding)
// and writes it into the data array at that time (the fill occupies the array's banks).
//
// Loosely timed: the tags change in the order the requests arrive, which is the order the
// search issues them (queries one after the other, each at its own local time).
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <systemc>

#include "arborist/vp/common/mem_port.hpp"
#include "arborist/vp/common/params.hpp"
#include "arborist/vp/memory/multibank_sram.hpp"

namespace arborist::vp {
class CounterList;
}

namespace arborist::vp::kdtree {

class LineCache : public sc_core::sc_module {
 public:
  struct Config {
    uint32_t size_bytes = 2048;      // data capacity in bytes (sets * ways * line_bytes)
    uint32_t line_bytes = 64;        // bytes per line (a power of two)
    uint32_t ways = 2;               // associativity (1: direct mapped)
    unsigned banks = 4;              // banks of the data array
    unsigned bank_width_bytes = 16;  // bytes per row of one data-array bank
    unsigned read_latency_cycles = 1;
    unsigned write_latency_cycles = 1;
    unsigned ports_per_bank = 1;
    unsigned tag_cycles = 1;  // cycles of the tag lookup before the data access
    sc_core::sc_time clock_period = sc_core::sc_time(2, sc_core::SC_NS);
  };

  // Its parameters under `prefix` (.size, .line, .ways, the data array's .banks, .bank_width,
  // .read_latency, .write_latency, .ports, and .tag_cycles), `what` naming the cache in their
  // descriptions, `defaults` giving their defaults; a config_error is an InputError naming `prefix`.*.
  static void declare_params(ParamSet& p, const std::string& prefix, const std::string& what, const Config& defaults);
  static Config read_params(const ParamSet& p, const std::string& prefix, const sc_core::sc_time& period);
  static constexpr const char* kMsgType = "arborist/vp/kdtree/line_cache";

  accel::MemPort backing;  // bind to the backing memory (tree memory front / Point Memory)

  // Throws std::invalid_argument on a bad configuration (an elaboration-time parameter error).
  LineCache(sc_core::sc_module_name name, const Config& config);
  static std::string config_error(const Config& config);

  // Reads `bytes` at backing address `address` into `dst`, line by line, starting at local
  // time t; on return t is when the last byte arrived. False on a backing error response.
  // Inline: a read that lies in one line (the usual case); the rest in read_lines.
  bool read(uint64_t address, void* dst, uint32_t bytes, sc_core::sc_time& t) {
    const uint32_t off = uint32_t(address) & (cfg_.line_bytes - 1);
    if (bytes == 0 || uint64_t(off) + bytes > cfg_.line_bytes) return read_lines(address, dst, bytes, t);
    return read_line(address >> line_shift_, off, static_cast<uint8_t*>(dst), bytes, t);
  }
  // Bytes of the backing memory the fills may read: a line past it is filled only up to it.
  void set_backing_limit(uint64_t bytes) { limit_ = bytes; }
  void invalidate();  // drops every line (after a rebuild changed the backing memory)

  uint64_t hits() const { return hits_; }
  uint64_t misses() const { return misses_; }
  const Config& config() const { return cfg_; }
  const MultiBankSram& array() const { return *sram_; }
  // prefix.{hits,misses,fill_bytes} and the data array as prefix.sram.*
  void add_counters(CounterList& list, const std::string& prefix) const;
  // Zeroes what add_counters lists (at START: the counter window is one query).
  void reset_counters();

 private:
  void end_of_elaboration() override;
  // The first tag of the line's set.
  size_t set_base(uint64_t line) const {
    const uint64_t set = sets_pow2_ ? line & (sets_ - 1) : line % sets_;
    return size_t(set) * cfg_.ways;
  }
  bool read_lines(uint64_t address, void* dst, uint32_t bytes, sc_core::sc_time& t);
  // `bytes` at `offset` in `line`: a hit reads the data array, a miss fills the line.
  bool read_line(uint64_t line, uint32_t offset, uint8_t* dst, uint32_t bytes, sc_core::sc_time& t) {
    const size_t base = set_base(line);
    for (size_t w = 0; w < cfg_.ways; ++w) {
      if (tag_[base + w] != line + 1) continue;
      t += tag_time_;
      ++hits_;
      last_use_[base + w] = ++stamp_;
      const uint64_t a = uint64_t(base + w) * cfg_.line_bytes + offset;
      return sram_->access(true, a, dst, bytes, t) == tlm::TLM_OK_RESPONSE;
    }
    return miss(line, offset, dst, bytes, t, base);
  }
  // A line not in the set at `base`: the fill from the backing memory.
  bool miss(uint64_t line, uint32_t offset, uint8_t* dst, uint32_t bytes, sc_core::sc_time& t, size_t base);

  Config cfg_;
  uint32_t sets_ = 0;
  int line_shift_ = 0;                              // log2(line_bytes)
  bool sets_pow2_ = false;                          // sets_ is a power of two
  sc_core::sc_time tag_time_;                       // tag_cycles of the clock
  std::unique_ptr<MultiBankSram> sram_;
  accel::MemPort array_;            // binds the data array's socket; accesses go to *sram_ directly
  MultiBankSram* backing_sram_ = nullptr;  // the backing memory when `backing` is bound straight to one
  std::vector<uint64_t> tag_;       // [set * ways + way]: line number + 1 (0: invalid)
  std::vector<uint64_t> last_use_;  // [set * ways + way]: LRU stamps
  std::vector<uint8_t> fill_;
  uint64_t stamp_ = 0, limit_ = UINT64_MAX;
  uint64_t hits_ = 0, misses_ = 0, fill_bytes_ = 0;
};

}  // namespace arborist::vp::kdtree
