#pragma once
// The RTL blocks' common side (rtl/README.md): the TLM model's counters and their reset, and
// an FST trace.
#include <string>

#include "arborist/vp/common/counter_list.hpp"

namespace arborist::rtl {

class RtlBlock {
 public:
  virtual ~RtlBlock() = default;
  virtual void add_counters(vp::CounterList& list, const std::string& prefix) const = 0;
  virtual void reset_counters() = 0;
  // Dumps the block's signals to `path` (FST), time stamped in simulated time; "" stops it.
  virtual void trace(const std::string& path) = 0;
};

}  // namespace arborist::rtl
