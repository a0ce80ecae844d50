#pragma once
// The Query Identifier's RTL (rtl/pqr/query_identifier.sv, Verilated) behind the block's one
// interface, QueryIdentifierIf: chosen by accel.pqr.qid.model=rtl. A call of identify() clocks
// the Verilated model itself, one cycle per clock period from the first clock edge at or after
// the call's local time: each entry is offered from the cycle it is in the list storage (the
// TLM model's BoundedFifo ahead of the identifier, up to width a cycle, in list order); the
// reads the RTL issues are served through `points` and `states` from the platform's memories
// at the RTL's issue cycle, in the TLM model's order (a record, then its state, lane by lane),
// so bank conflicts are the memories'; the group's data goes back to the RTL in the cycle its
// last read completes, and each valid query leaves at the end of the cycle the RTL outputs it.
// Cycles in which the RTL only waits (for data or for an entry) are skipped.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <systemc>

#include "arborist/rtl/rtl_block.hpp"
#include "arborist/vp/common/counter_list.hpp"
#include "arborist/vp/common/mem_port.hpp"
#include "arborist/vp/pqr/bounded_fifo.hpp"
#include "arborist/vp/pqr/query_identifier.hpp"
#include "arborist/vp/pqr/query_identifier_if.hpp"

namespace arborist::rtl {

class QueryIdentifierRtl : public sc_core::sc_module, public vp::pqr::QueryIdentifierIf, public RtlBlock {
 public:
  static constexpr const char* kMsgType = "arborist/rtl/query_identifier";
  enum class Variant { Chip, TreeFlip };  // TreeFlip: the test-only broken build (z's own tree taken)
  // The RTL's group width and compare stages, fixed when it is Verilated (rtl/CMakeLists.txt).
  static unsigned width();
  static unsigned check_cycles();
  // "" when `c` is what the RTL implements, else what is not, naming the parameter under
  // `prefix`. The baseline (enabled=false) is the RTL offered one entry a group.
  static std::string config_error(const vp::pqr::QueryIdentifier::Config& c, const std::string& prefix);

  // Throws std::invalid_argument on a config_error.
  QueryIdentifierRtl(sc_core::sc_module_name name, const vp::pqr::QueryIdentifier::Config& cfg,
                     Variant variant = Variant::Chip);
  ~QueryIdentifierRtl() override;

  vp::accel::MemPort points;  // bind to PointMemory::socket
  vp::accel::MemPort states;  // bind to the state memory

  bool identify(const std::vector<vp::accel::NeighbourEntry>& list, const std::vector<sc_core::sc_time>& at, int dims,
                std::vector<vp::pqr::ValidQuery>& out, sc_core::sc_time& t) override;
  bool identify(const std::vector<vp::accel::NeighbourEntry>& list, const std::vector<sc_core::sc_time>& at, int dims,
                const vp::pqr::Origin& z, std::vector<vp::pqr::ValidQuery>& out, sc_core::sc_time& t) override;
  void identify_batch(const std::vector<vp::pqr::IdentifyRequest>& in, int dims,
                      std::vector<vp::pqr::IdentifyResponse>& out) override;
  void set_state_base(uint64_t base) override { cfg_.state_base = base; }

  // The TLM model's counters (QueryIdentifier::add_counters), with its names.
  void add_counters(vp::CounterList& list, const std::string& prefix) const override;
  void reset_counters() override;
  void trace(const std::string& path) override;

  const vp::pqr::QueryIdentifier::Counters& counters() const { return c_; }
  uint64_t last_cycles() const { return last_cycles_; }  // the RTL cycles of the last identify()
  // Each group of the last identify() as the RTL's ports show it, in cycles from the call's
  // first clock edge: its issue (rd_valid), its data back (rsp_valid), the end of its output
  // cycle (out_valid), and its entries.
  struct Group {
    uint64_t issue, back, leave;
    unsigned entries;
  };
  const std::vector<Group>& last_groups() const { return groups_; }

 private:
  struct Model;
  bool run(const std::vector<vp::accel::NeighbourEntry>& list, const std::vector<sc_core::sc_time>& at, int dims,
           const vp::pqr::Origin* z, std::vector<vp::pqr::ValidQuery>& out, sc_core::sc_time& t);
  void tick(uint64_t cycle);

  vp::pqr::QueryIdentifier::Config cfg_;
  std::unique_ptr<Model> m_;
  vp::pqr::QueryIdentifier::Counters c_;
  vp::pqr::BoundedFifo list_fifo_;  // the list storage ahead of the identifier (list_entries > 0)
  std::vector<sc_core::sc_time> in_at_;
  std::vector<uint32_t> order_;
  std::vector<Group> groups_;
  uint64_t trace_base_ = 0, trace_last_ = 0;
  uint64_t last_cycles_ = 0;
};

}  // namespace arborist::rtl
