// The query decoder on its own: a valid configuration decodes to its QueryConfig, and every bad
// value of a configuration register gives its error code naming that register.
#include <cmath>
#include <cstring>
#include <limits>
#include <map>

#include <gtest/gtest.h>

#include "arborist/regmap/kd_image.hpp"

#include "arborist/vp/control/query_decoder.hpp"

namespace {

using namespace arborist;
using namespace arborist::vp;
namespace rm = arborist::regmap;
using rm::ErrorCode;
using rm::Reg;

uint32_t bits(float f) {
  uint32_t b;
  std::memcpy(&b, &f, 4);
  return b;
}

constexpr uint32_t kAll = 0x3Fu;  // every variant enabled

struct Regs {
  std::map<uint32_t, uint32_t> v;
  Regs() {
    for (const auto& r : rm::kRegisters) v[r.offset] = r.reset;
    set(Reg::VARIANT, 0);
    set(Reg::DIMS, 2);
    set(Reg::NUM_SAMPLES, 100);
    set(Reg::RADIUS, bits(12.5f));
    set(Reg::START0, bits(1.0f));
    set(Reg::GOAL0, bits(2.0f));
    set(Reg::SAMPLES_ADDR, 0x81000000u);
    set(Reg::MAP_ADDR, 0x81010000u);
    set(Reg::MAP_BYTES, 64 * 64);
    set(Reg::MAP_KIND, static_cast<uint32_t>(rm::MapKind::GRID2D));
    set(Reg::MAP_DIM0, 64);
    set(Reg::MAP_DIM1, 64);
    set(Reg::MAP_DIM2, 1);
    set(Reg::RESULT_ADDR, 0x81020000u);
    set(Reg::RESULT_BYTES, 4096);
  }
  void set(Reg r, uint32_t x) { v[rm::offset_of(r)] = x; }
  RegisterRead reader() const {
    return [this](Reg r) { return v.at(rm::offset_of(r)); };
  }
};

DecoderLimits limits(uint32_t variants = kAll) {
  DecoderLimits l;
  l.ram_base = 0x80000000u;
  l.ram_size = 64u << 20;
  l.point_mem_bytes = 256 * 1024;
  l.state_mem_bytes = 1 << 20;
  l.map_mem_bytes = 4 << 20;
  l.max_trees = 8;
  l.max_lookahead = 0;
  l.max_hist_bins = 1024;
  l.variants_mask = variants;
  return l;
}

void expect_error(const Regs& r, ErrorCode code, Reg named, const char* text, const DecoderLimits& l = limits()) {
  const DecodeResult d = decode_query(r.reader(), l);
  EXPECT_EQ(d.code, code) << d.message;
  EXPECT_EQ(d.reg_offset, static_cast<int>(rm::offset_of(named))) << d.message;
  EXPECT_NE(d.message.find(text), std::string::npos) << d.message;
}

// The host build (PLANNER_OPTS.KD_HOST_BUILD): its buffer must be programmed, large enough for
// NUM_SAMPLES + 2 points at the chip's bucket size, 16-aligned and in RAM; each error names it.
TEST(QueryDecoder, HostBuildBufferIsChecked) {
  const uint32_t host = 0x807u | rm::field::PLANNER_OPTS_KD_HOST_BUILD::mask;
  const uint64_t need = rm::kd::host_build_bytes(102, 32, 2);
  Regs r;
  r.set(Reg::PLANNER_OPTS, host);
  expect_error(r, ErrorCode::BAD_CONFIG, Reg::HOST_KD_ADDR, "HOST_KD_ADDR is 0 with PLANNER_OPTS.KD_HOST_BUILD set");
  r.set(Reg::HOST_KD_ADDR, 0x81100000u);
  r.set(Reg::HOST_KD_BYTES, uint32_t(need - 1));
  expect_error(r, ErrorCode::BAD_CONFIG, Reg::HOST_KD_BYTES, "bytes the host build of 102 points needs");
  r.set(Reg::HOST_KD_BYTES, uint32_t(need));
  EXPECT_TRUE(decode_query(r.reader(), limits()).ok());
  DecoderLimits small_buckets = limits();
  small_buckets.kd_bucket_size = 1;  // more nodes: the same buffer is too small
  expect_error(r, ErrorCode::BAD_CONFIG, Reg::HOST_KD_BYTES, "HOST_KD_BYTES", small_buckets);
  r.set(Reg::HOST_KD_ADDR, 0x81100008u);
  expect_error(r, ErrorCode::ADDRESS_MISALIGNED, Reg::HOST_KD_ADDR, "HOST_KD_ADDR is not 16-aligned");
  r.set(Reg::HOST_KD_ADDR, 0x83FFFF00u);
  expect_error(r, ErrorCode::ADDRESS_OUT_OF_RANGE, Reg::HOST_KD_ADDR, "leaves system RAM");
  // Without the switch the buffer registers are not needed.
  Regs chip;
  EXPECT_TRUE(decode_query(chip.reader(), limits()).ok());
  EXPECT_FALSE(decode_query(chip.reader(), limits()).q.kd_host_build);
  EXPECT_TRUE(decode_query(r.reader(), limits()).q.kd_host_build);
}

TEST(QueryDecoder, ValidConfigurationDecodes) {
  Regs r;
  r.set(Reg::VARIANT, static_cast<uint32_t>(rm::Variant::ARBORIST));
  r.set(Reg::NUM_TREES, 5);
  r.set(Reg::BETA, bits(0.5f));
  r.set(Reg::PLANNER_OPTS, 0x0000061Au);  // termination check, parents from all trees, histogram, 64 bins
  const DecodeResult d = decode_query(r.reader(), limits());
  ASSERT_TRUE(d.ok()) << d.message;
  EXPECT_EQ(d.q.variant, 1u);
  EXPECT_EQ(d.q.num_trees, 5u);
  EXPECT_EQ(d.q.beta, 0.5f);
  EXPECT_FALSE(d.q.overriding);
  EXPECT_TRUE(d.q.termination_check);
  EXPECT_FALSE(d.q.heuristic);
  EXPECT_TRUE(d.q.parents_all_trees);
  EXPECT_TRUE(d.q.split_histogram);
  EXPECT_EQ(d.q.hist_bins, 64u);
  EXPECT_EQ(d.q.radius, 12.5f);
  EXPECT_EQ(d.q.nodes(), 102u);
  EXPECT_EQ(d.q.start[0], 1.0f);
  EXPECT_EQ(d.q.goal[0], 2.0f);
  EXPECT_TRUE(d.message.empty());
}

TEST(QueryDecoder, Variants) {
  Regs r;
  r.set(Reg::VARIANT, 6);
  expect_error(r, ErrorCode::BAD_VARIANT, Reg::VARIANT, "VARIANT 6 is not a Variant");
  r.set(Reg::VARIANT, static_cast<uint32_t>(rm::Variant::BFMT));
  expect_error(r, ErrorCode::BAD_VARIANT, Reg::VARIANT, "BFMT is not implemented", limits(0x3u));
  EXPECT_TRUE(decode_query(r.reader(), limits(kAll)).ok());
}

TEST(QueryDecoder, TreeCount) {
  Regs r;
  r.set(Reg::VARIANT, static_cast<uint32_t>(rm::Variant::ARBORIST));
  r.set(Reg::NUM_TREES, 0);
  expect_error(r, ErrorCode::BAD_CONFIG, Reg::NUM_TREES, "NUM_TREES 0 is outside 1..8");
  r.set(Reg::NUM_TREES, 9);
  expect_error(r, ErrorCode::BAD_CONFIG, Reg::NUM_TREES, "NUM_TREES 9 is outside 1..8");
  r.set(Reg::NUM_TREES, 8);
  EXPECT_TRUE(decode_query(r.reader(), limits()).ok());
  // FMT runs one tree whatever NUM_TREES says.
  r.set(Reg::VARIANT, 0);
  r.set(Reg::NUM_TREES, 0);
  EXPECT_TRUE(decode_query(r.reader(), limits()).ok());
}

TEST(QueryDecoder, BfmtNeedsTwoTreeUnitsAndTwoStateTables) {
  Regs r;
  r.set(Reg::VARIANT, static_cast<uint32_t>(rm::Variant::BFMT));
  r.set(Reg::NUM_TREES, 0);  // BFMT runs two trees whatever NUM_TREES says
  DecoderLimits l = limits();
  l.max_trees = 2;
  EXPECT_TRUE(decode_query(r.reader(), l).ok());
  // One Tree Unit: the variant cannot run at all, so the error names VARIANT.
  l.max_trees = 1;
  expect_error(r, ErrorCode::BAD_CONFIG, Reg::VARIANT,
               "VARIANT BFMT runs two trees and needs 2 Tree Units, CAPS.MAX_TREES is 1", l);
  // 102 nodes: one table needs 1632 bytes, two need 3264.
  l = limits();
  l.state_mem_bytes = 3264;
  EXPECT_TRUE(decode_query(r.reader(), l).ok());
  l.state_mem_bytes = 3263;
  expect_error(r, ErrorCode::CAPACITY_STATE_TABLE, Reg::NUM_SAMPLES,
               "102 nodes in two state tables (BFMT: one per tree) exceed the state memory (203 entries)", l);
  // FMT and Arborist keep one table: the same memory holds theirs.
  for (auto v : {rm::Variant::FMT, rm::Variant::ARBORIST}) {
    r.set(Reg::VARIANT, static_cast<uint32_t>(v));
    r.set(Reg::NUM_TREES, 1);
    l.max_trees = 1;
    EXPECT_TRUE(decode_query(r.reader(), l).ok()) << rm::to_string(v);
  }
}

TEST(QueryDecoder, Beta) {
  Regs r;
  r.set(Reg::VARIANT, static_cast<uint32_t>(rm::Variant::ARBORIST));
  for (float b : {0.0f, -1.0f, std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity()}) {
    r.set(Reg::BETA, bits(b));
    expect_error(r, ErrorCode::BAD_CONFIG, Reg::BETA, "BETA must be a finite float32 > 0");
  }
  r.set(Reg::BETA, bits(1e-30f));
  EXPECT_TRUE(decode_query(r.reader(), limits()).ok());
}

TEST(QueryDecoder, LookaheadAndHistogramBins) {
  Regs r;
  r.set(Reg::LOOKAHEAD, 1);
  expect_error(r, ErrorCode::BAD_CONFIG, Reg::LOOKAHEAD, "LOOKAHEAD 1 exceeds CAPS.MAX_LOOKAHEAD 0");
  r.set(Reg::LOOKAHEAD, 0);
  r.set(Reg::VARIANT, static_cast<uint32_t>(rm::Variant::ARBORIST));
  r.set(Reg::PLANNER_OPTS, 0x00000017u);  // histogram, 2^0 bins
  expect_error(r, ErrorCode::BAD_CONFIG, Reg::PLANNER_OPTS, "gives 1 bins, outside 2..1024");
  r.set(Reg::PLANNER_OPTS, 0x00000B17u);  // 2^11 bins
  expect_error(r, ErrorCode::BAD_CONFIG, Reg::PLANNER_OPTS, "gives 2048 bins, outside 2..1024");
  r.set(Reg::PLANNER_OPTS, 0x00000A17u);
  EXPECT_TRUE(decode_query(r.reader(), limits()).ok());
  r.set(Reg::PLANNER_OPTS, 0x00000B07u);  // the gap test ignores the bins
  EXPECT_TRUE(decode_query(r.reader(), limits()).ok());
}

TEST(QueryDecoder, LookaheadWithinTheReorderBufferAndForTheVariantsItRuns) {
  DecoderLimits l = limits();
  l.max_lookahead = 15;
  l.lookahead_variants_mask = 1u << static_cast<uint32_t>(rm::Variant::FMT);
  Regs r;
  r.set(Reg::LOOKAHEAD, 15);
  EXPECT_TRUE(decode_query(r.reader(), l).ok());
  EXPECT_EQ(decode_query(r.reader(), l).q.lookahead, 15u);
  r.set(Reg::LOOKAHEAD, 16);
  expect_error(r, ErrorCode::BAD_CONFIG, Reg::LOOKAHEAD, "LOOKAHEAD 16 exceeds CAPS.MAX_LOOKAHEAD 15", l);
  // A variant outside the LPE's mask takes only L = 0.
  r.set(Reg::VARIANT, static_cast<uint32_t>(rm::Variant::ARBORIST));
  r.set(Reg::LOOKAHEAD, 2);
  expect_error(r, ErrorCode::BAD_CONFIG, Reg::LOOKAHEAD, "the Look-ahead Planning Engine does not run ARBORIST", l);
  r.set(Reg::LOOKAHEAD, 0);
  EXPECT_TRUE(decode_query(r.reader(), l).ok());
}

TEST(QueryDecoder, ExactModeNeedsTreesAndTheReorderBuffers) {
  DecoderLimits l = limits();
  l.max_lookahead = 15;
  l.lookahead_variants_mask = 1u << static_cast<uint32_t>(rm::Variant::ARBORIST_EXACT);
  Regs r;
  r.set(Reg::VARIANT, static_cast<uint32_t>(rm::Variant::ARBORIST_EXACT));
  r.set(Reg::NUM_TREES, 8);
  r.set(Reg::LOOKAHEAD, 0);
  expect_error(r, ErrorCode::BAD_CONFIG, Reg::LOOKAHEAD, "ARBORIST_EXACT commits through the reorder buffers", l);
  r.set(Reg::LOOKAHEAD, 1);
  EXPECT_TRUE(decode_query(r.reader(), l).ok());
  r.set(Reg::NUM_TREES, 9);
  expect_error(r, ErrorCode::BAD_CONFIG, Reg::NUM_TREES, "NUM_TREES 9 is outside 1..8", l);
  r.set(Reg::NUM_TREES, 0);
  expect_error(r, ErrorCode::BAD_CONFIG, Reg::NUM_TREES, "NUM_TREES 0 is outside 1..8", l);
}

TEST(QueryDecoder, IterationBudget) {
  Regs r;
  r.set(Reg::ITERATIONS, 0);
  EXPECT_TRUE(decode_query(r.reader(), limits()).ok());  // FMT does not iterate
  for (auto v : {rm::Variant::IAFMT, rm::Variant::IABFMT}) {
    r.set(Reg::VARIANT, static_cast<uint32_t>(v));
    expect_error(r, ErrorCode::BAD_CONFIG, Reg::ITERATIONS, "ITERATIONS is 0 for the iterative variant");
  }
}

// The batch sampler's registers: BATCH_SAMPLES and SEED decode, a batch that cannot fit with
// the start and goal is its capacity error naming BATCH_SAMPLES, and IABFMT* runs BFMT*'s two
// trees (NUM_TREES and BETA are not read; two state tables count).
TEST(QueryDecoder, IterativeBatches) {
  Regs r;
  r.set(Reg::VARIANT, static_cast<uint32_t>(rm::Variant::IAFMT));
  r.set(Reg::BATCH_SAMPLES, 30);
  r.set(Reg::SEED_LO, 7);
  r.set(Reg::SEED_HI, 2);
  DecodeResult d = decode_query(r.reader(), limits());
  ASSERT_TRUE(d.ok()) << d.message;
  EXPECT_EQ(d.q.batch(), 30u);
  EXPECT_EQ(d.q.seed, (uint64_t{2} << 32) | 7u);
  r.set(Reg::BATCH_SAMPLES, 0);
  EXPECT_EQ(decode_query(r.reader(), limits()).q.batch(), 100u);  // NUM_SAMPLES
  r.set(Reg::BATCH_SAMPLES, 256 * 1024 / 8 - 1);  // with start and goal one record too many, no spill
  expect_error(r, ErrorCode::CAPACITY_POINT_MEMORY, Reg::BATCH_SAMPLES, "BATCH_SAMPLES 32767");
  r.set(Reg::BATCH_SAMPLES, 256 * 1024 / 8 - 2);  // fits Point Memory and one state table
  EXPECT_TRUE(decode_query(r.reader(), limits()).ok());
  DecoderLimits half = limits();
  half.state_mem_bytes = 512 * 1024;  // 32768 entries: one table of 32768 nodes, not two
  EXPECT_TRUE(decode_query(r.reader(), half).ok());
  r.set(Reg::VARIANT, static_cast<uint32_t>(rm::Variant::IABFMT));
  expect_error(r, ErrorCode::CAPACITY_STATE_TABLE, Reg::BATCH_SAMPLES, "nodes in 2 state table(s)", half);
  r.set(Reg::BATCH_SAMPLES, 40);
  r.set(Reg::NUM_TREES, 0);
  r.set(Reg::BETA, bits(-1.0f));
  EXPECT_TRUE(decode_query(r.reader(), limits()).ok());
  DecoderLimits one = limits();
  one.max_trees = 1;
  expect_error(r, ErrorCode::BAD_CONFIG, Reg::VARIANT, "VARIANT IABFMT runs two trees", one);
}

TEST(QueryDecoder, ProblemRegisters) {
  {
    Regs r;
    r.set(Reg::NUM_SAMPLES, 0);
    expect_error(r, ErrorCode::ZERO_SAMPLES, Reg::NUM_SAMPLES, "NUM_SAMPLES is 0");
  }
  {
    Regs r;
    r.set(Reg::DIMS, 8);
    expect_error(r, ErrorCode::DIMS_OUT_OF_RANGE, Reg::DIMS, "outside 2..7");
    r.set(Reg::DIMS, 3);
    expect_error(r, ErrorCode::DIMS_OUT_OF_RANGE, Reg::DIMS, "does not match MAP_KIND");
  }
  {
    Regs r;
    r.set(Reg::RADIUS, bits(std::numeric_limits<float>::quiet_NaN()));
    expect_error(r, ErrorCode::BAD_CONFIG, Reg::RADIUS, "RADIUS");
  }
  {
    Regs r;
    r.set(Reg::MAP_KIND, static_cast<uint32_t>(rm::MapKind::NONE));
    expect_error(r, ErrorCode::BAD_MAP, Reg::MAP_KIND, "names no map");
  }
  {
    Regs r;
    r.set(Reg::MAP_DIM1, 0);
    expect_error(r, ErrorCode::BAD_MAP, Reg::MAP_DIM1, "MAP_DIM1 is 0");
  }
  {
    Regs r;
    r.set(Reg::MAP_BYTES, 100);
    expect_error(r, ErrorCode::BAD_MAP, Reg::MAP_BYTES, "smaller than the map");
  }
  {
    Regs r;
    r.set(Reg::RESULT_BYTES, 8);
    expect_error(r, ErrorCode::BAD_CONFIG, Reg::RESULT_BYTES, "result header");
  }
  {
    Regs r;
    r.set(Reg::RESULT_ADDR, 0x7FFFFFF0u);
    expect_error(r, ErrorCode::ADDRESS_OUT_OF_RANGE, Reg::RESULT_ADDR, "RESULT_ADDR 0x7ffffff0 + 4096 bytes leaves system RAM");
  }
  {
    Regs r;
    r.set(Reg::SAMPLES_ADDR, 0x81000002u);
    expect_error(r, ErrorCode::ADDRESS_MISALIGNED, Reg::SAMPLES_ADDR, "SAMPLES_ADDR is not 4-aligned");
  }
  {
    Regs r;
    r.set(Reg::NUM_SAMPLES, 40000);  // 320 KB of points, 256 KiB of Point Memory, no spill
    expect_error(r, ErrorCode::CAPACITY_POINT_MEMORY, Reg::POINT_SPILL_BYTES, "exceed Point Memory");
    r.set(Reg::POINT_SPILL_ADDR, 0x82000000u);
    r.set(Reg::POINT_SPILL_BYTES, 1 << 20);
    EXPECT_TRUE(decode_query(r.reader(), limits()).ok());
    DecoderLimits small = limits();
    small.state_mem_bytes = 16 * 1000;
    expect_error(r, ErrorCode::CAPACITY_STATE_TABLE, Reg::NUM_SAMPLES, "exceed the node state table (1000 entries)", small);
  }
}

// A set bit outside a register's fields is refused, never read masked: VARIANT 8 is not FMT,
// NUM_TREES 0x101 not 1 tree, DIMS 0x12 not 2.
TEST(QueryDecoder, ReservedBitsAreRefused) {
  struct Case {
    Reg reg;
    uint32_t value;
    ErrorCode code;
    const char* text;
  };
  const uint32_t arborist = static_cast<uint32_t>(rm::Variant::ARBORIST);
  const Case cases[] = {
      {Reg::VARIANT, 8, ErrorCode::BAD_VARIANT, "VARIANT 0x8 sets reserved bits 0x8"},
      {Reg::VARIANT, 9, ErrorCode::BAD_VARIANT, "VARIANT 0x9 sets reserved bits 0x8"},
      {Reg::NUM_TREES, 0x101, ErrorCode::BAD_CONFIG, "NUM_TREES 0x101 sets reserved bits 0x100"},
      {Reg::LOOKAHEAD, 0x100, ErrorCode::BAD_CONFIG, "LOOKAHEAD 0x100 sets reserved bits 0x100"},
      {Reg::DIMS, 0x12, ErrorCode::DIMS_OUT_OF_RANGE, "DIMS 0x12 sets reserved bits 0x10"},
      {Reg::PLANNER_OPTS, 0x807u | 0x40u, ErrorCode::BAD_CONFIG, "PLANNER_OPTS 0x847 sets reserved bits 0x40"},
      {Reg::PLANNER_OPTS, 0x807u | 0x80000000u, ErrorCode::BAD_CONFIG, "sets reserved bits 0x80000000"},
      {Reg::MAP_KIND, 0x5, ErrorCode::BAD_MAP, "MAP_KIND 0x5 sets reserved bits 0x4"},
      {Reg::EDGE_MODE, 0x2, ErrorCode::BAD_CONFIG, "EDGE_MODE 0x2 sets reserved bits 0x2"},
  };
  for (const Case& c : cases) {
    Regs r;
    r.set(Reg::VARIANT, arborist);
    r.set(Reg::NUM_TREES, 2);
    r.set(c.reg, c.value);
    SCOPED_TRACE(register_name(c.reg));
    expect_error(r, c.code, c.reg, c.text);
    const std::string message = decode_query(r.reader(), limits()).message;
    EXPECT_NE(message.find("(bits outside its fields must be 0)"), std::string::npos) << message;
  }
  // FMT does not read NUM_TREES, but its reserved bits must still be 0.
  Regs r;
  r.set(Reg::NUM_TREES, 0x100);
  expect_error(r, ErrorCode::BAD_CONFIG, Reg::NUM_TREES, "NUM_TREES 0x100 sets reserved bits 0x100");
  // Registers without fields use all 32 bits.
  Regs all;
  all.set(Reg::ITERATIONS, 0xFFFFFFFFu);
  all.set(Reg::SEED_HI, 0xFFFFFFFFu);
  EXPECT_TRUE(decode_query(all.reader(), limits()).ok());
}

TEST(QueryDecoder, RegisterNames) {
  EXPECT_EQ(register_name(Reg::PLANNER_OPTS), "PLANNER_OPTS");
  EXPECT_EQ(register_name(static_cast<Reg>(0xFFC)), "?");
}

// HQD_CTRL: DISCARD (reset 1) and SETS (0: the instance's accel.kd.hqd.sets); a nonzero SETS
// must divide the Top-Tree Units, and needs the distributor; each error names HQD_CTRL.
TEST(QueryDecoder, HqdCtrl) {
  namespace f = rm::field;
  DecoderLimits hqd = limits();
  hqd.kd_ttus = 64;
  hqd.hqd_sets = 8;
  Regs r;
  DecodeResult d = decode_query(r.reader(), hqd);
  ASSERT_TRUE(d.ok()) << d.message;
  EXPECT_TRUE(d.q.hqd_discard);  // the reset value
  EXPECT_EQ(d.q.hqd_sets, 0u);
  for (uint32_t sets : {1u, 2u, 16u, 64u}) {
    r.set(Reg::HQD_CTRL, rm::make<f::HQD_CTRL_SETS>(sets));
    d = decode_query(r.reader(), hqd);
    ASSERT_TRUE(d.ok()) << d.message;
    EXPECT_EQ(d.q.hqd_sets, sets);
    EXPECT_FALSE(d.q.hqd_discard);
  }
  r.set(Reg::HQD_CTRL, rm::make<f::HQD_CTRL_SETS>(3) | rm::make<f::HQD_CTRL_DISCARD>(1));
  expect_error(r, ErrorCode::BAD_CONFIG, Reg::HQD_CTRL, "HQD_CTRL.SETS 3 is not a divisor of the 64 Top-Tree Units", hqd);
  r.set(Reg::HQD_CTRL, rm::make<f::HQD_CTRL_SETS>(128));
  expect_error(r, ErrorCode::BAD_CONFIG, Reg::HQD_CTRL, "HQD_CTRL.SETS 128", hqd);
  r.set(Reg::HQD_CTRL, 0x2);  // a reserved bit
  expect_error(r, ErrorCode::BAD_CONFIG, Reg::HQD_CTRL, "HQD_CTRL 0x2 sets reserved bits 0x2", hqd);
  // Without the distributor only SETS 0 is valid; DISCARD is then unused.
  DecoderLimits none = limits();
  none.hqd_sets = 0;
  r.set(Reg::HQD_CTRL, rm::make<f::HQD_CTRL_SETS>(8));
  expect_error(r, ErrorCode::BAD_CONFIG, Reg::HQD_CTRL, "no query distributor", none);
  r.set(Reg::HQD_CTRL, 0);
  EXPECT_TRUE(decode_query(r.reader(), none).ok());
}

}  // namespace
