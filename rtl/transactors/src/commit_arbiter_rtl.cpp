#include "arborist/rtl/commit_arbiter_rtl.hpp"

#include <cstring>
#include <stdexcept>

// clang-format off
#include "verilated_pair.hpp"  // first: it sets up the Verilator headers
#include "Vcommit_arbiter.h"
#include "Vcommit_arbiter_tieflip.h"
// clang-format on

namespace arborist::rtl {

using sc_core::sc_time;
using vp::toolbox::Claim;

// The chip's build or the TieFlip one.
struct CommitArbiterRtl::Model : VerilatedPair<Vcommit_arbiter, Vcommit_arbiter_tieflip> {
  using VerilatedPair::VerilatedPair;
};

unsigned CommitArbiterRtl::depth() { return ARBORIST_RTL_ARBITER_DEPTH; }
unsigned CommitArbiterRtl::compare_cycles() { return ARBORIST_RTL_ARBITER_COMPARE_CYCLES; }

std::string CommitArbiterRtl::config_error(const vp::toolbox::CommitArbiter::Config& c, const std::string& prefix) {
  const std::string e = vp::toolbox::CommitArbiter::config_error(c);
  if (!e.empty()) return e;
  if (c.claims_per_cycle != 1)
    return prefix + ".claims_per_cycle=" + std::to_string(c.claims_per_cycle) +
           ": the RTL Commit Arbiter takes 1 claim a cycle";
  if (c.compare_cycles != compare_cycles())
    return prefix + ".compare_cycles=" + std::to_string(c.compare_cycles) + ": the RTL Commit Arbiter is built with " +
           std::to_string(compare_cycles());
  return {};
}

CommitArbiterRtl::CommitArbiterRtl(sc_core::sc_module_name name, const vp::toolbox::CommitArbiter::Config& cfg,
                                   Variant variant)
    : sc_module(name), cfg_(cfg) {
  const std::string e = config_error(cfg_, "accel.arbiter");
  if (!e.empty()) throw std::invalid_argument(std::string(this->name()) + ": " + e);
  m_ = std::make_unique<Model>(variant == Variant::Chip, "commit_arbiter");
  m_->with([](auto& v) {
    v.rst = 1;
    v.in_valid = 0;
  });
  tick();
  m_->with([](auto& v) { v.rst = 0; });
}

CommitArbiterRtl::~CommitArbiterRtl() = default;

void CommitArbiterRtl::trace(const std::string& path) { m_->trace(path); }

void CommitArbiterRtl::tick() {
  // The trace's time: the cycle the block is at, in the clock's periods from time 0.
  m_->tick(2 * (trace_base_ + cycle_));
  ++cycle_;
}

void CommitArbiterRtl::resolve(const std::vector<Claim>& claims, std::vector<Claim>& winners, sc_time& t) {
  ++rounds_;
  winners.clear();
  last_cycles_ = 0;
  if (claims.empty()) return;
  const sc_time now = sc_core::sc_time_stamp();
  const sc_time start = cfg_.clock.edge(now + t);
  trace_base_ = cfg_.clock.cycle_of(start);
  cycle_ = 0;
  for (size_t k = 0; k < claims.size(); ++k) {
    const Claim& c = claims[k];
    m_->with([&](auto& v) {
      v.in_valid = 1;
      v.in_first = k == 0;
      v.in_last = k + 1 == claims.size();
      v.in_x = c.x;
      v.in_x_id = c.x_id;
      v.in_cost = float_bits(c.cost);
      v.in_tree = c.tree;
      v.in_parent = c.parent;
      v.in_parent_id = c.parent_id;
    });
    tick();
  }
  m_->with([](auto& v) { v.in_valid = 0; });
  bool done = false;
  m_->with([&](auto& v) { done = v.done; });
  for (unsigned wait = 0; !done && wait <= compare_cycles() + 1; ++wait) {
    tick();
    m_->with([&](auto& v) { done = v.done; });
  }
  if (!done)
    SC_REPORT_ERROR("arborist/rtl/commit_arbiter", (std::string(name()) + ": the RTL never raised done").c_str());
  bool overflow = false;
  unsigned count = 0;
  m_->with([&](auto& v) {
    overflow = v.overflow;
    count = v.count;
  });
  if (overflow)
    SC_REPORT_ERROR("arborist/rtl/commit_arbiter",
                    (std::string(name()) + ": a round of " + std::to_string(claims.size()) +
                     " claims names more nodes than the RTL table's " + std::to_string(depth()) + " entries")
                        .c_str());
  for (unsigned i = 0; i < count; ++i) {
    Claim w{};
    m_->with([&](auto& v) {
      v.rd_index = i;
      v.eval();
      w = Claim{v.rd_x, v.rd_x_id, bits_float(v.rd_cost), v.rd_tree, v.rd_parent, v.rd_parent_id};
    });
    winners.push_back(w);
  }
  last_cycles_ = cycle_;
  claims_ += claims.size();
  winners_ += winners.size();
  conflicts_ += claims.size() - winners.size();
  busy_cycles_ += cycle_;
  t = start + cfg_.clock.cycles(cycle_) - now;
}

void CommitArbiterRtl::add_counters(vp::CounterList& list, const std::string& p) const {
  list.add(p + ".rounds", rounds_);
  list.add(p + ".claims", claims_);
  list.add(p + ".winners", winners_);
  list.add(p + ".conflicts", conflicts_);
  list.add(p + ".busy_cycles", busy_cycles_);
}

void CommitArbiterRtl::reset_counters() { rounds_ = claims_ = winners_ = conflicts_ = busy_cycles_ = 0; }

}  // namespace arborist::rtl
