#pragma once
// The ArboristAccel registers (vp/regmap/arborist_regs.def), typed:
//
//   accel::write(Reg::NUM_SAMPLES, n);            accel::read(Reg::STATUS)
//   accel::write_f32(Reg::RADIUS, r);             accel::read_f32(Reg::PATH_COST)
//   accel::read_field<field::STATUS_STATE>()      accel::read64(Reg::CYCLES_LO)
//   accel::program(query); accel::start(); accel::wait();
#include <stddef.h>
#include <stdint.h>

#include "arborist/hal/mmio.hpp"
#include "arborist/regmap/arborist_regs.hpp"

namespace arborist {
namespace hal {
namespace accel {

using regmap::ErrorCode;
using regmap::MapKind;
using regmap::EdgeMode;
using regmap::Reg;
using regmap::State;
using regmap::Variant;
namespace field = regmap::field;

inline uint32_t read(Reg r) { return read32(regmap::address_of(r)); }
inline void write(Reg r, uint32_t value) { write32(regmap::address_of(r), value); }

inline uint32_t f32_bits(float f) {
  uint32_t bits;
  __builtin_memcpy(&bits, &f, sizeof bits);
  return bits;
}
inline float bits_f32(uint32_t bits) {
  float f;
  __builtin_memcpy(&f, &bits, sizeof f);
  return f;
}
inline void write_f32(Reg r, float value) { write(r, f32_bits(value)); }
inline float read_f32(Reg r) { return bits_f32(read(r)); }

template <class F>
inline uint32_t read_field() {
  return regmap::get<F>(read(F::reg));
}
// Read-modify-write of one field of an RW register.
template <class F>
inline void write_field(uint32_t value) {
  write(F::reg, regmap::set<F>(read(F::reg), value));
}

// A 64-bit counter: LO first (it latches HI), then HI. `lo` is the _LO register.
inline uint64_t read64(Reg lo) {
  const uint32_t l = read(lo);
  const uint32_t h = read(static_cast<Reg>(regmap::offset_of(lo) + 4u));
  return (static_cast<uint64_t>(h) << 32) | l;
}

inline bool present() { return read(Reg::ID) == regmap::ARBORIST_ACCEL_ID_VALUE; }
inline uint32_t status() { return read(Reg::STATUS); }
inline bool busy() { return (status() & field::STATUS_BUSY::mask) != 0; }
inline bool finished(uint32_t st) { return (st & (field::STATUS_DONE::mask | field::STATUS_ERROR::mask)) != 0; }
inline ErrorCode error_code() { return static_cast<ErrorCode>(read_field<field::ERROR_CODE_CODE>()); }
// The last CTRL command the chip refused since START (NONE: none); the query's code stays in ERROR_CODE.
inline ErrorCode cmd_error() { return static_cast<ErrorCode>(read_field<field::CMD_ERROR_CODE>()); }

inline constexpr uint32_t kDefaultPlannerOpts = regmap::info(Reg::PLANNER_OPTS).reset;

// Everything a query needs, in the units of the registers. Pointers are system-RAM
// addresses (the firmware runs with physical addresses).
struct Query {
  Variant variant = Variant::FMT;
  uint32_t num_trees = 8;
  float beta = 0.75f;
  uint32_t lookahead = 0;
  uint32_t hqd_ctrl = regmap::info(Reg::HQD_CTRL).reset;  // the query distributor's SETS and DISCARD
  uint32_t num_samples = 0;
  uint32_t dims = 2;
  float radius = 0.0f;
  float start[regmap::ARBORIST_MAX_DIMS] = {};
  float goal[regmap::ARBORIST_MAX_DIMS] = {};
  const float* samples = nullptr;  // num_samples * dims, sample-major
  const uint8_t* map = nullptr;    // one byte per cell, 0 free
  uint32_t map_bytes = 0;
  MapKind map_kind = MapKind::NONE;
  uint32_t map_dim[3] = {0, 0, 1};
  float map_res = 1.0f;
  float map_origin[3] = {0.0f, 0.0f, 0.0f};
  float arm_link_length = 10.0f;
  float arm_base[2] = {0.0f, 0.0f};
  EdgeMode edge_mode = EdgeMode::TRAVERSAL;
  float edge_res = 0.0f;
  void* result = nullptr;
  uint32_t result_bytes = 0;
  uint32_t planner_opts = kDefaultPlannerOpts;
  uint32_t iterations = 4;
  uint32_t batch_samples = 0;
  uint64_t seed = 1;
  // PLANNER_OPTS.KD_HOST_BUILD: the host-build buffer (arborist/hal/kd_host.hpp serves it).
  void* host_kd = nullptr;
  uint32_t host_kd_bytes = 0;
};

inline uint32_t address(const void* p) { return static_cast<uint32_t>(reinterpret_cast<uintptr_t>(p)); }

// Writes the configuration registers (not START).
inline void program(const Query& q) {
  write(Reg::VARIANT, static_cast<uint32_t>(q.variant));
  write(Reg::NUM_TREES, q.num_trees);
  write_f32(Reg::BETA, q.beta);
  write(Reg::LOOKAHEAD, q.lookahead);
  write(Reg::HQD_CTRL, q.hqd_ctrl);
  write(Reg::NUM_SAMPLES, q.num_samples);
  write(Reg::DIMS, q.dims);
  write_f32(Reg::RADIUS, q.radius);
  write(Reg::PLANNER_OPTS, q.planner_opts);
  for (uint32_t d = 0; d < regmap::ARBORIST_MAX_DIMS; ++d) {
    write_f32(regmap::start_reg(d), d < q.dims ? q.start[d] : 0.0f);
    write_f32(regmap::goal_reg(d), d < q.dims ? q.goal[d] : 0.0f);
  }
  write(Reg::ITERATIONS, q.iterations);
  write(Reg::BATCH_SAMPLES, q.batch_samples);
  write(Reg::SEED_LO, static_cast<uint32_t>(q.seed));
  write(Reg::SEED_HI, static_cast<uint32_t>(q.seed >> 32));
  write(Reg::SAMPLES_ADDR, address(q.samples));
  write(Reg::MAP_ADDR, address(q.map));
  write(Reg::MAP_BYTES, q.map_bytes);
  write(Reg::MAP_KIND, static_cast<uint32_t>(q.map_kind));
  write(Reg::MAP_DIM0, q.map_dim[0]);
  write(Reg::MAP_DIM1, q.map_dim[1]);
  write(Reg::MAP_DIM2, q.map_dim[2]);
  write_f32(Reg::MAP_RES, q.map_res);
  write_f32(Reg::MAP_ORIGIN0, q.map_origin[0]);
  write_f32(Reg::MAP_ORIGIN1, q.map_origin[1]);
  write_f32(Reg::MAP_ORIGIN2, q.map_origin[2]);
  write_f32(Reg::ARM_LINK_LENGTH, q.arm_link_length);
  write_f32(Reg::ARM_BASE_X, q.arm_base[0]);
  write_f32(Reg::ARM_BASE_Y, q.arm_base[1]);
  write(Reg::EDGE_MODE, static_cast<uint32_t>(q.edge_mode));
  write_f32(Reg::EDGE_RES, q.edge_res);
  write(Reg::RESULT_ADDR, address(q.result));
  write(Reg::RESULT_BYTES, q.result_bytes);
  write(Reg::HOST_KD_ADDR, address(q.host_kd));
  write(Reg::HOST_KD_BYTES, q.host_kd_bytes);
}

// START: the RAM the accelerator will read is written before the command.
inline void start() {
  fence_ram_to_device();
  write(Reg::CTRL, regmap::make<field::CTRL_START>(1));
}
inline void abort() { write(Reg::CTRL, regmap::make<field::CTRL_ABORT>(1)); }

// Polls until the query ends; returns the final STATUS. The result in RAM is then visible.
inline uint32_t wait() {
  uint32_t st;
  do {
    st = status();
  } while (!finished(st));
  fence_device_to_ram();
  return st;
}

// Interrupt side: enable DONE/ERROR, and acknowledge (W1C) what is pending.
inline void enable_irqs() {
  write(Reg::IRQ_ENABLE, field::IRQ_ENABLE_DONE::mask | field::IRQ_ENABLE_ERROR::mask);
}
inline uint32_t ack_irqs() {
  const uint32_t pending = read(Reg::IRQ_STATUS);
  write(Reg::IRQ_STATUS, pending);
  return pending;
}

}  // namespace accel
}  // namespace hal
}  // namespace arborist
