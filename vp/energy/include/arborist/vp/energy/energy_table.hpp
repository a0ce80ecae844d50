#pragma once
// THE table of the energy, power and area model (docs/energy.md): every constant the model uses,
// in one place, with its source. Plain C++: no SystemC.
//
// Its constants are 16 nm estimates of each event's energy and each block's area and leakage,
// from the sources named beside them; nothing in it is fitted to the paper's results. Every
// figure the model gives is a prediction from these estimates and the configuration's
// parameters. The paper's synthesised design points stand beside the model's in a report's
// comparison column only (tests/bench/energy_report.sh, docs/energy.md).
namespace arborist::vp::energy {

struct Table {
  // ---- technology ------------------------------------------------------------------------
  // Horowitz, "Computing's energy problem", ISSCC 2014 (45 nm): SRAM 64-bit read 10 pJ (8 KB),
  // 20 pJ (32 KB), 100 pJ (1 MB); fp32 add 0.9 pJ, fp32 mult 3.7 pJ, int32 add 0.1 pJ.
  // Scaled to 16 nm by 0.3 (45 -> 16 nm dynamic energy, order of Stillmaker & Baas, "Scaling
  // equations ... 180 nm to 7 nm", Integration 2017).
  double tech_energy_scale = 0.3;

  // ---- SRAM macros (per access; energy ~ width x sqrt(bank capacity), CACTI-like) --------
  // Read energy per bit at an 8 KiB bank: 10 pJ / 64 bits x tech_energy_scale.
  double sram_read_pj_per_bit_8k = 10.0 / 64 * 0.3;
  double sram_write_over_read = 1.2;  // write / read energy (bit-line full swing; estimate)
  double sram_ref_bank_kib = 8.0;     // the bank the per-bit figure is for
  double sram_min_bank_kib = 0.25;    // below it a macro's periphery dominates: no smaller energy
  // Area: 16 nm high-density bitcell 0.07 um^2 (TSMC 16FF, IEDM 2013), 8192 bits per KiB, at
  // 60 % array efficiency; plus a fixed periphery per macro (decoders, sense amps, I/O).
  double sram_um2_per_kib = 0.07 * 8192 / 0.6;
  double sram_um2_per_macro = 2500.0;  // estimate: a small 16 nm macro's periphery
  // Leakage: ~50 pW per bitcell at 16 nm (85 C, typical process; estimate) plus periphery.
  double sram_leak_uw_per_kib = 8192 * 50e-6;
  double sram_leak_uw_per_macro = 10.0;

  // ---- registers and FIFOs (flip-flop storage) -------------------------------------------
  // A flop with its mux ~ 6 NAND2-equivalents; 16 nm NAND2 ~ 0.2 um^2 at 70 % utilisation.
  double reg_um2_per_byte = 8 * 6 * 0.2 / 0.7;
  double reg_pj_per_byte_op = 0.02;  // one byte written and read (estimate)

  // ---- logic -------------------------------------------------------------------------------
  double logic_um2_per_kge = 1000 * 0.2 / 0.7;  // one kilo-gate-equivalent placed
  double logic_leak_uw_per_kge = 2.0;           // 16 nm logic leakage per kGE, 85 C (estimate)
  // Gate counts (kGE, estimates from each unit's datapath) and energy per operation (pJ,
  // Horowitz's figures x tech_energy_scale):
  double ttu_kge = 6;                               // top-tree unit: fp32 compare, node register, a 16-entry stack
  double ttu_pj_per_node = 1.5 * 0.3;               // one node: a compare, a stack push/pop
  double bu_kge_per_lane = 12;                      // bucket unit: one fp32 subtract-multiply-accumulate lane
  double bu_pj_per_lane = (0.9 + 3.7 + 0.9) * 0.3;  // one point, one lane: sub, mult, add
  double mc_kge = 8;                                // min-connect unit: fp32 add and compare, the best-parent register
  double mc_pj_per_entry = (0.9 + 0.9) * 0.3;
  double cd_kge = 20;                   // collision unit: traversal (deltas, t_max), sqrt/divide set-up
  double cd_pj_per_cell = 2.0 * 0.3;    // one cell step: compares, an add
  double cd_pj_per_check = 20.0 * 0.3;  // one check's set-up: sqrt, divide
  double tu_kge = 5;                    // tree unit's heap controller: compare, address logic
  double tu_pj_per_heap_op = 1.0 * 0.3;
  double qid_kge_per_lane = 2;  // query identifier lane: PropagatingPoints compare
  double qid_pj_per_entry = 0.5 * 0.3;
  double manager_kge = 15;  // Arborist Manager: the tree table, round selection
  double manager_pj_per_round = 5.0 * 0.3;
  double split_kge = 25;  // Split Detector: axis pipelines, bins' counters, the zero-run scanner
  double split_pj_per_update = 1.0 * 0.3;
  double split_pj_per_pass = 10.0 * 0.3;
  double arbiter_kge = 4;  // Commit Arbiter: the min-compare tree
  double arbiter_pj_per_claim = 0.5 * 0.3;
  double constructor_kge = 15;  // KD constructor: partition datapath, stream buffers
  double constructor_pj_per_op = 1.0 * 0.3;
  double dma_kge = 10;           // DMA engine, bus master
  double dma_pj_per_byte = 0.5;  // on-chip bus and engine per byte (RAM's own energy is outside)
  double control_kge = 10;       // control unit, registers, sampler, interrupt logic
  double control_pj_per_step = 1.0 * 0.3;
  double tag_pj_per_lookup = 0.5 * 0.3;  // a cache's or the neighbour cache's tag match

  // ---- the design point's activity ----------------------------------------------------------
  // A design point's power (parameters only, as synthesis reports it): every unit and SRAM port
  // busy this fraction of the cycles (a common default toggle assumption).
  double design_activity = 0.5;

};

inline constexpr Table kTable{};

}  // namespace arborist::vp::energy
