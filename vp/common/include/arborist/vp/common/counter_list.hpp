#pragma once
// Named counters in the project's hierarchical style ("platform.ram.bank0.reads"), gathered
// from the modules after a run for printing and for the JSON result (vp/soc run_result).
// Independent of any parameter machinery: a flat, ordered list of name/value pairs.
#include <cstdint>
#include <optional>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

namespace arborist::vp {

class CounterList {
 public:
  using Entry = std::pair<std::string, uint64_t>;

  void add(std::string name, uint64_t value) { entries_.emplace_back(std::move(name), value); }
  const std::vector<Entry>& entries() const { return entries_; }
  std::optional<uint64_t> find(const std::string& name) const;

  // One "name  value" line per counter, values aligned, in insertion order.
  void print(std::ostream& out) const;

 private:
  std::vector<Entry> entries_;
};


}  // namespace arborist::vp
