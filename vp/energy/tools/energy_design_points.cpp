// arborist-energy-design-points: the energy model's design points (area and design power, from
// parameters alone) of the presets, and the blocks of each. The paper's synthesised figures are
// not here: tests/bench/energy_report.sh prints these beside them, in its comparison column.
//   arborist-energy-design-points [--blocks]
// One line per design: "<name> area_mm2 <a> design_power_mw <p>"; --blocks adds the blocks.
#include <cstdio>
#include <cstring>
#include <string>

#include "arborist/vp/energy/energy_model.hpp"
#include "arborist/vp/soc/energy_params.hpp"

using namespace arborist::vp;

int main(int argc, char** argv) {
  const bool list_blocks = argc > 1 && std::strcmp(argv[1], "--blocks") == 0;
  if (argc > 2 || (argc == 2 && !list_blocks)) {
    std::fprintf(stderr, "usage: arborist-energy-design-points [--blocks]\n");
    return 2;
  }
  // The paper's full configuration reads as the toolbox preset with the LPE's reorder buffer.
  const struct {
    const char* name;
    energy::Design design;
  } designs[] = {
      {"asic-tigris", preset_energy_design("asic-tigris")},
      {"asic-tigris+pqr", preset_energy_design("asic-tigris+pqr")},
      {"asic-tigris+pqr+toolbox", preset_energy_design("asic-tigris+pqr+toolbox")},
      {"arborist-accel", preset_energy_design("arborist-accel")},
  };
  for (const auto& d : designs) {
    const std::vector<energy::Block> bs = energy::blocks(d.design);
    const energy::Totals t = energy::totals(bs);
    std::printf("%s area_mm2 %.4f design_power_mw %.2f\n", d.name, t.area_mm2, t.design_power_mw);
    if (!list_blocks) continue;
    for (const energy::Block& b : bs)
      std::printf("  %-18s %-8s %9.5f mm^2  static %8.4f mW  peak %9.4f mW%s\n", b.name.c_str(),
                  b.group == energy::Group::Base ? "tigris" : "arborist", b.area_mm2, b.static_mw, b.peak_mw,
                  b.backing ? "  (backing: not in the totals)" : "");
  }
  return 0;
}
