#pragma once
// The RTL blocks' waveforms (arborist-vp run --wave): what a block's FST file holds, and the
// GTKWave save file that opens it with the block's signals in one group.
#include <cstdint>
#include <string>
#include <vector>

namespace arborist::rtl {

struct WaveSignal {
  std::string name;  // as GTKWave names it: TOP.commit_arbiter.in_x[31:0]
  uint32_t bits = 0;
};

struct WaveInfo {
  std::vector<WaveSignal> signals;  // the top module's own, in declaration order (no array elements)
  uint64_t vars = 0, end_time = 0;  // every variable of the file; its last time stamp
};

// Reads the FST file's header and hierarchy; throws std::runtime_error naming the file when it
// cannot be read as FST.
WaveInfo read_fst(const std::string& path);

// A GTKWave save file that opens `dumpfile` with `signals` in one group named `group`.
std::string gtkw_text(const std::string& dumpfile, const std::string& group, const std::vector<WaveSignal>& signals);

}  // namespace arborist::rtl
