// The step-resolution rule of collision_semantics.hpp: edge_resolution_error accepts a step
// only when ceil(r / res) <= 2^20, the stepping code counts its steps without overflow, and an
// edge whose count is beyond what it steps is invalid (never passed on its endpoints alone).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "arborist/workloads/arm.hpp"
#include "arborist/workloads/collision_semantics.hpp"
#include "arborist/workloads/grid_map.hpp"

using namespace arborist;

namespace {

// 16 x 16, row 8 blocked from wall to wall.
GridValidator walled() {
  GridMap m(16, 16);
  for (int x = 0; x < 16; ++x) m.set(x, 8, true);
  return GridValidator(m);
}

}  // namespace

TEST(EdgeResolution, TheRuleIsCeilRadiusOverResAtMost2To20) {
  EXPECT_EQ(edge_resolution_error(1.0, 1.0 / 1048576.0), "");     // exactly 2^20 steps
  EXPECT_NE(edge_resolution_error(1.0, 1.0 / 1048577.0), "");     // one more
  EXPECT_EQ(edge_resolution_error(100.0, 0.25), "");
  EXPECT_NE(edge_resolution_error(100.0, 1e-300), "");
  EXPECT_NE(edge_resolution_error(100.0, 1e-12), "");
  EXPECT_NE(edge_resolution_error(100.0, 0.0), "");
  EXPECT_NE(edge_resolution_error(100.0, -1.0), "");
  EXPECT_NE(edge_resolution_error(100.0, std::numeric_limits<double>::infinity()), "");
  EXPECT_NE(edge_resolution_error(100.0, std::numeric_limits<double>::quiet_NaN()), "");
  EXPECT_NE(edge_resolution_error(std::numeric_limits<double>::infinity(), 0.25), "");
  EXPECT_NE(edge_resolution_error(100.0, 1e-300).find("1048576"), std::string::npos);
}

TEST(EdgeResolution, StepCountsDoNotOverflow) {
  EXPECT_EQ(edge_step_count(0.0, 0.25), 1.0);
  EXPECT_EQ(edge_step_count(1.0, 0.25), 4.0);
  EXPECT_EQ(edge_step_count(1.1, 0.25), 5.0);
  EXPECT_GT(edge_step_count(21.0, 1e-300), 1e300);
  EXPECT_TRUE(std::isnan(edge_step_count(1.0, 0.0)));
}

TEST(EdgeResolution, AnUnsteppableEdgeIsInvalidNotPassedOnItsEndpoints) {
  const GridValidator v = walled();
  const double a[2] = {0.5, 0.5}, b[2] = {15.5, 15.5};
  ASSERT_TRUE(v.valid(a));
  ASSERT_TRUE(v.valid(b));
  // The old count overflowed, was clamped to 1 and checked only the endpoints.
  EXPECT_FALSE(v.edge_valid(a, b, EdgeMode{EdgeMode::Kind::Discrete, 1e-300}));
  EXPECT_FALSE(v.edge_valid(a, b, EdgeMode{EdgeMode::Kind::Discrete, 0.25}));
  const double c[2] = {0.5, 0.5}, d[2] = {15.5, 0.5};
  EXPECT_TRUE(v.edge_valid(c, d, EdgeMode{EdgeMode::Kind::Discrete, 0.25}));
  EXPECT_TRUE(v.edge_valid(c, d, EdgeMode{EdgeMode::Kind::Discrete, 15.0 / 1048576.0}));  // 2^20 steps, stepped
}

TEST(EdgeResolution, ModesAreCheckedAgainstTheRadius) {
  const GridValidator v = walled();
  EXPECT_EQ(edge_mode_error(v, EdgeMode{}, 1e9), "");  // exact traversal: no steps
  EXPECT_EQ(edge_mode_error(v, EdgeMode::parse("discrete:0.25"), 20.0), "");
  EXPECT_NE(edge_mode_error(v, EdgeMode::parse("discrete:1e-300"), 100.0), "");
  EXPECT_NE(edge_mode_error(v, EdgeMode::parse("discrete:1e-12"), 100.0), "");
  // The arm's traversal mode steps joint angles: its step (EDGE_RES) obeys the same rule.
  GridMap m(50, 50);
  const ArmValidator arm(ArmModel(5, 10.0, m));
  EXPECT_EQ(arm.edge_step(EdgeMode{}), ArmValidator::kDefaultJointStep);
  EXPECT_EQ(edge_mode_error(arm, EdgeMode{}, 3.0), "");
  EXPECT_EQ(edge_mode_error(arm, EdgeMode{EdgeMode::Kind::Traversal, 0.01}, 3.0), "");
  EXPECT_NE(edge_mode_error(arm, EdgeMode{EdgeMode::Kind::Traversal, 1e-12}, 3.0), "");
  // Two poses pointing up the empty map: the edge between them is free, but a step of 1e-300
  // cannot be stepped.
  const double q0[5] = {1.5, 1.55, 1.6, 1.55, 1.5}, q1[5] = {1.6, 1.55, 1.5, 1.6, 1.55};
  ASSERT_TRUE(arm.valid(q0));
  ASSERT_TRUE(arm.valid(q1));
  EXPECT_TRUE(arm.edge_valid(q0, q1, EdgeMode{EdgeMode::Kind::Traversal, 0.01}));
  EXPECT_FALSE(arm.edge_valid(q0, q1, EdgeMode{EdgeMode::Kind::Traversal, 1e-300}));
}
