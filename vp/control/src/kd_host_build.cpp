#include <algorithm>
#include <cstring>

#include "arborist/regmap/kd_image.hpp"
#include "arborist/vp/control/accel_reg_block.hpp"
#include "arborist/vp/control/control_unit.hpp"

// Who builds the KD-tree: the on-chip constructor, or (PLANNER_OPTS.KD_HOST_BUILD) the host
// core, the paper's Table IV ablation ("CPU-side build while keeping the neighbor search on
// the accelerator"). The host build, at BUILD and at each IAFMT*/IABFMT* rebuild:
//  1. the request (arborist/regmap/kd_image.hpp) goes to HOST_KD_ADDR by DMA: its header, the
//     n point records read from Point Memory in slot order, and the ids (read from the index
//     memory after the batch sampler, id = slot at BUILD); the reads and the DMA run one after
//     the other;
//  2. STATUS.STATE HOST_BUILD and IRQ_STATUS.HOST_BUILD; the control thread waits for
//     CTRL.KD_READY (or ABORT), in the kernel, as long as the firmware takes;
//  3. the firmware's permuted points, ids and tree image come back by DMA into Point Memory,
//     the index memory and the tree memory; the tree header is checked on the load stream
//     (HOST_BUILD_INVALID names HOST_KD_ADDR) and the search takes the tree.
// All of it is BUILD time. The buffer's size is checked at START for NUM_SAMPLES + 2 points
// and here for each node set (BAD_CONFIG naming HOST_KD_BYTES).
namespace arborist::vp {

namespace rm = regmap;
namespace kdi = regmap::kd;
using rm::ErrorCode;
using rm::Reg;
using sc_core::sc_time;

namespace {
bool ok(tlm::tlm_response_status s) { return s == tlm::TLM_OK_RESPONSE; }
constexpr uint32_t kReadChunk = 64;  // bytes per on-chip read of the request's gather
}  // namespace

uint32_t ControlUnit::build_kd(uint32_t n, bool ids_loaded, uint32_t iteration, sc_time& t) {
  const int D = int(q_.dims);
  kdtree::BuildResult kr;
  if (q_.kd_host_build) {
    if (const uint32_t e = host_build(n, ids_loaded, iteration, kr, t)) return e;
  } else {
    const kdtree::BuildStatus s =
        ids_loaded ? b_.kd->rebuild(n, D, kr, t, &waiter_) : b_.kd->build(n, D, kr, t, &waiter_);
    const std::string when = iteration ? "iteration " + std::to_string(iteration) + ": " : "";
    switch (s) {
      case kdtree::BuildStatus::Ok:
        break;
      case kdtree::BuildStatus::IndexMemoryTooSmall:
      case kdtree::BuildStatus::TreeMemoryTooSmall:
        return error(ErrorCode::CAPACITY_KD_MEMORY,
                     when + "the KD-tree of " + std::to_string(n) + " points does not fit the KD index or tree memory",
                     iteration ? static_cast<int>(rm::offset_of(Reg::BATCH_SAMPLES)) : -1);
      case kdtree::BuildStatus::BadDims:
      case kdtree::BuildStatus::BadConfig:
        return error(ErrorCode::BAD_CONFIG,
                     "the KD-tree constructor refused its configuration (bucket size, burst, D)");
      case kdtree::BuildStatus::MemoryError:
        return error(ErrorCode::BUS_ERROR, "the KD-tree constructor got an error response from an on-chip memory");
    }
  }
  start_slot_ = kr.start_slot;
  goal_slot_ = kr.goal_slot;
  return 0;
}

uint32_t ControlUnit::host_build(uint32_t n, bool ids_loaded, uint32_t iteration, kdtree::BuildResult& kr,
                                 sc_time& t) {
  const int D = int(q_.dims);
  const uint32_t bucket = cfg_.kd_bucket_size;
  const std::string when = iteration ? "iteration " + std::to_string(iteration) + ": " : "";
  const uint64_t need = kdi::host_build_bytes(n, bucket, D);
  if (need > q_.host_kd_bytes)
    return error(ErrorCode::BAD_CONFIG,
                 when + "HOST_KD_BYTES " + std::to_string(q_.host_kd_bytes) + " is smaller than the " +
                     std::to_string(need) + " bytes the host build of " + std::to_string(n) + " points needs",
                 static_cast<int>(rm::offset_of(Reg::HOST_KD_BYTES)));
  const uint64_t tree_bytes = kdi::tree_bytes(n, bucket, D);
  if (uint64_t(n) * 4 > cfg_.kd_index_bytes || tree_bytes > cfg_.kd_tree_bytes)
    return error(ErrorCode::CAPACITY_KD_MEMORY,
                 when + "the KD-tree of " + std::to_string(n) + " points does not fit the KD index or tree memory",
                 iteration ? static_cast<int>(rm::offset_of(Reg::BATCH_SAMPLES)) : -1);
  ++host_builds_;
  const uint64_t c0 = cycle_at(t);

  // 1. The request: header, points (Point Memory, slot order), ids.
  const uint64_t pts_off = kdi::points_offset(), ids_off = kdi::ids_offset(n, D), tree_off = kdi::tree_offset(n, D);
  const uint64_t rec_bytes = uint64_t(n) * D * 4;
  std::vector<uint8_t> req(tree_off, 0);
  kdi::HostRequest h{
      kdi::kRequestMagic,   n,        uint32_t(D), bucket, uint32_t(pts_off), uint32_t(ids_off), uint32_t(tree_off),
      uint32_t(tree_bytes), iteration};
  std::memcpy(req.data(), &h, sizeof h);
  for (uint64_t off = 0; off < rec_bytes; off += kReadChunk) {
    const uint32_t len = uint32_t(std::min<uint64_t>(kReadChunk, rec_bytes - off));
    if (!ok(point_port.read(off, req.data() + pts_off + off, len, t))) return bus_error("Point Memory");
  }
  uint32_t* ids = reinterpret_cast<uint32_t*>(req.data() + ids_off);
  if (ids_loaded) {
    for (uint64_t off = 0; off < uint64_t(n) * 4; off += kReadChunk) {
      const uint32_t len = uint32_t(std::min<uint64_t>(kReadChunk, uint64_t(n) * 4 - off));
      if (!ok(kd_index_port.read(off, req.data() + ids_off + off, len, t))) return bus_error("the KD index memory");
    }
  } else {
    for (uint32_t s = 0; s < n; ++s) ids[s] = s;  // id i at slot i, as the constructor's pass 0
  }
  if (!b_.dma->write_out(q_.host_kd_addr, req.data(), req.size(), t))
    return error(ErrorCode::BUS_ERROR, "DMA of the host-build request to HOST_KD_ADDR got an error response");
  host_bytes_out_ += req.size();

  // 2. The interrupt, then the wait for the firmware's CTRL.KD_READY (or ABORT).
  if (abort_) return error(ErrorCode::ABORTED, "CTRL.ABORT");
  sync_exact(t);
  AccelRegBlock& regs = *b_.regs;
  regs.set_hw(Reg::STATUS,
              rm::set<rm::field::STATUS_STATE>(regs.value(Reg::STATUS), static_cast<uint32_t>(rm::State::HOST_BUILD)));
  regs.set_hw(Reg::IRQ_STATUS, regs.value(Reg::IRQ_STATUS) | rm::field::IRQ_STATUS_HOST_BUILD::mask);
  const uint64_t w0 = cycle_at(t);
  host_ready_ = false;
  host_wait_ = true;
  while (!host_ready_ && !abort_) waiter_.wait(host_ev_);
  host_wait_ = false;
  host_wait_cycles_ += cycle_at(t) - w0;
  if (abort_) return error(ErrorCode::ABORTED, "CTRL.ABORT while waiting for the host build");
  host_ready_ = false;
  regs.set_hw(Reg::STATUS,
              rm::set<rm::field::STATUS_STATE>(regs.value(Reg::STATUS), static_cast<uint32_t>(rm::State::BUILD)));

  // 3. The firmware's tree back into the KD memories (the points and ids in bucket order).
  const uint64_t a = q_.host_kd_addr;
  if (!b_.dma->copy_in(a + pts_off, pointw_port, 0, rec_bytes, t) ||
      !b_.dma->copy_in(a + ids_off, kd_index_port, 0, uint64_t(n) * 4, t) ||
      !b_.dma->copy_in(a + tree_off, kd_tree_port, 0, tree_bytes, t))
    return error(ErrorCode::BUS_ERROR, "DMA of the host-built KD-tree from HOST_KD_ADDR got an error response");
  host_bytes_in_ += rec_bytes + uint64_t(n) * 4 + tree_bytes;
  // The load stream's check of the header (no cycles): the tree of this request, and its start
  // and goal slots holding ids 0 and n - 1.
  kdi::TreeHeader th{};
  uint32_t id_start = 0, id_goal = 0;
  const bool read = kd_tree_port.debug(tlm::TLM_READ_COMMAND, 0, &th, sizeof th) == sizeof th;
  const uint64_t nodes = kdi::tree_node_count(n, bucket);
  bool valid = read && th.magic == kdi::kTreeMagic && th.points == n && th.dims == uint32_t(D) &&
               th.bucket_size == bucket && th.nodes == nodes && th.node_stride == kdi::node_stride(D) &&
               th.start_slot < n && th.goal_slot < n;
  valid = valid && kd_index_port.debug(tlm::TLM_READ_COMMAND, uint64_t(th.start_slot) * 4, &id_start, 4) == 4 &&
          kd_index_port.debug(tlm::TLM_READ_COMMAND, uint64_t(th.goal_slot) * 4, &id_goal, 4) == 4 && id_start == 0 &&
          id_goal == n - 1;
  if (!valid)
    return error(ErrorCode::HOST_BUILD_INVALID,
                 when + "the tree image at HOST_KD_ADDR + " + std::to_string(tree_off) +
                     " is not the KD-tree of the " + std::to_string(n) +
                     " points requested (magic, points, D, bucket size, " + std::to_string(nodes) +
                     " nodes, start and goal slots)",
                 static_cast<int>(rm::offset_of(Reg::HOST_KD_ADDR)));
  b_.kd->adopt(n, th.nodes, D);
  kr = kdtree::BuildResult{};
  kr.nodes = th.nodes;
  kr.start_slot = th.start_slot;
  kr.goal_slot = th.goal_slot;
  kr.cycles = cycle_at(t) - c0;
  return 0;
}

void ControlUnit::collect_host_build_counters(CounterList& list) const {
  list.add("accel.control.host_build.builds", host_builds_);
  list.add("accel.control.host_build.wait_cycles", host_wait_cycles_);
  list.add("accel.control.host_build.bytes_out", host_bytes_out_);
  list.add("accel.control.host_build.bytes_in", host_bytes_in_);
}

}  // namespace arborist::vp
