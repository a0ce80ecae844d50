// The bounded FIFO's timing: a producer that finds it full stalls until the oldest entry
// leaves (counted), entries keep their order and none is dropped; a bad size is refused.
#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

#include "arborist/vp/common/counter_list.hpp"
#include "arborist/vp/pqr/bounded_fifo.hpp"

namespace {

using arborist::vp::pqr::BoundedFifo;
using sc_core::sc_time;
using sc_core::SC_NS;
using sc_core::SC_ZERO_TIME;

sc_time ns(double v) { return sc_time(v, SC_NS); }

BoundedFifo make(uint32_t entries) {
  BoundedFifo::Config c;
  c.entries = entries;
  return BoundedFifo(c);
}

// A producer with every entry ready at 0 and a consumer taking one entry every 10 ns from
// 10 ns: returns when each entry entered.
std::vector<sc_time> drain(BoundedFifo& f, int n) {
  std::vector<sc_time> in;
  f.begin();
  int popped = 0;
  for (int i = 0; i < n; ++i) {
    // The consumer pops what it can before the producer needs a slot.
    while (f.held() >= f.capacity()) f.pop(ns(10.0 * ++popped));
    in.push_back(f.push(SC_ZERO_TIME));
  }
  while (f.held() > 0) f.pop(ns(10.0 * ++popped));
  return in;
}

TEST(BoundedFifo, FullFifoStallsTheProducerUntilTheOldestEntryLeaves) {
  BoundedFifo f = make(2);
  const std::vector<sc_time> in = drain(f, 5);
  // Two slots: entries 0 and 1 enter at once; entry k >= 2 when entry k - 2 leaves (10 (k-1) ns).
  EXPECT_EQ(in[0], SC_ZERO_TIME);
  EXPECT_EQ(in[1], SC_ZERO_TIME);
  EXPECT_EQ(in[2], ns(10));
  EXPECT_EQ(in[3], ns(20));
  EXPECT_EQ(in[4], ns(30));
  EXPECT_EQ(f.counters().entries, 5u);
  EXPECT_EQ(f.counters().stalled, 3u);
  // Each waits 10 ns (5 cycles of 2 ns) beyond the entry ahead of it: the producer is held 15.
  EXPECT_EQ(f.counters().stall_cycles, 15u);
  EXPECT_EQ(f.counters().peak, 2u);
}

TEST(BoundedFifo, LargeFifoNeverStalls) {
  BoundedFifo f = make(64);
  const std::vector<sc_time> in = drain(f, 64);
  for (const sc_time& t : in) EXPECT_EQ(t, SC_ZERO_TIME);
  EXPECT_EQ(f.counters().stalled, 0u);
  EXPECT_EQ(f.counters().stall_cycles, 0u);
  EXPECT_EQ(f.counters().peak, 64u);
}

TEST(BoundedFifo, EntriesEnterInOrderAndShrinkingNeverHastens) {
  // Ready times that go down: an entry never enters before the one ahead of it.
  BoundedFifo f = make(8);
  f.begin();
  const sc_time a = f.push(ns(50)), b = f.push(ns(10));
  EXPECT_EQ(a, ns(50));
  EXPECT_EQ(b, ns(50));
  // Smaller FIFOs: every entry enters no earlier.
  std::vector<sc_time> prev;
  for (uint32_t cap : {64u, 16u, 4u, 2u, 1u}) {
    BoundedFifo g = make(cap);
    const std::vector<sc_time> in = drain(g, 40);
    if (!prev.empty()) {
      for (size_t i = 0; i < in.size(); ++i) EXPECT_GE(in[i], prev[i]) << cap << " " << i;
    }
    prev = in;
  }
}

TEST(BoundedFifo, RefusesAZeroSizeAndAPushThatCouldNeverEnter) {
  BoundedFifo::Config c;
  c.entries = 0;
  EXPECT_NE(BoundedFifo::config_error(c).find("entries is 0"), std::string::npos);
  EXPECT_THROW(BoundedFifo{c}, std::invalid_argument);
  c.entries = BoundedFifo::kMaxEntries + 1;
  EXPECT_THROW(BoundedFifo{c}, std::invalid_argument);
  BoundedFifo f = make(1);
  f.begin();
  f.push(SC_ZERO_TIME);
  EXPECT_THROW(f.push(SC_ZERO_TIME), std::logic_error);  // nobody took the only entry
  BoundedFifo e = make(1);
  e.begin();
  EXPECT_THROW(e.pop(SC_ZERO_TIME), std::logic_error);
}

TEST(BoundedFifo, CountersUnderPrefix) {
  BoundedFifo f = make(2);
  drain(f, 3);
  arborist::vp::CounterList l;
  f.add_counters(l, "x");
  EXPECT_EQ(l.find("x.stalled").value_or(99), 1u);
  EXPECT_EQ(l.find("x.capacity").value_or(99), 2u);
  f.reset_counters();
  EXPECT_EQ(f.counters().entries, 0u);
}

}  // namespace
