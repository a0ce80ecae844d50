// libFuzzer target: Moving AI .map files (workloads/src/movingai.cpp).
#include "arborist/workloads/movingai.hpp"
#include "fuzz_support.hpp"

using namespace arborist;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string& path = fuzz::input_file().write(data, size);
  try {
    const GridMap m = load_movingai_map(path);
    // Accepted: a header within the limits and a grid of exactly width x height cells (the
    // rows were in the file, so the grid is no larger than the input).
    FUZZ_CHECK(m.width >= 1 && m.width <= kMaxGridSide && m.height >= 1 && m.height <= kMaxGridSide,
                "accepted map of " + std::to_string(m.width) + " x " + std::to_string(m.height));
    FUZZ_CHECK(m.blocked.size() == size_t(m.width) * size_t(m.height), "grid size differs from the header");
    FUZZ_CHECK(m.blocked.size() <= size, "grid larger than the file");
    for (uint8_t b : m.blocked) FUZZ_CHECK(b <= 1, "cell neither free nor blocked");
  } catch (const InputError& e) {
    fuzz::check_refusal(e, path);
  }
  return 0;
}
