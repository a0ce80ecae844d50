#pragma once
// A binary min-heap of 8-byte entries (g, slot) kept in a memory reached through a MemPort:
// the tree unit's open-set heap in its SRAM, and the same structure in system RAM for the
// spill level. Entries are ordered by (g, id): the cost first, the node's id on exact ties
// (the golden planners' order); ids are looked up only on ties, through `id_of`. A sift step
// reads both children of a node in one access (they are adjacent) and writes one entry.
#include <cstdint>
#include <functional>
#include <vector>

#include "arborist/vp/common/mem_port.hpp"
#include "arborist/vp/common/types.hpp"

namespace arborist::vp::toolbox {

class SramHeap {
 public:
  struct Entry {
    float g;
    accel::Slot slot;
  };
  // id_of(slot, t): the node's id (a state-table read at local time t).
  using IdOf = std::function<uint32_t(accel::Slot, sc_core::sc_time&)>;

  SramHeap(accel::MemPort& port, const char* what) : port_(port), what_(what) {}

  void reset(uint64_t base, uint32_t capacity_entries) {
    base_ = base;
    capacity_ = capacity_entries;
    size_ = 0;
  }
  uint32_t size() const { return size_; }
  uint32_t capacity() const { return capacity_; }
  bool empty() const { return size_ == 0; }
  bool full() const { return size_ >= capacity_; }
  // The top is held in a register: reading it costs nothing.
  const Entry& top() const { return top_; }

  // Both return false on a bus error (the caller's error code); time advances in t.
  bool push(const Entry& e, const IdOf& id_of, sc_core::sc_time& t);
  bool pop(const IdOf& id_of, sc_core::sc_time& t);

  // Entry order (g, id); `t` pays for id reads on ties.
  static bool less(const Entry& a, const Entry& b, const IdOf& id_of, sc_core::sc_time& t) {
    if (a.g != b.g) return a.g < b.g;
    if (a.slot == b.slot) return false;
    return id_of(a.slot, t) < id_of(b.slot, t);
  }

  // Every entry, in array order, read in bursts of `burst` entries (a scan of the wavefront).
  bool read_all(std::vector<Entry>& out, uint32_t burst, sc_core::sc_time& t);
  uint64_t reads() const { return reads_; }
  uint64_t writes() const { return writes_; }
  void reset_counters() { reads_ = writes_ = 0; }

 private:
  bool rd(uint32_t i, Entry* e, uint32_t n, sc_core::sc_time& t);
  bool wr(uint32_t i, const Entry& e, sc_core::sc_time& t);

  accel::MemPort& port_;
  const char* what_;
  uint64_t base_ = 0;
  uint32_t capacity_ = 0, size_ = 0;
  Entry top_{0.0f, accel::kNoSlot};
  uint64_t reads_ = 0, writes_ = 0;
};

}  // namespace arborist::vp::toolbox
