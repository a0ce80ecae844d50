#include "arborist/vp/common/counter_list.hpp"

#include <algorithm>
#include <cstdio>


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

}  // namespace arborist::vp
