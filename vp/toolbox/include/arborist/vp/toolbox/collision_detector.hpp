#pragma once
// The Toolbox's collision detector: `units` Collision Detection Units behind one fixed
// edge-validity request/response interface (paper, "Collision Detector"). A request carries
// an edge's endpoints (or one state) in float32 and gets one bit back: valid or collision.
//
// Semantics: exactly the golden validators' (workloads/collision_semantics.hpp, the same
// templates): 2D supercover cell traversal, 3D voxel traversal in voxel units, planar arms by
// joint steps with forward kinematics and per-link Bresenham rasterisation, or OMPL-style
// discrete states; all in float64 on the float32 endpoints converted exactly. Every cell the
// rule inspects inside the map is read from the map memory through the MemPort (a per-unit
// line buffer keeps the last map-memory row read); cells outside the map are blocked and
// never read.
//
// Timing (loosely timed): a request issued at local time t takes the unit that is free
// earliest (ties: the lowest index); waiting for it is a stall. The unit then works
// sequentially: fixed cycle costs per operation (Config) and the map memory's own latency and
// bank conflicts for each row it reads. On return t is when the response is out.
//
// Design, map layout, parameters and counters: docs/accel/collision.md.
#include <cstdint>
#include <string>
#include <vector>

#include <systemc>

#include "arborist/vp/common/limits.hpp"
#include "arborist/vp/common/mem_port.hpp"
#include "arborist/vp/common/params.hpp"
#include "arborist/vp/common/timeline.hpp"
#include "arborist/vp/common/types.hpp"
#include "arborist/vp/toolbox/collision_if.hpp"
#include "arborist/vp/toolbox/map_image.hpp"
#include "arborist/workloads/collision_semantics.hpp"

namespace arborist::vp {
class CounterList;
}

namespace arborist::vp::toolbox {

class CollisionDetector : public sc_core::sc_module, public CollisionIf {
 public:
  static constexpr const char* kMsgType = "arborist/vp/toolbox/collision";

  struct Config {
    unsigned units = 8;                   // Collision Detection Units (paper: eight)
    accel::Clock clock{};                 // the accelerator's clock (500 MHz)
    unsigned request_cycles = 1;          // take a request: endpoints into the unit
    unsigned response_cycles = 1;         // the valid/collision bit out
    unsigned state_check_cycles = 1;      // one state's bounds compare and cell index (floor; voxels: (p - o) / res)
    unsigned traversal_setup_cycles = 4;  // traversal start: deltas, 1 / delta and t_max per axis
    unsigned cell_step_cycles = 1;        // one cell inspected: traversal / Bresenham step, map byte test
    unsigned edge_setup_cycles = 8;       // discrete / joint-step count n = ceil(len / res) (sqrt, divide)
    unsigned interpolate_cycles = 2;      // one interpolated state a + (b - a) k / n (+ wrap)
    unsigned sincos_cycles = 4;           // cos and sin of one joint angle (one shared unit)
    unsigned fk_link_cycles = 2;          // p_{i+1} = p_i + L (cos, sin), the link's bounds and Bresenham setup
    unsigned line_bytes = 8;              // per-unit line buffer: one aligned map-memory row (0: none, byte reads)
  };

  // Its parameters under `prefix`, their defaults this Config's (docs/accelerator.md).
  static void declare_params(ParamSet& p, const std::string& prefix);
  static Config read_params(const ParamSet& p, const std::string& prefix, const accel::Clock& clock);

  // Ok until something goes wrong; configure() resets it. BadMap: the geometry given to
  // configure() is not usable (every check answers invalid without a read). MapReadError: a
  // map read was answered with a TLM error (a map larger than the map memory): that check
  // and every later one answers invalid (the error is sticky until configure()).
  enum class Status { Ok, BadMap, MapReadError };

  accel::MemPort map_port{"map_port"};  // to the map memory (map bytes at address 0)

  CollisionDetector(sc_core::sc_module_name name, const Config& config);

  const Config& config() const { return cfg_; }

  // At query start: the map registers. The map bytes are already in the map memory at 0.
  // Frees every unit, empties the line buffers, clears the status (not the counters).
  void configure(const MapGeometry& geometry) override;

  // One request. `t` is the caller's local time (offset from sc_time_stamp()) at issue; on
  // return, when the response is out. The answer is the golden StateValidator::edge_valid /
  // valid of the matching validator in the configured edge mode.
  bool edge_valid(const float* a, const float* b, sc_core::sc_time& t) override;
  bool state_valid(const float* q, sc_core::sc_time& t) override;
  // A step's edges, served in issue-time order, each as edge_valid at its issue time.
  void edge_valid_batch(const std::vector<EdgeRequest>& in, std::vector<EdgeResponse>& out) override;
  bool read_error() const override { return status_ == Status::MapReadError; }
  // Inside the configured space (every coordinate a number in [lo, hi)): the comparator the
  // load stream passes through, no map access and no time of its own.
  bool inside_space(const float* q) const override;

  Status status() const { return status_; }
  uint64_t error_address() const { return error_address_; }  // MapReadError: the row it failed on
  // The warning of a map read that answered `rs`, from `who`.
  static std::string read_error_message(const std::string& who, uint32_t bytes, uint64_t row,
                                        tlm::tlm_response_status rs);
  const MapGeometry& geometry() const { return geom_; }

  // prefix.{checks, edge_checks, edges_valid, edges_invalid, state_checks, states_valid,
  // states_invalid, cells_read, cells_outside, line_hits, map_reads, map_read_errors,
  // busy_cycles, stall_cycles}, then per unit prefix.unit<i>.{checks, busy_cycles}.
  void add_counters(CounterList& list, const std::string& prefix) const;
  void reset_counters();
  // Records each unit's checks ("edge", "state") on `tl` (null: none).
  void set_timeline(Timeline* tl);

  struct Counters {
    uint64_t edge_checks = 0, edges_valid = 0, edges_invalid = 0;
    uint64_t state_checks = 0, states_valid = 0, states_invalid = 0;
    uint64_t cells_read = 0;     // cells inspected inside the map (each a map byte tested)
    uint64_t cells_outside = 0;  // cells inspected outside the map (blocked, no read)
    uint64_t line_hits = 0;      // cells_read served by the unit's line buffer
    uint64_t map_reads = 0;      // TLM reads issued to the map memory
    uint64_t map_read_errors = 0;
    uint64_t busy_cycles = 0;   // summed over the units: request taken .. response out
    uint64_t stall_cycles = 0;  // summed over the requests: issue .. a unit takes it
  };
  const Counters& counters() const { return ctr_; }
  struct UnitCounters {
    uint64_t checks = 0, busy_cycles = 0;
  };
  std::vector<UnitCounters> unit_counters() const;
  // The counters add_counters lists, from `c` and `units` (those of the RTL too: CollisionRtl).
  static void list_counters(CounterList& list, const std::string& prefix, const Counters& c,
                            const std::vector<UnitCounters>& units);

 private:
  struct Unit {
    uint64_t free_cycle = 0;    // absolute cycle the unit can take the next request
    uint64_t line_tag = ~0ull;  // map-memory address of the buffered row (~0: none)
    std::vector<uint8_t> line;
    uint64_t checks = 0, busy_cycles = 0;
  };
  // One request in flight on one unit.
  struct Job {
    Unit* unit;
    sc_core::sc_time local;  // the unit's local time (offset from sc_time_stamp())
    uint64_t pending = 0;    // compute cycles not yet added to `local`
  };

  Job begin(sc_core::sc_time& t, uint64_t& start_cycle);
  void finish(Job& job, uint64_t start_cycle, sc_core::sc_time& t, const char* what);
  void spend(Job& job, unsigned cycles) { job.pending += cycles; }
  void flush(Job& job);

  bool usable() const { return status_ == Status::Ok; }
  // The map byte of a cell (x, y, z), through the line buffer and the MemPort.
  bool blocked(Job& job, long x, long y, long z);
  bool state_ok(Job& job, const double* q);
  bool arm_pose_ok(Job& job, const double* q);
  bool edge_ok(Job& job, const double* a, const double* b);

  Config cfg_;
  MapGeometry geom_;
  Space space_;
  ArmGeometry arm_;
  double joint_step_ = 0.0;
  Status status_ = Status::BadMap;
  uint64_t error_address_ = 0;
  std::vector<Unit> units_;
  Timeline* tl_ = nullptr;
  std::vector<Timeline::Track> tracks_;  // per unit
  std::vector<uint32_t> order_;          // edge_valid_batch: the issue order
  Counters ctr_;
};

}  // namespace arborist::vp::toolbox
