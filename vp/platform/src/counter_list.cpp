#include "arborist/vp/platform/counter_list.hpp"

#include <algorithm>
#include <cstdio>

#include "arborist/vp/memory/multibank_sram.hpp"
#include "arborist/vp/platform/router.hpp"

namespace arborist::vp {

std::optional<uint64_t> CounterList::find(const std::string& name) const {
  for (const Entry& e : entries_) {
    if (e.first == name) return e.second;
  }
  return std::nullopt;
}

void CounterList::print(std::ostream& out) const {
  size_t width = 0;
  for (const Entry& e : entries_) width = std::max(width, e.first.size());
  for (const Entry& e : entries_) out << e.first << std::string(width - e.first.size() + 2, ' ') << e.second << '\n';
}

void CounterList::print_json(std::ostream& out) const {
  out << '{';
  for (size_t i = 0; i < entries_.size(); ++i) {
    out << (i ? ", " : "") << '"';
    for (const char c : entries_[i].first) {
      if (c == '"' || c == '\\') {
        out << '\\' << c;
      } else if (static_cast<unsigned char>(c) < 0x20) {
        char buf[8];
        std::snprintf(buf, sizeof buf, "\\u%04x", c);
        out << buf;
      } else {
        out << c;
      }
    }
    out << "\": " << entries_[i].second;
  }
  out << '}';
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

void add_counters(CounterList& list, const std::string& prefix, const Router& router) {
  const Router::Counters c = router.counters();
  list.add(prefix + ".decode_misses", c.decode_misses);
  for (size_t t = 0; t < c.transactions.size(); ++t) {
    list.add(prefix + ".target" + std::to_string(t) + ".transactions", c.transactions[t]);
  }
}

}  // namespace arborist::vp
