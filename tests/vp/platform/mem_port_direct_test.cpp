// A MemPort's plain reads and writes skip the payload when the target offers DirectAccessIf
// (MultiBankSram, PointMemory). The same random request stream, once straight to each target
// and once through a MemoryFront (which hides the interface, so every request is a payload),
// must give the same responses, data, completion times and counters. Each TEST runs in its
// own process.
#include <gtest/gtest.h>

#include <cstring>
#include <memory>
#include <random>
#include <vector>

#include "arborist/vp/common/mem_port.hpp"
#include "arborist/vp/memory/memory_front.hpp"
#include "arborist/vp/memory/multibank_sram.hpp"
#include "arborist/vp/memory/point_memory.hpp"
#include "../support/sram_config.hpp"

namespace {

using arborist::vp::MemoryFront;
using arborist::vp::MultiBankSram;
using arborist::vp::PointMemory;
using arborist::vp::accel::MemPort;
using arborist::vp::test::ns;
using arborist::vp::test::point_memory_config;
using arborist::vp::test::run_in_thread;
using arborist::vp::test::sram_config;
using sc_core::sc_time;

constexpr uint64_t kCapacity = 8 * 1024;  // Point Memory on chip; 4 KiB more spill to system RAM
constexpr uint64_t kSpill = 4 * 1024;

// One copy of the memories: an SRAM, and Point Memory with its SRAM and spill RAM.
struct Side : sc_core::sc_module {
  MultiBankSram sram, point_sram, sys;
  PointMemory points;
  std::unique_ptr<MemoryFront> front_sram, front_points;  // the payload side's
  MemPort to_sram, to_points;
  Side(const std::string& n, bool direct)
      : sc_core::sc_module(n.c_str()),
        sram((n + "_sram").c_str(), sram_config(16 * 1024, 8, 4, 2)),
        point_sram((n + "_point_sram").c_str(), point_memory_config(kCapacity)),
        sys((n + "_sys").c_str(), sram_config(kSpill, 1, 8)),
        points((n + "_points").c_str(), kCapacity),
        to_sram((n + "_to_sram").c_str()),
        to_points((n + "_to_points").c_str()) {
    points.sram.bind(point_sram.socket);
    points.spill.bind(sys.socket);
    points.set_dims(2);
    points.set_spill(0, kSpill);
    if (direct) {
      to_sram.socket.bind(sram.socket);
      to_points.socket.bind(points.socket);
    } else {
      front_sram = std::make_unique<MemoryFront>((n + "_front_sram").c_str());
      front_points = std::make_unique<MemoryFront>((n + "_front_points").c_str());
      to_sram.socket.bind(front_sram->socket);
      front_sram->target.bind(sram.socket);
      to_points.socket.bind(front_points->socket);
      front_points->target.bind(points.socket);
    }
    for (MultiBankSram* m : {&sram, &point_sram, &sys}) m->set_dmi_enabled(false);
  }
};

struct Request {
  bool write, points;
  uint64_t addr;
  uint32_t len;
  sc_time at;
};

// Reads and writes of 1..64 bytes, some past the end (error responses), some across Point
// Memory's capacity (split), issued at local times that overlap (bank conflicts).
std::vector<Request> random_stream(unsigned n, uint32_t seed) {
  std::mt19937 rng(seed);
  std::vector<Request> out;
  for (unsigned i = 0; i < n; ++i) {
    Request r;
    r.write = rng() % 3 == 0;
    r.points = rng() % 2 == 0;
    const uint64_t span = r.points ? kCapacity + kSpill : 16 * 1024;
    r.len = 1 + rng() % 64;
    r.addr = rng() % (span + 64);
    r.at = ns(2.0 * (rng() % 40));
    out.push_back(r);
  }
  return out;
}

struct Outcome {
  std::vector<int> status;
  std::vector<sc_time> done;
  std::vector<uint8_t> data;
};

Outcome play(Side& s, const std::vector<Request>& reqs) {
  Outcome o;
  std::vector<uint8_t> buf(64);
  unsigned k = 0;
  for (const Request& r : reqs) {
    for (uint32_t i = 0; i < r.len; ++i) buf[i] = uint8_t(k * 7 + i);
    sc_time t = r.at;
    MemPort& p = r.points ? s.to_points : s.to_sram;
    const tlm::tlm_response_status st = r.write ? p.write(r.addr, buf.data(), r.len, t) : p.read(r.addr, buf.data(), r.len, t);
    o.status.push_back(int(st));
    o.done.push_back(t);
    if (!r.write) o.data.insert(o.data.end(), buf.begin(), buf.begin() + r.len);
    if (++k % 16 == 0) sc_core::wait(ns(20));  // time moves on now and then, as in the chip
  }
  return o;
}

void expect_same_counters(const MultiBankSram& a, const MultiBankSram& b) {
  ASSERT_EQ(a.counters().size(), b.counters().size());
  for (size_t i = 0; i < a.counters().size(); ++i) {
    const MultiBankSram::BankCounters &x = a.counters()[i], &y = b.counters()[i];
    EXPECT_EQ(x.reads, y.reads) << a.name() << " bank " << i;
    EXPECT_EQ(x.writes, y.writes) << a.name() << " bank " << i;
    EXPECT_EQ(x.bytes_read, y.bytes_read) << a.name() << " bank " << i;
    EXPECT_EQ(x.bytes_written, y.bytes_written) << a.name() << " bank " << i;
    EXPECT_EQ(x.conflicts, y.conflicts) << a.name() << " bank " << i;
    EXPECT_EQ(x.conflict_stall_cycles, y.conflict_stall_cycles) << a.name() << " bank " << i;
  }
}

TEST(MemPortDirect, SameResponsesDataTimesAndCountersAsThePayloadPath) {
  Side direct("direct", true), payload("payload", false);
  const std::vector<Request> reqs = random_stream(3000, 11);
  Outcome a, b;
  run_in_thread([&] {
    a = play(direct, reqs);
    b = play(payload, reqs);
  });
  ASSERT_EQ(a.status.size(), reqs.size());
  unsigned errors = 0, spilled = 0;
  for (size_t i = 0; i < reqs.size(); ++i) {
    EXPECT_EQ(a.status[i], b.status[i]) << "request " << i;
    // Local times: the payload side ran after the direct one, from a later sc_time_stamp().
    EXPECT_EQ(a.done[i], b.done[i]) << "request " << i;
    errors += a.status[i] != tlm::TLM_OK_RESPONSE;
  }
  for (const Request& r : reqs) spilled += r.points && r.addr + r.len > kCapacity;
  EXPECT_GT(errors, 0u);  // the stream reaches the error responses
  EXPECT_GT(spilled, 0u);
  EXPECT_EQ(a.data, b.data);
  expect_same_counters(direct.sram, payload.sram);
  expect_same_counters(direct.point_sram, payload.point_sram);
  expect_same_counters(direct.sys, payload.sys);
  EXPECT_EQ(direct.points.spilled_accesses(), payload.points.spilled_accesses());
  EXPECT_GT(direct.sram.total().conflicts, 0u);  // the stream reaches the conflicts
}

}  // namespace

int sc_main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
