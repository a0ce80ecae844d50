// The Neighbour Cache: hits and misses, ring wrap-around (lists straddling the ring end read
// back intact, overwritten lists miss), spills, tag-store eviction, burst timing, disabled;
// the step batches give what the calls per request give.
// Each TEST runs in its own process (gtest_discover_tests) and builds its own hierarchy.
#include <gtest/gtest.h>

#include <cstring>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "arborist/vp/common/counter_list.hpp"
#include "arborist/vp/pqr/neighbour_cache.hpp"
#include "pqr_bench.hpp"

namespace {

using arborist::vp::CounterList;
using arborist::vp::accel::NeighbourEntry;
using arborist::vp::accel::Slot;
using arborist::vp::pqr::ListReadRequest;
using arborist::vp::pqr::ListReadResponse;
using arborist::vp::pqr::ListWriteRequest;
using arborist::vp::pqr::ListWriteResponse;
using arborist::vp::pqr::NeighbourCache;
using namespace arborist::vp::pqr::test;
using sc_core::sc_time;
using sc_core::SC_ZERO_TIME;

std::vector<NeighbourEntry> make_list(uint32_t first_slot, size_t n) {
  std::vector<NeighbourEntry> v;
  for (size_t i = 0; i < n; ++i) v.push_back({first_slot + uint32_t(i), 0.5f + float(first_slot) + 0.25f * float(i)});
  return v;
}

void expect_same(const std::vector<NeighbourEntry>& a, const std::vector<NeighbourEntry>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].slot, b[i].slot) << "entry " << i;
    EXPECT_EQ(std::memcmp(&a[i].cost, &b[i].cost, 4), 0) << "entry " << i;
  }
}

// 64 entries (512 B), 4 entries a burst.
NeighbourCache::Config small_ring(unsigned tags = 16) {
  NeighbourCache::Config c;
  c.capacity_bytes = 64 * 8;
  c.burst_entries = 4;
  c.tag_entries = tags;
  return c;
}

TEST(NeighbourCache, DefaultsArePapers) {
  NeighbourCache nc("nc");
  EXPECT_EQ(nc.ring_entries(), 2048u);
  EXPECT_EQ(nc.sram().size(), 16u * 1024u);
  EXPECT_EQ(nc.sram().config().banks, nc.config().burst_entries);
}

TEST(NeighbourCache, HitAndMissCounts) {
  NeighbourCache nc("nc", small_ring());
  run_in_thread([&] {
    sc_time t = SC_ZERO_TIME;
    EXPECT_FALSE(nc.lookup(7, t));
    const auto l = make_list(100, 10);
    EXPECT_TRUE(nc.write_list(7, l, t));
    EXPECT_TRUE(nc.lookup(7, t));
    EXPECT_FALSE(nc.lookup(8, t));
    std::vector<NeighbourEntry> got;
    nc.read_list(7, got, t);
    expect_same(got, l);
    // An empty neighbourhood is a list too.
    EXPECT_TRUE(nc.write_list(8, {}, t));
    EXPECT_TRUE(nc.lookup(8, t));
    nc.read_list(8, got, t);
    EXPECT_TRUE(got.empty());
  });
  const auto& c = nc.counters();
  EXPECT_EQ(c.lookups, 4u);
  EXPECT_EQ(c.hits, 2u);
  EXPECT_EQ(c.misses, 2u);
  EXPECT_EQ(c.lists_written, 2u);
  EXPECT_EQ(c.entries_written, 10u);
  EXPECT_EQ(c.entries_read, 10u);
  EXPECT_EQ(nc.sram().total().writes, 10u);  // one row per entry, ...
  EXPECT_EQ(nc.sram().total().reads, 10u);
  CounterList list;
  nc.add_counters(list, "pqr.nc");
  EXPECT_EQ(list.find("pqr.nc.hits"), 2u);
  EXPECT_EQ(list.find("pqr.nc.ring.reads"), 10u);
  EXPECT_TRUE(list.find("pqr.nc.spills").has_value());
}

TEST(NeighbourCache, ListsStraddlingTheRingEndReadBackIntact) {
  NeighbourCache nc("nc", small_ring());
  run_in_thread([&] {
    sc_time t = SC_ZERO_TIME;
    // Four lists of 20: the fourth occupies ring positions 60..63 and 0..15.
    for (uint32_t k = 0; k < 4; ++k) EXPECT_TRUE(nc.write_list(k, make_list(1000 * k, 20), t));
    EXPECT_EQ(nc.counters().wraps, 1u);
    // List 0 (positions 0..19) was overwritten: it misses. Lists 1..3 hit and read back intact.
    EXPECT_FALSE(nc.lookup(0, t));
    for (uint32_t k = 1; k < 4; ++k) {
      ASSERT_TRUE(nc.lookup(k, t)) << k;
      std::vector<NeighbourEntry> got;
      nc.read_list(k, got, t);
      expect_same(got, make_list(1000 * k, 20));
    }
    // The straddling list really is in the SRAM at both ends of the ring.
    NeighbourEntry e;
    std::memcpy(&e, nc.sram().data() + 63 * 8, 8);
    EXPECT_EQ(e.slot, 3000u + 3u);
    std::memcpy(&e, nc.sram().data() + 0, 8);
    EXPECT_EQ(e.slot, 3000u + 4u);
    // A fifth list of 30 (positions 16..45) overwrites lists 1 (20..39) and 2 (40..59).
    EXPECT_TRUE(nc.write_list(4, make_list(4000, 30), t));
    EXPECT_FALSE(nc.lookup(1, t));
    EXPECT_FALSE(nc.lookup(2, t));
    EXPECT_TRUE(nc.lookup(3, t));
    EXPECT_TRUE(nc.lookup(4, t));
    std::vector<NeighbourEntry> got;
    nc.read_list(3, got, t);
    expect_same(got, make_list(3000, 20));
  });
  EXPECT_EQ(nc.counters().overwrite_evictions, 3u);
  EXPECT_EQ(nc.counters().evictions, 3u);
  EXPECT_EQ(nc.resident_lists(), 2u);
}

TEST(NeighbourCache, TooLongListSpillsAndAWholeRingListFits) {
  NeighbourCache nc("nc", small_ring());
  run_in_thread([&] {
    sc_time t = SC_ZERO_TIME;
    EXPECT_TRUE(nc.write_list(1, make_list(0, 10), t));
    const sc_time before = t;
    EXPECT_FALSE(nc.write_list(1, make_list(500, 65), t));  // longer than the ring
    EXPECT_EQ(t, before);                                  // the caller streams it through
    EXPECT_FALSE(nc.lookup(1, t));                          // the old list of 1 is stale: gone
    EXPECT_TRUE(nc.write_list(2, make_list(700, 64), t));  // exactly the ring: fits
    ASSERT_TRUE(nc.lookup(2, t));
    std::vector<NeighbourEntry> got;
    nc.read_list(2, got, t);
    expect_same(got, make_list(700, 64));
  });
  EXPECT_EQ(nc.counters().spills, 1u);
  EXPECT_EQ(nc.counters().lists_written, 2u);
}

TEST(NeighbourCache, FullTagStoreEvictsTheOldestList) {
  NeighbourCache nc("nc", small_ring(2));
  run_in_thread([&] {
    sc_time t = SC_ZERO_TIME;
    for (uint32_t k = 0; k < 3; ++k) EXPECT_TRUE(nc.write_list(k, make_list(10 * k, 5), t));
    EXPECT_FALSE(nc.lookup(0, t));
    EXPECT_TRUE(nc.lookup(1, t));
    EXPECT_TRUE(nc.lookup(2, t));
    // Rewriting a resident owner replaces its list without evicting another.
    EXPECT_TRUE(nc.write_list(2, make_list(77, 3), t));
    EXPECT_TRUE(nc.lookup(1, t));
    std::vector<NeighbourEntry> got;
    nc.read_list(2, got, t);
    expect_same(got, make_list(77, 3));
  });
  EXPECT_EQ(nc.counters().tag_evictions, 1u);
  EXPECT_EQ(nc.counters().rewrites, 1u);
  EXPECT_EQ(nc.counters().evictions, 1u);
}

TEST(NeighbourCache, BurstsTakeOneCycleEachIncludingTheSplitAtTheRingEnd) {
  NeighbourCache nc("nc", small_ring());
  run_in_thread([&] {
    sc_time t = SC_ZERO_TIME;
    nc.write_list(0, make_list(0, 60), t);  // 15 bursts
    EXPECT_EQ(t, ns(2 * 15));
    t = SC_ZERO_TIME;
    wait(ns(100));
    nc.write_list(1, make_list(0, 8), t);  // positions 60..63 | 0..3: two bursts
    EXPECT_EQ(t, ns(4));
    EXPECT_TRUE(nc.lookup(1, t));
    EXPECT_EQ(t, ns(4 + 2));  // tag_lookup_cycles
    t += ns(1);               // off the clock grid: rounded up to the next edge first
    std::vector<NeighbourEntry> got;
    nc.read_list(1, got, t);
    EXPECT_EQ(t, ns(8 + 4));
  });
  EXPECT_EQ(nc.sram().total().conflicts, 0u);
}

TEST(NeighbourCache, AReadOfAListStillBeingWrittenWaitsForItsLastBurst) {
  NeighbourCache nc("nc", small_ring());
  run_in_thread([&] {
    // The list's entries arrive at 40 ns: its last burst is in at 42 ns.
    const std::vector<sc_time> at(6, ns(40));
    std::vector<sc_time> written;
    sc_time tw = ns(0);
    EXPECT_TRUE(nc.write_list(5, make_list(0, 6), at, written, tw));
    EXPECT_EQ(tw, ns(44));
    // A read issued at 10 ns (earlier in simulated time) starts when the list is in.
    sc_time tr = ns(10);
    EXPECT_TRUE(nc.lookup(5, tr));
    std::vector<NeighbourEntry> got;
    std::vector<sc_time> got_at;
    nc.read_list(5, got, got_at, tr);
    expect_same(got, make_list(0, 6));
    ASSERT_EQ(got_at.size(), 6u);
    EXPECT_GE(got_at[0], ns(44));
    // A read after the write is not held back.
    sc_time late = ns(100);
    nc.read_list(5, got, got_at, late);
    EXPECT_LT(got_at[0], ns(110));
  });
  EXPECT_EQ(nc.counters().fill_waits, 1u);
}

TEST(NeighbourCache, APinnedListSurvivesTheTailAndTheTagStore) {
  NeighbourCache nc("nc", small_ring(4));  // 64 entries, 4 tags
  run_in_thread([&] {
    sc_time t = SC_ZERO_TIME;
    EXPECT_TRUE(nc.write_list(1, make_list(100, 20), t));
    EXPECT_TRUE(nc.pin(1));
    EXPECT_EQ(nc.pinned_entries(), 20u);
    EXPECT_FALSE(nc.pin(99));  // not resident
    // Five more lists of 20: without the pin the tail would overwrite list 1 at the third;
    // with it the tail moves past it, and the tag store evicts the oldest unpinned tag.
    for (uint32_t k = 2; k <= 6; ++k) EXPECT_TRUE(nc.write_list(k, make_list(10 * k, 20), t)) << k;
    EXPECT_TRUE(nc.lookup(1, t));
    std::vector<NeighbourEntry> got;
    nc.read_list(1, got, t);
    expect_same(got, make_list(100, 20));
    EXPECT_TRUE(nc.lookup(6, t));
    nc.read_list(6, got, t);
    expect_same(got, make_list(60, 20));
    EXPECT_GT(nc.counters().pinned_skips, 0u);
    // Unpinned, it is the oldest list again and goes with the next writes.
    nc.unpin(1);
    EXPECT_EQ(nc.pinned_entries(), 0u);
    for (uint32_t k = 7; k <= 9; ++k) EXPECT_TRUE(nc.write_list(k, make_list(10 * k, 20), t)) << k;
    EXPECT_FALSE(nc.lookup(1, t));
  });
  EXPECT_EQ(nc.counters().pinned_spills, 0u);
}

TEST(NeighbourCache, ARingTooPinnedForAListDoesNotCacheIt) {
  NeighbourCache nc("nc", small_ring());
  run_in_thread([&] {
    sc_time t = SC_ZERO_TIME;
    EXPECT_TRUE(nc.write_list(1, make_list(0, 30), t));
    EXPECT_TRUE(nc.write_list(2, make_list(50, 30), t));
    EXPECT_TRUE(nc.pin(1));
    EXPECT_TRUE(nc.pin(2));
    // 60 of 64 entries pinned: a list of 8 cannot be placed without overwriting a pin.
    EXPECT_FALSE(nc.write_list(3, make_list(90, 8), t));
    EXPECT_FALSE(nc.lookup(3, t));
    EXPECT_TRUE(nc.lookup(1, t));
    EXPECT_TRUE(nc.lookup(2, t));
    // Releasing a pinned list drops its pin with it.
    nc.release(2);
    EXPECT_EQ(nc.pinned_entries(), 30u);
    EXPECT_TRUE(nc.write_list(3, make_list(90, 8), t));
  });
  EXPECT_EQ(nc.counters().pinned_spills, 1u);
}

TEST(NeighbourCache, StreamingWriteIssuesEachBurstWhenItsLastEntryArrives) {
  NeighbourCache nc("nc", small_ring());
  run_in_thread([&] {
    sc_time t = SC_ZERO_TIME;
    // Entries 0..3 leave the Bucket Units at 10 ns, 4..6 at 40 ns: the first burst is written
    // at once, not after the whole list (store-and-forward would start at 40 ns).
    const std::vector<sc_time> at = {ns(10), ns(10), ns(10), ns(10), ns(40), ns(40), ns(40)};
    std::vector<sc_time> written;
    EXPECT_TRUE(nc.write_list(3, make_list(0, 7), at, written, t));
    ASSERT_EQ(written.size(), 7u);
    for (size_t i = 0; i < 4; ++i) EXPECT_EQ(written[i], ns(12)) << i;  // issued at 10, one cycle
    for (size_t i = 4; i < 7; ++i) EXPECT_EQ(written[i], ns(42)) << i;  // the partial last burst
    EXPECT_EQ(t, ns(42));
    // Reading streams too: each entry is out with its burst.
    EXPECT_TRUE(nc.lookup(3, t));
    std::vector<NeighbourEntry> got;
    std::vector<sc_time> got_at;
    nc.read_list(3, got, got_at, t);
    expect_same(got, make_list(0, 7));
    ASSERT_EQ(got_at.size(), 7u);
    EXPECT_EQ(got_at[0], ns(44 + 2));
    EXPECT_EQ(got_at[6], ns(44 + 4));
    EXPECT_EQ(t, ns(48));
  });
}

TEST(NeighbourCache, ReleasedListMissesAndFreesItsTag) {
  NeighbourCache nc("nc", small_ring(2));
  run_in_thread([&] {
    sc_time t = SC_ZERO_TIME;
    EXPECT_TRUE(nc.write_list(1, make_list(0, 5), t));
    EXPECT_TRUE(nc.write_list(2, make_list(10, 5), t));
    nc.release(1);  // 1 closed: its list can never be read again
    nc.release(9);  // not resident: nothing
    EXPECT_EQ(nc.resident_lists(), 1u);
    EXPECT_TRUE(nc.write_list(3, make_list(20, 5), t));  // takes 1's tag, evicts nobody
    EXPECT_FALSE(nc.lookup(1, t));
    EXPECT_TRUE(nc.lookup(2, t));
    EXPECT_TRUE(nc.lookup(3, t));
  });
  EXPECT_EQ(nc.counters().releases, 1u);
  EXPECT_EQ(nc.counters().tag_evictions, 0u);
  EXPECT_EQ(nc.counters().evictions, 0u);
}

TEST(NeighbourCache, ReuseDistanceCountsTheEntriesWrittenSinceTheOwnersList) {
  NeighbourCache nc("nc", small_ring());  // 64 entries
  run_in_thread([&] {
    sc_time t = SC_ZERO_TIME;
    EXPECT_FALSE(nc.lookup(1, t));  // never written: not a re-reference
    nc.write_list(1, make_list(0, 10), t);
    nc.write_list(2, make_list(100, 20), t);
    EXPECT_TRUE(nc.lookup(1, t));  // 20 entries since: within the ring
    nc.write_list(3, make_list(200, 50), t);
    EXPECT_FALSE(nc.lookup(2, t));  // 50 since, 20 of its own: 70 > 64, overwritten
  });
  const auto& c = nc.counters();
  EXPECT_EQ(c.rereferences, 2u);
  EXPECT_EQ(c.reuse_distance_sum, 20u + 50u);
  EXPECT_EQ(c.reuse_within_ring, 1u);
  EXPECT_EQ(c.reuse_lost, 1u);
}

TEST(NeighbourCache, DisabledAlwaysMissesAndCostsNothing) {
  auto cfg = small_ring();
  cfg.enabled = false;
  NeighbourCache nc("nc", cfg);
  run_in_thread([&] {
    sc_time t = SC_ZERO_TIME;
    EXPECT_FALSE(nc.write_list(1, make_list(0, 10), t));
    EXPECT_FALSE(nc.lookup(1, t));
    EXPECT_EQ(t, SC_ZERO_TIME);
  });
  EXPECT_EQ(nc.counters().misses, 1u);
  EXPECT_EQ(nc.counters().lists_written, 0u);
  EXPECT_EQ(nc.sram().total().writes, 0u);
}

TEST(NeighbourCache, BadConfigThrows) {
  auto cfg = small_ring();
  cfg.capacity_bytes = 100;
  EXPECT_THROW(NeighbourCache("bad1", cfg), std::invalid_argument);
  cfg = small_ring();
  cfg.tag_entries = 0;
  EXPECT_THROW(NeighbourCache("bad2", cfg), std::invalid_argument);
  EXPECT_FALSE(NeighbourCache::config_error(NeighbourCache::Config()).size());
}

std::vector<CounterList::Entry> counters_of(const NeighbourCache& nc) {
  CounterList l;
  nc.add_counters(l, "nc");
  return l.entries();
}

// One random wavefront step after another, each a batch of probes or of list writes with
// scattered issue times: the batch calls on one cache give exactly what lookup / read_list and
// write_list, called per request in the same order, give on another (results, times, counters).
TEST(NeighbourCache, BatchesEqualTheSequentialCallsInIndexOrder) {
  // A pair of caches per tag store size (4: tag evictions), built before the simulation runs.
  const std::vector<unsigned> tag_sizes{4, 64};
  std::vector<std::unique_ptr<NeighbourCache>> seqs, bats;
  for (const unsigned tags : tag_sizes) {
    seqs.push_back(std::make_unique<NeighbourCache>(("seq" + std::to_string(tags)).c_str(), small_ring(tags)));
    bats.push_back(std::make_unique<NeighbourCache>(("bat" + std::to_string(tags)).c_str(), small_ring(tags)));
  }
  std::vector<size_t> hits(tag_sizes.size()), spills(tag_sizes.size());
  run_in_thread([&] {
    for (size_t c = 0; c < tag_sizes.size(); ++c) {
      NeighbourCache &seq = *seqs[c], &bat = *bats[c];
      std::mt19937 rng(tag_sizes[c]);
      const auto time = [&](unsigned max_ns) { return sc_time(double(rng() % max_ns), sc_core::SC_NS); };
      sc_time base = SC_ZERO_TIME;
      std::vector<ListReadRequest> rd;
      std::vector<ListReadResponse> rd_out;
      std::vector<ListWriteRequest> wr;
      std::vector<ListWriteResponse> wr_out;
      std::vector<std::vector<NeighbourEntry>> lists;
      std::vector<std::vector<sc_time>> ats;
      for (int step = 0; step < 300; ++step) {
        base += time(60);
        if (rng() % 2) {
          rd.clear();
          for (unsigned k = rng() % 7; k > 0; --k) rd.push_back({Slot(rng() % 12), base + time(40)});
          bat.lookup_read_batch(rd, rd_out);
          ASSERT_EQ(rd_out.size(), rd.size());
          for (size_t i = 0; i < rd.size(); ++i) {
            sc_time t = rd[i].issue;
            std::vector<NeighbourEntry> list;
            std::vector<sc_time> at;
            const bool hit = seq.lookup(rd[i].owner, t);
            if (hit) seq.read_list(rd[i].owner, list, at, t);
            hits[c] += hit;
            EXPECT_EQ(rd_out[i].hit, hit) << "step " << step << " probe " << i;
            expect_same(rd_out[i].list, list);
            EXPECT_EQ(rd_out[i].at, at) << "step " << step << " probe " << i;
            EXPECT_EQ(rd_out[i].done, t) << "step " << step << " probe " << i;
          }
        } else {
          const size_t m = rng() % 6;
          lists.assign(m, {});
          ats.assign(m, {});
          wr.clear();
          for (size_t i = 0; i < m; ++i) {
            const sc_time issue = base + time(40);
            const uint32_t first = rng() % 1000;
            lists[i] = make_list(first, rng() % 72);  // the ring holds 64: some spill
            sc_time a = issue;
            for (size_t k = 0; k < lists[i].size(); ++k) ats[i].push_back(a += time(5));
            wr.push_back({Slot(rng() % 12), &lists[i], &ats[i], issue});
          }
          bat.write_list_batch(wr, wr_out);
          ASSERT_EQ(wr_out.size(), wr.size());
          for (size_t i = 0; i < m; ++i) {
            sc_time t = wr[i].issue;
            std::vector<sc_time> written;
            const bool cached = seq.write_list(wr[i].owner, lists[i], ats[i], written, t);
            spills[c] += !cached;
            EXPECT_EQ(wr_out[i].cached, cached) << "step " << step << " list " << i;
            EXPECT_EQ(wr_out[i].written, written) << "step " << step << " list " << i;
            EXPECT_EQ(wr_out[i].done, t) << "step " << step << " list " << i;
          }
        }
      }
    }
  });
  for (size_t c = 0; c < tag_sizes.size(); ++c) {
    EXPECT_GT(hits[c], 0u);
    EXPECT_GT(spills[c], 0u);
    EXPECT_GT(seqs[c]->counters().evictions, 0u);
    EXPECT_EQ(counters_of(*bats[c]), counters_of(*seqs[c])) << tag_sizes[c] << " tags";
    EXPECT_EQ(bats[c]->resident_lists(), seqs[c]->resident_lists());
  }
}

TEST(NeighbourCache, EmptyBatchesAnswerNothingAndCostNothing) {
  NeighbourCache nc("nc", small_ring());
  run_in_thread([&] {
    sc_time t = SC_ZERO_TIME;
    ASSERT_TRUE(nc.write_list(3, make_list(10, 5), t));
    const auto before = counters_of(nc);
    std::vector<ListReadResponse> rd_out(2);
    std::vector<ListWriteResponse> wr_out(3);
    nc.lookup_read_batch({}, rd_out);
    nc.write_list_batch({}, wr_out);
    EXPECT_TRUE(rd_out.empty());
    EXPECT_TRUE(wr_out.empty());
    EXPECT_EQ(counters_of(nc), before);
    EXPECT_EQ(nc.resident_lists(), 1u);
  });
}

}  // namespace

int sc_main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
