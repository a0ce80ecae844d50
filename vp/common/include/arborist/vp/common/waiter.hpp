#pragma once
// The one object through which a block waits in the kernel on behalf of the accelerator's
// control thread: it keeps the interrupt horizon, the absolute time the thread next resumes
// (while a query runs, nothing the core can see changes before it). Every wait of the query,
// the control unit's own and those of the blocks it calls (the KD-tree constructor's), goes
// through here, so the horizon is right whichever block is waiting.
#include <systemc>

namespace arborist::vp::accel {

class Waiter {
 public:
  // wait(d) in the calling thread, the horizon set to now + d first.
  void wait(const sc_core::sc_time& d) {
    horizon_ = sc_core::sc_time_stamp() + d;
    sc_core::wait(d);
  }
  // Waits the caller's local time off (the kernel catches up with it); local is zero after.
  void sync(sc_core::sc_time& local) {
    wait(local);
    local = sc_core::SC_ZERO_TIME;
  }
  // Waits for `e`, which only a register write notifies (with resume_at): until it comes,
  // nothing the core can see changes, so the horizon is the end of time.
  void wait(sc_core::sc_event& e) {
    horizon_ = sc_core::sc_max_time();
    sc_core::wait(e);
  }
  // Marks a resume that is not a wait (the START write's delay): the horizon is `at` (absolute).
  void resume_at(const sc_core::sc_time& at) { horizon_ = at; }
  const sc_core::sc_time& horizon() const { return horizon_; }

 private:
  sc_core::sc_time horizon_ = sc_core::SC_ZERO_TIME;
};

}  // namespace arborist::vp::accel
