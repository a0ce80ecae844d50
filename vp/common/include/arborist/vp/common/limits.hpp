#pragma once
// Architectural limits every block shares.
#include "arborist/regmap/arborist_regs.hpp"

namespace arborist::vp {

// State dimensions the datapath holds (DIMS of the register map: ARBORIST_MIN_DIMS..this).
constexpr int kMaxDims = static_cast<int>(regmap::ARBORIST_MAX_DIMS);

}  // namespace arborist::vp
