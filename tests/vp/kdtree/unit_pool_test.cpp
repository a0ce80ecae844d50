// The unit pool's arbiter: the unit that frees up first, ties to the lowest index, exactly as a
// scan over every unit picks it, for pool sizes that are and are not powers of two.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "arborist/vp/common/unit_pool.hpp"

namespace {

using arborist::vp::accel::UnitPool;
using sc_core::sc_time;

size_t scan(const std::vector<sc_time>& free) {
  size_t u = 0;
  for (size_t i = 1; i < free.size(); ++i)
    if (free[i] < free[u]) u = i;
  return u;
}

TEST(UnitPool, PicksWhatAScanPicksTiesToTheLowestIndex) {
  for (size_t n : {1u, 2u, 3u, 7u, 8u, 64u, 100u}) {
    SCOPED_TRACE("units " + std::to_string(n));
    UnitPool pool(n);
    std::vector<sc_time> ref(n, sc_core::SC_ZERO_TIME);
    ASSERT_EQ(pool.size(), n);
    EXPECT_EQ(pool.earliest(), 0u);
    std::mt19937 rng(static_cast<unsigned>(n));
    for (int step = 0; step < 5000; ++step) {
      const size_t u = pool.earliest();
      ASSERT_EQ(u, scan(ref)) << "step " << step;
      // Coarse free times (a few values): ties are frequent.
      const sc_time t = ref[u] + sc_time(double(rng() % 4) * 2, sc_core::SC_NS);
      pool.set_free_at(u, t);
      ref[u] = t;
      EXPECT_EQ(pool.free_at(u), t);
    }
  }
}

TEST(UnitPool, AnyUnitMayBeGivenATime) {
  UnitPool pool(5);
  pool.set_free_at(0, sc_time(10, sc_core::SC_NS));
  pool.set_free_at(1, sc_time(4, sc_core::SC_NS));
  pool.set_free_at(2, sc_time(4, sc_core::SC_NS));
  pool.set_free_at(3, sc_time(9, sc_core::SC_NS));
  pool.set_free_at(4, sc_time(6, sc_core::SC_NS));
  EXPECT_EQ(pool.earliest(), 1u);
  pool.set_free_at(1, sc_time(20, sc_core::SC_NS));
  EXPECT_EQ(pool.earliest(), 2u);
  pool.reset(5);
  EXPECT_EQ(pool.earliest(), 0u);
  EXPECT_EQ(pool.free_at(3), sc_core::SC_ZERO_TIME);
}

}  // namespace

int sc_main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
