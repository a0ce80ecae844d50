// An out-of-tree bench: the same seeded rounds of claims through the Commit Arbiter's TLM model
// and its Verilated RTL, both behind CommitArbiterIf; every round's winners and completion
// time must agree. Prints "arbiter_bench: N rounds, M claims, TLM = RTL" and exits 0, else
// names the first round that differs and exits 1.
#include <cstdio>
#include <cstring>
#include <random>
#include <vector>

#include <systemc>

#include "arborist/rtl/commit_arbiter_rtl.hpp"
#include "arborist/vp/toolbox/commit_arbiter.hpp"

namespace {

using arborist::vp::toolbox::Claim;
using arborist::vp::toolbox::CommitArbiter;
using arborist::vp::toolbox::CommitArbiterIf;

struct Bench : sc_core::sc_module {
  SC_HAS_PROCESS(Bench);
  explicit Bench(sc_core::sc_module_name n) : sc_module(n), tlm("tlm", cfg), rtl("rtl", cfg) { SC_THREAD(run); }

  void run() {
    std::mt19937 gen(7);
    std::vector<Claim> round, wt, wr;
    for (unsigned r = 0; r < kRounds; ++r) {
      round.clear();
      for (unsigned k = 0, n = gen() % 64; k < n; ++k) {
        const uint32_t x_id = gen() % 40;
        round.push_back({x_id + 100, x_id, 0.5f * float(gen() % 6), uint32_t(gen() % 4), gen() % 512, gen() % 512});
      }
      claims += round.size();
      sc_core::sc_time tt = sc_core::SC_ZERO_TIME, tr = sc_core::SC_ZERO_TIME;
      static_cast<CommitArbiterIf&>(tlm).resolve(round, wt, tt);
      static_cast<CommitArbiterIf&>(rtl).resolve(round, wr, tr);
      bool same = tt == tr && wt.size() == wr.size();
      for (size_t k = 0; same && k < wt.size(); ++k)
        same = wt[k].x == wr[k].x && wt[k].tree == wr[k].tree && wt[k].parent == wr[k].parent &&
               std::memcmp(&wt[k].cost, &wr[k].cost, sizeof(float)) == 0;
      if (!same) {
        std::fprintf(stderr, "arbiter_bench: round %u differs: TLM %zu winners at %s, RTL %zu at %s\n", r, wt.size(),
                     tt.to_string().c_str(), wr.size(), tr.to_string().c_str());
        failed = true;
        return;
      }
      sc_core::wait(tt);
    }
  }

  static constexpr unsigned kRounds = 2000;
  CommitArbiter::Config cfg;
  CommitArbiter tlm;
  arborist::rtl::CommitArbiterRtl rtl;
  size_t claims = 0;
  bool failed = false;
};

}  // namespace

int sc_main(int, char*[]) {
  Bench bench("bench");
  sc_core::sc_start();
  if (bench.failed) return 1;
  std::printf("arbiter_bench: %u rounds, %zu claims, TLM = RTL\n", Bench::kRounds, bench.claims);
  return 0;
}
