// libFuzzer target: the query decoder (vp/control/src/query_decoder.cpp) on random register
// values and instance limits (see decoder_check.hpp for the invariants).
#include <map>

#include "decoder_check.hpp"

using namespace arborist;
namespace rm = arborist::regmap;

namespace {
// Values the decoder's checks turn on, so that random inputs get past the early ones.
uint32_t value(fuzz::Bytes& in) {
  switch (in.u8() % 8) {
    case 0: return in.u32();
    case 1: return in.u8();
    case 2: return 0x80000000u + (in.u32() % (1u << 24));  // inside a 16 MiB RAM
    case 3: return 0x3f800000u + in.u16();                   // a float32 near 1
    case 4: return in.u16();
    default: return 0;
  }
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  fuzz::Bytes in(data, size);
  vp::DecoderLimits lim;
  lim.ram_base = in.u8() & 1 ? 0x80000000u : in.u32();
  lim.ram_size = in.u8() & 1 ? (1u << 24) : in.u32();
  lim.point_mem_bytes = in.u32();
  lim.state_mem_bytes = in.u32();
  lim.map_mem_bytes = in.u32();
  lim.max_trees = in.u8();
  lim.max_lookahead = in.u8() % 4;
  lim.max_hist_bins = 1u << (in.u8() % 16);
  lim.variants_mask = in.u8();
  std::map<uint32_t, uint32_t> regs;
  for (const auto& r : rm::kRegisters) regs[r.offset] = r.reset;
  while (!in.empty()) {
    const auto& r = rm::kRegisters[in.u8() % rm::kNumRegisters];
    regs[r.offset] = value(in);
  }
  const vp::DecodeResult res = vp::decode_query([&](rm::Reg r) { return regs.at(rm::offset_of(r)); }, lim);
  fuzz::check_decode(res, lim);
  return 0;
}
