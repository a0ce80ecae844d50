#pragma once
// The query decoder's invariants, shared by the decoder and register-block fuzz targets: a
// result is either ok (no message, no register, and a configuration that passes the checks
// the decoder promises) or an error code with a message and the register it names.
#include <cmath>

#include "arborist/vp/control/query_decoder.hpp"
#include "fuzz_support.hpp"

namespace arborist::fuzz {

inline void check_decode(const vp::DecodeResult& r, const vp::DecoderLimits& lim) {
  namespace rm = regmap;
  if (!r.ok()) {
    FUZZ_CHECK(!r.message.empty(), "an error code without a message");
    FUZZ_CHECK(r.reg_offset >= 0, "an error that names no register: " + r.message);
    const std::string name = vp::register_name(static_cast<rm::Reg>(r.reg_offset));
    FUZZ_CHECK(name != "?",
               "an error naming offset " + std::to_string(r.reg_offset) + ", which is no register: " + r.message);
    // The two capacity errors name the memory that is too small, not the register (which is in
    // reg_offset: ERROR_REG).
    const bool names_memory = (r.code == rm::ErrorCode::CAPACITY_POINT_MEMORY &&
                               r.message.find("Point Memory") != std::string::npos) ||
                              (r.code == rm::ErrorCode::CAPACITY_STATE_TABLE &&
                               r.message.find("node state table") != std::string::npos);
    FUZZ_CHECK(r.message.find(name) != std::string::npos || names_memory,
          "the message does not name " + name + ": " + r.message);
    return;
  }
  const vp::QueryConfig& q = r.q;
  FUZZ_CHECK(r.message.empty() && r.reg_offset == -1, "ok with a message or a register");
  FUZZ_CHECK(q.variant <= static_cast<uint32_t>(rm::Variant::IABFMT) && (lim.variants_mask >> q.variant & 1u),
        "ok with an unimplemented variant");
  FUZZ_CHECK(q.num_samples > 0 && q.dims >= rm::ARBORIST_MIN_DIMS && q.dims <= rm::ARBORIST_MAX_DIMS,
             "ok with bad N or D");
  FUZZ_CHECK(std::isfinite(q.radius) && q.radius > 0.0f, "ok with a bad radius");
  FUZZ_CHECK(q.map_dim[0] && q.map_dim[1] && q.map_dim[2], "ok with a zero map side");
  FUZZ_CHECK(q.map_bytes <= lim.map_mem_bytes &&
            q.map_bytes >= uint64_t(q.map_dim[0]) * q.map_dim[1] * q.map_dim[2],
        "ok with a map that does not fit");
  FUZZ_CHECK(q.result_bytes >= rm::ARBORIST_RESULT_HEADER_BYTES, "ok with a result area below the header");
  const auto in_ram = [&](uint64_t addr, uint64_t bytes) {
    return addr >= lim.ram_base && addr + bytes <= lim.ram_base + lim.ram_size;
  };
  FUZZ_CHECK(in_ram(q.samples_addr, uint64_t(q.num_samples) * q.dims * 4), "ok with samples outside RAM");
  FUZZ_CHECK(in_ram(q.map_addr, q.map_bytes), "ok with the map outside RAM");
  FUZZ_CHECK(in_ram(q.result_addr, q.result_bytes), "ok with the result outside RAM");
  FUZZ_CHECK(q.samples_addr % 4 == 0 && q.result_addr % 4 == 0, "ok with a misaligned address");
  FUZZ_CHECK(uint64_t(q.nodes()) * 16 <= lim.state_mem_bytes, "ok with more nodes than the state table");
}

}  // namespace arborist::fuzz
