#pragma once
// The timeline of one run (`arborist-vp run --timeline FILE.json`): every busy interval of a
// block's unit as a slice, and counters sampled by the control unit, written as a Chrome /
// Perfetto trace (the Trace Event JSON format: a process per block, a thread per unit, "X"
// events for the slices, "C" events for the counters, times in microseconds).
//
// The top (ArboristAccel) hands each block a Timeline* once, null when no timeline is asked
// for: a block records with `if (tl_) tl_->slice(...)`, so a run without one pays one pointer
// test per interval. Recording only reads the times the blocks already compute: it never moves
// simulated time or changes a result. Slice and counter names are string literals (kept as
// pointers); the output is the same bytes for the same run.
#include <cstdint>
#include <string>
#include <vector>

#include <systemc>

namespace arborist::vp {

class Timeline {
 public:
  using Track = uint32_t;

  // The track of unit `unit` of block `block` (a process per block, a thread per unit, both in
  // the order of their first call). The same names give the same track.
  Track track(const std::string& block, const std::string& unit);
  // A busy interval of a track, [begin, end] in absolute simulated time; `what` names what the
  // unit did (a string literal). An empty or reversed interval is not kept.
  void slice(Track track, const sc_core::sc_time& begin, const sc_core::sc_time& end, const char* what) {
    if (end > begin) slices_.push_back({track, what, begin.value(), end.value()});
  }
  // A sample of counter `name` (a string literal) of the block that `track` belongs to.
  void counter(Track track, const char* name, const sc_core::sc_time& at, uint64_t value) {
    counters_.push_back({track, name, at.value(), value});
  }
  // The end of the run (the trace's last time, in its otherData).
  void set_end(const sc_core::sc_time& end) { end_ = end.value(); }

  size_t tracks() const { return tracks_.size(); }
  // Calls f(block, unit, what, begin, end) for every slice, in the order they were recorded
  // (times in units of the time resolution).
  template <class F>
  void for_each_slice(F&& f) const {
    for (const Slice& s : slices_) {
      const TrackId& id = tracks_[s.track];
      f(procs_[id.pid].name, procs_[id.pid].threads[id.tid], s.what, s.begin, s.end);
    }
  }
  size_t slices() const { return slices_.size(); }
  // The trace as JSON text (deterministic: the same recording, the same bytes).
  std::string text() const;
  // Writes text() to a temporary file beside `path` and renames it into place. Returns "" or,
  // when the file cannot be written, why (nothing is left behind).
  std::string write(const std::string& path) const;

 private:
  struct Proc {
    std::string name;
    std::vector<std::string> threads;
  };
  struct TrackId {
    uint32_t pid, tid;
  };
  struct Slice {
    Track track;
    const char* what;
    uint64_t begin, end;  // in units of the time resolution
  };
  struct Sample {
    Track track;
    const char* name;
    uint64_t at, value;
  };
  std::vector<Proc> procs_;
  std::vector<TrackId> tracks_;
  std::vector<Slice> slices_;
  std::vector<Sample> counters_;
  uint64_t end_ = 0;
};

}  // namespace arborist::vp
