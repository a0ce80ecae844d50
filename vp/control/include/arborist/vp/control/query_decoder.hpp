#pragma once
// The query decoder: the configuration registers as START samples them, turned into a checked
// QueryConfig, or the error code, the register it names and a message. A plain function of the
// register values and the instance's limits (no SystemC), so it is unit-tested on its own.
#include <cstdint>
#include <functional>
#include <string>

#include "arborist/regmap/arborist_regs.hpp"
#include "arborist/vp/control/query_config.hpp"

namespace arborist::vp {

struct DecoderLimits {
  uint64_t ram_base = 0x80000000u, ram_size = 0;  // the system-RAM window DMA addresses must lie in
  uint64_t point_mem_bytes = 0, state_mem_bytes = 0, map_mem_bytes = 0;
  uint32_t max_trees = 1;       // Tree Units instantiated (CAPS.MAX_TREES)
  uint32_t max_lookahead = 0;   // CAPS.MAX_LOOKAHEAD
  uint32_t lookahead_variants_mask = 0;  // the variants the Look-ahead Planning Engine runs (bit per Variant)
  uint32_t max_hist_bins = 1024;  // the Split Detector's bins per axis
  uint32_t variants_mask = 1u << 0;  // the variants this control layer runs (bit per Variant)
  uint32_t kd_bucket_size = 32;      // the KD-tree's leaf bucket size (the host-build buffer's size)
  uint32_t kd_ttus = 64;             // Top-Tree Units (HQD_CTRL.SETS must divide them)
  uint32_t hqd_sets = 0;             // the query distributor's default sets; 0: none (HQD_CTRL.SETS must be 0)
};

struct DecodeResult {
  QueryConfig q;
  regmap::ErrorCode code = regmap::ErrorCode::NONE;
  int reg_offset = -1;  // the register the error names, -1: none
  std::string message;  // what was wrong, naming the register (empty when NONE)
  bool ok() const { return code == regmap::ErrorCode::NONE; }
};

using RegisterRead = std::function<uint32_t(regmap::Reg)>;

// Checks in the order the register map lists the errors; the first failing check is reported.
DecodeResult decode_query(const RegisterRead& reg, const DecoderLimits& limits);

// The register's name in the register map ("?" when the offset names none).
std::string register_name(regmap::Reg r);

}  // namespace arborist::vp
