#pragma once
// Runs a test's body inside the simulation, in an SC_THREAD (the blocks under test call
// sc_time_stamp() and b_transport, which need a running process). One per process: SystemC
// cannot be reset, so each test case is its own ctest entry.
#include <functional>
#include <utility>

#include <systemc>

namespace arborist::vp::test {

struct Runner : sc_core::sc_module {
  std::function<void()> body;
  SC_HAS_PROCESS(Runner);
  Runner(sc_core::sc_module_name n, std::function<void()> b) : sc_module(n), body(std::move(b)) { SC_THREAD(run); }
  void run() { body(); }
};

// Elaborates, runs `body` in a thread, returns when it is done.
inline void run_in_thread(std::function<void()> body) {
  Runner r("runner", std::move(body));
  sc_core::sc_start();
}

inline sc_core::sc_time ns(double v) { return sc_core::sc_time(v, sc_core::SC_NS); }

}  // namespace arborist::vp::test
