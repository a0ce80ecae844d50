#include "arborist/vp/memory/dma.hpp"

#include <algorithm>

namespace arborist::vp {

using sc_core::sc_time;

Dma::Dma(sc_core::sc_module_name name, const Config& cfg) : sc_module(name), bus("bus"), cfg_(cfg) {
  cfg_.burst_bytes = std::max<uint32_t>(4, cfg_.burst_bytes);
  buf_.resize(cfg_.burst_bytes);
}

bool Dma::copy_in(uint64_t src, accel::MemPort& dst, uint64_t dst_addr, uint64_t bytes, sc_time& t) {
  ++transfers_;
  const sc_time t0 = t;
  t += cfg_.clock.cycles(cfg_.setup_cycles);
  sc_time read_t = t, done = t;
  for (uint64_t off = 0; off < bytes; off += cfg_.burst_bytes) {
    const uint32_t n = static_cast<uint32_t>(std::min<uint64_t>(cfg_.burst_bytes, bytes - off));
    ++bursts_;
    if (bus.read(src + off, buf_.data(), n, read_t) != tlm::TLM_OK_RESPONSE) return false;
    sc_time write_t = std::max(read_t, done);  // the write port takes one burst at a time
    if (dst.write(dst_addr + off, buf_.data(), n, write_t) != tlm::TLM_OK_RESPONSE) return false;
    done = write_t;
  }
  bytes_in_ += bytes;
  t = std::max(done, read_t);
  busy_cycles_ += cfg_.clock.cycle_of(t) - cfg_.clock.cycle_of(t0);
  if (tl_) tl_->slice(track_, sc_core::sc_time_stamp() + t0, sc_core::sc_time_stamp() + t, "copy in");
  return true;
}

bool Dma::write_out(uint64_t dst, const void* data, uint64_t bytes, sc_time& t) {
  ++transfers_;
  const sc_time t0 = t;
  t += cfg_.clock.cycles(cfg_.setup_cycles);
  const uint8_t* p = static_cast<const uint8_t*>(data);
  for (uint64_t off = 0; off < bytes; off += cfg_.burst_bytes) {
    const uint32_t n = static_cast<uint32_t>(std::min<uint64_t>(cfg_.burst_bytes, bytes - off));
    ++bursts_;
    if (bus.write(dst + off, p + off, n, t) != tlm::TLM_OK_RESPONSE) return false;
  }
  bytes_out_ += bytes;
  busy_cycles_ += cfg_.clock.cycle_of(t) - cfg_.clock.cycle_of(t0);
  if (tl_) tl_->slice(track_, sc_core::sc_time_stamp() + t0, sc_core::sc_time_stamp() + t, "write out");
  return true;
}

void Dma::transfer_batch(const std::vector<DmaRequest>& in, std::vector<DmaResponse>& out) {
  out.resize(in.size());
  for (size_t i = 0; i < in.size(); ++i) out[i] = transfer(in[i]);
}

void Dma::add_counters(CounterList& list, const std::string& p) const {
  list.add(p + ".transfers", transfers_);
  list.add(p + ".bursts", bursts_);
  list.add(p + ".bytes_in", bytes_in_);
  list.add(p + ".bytes_out", bytes_out_);
  list.add(p + ".busy_cycles", busy_cycles_);
}

void Dma::reset_counters() {
  bytes_in_ = bytes_out_ = bursts_ = transfers_ = busy_cycles_ = 0;
}

void Dma::declare_params(ParamSet& p, const std::string& n) {
  const Config d;
  p.declare(n + ".burst_bytes", std::to_string(d.burst_bytes), "bytes", "DMA burst",
            ParamSet::Range::integer(4, kMaxRowBytes));
  p.declare(n + ".setup_cycles", std::to_string(d.setup_cycles), "cycles", "DMA descriptor set-up per transfer");
}

Dma::Config Dma::read_params(const ParamSet& p, const std::string& n, const accel::Clock& clock) {
  Config c;
  c.burst_bytes = p.get_unsigned(n + ".burst_bytes", 4);
  c.setup_cycles = p.get_unsigned(n + ".setup_cycles", 0);
  c.clock = clock;
  return c;
}

}  // namespace arborist::vp
