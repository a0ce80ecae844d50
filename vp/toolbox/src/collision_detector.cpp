#include "arborist/vp/toolbox/collision_detector.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "arborist/vp/common/counter_list.hpp"
#include "arborist/vp/common/issue_order.hpp"
#include "arborist/workloads/arm.hpp"

namespace arborist::vp::toolbox {

using sc_core::sc_time;

CollisionDetector::CollisionDetector(sc_core::sc_module_name name, const Config& config)
    : sc_core::sc_module(name), cfg_(config) {
  if (cfg_.units == 0) throw std::invalid_argument(std::string(this->name()) + ": units must be at least 1");
  if (cfg_.line_bytes != 0 && (cfg_.line_bytes & (cfg_.line_bytes - 1)) != 0)
    throw std::invalid_argument(std::string(this->name()) + ": line_bytes must be 0 or a power of two");
  if (cfg_.clock.period == sc_core::SC_ZERO_TIME)
    throw std::invalid_argument(std::string(this->name()) + ": the clock period must not be zero");
  units_.resize(cfg_.units);
  for (Unit& u : units_) u.line.assign(std::max(1u, cfg_.line_bytes), 0);
}

void CollisionDetector::configure(const MapGeometry& g) {
  geom_ = g;
  status_ = Status::Ok;
  error_address_ = 0;
  for (Unit& u : units_) {
    u.free_cycle = 0;
    u.line_tag = ~0ull;
  }
  const auto bad = [&](const std::string& what) {
    status_ = Status::BadMap;
    SC_REPORT_WARNING(kMsgType,
                      (std::string(name()) + ": bad map geometry: " + what + "; every check answers invalid").c_str());
  };
  if (g.dim[0] == 0 || g.dim[1] == 0 || g.dim[2] == 0) return bad("a MAP_DIM is 0");
  const bool discrete = g.edge_mode == regmap::EdgeMode::DISCRETE;
  if (g.edge_mode != regmap::EdgeMode::TRAVERSAL && !discrete) return bad("EDGE_MODE is not an EdgeMode");
  if (discrete && !(g.edge_res > 0.0 && std::isfinite(g.edge_res))) return bad("DISCRETE needs a positive EDGE_RES");
  switch (g.kind) {
    case regmap::MapKind::GRID2D:
      if (g.dims != 2) return bad("a 2D grid has 2 state dimensions");
      if (g.dim[2] != 1) return bad("a 2D grid has MAP_DIM2 = 1");
      space_ = grid_space(static_cast<int>(g.dim[0]), static_cast<int>(g.dim[1]));
      break;
    case regmap::MapKind::VOXEL3D:
      if (g.dims != 3) return bad("a voxel map has 3 state dimensions");
      if (!(g.res > 0.0 && std::isfinite(g.res))) return bad("MAP_RES must be positive");
      space_ = voxel_space(g.origin, g.res, static_cast<int>(g.dim[0]), static_cast<int>(g.dim[1]),
                           static_cast<int>(g.dim[2]));
      break;
    case regmap::MapKind::ARM:
      if (g.dims < 1 || g.dims > kMaxDims) return bad("an arm has 1 to " + std::to_string(kMaxDims) + " links");
      if (g.dim[2] != 1) return bad("an arm map has MAP_DIM2 = 1");
      space_ = arm_space(g.dims);
      arm_ = ArmGeometry{
          g.dims, g.link_length, g.base_x, g.base_y, static_cast<long>(g.dim[0]), static_cast<long>(g.dim[1])};
      joint_step_ = g.edge_res > 0.0 ? g.edge_res : ArmValidator::kDefaultJointStep;
      break;
    default:
      return bad("MAP_KIND is not GRID2D, VOXEL3D or ARM");
  }
}

// ---- Scheduling ---------------------------------------------------------------------------

CollisionDetector::Job CollisionDetector::begin(sc_time& t, uint64_t& start_cycle) {
  const sc_time now = sc_core::sc_time_stamp();
  const uint64_t issue = cfg_.clock.cycle_of(now + t);
  Unit* best = &units_[0];
  for (Unit& u : units_)
    if (u.free_cycle < best->free_cycle) best = &u;
  start_cycle = std::max(issue, best->free_cycle);
  ctr_.stall_cycles += start_cycle - issue;
  ++best->checks;
  Job job{best, cfg_.clock.cycles(start_cycle) - now, 0};
  spend(job, cfg_.request_cycles);
  return job;
}

void CollisionDetector::flush(Job& job) {
  if (job.pending) job.local += cfg_.clock.cycles(job.pending);
  job.pending = 0;
}

void CollisionDetector::finish(Job& job, uint64_t start_cycle, sc_time& t, const char* what) {
  spend(job, cfg_.response_cycles);
  flush(job);
  const sc_time now = sc_core::sc_time_stamp();
  const uint64_t end = cfg_.clock.cycle_of(now + job.local);
  job.unit->free_cycle = end;
  job.unit->busy_cycles += end - start_cycle;
  ctr_.busy_cycles += end - start_cycle;
  if (tl_) {
    const size_t u = size_t(job.unit - units_.data());
    tl_->slice(tracks_[u], cfg_.clock.cycles(start_cycle), cfg_.clock.cycles(end), what);
  }
  t = cfg_.clock.cycles(end) - now;
}

// ---- The map ------------------------------------------------------------------------------

bool CollisionDetector::blocked(Job& job, long x, long y, long z) {
  spend(job, cfg_.cell_step_cycles);
  if (!usable()) return true;
  if (x < 0 || y < 0 || z < 0 || x >= static_cast<long>(geom_.dim[0]) || y >= static_cast<long>(geom_.dim[1]) ||
      z >= static_cast<long>(geom_.dim[2])) {
    ++ctr_.cells_outside;
    return true;
  }
  ++ctr_.cells_read;
  const uint64_t index =
      (static_cast<uint64_t>(z) * geom_.dim[1] + static_cast<uint64_t>(y)) * geom_.dim[0] + static_cast<uint64_t>(x);
  Unit& u = *job.unit;
  const uint32_t bytes = cfg_.line_bytes ? cfg_.line_bytes : 1u;
  const uint64_t row = index & ~static_cast<uint64_t>(bytes - 1);
  if (cfg_.line_bytes != 0 && u.line_tag == row) {
    ++ctr_.line_hits;
    return u.line[index - row] != 0;
  }
  flush(job);
  ++ctr_.map_reads;
  u.line_tag = ~0ull;
  const tlm::tlm_response_status rs = map_port.read(row, u.line.data(), bytes, job.local);
  if (rs != tlm::TLM_OK_RESPONSE) {
    ++ctr_.map_read_errors;
    status_ = Status::MapReadError;
    error_address_ = row;
    SC_REPORT_WARNING(kMsgType, read_error_message(name(), bytes, row, rs).c_str());
    return true;
  }
  u.line_tag = row;
  return u.line[index - row] != 0;
}

std::string CollisionDetector::read_error_message(const std::string& who, uint32_t bytes, uint64_t row,
                                                  tlm::tlm_response_status rs) {
  char buf[200];
  std::snprintf(buf, sizeof buf,
                ": map read of %u bytes at 0x%llx answered TLM response %d (does the map fit the map memory?); "
                "this and every check until the next configure() answer invalid",
                bytes, static_cast<unsigned long long>(row), static_cast<int>(rs));
  return who + buf;
}

// ---- The checks (collision_semantics.hpp, as the golden validators) ------------------------

bool CollisionDetector::arm_pose_ok(Job& job, const double* q) {
  return arm_pose_free(arm_, q, [&](double x0, double y0, double x1, double y1) {
    spend(job, cfg_.sincos_cycles + cfg_.fk_link_cycles);
    return arm_link_valid(arm_, x0, y0, x1, y1, [&](const Cell2& c) { return blocked(job, c[0], c[1], 0); });
  });
}

// GridValidator / VoxelValidator / ArmValidator::valid.
bool CollisionDetector::state_ok(Job& job, const double* q) {
  spend(job, cfg_.state_check_cycles);
  switch (geom_.kind) {
    case regmap::MapKind::GRID2D:
      return grid_state_valid(space_, q, [&](const Cell2& c) { return blocked(job, c[0], c[1], 0); });
    case regmap::MapKind::VOXEL3D:
      return voxel_state_valid(space_, geom_.origin, geom_.res, q,
                               [&](const Cell3& c) { return blocked(job, c[0], c[1], c[2]); });
    case regmap::MapKind::ARM:
      return space_.inside(q) && arm_pose_ok(job, q);
    default:
      return false;
  }
}

// StateValidator::edge_valid with ArmValidator's override: both endpoints valid, then the mode.
bool CollisionDetector::edge_ok(Job& job, const double* a, const double* b) {
  if (!state_ok(job, a) || !state_ok(job, b)) return false;
  if (geom_.edge_mode == regmap::EdgeMode::DISCRETE) {
    spend(job, cfg_.edge_setup_cycles);
    return discrete_motion_valid(space_, a, b, geom_.edge_res, [&](const double* q) {
      spend(job, cfg_.interpolate_cycles);
      return state_ok(job, q);
    });
  }
  switch (geom_.kind) {
    case regmap::MapKind::GRID2D:
      spend(job, cfg_.traversal_setup_cycles);
      return grid_traversal_valid(a, b, [&](const Cell2& c) { return blocked(job, c[0], c[1], 0); });
    case regmap::MapKind::VOXEL3D:
      spend(job, cfg_.traversal_setup_cycles);
      return voxel_traversal_valid(geom_.origin, geom_.res, a, b,
                                   [&](const Cell3& c) { return blocked(job, c[0], c[1], c[2]); });
    case regmap::MapKind::ARM:
      spend(job, cfg_.edge_setup_cycles);
      return joint_step_motion_valid(space_, a, b, joint_step_, [&](const double* q) {
        spend(job, cfg_.interpolate_cycles);
        return arm_pose_ok(job, q);
      });
    default:
      return false;
  }
}

void CollisionDetector::edge_valid_batch(const std::vector<EdgeRequest>& in, std::vector<EdgeResponse>& out) {
  out.resize(in.size());
  accel::issue_order(in, order_);
  for (uint32_t i : order_) {
    sc_time t = in[i].issue;
    out[i].valid = edge_valid(in[i].a, in[i].b, t);
    out[i].error = read_error();
    out[i].done = t;
  }
}

bool CollisionDetector::edge_valid(const float* a, const float* b, sc_time& t) {
  uint64_t start = 0;
  Job job = begin(t, start);
  bool ok = false;
  if (usable()) {
    const int n = geom_.dims;
    double da[kMaxDims], db[kMaxDims];
    for (int d = 0; d < n; ++d) {
      da[d] = static_cast<double>(a[d]);
      db[d] = static_cast<double>(b[d]);
    }
    ok = edge_ok(job, da, db) && usable();
  }
  finish(job, start, t, "edge");
  ++ctr_.edge_checks;
  ++(ok ? ctr_.edges_valid : ctr_.edges_invalid);
  return ok;
}

bool CollisionDetector::state_valid(const float* q, sc_time& t) {
  uint64_t start = 0;
  Job job = begin(t, start);
  bool ok = false;
  if (usable()) {
    double dq[kMaxDims];
    for (int d = 0; d < geom_.dims; ++d) dq[d] = static_cast<double>(q[d]);
    ok = state_ok(job, dq) && usable();
  }
  finish(job, start, t, "state");
  ++ctr_.state_checks;
  ++(ok ? ctr_.states_valid : ctr_.states_invalid);
  return ok;
}

// ---- Counters -----------------------------------------------------------------------------

void CollisionDetector::set_timeline(Timeline* tl) {
  tl_ = tl;
  tracks_.clear();
  if (tl)
    for (size_t u = 0; u < units_.size(); ++u) tracks_.push_back(tl->track("collision", "unit " + std::to_string(u)));
}

void CollisionDetector::reset_counters() {
  ctr_ = Counters{};
  for (Unit& u : units_) u.checks = u.busy_cycles = 0;
}

bool CollisionDetector::inside_space(const float* q) const {
  double p[kMaxDims];
  const int D = std::min(space_.dims, 7);
  for (int d = 0; d < D; ++d) p[d] = q[d];
  return space_.dims <= 7 && space_.inside(p);
}

std::vector<CollisionDetector::UnitCounters> CollisionDetector::unit_counters() const {
  std::vector<UnitCounters> v;
  for (const Unit& u : units_) v.push_back({u.checks, u.busy_cycles});
  return v;
}

void CollisionDetector::add_counters(CounterList& list, const std::string& prefix) const {
  list_counters(list, prefix, ctr_, unit_counters());
}

void CollisionDetector::list_counters(CounterList& list, const std::string& prefix, const Counters& c,
                                      const std::vector<UnitCounters>& units) {
  const std::string p = prefix + ".";
  list.add(p + "checks", c.edge_checks + c.state_checks);
  list.add(p + "edge_checks", c.edge_checks);
  list.add(p + "edges_valid", c.edges_valid);
  list.add(p + "edges_invalid", c.edges_invalid);
  list.add(p + "state_checks", c.state_checks);
  list.add(p + "states_valid", c.states_valid);
  list.add(p + "states_invalid", c.states_invalid);
  list.add(p + "cells_read", c.cells_read);
  list.add(p + "cells_outside", c.cells_outside);
  list.add(p + "line_hits", c.line_hits);
  list.add(p + "map_reads", c.map_reads);
  list.add(p + "map_read_errors", c.map_read_errors);
  list.add(p + "busy_cycles", c.busy_cycles);
  list.add(p + "stall_cycles", c.stall_cycles);
  for (size_t i = 0; i < units.size(); ++i) {
    const std::string u = p + "unit" + std::to_string(i) + ".";
    list.add(u + "checks", units[i].checks);
    list.add(u + "busy_cycles", units[i].busy_cycles);
  }
}

void CollisionDetector::declare_params(ParamSet& p, const std::string& n) {
  const Config d;
  const auto cycles = [&](const char* name, unsigned v, const std::string& what) {
    p.declare(n + "." + name, std::to_string(v), "cycles", "collision unit: " + what);
  };
  p.declare(n + ".units", std::to_string(d.units), "count", "Collision Detection Units");
  cycles("request_cycles", d.request_cycles, "take a request (endpoints in)");
  cycles("response_cycles", d.response_cycles, "the valid bit out");
  cycles("state_check_cycles", d.state_check_cycles, "one state's bounds compare and cell index");
  cycles("traversal_setup_cycles", d.traversal_setup_cycles, "traversal start (deltas, t_max per axis)");
  p.declare(n + ".cell_step_cycles", std::to_string(d.cell_step_cycles), "cycles", "collision unit: one cell step",
            ParamSet::Range::integer(1, 65536));
  cycles("edge_setup_cycles", d.edge_setup_cycles, "discrete / joint-step count (sqrt, divide)");
  cycles("interpolate_cycles", d.interpolate_cycles, "one interpolated state");
  cycles("sincos_cycles", d.sincos_cycles, "cos and sin of one joint angle");
  cycles("fk_link_cycles", d.fk_link_cycles, "one link's forward kinematics and raster set-up");
  p.declare(n + ".line_bytes", std::to_string(d.line_bytes), "bytes", "collision unit line buffer (0: none)",
            ParamSet::Range::integer(0, kMaxRowBytes));
}

CollisionDetector::Config CollisionDetector::read_params(const ParamSet& p, const std::string& n,
                                                         const accel::Clock& clock) {
  Config c;
  c.units = p.get_unsigned(n + ".units");
  c.cell_step_cycles = p.get_unsigned(n + ".cell_step_cycles");
  c.request_cycles = p.get_unsigned(n + ".request_cycles", 0);
  c.response_cycles = p.get_unsigned(n + ".response_cycles", 0);
  c.state_check_cycles = p.get_unsigned(n + ".state_check_cycles", 0);
  c.traversal_setup_cycles = p.get_unsigned(n + ".traversal_setup_cycles", 0);
  c.edge_setup_cycles = p.get_unsigned(n + ".edge_setup_cycles", 0);
  c.interpolate_cycles = p.get_unsigned(n + ".interpolate_cycles", 0);
  c.sincos_cycles = p.get_unsigned(n + ".sincos_cycles", 0);
  c.fk_link_cycles = p.get_unsigned(n + ".fk_link_cycles", 0);
  c.line_bytes = p.get_unsigned(n + ".line_bytes", 0);
  c.clock = clock;
  return c;
}

}  // namespace arborist::vp::toolbox
