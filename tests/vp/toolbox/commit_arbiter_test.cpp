// The Commit Arbiter: per claimed node the minimum claim by (cost, tree, parent_id), winners in
// ascending x_id, against the golden Arborist's sort-and-keep-first; independent of the input
// order; its counters and its cycles.
// Each TEST runs in its own process (gtest_discover_tests) and builds its own hierarchy.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <iostream>
#include <memory>
#include <numeric>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <systemc>

#include "../support/run_in_thread.hpp"

#include "arborist/vp/common/types.hpp"
#include "arborist/vp/common/counter_list.hpp"
#include "arborist/vp/toolbox/commit_arbiter.hpp"

namespace {

using arborist::vp::CounterList;
using arborist::vp::accel::Slot;
using arborist::vp::toolbox::Claim;
using arborist::vp::toolbox::CommitArbiter;
using sc_core::sc_time;
using sc_core::SC_ZERO_TIME;

using arborist::vp::test::ns;
using arborist::vp::test::run_in_thread;

uint64_t counter(const CommitArbiter& a, const std::string& name) {
  CounterList l;
  a.add_counters(l, "ca");
  const auto v = l.find("ca." + name);
  EXPECT_TRUE(v.has_value()) << name;
  return v.value_or(0);
}

bool equal(const Claim& a, const Claim& b) {
  return a.x == b.x && a.x_id == b.x_id && std::memcmp(&a.cost, &b.cost, 4) == 0 && a.tree == b.tree &&
         a.parent == b.parent && a.parent_id == b.parent_id;
}

bool equal(const std::vector<Claim>& a, const std::vector<Claim>& b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i)
    if (!equal(a[i], b[i])) return false;
  return true;
}

// The golden Arborist's commit order: claim_less (x, cost, tree, parent id), then the first
// claim of each x.
std::vector<Claim> reference(std::vector<Claim> all) {
  std::sort(all.begin(), all.end(), [](const Claim& a, const Claim& b) {
    if (a.x_id != b.x_id) return a.x_id < b.x_id;
    if (a.cost != b.cost) return a.cost < b.cost;
    if (a.tree != b.tree) return a.tree < b.tree;
    return a.parent_id < b.parent_id;
  });
  std::vector<Claim> out;
  for (size_t i = 0; i < all.size(); ++i)
    if (i == 0 || all[i].x_id != all[i - 1].x_id) out.push_back(all[i]);
  return out;
}

// A node numbering as the chip's: slot = a fixed permutation of the id.
struct Nodes {
  std::vector<Slot> slot_of;
  explicit Nodes(std::mt19937& rng, uint32_t n) : slot_of(n) {
    std::iota(slot_of.begin(), slot_of.end(), Slot(0));
    std::shuffle(slot_of.begin(), slot_of.end(), rng);
  }
};

// One round's claims: few x (many claims per x), costs on a coarse grid (exact ties), 1..4
// trees (equal (cost, tree) pairs decided by the parent id), parents claiming several x.
std::vector<Claim> random_claims(std::mt19937& rng, const Nodes& nodes) {
  const uint32_t n = uint32_t(nodes.slot_of.size());
  const size_t count = rng() % 6 == 0 ? rng() % 4 : rng() % 1500;
  const uint32_t xs = 1 + rng() % 200, trees = 1 + rng() % 4, grid = 1 + rng() % 6;
  std::vector<Claim> v;
  for (size_t i = 0; i < count; ++i) {
    const uint32_t x_id = rng() % xs * 7 % n, parent_id = rng() % n;
    const float cost =
        rng() % 4 == 0 ? std::uniform_real_distribution<float>(0.0f, 3.0f)(rng) : 0.25f * float(rng() % grid);
    v.push_back({nodes.slot_of[x_id], x_id, cost, uint32_t(rng() % trees), nodes.slot_of[parent_id], parent_id});
  }
  return v;
}

TEST(CommitArbiter, WinnersEqualTheGoldenOrderWhateverTheInputOrder) {
  CommitArbiter ca("ca", CommitArbiter::Config{});
  std::mt19937 rng(11);
  const Nodes nodes(rng, 4096);
  std::vector<std::vector<Claim>> rounds;
  for (int i = 0; i < 300; ++i) rounds.push_back(random_claims(rng, nodes));
  size_t mismatches = 0, order_changes = 0, claims = 0, winners = 0, by_tree = 0, by_parent = 0;
  run_in_thread([&] {
    for (const auto& round : rounds) {
      const std::vector<Claim> want = reference(round);
      std::vector<Claim> got, again;
      sc_time t = SC_ZERO_TIME;
      ca.resolve(round, got, t);
      claims += round.size();
      winners += got.size();
      if (!equal(got, want) && ++mismatches <= 5)
        ADD_FAILURE() << round.size() << " claims: " << got.size() << " winners, reference " << want.size();
      for (int s = 0; s < 4; ++s) {
        std::vector<Claim> shuffled = round;
        std::shuffle(shuffled.begin(), shuffled.end(), rng);
        if (s == 3) std::reverse(shuffled.begin(), shuffled.end());
        sc_time ts = SC_ZERO_TIME;
        ca.resolve(shuffled, again, ts);
        claims += shuffled.size();
        winners += again.size();
        if (!equal(again, got)) ++order_changes;
        EXPECT_EQ(ts, t);
      }
      // How often the tie rules decide: another claim for the same x at the winner's cost,
      // from a higher tree (tree decides) or the same tree (parent id decides).
      for (const Claim& w : want) {
        bool tree_tie = false, parent_tie = false;
        for (const Claim& c : round)
          if (c.x_id == w.x_id && c.cost == w.cost && c.parent_id != w.parent_id) {
            tree_tie |= c.tree != w.tree;
            parent_tie |= c.tree == w.tree;
          }
        by_tree += tree_tie;
        by_parent += parent_tie;
      }
    }
  });
  EXPECT_EQ(mismatches, 0u);
  EXPECT_EQ(order_changes, 0u);
  EXPECT_GT(by_tree, 1000u) << "too few equal costs decided by the tree";
  EXPECT_GT(by_parent, 1000u) << "too few equal (cost, tree) decided by the parent id";
  EXPECT_EQ(counter(ca, "rounds"), 5 * rounds.size());
  EXPECT_EQ(counter(ca, "claims"), claims);
  EXPECT_EQ(counter(ca, "winners"), winners);
  EXPECT_EQ(counter(ca, "conflicts"), claims - winners);
  EXPECT_GT(counter(ca, "conflicts"), counter(ca, "winners"));
  std::cout << "[ commit arbiter ] " << rounds.size() << " rounds: " << claims / 5 << " claims, " << winners / 5
            << " winners (" << by_tree << " decided by the tree, " << by_parent << " by the parent id)\n";
}

TEST(CommitArbiter, TieRules) {
  CommitArbiter ca("ca", CommitArbiter::Config{});
  run_in_thread([&] {
    sc_time t = SC_ZERO_TIME;
    std::vector<Claim> w;
    // x 9: a lower cost beats a lower tree and parent; x 3: equal costs, the lower tree wins;
    // x 5: equal (cost, tree), the lower parent id wins (not the lower parent slot).
    const std::vector<Claim> claims{{90, 9, 2.0f, 0, 1, 1},  {91, 9, 1.5f, 3, 2, 8},  {30, 3, 1.0f, 2, 4, 0},
                                    {30, 3, 1.0f, 1, 5, 9},  {50, 5, 4.0f, 1, 7, 20}, {50, 5, 4.0f, 1, 6, 21},
                                    {50, 5, 4.0f, 2, 1, 2}};
    ca.resolve(claims, w, t);
    ASSERT_EQ(w.size(), 3u);
    EXPECT_EQ(w[0].x_id, 3u);
    EXPECT_EQ(w[0].tree, 1u);
    EXPECT_EQ(w[1].x_id, 5u);
    EXPECT_EQ(w[1].parent_id, 20u);
    EXPECT_EQ(w[1].parent, 7u);
    EXPECT_EQ(w[2].x_id, 9u);
    EXPECT_EQ(w[2].cost, 1.5f);
    EXPECT_EQ(w[2].tree, 3u);
    // Winners in x_id order, not slot order.
    const std::vector<Claim> by_id{{5, 200, 1.0f, 0, 0, 0}, {900, 7, 1.0f, 0, 0, 0}, {40, 100, 1.0f, 0, 0, 0}};
    ca.resolve(by_id, w, t);
    ASSERT_EQ(w.size(), 3u);
    EXPECT_EQ(w[0].x_id, 7u);
    EXPECT_EQ(w[1].x_id, 100u);
    EXPECT_EQ(w[2].x_id, 200u);
  });
  EXPECT_EQ(counter(ca, "conflicts"), 4u);
}

// Cycles: the claims stream in claims_per_cycle a cycle, then the compare stage; none costs 0.
TEST(CommitArbiter, CyclesDependOnClaimsPerCycle) {
  const unsigned widths[] = {1, 2, 4, 16};
  std::vector<std::unique_ptr<CommitArbiter>> arbiters;
  for (unsigned k : widths) {
    CommitArbiter::Config c;
    c.claims_per_cycle = k;
    c.compare_cycles = 2;
    arbiters.push_back(std::make_unique<CommitArbiter>(("ca" + std::to_string(k)).c_str(), c));
  }
  std::mt19937 rng(3);
  const Nodes nodes(rng, 1024);
  run_in_thread([&] {
    for (size_t n : {0, 1, 5, 100, 1000}) {
      std::vector<Claim> claims;
      while (claims.size() < n) {
        const uint32_t id = rng() % 300;
        const float cost = 0.5f * float(rng() % 4);
        claims.push_back({nodes.slot_of[id], id, cost, uint32_t(rng() % 2), 0, uint32_t(rng() % 1024)});
      }
      std::vector<sc_time> took;
      std::vector<std::vector<Claim>> ws(arbiters.size());
      for (size_t k = 0; k < arbiters.size(); ++k) {
        sc_time t = ns(1);  // mid-cycle: the arbiter starts at the next edge (2 ns)
        arbiters[k]->resolve(claims, ws[k], t);
        const uint64_t cycles = n == 0 ? 0 : (n + widths[k] - 1) / widths[k] + 2;
        EXPECT_EQ(arbiters[k]->resolve_cycles(n), cycles);
        EXPECT_EQ(t, n == 0 ? ns(1) : ns(2) + ns(2) * double(cycles)) << n << " claims, " << widths[k] << " a cycle";
        took.push_back(t);
        EXPECT_TRUE(equal(ws[k], ws[0]));
      }
      for (size_t k = 1; k < took.size() && n > widths[k - 1]; ++k) EXPECT_LT(took[k], took[k - 1]) << n;
      if (n == 1000)
        std::cout << "[ commit arbiter ] 1000 claims: " << took[0] << " at 1 a cycle, " << took[3] << " at 16\n";
    }
  });
  EXPECT_EQ(counter(*arbiters[0], "busy_cycles"), (1 + 2) + (5 + 2) + (100 + 2) + (1000 + 2));
  EXPECT_EQ(counter(*arbiters[3], "busy_cycles"), (1 + 2) + (1 + 2) + (7 + 2) + (63 + 2));
}

TEST(CommitArbiter, ConfigErrorsAreNamed) {
  CommitArbiter::Config c;
  EXPECT_EQ(CommitArbiter::config_error(c), "");
  c.claims_per_cycle = 0;
  EXPECT_NE(CommitArbiter::config_error(c).find("claims_per_cycle"), std::string::npos);
  EXPECT_THROW(CommitArbiter("bad", c), std::invalid_argument);
  c.claims_per_cycle = 1;
  c.clock.period = SC_ZERO_TIME;
  EXPECT_NE(CommitArbiter::config_error(c).find("clock"), std::string::npos);
}

}  // namespace

int sc_main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
