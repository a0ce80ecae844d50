// The energy model's formulas (vp/energy, docs/energy.md) over plain Designs: per-event sums,
// scaling with bank width and capacity, area from parameters.
#include <cmath>
#include <map>
#include <string>

#include <gtest/gtest.h>

#include "arborist/vp/energy/energy_model.hpp"

namespace arborist::vp::energy {
namespace {

// The table's estimates: the tests read the formulas.
Table prior() { return kTable; }

Sram sram(const std::string& name, uint64_t bytes, unsigned banks, unsigned width) {
  Sram s;
  s.name = name;
  s.counters = {"accel." + name};
  s.bytes = bytes;
  s.banks = banks;
  s.bank_width = width;
  return s;
}

const Block& block(const std::vector<Block>& bs, const std::string& name) {
  for (const Block& b : bs)
    if (b.name == name) return b;
  ADD_FAILURE() << "no block " << name;
  return bs.front();
}

TEST(EnergyModel, SramAccessEnergyScalesWithWidthAndTheSquareRootOfTheBank) {
  const Table t = prior();
  const double base = sram_read_pj(sram("m", 8 * 1024, 1, 8), t);
  EXPECT_DOUBLE_EQ(base, 64 * t.sram_read_pj_per_bit_8k);
  EXPECT_DOUBLE_EQ(sram_read_pj(sram("m", 8 * 1024, 1, 16), t), 2 * base);  // twice the width
  EXPECT_DOUBLE_EQ(sram_read_pj(sram("m", 32 * 1024, 1, 8), t), 2 * base);  // four times the bank
  EXPECT_DOUBLE_EQ(sram_read_pj(sram("m", 32 * 1024, 4, 8), t), base);      // four banks of 8 KiB
  // Below the smallest bank the periphery dominates: no smaller energy.
  EXPECT_DOUBLE_EQ(sram_read_pj(sram("m", 64, 1, 8), t), sram_read_pj(sram("m", 128, 1, 8), t));
}

TEST(EnergyModel, DynamicEnergyIsTheSumOfEventsTimesTheirEnergies) {
  const Table t = prior();
  Design d;
  d.srams = {sram("mem", 16 * 1024, 2, 4)};
  d.ttus = 4;
  d.bus = 2;
  d.bu_lanes = 3;
  const double r = sram_read_pj(d.srams[0], t), w = r * t.sram_write_over_read;
  const Counters c = {{"accel.mem.reads", 100},
                      {"accel.mem.writes", 10},
                      {"accel.kd.search.nodes_visited", 7},
                      {"accel.kd.search.points_tested", 5},
                      {"accel.dma.bytes_in", 1000},
                      {"unrelated", 99}};
  const RunEnergy e = run_energy(d, c, 500, t);
  EXPECT_NEAR(block(e.blocks, "mem").dynamic_uj, (100 * r + 10 * w) * 1e-6, 1e-15);
  EXPECT_NEAR(block(e.blocks, "ttu").dynamic_uj, 7 * t.ttu_pj_per_node * 1e-6, 1e-15);
  EXPECT_NEAR(block(e.blocks, "bu").dynamic_uj, 5 * 3 * t.bu_pj_per_lane * 1e-6, 1e-15);
  EXPECT_NEAR(block(e.blocks, "dma").dynamic_uj, 1000 * t.dma_pj_per_byte * 1e-6, 1e-15);
  const double sum =
      (100 * r + 10 * w + 7 * t.ttu_pj_per_node + 15 * t.bu_pj_per_lane + 1000 * t.dma_pj_per_byte) * 1e-6;
  EXPECT_NEAR(e.dynamic_uj, sum, 1e-12);
  // Static energy: the static power over the run's latency (500 cycles at 500 MHz: 1 us).
  EXPECT_DOUBLE_EQ(e.seconds, 1e-6);
  EXPECT_NEAR(e.static_uj, e.design.static_mw * 1e-3 * 1e-6 * 1e6, 1e-15);
  EXPECT_NEAR(e.energy_uj, e.dynamic_uj + e.static_uj, 1e-15);
  EXPECT_NEAR(e.average_power_mw, e.energy_uj / 1.0 * 1e3 * 1e-3 / 1e-6 * 1e-3, 1e-9);
  // No counters: no dynamic energy; twice the counts: twice the energy.
  EXPECT_EQ(run_energy(d, {}, 500, t).dynamic_uj, 0.0);
  Counters twice = c;
  for (auto& kv : twice) kv.second *= 2;
  EXPECT_NEAR(run_energy(d, twice, 500, t).dynamic_uj, 2 * sum, 1e-12);
}

TEST(EnergyModel, BackingMemoriesStayOutOfTheTotals) {
  const Table t = prior();
  Design d;
  d.srams = {sram("on", 4096, 1, 4), sram("backing", 1 << 20, 8, 8)};
  d.srams[1].backing = true;
  const RunEnergy e = run_energy(d, {{"accel.on.reads", 10}, {"accel.backing.reads", 1000}}, 1000, t);
  EXPECT_NEAR(e.backing_dynamic_uj, 1000 * sram_read_pj(d.srams[1], t) * 1e-6, 1e-15);
  EXPECT_NEAR(e.dynamic_uj, 10 * sram_read_pj(d.srams[0], t) * 1e-6, 1e-15);
  const Totals tot = totals(blocks(d, t), t);
  EXPECT_NEAR(tot.backing_area_mm2, block(blocks(d, t), "backing").area_mm2, 1e-15);
  EXPECT_LT(tot.area_mm2, tot.backing_area_mm2);
}

// A parameter set as `arborist-vp params` would give it (the defaults that matter here).
std::map<std::string, std::string> defaults() {
  return {{"accel.clock_hz", "500000000"},
          {"accel.lpe.enabled", "false"},
          {"accel.kd.hqd.enabled", "false"},
          {"accel.point_mem.size", "262144"},
          {"accel.point_mem.banks", "32"},
          {"accel.point_mem.bank_width", "4"},
          {"accel.point_mem.ports", "1"},
          {"accel.heap_mem.size", "2048"},
          {"accel.heap_mem.banks", "2"},
          {"accel.heap_mem.bank_width", "8"},
          {"accel.heap_mem.ports", "1"},
          {"accel.kd.search.top_cache.size", "2048"},
          {"accel.kd.search.top_cache.banks", "4"},
          {"accel.kd.search.top_cache.bank_width", "16"},
          {"accel.kd.search.top_cache.ports", "1"},
          {"accel.kd.search.top_cache.line", "64"},
          {"accel.kd.search.bucket_cache.size", "1024"},
          {"accel.kd.search.bucket_cache.banks", "4"},
          {"accel.kd.search.bucket_cache.bank_width", "16"},
          {"accel.kd.search.bucket_cache.ports", "1"},
          {"accel.kd.search.bucket_cache.line", "64"},
          {"accel.pqr.ncache.enabled", "true"},
          {"accel.pqr.ncache.size", "16384"},
          {"accel.pqr.ncache.burst_entries", "8"},
          {"accel.pqr.ncache.tags", "64"},
          {"accel.state_mem.size", "524288"},
          {"accel.state_mem.banks", "32"},
          {"accel.state_mem.bank_width", "4"},
          {"accel.state_mem.ports", "1"},
          {"accel.map_mem.size", "4194304"},
          {"accel.map_mem.banks", "8"},
          {"accel.map_mem.bank_width", "8"},
          {"accel.map_mem.ports", "1"},
          {"accel.kd.index_mem.size", "131072"},
          {"accel.kd.index_mem.banks", "8"},
          {"accel.kd.index_mem.bank_width", "16"},
          {"accel.kd.index_mem.ports", "1"},
          {"accel.kd.tree_mem.size", "131072"},
          {"accel.kd.tree_mem.banks", "8"},
          {"accel.kd.tree_mem.bank_width", "16"},
          {"accel.kd.tree_mem.ports", "1"},
          {"accel.kd.search.top_tree_units", "64"},
          {"accel.kd.search.bucket_units", "64"},
          {"accel.kd.search.dims_per_cycle", "4"},
          {"accel.min_connect.units", "8"},
          {"accel.collision.units", "8"},
          {"accel.tree.units", "8"},
          {"accel.pqr.qid.enabled", "true"},
          {"accel.pqr.qid.width", "32"},
          {"accel.pqr.valid_fifo.entries", "32"},
          {"accel.pqr.list_fifo.entries", "64"},
          {"accel.pqr.bfifo.enabled", "true"},
          {"accel.pqr.bfifo.threshold", "8"},
          {"accel.pqr.bfifo.in_per_cycle", "8"}};
}

Design design(const std::map<std::string, std::string>& m) {
  ParamReader r;
  r.u64 = [&m](const std::string& n) { return std::stoull(m.at(n)); };
  r.flag = [&m](const std::string& n) { return m.at(n) == "true"; };
  r.real = [&m](const std::string& n) { return std::stod(m.at(n)); };
  return design_from_params(r);
}

TEST(EnergyModel, AreaFollowsTheParameters) {
  const Table t = prior();
  auto m = defaults();
  const std::vector<Block> b = blocks(design(m), t);
  // Point Memory: 256 KiB in 32 macros.
  EXPECT_NEAR(block(b, "point_mem").area_mm2, (256 * t.sram_um2_per_kib + 32 * t.sram_um2_per_macro) * 1e-6, 1e-12);
  // Eight heaps: one of ASIC w/ Tigris, seven of the toolbox.
  EXPECT_NEAR(block(b, "heap.toolbox").area_mm2, 7 * block(b, "heap").area_mm2, 1e-12);
  EXPECT_NEAR(block(b, "ttu").area_mm2, 64 * t.ttu_kge * t.logic_um2_per_kge * 1e-6, 1e-12);
  EXPECT_NEAR(block(b, "bu").area_mm2, 64 * 4 * t.bu_kge_per_lane * t.logic_um2_per_kge * 1e-6, 1e-12);
  // The Balance FIFO's 768 B (32 lanes x 8 x 3 B) and the neighbour cache's tags are flops.
  EXPECT_NEAR(block(b, "fifos.arborist").area_mm2, (768 + 64 * 8) * t.reg_um2_per_byte * 1e-6, 1e-12);
  const double total = totals(b, t).area_mm2;
  // Twice the TTUs: the TTUs' area once more, nothing else.
  m["accel.kd.search.top_tree_units"] = "128";
  EXPECT_NEAR(totals(blocks(design(m), t), t).area_mm2 - total, block(b, "ttu").area_mm2, 1e-12);
  // The same Point Memory in 4 banks: 28 macros' periphery less, and 28 Balance FIFO lanes less.
  m = defaults();
  m["accel.point_mem.banks"] = "4";
  EXPECT_NEAR(total - totals(blocks(design(m), t), t).area_mm2,
              (28 * t.sram_um2_per_macro + 28 * 8 * 3 * t.reg_um2_per_byte) * 1e-6, 1e-12);
  // Without the neighbour cache: no ring, no tags, and the list FIFO in its place.
  m = defaults();
  m["accel.pqr.ncache.enabled"] = "false";
  const Design d = design(m);
  for (const Sram& s : d.srams) EXPECT_NE(s.name, "ncache");
  EXPECT_EQ(d.fifo_bytes_arborist, 768u);
  EXPECT_EQ(d.fifo_bytes_base, 32 * 4 + (32 + 16) * 4 + 64 * 8u);
  // One Tree Unit: no toolbox.
  m = defaults();
  m["accel.tree.units"] = "1";
  EXPECT_FALSE(design(m).toolbox);
  for (const Block& x : blocks(design(m), t))
    for (const char* n : {"manager", "split", "arbiter", "heap.toolbox", "tree_unit.toolbox"}) EXPECT_NE(x.name, n);
  // ASIC w/ Tigris's PQR off as well: every block is the base design's.
  for (const char* k : {"accel.pqr.ncache.enabled", "accel.pqr.bfifo.enabled", "accel.pqr.qid.enabled"})
    m[k] = "false";
  for (const Block& x : blocks(design(m), t)) EXPECT_EQ(x.group, Group::Base) << x.name;
}

TEST(EnergyModel, DesignPowerIsStaticPlusTheActivityTimesPeak) {
  const Table t = prior();
  const std::vector<Block> b = blocks(design(defaults()), t);
  double stat = 0, peak = 0;
  for (const Block& x : b)
    if (!x.backing) stat += x.static_mw, peak += x.peak_mw;
  const Totals tot = totals(b, t);
  EXPECT_NEAR(tot.static_mw, stat, 1e-12);
  EXPECT_NEAR(tot.design_power_mw, stat + t.design_activity * peak, 1e-9);
  // Peak of the TTUs: every unit one node a cycle.
  EXPECT_NEAR(block(b, "ttu").peak_mw, 64 * t.ttu_pj_per_node * 1e-12 * 500e6 * 1e3, 1e-9);
  // The LPE adds its reorder buffer's registers.
  const Totals with = totals(blocks(with_lpe(design(defaults())), t), t);
  EXPECT_NEAR(with.area_mm2 - tot.area_mm2, 128 * t.reg_um2_per_byte * 1e-6, 1e-12);
  EXPECT_GT(with.design_power_mw, tot.design_power_mw);
}

TEST(EnergyModel, EfficiencyIsSpeedupTimesTheBaselinesCostOverThisOnes) {
  const Efficiency e = efficiency(1e-3, 300, 1.2, 8e-3, 150, 0.6);
  EXPECT_DOUBLE_EQ(e.speedup, 8.0);
  EXPECT_DOUBLE_EQ(e.power, 4.0);
  EXPECT_DOUBLE_EQ(e.area, 4.0);
}

}  // namespace
}  // namespace arborist::vp::energy
