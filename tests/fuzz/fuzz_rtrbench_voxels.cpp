// libFuzzer target: RTRBench pp3d voxel text (workloads/src/rtrbench.cpp).
#include "arborist/workloads/rtrbench.hpp"
#include "fuzz_support.hpp"

using namespace arborist;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string& path = fuzz::input_file().write(data, size);
  try {
    const VoxelMap m = load_rtrbench_voxels(path);
    FUZZ_CHECK(m.nx >= 1 && m.ny >= 1 && m.nz >= 1 && m.nx <= kMaxGridSide && m.ny <= kMaxGridSide &&
                    m.nz <= kMaxGridSide,
                "accepted a voxel map of " + std::to_string(m.nx) + " x " + std::to_string(m.ny) + " x " +
                    std::to_string(m.nz));
    FUZZ_CHECK(m.blocked.size() == size_t(m.nx) * size_t(m.ny) * size_t(m.nz), "grid size differs from the header");
    FUZZ_CHECK(m.blocked.size() <= (size_t{1} << 28), "grid beyond the 2^28-voxel limit");
  } catch (const InputError& e) {
    fuzz::check_refusal(e, path);
  }
  return 0;
}
