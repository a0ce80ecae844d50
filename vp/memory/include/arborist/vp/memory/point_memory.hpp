#pragma once
// The accelerator's Point Memory as its blocks see it: one address space of point records
// (DIMS float32 each, slot-major) whose first `capacity` bytes are the on-chip multi-bank
// SRAM and whose remainder spills to a region of system RAM that firmware provides
// (POINT_SPILL_ADDR/BYTES). A spilled access costs what the system bus and RAM charge for it,
// so a query larger than the on-chip memory runs, slower, and gives the same result.
//
// Every block that reads points (the KD-tree constructor, the bucket units, the query
// identifier, the collision and control units) binds its own initiator socket to `socket`.
// An access that straddles the capacity is split in two and completes when both parts do.
//
// Record rows (record_row_bytes > 0, the Point Memory of a design without PQR's banking): the
// on-chip SRAM holds one point record per row of record_row_bytes (record r at SRAM byte
// r * record_row_bytes), so every access reads or writes one record: an access covering k
// records (a bucket-cache line, a DMA burst) is k SRAM accesses, issued together, which the
// SRAM's ports serialize. The record size is the query's (set_dims); the SRAM must then be
// capacity / 4 * record_row_bytes large (record_sram_bytes), enough for one-float records.
#include <cstdint>
#include <string>

#include <systemc>
#include <tlm>
#include <tlm_utils/simple_initiator_socket.h>

#include "arborist/vp/common/direct_access_if.hpp"
#include "arborist/vp/memory/multibank_sram.hpp"
#include "arborist/vp/memory/point_memory_if.hpp"

namespace arborist::vp {

// The target implements the forward interface itself, as MultiBankSram does, and answers a
// plain read or write without a payload (DirectAccessIf) the way b_transport answers it.
class PointMemory final : public sc_core::sc_module,
                          public PointMemoryIf,
                          public tlm::tlm_fw_transport_if<>,
                          public DirectAccessIf {
 public:
  tlm::tlm_target_socket<32, tlm::tlm_base_protocol_types, 0> socket;  // the blocks, any number
  tlm_utils::simple_initiator_socket<PointMemory> sram;            // the on-chip MultiBankSram
  tlm_utils::simple_initiator_socket<PointMemory> spill;           // the system bus (spill region)

  PointMemory(sc_core::sc_module_name name, uint64_t capacity_bytes, unsigned record_row_bytes = 0);

  uint64_t capacity() const override { return capacity_; }
  // Record rows: the SRAM size they need for `capacity_bytes` of records (0: not record rows).
  static uint64_t record_sram_bytes(uint64_t capacity_bytes, unsigned record_row_bytes) {
    return capacity_bytes / 4 * record_row_bytes;
  }
  unsigned record_row_bytes() const { return row_; }
  // The record size (floats) of the current query; with record rows a record must fit a row
  // (an error report otherwise, and the setting is ignored).
  void set_dims(unsigned dims) override;
  // The spill region: system-bus address and size (0: no spill; accesses past the capacity
  // then get TLM_ADDRESS_ERROR_RESPONSE).
  void set_spill(uint64_t base, uint64_t bytes) override {
    spill_base_ = base;
    spill_bytes_ = bytes;
  }
  uint64_t spill_bytes() const { return spill_bytes_; }
  uint64_t spilled_accesses() const { return spilled_; }
  void reset_counters() { spilled_ = 0; }

  tlm::tlm_response_status access(bool is_read, uint64_t addr, uint8_t* data, uint64_t len,
                                  sc_core::sc_time& delay) override;

 private:
  void end_of_elaboration() override;
  void b_transport(tlm::tlm_generic_payload& trans, sc_core::sc_time& delay) override;
  tlm::tlm_sync_enum nb_transport_fw(tlm::tlm_generic_payload& trans, tlm::tlm_phase& phase,
                                     sc_core::sc_time& delay) override;
  unsigned transport_dbg(tlm::tlm_generic_payload& trans) override;
  bool get_direct_mem_ptr(tlm::tlm_generic_payload&, tlm::tlm_dmi&) override { return false; }
  // A read or write of [addr, addr + len), split at the capacity; both parts at `delay`.
  tlm::tlm_response_status transfer(tlm::tlm_command cmd, uint64_t addr, unsigned char* ptr, uint32_t len,
                                    sc_core::sc_time& delay, bool debug, unsigned* dbg_bytes);
  tlm::tlm_response_status part(bool on_chip, tlm::tlm_command cmd, uint64_t addr, unsigned char* ptr, uint32_t len,
                                sc_core::sc_time& delay, bool debug, unsigned* dbg_bytes);

  // The on-chip range [addr, addr + len): one access, or one per record with record rows.
  tlm::tlm_response_status on_chip(tlm::tlm_command cmd, uint64_t addr, unsigned char* ptr, uint32_t len,
                                   sc_core::sc_time& delay, bool debug, unsigned* dbg_bytes);

  uint64_t capacity_, spill_base_ = 0, spill_bytes_ = 0, spilled_ = 0;
  unsigned row_ = 0;        // record_row_bytes (0: the SRAM at the logical addresses)
  unsigned record_ = 8;     // bytes of one record (dims * 4)
  tlm::tlm_generic_payload sram_pl_, spill_pl_;
  MultiBankSram* sram_direct_ = nullptr;  // the on-chip SRAM when `sram` is bound straight to one
};

}  // namespace arborist::vp
