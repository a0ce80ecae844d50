// The DMA engine: copy_in from system RAM (its bus port) to a destination memory in bursts,
// and write_out; exact bytes for sizes that are not a multiple of the burst, error responses
// reported as false, and fewer transactions with a larger burst; a batch of transfers gives
// what the calls per transfer give.
// Each TEST runs in its own process (gtest_discover_tests) and builds its own hierarchy.
#include <gtest/gtest.h>

#include <cstring>
#include <functional>
#include <iostream>
#include <random>
#include <string>
#include <vector>

#include <systemc>

#include "../support/sram_config.hpp"

#include "arborist/vp/memory/dma.hpp"
#include "arborist/vp/common/mem_port.hpp"
#include "arborist/vp/memory/multibank_sram.hpp"
#include "arborist/vp/common/counter_list.hpp"

namespace {

using arborist::vp::CounterList;
using arborist::vp::Dma;
using arborist::vp::MultiBankSram;
using arborist::vp::accel::MemPort;
using sc_core::sc_time;
using sc_core::SC_ZERO_TIME;

using arborist::vp::test::ns;
using arborist::vp::test::run_in_thread;

// The destination side: a memory port (the accelerator's block that owns it) inside a module.
struct Dest : sc_core::sc_module {
  MemPort port;
  explicit Dest(sc_core::sc_module_name n) : sc_module(n), port("port") {}
};

struct DmaBench {
  static constexpr uint64_t kSysBytes = 16 * 1024, kDstBytes = 8 * 1024;
  MultiBankSram sysram, dst_sram;
  Dma dma;
  Dest dst;

  static MultiBankSram::Config mem(uint64_t bytes, unsigned banks, unsigned latency) {
    return arborist::vp::test::sram_config(bytes, banks, 4, latency);
  }
  static Dma::Config dma_config(uint32_t burst) {
    Dma::Config c;
    c.burst_bytes = burst;
    return c;
  }
  DmaBench(const std::string& p, uint32_t burst)
      : sysram((p + "_sysram").c_str(), mem(kSysBytes, 4, 2)),
        dst_sram((p + "_dst").c_str(), mem(kDstBytes, 8, 1)),
        dma((p + "_dma").c_str(), dma_config(burst)),
        dst((p + "_dst_port").c_str()) {
    dma.bus.socket.bind(sysram.socket);
    dst.port.socket.bind(dst_sram.socket);
    sysram.set_dmi_enabled(false);
    dst_sram.set_dmi_enabled(false);
    std::mt19937 rng(1);
    for (uint64_t i = 0; i < kSysBytes; ++i) sysram.data()[i] = uint8_t(rng());
    std::memset(dst_sram.data(), 0xEE, kDstBytes);
  }
  uint64_t counter(const std::string& name) const {
    CounterList l;
    dma.add_counters(l, "dma");
    const auto v = l.find("dma." + name);
    EXPECT_TRUE(v.has_value()) << name;
    return v.value_or(0);
  }
  // dst[dst_addr, +bytes) == sys[src, +bytes), every other destination byte still 0xEE.
  ::testing::AssertionResult copied(uint64_t src, uint64_t dst_addr, uint64_t bytes) const {
    for (uint64_t i = 0; i < kDstBytes; ++i) {
      const bool inside = i >= dst_addr && i < dst_addr + bytes;
      const uint8_t want = inside ? sysram.data()[src + (i - dst_addr)] : 0xEE;
      if (dst_sram.data()[i] != want)
        return ::testing::AssertionFailure() << "destination byte " << i << (inside ? " (copied)" : " (outside)") << ": "
                                             << int(dst_sram.data()[i]) << ", want " << int(want);
    }
    return ::testing::AssertionSuccess();
  }
};

TEST(Dma, CopyInMovesExactlyTheBytes) {
  DmaBench b("b", 64);
  struct Case {
    uint64_t src, dst, bytes;
  };
  // Odd sizes and offsets, below, at and above the burst size.
  const std::vector<Case> cases{{0x105, 0x33, 1237}, {0, 0, 1}, {7, 100, 63}, {64, 200, 64}, {3, 301, 65},
                                {0x2001, 0x0803, 4095}};
  run_in_thread([&] {
    for (const Case& c : cases) {
      std::memset(b.dst_sram.data(), 0xEE, DmaBench::kDstBytes);
      const uint64_t bursts0 = b.counter("bursts"), bus0 = b.dma.bus.transactions(), dst0 = b.dst.port.transactions();
      sc_time t = SC_ZERO_TIME;
      ASSERT_TRUE(b.dma.copy_in(c.src, b.dst.port, c.dst, c.bytes, t)) << c.bytes;
      EXPECT_GT(t, SC_ZERO_TIME);
      EXPECT_TRUE(b.copied(c.src, c.dst, c.bytes)) << "copy of " << c.bytes << " bytes";
      const uint64_t bursts = (c.bytes + 63) / 64;
      EXPECT_EQ(b.counter("bursts") - bursts0, bursts) << c.bytes;
      EXPECT_EQ(b.dma.bus.transactions() - bus0, bursts) << c.bytes;
      EXPECT_EQ(b.dst.port.transactions() - dst0, bursts) << c.bytes;
      sc_core::wait(t);
    }
    // Nothing to copy: true, no bursts, nothing written.
    std::memset(b.dst_sram.data(), 0xEE, DmaBench::kDstBytes);
    const uint64_t bursts0 = b.counter("bursts");
    sc_time t = SC_ZERO_TIME;
    EXPECT_TRUE(b.dma.copy_in(0, b.dst.port, 0, 0, t));
    EXPECT_EQ(b.counter("bursts"), bursts0);
    EXPECT_TRUE(b.copied(0, 0, 0));
  });
  uint64_t total = 0;
  for (const Case& c : cases) total += c.bytes;
  EXPECT_EQ(b.counter("bytes_in"), total);
  EXPECT_EQ(b.counter("transfers"), cases.size() + 1);
  EXPECT_EQ(b.sysram.total().bytes_read, total);
  EXPECT_EQ(b.dst_sram.total().bytes_written, total);
}

TEST(Dma, ErrorResponsesReturnFalse) {
  DmaBench b("b", 64);
  run_in_thread([&] {
    sc_time t = SC_ZERO_TIME;
    // Source entirely beyond system RAM; source running off its end; destination beyond its memory.
    EXPECT_FALSE(b.dma.copy_in(DmaBench::kSysBytes, b.dst.port, 0, 16, t));
    EXPECT_FALSE(b.dma.copy_in(0x1000'0000, b.dst.port, 0, 16, t));
    EXPECT_FALSE(b.dma.copy_in(DmaBench::kSysBytes - 100, b.dst.port, 0, 101, t));
    EXPECT_FALSE(b.dma.copy_in(0, b.dst.port, DmaBench::kDstBytes - 10, 11, t));
    EXPECT_FALSE(b.dma.copy_in(0, b.dst.port, DmaBench::kDstBytes, 1, t));
    // The same sizes just inside are fine.
    EXPECT_TRUE(b.dma.copy_in(DmaBench::kSysBytes - 100, b.dst.port, 0, 100, t));
    EXPECT_TRUE(b.dma.copy_in(0, b.dst.port, DmaBench::kDstBytes - 10, 10, t));
    const std::vector<uint8_t> data(50, 0x5A);
    EXPECT_FALSE(b.dma.write_out(DmaBench::kSysBytes - 49, data.data(), data.size(), t));
    EXPECT_FALSE(b.dma.write_out(DmaBench::kSysBytes, data.data(), data.size(), t));
    EXPECT_TRUE(b.dma.write_out(DmaBench::kSysBytes - 50, data.data(), data.size(), t));
  });
}

TEST(Dma, WriteOutMovesExactlyTheBytes) {
  DmaBench b("b", 64);
  std::vector<uint8_t> data(777);
  std::mt19937 rng(5);
  for (auto& x : data) x = uint8_t(rng());
  const std::vector<uint8_t> before(b.sysram.data(), b.sysram.data() + DmaBench::kSysBytes);
  run_in_thread([&] {
    sc_time t = SC_ZERO_TIME;
    EXPECT_TRUE(b.dma.write_out(0x301, data.data(), data.size(), t));
    EXPECT_GT(t, SC_ZERO_TIME);
  });
  for (uint64_t i = 0; i < DmaBench::kSysBytes; ++i) {
    const bool inside = i >= 0x301 && i < 0x301 + data.size();
    ASSERT_EQ(b.sysram.data()[i], inside ? data[i - 0x301] : before[i]) << i;
  }
  EXPECT_EQ(b.counter("bytes_out"), data.size());
  EXPECT_EQ(b.counter("bursts"), (data.size() + 63) / 64);
  EXPECT_EQ(b.dma.bus.transactions(), (data.size() + 63) / 64);
}

TEST(Dma, LargerBurstTakesFewerTransactions) {
  const uint64_t bytes = 3001;
  DmaBench b16("b16", 16), b64("b64", 64), b256("b256", 256), b2("b2", 2);  // 2: raised to the minimum of 4
  struct R {
    DmaBench* b;
    uint32_t burst;
    sc_time t;
  };
  std::vector<R> rs{{&b2, 4, {}}, {&b16, 16, {}}, {&b64, 64, {}}, {&b256, 256, {}}};
  run_in_thread([&] {
    for (R& r : rs) {
      r.t = SC_ZERO_TIME;
      ASSERT_TRUE(r.b->dma.copy_in(11, r.b->dst.port, 5, bytes, r.t));
    }
  });
  for (size_t i = 0; i < rs.size(); ++i) {
    const R& r = rs[i];
    EXPECT_TRUE(r.b->copied(11, 5, bytes)) << r.burst;
    const uint64_t bursts = (bytes + r.burst - 1) / r.burst;
    EXPECT_EQ(r.b->dma.bus.transactions(), bursts) << r.burst;
    EXPECT_EQ(r.b->dst.port.transactions(), bursts) << r.burst;
    if (i > 0) {
      EXPECT_LT(r.b->dma.bus.transactions(), rs[i - 1].b->dma.bus.transactions()) << r.burst;
      EXPECT_LE(r.t, rs[i - 1].t) << r.burst;
    }
    std::cout << "[ dma ] " << bytes << " bytes in bursts of " << r.burst << ": " << bursts << " bursts, " << r.t << "\n";
  }
}

std::vector<CounterList::Entry> counters_of(const DmaBench& b) {
  CounterList l;
  b.dma.add_counters(l, "dma");
  arborist::vp::add_counters(l, "sys", b.sysram);
  arborist::vp::add_counters(l, "dst", b.dst_sram);
  l.add("bus.transactions", b.dma.bus.transactions());
  l.add("dst.transactions", b.dst.port.transactions());
  return l.entries();
}

// Random batches of copy_in and write_out descriptors with scattered issue times, some out of
// range: transfer_batch on one engine gives exactly what the calls per descriptor, in the same
// order, give on another (results, times, counters, the bytes in both memories).
TEST(Dma, BatchEqualsTheSequentialCallsInIndexOrder) {
  DmaBench seq("seq", 16), bat("bat", 16);
  std::mt19937 rng(3);
  const auto time = [&](unsigned max_ns) { return sc_time(double(rng() % max_ns), sc_core::SC_NS); };
  // An address in a memory of `bytes`, a third of them near its end (some transfers run off it).
  const auto addr = [&](uint64_t bytes) { return rng() % 3 ? rng() % bytes : bytes - 300 + rng() % 400; };
  std::vector<std::vector<uint8_t>> data;
  size_t failed = 0;
  run_in_thread([&] {
    sc_time base = SC_ZERO_TIME;
    std::vector<arborist::vp::DmaRequest> in;
    std::vector<arborist::vp::DmaResponse> out;
    for (int step = 0; step < 60; ++step) {
      base += time(500);
      const size_t m = rng() % 5;
      data.assign(m, {});
      in.clear();
      for (size_t i = 0; i < m; ++i) {
        arborist::vp::DmaRequest q;
        q.issue = base + time(100);
        q.bytes = rng() % 200;
        if (rng() % 2) {
          q.kind = arborist::vp::DmaRequest::Kind::CopyIn;
          q.src = addr(DmaBench::kSysBytes);
          q.dst_addr = addr(DmaBench::kDstBytes);
        } else {
          q.kind = arborist::vp::DmaRequest::Kind::WriteOut;
          q.dst_addr = addr(DmaBench::kSysBytes);
          data[i].resize(q.bytes);
          for (auto& x : data[i]) x = uint8_t(rng());
          q.data = data[i].data();
        }
        in.push_back(q);
      }
      for (auto& q : in) q.dst = &bat.dst.port;
      bat.dma.transfer_batch(in, out);
      ASSERT_EQ(out.size(), m);
      for (size_t i = 0; i < m; ++i) {
        const arborist::vp::DmaRequest& q = in[i];
        sc_time t = q.issue;
        const bool ok = q.kind == arborist::vp::DmaRequest::Kind::CopyIn
                            ? seq.dma.copy_in(q.src, seq.dst.port, q.dst_addr, q.bytes, t)
                            : seq.dma.write_out(q.dst_addr, q.data, q.bytes, t);
        failed += !ok;
        EXPECT_EQ(out[i].ok, ok) << "step " << step << " transfer " << i;
        EXPECT_EQ(out[i].done, t) << "step " << step << " transfer " << i;
      }
    }
  });
  EXPECT_GT(failed, 0u);
  EXPECT_GT(seq.counter("transfers"), failed);
  EXPECT_EQ(counters_of(bat), counters_of(seq));
  EXPECT_EQ(std::memcmp(bat.sysram.data(), seq.sysram.data(), DmaBench::kSysBytes), 0);
  EXPECT_EQ(std::memcmp(bat.dst_sram.data(), seq.dst_sram.data(), DmaBench::kDstBytes), 0);
}

TEST(Dma, EmptyBatchAnswersNothingAndCostsNothing) {
  DmaBench b("b", 64);
  std::vector<arborist::vp::DmaResponse> out(2);
  run_in_thread([&] { b.dma.transfer_batch({}, out); });
  EXPECT_TRUE(out.empty());
  EXPECT_EQ(b.counter("transfers"), 0u);
  EXPECT_EQ(b.dma.bus.transactions(), 0u);
}

}  // namespace

int sc_main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
