#include "arborist/vp/toolbox/sram_heap.hpp"

#include <algorithm>

namespace arborist::vp::toolbox {

bool SramHeap::rd(uint32_t i, Entry* e, uint32_t n, sc_core::sc_time& t) {
  ++reads_;
  return port_.read(base_ + uint64_t(i) * sizeof(Entry), e, n * sizeof(Entry), t) == tlm::TLM_OK_RESPONSE;
}

bool SramHeap::wr(uint32_t i, const Entry& e, sc_core::sc_time& t) {
  ++writes_;
  return port_.write(base_ + uint64_t(i) * sizeof(Entry), &e, sizeof(Entry), t) == tlm::TLM_OK_RESPONSE;
}

// Sift-up: the parent chain is read one entry per level; the new entry is written once, where
// it stops, and every parent it passes moves down one level.
bool SramHeap::push(const Entry& e, const IdOf& id_of, sc_core::sc_time& t) {
  uint32_t i = size_++;
  while (i > 0) {
    const uint32_t p = (i - 1) / 2;
    Entry pe;
    if (!rd(p, &pe, 1, t)) return false;
    if (!less(e, pe, id_of, t)) break;
    if (!wr(i, pe, t)) return false;
    i = p;
  }
  if (!wr(i, e, t)) return false;
  if (i == 0) top_ = e;
  return true;
}

// Pop: the last entry sifts down from the root; each level reads both children at once.
bool SramHeap::pop(const IdOf& id_of, sc_core::sc_time& t) {
  if (size_ == 0) return true;
  --size_;
  if (size_ == 0) return true;
  Entry last;
  if (!rd(size_, &last, 1, t)) return false;
  uint32_t i = 0;
  for (;;) {
    const uint32_t l = 2 * i + 1;
    if (l >= size_) break;
    Entry c[2];
    const uint32_t n = l + 1 < size_ ? 2 : 1;
    if (!rd(l, c, n, t)) return false;
    uint32_t k = 0;
    if (n == 2 && less(c[1], c[0], id_of, t)) k = 1;
    if (!less(c[k], last, id_of, t)) break;
    if (!wr(i, c[k], t)) return false;
    if (i == 0) top_ = c[k];
    i = l + k;
  }
  if (!wr(i, last, t)) return false;
  if (i == 0) top_ = last;
  return true;
}

bool SramHeap::read_all(std::vector<Entry>& out, uint32_t burst, sc_core::sc_time& t) {
  const size_t first = out.size();
  out.resize(first + size_);
  burst = burst ? burst : 1;
  for (uint32_t i = 0; i < size_; i += burst)
    if (!rd(i, out.data() + first + i, std::min(burst, size_ - i), t)) return false;
  return true;
}

}  // namespace arborist::vp::toolbox
