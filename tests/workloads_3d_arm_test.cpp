// Tests of the 3D (voxel) and arm workloads that need no real data.
// Expected registration in tests/CMakeLists.txt:
//   add_executable(workloads_3d_arm_test workloads_3d_arm_test.cpp)
//   target_link_libraries(workloads_3d_arm_test PRIVATE arborist_workloads arborist_warnings GTest::gtest_main)
//   gtest_discover_tests(workloads_3d_arm_test)
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <deque>
#include <fstream>
#include <string>
#include <vector>

#include "arborist/workloads/arm.hpp"
#include "arborist/workloads/error.hpp"
#include "arborist/workloads/generators.hpp"
#include "arborist/workloads/octomap_loader.hpp"
#include "arborist/workloads/rng.hpp"
#include "arborist/workloads/rtrbench.hpp"
#include "arborist/workloads/sampling.hpp"
#include "arborist/workloads/voxel_map.hpp"
#include "arborist/workloads/workload.hpp"

namespace arborist {
namespace {

const double kTwoPi = 2.0 * M_PI;

std::string temp_file(const std::string& name, const std::string& content) {
  const std::string path = ::testing::TempDir() + "arborist_3d_arm_" + name;
  std::ofstream out(path, std::ios::binary);
  out << content;
  return path;
}

// ---------------------------------------------------------------- voxels

EdgeMode traversal() { return EdgeMode{}; }
EdgeMode fine(const StateValidator& v) { return EdgeMode{EdgeMode::Kind::Discrete, v.fine_resolution()}; }

// Random segments between valid points: an exact traversal that says "free" must never be
// contradicted by a fine discrete re-check, and both outcomes must actually occur.
void check_traversal_against_fine(const VoxelValidator& v, uint64_t seed, double max_len, int min_each) {
  const Space& s = v.space();
  Rng rng(seed);
  int valid = 0, invalid = 0, invalid_seen_by_fine = 0;
  for (int t = 0; t < 12000; ++t) {
    double a[3], b[3];
    do {
      for (int d = 0; d < 3; ++d) a[d] = rng.uniform(s.lo[d], s.hi[d]);
    } while (!v.valid(a));
    const double len = rng.uniform(0.0, max_len);
    const double th = rng.uniform(0.0, kTwoPi), ph = std::acos(rng.uniform(-1.0, 1.0));
    b[0] = a[0] + len * std::sin(ph) * std::cos(th);
    b[1] = a[1] + len * std::sin(ph) * std::sin(th);
    b[2] = a[2] + len * std::cos(ph);
    if (!v.valid(b)) continue;
    const bool exact = v.edge_valid(a, b, traversal());
    const bool sampled = v.edge_valid(a, b, fine(v));
    if (exact) {
      ++valid;
      ASSERT_TRUE(sampled) << "traversal valid but fine discrete invalid: " << a[0] << "," << a[1] << "," << a[2]
                           << " -> " << b[0] << "," << b[1] << "," << b[2];
    } else {
      ++invalid;
      invalid_seen_by_fine += sampled ? 0 : 1;
    }
  }
  EXPECT_GE(valid, min_each);
  EXPECT_GE(invalid, min_each);
  // The fine check misses only segments that clip a blocked voxel for less than its step.
  EXPECT_GE(invalid_seen_by_fine, invalid * 8 / 10);
}

TEST(VoxelValidator, TraversalAgreesWithFineDiscreteOnGeneratedScene) {
  const VoxelValidator v(generate_voxel_scene(100, 51, 11, 1));
  check_traversal_against_fine(v, 11, 15.0, 300);
}

TEST(VoxelValidator, TraversalAgreesWithFineDiscreteWithMetricOriginAndResolution) {
  // A geb079-like grid: res 0.08, origin away from zero, random blocked voxels.
  VoxelMap m(60, 40, 20, {{-8.0, -7.52, -0.32}}, 0.08);
  Rng rng(5);
  for (auto& b : m.blocked) b = rng.below(10) == 0 ? 1 : 0;
  const VoxelValidator v(m);
  check_traversal_against_fine(v, 12, 0.6, 300);
}

TEST(VoxelValidator, ConstructedSegmentsBothWays) {
  VoxelMap m(10, 10, 10);
  m.set(5, 5, 5, true);
  const VoxelValidator v(m);
  // Straight through the blocked voxel: invalid both ways.
  const double a[3] = {0.5, 5.5, 5.5}, b[3] = {9.5, 5.5, 5.5};
  EXPECT_FALSE(v.edge_valid(a, b, traversal()));
  EXPECT_FALSE(v.edge_valid(a, b, fine(v)));
  // One voxel beside it: valid both ways.
  const double c[3] = {0.5, 6.5, 5.5}, d[3] = {9.5, 6.5, 5.5};
  EXPECT_TRUE(v.edge_valid(c, d, traversal()));
  EXPECT_TRUE(v.edge_valid(c, d, fine(v)));
  // Along the main diagonal, through voxel (5,5,5) from corner to corner.
  const double e[3] = {4.0, 4.0, 4.0}, f[3] = {7.0, 7.0, 7.0};
  EXPECT_FALSE(v.edge_valid(e, f, traversal()));
  // Grazing the blocked voxel: y = 5.01 is just inside it.
  const double g[3] = {0.5, 5.01, 5.5}, h[3] = {9.5, 5.01, 5.5};
  EXPECT_FALSE(v.edge_valid(g, h, traversal()));
}

TEST(VoxelValidator, StateValidity) {
  VoxelMap m(4, 3, 2, {{-1.0, 2.0, 0.5}}, 0.5);
  m.set(1, 2, 1, true);
  const VoxelValidator v(m);
  EXPECT_EQ(v.space().hi[0], 1.0);
  EXPECT_EQ(v.space().hi[1], 3.5);
  EXPECT_EQ(v.space().hi[2], 1.5);
  const double inside_free[3] = {-0.9, 2.1, 0.6};
  const double blocked[3] = {-0.25, 3.25, 1.25};  // voxel (1, 2, 1)
  const double on_hi[3] = {1.0, 2.1, 0.6};        // hi is exclusive
  const double below_lo[3] = {-1.0001, 2.1, 0.6};
  EXPECT_TRUE(v.valid(inside_free));
  EXPECT_FALSE(v.valid(blocked));
  EXPECT_FALSE(v.valid(on_hi));
  EXPECT_FALSE(v.valid(below_lo));
  EXPECT_DOUBLE_EQ(v.fine_resolution(), 0.025);
  EXPECT_EQ(m.free_voxels(), 23u);
}

// ---------------------------------------------------------------- loaders

TEST(RtrbenchVoxels, LoadsAndCountsDistinctVoxels) {
  const std::string path = temp_file("ok.map", "X -2 3\nY 0 1\nZ 5 7\n-2 0 5\n3 1 7\n3 1 7\r\n0 0 6\n\n");
  const VoxelMap m = load_rtrbench_voxels(path);
  EXPECT_EQ(m.nx, 6);
  EXPECT_EQ(m.ny, 2);
  EXPECT_EQ(m.nz, 3);
  EXPECT_EQ(m.origin[0], -2.0);
  EXPECT_EQ(m.origin[2], 5.0);
  EXPECT_EQ(m.res, 1.0);
  EXPECT_EQ(m.size() - m.free_voxels(), 3u);  // the duplicate counts once
  EXPECT_TRUE(m.is_blocked(0, 0, 0));
  EXPECT_TRUE(m.is_blocked(5, 1, 2));
  EXPECT_TRUE(m.is_blocked(2, 0, 1));
  // RTRBench coordinates are metric coordinates: voxel (3, 1, 7) holds the point (3.5, 1.5, 7.5).
  const VoxelValidator v(m);
  const double p[3] = {3.5, 1.5, 7.5}, q[3] = {3.5, 0.5, 7.5};
  EXPECT_FALSE(v.valid(p));
  EXPECT_TRUE(v.valid(q));
}

TEST(RtrbenchVoxels, RejectsBadFiles) {
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"empty", ""},
      {"no_z", "X 0 9\nY 0 9\n"},
      {"bad_axis", "X 0 9\nQ 0 9\nZ 0 9\n"},
      {"not_int", "X 0 9\nY 0 nine\nZ 0 9\n"},
      {"reversed", "X 0 9\nY 5 1\nZ 0 9\n"},
      {"huge", "X 0 60000\nY 0 60000\nZ 0 60000\n"},
      {"truncated_line", "X 0 9\nY 0 9\nZ 0 9\n1 2 3\n4 5"},
      {"junk", "X 0 9\nY 0 9\nZ 0 9\n1 2 3x\n"},
      {"four", "X 0 9\nY 0 9\nZ 0 9\n1 2 3 4\n"},
      {"out_of_range", "X 0 9\nY 0 9\nZ 0 9\n1 2 10\n"},
      {"negative", "X 0 9\nY 0 9\nZ 0 9\n-1 2 3\n"},
      // Bounds whose difference overflows a long (found by tests/fuzz/fuzz_rtrbench_voxels).
      {"far_bounds", "X -9223372036854775808 9223372036854775807\nY 0 1\nZ 0 1\n0 0 0\n"},
      {"far_bounds_2", "X -9223372036854775807 9223372036854775807\nY 0 1\nZ 0 1\n"},
  };
  for (const auto& [name, content] : bad) {
    const std::string path = temp_file("bad_" + name + ".map", content);
    try {
      load_rtrbench_voxels(path);
      ADD_FAILURE() << name << ": accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << name << ": " << e.what();
    }
  }
  EXPECT_THROW(load_rtrbench_voxels(::testing::TempDir() + "no_such_file.map"), InputError);
}

TEST(RtrbenchArmMap, StoresMapXYWithXTheFileRow) {
  // 3 rows (mapX = 3) of 4 values (mapY = 4), CRLF and trailing spaces as in Map-C.txt.
  const std::string path = temp_file("arm_ok.txt", "3\r\n4\r\n0 1 0 0 \r\n0 0 0 0 \r\n1 0 0 1 \r\n");
  const GridMap m = load_rtrbench_arm_map(path);
  EXPECT_EQ(m.width, 3);
  EXPECT_EQ(m.height, 4);
  EXPECT_TRUE(m.is_blocked(0, 1));   // row 0, column 1
  EXPECT_FALSE(m.is_blocked(1, 0));
  EXPECT_TRUE(m.is_blocked(2, 0));
  EXPECT_TRUE(m.is_blocked(2, 3));
  EXPECT_EQ(m.free_cells(), 9u);
}

TEST(RtrbenchArmMap, RejectsBadFiles) {
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"empty", ""},
      {"no_y", "3\n"},
      {"bad_x", "three\n4\n"},
      {"zero", "0\n4\n"},
      {"truncated", "3\n4\n0 0 0 0\n0 0 0 0\n"},
      {"short_row", "3\n4\n0 0 0 0\n0 0 0\n0 0 0 0\n"},
      {"long_row", "3\n4\n0 0 0 0\n0 0 0 0 0\n0 0 0 0\n"},
      {"bad_value", "3\n4\n0 0 0 0\n0 2 0 0\n0 0 0 0\n"},
      {"extra", "3\n4\n0 0 0 0\n0 0 0 0\n0 0 0 0\n0 0 0 0\n"},
  };
  for (const auto& [name, content] : bad) {
    const std::string path = temp_file("arm_bad_" + name + ".txt", content);
    try {
      load_rtrbench_arm_map(path);
      ADD_FAILURE() << name << ": accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << name << ": " << e.what();
    }
  }
}

const char* kCfgs = "DOF = 2\nLINK_LENGTH = 10\nNUM_TESTS = 2\n\nSTART:\n1.5 0.25\n0.5 6.28\n\nGOAL:\n1.0 2.0\n3.0 0\n";

TEST(RtrbenchArmCfgs, Parses) {
  const ArmConfigs c = load_rtrbench_arm_cfgs(temp_file("cfgs_ok.txt", kCfgs));
  EXPECT_EQ(c.dof, 2);
  EXPECT_EQ(c.link_length, 10.0);
  ASSERT_EQ(c.starts.size(), 2u);
  ASSERT_EQ(c.goals.size(), 2u);
  EXPECT_EQ(c.starts[1], (std::vector<double>{0.5, 6.28}));
  EXPECT_EQ(c.goals[0], (std::vector<double>{1.0, 2.0}));
}

TEST(RtrbenchArmCfgs, RejectsBadFiles) {
  const std::string head = "DOF = 2\nLINK_LENGTH = 10\nNUM_TESTS = 2\n";
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"empty", ""},
      {"no_start", head},
      {"no_dof", "LINK_LENGTH = 10\nNUM_TESTS = 2\nSTART:\n1 1\n1 1\nGOAL:\n1 1\n1 1\n"},
      {"bad_key", head + "COLOR = 3\nSTART:\n"},
      {"bad_line", "DOF 2\n"},
      {"truncated_start", head + "START:\n1 1\n"},
      {"no_goal", head + "START:\n1 1\n1 1\n"},
      {"truncated_goal", head + "START:\n1 1\n1 1\nGOAL:\n1 1\n"},
      {"wrong_count", head + "START:\n1 1 1\n1 1\nGOAL:\n1 1\n1 1\n"},
      {"not_number", head + "START:\n1 x\n1 1\nGOAL:\n1 1\n1 1\n"},
      {"out_of_range", head + "START:\n1 6.3\n1 1\nGOAL:\n1 1\n1 1\n"},
      {"negative", head + "START:\n1 1\n1 1\nGOAL:\n-0.1 1\n1 1\n"},
      {"extra", head + "START:\n1 1\n1 1\nGOAL:\n1 1\n1 1\n1 1\n"},
  };
  for (const auto& [name, content] : bad) {
    const std::string path = temp_file("cfgs_bad_" + name + ".txt", content);
    try {
      load_rtrbench_arm_cfgs(path);
      ADD_FAILURE() << name << ": accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << name << ": " << e.what();
    }
  }
}

// A hand-made OctoMap binary tree: a chain of inner nodes from the root (its child 7) down
// through child 0 at every level to depth 15. The depth-14 node also has an occupied leaf
// as child 1 (a coarse leaf: 2x2x2 finest voxels); the depth-15 node has 8 finest leaves,
// child 0 occupied, the others free. Keys 32768.. are coordinates 0.. so the known box is
// 4 x 2 x 2 voxels at the origin.
std::string tiny_bt(double res, int chain_extra = 0, const std::string& id = "OcTree", long size_delta = 0,
                    size_t cut = 0) {
  std::string data;
  auto node = [&](unsigned char lo, unsigned char hi) {
    data.push_back(static_cast<char>(lo));
    data.push_back(static_cast<char>(hi));
  };
  long nodes = 1;
  node(0x00, 0xC0);  // root: child 7 inner
  for (int depth = 1; depth <= 13 + chain_extra; ++depth, ++nodes) node(0x03, 0x00);  // child 0 inner
  node(0x0B, 0x00);  // depth 14: child 0 inner, child 1 occupied leaf
  nodes += 1 + 2;
  node(0x56, 0x55);  // depth 15: child 0 occupied, 1..7 free
  nodes += 8;
  data.resize(data.size() - cut);
  char header[200];
  std::snprintf(header, sizeof header, "# Octomap OcTree binary file\n# comment\nid %s\nsize %ld\nres %g\ndata\n", id.c_str(),
                nodes + size_delta, res);
  return header + data;
}

TEST(OctomapLoader, LoadsTinyTreeAndExpandsCoarseLeaves) {
  const VoxelMap m = load_octomap_bt(temp_file("tiny.bt", tiny_bt(0.25)));
  EXPECT_EQ(m.nx, 4);
  EXPECT_EQ(m.ny, 2);
  EXPECT_EQ(m.nz, 2);
  EXPECT_DOUBLE_EQ(m.res, 0.25);
  EXPECT_DOUBLE_EQ(m.origin[0], 0.0);
  EXPECT_DOUBLE_EQ(m.origin[1], 0.0);
  EXPECT_DOUBLE_EQ(m.origin[2], 0.0);
  EXPECT_EQ(m.size() - m.free_voxels(), 9u);
  EXPECT_TRUE(m.is_blocked(0, 0, 0));
  EXPECT_FALSE(m.is_blocked(1, 0, 0));
  EXPECT_FALSE(m.is_blocked(1, 1, 1));
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 2; ++j)
      for (int i = 2; i < 4; ++i) EXPECT_TRUE(m.is_blocked(i, j, k));
}

TEST(OctomapLoader, RejectsBadFiles) {
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"empty", ""},
      {"not_octomap", "hello\n"},
      {"no_data", "# Octomap OcTree binary file\nid OcTree\nsize 3\nres 0.1\n"},
      {"no_res", "# Octomap OcTree binary file\nid OcTree\nsize 3\ndata\n"},
      {"bad_res", "# Octomap OcTree binary file\nid OcTree\nsize 3\nres -1\ndata\n"},
      {"color", tiny_bt(0.1, 0, "ColorOcTree")},
      {"truncated_1", tiny_bt(0.1, 0, "OcTree", 0, 1)},
      {"truncated_10", tiny_bt(0.1, 0, "OcTree", 0, 10)},
      {"size_mismatch", tiny_bt(0.1, 0, "OcTree", 5)},
      {"too_deep", tiny_bt(0.1, 1)},
      // The file ends right after 'data' (found by tests/fuzz/fuzz_octomap).
      {"data_at_eof", "# Octomap OcTree binary file\nid OcTree\nsize 3\nres 0.1\ndata"},
  };
  for (const auto& [name, content] : bad) {
    const std::string path = temp_file("bad_" + name + ".bt", content);
    try {
      load_octomap_bt(path);
      ADD_FAILURE() << name << ": accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << name << ": " << e.what();
    }
  }
}

TEST(VoxelWorkload, RejectsUnknownExtension) {
  WorkloadOptions o;
  o.map_path = temp_file("scene.xyz", "X 0 1\nY 0 1\nZ 0 1\n");
  EXPECT_THROW(load_workload("3d-drone", o), InputError);
}

TEST(VoxelWorkload, TinyOctomapGetsValidStartGoal) {
  WorkloadOptions o;
  o.map_path = temp_file("tiny_wl.bt", tiny_bt(0.25));
  const Workload w = load_workload("3d-drone", o);
  EXPECT_TRUE(w.validator->valid(w.start.data()));
  EXPECT_TRUE(w.validator->valid(w.goal.data()));
  EXPECT_DOUBLE_EQ(w.free_volume, 7 * 0.25 * 0.25 * 0.25);
}

// ---------------------------------------------------------------- arm

GridMap empty_map(int size = 50) { return GridMap(size, size); }

TEST(ArmModel, ForwardKinematicsOfKnownAngles) {
  const ArmModel arm(5, 10.0, empty_map());
  EXPECT_EQ(arm.base, Eigen::Vector2d(25.0, 0.0));
  const double zeros[5] = {0, 0, 0, 0, 0};
  const Eigen::Matrix2Xd p = arm.forward_kinematics(zeros);
  ASSERT_EQ(p.cols(), 6);
  for (int i = 0; i <= 5; ++i) {
    EXPECT_DOUBLE_EQ(p(0, i), 25.0 + 10.0 * i);
    EXPECT_DOUBLE_EQ(p(1, i), 0.0);
  }
  // Absolute angles: up, left, down, right, up again.
  const double square[5] = {M_PI / 2, M_PI, 3 * M_PI / 2, 0.0, M_PI / 2};
  const Eigen::Matrix2Xd s = arm.forward_kinematics(square);
  const double ex[6] = {25, 25, 15, 15, 25, 25}, ey[6] = {0, 10, 10, 0, 0, 10};
  for (int i = 0; i <= 5; ++i) {
    EXPECT_NEAR(s(0, i), ex[i], 1e-12) << i;
    EXPECT_NEAR(s(1, i), ey[i], 1e-12) << i;
  }
}

TEST(ArmValidator, LinkCrossingAnObstacleIsInvalid) {
  const double up[3] = {M_PI / 2, M_PI / 2, M_PI / 2};  // (25,0) -> (25,30)
  GridMap m = empty_map();
  EXPECT_TRUE(ArmValidator(ArmModel(3, 10.0, m)).valid(up));
  m.set(25, 15, true);  // on the second link
  EXPECT_FALSE(ArmValidator(ArmModel(3, 10.0, m)).valid(up));
  m.set(25, 15, false);
  m.set(26, 15, true);  // beside it
  EXPECT_TRUE(ArmValidator(ArmModel(3, 10.0, m)).valid(up));
  // 45 degrees: the Bresenham line of cells (25,0) .. (32,7) is the diagonal.
  const double diag[1] = {M_PI / 4};
  GridMap d = empty_map();
  d.set(28, 4, true);
  EXPECT_TRUE(ArmValidator(ArmModel(1, 10.0, d)).valid(diag));
  d.set(28, 3, true);
  EXPECT_FALSE(ArmValidator(ArmModel(1, 10.0, d)).valid(diag));
  // Leaving the map is invalid: 3 links along +x end at x = 55; any angle in (pi, 2pi)
  // for the first link goes below y = 0.
  const double right[3] = {0, 0, 0}, down[1] = {4.0};
  EXPECT_FALSE(ArmValidator(ArmModel(3, 10.0, empty_map())).valid(right));
  EXPECT_FALSE(ArmValidator(ArmModel(1, 10.0, empty_map())).valid(down));
  // Outside [0, 2pi) is not a configuration.
  const double big[1] = {kTwoPi + M_PI / 2};
  EXPECT_FALSE(ArmValidator(ArmModel(1, 10.0, empty_map())).valid(big));
}

TEST(Bresenham, EndpointsIncludedAndTieRule) {
  std::vector<std::array<long, 2>> cells;
  auto collect = [&](long x, long y) {
    cells.push_back({x, y});
    return true;
  };
  for_each_bresenham_cell(0, 0, 4, 1, collect);
  // Half-way ties (k = 2: 0.5) round away from the start when x runs forward...
  EXPECT_EQ(cells, (std::vector<std::array<long, 2>>{{0, 0}, {1, 0}, {2, 1}, {3, 1}, {4, 1}}));
  cells.clear();
  for_each_bresenham_cell(4, 1, 0, 0, collect);
  // ... and towards it when it runs backward (RTRBench's rule).
  EXPECT_EQ(cells, (std::vector<std::array<long, 2>>{{4, 1}, {3, 1}, {2, 1}, {1, 0}, {0, 0}}));
  cells.clear();
  for_each_bresenham_cell(3, 3, 3, 3, collect);
  EXPECT_EQ(cells.size(), 1u);
  cells.clear();
  for_each_bresenham_cell(2, 5, 1, 1, collect);  // y-major, going down
  ASSERT_EQ(cells.size(), 5u);
  EXPECT_EQ(cells.front(), (std::array<long, 2>{2, 5}));
  EXPECT_EQ(cells.back(), (std::array<long, 2>{1, 1}));
  for (size_t i = 1; i < cells.size(); ++i) EXPECT_EQ(cells[i][1], cells[i - 1][1] - 1);
}

// Exposes the protected interpolation for the test.
struct OpenArmValidator : ArmValidator {
  using ArmValidator::ArmValidator;
  using StateValidator::interpolate;
};

TEST(ArmValidator, InterpolationGoesTheShorterWayRound) {
  const OpenArmValidator v(ArmModel(2, 10.0, empty_map()));
  const double a[2] = {M_PI / 2, 6.2}, b[2] = {M_PI / 2, 0.1};
  double q[2];
  v.interpolate(a, b, 0.5, q);
  EXPECT_NEAR(q[1], std::fmod(6.2 + (0.1 + kTwoPi - 6.2) / 2, kTwoPi), 1e-12);
  EXPECT_LT(q[1], 0.1);  // just past 0, not near pi
  v.interpolate(b, a, 0.25, q);
  EXPECT_NEAR(q[1], 0.1 - 0.25 * (0.1 + kTwoPi - 6.2), 1e-12);
  for (double t = 0.0; t <= 1.0; t += 0.125) {
    v.interpolate(a, b, t, q);
    EXPECT_TRUE(q[1] >= 0.0 && q[1] < kTwoPi);
    EXPECT_TRUE(q[1] >= 6.2 - 1e-12 || q[1] <= 0.1 + 1e-12) << t << " " << q[1];
  }
  // The long way round would swing the second link left through a wall: the edge is valid
  // only because it goes the short way.
  GridMap m = empty_map();
  for (int x = 14; x < 24; ++x) m.set(x, 10, true);
  const ArmValidator w(ArmModel(2, 10.0, m));
  ASSERT_TRUE(w.valid(a));
  ASSERT_TRUE(w.valid(b));
  EXPECT_TRUE(w.edge_valid(a, b, EdgeMode{}));
  EXPECT_TRUE(w.edge_valid(b, a, EdgeMode{}));
  const double left[2] = {M_PI / 2, M_PI};
  EXPECT_FALSE(w.valid(left));
}

TEST(ArmValidator, JointStepRule) {
  // The second link from (25,10) sweeps from angle 0.2 to 1.4; a cell at angle ~0.8 blocks it.
  GridMap m = empty_map();
  m.set(28, 13, true);
  const double a[2] = {M_PI / 2, 0.2}, b[2] = {M_PI / 2, 1.4}, mid[2] = {M_PI / 2, 0.8};
  const ArmValidator v(ArmModel(2, 10.0, m), M_PI / 20);  // n = ceil(1.2 / 0.157) = 8
  ASSERT_TRUE(v.valid(a));
  ASSERT_TRUE(v.valid(b));
  ASSERT_FALSE(v.valid(mid));
  EXPECT_DOUBLE_EQ(v.joint_step(), M_PI / 20);
  EXPECT_DOUBLE_EQ(ArmValidator(ArmModel(2, 10.0, m)).joint_step(), M_PI / 180) << "the default: one degree";
  EXPECT_FALSE(v.edge_valid(a, b, EdgeMode{}));
  EXPECT_FALSE(v.edge_valid(a, b, EdgeMode{EdgeMode::Kind::Discrete, v.fine_resolution()}));
  // A step longer than the move checks no interior configuration at all (n = 1)...
  const ArmValidator coarse(ArmModel(2, 10.0, m), 1.3);
  EXPECT_TRUE(coarse.edge_valid(a, b, EdgeMode{}));
  // ...and a Traversal mode with a positive resolution overrides the constructor's step.
  EXPECT_FALSE(coarse.edge_valid(a, b, EdgeMode{EdgeMode::Kind::Traversal, M_PI / 20}));
  EXPECT_TRUE(v.edge_valid(a, b, EdgeMode{EdgeMode::Kind::Traversal, 1.3}));
  EXPECT_DOUBLE_EQ(v.fine_resolution(), 0.01);
}

// ---------------------------------------------------------------- generators and workloads

TEST(Generators, VoxelSceneIsDeterministic) {
  const VoxelMap a = generate_voxel_scene(100, 51, 11, 1), b = generate_voxel_scene(100, 51, 11, 1);
  const VoxelMap c = generate_voxel_scene(100, 51, 11, 2);
  EXPECT_EQ(a.blocked, b.blocked);
  EXPECT_NE(a.blocked, c.blocked);
  const double blocked = static_cast<double>(a.size() - a.free_voxels()) / a.size();
  EXPECT_GT(blocked, 0.05);
  EXPECT_LT(blocked, 0.40);
  // The top layer and the outer ring are free.
  for (int j = 0; j < a.ny; ++j)
    for (int i = 0; i < a.nx; ++i) EXPECT_FALSE(a.is_blocked(i, j, a.nz - 1));
  for (int k = 0; k < a.nz; ++k)
    for (int i = 0; i < a.nx; ++i) EXPECT_FALSE(a.is_blocked(i, 0, k) || a.is_blocked(i, a.ny - 1, k));
  EXPECT_THROW(generate_voxel_scene(4, 51, 11, 1), InputError);
}

TEST(Generators, ArmMapIsDeterministicAndKeepsTheBaseFree) {
  const GridMap a = generate_arm_map(50, 1), b = generate_arm_map(50, 1), c = generate_arm_map(50, 2);
  EXPECT_EQ(a.blocked, b.blocked);
  EXPECT_NE(a.blocked, c.blocked);
  for (uint64_t seed = 1; seed <= 20; ++seed) {
    const GridMap m = generate_arm_map(50, seed);
    EXPECT_GT(m.free_cells(), 2500u - 500u);
    EXPECT_LT(m.free_cells(), 2500u - 40u) << seed;
    for (int y = 0; y < 50; ++y) {
      for (int x = 0; x < 50; ++x) {
        if ((x + 0.5 - 25) * (x + 0.5 - 25) + (y + 0.5) * (y + 0.5) <= 10.5 * 10.5) {
          EXPECT_FALSE(m.is_blocked(x, y)) << seed << ": " << x << "," << y;
        }
      }
    }
  }
  EXPECT_THROW(generate_arm_map(10, 1), InputError);
}

// 6-connected flood fill through free voxels.
bool voxels_connected(const VoxelMap& m, std::array<long, 3> s, std::array<long, 3> g) {
  std::vector<uint8_t> seen(m.size(), 0);
  std::deque<std::array<long, 3>> open{s};
  seen[m.index(s[0], s[1], s[2])] = 1;
  const long d[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  while (!open.empty()) {
    const auto c = open.front();
    open.pop_front();
    if (c == g) return true;
    for (const auto& o : d) {
      const std::array<long, 3> n{c[0] + o[0], c[1] + o[1], c[2] + o[2]};
      if (m.is_blocked(n[0], n[1], n[2]) || seen[m.index(n[0], n[1], n[2])]) continue;
      seen[m.index(n[0], n[1], n[2])] = 1;
      open.push_back(n);
    }
  }
  return false;
}

void expect_float_grid(const std::vector<double>& p) {
  for (double c : p) EXPECT_EQ(c, to_float_grid(c));
}

TEST(Workloads, GeneratedDroneStartGoalValidAndConnected) {
  for (uint64_t seed : {1, 2, 3, 7}) {
    WorkloadOptions o;
    o.map_seed = seed;
    const Workload w = load_workload("3d-drone", o);
    ASSERT_EQ(w.dims(), 3);
    EXPECT_TRUE(w.validator->valid(w.start.data()));
    EXPECT_TRUE(w.validator->valid(w.goal.data()));
    expect_float_grid(w.start);
    expect_float_grid(w.goal);
    const auto& v = dynamic_cast<const VoxelValidator&>(*w.validator);
    EXPECT_DOUBLE_EQ(w.free_volume, static_cast<double>(v.map().free_voxels()));
    EXPECT_TRUE(voxels_connected(v.map(), v.map().voxel_of(w.start.data()), v.map().voxel_of(w.goal.data()))) << seed;
    // Not a trivial workload: the straight segment is blocked.
    EXPECT_FALSE(w.validator->edge_valid(w.start.data(), w.goal.data(), w.edge)) << seed;
  }
}

TEST(Workloads, GeneratedArmStartGoalValid) {
  for (const char* name : {"5d-arm", "7d-arm"}) {
    for (uint64_t seed : {1, 2, 3}) {
      WorkloadOptions o;
      o.map_seed = seed;
      const Workload w = load_workload(name, o);
      const int dof = std::string(name) == "5d-arm" ? 5 : 7;
      ASSERT_EQ(w.dims(), dof);
      ASSERT_EQ(w.validator->space().dims, dof);
      EXPECT_TRUE(w.validator->valid(w.start.data())) << name << " " << seed;
      EXPECT_TRUE(w.validator->valid(w.goal.data())) << name << " " << seed;
      expect_float_grid(w.start);
      expect_float_grid(w.goal);
      const Metric<double> metric(w.validator->space());
      EXPECT_GT(metric.dist(w.start.data(), w.goal.data()), 3.0);  // a far-apart pair
      EXPECT_GT(w.free_volume, 0.0);
      EXPECT_LT(w.free_volume, 0.5 * w.validator->space().volume());
      EXPECT_EQ(w.edge.kind, EdgeMode::Kind::Traversal);
      // Deterministic.
      const Workload again = load_workload(name, o);
      EXPECT_EQ(again.start, w.start);
      EXPECT_EQ(again.goal, w.goal);
    }
  }
}

// Writes a generated arm map in RTRBench's format (mapX rows of mapY values).
std::string write_arm_map(const std::string& name, const GridMap& m) {
  std::string s = std::to_string(m.width) + "\n" + std::to_string(m.height) + "\n";
  for (int x = 0; x < m.width; ++x) {
    for (int y = 0; y < m.height; ++y) s += m.is_blocked(x, y) ? "1 " : "0 ";
    s += "\n";
  }
  return temp_file(name, s);
}

TEST(Workloads, ArmConfigurationFiles) {
  const GridMap map = generate_arm_map(50, 4);
  const std::string map_path = write_arm_map("wl_arm.txt", map);
  // Two valid 5-link configurations, built on the generated map with the loader's own rules.
  WorkloadOptions gen;
  gen.map_seed = 4;
  const Workload g5 = load_workload("5d-arm", gen);
  auto row = [](const std::vector<double>& q) {
    std::string s;
    char buf[40];
    for (double c : q) {
      std::snprintf(buf, sizeof buf, "%.9g ", c);
      s += buf;
    }
    return s + "\n";
  };
  const std::string cfgs = "DOF = 5\nLINK_LENGTH = 10\nNUM_TESTS = 2\n\nSTART:\n" + row(g5.start) + row(g5.goal) +
                           "\nGOAL:\n" + row(g5.goal) + row(g5.start);
  // Default: <stem>_cfgs.txt beside the map.
  std::remove((::testing::TempDir() + "arborist_3d_arm_wl_arm_cfgs.txt").c_str());
  WorkloadOptions o;
  o.map_path = map_path;
  EXPECT_THROW(load_workload("5d-arm", o), InputError);  // not there yet
  temp_file("wl_arm_cfgs.txt", cfgs);
  Workload w = load_workload("5d-arm", o);
  EXPECT_EQ(w.start, g5.start);
  EXPECT_EQ(w.goal, g5.goal);
  o.scenario = 1;
  w = load_workload("5d-arm", o);
  EXPECT_EQ(w.start, g5.goal);
  o.scenario = 2;
  EXPECT_THROW(load_workload("5d-arm", o), InputError);
  // 7 links on the same map: drawn, the 5-DOF file is not used.
  o.scenario = -1;
  const Workload w7 = load_workload("7d-arm", o);
  EXPECT_EQ(w7.dims(), 7);
  EXPECT_TRUE(w7.validator->valid(w7.start.data()));
  // An explicit file with the wrong DOF is an error.
  o.cfg_path = ::testing::TempDir() + "arborist_3d_arm_wl_arm_cfgs.txt";
  EXPECT_THROW(load_workload("7d-arm", o), InputError);
}

TEST(Workloads, RtrbenchVoxelMapUsesTheHarnessStartGoal) {
  // A map whose harness start voxel (30, 1, 1) is blocked.
  WorkloadOptions o;
  o.map_path = temp_file("blocked_start.map", "X 0 49\nY 0 9\nZ 0 9\n30 1 1\n");
  EXPECT_THROW(load_workload("3d-drone", o), InputError);
  o.map_path = temp_file("free_start.map", "X 0 49\nY 0 9\nZ 0 9\n31 1 1\n");
  const Workload w = load_workload("3d-drone", o);
  EXPECT_EQ(w.start, (std::vector<double>{30.5, 1.5, 1.5}));
  EXPECT_EQ(w.goal, (std::vector<double>{40.5, 5.5, 6.5}));
  EXPECT_DOUBLE_EQ(w.free_volume, 50.0 * 10 * 10 - 1);
}

}  // namespace
}  // namespace arborist
