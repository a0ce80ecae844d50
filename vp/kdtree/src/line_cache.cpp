#include "arborist/vp/kdtree/line_cache.hpp"

#include <algorithm>
#include <cstring>
#include <stdexcept>

#include "arborist/vp/common/counter_list.hpp"
#include "arborist/workloads/error.hpp"

namespace arborist::vp::kdtree {

namespace {
bool pow2(uint64_t v) { return v != 0 && (v & (v - 1)) == 0; }

MultiBankSram::Config array_config(const LineCache::Config& c) {
  MultiBankSram::Config s;
  s.size_bytes = c.size_bytes;
  s.banks = c.banks;
  s.bank_width_bytes = c.bank_width_bytes;
  s.interleave = MultiBankSram::Config::Word;
  s.read_latency_cycles = c.read_latency_cycles;
  s.write_latency_cycles = c.write_latency_cycles;
  s.ports_per_bank = c.ports_per_bank;
  s.clock_period = c.clock_period;
  return s;
}
}  // namespace

std::string LineCache::config_error(const Config& c) {
  if (!pow2(c.line_bytes)) return "line_bytes must be a power of two";
  if (c.ways == 0) return "ways must be at least 1";
  if (c.size_bytes == 0 || c.size_bytes % (uint64_t(c.line_bytes) * c.ways) != 0)
    return "size_bytes must be a non-zero multiple of line_bytes * ways";
  return MultiBankSram::config_error(array_config(c));
}

LineCache::LineCache(sc_core::sc_module_name name, const Config& config)
    : sc_module(name), backing("backing"), cfg_(config), array_("array_port") {
  const std::string err = config_error(cfg_);
  if (!err.empty()) throw std::invalid_argument(std::string(this->name()) + ": " + err);
  sets_ = cfg_.size_bytes / (cfg_.line_bytes * cfg_.ways);
  line_shift_ = __builtin_ctzll(cfg_.line_bytes);  // a power of two (checked)
  sets_pow2_ = pow2(sets_);
  tag_time_ = cfg_.clock_period * double(cfg_.tag_cycles);
  sram_ = std::make_unique<MultiBankSram>("array", array_config(cfg_));
  array_.socket.bind(sram_->socket);
  tag_.assign(size_t(sets_) * cfg_.ways, 0);
  last_use_.assign(tag_.size(), 0);
  fill_.resize(cfg_.line_bytes);
}

void LineCache::end_of_elaboration() { backing_sram_ = MultiBankSram::behind(backing.socket.get_interface()); }

void LineCache::invalidate() { std::fill(tag_.begin(), tag_.end(), 0); }

bool LineCache::read_lines(uint64_t address, void* dst, uint32_t bytes, sc_core::sc_time& t) {
  uint8_t* out = static_cast<uint8_t*>(dst);
  while (bytes > 0) {
    const uint64_t line = address >> line_shift_;
    const uint32_t off = uint32_t(address & (cfg_.line_bytes - 1));
    const uint32_t n = std::min<uint32_t>(bytes, cfg_.line_bytes - off);
    if (!read_line(line, off, out, n, t)) return false;
    address += n;
    out += n;
    bytes -= n;
  }
  return true;
}

bool LineCache::miss(uint64_t line, uint32_t off, uint8_t* dst, uint32_t n, sc_core::sc_time& t, size_t base) {
  t += tag_time_;
  ++stamp_;
  ++misses_;
  // Victim: an invalid way, else the least recently used one.
  size_t way = 0;
  for (size_t w = 0; w < cfg_.ways; ++w) {
    if (tag_[base + w] == 0) {
      way = w;
      break;
    }
    if (last_use_[base + w] < last_use_[base + way]) way = w;
  }
  const uint64_t line_addr = line * cfg_.line_bytes;
  if (line_addr >= limit_) return false;
  const uint32_t len = uint32_t(std::min<uint64_t>(cfg_.line_bytes, limit_ - line_addr));
  if (off + n > len) return false;
  const tlm::tlm_response_status st = backing_sram_ ? backing_sram_->access(true, line_addr, fill_.data(), len, t)
                                                    : backing.read(line_addr, fill_.data(), len, t);
  if (st != tlm::TLM_OK_RESPONSE) return false;
  std::memcpy(dst, fill_.data() + off, n);
  // The fill: written into the data array when the line arrived, off the requester's path.
  sc_core::sc_time tf = t;
  if (sram_->access(false, uint64_t(base + way) * cfg_.line_bytes, fill_.data(), len, tf) != tlm::TLM_OK_RESPONSE)
    return false;
  fill_bytes_ += len;
  tag_[base + way] = line + 1;
  last_use_[base + way] = stamp_;
  return true;
}

void LineCache::add_counters(CounterList& list, const std::string& prefix) const {
  list.add(prefix + ".hits", hits_);
  list.add(prefix + ".misses", misses_);
  list.add(prefix + ".fill_bytes", fill_bytes_);
  vp::add_counters(list, prefix + ".sram", *sram_);
}

void LineCache::reset_counters() {
  hits_ = misses_ = fill_bytes_ = 0;
  sram_->reset_counters();
}

void LineCache::declare_params(ParamSet& p, const std::string& n, const std::string& what, const Config& d) {
  using Range = ParamSet::Range;
  p.declare(n + ".size", std::to_string(d.size_bytes), "bytes", what, Range::integer(1, kMaxCacheBytes));
  p.declare(n + ".line", std::to_string(d.line_bytes), "bytes", what + " line", Range::integer(1, kMaxRowBytes));
  p.declare(n + ".ways", std::to_string(d.ways), "count", what + " associativity");
  p.declare(n + ".banks", std::to_string(d.banks), "count", what + ": data-array banks", Range::integer(1, kMaxBanks));
  p.declare(n + ".bank_width", std::to_string(d.bank_width_bytes), "bytes", what + ": data-array bytes per bank row",
            Range::integer(1, kMaxRowBytes));
  p.declare(n + ".read_latency", std::to_string(d.read_latency_cycles), "cycles", what + ": data-array read latency", ParamSet::Range::integer(1, 65536));
  p.declare(n + ".write_latency", std::to_string(d.write_latency_cycles), "cycles",
            what + ": data-array write (fill) latency", ParamSet::Range::integer(1, 65536));
  p.declare(n + ".ports", std::to_string(d.ports_per_bank), "count", what + ": data-array ports per bank",
            Range::integer(1, kMaxPorts));
  p.declare(n + ".tag_cycles", std::to_string(d.tag_cycles), "cycles", what + ": tag lookup before the data access");
}

LineCache::Config LineCache::read_params(const ParamSet& p, const std::string& n, const sc_core::sc_time& period) {
  Config c;
  c.size_bytes = p.get_unsigned(n + ".size");
  c.line_bytes = p.get_unsigned(n + ".line");
  c.ways = p.get_unsigned(n + ".ways");
  c.banks = p.get_unsigned(n + ".banks");
  c.bank_width_bytes = p.get_unsigned(n + ".bank_width");
  c.read_latency_cycles = p.get_unsigned(n + ".read_latency");
  c.write_latency_cycles = p.get_unsigned(n + ".write_latency");
  c.ports_per_bank = p.get_unsigned(n + ".ports");
  c.tag_cycles = p.get_unsigned(n + ".tag_cycles", 0);
  c.clock_period = period;
  const std::string err = config_error(c);
  if (!err.empty()) throw InputError(n + ".*", err);
  return c;
}

}  // namespace arborist::vp::kdtree
