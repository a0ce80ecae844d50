// Point Memory with record rows (the design without PQR's banking): one point record per row,
// so an access covering k records is k accesses through the one port, and the records read
// back exactly through the remapping. Each TEST runs in its own process.
#include <gtest/gtest.h>

#include <cstring>
#include <vector>

#include "arborist/vp/common/mem_port.hpp"
#include "arborist/vp/memory/multibank_sram.hpp"
#include "arborist/vp/memory/point_memory.hpp"
#include "pqr_bench.hpp"

namespace {

using arborist::vp::MultiBankSram;
using arborist::vp::PointMemory;
using arborist::vp::accel::MemPort;
using namespace arborist::vp::pqr::test;
using arborist::vp::test::sram_config;
using sc_core::sc_time;
using sc_core::SC_ZERO_TIME;

constexpr uint64_t kCapacity = 64 * 1024;
constexpr unsigned kRow = 32;

struct Bench : sc_core::sc_module {
  MultiBankSram sram, sys;
  PointMemory pm;
  MemPort port;
  Bench(sc_core::sc_module_name name, unsigned row, const MultiBankSram::Config& c)
      : sc_core::sc_module(name),
        sram("sram", c), sys("sys", sram_config(4096, 1, 4)), pm("pm", kCapacity, row), port("port") {
    pm.sram.bind(sram.socket);
    pm.spill.bind(sys.socket);
    port.socket.bind(pm.socket);
    sram.set_dmi_enabled(false);
  }
};

MultiBankSram::Config record_sram() {
  return sram_config(PointMemory::record_sram_bytes(kCapacity, kRow), 1, kRow);
}

TEST(PointMemoryRecordRows, EachRecordIsOneAccessThroughTheOnePort) {
  Bench b("bench", kRow, record_sram());
  b.pm.set_dims(3);
  std::vector<float> pts(16 * 3);
  for (size_t i = 0; i < pts.size(); ++i) pts[i] = 0.5f + float(i);
  run_in_thread([&] {
    sc_time t = SC_ZERO_TIME;
    // 16 records in one write (a DMA burst): 16 row writes, serialized on the port.
    ASSERT_EQ(b.port.write(0, pts.data(), uint32_t(pts.size() * 4), t), tlm::TLM_OK_RESPONSE);
    EXPECT_EQ(t, ns(2 * 16));
    std::vector<float> back(pts.size());
    sc_time r = SC_ZERO_TIME;
    ASSERT_EQ(b.port.read(0, back.data(), uint32_t(back.size() * 4), r), tlm::TLM_OK_RESPONSE);
    EXPECT_EQ(std::memcmp(back.data(), pts.data(), pts.size() * 4), 0);
    // One record: one access (a 12-byte record never straddles a row).
    wait(ns(100));
    float one[3];
    sc_time t1 = SC_ZERO_TIME;
    ASSERT_EQ(b.port.read(5 * 12, one, 12, t1), tlm::TLM_OK_RESPONSE);
    EXPECT_EQ(t1, ns(2));
    EXPECT_EQ(std::memcmp(one, pts.data() + 15, 12), 0);
    // A range across two records (the end of 5, the start of 6): two accesses.
    float mid[2];
    sc_time t2 = ns(10);
    ASSERT_EQ(b.port.read(5 * 12 + 8, mid, 8, t2), tlm::TLM_OK_RESPONSE);
    EXPECT_EQ(t2, ns(10 + 4));
    EXPECT_EQ(mid[0], pts[17]);
    EXPECT_EQ(mid[1], pts[18]);
  });
  EXPECT_EQ(b.sram.total().writes, 16u);
  EXPECT_EQ(b.sram.total().reads, 16u + 1u + 2u);
}

TEST(PointMemoryRecordRows, TheBankedMemoryReadsTheSameRangeInOneCycle) {
  // The PQR Point Memory: 32 banks of 4-byte words, at the logical addresses.
  Bench b("bench", 0, point_memory_config(kCapacity));
  b.pm.set_dims(3);
  std::vector<float> pts(10 * 3, 1.0f);
  run_in_thread([&] {
    sc_time t = SC_ZERO_TIME;
    ASSERT_EQ(b.port.read(0, pts.data(), uint32_t(pts.size() * 4), t), tlm::TLM_OK_RESPONSE);
    EXPECT_EQ(t, ns(2));  // 30 words on 30 banks: one cycle (record rows: ten)
  });
}

}  // namespace

int sc_main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
