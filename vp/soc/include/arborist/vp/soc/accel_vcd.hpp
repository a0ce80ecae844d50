#pragma once
// The accelerator's signals in the SystemC trace (`arborist-vp run --trace FILE.vcd`): its
// phase, whether it is busy, and per block how many of its units are busy, from the run's
// timeline. The control layer runs ahead of the kernel's time (temporal decoupling), so these
// are not sampled by the kernel: they are merged into the closed VCD file at the simulated
// times the blocks recorded, under the scope `accel`:
//   accel.phase     0 idle, 1 LOAD, 2 BUILD, 3 SEARCH, 4 WRITEBACK, 5 ITERATIONS
//   accel.busy      1 from START to the end of the last phase
//   accel.<block>.<unit>_busy   the block's units of that kind in a busy interval (kd_search.TTU_busy,
//                   kd_search.BU_busy, collision.unit_busy, ...)
#include <string>

namespace arborist::vp {

class Timeline;

// Adds the accelerator's signals of `timeline` to the VCD file at `path` (as SystemC wrote
// it), rewriting it in place. Returns "" or what is wrong (the file is then left as it was).
std::string add_accel_signals(const std::string& path, const Timeline& timeline);

}  // namespace arborist::vp
