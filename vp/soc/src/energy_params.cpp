#include "arborist/vp/soc/energy_params.hpp"

#include "arborist/vp/soc/accel_params.hpp"
#include "arborist/vp/soc/arborist_soc.hpp"
#include "arborist/workloads/error.hpp"

namespace arborist::vp {

energy::Design energy_design(const ParamSet& p) {
  energy::ParamReader r;
  r.u64 = [&p](const std::string& n) { return p.get_u64(n); };
  r.flag = [&p](const std::string& n) { return p.get_bool(n); };
  r.real = [&p](const std::string& n) { return p.get_double(n); };
  return energy::design_from_params(r);
}

energy::Design preset_energy_design(const std::string& preset) {
  ParamSet p;
  declare_platform_params(p);
  apply_preset(p, preset);
  return energy_design(p);
}

EnergyBaseline read_energy_baseline(const std::string& path) {
  const results::QueryRecord q = results::read_query_file(path);
  if (!(q.latency_ms > 0) || !(q.energy.design_power_mw > 0) || !(q.energy.area_mm2 > 0))
    throw InputError("--baseline " + path, "the baseline has no latency, design power or area");
  return {path, q.latency_ms, q.energy.design_power_mw, q.energy.area_mm2};
}

results::EnergyRecord energy_record(const ParamSet& p, const std::vector<std::pair<std::string, uint64_t>>& counters,
                                    uint64_t cycles, const std::optional<EnergyBaseline>& baseline) {
  const energy::RunEnergy e = energy::run_energy(energy_design(p), counters, cycles);
  results::EnergyRecord r;
  r.model =
      "16 nm per-event model from literature estimates, not fitted to the paper: every figure is a "
      "prediction (docs/energy.md)";
  r.energy_per_query_uj = e.energy_uj;
  r.dynamic_uj = e.dynamic_uj;
  r.static_uj = e.static_uj;
  r.average_power_mw = e.average_power_mw;
  r.design_power_mw = e.design.design_power_mw;
  r.area_mm2 = e.design.area_mm2;
  r.backing_area_mm2 = e.design.backing_area_mm2;
  r.backing_dynamic_uj = e.backing_dynamic_uj;
  if (baseline && cycles > 0) {
    const energy::Efficiency f =
        energy::efficiency(e.seconds, r.design_power_mw, r.area_mm2, baseline->latency_ms * 1e-3,
                           baseline->design_power_mw, baseline->area_mm2);
    r.efficiency = results::EfficiencyRecord{baseline->path, f.speedup, f.power, f.area};
  }
  return r;
}

}  // namespace arborist::vp
