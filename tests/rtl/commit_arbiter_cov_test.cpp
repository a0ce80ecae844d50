// Co-verification of the Commit Arbiter: the same seeded transaction stream (rounds of claims)
// through the TLM model and the Verilated RTL behind the same interface; the winners must be
// equal bit for bit and each round must take the same cycles. The test-only TieFlip build of
// the RTL must be caught, with the block, the transaction and the cycle named.
// Each TEST runs in its own process (gtest_discover_tests) and builds its own hierarchy.
#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>
#include <cstring>
#include <limits>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <systemc>

#include "../vp/support/run_in_thread.hpp"

#include "arborist/rtl/commit_arbiter_rtl.hpp"
#include "arborist/vp/toolbox/commit_arbiter.hpp"

namespace {

using arborist::rtl::CommitArbiterRtl;
using arborist::vp::toolbox::Claim;
using arborist::vp::toolbox::CommitArbiter;
using arborist::vp::toolbox::CommitArbiterIf;
using arborist::vp::test::ns;
using arborist::vp::test::run_in_thread;
using sc_core::sc_time;

std::string show(const Claim& c) {
  std::ostringstream o;
  o << "{x " << c.x << ", x_id " << c.x_id << ", cost " << c.cost << ", tree " << c.tree << ", parent " << c.parent
    << ", parent_id " << c.parent_id << "}";
  return o.str();
}

bool same(const Claim& a, const Claim& b) {
  return a.x == b.x && a.x_id == b.x_id && std::memcmp(&a.cost, &b.cost, 4) == 0 && a.tree == b.tree &&
         a.parent == b.parent && a.parent_id == b.parent_id;
}

// Corner-case floats the chip can hold (finite, no NaN).
const float kCosts[] = {0.0f, -0.0f, FLT_MIN, std::numeric_limits<float>::denorm_min(), 1.0f, 1.0f + FLT_EPSILON,
                        0.25f, 1e30f, FLT_MAX, 3.5f};

// The stream: rounds of kinds chosen at random, corner cases among them.
std::vector<std::vector<Claim>> make_rounds(uint32_t seed, size_t rounds) {
  std::mt19937 gen(seed);
  const auto rng = [&gen] { return uint32_t(gen()); };
  std::vector<std::vector<Claim>> out;
  const unsigned depth = CommitArbiterRtl::depth();
  for (size_t r = 0; r < rounds; ++r) {
    std::vector<Claim> v;
    const unsigned kind = rng() % 20;  // 5% each of the corner cases 0..4
    const auto cost = [&] {
      return rng() % 3 == 0 ? kCosts[rng() % (sizeof kCosts / sizeof kCosts[0])]
                            : 0.5f * float(rng() % 5);  // coarse grid: exact ties
    };
    if (kind == 0) {
      // empty round
    } else if (kind == 1) {  // one claim
      v.push_back({rng(), rng(), cost(), rng() % 8, rng(), rng()});
    } else if (kind == 2) {  // many claims for one node, ties down to the parent slot and x
      const uint32_t x_id = rng();
      for (unsigned k = 0; k < 1 + rng() % 40; ++k)
        v.push_back({rng() % 2, x_id, rng() % 2 ? 0.0f : -0.0f, rng() % 2, rng() % 3, rng() % 2});
    } else if (kind == 3) {  // the table exactly full, in descending node order (every insert shifts)
      for (unsigned k = 0; k < depth; ++k) v.push_back({k, depth - k, cost(), rng() % 4, rng(), rng()});
    } else if (kind == 4) {  // extreme node ids
      for (unsigned k = 0; k < 1 + rng() % 20; ++k)
        v.push_back({rng(), rng() % 2 ? 0u : 0xFFFFFFFFu - rng() % 3, cost(), rng() % 3, rng(), rng() % 5});
    } else {  // the unit test's shape: few nodes, many claims each
      const size_t count = 1 + rng() % 120;
      const uint32_t xs = 1 + rng() % 200, trees = 1 + rng() % 4;
      for (size_t i = 0; i < count; ++i) {
        const uint32_t x_id = rng() % xs * 7;
        v.push_back({x_id ^ 0x5555u, x_id, cost(), uint32_t(rng() % trees), rng() % 4096, rng() % 4096});
      }
    }
    out.push_back(std::move(v));
  }
  return out;
}

// Runs the stream through both; "" when they agree, else the first difference, naming the
// block, the transaction (round) and the cycle it started on.
std::string coverify(CommitArbiterIf& tlm, CommitArbiterIf& rtl, const CommitArbiter::Config& cfg,
                     const std::vector<std::vector<Claim>>& rounds, uint64_t* claims_seen) {
  std::vector<Claim> wt, wr;
  for (size_t r = 0; r < rounds.size(); ++r) {
    const sc_time issue = ns(double(r % 7));  // mid-cycle issue times too
    sc_time tt = issue, tr = issue;
    tlm.resolve(rounds[r], wt, tt);
    rtl.resolve(rounds[r], wr, tr);
    *claims_seen += rounds[r].size();
    const uint64_t cycle = cfg.clock.cycle_of(cfg.clock.edge(sc_core::sc_time_stamp() + issue));
    sc_core::wait(tt);  // the next round issues after this one, in simulated time
    std::ostringstream where;
    where << "commit_arbiter: transaction " << r << " (" << rounds[r].size() << " claims) starting at cycle " << cycle
          << ": ";
    if (tt != tr)
      return where.str() + "completion " + tr.to_string() + " in RTL, " + tt.to_string() + " in the TLM model";
    if (wt.size() != wr.size())
      return where.str() + std::to_string(wr.size()) + " winners in RTL, " + std::to_string(wt.size()) + " in TLM";
    for (size_t k = 0; k < wt.size(); ++k)
      if (!same(wt[k], wr[k]))
        return where.str() + "winner " + std::to_string(k) + " is " + show(wr[k]) + " in RTL, " + show(wt[k]) +
               " in the TLM model";
  }
  return "";
}

TEST(CommitArbiterRtl, EqualsTheTlmModelOnASeededStream) {
  const CommitArbiter::Config cfg;
  CommitArbiter tlm("tlm", cfg);
  CommitArbiterRtl rtl("rtl", cfg);
  const auto rounds = make_rounds(2026, 10000);
  std::string diff;
  uint64_t claims = 0;
  run_in_thread([&] { diff = coverify(tlm, rtl, cfg, rounds, &claims); });
  EXPECT_EQ(diff, "");
  EXPECT_GE(rounds.size(), 10000u);
  std::cout << "[ commit arbiter RTL ] " << rounds.size() << " transactions, " << claims << " claims\n";
  // The counters agree too.
  arborist::vp::CounterList a, b;
  tlm.add_counters(a, "x");
  rtl.add_counters(b, "x");
  for (const char* n : {"x.rounds", "x.claims", "x.winners", "x.conflicts", "x.busy_cycles"})
    EXPECT_EQ(a.find(n).value_or(1), b.find(n).value_or(2)) << n;
}

TEST(CommitArbiterRtl, RoundCyclesAreTheTlmModelsResolveCycles) {
  const CommitArbiter::Config cfg;
  CommitArbiter tlm("tlm", cfg);
  CommitArbiterRtl rtl("rtl", cfg);
  run_in_thread([&] {
    std::vector<Claim> w;
    for (size_t n : {0, 1, 2, 17, 511, 512}) {
      std::vector<Claim> claims;
      for (size_t k = 0; k < n; ++k) claims.push_back({uint32_t(k), uint32_t(k * 3 % 1000), 1.0f, 0, 0, 0});
      sc_time t = sc_core::SC_ZERO_TIME;
      rtl.resolve(claims, w, t);
      EXPECT_EQ(rtl.last_cycles(), tlm.resolve_cycles(n)) << n << " claims";
    }
  });
}

TEST(CommitArbiterRtl, TheTieFlipBuildIsCaughtWithBlockTransactionAndCycle) {
  const CommitArbiter::Config cfg;
  CommitArbiter tlm("tlm", cfg);
  CommitArbiterRtl broken("rtl", cfg, CommitArbiterRtl::Variant::TieFlip);
  const auto rounds = make_rounds(2026, 10000);
  std::string diff;
  uint64_t claims = 0;
  run_in_thread([&] { diff = coverify(tlm, broken, cfg, rounds, &claims); });
  ASSERT_NE(diff, "");
  std::cout << "[ commit arbiter RTL, tie flipped ] " << diff << "\n";
  EXPECT_NE(diff.find("commit_arbiter: transaction "), std::string::npos) << diff;
  EXPECT_NE(diff.find(" cycle "), std::string::npos) << diff;
  EXPECT_NE(diff.find("winner "), std::string::npos) << diff;
}

TEST(CommitArbiterRtl, ConfigurationsTheRtlDoesNotImplementAreNamed) {
  CommitArbiter::Config c;
  EXPECT_EQ(CommitArbiterRtl::config_error(c, "accel.arbiter"), "");
  c.claims_per_cycle = 2;
  EXPECT_NE(CommitArbiterRtl::config_error(c, "accel.arbiter").find("accel.arbiter.claims_per_cycle=2"),
            std::string::npos);
  EXPECT_THROW(CommitArbiterRtl("bad", c), std::invalid_argument);
  c.claims_per_cycle = 1;
  c.compare_cycles = CommitArbiterRtl::compare_cycles() + 1;
  EXPECT_NE(CommitArbiterRtl::config_error(c, "accel.arbiter").find("accel.arbiter.compare_cycles="),
            std::string::npos);
}

}  // namespace

int sc_main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
