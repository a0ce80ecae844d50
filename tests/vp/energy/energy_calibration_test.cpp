// The energy table's calibration (energy_table.hpp, docs/energy.md): its totals reproduce the
// paper's two synthesised 16 nm design points from the presets' parameters, within 0.1 %.
#include <string>

#include <gtest/gtest.h>

#include "arborist/vp/energy/energy_model.hpp"
#include "arborist/vp/soc/accel_params.hpp"
#include "arborist/vp/soc/arborist_soc.hpp"
#include "arborist/vp/soc/energy_params.hpp"

namespace arborist::vp {
namespace {

constexpr double kTolerance = 1e-3;  // relative: the table's values are rounded to five digits

energy::Design preset_design(const std::string& preset) {
  ParamSet p;
  declare_platform_params(p);
  apply_preset(p, preset);
  return energy_design(p);
}

double kib(const energy::Design& d, const std::string& name) {
  double k = 0;
  for (const energy::Sram& s : d.srams)
    if (s.name == name || s.name.rfind(name + ".", 0) == 0) k += s.instances * s.bytes / 1024.0;
  return k;
}

TEST(EnergyCalibration, AsicWithTigrisIsThePapersBaseline) {
  // The paper's Hardware Baselines: ASIC w/ Tigris, 16 nm, 500 MHz: 0.635 mm^2, 134.5 mW.
  const energy::Totals t = energy::totals(energy::blocks(preset_design("asic-tigris")));
  EXPECT_NEAR(t.area_mm2, 0.635, 0.635 * kTolerance);
  EXPECT_NEAR(t.design_power_mw, 134.5, 134.5 * kTolerance);
}

TEST(EnergyCalibration, TheFullDesignIsThePapersArboristAccel) {
  // The paper's Hardware Configuration, read from the preset: 8 heaps of 2 KB, 64 TTUs and 64 BUs,
  // a 2 KB top-tree and 1 KB bucket cache, a 32-bank 256 KB Point Memory, a 16 KB neighbour
  // cache, a 768 B Balance FIFO, 8 min-connect and 8 collision units; plus the LPE's 128 B ROB.
  const energy::Design toolbox = preset_design("asic-tigris+pqr+toolbox");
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
  // The paper's Accelerator Power and Area: 1.22 mm^2, 379.6 mW.
  const energy::Totals t = energy::totals(energy::blocks(energy::with_lpe(toolbox)));
  EXPECT_NEAR(t.area_mm2, 1.22, 1.22 * kTolerance);
  EXPECT_NEAR(t.design_power_mw, 379.6, 379.6 * kTolerance);
}

TEST(EnergyCalibration, OtherConfigurationsArePredictionsBetweenThePoints) {
  // Not a calibration point: the VP's configurations without the LPE fall between the two.
  for (const std::string p : {"asic-tigris+pqr", "asic-tigris+pqr+toolbox"}) {
    const energy::Totals t = energy::totals(energy::blocks(preset_design(p)));
    EXPECT_GT(t.area_mm2, 0.635) << p;
    EXPECT_LT(t.area_mm2, 1.22) << p;
    EXPECT_LT(t.design_power_mw, 379.6) << p;
  }
}

}  // namespace
}  // namespace arborist::vp
