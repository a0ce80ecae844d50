#pragma once
// The energy, power and area model (docs/energy.md): a per-block area, a design point's power,
// and a run's energy from the counters the chip keeps, all from the one table
// (energy_table.hpp). Plain C++: no SystemC.
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "arborist/vp/energy/energy_table.hpp"

namespace arborist::vp::energy {

// The calibration group of a block: in ASIC w/ Tigris (base), or added by ArboristAccel.
enum class Group { Base, Arborist };

// An SRAM: `instances` macros sets of `banks` banks each.
struct Sram {
  std::string name;                   // "point_mem", "heap", ...
  std::vector<std::string> counters;  // counter prefixes whose .reads / .writes are its accesses
  uint64_t bytes = 0;                 // one instance's capacity
  unsigned banks = 1, bank_width = 4, ports = 1, instances = 1;
  Group group = Group::Base;
  bool backing = false;  // a memory the VP models on chip but the paper's configuration does not list
};

// The chip's shape: what the area, leakage and design power follow from.
struct Design {
  double clock_hz = 500e6;
  std::vector<Sram> srams;
  uint64_t fifo_bytes_base = 0, fifo_bytes_arborist = 0;  // flop storage (FIFOs, tags, the ROB)
  unsigned ttus = 0, bus = 0, bu_lanes = 1, min_connect = 0, collision = 0;
  unsigned tree_units = 1, qid_lanes = 1;
  bool toolbox = false;             // Manager, Split Detector, Commit Arbiter (more than one Tree Unit)
  unsigned bfifo_in_per_cycle = 0;  // Balance FIFO (0: none)
  bool ncache = false;
};

// The parameter values a Design is read from (accel.* as `arborist-vp params` lists them).
struct ParamReader {
  std::function<uint64_t(const std::string&)> u64;
  std::function<bool(const std::string&)> flag;
  std::function<double(const std::string&)> real;
};
Design design_from_params(const ParamReader& p);

// One block's share. Figures are calibrated (the table's scale factors applied).
struct Block {
  std::string name;
  Group group = Group::Base;
  bool backing = false;
  double area_mm2 = 0;
  double static_mw = 0;   // leakage (and the LPE+HQD block's calibrated power)
  double peak_mw = 0;     // dynamic power with every port and unit busy
  double dynamic_uj = 0;  // of a run (zero for a design point)
};

// The blocks of a design: area, leakage and peak dynamic power (no run).
std::vector<Block> blocks(const Design& d, const Table& t = kTable);

// Sums over the blocks outside the backing memories.
struct Totals {
  double area_mm2 = 0, static_mw = 0, design_power_mw = 0;  // design power: static + activity x peak
  double backing_area_mm2 = 0;
};
Totals totals(const std::vector<Block>& b, const Table& t = kTable);

using Counters = std::vector<std::pair<std::string, uint64_t>>;

// A run: the blocks with their dynamic energy from the counters, and the run's figures.
struct RunEnergy {
  std::vector<Block> blocks;
  Totals design;
  double seconds = 0;
  double dynamic_uj = 0, static_uj = 0, energy_uj = 0, average_power_mw = 0;
  double backing_dynamic_uj = 0;  // accesses to the backing memories (not in energy_uj)
};
RunEnergy run_energy(const Design& d, const Counters& c, uint64_t cycles, const Table& t = kTable);

// The paper's efficiency metric, E = speedup x V_baseline / V, against a baseline run.
struct Efficiency {
  double speedup = 0, power = 0, area = 0;
};
Efficiency efficiency(double latency_s, double power_mw, double area_mm2, double base_latency_s, double base_power_mw,
                      double base_area_mm2);

// A design with the Look-ahead Planning Engine and its reorder buffer (the paper's 128 B) added:
// the paper's full configuration is the asic-tigris+pqr+toolbox preset's design with it.
Design with_lpe(Design d, uint64_t rob_bytes = 128);

// One access to one bank of `s`: 8 x bank_width bits x the per-bit energy x sqrt(bank KiB / 8).
double sram_read_pj(const Sram& s, const Table& t = kTable);

}  // namespace arborist::vp::energy
