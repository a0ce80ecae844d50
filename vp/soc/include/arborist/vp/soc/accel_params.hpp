#pragma once
// The accelerator's parameters (accel.*) and the presets that name the paper's
// configurations. Defaults are the paper's ASIC configuration (Evaluation Setup).
#include <string>
#include <utility>
#include <vector>

#include "arborist/vp/accel/arborist_accel.hpp"
#include "arborist/vp/common/params.hpp"

namespace arborist::vp {

void declare_accel_params(ParamSet& p);
ArboristAccel::Config accel_config(const ParamSet& p, uint64_t ram_base, uint64_t ram_size);

struct Preset {
  std::string name, description;
  std::vector<std::pair<std::string, std::string>> settings;
};
const std::vector<Preset>& presets();
// Applies a preset's settings (throws InputError naming it when unknown).
void apply_preset(ParamSet& p, const std::string& name);

}  // namespace arborist::vp
