#include "arborist/vp/common/counter_list.hpp"

#include <algorithm>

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

}  // namespace arborist::vp
