#pragma once
// The control unit: the accelerator's configurable control layer, here running FMT* on the
// shared execution substrate. It owns the query's life: START (the registers are sampled and
// checked; a bad value is an error code, never a crash), LOAD (DMA into Point Memory and map
// memory), BUILD (the KD-tree constructor, the state table), SEARCH (the wavefront loop below),
// WRITEBACK (path, header and counters to system RAM by DMA), then STATUS and the interrupt.
//
// One wavefront step, as the paper's datapath runs it:
//   tree unit pops z -> Near(z) from the neighbour cache, or a radius query on the TTUs/BUs
//   (through the Balance FIFO into the cache) -> the query identifier reads the neighbours'
//   points and states and keeps the unvisited ones -> for each, Near(x) (cache or query, the
//   queries in parallel on the TTUs) -> the min-connect units pick y* -> the collision units
//   check (y*, x) -> commits write the state table; z closes, the new nodes enter the heap.
// Time is loosely timed: every block returns when its part is done; the loop synchronises
// with the kernel only between wavefront steps, so simulated time does not depend on the
// quantum.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <systemc>

#include "arborist/regmap/arborist_regs.hpp"
#include "arborist/vp/common/counter_list.hpp"
#include "arborist/vp/common/limits.hpp"
#include "arborist/vp/common/mem_port.hpp"
#include "arborist/vp/common/params.hpp"
#include "arborist/vp/common/timeline.hpp"
#include "arborist/vp/common/types.hpp"
#include "arborist/vp/common/waiter.hpp"
#include "arborist/vp/control/query_config.hpp"
#include "arborist/vp/control/query_decoder.hpp"
#include "arborist/vp/kdtree/batch_sampler_if.hpp"
#include "arborist/vp/kdtree/kd_if.hpp"
#include "arborist/vp/lpe/reorder_buffer.hpp"
#include "arborist/vp/memory/dma_if.hpp"
#include "arborist/vp/memory/point_memory_if.hpp"
#include "arborist/vp/pqr/balance_fifo_if.hpp"
#include "arborist/vp/pqr/bounded_fifo.hpp"
#include "arborist/vp/pqr/neighbour_cache_if.hpp"
#include "arborist/vp/pqr/query_identifier_if.hpp"
#include "arborist/vp/toolbox/arborist_manager_if.hpp"
#include "arborist/vp/toolbox/collision_if.hpp"
#include "arborist/vp/toolbox/commit_arbiter_if.hpp"
#include "arborist/vp/toolbox/min_connect_if.hpp"
#include "arborist/vp/toolbox/split_detector_if.hpp"
#include "arborist/vp/toolbox/sram_heap.hpp"
#include "arborist/vp/toolbox/tree_unit_if.hpp"
#include "arborist/workloads/space.hpp"

namespace arborist::vp {

class AccelRegBlock;
class MultiBankSram;
// The Toolbox blocks the control layer names most, unqualified in its files.
using toolbox::MinConnectIf;
using toolbox::SramHeap;
using toolbox::TreeUnitIf;

class ControlUnit : public sc_core::sc_module {
 public:
  // The blocks the control layer drives, each behind its interface (<block>_if.hpp): the top
  // chooses the implementation (the TLM model, or a transactor to an RTL model).
  struct Blocks {
    AccelRegBlock* regs;
    DmaIf* dma;
    PointMemoryIf* points;
    const MultiBankSram* point_sram;  // Point Memory's SRAM: BANK_CONFLICTS (null: none counted)
    kdtree::KdIf* kd;
    pqr::NeighbourCacheIf* ncache;
    pqr::BalanceFifoIf* bfifo;
    pqr::QueryIdentifierIf* qid;
    std::vector<TreeUnitIf*> trees;  // the Tree Units; FMT* uses the first, BFMT* the first two
    MinConnectIf* min_connect;
    toolbox::CollisionIf* collision;
    toolbox::ArboristManagerIf* manager;
    toolbox::SplitDetectorIf* split;
    toolbox::CommitArbiterIf* arbiter;
    kdtree::BatchSamplerIf* sampler;  // IAFMT*/IABFMT*: re-sampling between iterations
    // The reorder buffers, one per Tree Unit (at least one), all of Config::lpe's capacity.
    std::vector<lpe::ReorderBufferIf*> robs;
  };
  struct Config {
    accel::Clock clock;
    uint64_t ram_base = 0x80000000u, ram_size = 0;  // the system-RAM window DMA addresses must lie in
    uint64_t state_mem_bytes = 0, map_mem_bytes = 0;
    uint64_t kd_index_bytes = UINT64_MAX;  // the KD index memory (slot -> id, 4 B per node)
    uint64_t kd_tree_bytes = UINT64_MAX;   // the KD tree memory (header and node records)
    uint32_t kd_bucket_size = 32;          // the KD-tree's leaf bucket size (the host build's request)
    uint32_t max_trees = 1;                // Tree Units instantiated (CAPS.MAX_TREES)
    uint32_t max_hist_bins = 1024;         // the Split Detector's bins per axis
    uint32_t variants_mask = 1u;           // the variants the control layer runs (bit per regmap::Variant)
    unsigned issue_cycles = 1;             // control-unit cycles to dispatch one step of the loop
    unsigned commit_cycles = 1;            // per committed node: the state write and heap hand-off
    // IAFMT*/IABFMT*: the radius unit's latency for r_k (a binary64 log, divide and pow).
    unsigned radius_cycles = 64;
    // The storage a neighbour list in flight has between the KD-tree subsystem and min-connect
    // (entries: the ring's with the neighbour cache, else the list FIFO's) and the valid-query
    // buffer, which holds each x from the query identifier until its step completes
    // (docs/accel/pqr.md, "Bounded list and valid-query storage").
    uint32_t list_entries = 2048;
    uint32_t valid_entries = 32;
    // The control thread synchronises with the kernel between wavefront steps once its local
    // time has run this far ahead: its own period, not the core's quantum, so when it sees an
    // ABORT (at its first resume after the write) does not depend on core.quantum_ns.
    sc_core::sc_time sync_period = sc_core::sc_time(1, sc_core::SC_US);
    lpe::ReorderBuffer::Config lpe;  // the Look-ahead Planning Engine's reorder buffer (one per Tree Unit)
  };

  // Its own parameters under `prefix` (accel.control), their defaults this Config's; the
  // memory sizes, the RAM window, the tree count and the variants are the top's to fill in.
  static void declare_params(ParamSet& p, const std::string& prefix);
  static Config read_params(const ParamSet& p, const std::string& prefix, const accel::Clock& clock);

  // Ports of the control unit itself: Point Memory (z's point, y*'s point, the path's states)
  // and the state table (reading the path back).
  accel::MemPort point_port;
  accel::MemPort state_port;
  accel::MemPort map_port;     // the DMA's write side into map memory
  accel::MemPort pointw_port;  // the DMA's write side into Point Memory
  // The host build (kd_host_build.cpp): reading the ids out of the KD index memory, and the
  // DMA's write side into it and into the KD tree memory.
  accel::MemPort kd_index_port;
  accel::MemPort kd_tree_port;

  ControlUnit(sc_core::sc_module_name name, const Config& cfg, const Blocks& b);

  // The register block's CTRL hook: START / ABORT written at the initiator's local time.
  void command(regmap::Reg r, uint32_t bits, const sc_core::sc_time& delay);
  bool busy() const { return busy_; }
  // Records the query's phases on `tl` (null: none), one slice each on the control unit's track,
  // and samples its counters at each wavefront step and phase end (docs/cli.md, --timeline).
  void set_timeline(Timeline* tl) {
    tl_ = tl;
    if (tl) track_ = tl->track("control", "phases");
  }
  // The query's cycles: CYCLES once it ended; while it runs, from START to the kernel's now
  // (what a stopped simulation ran of it).
  uint64_t cycles_so_far() const;
  // The earliest time the interrupt line (and every register the query writes) may change:
  // while a query runs, when the control thread next resumes; idle, never (only a register
  // access, which the core sees, starts a query). The core does not run past it unsynchronised.
  sc_core::sc_time irq_horizon() const { return busy_ ? waiter_.horizon() : sc_core::sc_max_time(); }

  // Every block's counters, in the counter window's order (valid after a query).
  const CounterList& counters() const { return snapshot_; }
  // Query results for the front end (also in registers and RAM).
  struct Summary {
    bool done = false, found = false;
    uint32_t error = 0;
    std::string message;  // what the error was about, empty when none
    std::vector<uint32_t> path_ids;
    float path_cost = 0.0f;
    uint64_t cycles = 0, build_cycles = 0, search_cycles = 0, dma_cycles = 0, expansions = 0;
    uint32_t iterations = 0, path_iteration = 0;  // IAFMT*/IABFMT*: iterations run, the path's
  };
  const Summary& summary() const { return sum_; }
  // What the query decoder checks the registers against at START (this chip's memories and
  // the variants it runs).
  DecoderLimits decoder_limits() const;
  void collect_counters(CounterList& list) const;
  // Zeroes the control unit's own counters (collect_counters, the informed and host-build
  // ones); the thread calls it when a query starts, before the other blocks' (on_reset_counters).
  void reset_counters();
  // Whether the last query ran an iterative variant (IAFMT*, IABFMT*): its counters then include
  // the iteration loop's (collect_informed_counters) and the batch sampler's.
  bool iterative() const;
  void collect_informed_counters(CounterList& list) const;
  // Whether the last query had the host core build its KD-trees (PLANNER_OPTS.KD_HOST_BUILD):
  // its counters then include the handshake's (accel.control.host_build.*).
  bool host_build_mode() const { return q_.kd_host_build; }
  void collect_host_build_counters(CounterList& list) const;
  // Who gathers every block's counters for the snapshot (the accelerator top).
  void on_collect(std::function<void(CounterList&)> fn) { collect_ = std::move(fn); }
  // Who zeroes every block's counters when a query starts (the accelerator top): the counter
  // window and the snapshot count one query.
  void on_reset_counters(std::function<void()> fn) { reset_counters_ = std::move(fn); }
  // Called when a query starts (true: at the START write) and when it ends (false: at the end
  // of the query's time); the platform withdraws the core's DMI to system RAM in between.
  void on_busy(std::function<void(bool)> fn) { busy_fn_ = std::move(fn); }

 private:
  void thread();
  void start(const sc_core::sc_time& delay);     // CTRL.START
  void kd_ready(const sc_core::sc_time& delay);  // CTRL.KD_READY
  void refuse(regmap::ErrorCode code);           // a refused command: CMD_ERROR, IRQ_STATUS.ERROR
  // Each returns the error code (NONE = 0) and fills sum_.message.
  uint32_t sample_and_check();
  uint32_t load(sc_core::sc_time& t);
  uint32_t check_samples();
  uint32_t build(sc_core::sc_time& t);
  // The KD-tree of the n points in Point Memory (ids in the index memory when ids_loaded, else
  // id = slot), by the on-chip constructor or, with PLANNER_OPTS.KD_HOST_BUILD, by the host
  // core (host_build). Sets start_slot_/goal_slot_. `iteration`: 0 for BUILD, k for IAFMT's k.
  uint32_t build_kd(uint32_t n, bool ids_loaded, uint32_t iteration, sc_core::sc_time& t);
  // kd_host_build.cpp: the request to HOST_KD_ADDR by DMA, STATE HOST_BUILD and its interrupt,
  // the wait for CTRL.KD_READY (or ABORT), the tree image back into the KD memories by DMA.
  uint32_t host_build(uint32_t n, bool ids_loaded, uint32_t iteration, kdtree::BuildResult& kr, sc_core::sc_time& t);
  uint32_t search(sc_core::sc_time& t);
  // The variants' policies on the shared datapath, one file each (search_<variant>.cpp).
  uint32_t search_fmt(sc_core::sc_time& t);
  // FMT* (two = false) and BFMT* (two = true) with LOOKAHEAD > 0 (lookahead_fmt.cpp): the
  // Look-ahead Planning Engine's stages on the Tree Units' reorder buffers, a time-ordered
  // scheduler of issue and commit.
  uint32_t search_lpe(bool two, sc_core::sc_time& t);
  // ARBORIST_EXACT (lookahead_exact.cpp): FMT*'s expansions in FMT*'s order, the open set split
  // over NUM_TREES Tree Units by slabs of the space, each speculating into its own buffer; the
  // commit takes the global minimum.
  uint32_t search_exact(sc_core::sc_time& t);
  // The LPE's issue on Tree Unit j: its heap's top into its buffer, executed as a step with its
  // edges held back (reverse: BFMT*'s B tree). goal_stops: the goal is not expanded (FMT*).
  uint32_t lpe_issue(unsigned j, bool reverse, bool goal_stops);
  // (g, id) order of two wavefront nodes; ids read from unit's state table on a tie of g.
  bool lpe_before(unsigned unit, float ga, accel::Slot a, float gb, accel::Slot b, sc_core::sc_time& t, bool& ok);
  uint64_t lpe_exact_in_flight_sum_ = 0, lpe_exact_switches_ = 0;
  // BFMT*'s best meeting so far: its cost gF + gB, the node, its id (the tie-break).
  struct Meeting {
    float best;
    accel::Slot slot;
    uint32_t id;
  };
  // BFMT*'s commit of the step's x's on tree k (0 F, 1 B): the connected x's New in k's table,
  // z closed (popped first when `pop`), the new nodes open and pushed, each a meeting when the
  // other tree has reached it.
  uint32_t commit_bfmt_step(int k, accel::Slot z, bool pop, Meeting& mt, sc_core::sc_time& t);
  // Arborist with LOOKAHEAD > 0 (lookahead_arborist.cpp): each Tree Unit's open set is its heap
  // and its reorder buffer's entries; the Manager reads and pops through this view.
  bool lpe_empty(unsigned unit) const;
  void lpe_reset(unsigned unit);  // an empty buffer (its pins released), for a new tree or query
  // The view's minimum: the head entry, or, when the heap's top or a younger entry comes first
  // (an order mismatch), the heap's top once the whole buffer is flushed back into it.
  SramHeap::Entry lpe_top(unsigned unit, sc_core::sc_time& t, bool& ok);
  bool lpe_pop(unsigned unit, sc_core::sc_time& t);  // the minimum lpe_top gave
  bool lpe_scan(unsigned unit, std::vector<SramHeap::Entry>& out, sc_core::sc_time& t);
  // Entries from `seq` to the tail back into the unit's heap (mismatch handling).
  uint32_t lpe_flush(unsigned unit, uint64_t seq, sc_core::sc_time& t);
  // The round's top z of `unit` as its buffer's head (popped from the heap unless it is the head
  // already, speculated). Returns whether the head had been issued ahead (a speculation hit).
  bool lpe_adopt(unsigned unit, const SramHeap::Entry& z, sc_core::sc_time& t, bool& ok);
  // Speculative issue for `tree` on `unit` from absolute time `start`, while its window has room.
  uint32_t lpe_issue_ahead(unsigned unit, uint32_t tree, const sc_core::sc_time& start);
  // Whether the round's choices for `tree`'s x's (xs_) equal what its head computed at issue.
  bool lpe_choices_hold(unsigned unit, uint32_t tree) const;
  std::vector<sc_core::sc_time> lpe_issue_free_;  // per unit: absolute, after its last speculative pop
  // FMT*'s commit of the step's x's (xs_[0, nx_)) on `tree`: the connected x's New, z closed
  // (popped first when `pop`), the new nodes open and pushed. t: from the step's issue to the end.
  uint32_t commit_fmt_step(TreeUnitIf& tree, accel::Slot z, bool pop, sc_core::sc_time& t);
  uint32_t search_arborist(sc_core::sc_time& t);
  uint32_t search_bfmt(sc_core::sc_time& t);
  // IAFMT*/IABFMT* (search_informed.cpp): the iterations after the first search and its
  // writeback, each a BUILD (prune, batch, rebuild) and a SEARCH, and a WRITEBACK when the
  // path improves. The phases' cycles add to sum_'s.
  uint32_t run_informed(sc_core::sc_time& t);
  // One batch: prune the n samples, draw and append, close the node set; nk = kept + added
  // (0: nothing added).
  uint32_t next_batch(uint32_t n, uint32_t& nk, sc_core::sc_time& t);
  // After a build: the state tables, the search's radius and the datapath's per-query state
  // for `n` nodes.
  uint32_t prepare_search(uint32_t n, float radius, sc_core::sc_time& t);
  // The found path read back (slots, ids, cost; the states when they are written or summed).
  struct PathRead {
    std::vector<accel::Slot> slots;
    std::vector<uint32_t> ids;
    std::vector<float> states;
    float cost = 0.0f;
    bool overflow = false;
  };
  uint32_t read_path(PathRead& p, sc_core::sc_time& t);
  uint32_t write_result(const PathRead& p, sc_core::sc_time& t);
  uint64_t cycle_at(const sc_core::sc_time& local) const {
    return cfg_.clock.cycle_of(sc_core::sc_time_stamp() + local);
  }
  bool two_trees() const;  // BFMT*, IABFMT*: a forward and a backward tree, a state table each
  uint32_t writeback(sc_core::sc_time& t);
  uint32_t write_trees(sc_core::sc_time& t);
  uint32_t error(regmap::ErrorCode code, const std::string& what, int reg_offset = -1);
  // BUS_ERROR: `who` (a block, by name) got an error response.
  uint32_t bus_error(const std::string& who);
  // Near(s): from the neighbour cache, or a radius query whose list streams through the
  // Balance FIFO into the cache as the Bucket Units emit it. `q` is s's point. at[i]: when
  // out[i] is available downstream; t: the call's start in, the whole list's completion out.
  // keep = false: s leaves the wavefront for good, its list can never be read again, so it is
  // not written to the ring (it streams straight on) and a hit releases it. False on a bus error.
  // One tree's z: its point, Near(z) streaming into the query identifier, the valid x's in
  // valid_. keep: whether z's list may be read again (near's `keep`). Returns an error code.
  uint32_t identify_z(accel::Slot z, float* qz, bool keep, sc_core::sc_time& t);
  bool near(accel::Slot s, const float* q, std::vector<accel::NeighbourEntry>& out, std::vector<sc_core::sc_time>& at,
            bool keep, sc_core::sc_time& t);
  // list (list[i] out of its Bucket Unit at list_at[i]) in the order its entries leave them.
  void merge_by_arrival(const std::vector<accel::NeighbourEntry>& list, const std::vector<sc_core::sc_time>& list_at,
                        std::vector<accel::NeighbourEntry>& out, std::vector<sc_core::sc_time>& out_at);
  // A radius query's answer (list[i] out of its Bucket Unit at list_at[i], the search issued
  // at `start` and done at t) through the Balance FIFO and, kept, into the cache: out/at as
  // near() gives them, t the whole list's completion.
  void stream_list(accel::Slot s, bool keep, std::vector<accel::NeighbourEntry>& list,
                   std::vector<sc_core::sc_time>& list_at, const sc_core::sc_time& start, sc_core::sc_time& t,
                   std::vector<accel::NeighbourEntry>& out, std::vector<sc_core::sc_time>& at);

  // The wavefront step as stages, shared by the policies (and by the reorder buffer next):
  //   issue    the policy collects the step's x's (the query identifier's valid queries), each
  //            with its issue time (when it left the identifier): begin_step / add_x;
  //   execute  one batch per block over every x: Near(x) (cache lookups, the misses' radius
  //            queries in one KD batch, their lists through the Balance FIFO into the cache),
  //            min-connect, then the collision checks of the chosen edges: execute_step;
  //   complete each x's completion time (StepX::t) and the step's (the latest of them);
  //   commit   the policy writes the state table and the heaps from the answers.
  struct StepX {
    const pqr::ValidQuery* v = nullptr;  // x as the query identifier gave it (slot, point, state, at)
    MinConnectIf::Eligibility who{0, false};
    sc_core::sc_time t;  // x's local time: its issue time in, its completion out
    std::vector<accel::NeighbourEntry> near;
    std::vector<sc_core::sc_time> near_at;
    MinConnectIf::Choice ch;
    bool checked = false, edge_free = false;  // a collision check ran; its answer
    float parent_point[kMaxDims] = {};
  };
  void begin_step() { nx_ = 0; }
  StepX& add_x(const pqr::ValidQuery& v, const MinConnectIf::Eligibility& who);
  // reverse: the edge runs x -> y (BFMT*'s backward tree). improving_only: check only a
  // parent that lowers g(x) (Arborist's claims). 0 or the error code.
  // edges = false: no collision checks (the LPE checks the edges at commit).
  uint32_t execute_step(bool reverse, bool improving_only, bool edges = true);
  // execute_step on the x's [b, e), at most valid_entries of them (the valid-query buffer).
  uint32_t execute_window(size_t b, size_t e, bool reverse, bool improving_only, bool edges);
  // The collision checks of the x's [b, e) chosen edges (x.checked, x.edge_free, x.t).
  uint32_t check_edges(size_t b, size_t e, bool reverse, bool improving_only);
  // Min-connect of the window's x's. A list longer than list_entries cannot be held whole: it
  // is scanned in chunks of list_entries, chunk k entering the storage as chunk k-1's scan
  // frees it (its producer stalls meanwhile); the chunks' choices combine as one scan's.
  void min_connect_window(size_t b, size_t e);
  sc_core::sc_time step_end(const sc_core::sc_time& from) const;  // complete: the latest x, or `from`
  bool read_point(accel::Slot s, float* q, sc_core::sc_time& t);
  void finish(uint32_t code, const sc_core::sc_time& t);
  void sync(sc_core::sc_time& t);
  // --timeline: the counters at absolute time `at` (expansions, valid queries, open nodes).
  void sample_counters(const sc_core::sc_time& at);

  // The Look-ahead Planning Engine: a reorder buffer per Tree Unit, and what each entry
  // computed at issue (the valid-query buffer's x's, their lists and min-connect choices).
  struct Spec {
    std::vector<pqr::ValidQuery> valid;
    std::vector<StepX> xs;
    size_t nx = 0;
    std::vector<MinConnectIf::Choice> chosen;  // the choices of the speculation, kept for validation
    std::vector<accel::Slot> pins;             // its lists pinned in the neighbour cache (z's, the x's)
  };
  // The head of unit k's buffer revalidated at commit: its x's still unvisited, their lists back
  // from the neighbour cache, Eq. 1 on the current state table, the chosen edges checked.
  // differs: a choice other than the speculation's. Leaves the head's x's in xs_.
  uint32_t lpe_validate(unsigned k, Spec& sp, bool reverse, sc_core::sc_time& tl, bool& differs);
  // After an entry's execute: its lists pinned; at its commit or flush: released.
  void lpe_pin(Spec& sp, accel::Slot z);
  void lpe_unpin(Spec& sp);
  // Whether the pins leave room for another entry's lists (else issue stalls, counted).
  bool lpe_pin_room(unsigned unit);
  // Unit `unit`'s buffer entry `seq` (a copy; h_seq <= seq < t_seq) and its occupancy.
  lpe::ReorderBufferIf::Entry rob_entry(unsigned unit, uint64_t seq) const;
  lpe::ReorderBufferIf::Occupancy rob_occ(unsigned unit) const { return robs_[unit]->occupancy(); }
  // A transaction unit's buffer refused (the scheduler left its protocol): reported, a bus error.
  uint32_t rob_error(unsigned unit, const char* what);
  std::vector<lpe::ReorderBufferIf*> robs_;
  std::vector<lpe::ScheduleCounters> lpe_c_;  // per unit
  uint32_t rob_cap_ = 1;
  std::vector<Spec> spec_;  // per unit, per entry: spec_of
  Spec& spec_of(unsigned unit, uint64_t seq) { return spec_[unit * rob_cap_ + seq % rob_cap_]; }
  const Spec& spec_of(unsigned unit, uint64_t seq) const { return spec_[unit * rob_cap_ + seq % rob_cap_]; }
  // lpe_validate's state reads of the head's x's (reused from commit to commit).
  std::vector<TreeUnitIf::ReadRequest> state_rd_req_;
  std::vector<TreeUnitIf::ReadResponse> state_rd_resp_;
  uint64_t lpe_validation_refetches_ = 0, lpe_validated_x_ = 0, lpe_dropped_x_ = 0, lpe_goal_squashed_ = 0;
  void collect_lpe_counters(CounterList& list) const;

  Config cfg_;
  Blocks b_;
  QueryConfig q_;
  sc_core::sc_event start_ev_;
  bool busy_ = false, abort_ = false, start_while_busy_ = false;
  // The host build's handshake: the chip waits (host_wait_), CTRL.KD_READY (host_ready_) or
  // ABORT notifies host_ev_; KD_READY at any other time is HOST_BUILD_UNEXPECTED.
  sc_core::sc_event host_ev_;
  bool host_wait_ = false, host_ready_ = false, ready_unexpected_ = false;
  uint64_t host_builds_ = 0, host_wait_cycles_ = 0, host_bytes_out_ = 0, host_bytes_in_ = 0;
  uint32_t error_reg_ = 0;
  accel::Slot start_slot_ = 0, goal_slot_ = 0;
  uint32_t nodes_ = 0;                      // the node set the search runs on (NUM_SAMPLES + 2, then each batch's)
  accel::Slot meet_slot_ = accel::kNoSlot;  // BFMT*: the best meeting node (the path runs through it)
  uint64_t start_cycle_ = 0;
  Summary sum_;
  CounterList snapshot_;
  Timeline* tl_ = nullptr;
  Timeline::Track track_ = 0;
  uint64_t neighbour_queries_ = 0, neighbours_returned_ = 0, collision_checks_ = 0, spills_ = 0, expansions_ = 0,
           valid_queries_ = 0, near_hits_ = 0, syncs_ = 0, lists_not_kept_ = 0;
  std::vector<accel::NeighbourEntry> scratch_;                // a radius query's list before the Balance FIFO
  std::vector<sc_core::sc_time> scratch_at_;                  // ... and when each entry left its Bucket Unit
  std::vector<std::pair<sc_core::sc_time, uint32_t>> order_;  // scratch: arrival order
  struct Fresh {  // a node connected in this step: it enters the open set at the commit
    accel::Slot slot;
    float g;
    accel::Slot parent;
  };
  // The wavefront step's lists: reused from step to step, and released with the module even
  // when the simulation stops in the middle of a query.
  std::vector<accel::NeighbourEntry> near_z_, near_x_, sorted_;
  std::vector<sc_core::sc_time> near_z_at_, near_x_at_, sorted_at_;
  std::vector<pqr::ValidQuery> valid_;
  std::vector<Fresh> fresh_;
  // The step's x's (only the first nx_ are this step's) and the blocks' batches.
  std::vector<StepX> xs_;
  size_t nx_ = 0;
  std::vector<uint32_t> misses_;
  std::vector<kdtree::NearRequest> near_req_;
  std::vector<kdtree::NearResponse> near_resp_;
  std::vector<pqr::ListReadRequest> cache_rd_req_;
  std::vector<pqr::ListReadResponse> cache_rd_resp_;
  std::vector<pqr::BalanceRequest> balance_req_;
  std::vector<pqr::BalanceResponse> balance_resp_;
  std::vector<pqr::ListWriteRequest> cache_wr_req_;
  std::vector<pqr::ListWriteResponse> cache_wr_resp_;
  std::vector<MinConnectIf::Request> mc_req_;
  std::vector<MinConnectIf::Response> mc_resp_;
  std::vector<uint32_t> mc_x_;                              // the request's x (chunked scans)
  std::vector<std::vector<accel::NeighbourEntry>> chunks_;  // scratch: one chunk per long list
  pqr::BoundedFifo valid_fifo_;                             // the valid-query buffer
  uint32_t list_entries_;  // a list in flight's storage (Config::list_entries, at least 1)
  uint64_t list_chunks_ = 0, list_stalled_ = 0, list_stall_cycles_ = 0;  // chunked scans of long lists
  std::vector<uint32_t> checks_;
  std::vector<toolbox::EdgeRequest> cd_req_;
  std::vector<toolbox::EdgeResponse> cd_resp_;
  // Arborist's round: every top's Near(z) and its identification, in one batch.
  std::vector<std::vector<accel::NeighbourEntry>> near_zs_;
  std::vector<std::vector<sc_core::sc_time>> near_zs_at_;
  std::vector<pqr::Origin> origins_;
  std::vector<pqr::IdentifyRequest> id_req_;
  std::vector<pqr::IdentifyResponse> id_resp_;
  // Arborist's round: the claims and their winners, a tree's front (a split attempt's).
  std::vector<toolbox::Claim> claims_, winners_;
  toolbox::ManagerFront front_;
  // IAFMT*/IABFMT*: the informed batches' candidates, the iteration loop's counters.
  std::vector<kdtree::SampleCandidate> cands_;
  uint64_t point_checks_ = 0, points_invalid_ = 0, paths_improved_ = 0, nodes_sum_ = 0;
  uint32_t iterations_ = 0, path_iteration_ = 0;
  Metric<float> metric_;                                          // the datapath's metric of this query's space
  double space_lo_[kMaxDims] = {}, space_extent_[kMaxDims] = {};  // the space box (the Split Detector's bins)
  std::function<void(CounterList&)> collect_;
  std::function<void()> reset_counters_;
  std::function<void(bool)> busy_fn_;
  // Every wait of the query, the control thread's and the KD-tree constructor's: it keeps
  // the interrupt horizon (when the control thread next resumes).
  accel::Waiter waiter_;
  void wait_local(const sc_core::sc_time& t) { waiter_.wait(t); }
  void sync_exact(sc_core::sc_time& t);  // wait to the local time now: a phase boundary firmware sees
  uint32_t result_length_ = 0;           // RESULT_LENGTH, set at the end of the query
  CounterList pending_snapshot_;         // the counter window's next contents, shown at the end
};

}  // namespace arborist::vp
