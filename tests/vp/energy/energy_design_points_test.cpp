// The presets' design points as the energy model predicts them from their parameters: the
// paper's hardware configuration read from the toolbox preset, and each ablation step adding
// area over the one before it (power need not grow: PQR's narrower banks cost less per access) (the model's figures only: the paper's stand in
// tests/bench/energy_report.sh's comparison column).
#include <string>

#include <gtest/gtest.h>

#include "arborist/vp/energy/energy_model.hpp"
#include "arborist/vp/soc/energy_params.hpp"

namespace arborist::vp {
namespace {

double kib(const energy::Design& d, const std::string& name) {
  double k = 0;
  for (const energy::Sram& s : d.srams)
    if (s.name == name || s.name.rfind(name + ".", 0) == 0) k += s.instances * s.bytes / 1024.0;
  return k;
}

TEST(EnergyDesignPoints, TheToolboxPresetIsThePapersHardwareConfiguration) {
  // 8 heaps of 2 KB, 64 TTUs and 64 BUs, a 2 KB top-tree and 1 KB bucket cache, a 32-bank 256 KB
  // Point Memory, a 16 KB neighbour cache, a 768 B Balance FIFO, 8 min-connect and 8 collision units.
  const energy::Design toolbox = preset_energy_design("asic-tigris+pqr+toolbox");
  EXPECT_EQ(toolbox.tree_units, 8u);
  EXPECT_DOUBLE_EQ(kib(toolbox, "heap"), 16.0);
  EXPECT_EQ(toolbox.ttus, 64u);
  EXPECT_EQ(toolbox.bus, 64u);
  EXPECT_DOUBLE_EQ(kib(toolbox, "top_cache"), 2.0);
  EXPECT_DOUBLE_EQ(kib(toolbox, "bucket_cache"), 1.0);
  EXPECT_DOUBLE_EQ(kib(toolbox, "point_mem"), 256.0);
  EXPECT_EQ(toolbox.srams.front().banks, 32u);
  EXPECT_DOUBLE_EQ(kib(toolbox, "ncache"), 16.0);
  EXPECT_EQ(toolbox.min_connect, 8u);
  EXPECT_EQ(toolbox.collision, 8u);
  EXPECT_TRUE(toolbox.toolbox);
  // Arborist's flop storage: the Balance FIFO's 768 B and the neighbour cache's 64 tags (8 B).
  EXPECT_EQ(toolbox.fifo_bytes_arborist, 768u + 64 * 8);
}

TEST(EnergyDesignPoints, EachAblationStepAddsArea) {
  const char* steps[] = {"asic-tigris", "asic-tigris+pqr", "asic-tigris+pqr+toolbox", "arborist-accel"};
  energy::Totals last;
  for (const char* s : steps) {
    const energy::Totals t = energy::totals(energy::blocks(preset_energy_design(s)));
    EXPECT_GT(t.area_mm2, last.area_mm2) << s;
    EXPECT_GT(t.design_power_mw, 0.0) << s;
    last = t;
  }
}

TEST(EnergyDesignPoints, ArboristAccelIsTheToolboxWithTheLpeAndTheHqd) {
  // Eight reorder buffers of 128 B, a 64-entry Query History of 8 B, 8 Query FIFOs of 16 x 4 B.
  const energy::Design toolbox = preset_energy_design("asic-tigris+pqr+toolbox");
  const energy::Design accel = preset_energy_design("arborist-accel");
  EXPECT_EQ(accel.fifo_bytes_arborist - toolbox.fifo_bytes_arborist, 8u * 128u + 64u * 8u + 8u * 16u * 4u);
}

}  // namespace
}  // namespace arborist::vp
