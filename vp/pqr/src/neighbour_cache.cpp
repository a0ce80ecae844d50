#include "arborist/vp/pqr/neighbour_cache.hpp"

#include <algorithm>
#include <stdexcept>

#include "arborist/vp/common/counter_list.hpp"
#include "arborist/vp/common/types.hpp"
#include "arborist/workloads/error.hpp"

namespace arborist::vp::pqr {

using accel::NeighbourEntry;
using accel::Slot;
using sc_core::sc_time;

namespace {

constexpr uint64_t kEntryBytes = sizeof(NeighbourEntry);

MultiBankSram::Config ring_config(const NeighbourCache::Config& c) {
  // One bank per entry of a burst, 8 bytes wide, word-interleaved: any run of up to
  // burst_entries consecutive entries touches each bank at most once (one row access).
  MultiBankSram::Config s;
  s.size_bytes = c.capacity_bytes;
  s.banks = c.burst_entries;
  s.bank_width_bytes = kEntryBytes;
  s.interleave = MultiBankSram::Config::Word;
  s.read_latency_cycles = c.read_latency_cycles;
  s.write_latency_cycles = c.write_latency_cycles;
  s.ports_per_bank = 1;
  s.clock_period = c.clock.period;
  return s;
}

const NeighbourCache::Config& checked(const char* name, const NeighbourCache::Config& c) {
  const std::string e = NeighbourCache::config_error(c);
  if (!e.empty()) throw std::invalid_argument(std::string(name) + ": " + e);
  return c;
}

}  // namespace

std::string NeighbourCache::config_error(const Config& c) {
  if (c.burst_entries == 0) return "burst_entries is 0";
  if (c.tag_entries == 0) return "tag_entries is 0";
  if (c.capacity_bytes == 0 || c.capacity_bytes % (kEntryBytes * c.burst_entries) != 0)
    return "capacity_bytes (" + std::to_string(c.capacity_bytes) + ") is not a non-zero multiple of 8 * burst_entries";
  if (c.clock.period == sc_core::SC_ZERO_TIME) return "clock period is 0";
  const std::string s = MultiBankSram::config_error(ring_config(c));
  if (!s.empty()) return "ring SRAM: " + s;
  return {};
}

NeighbourCache::NeighbourCache(sc_core::sc_module_name name) : NeighbourCache(name, Config()) {}

NeighbourCache::NeighbourCache(sc_core::sc_module_name name, const Config& config)
    : sc_module(name),
      cfg_(checked(name, config)),
      entries_(cfg_.capacity_bytes / kEntryBytes),
      ring_("ring", ring_config(cfg_)),
      port_("port") {
  port_.socket.bind(ring_.socket);
  ring_.set_dmi_enabled(false);
}

void NeighbourCache::drop(std::list<Tag>::iterator it) {
  if (it->pins) pinned_ -= it->length;
  by_owner_.erase(it->owner);
  tags_.erase(it);
}

void NeighbourCache::invalidate_all() {
  tags_.clear();
  by_owner_.clear();
  last_write_.clear();
  tail_ = 0;  // a new query starts at the ring's first entry, whatever the last one left
  pinned_ = 0;
}

bool NeighbourCache::pin(Slot owner) {
  const auto it = by_owner_.find(owner);
  if (it == by_owner_.end()) return false;
  if (it->second->pins++ == 0) pinned_ += it->second->length;
  return true;
}

void NeighbourCache::unpin(Slot owner) {
  const auto it = by_owner_.find(owner);
  if (it == by_owner_.end() || it->second->pins == 0) return;
  if (--it->second->pins == 0) pinned_ -= it->second->length;
}

void NeighbourCache::release(Slot owner) {
  const auto it = by_owner_.find(owner);
  if (it == by_owner_.end()) return;
  drop(it->second);
  ++c_.releases;
}

bool NeighbourCache::lookup(Slot owner, sc_time& t) {
  ++c_.lookups;
  if (!cfg_.enabled) {
    ++c_.misses;
    return false;
  }
  const sc_time start = t;
  t = cfg_.clock.edge_offset(t) + cfg_.clock.cycles(cfg_.tag_lookup_cycles);
  c_.cycles += cfg_.clock.cycles_between(start, t);
  const bool hit = by_owner_.count(owner) != 0;
  ++(hit ? c_.hits : c_.misses);
  if (const auto w = last_write_.find(owner); w != last_write_.end()) {
    const uint64_t distance = tail_ - w->second.first;
    ++c_.rereferences;
    c_.reuse_distance_sum += distance;
    if (distance + w->second.second <= entries_) ++c_.reuse_within_ring;
    if (!hit) ++c_.reuse_lost;
  }
  return hit;
}

void NeighbourCache::transfer(bool write, uint64_t start, NeighbourEntry* data, uint64_t n, sc_time& t,
                              const std::vector<sc_time>* at, std::vector<sc_time>* done_at) {
  const sc_time begin = t;
  sc_time issue = cfg_.clock.edge_offset(t), done = issue;
  // A burst's entry edge (Clock::edge_offset) in ticks: it moves issue only when it is later.
  const uint64_t now = sc_core::sc_time_stamp().value(), p = cfg_.clock.period.value();
  const size_t done0 = done_at ? done_at->size() : 0;
  if (done_at) done_at->resize(done0 + n);
  uint64_t k = 0;
  while (k < n) {
    const uint64_t pos = (start + k) % entries_;
    const uint64_t len = std::min<uint64_t>({cfg_.burst_entries, n - k, entries_ - pos});
    if (at) {  // the burst's last entry is in
      const uint64_t v = now + (*at)[k + len - 1].value();
      if ((v / p + (v % p != 0)) * p - now > issue.value()) issue = cfg_.clock.edge_offset((*at)[k + len - 1]);
    }
    sc_time tt = issue;
    const auto st = write ? port_.write(pos * kEntryBytes, data + k, uint32_t(len * kEntryBytes), tt)
                          : port_.read(pos * kEntryBytes, data + k, uint32_t(len * kEntryBytes), tt);
    if (st != tlm::TLM_OK_RESPONSE)
      SC_REPORT_ERROR(kMsgType, (std::string(name()) + ": ring SRAM access failed at entry " + std::to_string(pos)).c_str());
    done = std::max(done, tt);
    if (done_at) std::fill_n(done_at->begin() + long(done0 + k), len, tt);
    issue += cfg_.clock.period;  // one burst a cycle
    k += len;
  }
  t = done;
  c_.cycles += cfg_.clock.cycles_between(begin, t);
}

void NeighbourCache::read_list(Slot owner, std::vector<NeighbourEntry>& out, sc_time& t) {
  std::vector<sc_time> at;
  read_list(owner, out, at, t);
}

void NeighbourCache::read_list(Slot owner, std::vector<NeighbourEntry>& out, std::vector<sc_time>& at, sc_time& t) {
  out.clear();
  at.clear();
  const auto it = by_owner_.find(owner);
  if (!cfg_.enabled || it == by_owner_.end()) {
    SC_REPORT_ERROR(kMsgType, (std::string(name()) + ": read_list of slot " + std::to_string(owner) +
                               ", whose list is not resident (call lookup first)").c_str());
    return;
  }
  const Tag tag = *it->second;
  // A list still being written is read once it is in (a hit on an in-flight fill).
  if (const sc_time at_abs = sc_core::sc_time_stamp() + t; at_abs < tag.ready) {
    ++c_.fill_waits;
    t = tag.ready - sc_core::sc_time_stamp();
  }
  out.resize(tag.length);
  transfer(false, tag.start, out.data(), tag.length, t, nullptr, &at);
  ++c_.lists_read;
  c_.entries_read += tag.length;
}

bool NeighbourCache::write_list(Slot owner, const std::vector<NeighbourEntry>& list, sc_time& t) {
  return write(owner, list, nullptr, nullptr, t);
}

bool NeighbourCache::write_list(Slot owner, const std::vector<NeighbourEntry>& list, const std::vector<sc_time>& at,
                                std::vector<sc_time>& written, sc_time& t) {
  written.clear();
  if (at.size() != list.size()) {
    SC_REPORT_ERROR(kMsgType, (std::string(name()) + ": write_list: " + std::to_string(at.size()) +
                               " arrival times for " + std::to_string(list.size()) + " entries").c_str());
    return false;
  }
  const bool cached = write(owner, list, &at, &written, t);
  if (!cached) {
    written = at;  // not cached: the entries pass straight through
    if (!at.empty()) t = std::max(t, at.back());
  }
  return cached;
}

void NeighbourCache::lookup_read_batch(const std::vector<ListReadRequest>& in, std::vector<ListReadResponse>& out) {
  out.resize(in.size());
  for (size_t i = 0; i < in.size(); ++i) {
    ListReadResponse& r = out[i];
    r.list.clear();
    r.at.clear();
    r.done = in[i].issue;
    r.hit = lookup(in[i].owner, r.done);
    if (r.hit) read_list(in[i].owner, r.list, r.at, r.done);
  }
}

void NeighbourCache::write_list_batch(const std::vector<ListWriteRequest>& in, std::vector<ListWriteResponse>& out) {
  out.resize(in.size());
  for (size_t i = 0; i < in.size(); ++i) {
    ListWriteResponse& r = out[i];
    r.done = in[i].issue;
    r.cached = write_list(in[i].owner, *in[i].list, *in[i].at, r.written, r.done);
  }
}

bool NeighbourCache::write(Slot owner, const std::vector<NeighbourEntry>& list, const std::vector<sc_time>* at,
                           std::vector<sc_time>* written, sc_time& t) {
  if (!cfg_.enabled) return false;
  // Any older list of owner is stale from now on, cached again or not.
  if (const auto old = by_owner_.find(owner); old != by_owner_.end()) {
    drop(old->second);
    ++c_.rewrites;
  }
  const uint64_t n = list.size();
  if (n > entries_) {
    ++c_.spills;
    last_write_.erase(owner);
    return false;
  }
  // A pinned list the write would overwrite stays where it is: the older lists before it go,
  // it becomes the newest list (its absolute position a lap on) and the tail moves past it;
  // the entries between are given up. A ring too pinned to take the list does not cache it.
  for (size_t guard = 0; pinned_ > 0; ++guard) {
    const uint64_t end = tail_ + n;
    auto it = tags_.begin();
    while (it != tags_.end() && end > entries_ && it->start < end - entries_ && it->pins == 0) ++it;
    if (it == tags_.end() || !(end > entries_ && it->start < end - entries_)) break;
    if (pinned_ + n > entries_ || guard > tags_.size()) {
      ++c_.pinned_spills;
      last_write_.erase(owner);
      return false;
    }
    while (tags_.begin() != it) {
      drop(tags_.begin());
      ++c_.evictions;
      ++c_.overwrite_evictions;
    }
    it->start += entries_;
    tags_.splice(tags_.end(), tags_, it);
    tail_ = it->start + it->length;
    ++c_.pinned_skips;
  }
  const uint64_t start = tail_, end = tail_ + n;
  // Entries at absolute positions [start - N, end - N) are overwritten: the lists starting
  // there (the oldest ones, at the front) go.
  while (!tags_.empty() && end > entries_ && tags_.front().start < end - entries_) {
    drop(tags_.begin());
    ++c_.evictions;
    ++c_.overwrite_evictions;
  }
  if (tags_.size() >= cfg_.tag_entries) {
    // The tag store's oldest unpinned list goes.
    auto victim = tags_.begin();
    while (victim != tags_.end() && victim->pins) ++victim;
    if (victim == tags_.end()) {
      ++c_.pinned_spills;
      last_write_.erase(owner);
      return false;
    }
    drop(victim);
    ++c_.evictions;
    ++c_.tag_evictions;
  }
  // The port only reads the write data.
  if (n > 0) transfer(true, start, const_cast<NeighbourEntry*>(list.data()), n, t, at, written);
  c_.wraps += end / entries_ - start / entries_;
  tail_ = end;
  tags_.push_back(Tag{owner, start, n, sc_core::sc_time_stamp() + t});
  by_owner_[owner] = std::prev(tags_.end());
  last_write_[owner] = {end, n};
  ++c_.lists_written;
  c_.entries_written += n;
  return true;
}

void NeighbourCache::add_counters(CounterList& list, const std::string& prefix) const {
  list.add(prefix + ".lookups", c_.lookups);
  list.add(prefix + ".hits", c_.hits);
  list.add(prefix + ".misses", c_.misses);
  list.add(prefix + ".lists_written", c_.lists_written);
  list.add(prefix + ".entries_written", c_.entries_written);
  list.add(prefix + ".lists_read", c_.lists_read);
  list.add(prefix + ".entries_read", c_.entries_read);
  list.add(prefix + ".evictions", c_.evictions);
  list.add(prefix + ".overwrite_evictions", c_.overwrite_evictions);
  list.add(prefix + ".tag_evictions", c_.tag_evictions);
  list.add(prefix + ".rewrites", c_.rewrites);
  list.add(prefix + ".wraps", c_.wraps);
  list.add(prefix + ".spills", c_.spills);
  list.add(prefix + ".releases", c_.releases);
  list.add(prefix + ".fill_waits", c_.fill_waits);
  list.add(prefix + ".pinned_spills", c_.pinned_spills);
  list.add(prefix + ".pinned_skips", c_.pinned_skips);
  list.add(prefix + ".rereferences", c_.rereferences);
  list.add(prefix + ".reuse_distance_sum", c_.reuse_distance_sum);
  list.add(prefix + ".reuse_within_ring", c_.reuse_within_ring);
  list.add(prefix + ".reuse_lost", c_.reuse_lost);
  list.add(prefix + ".cycles", c_.cycles);
  ::arborist::vp::add_counters(list, prefix + ".ring", ring_);
}

void NeighbourCache::reset_counters() {
  c_ = Counters{};
  ring_.reset_counters();
}

void NeighbourCache::declare_params(ParamSet& p, const std::string& n) {
  using Range = ParamSet::Range;
  const Config d;
  p.declare(n + ".enabled", d.enabled ? "true" : "false", "bool",
            "PQR neighbour cache (off: every neighbourhood is a new radius query)");
  p.declare(n + ".size", std::to_string(d.capacity_bytes), "bytes", "neighbour cache ring (8 B entries)",
            Range::integer(8, kMaxCacheBytes));
  p.declare(n + ".tags", std::to_string(d.tag_entries), "count", "neighbour cache tag store entries",
            Range::integer(1, 65536));
  p.declare(n + ".burst_entries", std::to_string(d.burst_entries), "entries",
            "neighbour cache: entries per ring access (= ring SRAM banks)", Range::integer(1, kMaxBanks));
  p.declare(n + ".read_latency", std::to_string(d.read_latency_cycles), "cycles",
            "neighbour cache: ring row read latency", ParamSet::Range::integer(1, 65536));
  p.declare(n + ".write_latency", std::to_string(d.write_latency_cycles), "cycles",
            "neighbour cache: ring row write latency", ParamSet::Range::integer(1, 65536));
  p.declare(n + ".tag_cycles", std::to_string(d.tag_lookup_cycles), "cycles",
            "neighbour cache: tag store match per lookup");
}

NeighbourCache::Config NeighbourCache::read_params(const ParamSet& p, const std::string& n, const accel::Clock& clock) {
  Config c;
  c.enabled = p.get_bool(n + ".enabled");
  c.capacity_bytes = p.get_unsigned(n + ".size", 8);
  c.tag_entries = p.get_unsigned(n + ".tags");
  c.burst_entries = p.get_unsigned(n + ".burst_entries");
  c.read_latency_cycles = p.get_unsigned(n + ".read_latency");
  c.write_latency_cycles = p.get_unsigned(n + ".write_latency");
  c.tag_lookup_cycles = p.get_unsigned(n + ".tag_cycles", 0);
  c.clock = clock;
  const std::string err = config_error(c);
  if (!err.empty()) throw InputError(n + ".*", err);
  return c;
}

}  // namespace arborist::vp::pqr
