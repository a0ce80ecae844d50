// libFuzzer target: RTRBench robot-arm start/goal configurations (workloads/src/rtrbench.cpp).
#include <cmath>

#include "arborist/workloads/rtrbench.hpp"
#include "fuzz_support.hpp"

using namespace arborist;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string& path = fuzz::input_file().write(data, size);
  try {
    const ArmConfigs c = load_rtrbench_arm_cfgs(path);
    FUZZ_CHECK(c.dof >= 1 && c.dof <= 64, "DOF " + std::to_string(c.dof) + " accepted");
    FUZZ_CHECK(c.link_length > 0.0 && std::isfinite(c.link_length), "bad link length accepted");
    FUZZ_CHECK(!c.starts.empty() && c.starts.size() == c.goals.size(), "START and GOAL counts differ");
    FUZZ_CHECK(c.start_lines.size() == c.starts.size() && c.goal_lines.size() == c.goals.size(), "line lists differ");
    for (const auto* rows : {&c.starts, &c.goals})
      for (const auto& q : *rows) {
        FUZZ_CHECK(q.size() == size_t(c.dof), "a configuration without DOF angles");
        for (double a : q) FUZZ_CHECK(a >= 0.0 && a < 2.0 * M_PI, "an angle outside [0, 2pi)");
      }
  } catch (const InputError& e) {
    fuzz::check_refusal(e, path);
  }
  return 0;
}
