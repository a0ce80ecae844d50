#pragma once
// The Commit Arbiter (docs/accel/toolbox.md): the paper's atomic min over one round's
// relaxation claims. For each claimed node x the claim with the lowest (cost, tree,
// parent_id) wins (the golden Arborist's claim order; the parent and x slots break the tie
// between claims equal in all of these, which a consistent control unit never issues);
// the winners come out in ascending x_id, the order the golden commits them in. The result
// does not depend on the order the claims arrive in. Claims stream in `claims_per_cycle` a
// cycle into a comparator table indexed by x; each compare-and-replace takes
// `compare_cycles` (pipelined), and the table is read out in x_id order.
#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

#include <systemc>

#include "arborist/vp/common/types.hpp"
#include "arborist/vp/common/counter_list.hpp"
#include "arborist/vp/common/params.hpp"
#include "arborist/vp/common/timeline.hpp"
#include "arborist/vp/toolbox/commit_arbiter_if.hpp"

namespace arborist::vp::toolbox {

class CommitArbiter : public sc_core::sc_module, public CommitArbiterIf {
 public:
  struct Config {
    unsigned claims_per_cycle = 1;
    unsigned compare_cycles = 1;
    accel::Clock clock;
  };

  // Its parameters under `prefix`, their defaults this Config's (docs/accelerator.md).
  static void declare_params(ParamSet& p, const std::string& prefix);
  static Config read_params(const ParamSet& p, const std::string& prefix, const accel::Clock& clock);

  // "" when the configuration is usable, else what is wrong with it.
  static std::string config_error(const Config& config);
  // a wins over b for the same x: lower cost, then lower tree, then lower parent_id (then the
  // lower parent slot and x slot, a total order).
  static bool beats(const Claim& a, const Claim& b);

  CommitArbiter(sc_core::sc_module_name name, const Config& cfg);  // throws std::invalid_argument on a config_error
  // One round's claims -> for each x the minimum claim by (cost, tree, parent_id), winners in ascending x_id
  // (exactly the golden's claim_less order and "keep the first per x"). Deterministic whatever the input order.
  void resolve(const std::vector<Claim>& claims, std::vector<Claim>& winners, sc_core::sc_time& t) override;

  // The cycles resolving `claims` claims takes (0 for none).
  uint64_t resolve_cycles(size_t claims) const;

  const Config& config() const { return cfg_; }
  // prefix.{rounds,claims,winners,conflicts,busy_cycles}; conflicts = claims that lost.
  void add_counters(CounterList& list, const std::string& prefix) const;
  // Zeroes what add_counters lists (at START: the counter window is one query).
  void reset_counters();
  // Records each round's resolution ("resolve") on `tl` (null: none).
  void set_timeline(Timeline* tl) {
    tl_ = tl;
    if (tl) track_ = tl->track("arbiter", "arbiter");
  }

 private:
  Timeline* tl_ = nullptr;
  Timeline::Track track_ = 0;
  Config cfg_;
  std::vector<Claim> table_;                     // one entry per claimed x, then sorted by x_id
  std::unordered_map<uint32_t, size_t> index_;   // x_id -> its table_ entry
  uint64_t rounds_ = 0, claims_ = 0, winners_ = 0, conflicts_ = 0, busy_cycles_ = 0;
};

}  // namespace arborist::vp::toolbox
