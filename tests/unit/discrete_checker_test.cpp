// The discrete edge checker (collision_semantics.hpp's stepped_motion_valid and the grid and
// voxel validators' inlined discrete_valid) against its definition written out plainly: the
// states interpolate_state(a, b, k / n), k = 1..n-1, n = max(1, ceil(dist(a, b) / res)), in
// order, each checked by the validator's valid(), cells found with std::floor. The checker
// must visit exactly those states, bit for bit and in order, and answer the same.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include "arborist/workloads/arm.hpp"
#include "arborist/workloads/collision_semantics.hpp"
#include "arborist/workloads/generators.hpp"
#include "arborist/workloads/grid_map.hpp"
#include "arborist/workloads/voxel_map.hpp"

using namespace arborist;

namespace {

// The definition's states of edge a -> b.
std::vector<double> reference_states(const Space& s, const double* a, const double* b, double res) {
  const double n = edge_step_count(Metric<double>(s).dist(a, b), res);
  std::vector<double> out, q(s.dims);
  if (!(n <= kMaxSteppedStates)) return out;
  const uint64_t count = static_cast<uint64_t>(n);
  for (uint64_t k = 1; k < count; ++k) {
    interpolate_state(s, a, b, static_cast<double>(k) / static_cast<double>(count), q.data());
    out.insert(out.end(), q.begin(), q.end());
  }
  return out;
}

bool same_bits(const std::vector<double>& x, const std::vector<double>& y) {
  return x.size() == y.size() && (x.empty() || std::memcmp(x.data(), y.data(), x.size() * sizeof(double)) == 0);
}

// A random point of the box, or (with probability 1/8) a little outside it.
std::vector<double> random_point(const Space& s, std::mt19937_64& rng) {
  std::vector<double> p(s.dims);
  const bool outside = std::uniform_int_distribution<int>(0, 7)(rng) == 0;
  for (int d = 0; d < s.dims; ++d) {
    const double margin = outside ? 0.1 * s.extent(d) : 0.0;
    p[d] = std::uniform_real_distribution<double>(s.lo[d] - margin, s.hi[d] + margin)(rng);
  }
  return p;
}

// discrete_motion_valid, or discrete_box_motion_valid<D> for D > 0.
template <int D>
struct Checker {
  template <class Valid>
  bool operator()(const Space& s, const double* a, const double* b, double res, Valid&& valid) const {
    if constexpr (D > 0) return discrete_box_motion_valid<D>(s, a, b, res, valid);
    else return discrete_motion_valid(s, a, b, res, valid);
  }
};

// Every state the checker hands to valid(), in order, for edges of `s` at random resolutions,
// with valid() answering false at a random state (or never): the same states as the
// definition's, up to and including the first refused one.
template <int D = 0>
void expect_same_states(const Space& s, uint64_t seed) {
  std::mt19937_64 rng(seed);
  for (int e = 0; e < 400; ++e) {
    const std::vector<double> a = random_point(s, rng), b = random_point(s, rng);
    const double res = s.extent(0) * std::pow(10.0, std::uniform_real_distribution<double>(-4.0, -1.0)(rng));
    const std::vector<double> ref = reference_states(s, a.data(), b.data(), res);
    const size_t n_ref = ref.size() / s.dims;
    const size_t refuse = std::uniform_int_distribution<size_t>(0, n_ref + n_ref / 4)(rng);  // >= n_ref: never
    std::vector<double> seen;
    const bool ok = Checker<D>()(s, a.data(), b.data(), res, [&](const double* q) {
      seen.insert(seen.end(), q, q + s.dims);
      return seen.size() / s.dims != refuse + 1;
    });
    const size_t expect_n = refuse < n_ref ? refuse + 1 : n_ref;
    const std::vector<double> expect(ref.begin(), ref.begin() + static_cast<long>(expect_n * s.dims));
    ASSERT_TRUE(same_bits(seen, expect)) << "edge " << e << ": " << seen.size() / s.dims << " states seen, "
                                         << expect_n << " expected";
    EXPECT_EQ(ok, refuse >= n_ref) << "edge " << e;
  }
}

// The validator's discrete edge_valid against the definition with its own valid() per state.
template <class V>
void expect_same_answers(const V& v, uint64_t seed, double res) {
  const Space& s = v.space();
  std::mt19937_64 rng(seed);
  const EdgeMode mode{EdgeMode::Kind::Discrete, res};
  int valid_edges = 0, invalid_edges = 0;
  for (int e = 0; e < 3000; ++e) {
    const std::vector<double> a = random_point(s, rng);
    std::vector<double> b = random_point(s, rng);
    // Mostly short edges, as a roadmap's.
    if (e % 4 != 0)
      for (int d = 0; d < s.dims; ++d) b[d] = a[d] + (b[d] - a[d]) * 0.05;
    bool expect = v.valid(a.data()) && v.valid(b.data());
    const std::vector<double> ref = reference_states(s, a.data(), b.data(), res);
    for (size_t k = 0; expect && k < ref.size(); k += s.dims) expect = v.valid(ref.data() + k);
    ASSERT_EQ(v.edge_valid(a.data(), b.data(), mode), expect) << "edge " << e;
    ++(expect ? valid_edges : invalid_edges);
  }
  EXPECT_GT(valid_edges, 100);
  EXPECT_GT(invalid_edges, 100);
}

// The definition on a grid: StateValidator's own discrete rule, valid() called per state,
// inside [0, w) x [0, h) and the cell (floor x, floor y) free.
class FloorGrid : public StateValidator {
 public:
  explicit FloorGrid(GridMap m) : map_(std::move(m)), space_(grid_space(map_.width, map_.height)) {}
  const Space& space() const override { return space_; }
  bool valid(const double* q) const override {
    const long x = static_cast<long>(std::floor(q[0])), y = static_cast<long>(std::floor(q[1]));
    return space_.inside(q) && !map_.is_blocked(x, y);
  }
  double fine_resolution() const override { return 0.05; }

 protected:
  bool traversal_valid(const double*, const double*) const override { return false; }  // not used

 private:
  GridMap map_;
  Space space_;
};

}  // namespace

TEST(DiscreteChecker, FloorToLongIsFloor) {
  const double cases[] = {0.0, -0.0, 0.5, -0.5, 1.0, -1.0, 0.9999999999999999, -0.9999999999999999, 1023.75,
                          -1023.75, 4503599627370495.5, -4503599627370495.5, 9007199254740993.0, -1e18, 1e18,
                          std::nextafter(0.0, 1.0), std::nextafter(0.0, -1.0), std::nextafter(7.0, 0.0)};
  for (double u : cases) EXPECT_EQ(floor_to_long(u), static_cast<long>(std::floor(u))) << u;
  std::mt19937_64 rng(5);
  for (int i = 0; i < 100000; ++i) {
    const double u = std::uniform_real_distribution<double>(-3000.0, 3000.0)(rng);
    ASSERT_EQ(floor_to_long(u), static_cast<long>(std::floor(u))) << u;
  }
}

TEST(DiscreteChecker, GridStatesAreTheDefinitionsInOrder) {
  expect_same_states(grid_space(1024, 768), 1);
  expect_same_states<2>(grid_space(1024, 768), 1);
}

TEST(DiscreteChecker, VoxelStatesAreTheDefinitionsInOrder) {
  expect_same_states(voxel_space({{-3.5, 2.25, 0.0}}, 0.2, 100, 51, 11), 2);
  expect_same_states<3>(voxel_space({{-3.5, 2.25, 0.0}}, 0.2, 100, 51, 11), 2);
}

TEST(DiscreteChecker, ArmStatesAreTheDefinitionsInOrderAcrossTheWrap) {
  expect_same_states(arm_space(5), 3);
  expect_same_states(arm_space(7), 4);
}

TEST(DiscreteChecker, ManyAxesStatesAreTheDefinitionsInOrder) {
  Space s = arm_space(20);  // more axes than the stack buffer
  for (int d = 0; d < 20; d += 2) s.wrap[d] = false;
  expect_same_states(s, 6);
}

TEST(DiscreteChecker, GridAnswersAreTheDefinitions) {
  const GridMap city = generate_city(256, 3);
  expect_same_answers(GridValidator(city), 7, 0.25);
  expect_same_answers(GridValidator(city), 8, 1.3);
  // The definition's floor cells give the same answers as the validator's own cells.
  const FloorGrid floor_cells(city);
  const GridValidator inlined(city);
  std::mt19937_64 rng(9);
  const EdgeMode mode{EdgeMode::Kind::Discrete, 0.25};
  for (int e = 0; e < 3000; ++e) {
    const std::vector<double> a = random_point(inlined.space(), rng), b = random_point(inlined.space(), rng);
    ASSERT_EQ(inlined.edge_valid(a.data(), b.data(), mode), floor_cells.edge_valid(a.data(), b.data(), mode)) << e;
  }
}

TEST(DiscreteChecker, VoxelAnswersAreTheDefinitions) {
  VoxelMap scene = generate_voxel_scene(40, 30, 10, 4);
  scene.origin = {{-3.5, 2.25, -1.0}};
  scene.res = 0.5;
  expect_same_answers(VoxelValidator(scene), 10, 0.1);
}

TEST(DiscreteChecker, ArmAnswersAreTheDefinitions) {
  expect_same_answers(ArmValidator(ArmModel(5, 10.0, generate_arm_map(50, 2))), 11, 0.05);
}
