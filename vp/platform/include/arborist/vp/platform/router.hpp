#pragma once
// The platform bus: an address decoder between the initiators (the CPU now, the
// accelerator's DMA later; all bind `target_socket`) and the targets (bound to
// `initiator_socket`; the n-th bind is target index n). Each mapped region translates a
// global address to an offset from the region's base; the target sees only its offsets.
//
// Loosely timed: b_transport, transport_dbg and DMI are forwarded, the bus itself adds no
// delay (the initiators and targets model their own). nb_transport is not supported.
//
// A decode miss, or an access that runs past the end of its region, answers
// TLM_ADDRESS_ERROR_RESPONSE (and is counted); nothing on the bus path asserts or throws.
// DMI regions granted by a target are translated back to global addresses and clamped to the
// region; invalidations from a target are translated likewise and sent to every initiator.
//
// map() throws std::invalid_argument on an empty, wrapping or overlapping region (an
// elaboration-time configuration error); a region naming a target index that was never bound
// is an SC_REPORT_ERROR at the end of elaboration.
#include <cstdint>
#include <map>
#include <optional>
#include <vector>

#include <systemc>
#include <tlm>
#include <tlm_utils/multi_passthrough_initiator_socket.h>
#include <tlm_utils/multi_passthrough_target_socket.h>
#include "arborist/vp/common/counter_list.hpp"

namespace arborist::vp {

class Router : public sc_core::sc_module {
 public:
  struct Region {
    unsigned target = 0;
    uint64_t base = 0;
    uint64_t size = 0;
    uint64_t last() const { return base + (size - 1); }  // inclusive
  };
  struct Counters {
    std::vector<uint64_t> transactions;  // b_transport calls forwarded, per target index
    uint64_t decode_misses = 0;          // b_transport calls answered with an address error
  };

  static constexpr const char* kMsgType = "arborist/vp/platform/router";

  tlm_utils::multi_passthrough_target_socket<Router> target_socket;        // initiators bind here
  tlm_utils::multi_passthrough_initiator_socket<Router> initiator_socket;  // targets, in index order

  explicit Router(sc_core::sc_module_name name);

  // Maps [base, base + size) to offsets [0, size) of target `target_index`. A target may be
  // mapped more than once (aliases). Throws std::invalid_argument on size 0, on a region that
  // wraps past 2^64, or on one that overlaps a region mapped before. Call it during
  // elaboration: a map changed while running would leave DMI pointers stale.
  void map(unsigned target_index, uint64_t base, uint64_t size);

  std::vector<Region> regions() const;  // sorted by base
  std::optional<Region> decode(uint64_t address) const;

  uint64_t transactions(unsigned target_index) const;  // 0 for an index never used
  uint64_t decode_misses() const { return decode_misses_; }
  Counters counters() const { return {transactions_, decode_misses_}; }
  void reset_counters();

 private:
  void b_transport(int initiator, tlm::tlm_generic_payload& trans, sc_core::sc_time& delay);
  unsigned transport_dbg(int initiator, tlm::tlm_generic_payload& trans);
  bool get_direct_mem_ptr(int initiator, tlm::tlm_generic_payload& trans, tlm::tlm_dmi& dmi);
  void invalidate_direct_mem_ptr(int target, sc_dt::uint64 start, sc_dt::uint64 end);
  void end_of_elaboration() override;

  // The region holding `address` whose target is bound, or nullptr.
  const Region* find(uint64_t address) const;
  void miss(const tlm::tlm_generic_payload& trans, const char* why);

  std::map<uint64_t, Region> regions_;  // by base
  std::vector<uint64_t> transactions_;
  uint64_t decode_misses_ = 0;
  unsigned bound_targets_ = 0;  // known at the end of elaboration
  bool warned_ = false;
};

// prefix.decode_misses and prefix.target<i>.transactions.
void add_counters(CounterList& list, const std::string& prefix, const Router& router);

}  // namespace arborist::vp
