// libFuzzer target: RTRBench robot-arm maps (workloads/src/rtrbench.cpp).
#include "arborist/workloads/rtrbench.hpp"
#include "fuzz_support.hpp"

using namespace arborist;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string& path = fuzz::input_file().write(data, size);
  try {
    const GridMap m = load_rtrbench_arm_map(path);
    FUZZ_CHECK(m.width >= 1 && m.height >= 1 && m.width <= kMaxGridSide && m.height <= kMaxGridSide,
                "accepted an arm map of " + std::to_string(m.width) + " x " + std::to_string(m.height));
    FUZZ_CHECK(m.blocked.size() == size_t(m.width) * size_t(m.height), "grid size differs from the header");
    // Every cell is a "0" or "1" token with a separator: at most one cell per two bytes, plus one.
    FUZZ_CHECK(m.blocked.size() <= size / 2 + 1, "grid larger than the file");
  } catch (const InputError& e) {
    fuzz::check_refusal(e, path);
  }
  return 0;
}
