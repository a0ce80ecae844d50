// Checks of the 3D and arm loaders against the real data and the facts recorded in its
// SOURCE.txt files. The data folder comes from the environment variable
// ARBORIST_WORKLOAD_DATA (e.g. /work/shared/workloads); without it every test is skipped.
// Expected registration in tests/CMakeLists.txt (only when the folder exists):
//   add_executable(real_data_3d_arm_test real_data_3d_arm_test.cpp)
//   target_link_libraries(real_data_3d_arm_test PRIVATE arborist_workloads arborist_warnings GTest::gtest_main)
//   gtest_discover_tests(real_data_3d_arm_test PROPERTIES ENVIRONMENT "ARBORIST_WORKLOAD_DATA=${ARBORIST_WORKLOAD_DATA}")
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "arborist/workloads/arm.hpp"
#include "arborist/workloads/error.hpp"
#include "arborist/workloads/octomap_loader.hpp"
#include "arborist/workloads/rng.hpp"
#include "arborist/workloads/rtrbench.hpp"
#include "arborist/workloads/sampling.hpp"
#include "arborist/workloads/voxel_map.hpp"
#include "arborist/workloads/workload.hpp"

namespace arborist {
namespace {

// The file's path, or "" (and the test is skipped) without the data.
std::string data_file(const std::string& rel) {
  const char* dir = std::getenv("ARBORIST_WORKLOAD_DATA");
  if (!dir || !*dir) return "";
  const std::string path = std::string(dir) + "/" + rel;
  return std::filesystem::exists(path) ? path : "";
}

// These tests are registered only where the build found the data, so a missing file fails.
#define REQUIRE_DATA(var, rel)                                              \
  const std::string var = data_file(rel);                                   \
  ASSERT_FALSE(var.empty()) << rel << " not found (set ARBORIST_WORKLOAD_DATA)"

TEST(RealData, FreiburgVoxelMap) {
  REQUIRE_DATA(path, "rtrbench_freiburg3d/freiburg.map");
  const VoxelMap m = load_rtrbench_voxels(path);
  EXPECT_EQ(m.nx, 100);
  EXPECT_EQ(m.ny, 51);
  EXPECT_EQ(m.nz, 11);
  EXPECT_EQ(m.origin[0], -50.0);
  EXPECT_EQ(m.origin[1], -20.0);
  EXPECT_EQ(m.origin[2], 0.0);
  EXPECT_EQ(m.size() - m.free_voxels(), 2067u);  // distinct voxels; the file has duplicates
  // The occupied voxels span x -48..49, y -19..28, z 0..7.
  long lo[3] = {1000, 1000, 1000}, hi[3] = {-1000, -1000, -1000};
  for (long k = 0; k < m.nz; ++k)
    for (long j = 0; j < m.ny; ++j)
      for (long i = 0; i < m.nx; ++i)
        if (m.blocked[m.index(i, j, k)]) {
          const long c[3] = {i - 50, j - 20, k};
          for (int d = 0; d < 3; ++d) lo[d] = std::min(lo[d], c[d]), hi[d] = std::max(hi[d], c[d]);
        }
  EXPECT_EQ(lo[0], -48);
  EXPECT_EQ(hi[0], 49);
  EXPECT_EQ(lo[1], -19);
  EXPECT_EQ(hi[1], 28);
  EXPECT_EQ(lo[2], 0);
  EXPECT_EQ(hi[2], 7);

  WorkloadOptions o;
  o.map_path = path;
  const Workload w = load_workload("3d-drone", o);
  EXPECT_EQ(w.start, (std::vector<double>{30.5, 1.5, 1.5}));  // harness {30,1,1}
  EXPECT_EQ(w.goal, (std::vector<double>{40.5, 5.5, 6.5}));   // harness {40,5,6}
  EXPECT_TRUE(w.validator->valid(w.start.data()));
  EXPECT_TRUE(w.validator->valid(w.goal.data()));
  EXPECT_DOUBLE_EQ(w.free_volume, 100.0 * 51 * 11 - 2067);
}

TEST(RealData, Geb079OctoMap) {
  REQUIRE_DATA(path, "octomap_geb079/geb079.bt");
  const VoxelMap m = load_octomap_bt(path);
  EXPECT_DOUBLE_EQ(m.res, 0.08);
  // Bounding box [-8.00, 30.96] x [-7.52, 7.44] x [-0.32, 2.80] m.
  const double lo[3] = {-8.00, -7.52, -0.32}, hi[3] = {30.96, 7.44, 2.80};
  const int n[3] = {m.nx, m.ny, m.nz};
  for (int d = 0; d < 3; ++d) {
    EXPECT_NEAR(m.origin[d], lo[d], 1e-9) << d;
    EXPECT_NEAR(m.origin[d] + n[d] * m.res, hi[d], 1e-9) << d;
  }
  EXPECT_EQ(m.nx, 487);
  EXPECT_EQ(m.ny, 187);
  EXPECT_EQ(m.nz, 39);
  // 143,729 occupied leaves, some coarser than one voxel: at least that many blocked voxels.
  const size_t blocked = m.size() - m.free_voxels();
  EXPECT_GE(blocked, 143729u);
  EXPECT_EQ(blocked, 185673u);  // measured with this loader (regression)

  WorkloadOptions o;
  o.map_path = path;
  const Workload w = load_workload("3d-drone", o);
  EXPECT_TRUE(w.validator->valid(w.start.data()));
  EXPECT_TRUE(w.validator->valid(w.goal.data()));
  // Near the two ends of the corridor along x.
  EXPECT_LT(w.start[0], 0.0);
  EXPECT_GT(w.goal[0], 25.0);
  // The workload's voxel edge is 0.08 rounded to float32 (the chip's MAP_RES format).
  const double res = static_cast<double>(0.08f);
  EXPECT_DOUBLE_EQ(w.free_volume, static_cast<double>(m.free_voxels()) * res * res * res);

  // The exact traversal is never contradicted by a fine discrete re-check here either.
  const auto& v = *w.validator;
  const Space& s = v.space();
  Rng rng(3);
  int valid = 0, invalid = 0;
  for (int t = 0; t < 3000; ++t) {
    double a[3], b[3];
    do {
      for (int d = 0; d < 3; ++d) a[d] = rng.uniform(s.lo[d], s.hi[d]);
    } while (!v.valid(a));
    for (int d = 0; d < 3; ++d) b[d] = a[d] + rng.uniform(-1.0, 1.0);
    if (!v.valid(b)) continue;
    if (v.edge_valid(a, b, EdgeMode{})) {
      ++valid;
      EXPECT_TRUE(v.edge_valid(a, b, EdgeMode{EdgeMode::Kind::Discrete, v.fine_resolution()}));
    } else {
      ++invalid;
    }
  }
  EXPECT_GT(valid, 100);
  EXPECT_GT(invalid, 10);
}

void check_arm_map(const std::string& map_rel, const std::string& cfg_rel, size_t occupied) {
  REQUIRE_DATA(map_path, map_rel);
  REQUIRE_DATA(cfg_path, cfg_rel);
  const GridMap m = load_rtrbench_arm_map(map_path);
  EXPECT_EQ(m.width, 50);
  EXPECT_EQ(m.height, 50);
  EXPECT_EQ(m.width * m.height - m.free_cells(), occupied);
  // Both maps' first row is "0 x15, 1 1 1, 0 x32": map[0][15..17] blocked.
  EXPECT_TRUE(m.is_blocked(0, 15));
  EXPECT_TRUE(m.is_blocked(0, 17));
  EXPECT_FALSE(m.is_blocked(0, 14));
  EXPECT_FALSE(m.is_blocked(15, 0));

  const ArmConfigs c = load_rtrbench_arm_cfgs(cfg_path);
  EXPECT_EQ(c.dof, 5);
  EXPECT_EQ(c.link_length, 10.0);
  ASSERT_EQ(c.starts.size(), 20u);
  ASSERT_EQ(c.goals.size(), 20u);
  const ArmValidator v(ArmModel(5, 10.0, m));
  for (size_t i = 0; i < 20; ++i) {
    EXPECT_TRUE(v.valid(c.starts[i].data())) << map_rel << " start " << i;
    EXPECT_TRUE(v.valid(c.goals[i].data())) << map_rel << " goal " << i;
    // Also after the float32 rounding the workloads apply.
    EXPECT_NO_THROW(checked_point(v, c.starts[i], "start"));
    EXPECT_NO_THROW(checked_point(v, c.goals[i], "goal"));
  }
}

TEST(RealData, MapC) { check_arm_map("rtrbench_arm/Map-C.txt", "rtrbench_arm/Map-C_cfgs.txt", 207); }
TEST(RealData, MapF) { check_arm_map("rtrbench_arm/Map-F.txt", "rtrbench_arm/Map-F_cfgs.txt", 75); }

TEST(RealData, MapCWorkloads) {
  REQUIRE_DATA(path, "rtrbench_arm/Map-C.txt");
  WorkloadOptions o;
  o.map_path = path;
  const ArmConfigs c = load_rtrbench_arm_cfgs(data_file("rtrbench_arm/Map-C_cfgs.txt"));
  for (int k : {0, 19}) {
    o.scenario = k;
    const Workload w = load_workload("5d-arm", o);
    ASSERT_EQ(w.start.size(), 5u);
    for (int d = 0; d < 5; ++d) {
      EXPECT_EQ(w.start[d], to_float_grid(c.starts[k][d]));
      EXPECT_EQ(w.goal[d], to_float_grid(c.goals[k][d]));
    }
    // Uniform samples collision-free: 6.3% per SOURCE.txt's port, 6.5% with 2M samples here.
    const double frac = w.free_volume / w.validator->space().volume();
    EXPECT_GT(frac, 0.060);
    EXPECT_LT(frac, 0.070);
  }
  o.scenario = 20;
  EXPECT_THROW(load_workload("5d-arm", o), InputError);
  o.scenario = -1;
  const Workload w7 = load_workload("7d-arm", o);
  EXPECT_TRUE(w7.validator->valid(w7.start.data()));
  EXPECT_TRUE(w7.validator->valid(w7.goal.data()));
  const double frac7 = w7.free_volume / w7.validator->space().volume();
  EXPECT_GT(frac7, 0.030);  // 3.4% per SOURCE.txt
  EXPECT_LT(frac7, 0.038);
}

}  // namespace
}  // namespace arborist
