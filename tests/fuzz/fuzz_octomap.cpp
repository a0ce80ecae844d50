// libFuzzer target: OctoMap .bt files (workloads/src/octomap_loader.cpp): the structure pre-check
// must refuse whatever liboctomap cannot read, so nothing reaches the library that makes it
// crash, hang or read out of bounds.
#include "arborist/workloads/octomap_loader.hpp"
#include "fuzz_support.hpp"

using namespace arborist;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string& path = fuzz::input_file().write(data, size);
  try {
    const VoxelMap m = load_octomap_bt(path);
    FUZZ_CHECK(m.nx >= 1 && m.ny >= 1 && m.nz >= 1 && m.res > 0.0, "an empty or unscaled map accepted");
    FUZZ_CHECK(m.blocked.size() == size_t(m.nx) * size_t(m.ny) * size_t(m.nz), "grid size differs from its sides");
  } catch (const InputError& e) {
    fuzz::check_refusal(e, path);
  }
  return 0;
}
