#include "arborist/vp/memory/multibank_sram.hpp"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include <sys/mman.h>

#include "arborist/vp/common/params.hpp"
#include "arborist/workloads/error.hpp"

namespace arborist::vp {

using sc_core::sc_time;

namespace {

std::string hex(uint64_t v) {
  char buf[24];
  std::snprintf(buf, sizeof buf, "0x%llx", static_cast<unsigned long long>(v));
  return buf;
}

// Bits [at, at + n) of a calendar word (n >= 1, at + n <= 64).
uint64_t run_mask(uint64_t n, uint64_t at) { return (n == 64 ? ~uint64_t(0) : ((uint64_t(1) << n) - 1)) << at; }

// Anonymous zero pages for an array of `bytes`, touched only where the run uses them (huge
// pages were tried for the large arrays: their faults cost more than they save here).
uint8_t* map_array(uint64_t bytes) {
  void* p = mmap(nullptr, bytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  return p == MAP_FAILED ? nullptr : static_cast<uint8_t*>(p);
}

}  // namespace

std::string MultiBankSram::config_error(const Config& c) {
  if (c.size_bytes == 0) return "size_bytes is 0";
  if (c.banks == 0) return "banks is 0";
  if (c.bank_width_bytes == 0) return "bank_width_bytes is 0";
  if (c.ports_per_bank == 0) return "ports_per_bank is 0";
  if (c.read_latency_cycles == 0) return "read_latency_cycles is 0 (an access occupies its port at least one cycle)";
  if (c.write_latency_cycles == 0) return "write_latency_cycles is 0 (an access occupies its port at least one cycle)";
  if (c.clock_period == sc_core::SC_ZERO_TIME) return "clock_period is 0";
  if (c.interleave != Config::Word && c.interleave != Config::Block) return "interleave is neither Word nor Block";
  const uint64_t stripe = uint64_t(c.banks) * c.bank_width_bytes;
  if (c.size_bytes % stripe != 0) {
    return "size_bytes (" + std::to_string(c.size_bytes) + ") is not a multiple of banks * bank_width_bytes (" +
           std::to_string(c.banks) + " * " + std::to_string(c.bank_width_bytes) + ")";
  }
  return {};
}

namespace {

const MultiBankSram::Config& validated(const MultiBankSram::Config& c, const char* name) {
  const std::string error = MultiBankSram::config_error(c);
  if (!error.empty()) throw std::invalid_argument(std::string(name) + ": " + error);
  return c;
}

}  // namespace

MultiBankSram::MultiBankSram(sc_core::sc_module_name name, const Config& config)
    : sc_module(name),
      socket("socket"),
      cfg_(validated(config, this->name())),
      width_(cfg_.bank_width_bytes),
      banks_(cfg_.banks),
      block_(cfg_.size_bytes / cfg_.banks),
      rows_read_(cfg_.banks, 0),
      rows_written_(cfg_.banks, 0),
      bytes_read_(cfg_.banks, 0),
      bytes_written_(cfg_.banks, 0),
      conflicts_(cfg_.banks, 0),
      stall_cycles_(cfg_.banks, 0),
      run_diff_read_(cfg_.banks + 1, 0),
      run_diff_written_(cfg_.banks + 1, 0),
      counters_(cfg_.banks),
      columns_(cfg_.banks * cfg_.ports_per_bank),
      rows_(cfg_.banks, 0),
      bytes_(cfg_.banks, 0) {
  mem_ = std::unique_ptr<uint8_t, ArrayDeleter>(map_array(cfg_.size_bytes), ArrayDeleter{cfg_.size_bytes});
  if (!mem_) {
    throw std::invalid_argument(std::string(this->name()) + ": cannot allocate size_bytes (" +
                                std::to_string(cfg_.size_bytes) + ")");
  }
  touched_.reserve(cfg_.banks);
  window_words_ = 64;  // 4096 cycles to begin with; grows to what the initiators ask for
  ring_mask_ = window_words_ - 1;
  ring_.assign(window_words_ * columns_, 0);
  full_.assign(window_words_ / 64 * columns_, 0);
  period_ = cfg_.clock_period.value();
  recip_period_ = ~uint64_t(0) / period_;
  fast_ = cfg_.interleave == Config::Word && cfg_.ports_per_bank == 1 && width_.shift >= 0 && banks_.shift >= 0;
  socket.bind(*this);
  simc_ = sc_core::sc_get_curr_simcontext();
}

void MultiBankSram::ArrayDeleter::operator()(uint8_t* p) const { munmap(p, bytes); }

MultiBankSram::Divisor::Divisor(uint64_t v) : d(v), shift(-1) {
  if (v != 0 && (v & (v - 1)) == 0) {
    shift = 0;
    while ((uint64_t(1) << shift) != v) ++shift;
  }
}

unsigned MultiBankSram::bank_of(uint64_t offset) const {
  if (cfg_.interleave == Config::Word) return unsigned(banks_.mod(width_.div(offset)));
  return unsigned(std::min<uint64_t>(block_.div(offset), cfg_.banks - 1));
}

const std::vector<MultiBankSram::BankCounters>& MultiBankSram::counters() const {
  // Single-row-per-bank accesses count their rows as a range of banks: a difference array
  // whose prefix sum is each bank's count of such rows, w bytes each.
  uint64_t run_read = 0, run_written = 0;
  for (unsigned b = 0; b < cfg_.banks; ++b) {
    run_read += run_diff_read_[b];
    run_written += run_diff_written_[b];
    BankCounters& c = counters_[b];
    c.reads = rows_read_[b] + run_read;
    c.writes = rows_written_[b] + run_written;
    c.bytes_read = bytes_read_[b] + run_read * cfg_.bank_width_bytes;
    c.bytes_written = bytes_written_[b] + run_written * cfg_.bank_width_bytes;
    c.conflicts = conflicts_[b];
    c.conflict_stall_cycles = stall_cycles_[b];
    // A port is busy latency cycles per row: derived here, not counted on every access.
    c.busy_cycles = c.reads * cfg_.read_latency_cycles + c.writes * cfg_.write_latency_cycles;
  }
  return counters_;
}

MultiBankSram::BankCounters MultiBankSram::total() const {
  BankCounters t;
  counters();
  for (const BankCounters& c : counters_) {
    t.reads += c.reads;
    t.writes += c.writes;
    t.bytes_read += c.bytes_read;
    t.bytes_written += c.bytes_written;
    t.conflicts += c.conflicts;
    t.conflict_stall_cycles += c.conflict_stall_cycles;
    t.busy_cycles += c.busy_cycles;
  }
  return t;
}

void MultiBankSram::reset_counters() {
  for (auto* v : {&rows_read_, &rows_written_, &bytes_read_, &bytes_written_, &conflicts_, &stall_cycles_,
                 &run_diff_read_, &run_diff_written_})
    std::fill(v->begin(), v->end(), uint64_t(0));
}

void MultiBankSram::end_of_elaboration() { elaborated_ = true; }

void MultiBankSram::set_dmi_enabled(bool enabled) {
  const bool revoke = dmi_enabled_ && !enabled;
  dmi_enabled_ = enabled;
  if (revoke) revoke_dmi();
}

void MultiBankSram::revoke_dmi() {
  // Before the end of elaboration nobody can hold a pointer (and the port is not bound yet).
  if (elaborated_)
    for (int i = 0; i < socket.size(); ++i) socket[i]->invalidate_direct_mem_ptr(0, cfg_.size_bytes - 1);
}

void MultiBankSram::set_dmi_withdrawn(bool withdrawn) {
  if (withdrawn == dmi_withdrawn_) return;
  dmi_withdrawn_ = withdrawn;
  if (dmi_enabled_) revoke_dmi();
}

void MultiBankSram::warn_once(const char* what, const std::string& text) {
  // The initiator sees the error response; one warning tells the user, later ones stay quiet
  // unless the verbosity asks for them.
  const std::string msg = std::string(what) + ": " + text;
  if (!warned_) {
    warned_ = true;
    SC_REPORT_WARNING(kMsgType, (std::string(name()) + ": " + msg + " (further bad accesses at SC_DEBUG)").c_str());
  } else {
    SC_REPORT_INFO_VERB(kMsgType, (std::string(name()) + ": " + msg).c_str(), sc_core::SC_DEBUG);
  }
}

void MultiBankSram::tally_range(uint64_t offset, uint64_t n, uint64_t times) {
  if (n == 0 || times == 0) return;
  const uint64_t w = cfg_.bank_width_bytes;
  const uint64_t first_row = width_.div(offset), last_row = width_.div(offset + n - 1);
  const auto add = [&](unsigned b, uint64_t rows, uint64_t bytes) {
    if (rows_[b] == 0) touched_.push_back(b);
    rows_[b] += rows * times;
    bytes_[b] += bytes * times;
  };
  if (cfg_.interleave == Config::Word) {
    // Rows go round the banks: each bank gets rows / banks of them, the first rows % banks
    // banks from the first one more; w bytes each, less the parts of the first and last row
    // outside the range. A loop over the banks, not over the rows.
    const uint64_t rows = last_row - first_row + 1, full = rows / cfg_.banks, rem = rows % cfg_.banks;
    const unsigned b0 = unsigned(banks_.mod(first_row));
    const uint64_t k_end = std::min<uint64_t>(rows, cfg_.banks);
    for (uint64_t k = 0; k < k_end; ++k) {
      unsigned b = b0 + unsigned(k);
      if (b >= cfg_.banks) b -= cfg_.banks;
      const uint64_t r = full + (k < rem);
      add(b, r, r * w);
    }
    bytes_[b0] -= (offset - first_row * w) * times;
    bytes_[banks_.mod(last_row)] -= ((last_row + 1) * w - (offset + n)) * times;
    return;
  }
  unsigned b = bank_of(first_row * w);
  for (uint64_t row = first_row; row <= last_row; ++row) {
    const uint64_t lo = std::max(offset, row * w), hi = std::min(offset + n, (row + 1) * w);
    add(b, 1, hi - lo);
    if (block_.mod(hi) == 0) ++b;  // the next row's bank, without a division per row
  }
}

void MultiBankSram::cal_advance(uint64_t now_cycle) {
  const uint64_t word = now_cycle >> 6;
  if (word <= base_word_) return;
  // The slots of the dropped words become the slots of the words entering the window.
  const uint64_t n = std::min(word - base_word_, window_words_);
  // Their slots are one or two contiguous runs of the ring.
  const uint64_t first = base_word_ & ring_mask_, run = std::min(n, window_words_ - first);
  std::fill_n(&ring_[first * columns_], run * columns_, uint64_t(0));
  std::fill_n(&ring_[0], (n - run) * columns_, uint64_t(0));
  // And their "known full" marks, a group of 64 words at a time.
  for (uint64_t k = base_word_; k < base_word_ + n;) {
    const uint64_t bit = k & 63, m = std::min<uint64_t>(64 - bit, base_word_ + n - k);
    const uint64_t keep = ~run_mask(m, bit);
    uint64_t* g = full_group(k >> 6, 0);
    for (unsigned c = 0; c < columns_; ++c) g[c] &= keep;
    k += m;
  }
  base_word_ = word;
}

void MultiBankSram::cal_grow(uint64_t word) {
  uint64_t w = window_words_;
  while (word >= base_word_ + w) w *= 2;
  std::vector<uint64_t> ring(w * columns_, 0);
  for (uint64_t k = base_word_; k < base_word_ + window_words_; ++k)
    std::copy_n(cal_word(k, 0), columns_, &ring[(k & (w - 1)) * columns_]);
  ring_.swap(ring);
  window_words_ = w;
  ring_mask_ = w - 1;
  full_.assign(w / 64 * columns_, 0);  // marks are hints: starting again from none is valid
}

uint64_t MultiBankSram::cal_first_free(unsigned column, uint64_t c, uint64_t length) {
  uint64_t s = c;
  const uint64_t end_word = base_word_ + window_words_;
  for (;;) {
    // The first free cycle from s: skip the words known to be full a group at a time, others
    // a word at a time (marking the full ones a search meets: a word stays full until past).
    for (;;) {
      const uint64_t word = s >> 6;
      if (word >= end_word) return s;  // past the window: all free
      uint64_t& marks = *full_group(word >> 6, column);
      const uint64_t ahead = marks >> (word & 63);
      if (ahead & 1) {
        s = (word + (~ahead ? static_cast<uint64_t>(__builtin_ctzll(~ahead)) : 64)) << 6;
        continue;
      }
      const uint64_t bits = *cal_word(word, column);
      const uint64_t free_bits = ~bits & (~uint64_t(0) << (s & 63));
      if (free_bits) {
        s = (s & ~uint64_t(63)) + static_cast<uint64_t>(__builtin_ctzll(free_bits));
        break;
      }
      if (bits == ~uint64_t(0)) marks |= uint64_t(1) << (word & 63);
      s = (word + 1) << 6;
    }
    // The first busy cycle in [s + 1, s + length), a word at a time.
    const uint64_t end = s + length;
    uint64_t e = s + 1, busy_at = end;
    while (e < end) {
      const uint64_t bit = e & 63, n = std::min<uint64_t>(64 - bit, end - e);
      const uint64_t hit = cal_peek(e >> 6, column) & run_mask(n, bit);
      if (hit) {
        busy_at = (e & ~uint64_t(63)) + static_cast<uint64_t>(__builtin_ctzll(hit));
        break;
      }
      e += n;
    }
    if (busy_at == end) return s;
    s = busy_at + 1;
  }
}

void MultiBankSram::cal_set(unsigned column, uint64_t start, uint64_t length) {
  const uint64_t end = start + length;
  cal_reach((end - 1) >> 6);
  for (uint64_t c = start; c < end;) {
    const uint64_t bit = c & 63, n = std::min<uint64_t>(64 - bit, end - c);
    *cal_word(c >> 6, column) |= run_mask(n, bit);
    c += n;
  }
}

uint64_t MultiBankSram::reserve(unsigned bank, uint64_t cycle, uint64_t length) {
  const unsigned first = bank * cfg_.ports_per_bank, n = cfg_.ports_per_bank;
  uint64_t best = UINT64_MAX;
  unsigned best_port = 0;
  for (unsigned p = 0; p < n; ++p) {
    const uint64_t s = cal_first_free(first + p, cycle, length);
    if (s < best) {
      best = s;
      best_port = p;
      if (s == cycle) break;  // cannot do better than the requested cycle
    }
  }
  cal_set(first + best_port, best, length);
  return best;
}

void MultiBankSram::advance_to(uint64_t now) {
  now_value_ = now;
  now_cycle_ = now_value_ / period_;
  // Reservations that ended before the current cycle cannot matter to any later request:
  // every request is issued at sc_time_stamp() or later.
  cal_advance(now_cycle_);
}

uint64_t MultiBankSram::take_rows(unsigned b0, uint64_t count, uint64_t cycle, uint64_t latency) {
  const uint64_t word = cycle >> 6, bit = cycle & 63, mask = run_mask(latency, bit);
  uint64_t* row_words = cal_word(word, 0);
  uint64_t done = cycle + latency;
  for (unsigned b = b0; b < b0 + count; ++b) {
    const uint64_t busy = row_words[b];
    if (!(busy & mask)) {
      row_words[b] = busy | mask;
      continue;
    }
    // The first start from `cycle` on with `latency` free cycles: the positions of this word
    // whose run of latency cycles is free and inside it; if none, the general search (a run
    // that crosses into the next word, or beyond).
    uint64_t fits = ~busy & (~uint64_t(0) >> (latency - 1)) & (~uint64_t(0) << bit);
    for (uint64_t k = 1; k < latency && fits; ++k) fits &= ~busy >> k;
    uint64_t start;
    if (fits) {
      const uint64_t p = static_cast<uint64_t>(__builtin_ctzll(fits));
      row_words[b] = busy | (mask >> bit << p);
      start = (word << 6) + p;
    } else {
      start = reserve(b, cycle, latency);
      row_words = cal_word(word, 0);  // reserve may have grown the ring
    }
    ++conflicts_[b];
    stall_cycles_[b] += start - cycle;
    done = std::max(done, start + latency);
  }
  return done;
}

uint64_t MultiBankSram::time_access_general(bool is_read, uint64_t addr, uint64_t extent, uint64_t len, uint64_t cycle) {
  const uint64_t latency = is_read ? cfg_.read_latency_cycles : cfg_.write_latency_cycles;
  uint64_t* const rows = is_read ? rows_read_.data() : rows_written_.data();
  uint64_t* const bytes = is_read ? bytes_read_.data() : bytes_written_.data();
  const auto conflict = [&](unsigned b, uint64_t start) {
    ++conflicts_[b];
    stall_cycles_[b] += start - cycle;
  };
  const uint64_t w = cfg_.bank_width_bytes;
  const uint64_t first_row = width_.div(addr), last_row = width_.div(addr + extent - 1);
  const unsigned n_banks = cfg_.banks;
  if (cfg_.interleave == Config::Word && extent == len && last_row - first_row < n_banks) {
    // The common case: every row of the access is in a different bank (one row each). Every
    // row carries w bytes (counted with the rows) but the first and the last, which may carry
    // part of one: their shortfall is taken off here.
    const unsigned first_bank = unsigned(banks_.mod(first_row));
    const uint64_t n = last_row - first_row + 1;
    bytes[first_bank] -= addr - first_row * w;
    bytes[banks_.mod(last_row)] -= (last_row + 1) * w - (addr + extent);
    // The rows of the run are counted as one range, not bank by bank (see counters()).
    std::vector<uint64_t>& runs = is_read ? run_diff_read_ : run_diff_written_;
    const uint64_t n1 = std::min<uint64_t>(n, n_banks - first_bank);  // the run before it wraps
    ++runs[first_bank];
    --runs[first_bank + n1];
    if (n1 < n) {
      ++runs[0];
      --runs[n - n1];
    }
    if (cfg_.ports_per_bank == 1 && (cycle & 63) + latency <= 64) {
      // Single-ported banks, the whole access in one calendar word: the banks of the access
      // are adjacent words of the ring; test and set in place.
      const uint64_t word = cycle >> 6;
      if (word >= base_word_ + window_words_) cal_reach(word);
      const uint64_t mask = run_mask(latency, cycle & 63);
      uint64_t* row_words = cal_word(word, 0);
      uint64_t hits = 0;
      for (uint64_t i = 0; i < n1; ++i) hits |= row_words[first_bank + i] & mask;
      for (uint64_t i = 0; i < n - n1; ++i) hits |= row_words[i] & mask;
      if (!hits) {  // no bank of the access is busy: the usual case
        for (uint64_t i = 0; i < n1; ++i) row_words[first_bank + i] |= mask;
        for (uint64_t i = 0; i < n - n1; ++i) row_words[i] |= mask;
        return cycle + latency;
      }
      const uint64_t done = take_rows(first_bank, n1, cycle, latency);
      return n1 < n ? std::max(done, take_rows(0, n - n1, cycle, latency)) : done;
    }
    uint64_t done = cycle + latency;
    unsigned b = first_bank;
    for (uint64_t r = 0; r < n; ++r) {
      const uint64_t start = reserve(b, cycle, latency);
      if (start > cycle) conflict(b, start);
      done = std::max(done, start + latency);
      if (++b == n_banks) b = 0;
    }
    return done;
  }
  // Rows repeat on a bank (a wide burst, a streaming width): each bank's rows back to back.
  uint64_t done = cycle;
  const uint64_t full_sweeps = len / extent, tail = len % extent;
  touched_.clear();
  tally_range(addr, extent, full_sweeps);
  tally_range(addr, tail, 1);
  for (unsigned b : touched_) {
    const uint64_t start = reserve(b, cycle, rows_[b] * latency);
    done = std::max(done, start + rows_[b] * latency);
    rows[b] += rows_[b];
    bytes[b] += bytes_[b];
    if (start > cycle) conflict(b, start);
    rows_[b] = bytes_[b] = 0;
  }
  return done;
}

tlm::tlm_sync_enum MultiBankSram::nb_transport_fw(tlm::tlm_generic_payload& trans, tlm::tlm_phase& phase,
                                                  sc_time& delay) {
  // Loosely timed only: a BEGIN_REQ completes at once, timed as b_transport times it.
  if (phase != tlm::BEGIN_REQ) {
    warn_once("protocol error", "nb_transport_fw in a phase other than BEGIN_REQ");
    trans.set_response_status(tlm::TLM_GENERIC_ERROR_RESPONSE);
    return tlm::TLM_COMPLETED;
  }
  b_transport(trans, delay);
  phase = tlm::BEGIN_RESP;
  return tlm::TLM_COMPLETED;
}

void MultiBankSram::b_transport(tlm::tlm_generic_payload& trans, sc_time& delay) {
  const tlm::tlm_command cmd = trans.get_command();
  const uint64_t addr = trans.get_address();
  const uint64_t len = trans.get_data_length();
  const uint64_t sw = trans.get_streaming_width();
  unsigned char* const ptr = trans.get_data_ptr();
  const unsigned char* const be = trans.get_byte_enable_ptr();
  const uint64_t be_len = trans.get_byte_enable_length();

  if (cmd != tlm::TLM_READ_COMMAND && cmd != tlm::TLM_WRITE_COMMAND && cmd != tlm::TLM_IGNORE_COMMAND) {
    warn_once("unknown command", "command " + std::to_string(int(cmd)));
    trans.set_response_status(tlm::TLM_COMMAND_ERROR_RESPONSE);
    return;
  }
  if (len == 0 || sw == 0) {
    warn_once("burst error", "data length " + std::to_string(len) + ", streaming width " + std::to_string(sw));
    trans.set_response_status(tlm::TLM_BURST_ERROR_RESPONSE);
    return;
  }
  const uint64_t extent = std::min(len, sw);  // the bytes of the array the transaction covers
  if (addr >= cfg_.size_bytes || extent > cfg_.size_bytes - addr) {
    warn_once("address error", "access of " + std::to_string(extent) + " bytes at " + hex(addr) +
                                   " does not fit in the " + std::to_string(cfg_.size_bytes) + " bytes of the array");
    trans.set_response_status(tlm::TLM_ADDRESS_ERROR_RESPONSE);
    return;
  }
  if (cmd == tlm::TLM_IGNORE_COMMAND) {  // a valid no-op: no data, no time, no counters
    trans.set_response_status(tlm::TLM_OK_RESPONSE);
    return;
  }
  if (!ptr) {
    warn_once("generic error", "no data pointer");
    trans.set_response_status(tlm::TLM_GENERIC_ERROR_RESPONSE);
    return;
  }
  if (be && be_len == 0) {
    warn_once("byte enable error", "byte enable pointer with length 0");
    trans.set_response_status(tlm::TLM_BYTE_ENABLE_ERROR_RESPONSE);
    return;
  }

  const bool is_read = cmd == tlm::TLM_READ_COMMAND;
  uint64_t x, cycle;
  if (!capture(delay, x, cycle)) {
    // Only a broken initiator is this far ahead of simulated time; the calendar would have to
    // span all of it.
    warn_once("timing error", "access at cycle " + std::to_string(cycle) + " is more than " +
                                  std::to_string(kMaxLeadCycles) + " cycles ahead of the simulation time");
    trans.set_response_status(tlm::TLM_GENERIC_ERROR_RESPONSE);
    return;
  }
  // Data. The streaming width repeats the same `extent` bytes; byte enables repeat with be_len.
  uint8_t* const mem = mem_.get() + addr;
  if (!be && extent == len) {
    if (is_read) std::memcpy(ptr, mem, len);
    else std::memcpy(mem, ptr, len);
  } else {
    for (uint64_t i = 0; i < len; ++i) {
      if (be && be[i % be_len] != TLM_BYTE_ENABLED) continue;
      if (is_read) ptr[i] = mem[i % extent];
      else mem[i % extent] = ptr[i];
    }
  }
  complete(time_access(is_read, addr, extent, len, cycle), x, delay);
  trans.set_dmi_allowed(dmi_enabled_);
  trans.set_response_status(tlm::TLM_OK_RESPONSE);
}

tlm::tlm_response_status MultiBankSram::access_refused(bool is_read, uint64_t addr, uint8_t* data, uint64_t len,
                                                       sc_time& delay) {
  tlm::tlm_generic_payload p;
  p.set_command(is_read ? tlm::TLM_READ_COMMAND : tlm::TLM_WRITE_COMMAND);
  p.set_address(addr);
  p.set_data_ptr(data);
  p.set_data_length(uint32_t(len));
  p.set_streaming_width(uint32_t(len));
  b_transport(p, delay);
  return p.get_response_status();
}

unsigned MultiBankSram::transport_dbg(tlm::tlm_generic_payload& trans) {
  // Debug access: no time, no counters; byte enables and streaming width are not used.
  const tlm::tlm_command cmd = trans.get_command();
  const uint64_t addr = trans.get_address();
  if (addr >= cfg_.size_bytes || !trans.get_data_ptr()) {
    trans.set_response_status(addr >= cfg_.size_bytes ? tlm::TLM_ADDRESS_ERROR_RESPONSE
                                                      : tlm::TLM_GENERIC_ERROR_RESPONSE);
    return 0;
  }
  const uint64_t n = std::min<uint64_t>(trans.get_data_length(), cfg_.size_bytes - addr);
  if (cmd == tlm::TLM_READ_COMMAND) std::memcpy(trans.get_data_ptr(), mem_.get() + addr, n);
  else if (cmd == tlm::TLM_WRITE_COMMAND) std::memcpy(mem_.get() + addr, trans.get_data_ptr(), n);
  else {
    trans.set_response_status(tlm::TLM_OK_RESPONSE);
    return 0;
  }
  trans.set_response_status(tlm::TLM_OK_RESPONSE);
  return unsigned(n);
}

bool MultiBankSram::get_direct_mem_ptr(tlm::tlm_generic_payload& trans, tlm::tlm_dmi& dmi) {
  const uint64_t addr = trans.get_address();
  if (addr >= cfg_.size_bytes) {  // no DMI past the end (the router never sends us there)
    dmi.set_start_address(cfg_.size_bytes);
    dmi.set_end_address(~sc_dt::uint64(0));
    dmi.set_granted_access(tlm::tlm_dmi::DMI_ACCESS_NONE);
    return false;
  }
  dmi.set_start_address(0);
  dmi.set_end_address(cfg_.size_bytes - 1);
  if (!dmi_enabled_ || dmi_withdrawn_) {
    dmi.set_granted_access(tlm::tlm_dmi::DMI_ACCESS_NONE);
    return false;
  }
  dmi.set_dmi_ptr(mem_.get());
  dmi.set_granted_access(tlm::tlm_dmi::DMI_ACCESS_READ_WRITE);
  dmi.set_read_latency(cfg_.read_latency_cycles * cfg_.clock_period);
  dmi.set_write_latency(cfg_.write_latency_cycles * cfg_.clock_period);
  return true;
}

namespace {

void add_bank(CounterList& list, const std::string& prefix, const MultiBankSram::BankCounters& c) {
  list.add(prefix + ".reads", c.reads);
  list.add(prefix + ".writes", c.writes);
  list.add(prefix + ".bytes_read", c.bytes_read);
  list.add(prefix + ".bytes_written", c.bytes_written);
  list.add(prefix + ".conflicts", c.conflicts);
  list.add(prefix + ".conflict_stall_cycles", c.conflict_stall_cycles);
  list.add(prefix + ".busy_cycles", c.busy_cycles);
}

}  // namespace

void add_counters(CounterList& list, const std::string& prefix, const MultiBankSram& sram) {
  add_bank(list, prefix, sram.total());
  for (size_t b = 0; b < sram.counters().size(); ++b) add_bank(list, prefix + ".bank" + std::to_string(b), sram.counters()[b]);
}

void MultiBankSram::declare_params(ParamSet& p, const std::string& n, const std::string& what, const Config& d) {
  using Range = ParamSet::Range;
  p.declare(n + ".size", std::to_string(d.size_bytes), "bytes", what + ": capacity",
            Range::integer(1, kMaxMemoryBytes));
  p.declare(n + ".banks", std::to_string(d.banks), "count", what + ": banks", Range::integer(1, kMaxBanks));
  p.declare(n + ".bank_width", std::to_string(d.bank_width_bytes), "bytes", what + ": bytes per bank row",
            Range::integer(1, kMaxRowBytes));
  p.declare(n + ".read_latency", std::to_string(d.read_latency_cycles), "cycles", what + ": read latency",
            Range::integer(1, 65536));
  p.declare(n + ".write_latency", std::to_string(d.write_latency_cycles), "cycles", what + ": write latency",
            Range::integer(1, 65536));
  p.declare(n + ".ports", std::to_string(d.ports_per_bank), "count", what + ": ports per bank",
            Range::integer(1, kMaxPorts));
}

MultiBankSram::Config MultiBankSram::read_params(const ParamSet& p, const std::string& n, const sc_time& period) {
  Config c;
  c.size_bytes = p.get_u64(n + ".size");
  c.banks = static_cast<unsigned>(p.get_u64(n + ".banks"));
  c.bank_width_bytes = static_cast<unsigned>(p.get_u64(n + ".bank_width"));
  c.read_latency_cycles = static_cast<unsigned>(p.get_u64(n + ".read_latency"));
  c.write_latency_cycles = static_cast<unsigned>(p.get_u64(n + ".write_latency"));
  c.ports_per_bank = static_cast<unsigned>(p.get_u64(n + ".ports"));
  c.interleave = Config::Word;
  c.clock_period = period;
  const std::string err = config_error(c);
  if (!err.empty()) throw InputError(n + ".*", err);
  return c;
}

}  // namespace arborist::vp
