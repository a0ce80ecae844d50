#pragma once
// ArboristAccel: the register block, the DMA, the control unit and the fixed execution
// substrate (KD-tree subsystem, Parallel-Query Retrieval, tree unit, min-connect and collision
// units), each block a module, every memory an instance of the multi-bank SRAM model, all
// joined by TLM-2.0 sockets. The platform binds `bus` (the DMA and the spill traffic) to its
// router, `regs.socket` into its address map and `regs.irq` to the core.
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <systemc>

#include "arborist/vp/control/accel_reg_block.hpp"
#include "arborist/vp/control/control_unit.hpp"
#include "arborist/vp/kdtree/batch_sampler.hpp"
#include "arborist/vp/kdtree/kd_subsystem.hpp"
#include "arborist/vp/lpe/reorder_buffer.hpp"
#include "arborist/vp/memory/dma.hpp"
#include "arborist/vp/memory/memory_front.hpp"
#include "arborist/vp/memory/multibank_sram.hpp"
#include "arborist/vp/memory/point_memory.hpp"
#include "arborist/vp/pqr/balance_fifo.hpp"
#include "arborist/vp/pqr/neighbour_cache.hpp"
#include "arborist/vp/pqr/query_identifier.hpp"
#include "arborist/vp/toolbox/arborist_manager.hpp"
#include "arborist/vp/toolbox/collision_detector.hpp"
#include "arborist/vp/toolbox/commit_arbiter.hpp"
#include "arborist/vp/toolbox/min_connect.hpp"
#include "arborist/vp/toolbox/split_detector.hpp"
#include "arborist/vp/toolbox/tree_unit.hpp"

namespace arborist::rtl {
class CommitArbiterRtl;
class RtlBlock;
class BalanceFifoRtl;
class SplitDetectorRtl;
class TreeUnitRtl;
class QueryIdentifierRtl;
class MinConnectRtl;
class QueryFilterRtl;
class ReorderBufferRtl;
class BucketDatapathRtl;
class CollisionRtl;
}  // namespace arborist::rtl

namespace arborist::vp {

using pqr::BalanceFifo;
using pqr::NeighbourCache;
using pqr::QueryIdentifier;
using toolbox::CollisionDetector;
using toolbox::MinConnect;
using toolbox::TreeUnit;
using toolbox::TreeUnitBase;

class ArboristAccel : public sc_core::sc_module {
 public:
  struct Config {
    accel::Clock clock;
    sc_core::sc_time reg_access_latency{2, sc_core::SC_NS};
    uint64_t ram_base = 0x80000000u, ram_size = 0;
    MultiBankSram::Config point_mem, state_mem, heap_mem, map_mem;
    // Point Memory with one record per row of point_mem.bank_width_bytes (PointMemory's record
    // rows); point_mem.size_bytes stays the records' capacity.
    bool point_record_rows = false;
    kdtree::KdSubsystem::Config kd;        // its tree and index memories, the constructor, the search
    kdtree::BatchSampler::Config sampler;  // IAFMT*/IABFMT*: re-sampling Point Memory
    NeighbourCache::Config ncache;
    BalanceFifo::Config bfifo;
    QueryIdentifier::Config qid;
    TreeUnit::Config tree;
    unsigned tree_units = 8;  // Tree Units, each with its heap SRAM (heap_mem): CAPS.MAX_TREES
    toolbox::ArboristManager::Config manager;
    toolbox::SplitDetector::Config split;
    toolbox::CommitArbiter::Config arbiter;
    MinConnect::Config min_connect;
    CollisionDetector::Config collision;
    Dma::Config dma;
    ControlUnit::Config control;
    // Per block the model behind its interface (accel.<block>.model): "tlm", or "rtl" for the
    // blocks with a Verilated RTL (rtl_blocks()). Absent: tlm.
    std::map<std::string, std::string> models;
  };

  // The blocks whose model the configuration chooses, by parameter prefix (accel.<block>.model).
  static const std::vector<std::string>& model_blocks();
  // The blocks whose RTL is in rtl/ (accel.<block>.model=rtl).
  static const std::vector<std::string>& rtl_blocks();
  // Reads accel.<block>.model for every block through `get`; an unknown model is an
  // InputError naming the parameter.
  static std::map<std::string, std::string> read_models(const std::function<std::string(const std::string&)>& get);

  // The multi-bank SRAMs shared across subsystems (the KD-tree subsystem owns its two; the
  // system bus side is the platform's).
  MultiBankSram point_sram, state_mem, map_mem;
  sc_core::sc_vector<MultiBankSram> heap_mems;  // one heap SRAM per Tree Unit
  PointMemory points;
  AccelRegBlock regs;
  Dma dma;
  kdtree::KdSubsystem kd;
  std::unique_ptr<rtl::QueryFilterRtl> qf_rtl;  // accel.kd.hqd.qf.model=rtl: the filter kd.hqd asks
  // accel.kd.search.bucket_datapath.model=rtl: the Bucket Units' datapath kd.search uses
  std::unique_ptr<rtl::BucketDatapathRtl> bu_rtl;
  kdtree::BatchSampler sampler;
  NeighbourCache ncache;
  BalanceFifo bfifo;
  std::unique_ptr<rtl::BalanceFifoRtl> bfifo_rtl;  // accel.pqr.bfifo.model=rtl: the one the control layer uses
  QueryIdentifier qid;
  std::unique_ptr<rtl::QueryIdentifierRtl> qid_rtl;  // accel.pqr.qid.model=rtl: the one the control layer uses
  std::vector<rtl::TreeUnitRtl*> trees_rtl;          // accel.tree.model=rtl: the Tree Units (in `trees`), else none
  sc_core::sc_vector<TreeUnitBase> trees;  // the Tree Units (TreeUnit, or TreeUnitRtl), sized by Config::tree_units
  // The LPE's reorder buffers, one per Tree Unit (ReorderBuffer, or ReorderBufferRtl with
  // accel.lpe.rob.model=rtl, then also in robs_rtl).
  std::vector<rtl::ReorderBufferRtl*> robs_rtl;
  sc_core::sc_vector<lpe::ReorderBufferBase> robs;
  toolbox::ArboristManager manager;
  toolbox::SplitDetector split;
  std::unique_ptr<rtl::SplitDetectorRtl> split_rtl;  // accel.split.model=rtl: the one the control layer uses
  toolbox::CommitArbiter arbiter;
  std::unique_ptr<rtl::CommitArbiterRtl> arbiter_rtl;  // accel.arbiter.model=rtl: the one the control layer uses
  MinConnect min_connect;
  std::unique_ptr<rtl::MinConnectRtl> min_connect_rtl;  // accel.min_connect.model=rtl: the one the control layer uses
  CollisionDetector collision;
  std::unique_ptr<rtl::CollisionRtl> collision_rtl;  // accel.collision.model=rtl: the one the control layer uses
  ControlUnit control;

  // The accelerator's masters towards the system bus (DMA, point spill, heap spill) meet in
  // this fan-in; the platform binds bus.target to its router.
  MemoryFront bus;

  ArboristAccel(sc_core::sc_module_name name, const Config& cfg);
  ~ArboristAccel() override;

  // Every block's counters under accel.* (the names of the counter window and the JSON).
  void add_counters(CounterList& list) const;
  // Zeroes every block's counters (at START).
  void reset_counters();
  // Hands `tl` to every block that records its busy intervals (--timeline; null: none): the
  // control unit's phases, the DMA, the KD constructor and search, the Tree Units, min-connect,
  // the collision units, the Split Detector and the Commit Arbiter (its TLM model), each a track
  // per unit. Called once, before the simulation starts.
  void set_timeline(Timeline* tl);

  // The blocks that run their RTL (accel.<block>.model=rtl), in rtl_blocks() order.
  struct ActiveRtl {
    std::string block;  // as in rtl_blocks()
    rtl::RtlBlock* model;
  };
  std::vector<ActiveRtl> rtl_blocks_active() const;

 private:
  void on_write(regmap::Reg r, uint32_t value);
  // The control layer's blocks, each the implementation its model names.
  ControlUnit::Blocks make_blocks(const Config& cfg);
  Config cfg_;
};

}  // namespace arborist::vp
