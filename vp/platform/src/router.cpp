#include "arborist/vp/platform/router.hpp"

#include <algorithm>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace arborist::vp {

namespace {

std::string hex(uint64_t v) {
  char buf[24];
  std::snprintf(buf, sizeof buf, "0x%llx", static_cast<unsigned long long>(v));
  return buf;
}

std::string describe(const Router::Region& r) {
  return "[" + hex(r.base) + ", " + hex(r.last()) + "] of target " + std::to_string(r.target);
}

}  // namespace

Router::Router(sc_core::sc_module_name name)
    : sc_module(name), target_socket("target_socket"), initiator_socket("initiator_socket") {
  target_socket.register_b_transport(this, &Router::b_transport);
  target_socket.register_transport_dbg(this, &Router::transport_dbg);
  target_socket.register_get_direct_mem_ptr(this, &Router::get_direct_mem_ptr);
  initiator_socket.register_invalidate_direct_mem_ptr(this, &Router::invalidate_direct_mem_ptr);
}

void Router::map(unsigned target_index, uint64_t base, uint64_t size) {
  const std::string who = std::string(name()) + ": map(" + std::to_string(target_index) + ", " + hex(base) + ", " +
                          hex(size) + "): ";
  if (size == 0) throw std::invalid_argument(who + "the region is empty");
  if (size - 1 > ~uint64_t(0) - base) throw std::invalid_argument(who + "the region wraps past the top of the address space");
  const Region region{target_index, base, size};
  auto next = regions_.lower_bound(base);
  if (next != regions_.end() && next->second.base <= region.last()) {
    throw std::invalid_argument(who + "the region overlaps " + describe(next->second));
  }
  if (next != regions_.begin() && std::prev(next)->second.last() >= base) {
    throw std::invalid_argument(who + "the region overlaps " + describe(std::prev(next)->second));
  }
  regions_.emplace_hint(next, base, region);
  if (transactions_.size() <= target_index) transactions_.resize(target_index + 1, 0);
}

std::vector<Router::Region> Router::regions() const {
  std::vector<Region> out;
  out.reserve(regions_.size());
  for (const auto& [base, r] : regions_) out.push_back(r);
  return out;
}

std::optional<Router::Region> Router::decode(uint64_t address) const {
  auto it = regions_.upper_bound(address);
  if (it == regions_.begin()) return std::nullopt;
  --it;
  if (address - it->second.base >= it->second.size) return std::nullopt;
  return it->second;
}

const Router::Region* Router::find(uint64_t address) const {
  auto it = regions_.upper_bound(address);
  if (it == regions_.begin()) return nullptr;
  --it;
  const Region& r = it->second;
  if (address - r.base >= r.size || r.target >= bound_targets_) return nullptr;
  return &r;
}

uint64_t Router::transactions(unsigned target_index) const {
  return target_index < transactions_.size() ? transactions_[target_index] : 0;
}

void Router::reset_counters() {
  std::fill(transactions_.begin(), transactions_.end(), 0);
  decode_misses_ = 0;
}

void Router::end_of_elaboration() {
  bound_targets_ = initiator_socket.size();
  if (transactions_.size() < bound_targets_) transactions_.resize(bound_targets_, 0);
  for (const auto& [base, r] : regions_) {
    if (r.target >= bound_targets_) {
      SC_REPORT_ERROR(kMsgType, (std::string(name()) + ": region " + describe(r) + " names a target that is not bound (" +
                                 std::to_string(bound_targets_) + " bound)")
                                    .c_str());
    }
  }
}

void Router::miss(const tlm::tlm_generic_payload& trans, const char* why) {
  ++decode_misses_;
  // The initiator sees the error response; the first miss is worth a warning, the rest are
  // counted and shown only at SC_DEBUG verbosity.
  const std::string msg = std::string(name()) + ": " + why + " at " + hex(trans.get_address()) + " (" +
                          std::to_string(trans.get_data_length()) + " bytes)";
  if (!warned_) {
    warned_ = true;
    SC_REPORT_WARNING(kMsgType, (msg + "; further misses at SC_DEBUG").c_str());
  } else {
    SC_REPORT_INFO_VERB(kMsgType, msg.c_str(), sc_core::SC_DEBUG);
  }
}

void Router::b_transport(int /*initiator*/, tlm::tlm_generic_payload& trans, sc_core::sc_time& delay) {
  const uint64_t addr = trans.get_address();
  const Region* r = find(addr);
  if (!r) {
    miss(trans, "decode miss");
    trans.set_response_status(tlm::TLM_ADDRESS_ERROR_RESPONSE);
    return;
  }
  const uint64_t len = trans.get_data_length(), sw = trans.get_streaming_width();
  const uint64_t extent = sw != 0 && sw < len ? sw : len;
  if (extent > 0 && extent - 1 > r->last() - addr) {
    miss(trans, "access past the end of its region");
    trans.set_response_status(tlm::TLM_ADDRESS_ERROR_RESPONSE);
    return;
  }
  ++transactions_[r->target];
  trans.set_address(addr - r->base);
  initiator_socket[r->target]->b_transport(trans, delay);
  trans.set_address(addr);  // the initiator gets its payload back as it sent it
}

unsigned Router::transport_dbg(int /*initiator*/, tlm::tlm_generic_payload& trans) {
  const uint64_t addr = trans.get_address();
  const Region* r = find(addr);
  if (!r) {
    trans.set_response_status(tlm::TLM_ADDRESS_ERROR_RESPONSE);
    return 0;
  }
  // A debugger reading across the end of a region gets what the region holds.
  const unsigned len = trans.get_data_length();
  const uint64_t room = r->last() - addr;  // bytes after the first
  const unsigned n = room < len ? unsigned(room + 1) : len;
  trans.set_address(addr - r->base);
  trans.set_data_length(n);
  const unsigned done = initiator_socket[r->target]->transport_dbg(trans);
  trans.set_address(addr);
  trans.set_data_length(len);
  return done;
}

bool Router::get_direct_mem_ptr(int /*initiator*/, tlm::tlm_generic_payload& trans, tlm::tlm_dmi& dmi) {
  const uint64_t addr = trans.get_address();
  const Region* r = find(addr);
  if (!r) {
    // Deny DMI on the whole hole around the address, so the initiator need not ask again there.
    uint64_t lo = 0, hi = ~uint64_t(0);
    auto next = regions_.upper_bound(addr);
    if (next != regions_.end()) hi = next->second.base - 1;
    if (next != regions_.begin()) {
      const Region& prev = std::prev(next)->second;
      if (prev.last() < addr) lo = prev.last() + 1;
      else lo = hi = addr;  // inside a region whose target is not bound
    }
    dmi.set_start_address(lo);
    dmi.set_end_address(hi);
    dmi.set_granted_access(tlm::tlm_dmi::DMI_ACCESS_NONE);
    return false;
  }
  trans.set_address(addr - r->base);
  bool granted = initiator_socket[r->target]->get_direct_mem_ptr(trans, dmi);
  trans.set_address(addr);
  // Back to global addresses, clamped to the region (a target may be larger than its window).
  const uint64_t last_offset = r->size - 1;
  uint64_t start = dmi.get_start_address(), end = dmi.get_end_address();
  if (start > last_offset) {  // nothing of what the target describes lies in the window
    granted = false;
    start = end = addr - r->base;
  }
  end = std::min(end, last_offset);
  dmi.set_start_address(r->base + start);
  dmi.set_end_address(r->base + end);
  if (!granted) dmi.set_granted_access(tlm::tlm_dmi::DMI_ACCESS_NONE);
  return granted;
}

void Router::invalidate_direct_mem_ptr(int target, sc_dt::uint64 start, sc_dt::uint64 end) {
  for (const auto& [base, r] : regions_) {
    if (r.target != unsigned(target) || start > r.size - 1 || end < start) continue;
    const uint64_t lo = r.base + start, hi = r.base + std::min<uint64_t>(end, r.size - 1);
    for (unsigned i = 0; i < target_socket.size(); ++i) target_socket[i]->invalidate_direct_mem_ptr(lo, hi);
  }
}

void add_counters(CounterList& list, const std::string& prefix, const Router& router) {
  const Router::Counters c = router.counters();
  list.add(prefix + ".decode_misses", c.decode_misses);
  for (size_t t = 0; t < c.transactions.size(); ++t) {
    list.add(prefix + ".target" + std::to_string(t) + ".transactions", c.transactions[t]);
  }
}

}  // namespace arborist::vp
