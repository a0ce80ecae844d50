#include "arborist/vp/kdtree/line_cache.hpp"

#include <algorithm>
#include <stdexcept>

#include "arborist/vp/common/counter_list.hpp"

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
  set_mask_ = pow2(sets_) ? sets_ - 1 : 0;
  tag_time_ = cfg_.clock_period * double(cfg_.tag_cycles);
  sram_ = std::make_unique<MultiBankSram>("array", array_config(cfg_));
  array_.socket.bind(sram_->socket);
  tag_.assign(size_t(sets_) * cfg_.ways, 0);
  last_use_.assign(tag_.size(), 0);
  fill_.resize(cfg_.line_bytes);
}

void LineCache::end_of_elaboration() { backing_sram_ = MultiBankSram::behind(backing.socket.get_interface()); }

void LineCache::invalidate() { std::fill(tag_.begin(), tag_.end(), 0); }

bool LineCache::read(uint64_t address, void* dst, uint32_t bytes, sc_core::sc_time& t) {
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

bool LineCache::read_line(uint64_t line, uint32_t off, uint8_t* dst, uint32_t n, sc_core::sc_time& t) {
  t += tag_time_;
  const uint32_t set = set_mask_ ? uint32_t(line & set_mask_) : uint32_t(line % sets_);
  const size_t base = size_t(set) * cfg_.ways;
  size_t way = cfg_.ways;
  for (size_t w = 0; w < cfg_.ways; ++w)
    if (tag_[base + w] == line + 1) way = w;
  ++stamp_;
  if (way < cfg_.ways) {
    ++hits_;
    last_use_[base + way] = stamp_;
    const uint64_t a = uint64_t(base + way) * cfg_.line_bytes + off;
    return sram_->access(true, a, dst, n, t) == tlm::TLM_OK_RESPONSE;
  }
  ++misses_;
  // Victim: an invalid way, else the least recently used one.
  way = 0;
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
  std::copy(fill_.begin() + off, fill_.begin() + off + n, dst);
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

}  // namespace arborist::vp::kdtree
