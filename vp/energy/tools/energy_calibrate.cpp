// arborist-energy-calibrate: the derivation of the energy table's four scale factors
// (energy_table.hpp, "calibration"; docs/energy.md shows its output).
//
// The paper synthesised two designs in 16 nm at 500 MHz (arborist-micro2026.tex, Hardware
// Configuration and Hardware Baselines). They are the calibration's two points; their figures
// are here and in the calibration test only:
//   ASIC w/ Tigris:  0.635 mm^2, 134.5 mW  -> the asic-tigris preset's design
//   ArboristAccel:   1.22  mm^2, 379.6 mW  -> the asic-tigris+pqr+toolbox preset's design (the
//                    paper's configuration: 8 heaps of 2 KB, 64 TTUs, 64 BUs, a 2 KB top-tree and
//                    1 KB bucket cache, a 32-bank 256 KB Point Memory, a 16 KB neighbour cache, a
//                    768 B Balance FIFO, 8 min-connect and 8 collision units) plus the LPE with its
//                    128 B reorder buffer (energy::with_lpe), which the VP does not model yet.
// The priors (the table with both scales 1 and no LPE+HQD block) give each design's modelled
// sums A (area) and P (design-point power: static + design_activity x peak dynamic power).
// ASIC w/ Tigris has only modelled blocks, so it fixes the priors' scales:
//   area_scale  = 0.635 / A_tigris
//   power_scale = 134.5 / P_tigris
// and the full design's totals, less its scaled modelled blocks, are the LPE and HQD:
//   lpe_hqd_area_mm2 = 1.22  - area_scale  * A_full
//   lpe_hqd_power_mw = 379.6 - power_scale * P_full
// The program prints the sums and the four values (rounded to five significant digits, as the
// table holds them), the totals the table then gives, and the full design's blocks; it exits 1
// when the table does not hold these values.
#include <cstdio>
#include <string>

#include "arborist/vp/common/params.hpp"
#include "arborist/vp/energy/energy_model.hpp"
#include "arborist/vp/soc/accel_params.hpp"
#include "arborist/vp/soc/arborist_soc.hpp"
#include "arborist/vp/soc/energy_params.hpp"

using namespace arborist::vp;

namespace {

constexpr double kTigrisAreaMm2 = 0.635, kTigrisPowerMw = 134.5;  // paper: Hardware Baselines
constexpr double kFullAreaMm2 = 1.22, kFullPowerMw = 379.6;       // paper: Accelerator Power and Area

energy::Design preset_design(const std::string& preset) {
  ParamSet p;
  declare_platform_params(p);
  apply_preset(p, preset);
  return energy_design(p);
}

struct Sums {
  double area = 0, power = 0;
};

Sums sums(const energy::Design& d, const energy::Table& t) {
  const energy::Totals tot = energy::totals(energy::blocks(d, t), t);
  return {tot.area_mm2, tot.design_power_mw};
}

double five_digits(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.5g", v);
  return std::stod(buf);
}

}  // namespace

int main() {
  energy::Table prior = energy::kTable;
  prior.area_scale = prior.power_scale = 1.0;
  prior.lpe_hqd_area_mm2 = prior.lpe_hqd_power_mw = 0.0;
  const energy::Design tigris = preset_design("asic-tigris");
  const energy::Design full = energy::with_lpe(preset_design("asic-tigris+pqr+toolbox"));
  const Sums st = sums(tigris, prior), sf = sums(full, prior);
  std::printf("priors (scales 1, no LPE+HQD block):\n");
  std::printf("  asic-tigris:  A = %.6f mm^2, P = %.4f mW\n", st.area, st.power);
  std::printf("  full design:  A = %.6f mm^2, P = %.4f mW\n", sf.area, sf.power);
  energy::Table cal = prior;
  cal.area_scale = five_digits(kTigrisAreaMm2 / st.area);
  cal.power_scale = five_digits(kTigrisPowerMw / st.power);
  cal.lpe_hqd_area_mm2 = five_digits(kFullAreaMm2 - cal.area_scale * sf.area);
  cal.lpe_hqd_power_mw = five_digits(kFullPowerMw - cal.power_scale * sf.power);
  std::printf("calibration (energy_table.hpp):\n");
  std::printf("  double area_scale = %.5g;\n  double power_scale = %.5g;\n", cal.area_scale, cal.power_scale);
  std::printf("  double lpe_hqd_area_mm2 = %.5g;\n  double lpe_hqd_power_mw = %.5g;\n", cal.lpe_hqd_area_mm2,
              cal.lpe_hqd_power_mw);
  const energy::Totals tt = energy::totals(energy::blocks(tigris, cal), cal);
  const energy::Totals tf = energy::totals(energy::blocks(full, cal), cal);
  std::printf("calibrated totals (paper):\n");
  std::printf("  asic-tigris:  %.4f mm^2 (%.3f), %.2f mW (%.1f)\n", tt.area_mm2, kTigrisAreaMm2, tt.design_power_mw,
              kTigrisPowerMw);
  std::printf("  full design:  %.4f mm^2 (%.3f), %.2f mW (%.1f)\n", tf.area_mm2, kFullAreaMm2, tf.design_power_mw,
              kFullPowerMw);
  std::printf("blocks of the full design (calibrated; design power = static + %.2f x peak):\n", cal.design_activity);
  for (const energy::Block& b : energy::blocks(full, cal))
    std::printf("  %-18s %-8s %9.5f mm^2  static %8.4f mW  peak %9.4f mW%s\n", b.name.c_str(),
                b.group == energy::Group::Base ? "tigris" : "arborist", b.area_mm2, b.static_mw, b.peak_mw,
                b.backing ? "  (backing: not in the totals)" : "");
  const bool current = cal.area_scale == energy::kTable.area_scale && cal.power_scale == energy::kTable.power_scale &&
                       cal.lpe_hqd_area_mm2 == energy::kTable.lpe_hqd_area_mm2 &&
                       cal.lpe_hqd_power_mw == energy::kTable.lpe_hqd_power_mw;
  std::printf("the table holds %s\n", current ? "these values" : "OTHER values: update energy_table.hpp");
  return current ? 0 : 1;
}
