// libFuzzer target: the accelerator's register block (vp/control/src/accel_reg_block.cpp) on
// random access sequences through its TLM socket: bus reads and writes of any address, length,
// streaming width and byte enables, other commands, and debug accesses. A shadow model of the
// register map (vp/regmap/arborist_regs.def) gives the expected response and data of every
// access: only single aligned 32-bit reads and writes of listed registers succeed, with their
// access kind's semantics (RW, RO, W1C, W1S/WO as commands). Data buffers are exactly as long
// as the access says, so ASan sees any access outside them or outside the block's own tables.
// Then the query decoder runs on the registers as programmed (decoder_check.hpp).
#include <cstring>
#include <map>
#include <vector>

#include <systemc>
#include <tlm>

#include "arborist/vp/control/accel_reg_block.hpp"
#include "decoder_check.hpp"

using namespace arborist;
namespace rm = arborist::regmap;

int sc_main(int, char**) { return 0; }  // libsystemc's main is not used: libFuzzer's is

namespace {

struct Harness {
  vp::AccelRegBlock block{"regs", sc_core::sc_time(1, sc_core::SC_NS)};
  std::vector<std::pair<uint32_t, uint32_t>> commands;  // (offset, bits) the block reported
  Harness() {
    sc_core::sc_report_handler::set_actions(sc_core::SC_WARNING, sc_core::SC_DO_NOTHING);
    block.on_command([this](rm::Reg r, uint32_t bits, const sc_core::sc_time&) {
      commands.emplace_back(rm::offset_of(r), bits);
    });
  }
};

const rm::RegisterInfo* reg_at(uint64_t off) {
  if (off % 4 || off > 0xffffffffu) return nullptr;
  const size_t i = rm::register_index(static_cast<uint32_t>(off));
  return i < rm::kNumRegisters ? &rm::kRegisters[i] : nullptr;
}

uint64_t address(fuzz::Bytes& in) {
  switch (in.u8() % 4) {
    case 0: return rm::kRegisters[in.u8() % rm::kNumRegisters].offset;
    case 1: return rm::kRegisters[in.u8() % rm::kNumRegisters].offset + in.u8() % 8;
    case 2: return in.u32();
    default: return (uint64_t(in.u32()) << 32) | in.u32();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static Harness h;
  vp::AccelRegBlock& b = h.block;
  tlm::tlm_fw_transport_if<>& fw = b.socket.get_base_interface();
  // Back to the reset values (debug writes ignore the access kind), and the shadow with them.
  std::map<uint32_t, uint32_t> shadow;
  for (const auto& r : rm::kRegisters) {
    shadow[r.offset] = r.reset;
    b.set_hw(static_cast<rm::Reg>(r.offset), r.reset);
  }
  h.commands.clear();
  const uint64_t errors0 = b.errors();

  fuzz::Bytes in(data, size);
  while (!in.empty()) {
    const uint8_t op = in.u8();
    const uint64_t off = address(in);
    unsigned len = 4, width = 4;
    if (op & 0x10) len = in.u8() % 16;
    if (op & 0x20) width = in.u8() % 16;
    std::vector<uint8_t> buf(len);  // exactly the access's length
    for (auto& x : buf) x = in.u8();
    uint8_t be[4] = {0xff, 0xff, 0xff, 0xff};
    tlm::tlm_generic_payload t;
    t.set_address(off);
    t.set_data_ptr(len ? buf.data() : nullptr);
    t.set_data_length(len);
    t.set_streaming_width(width);
    if (op & 0x40) {
      t.set_byte_enable_ptr(be);
      t.set_byte_enable_length(4);
    }
    const unsigned kind = op & 7;
    const rm::RegisterInfo* ri = reg_at(off);
    if (kind >= 5) {  // debug access: byte by byte, up to the first byte outside every register
      t.set_command(kind == 5 ? tlm::TLM_READ_COMMAND : tlm::TLM_WRITE_COMMAND);
      const unsigned n = fw.transport_dbg(t);
      FUZZ_CHECK(n <= len, "transport_dbg moved more bytes than asked");
      for (unsigned k = 0; k < n; ++k) {
        const rm::RegisterInfo* rk = reg_at((off + k) & ~uint64_t{3});
        FUZZ_CHECK(rk != nullptr, "transport_dbg went past the registers");
        uint8_t* word = reinterpret_cast<uint8_t*>(&shadow[rk->offset]);
        if (kind == 5) FUZZ_CHECK(buf[k] == word[(off + k) & 3], "debug read differs from the register");
        else word[(off + k) & 3] = buf[k];
      }
      if (n < len) FUZZ_CHECK(reg_at((off + n) & ~uint64_t{3}) == nullptr, "transport_dbg stopped early");
      continue;
    }
    const tlm::tlm_command cmd = kind < 2   ? tlm::TLM_READ_COMMAND
                                 : kind < 4 ? tlm::TLM_WRITE_COMMAND
                                            : tlm::TLM_IGNORE_COMMAND;
    t.set_command(cmd);
    t.set_response_status(tlm::TLM_INCOMPLETE_RESPONSE);
    const std::vector<uint8_t> sent = buf;
    const size_t commands0 = h.commands.size();
    sc_core::sc_time delay = sc_core::SC_ZERO_TIME;
    fw.b_transport(t, delay);
    FUZZ_CHECK(delay == sc_core::sc_time(1, sc_core::SC_NS), "an access without its latency");
    const bool single = len == 4 && width == 4 && !(op & 0x40);
    if (!single || !ri || cmd == tlm::TLM_IGNORE_COMMAND) {
      FUZZ_CHECK(t.get_response_status() != tlm::TLM_OK_RESPONSE &&
                     t.get_response_status() != tlm::TLM_INCOMPLETE_RESPONSE,
                  "a bad access got no error response");
      FUZZ_CHECK(buf == sent, "a refused access changed the data buffer");
      FUZZ_CHECK(h.commands.size() == commands0, "a refused access issued a command");
      continue;
    }
    FUZZ_CHECK(t.is_response_ok(), "a single aligned access to " + std::string(ri->name) + " failed");
    uint32_t& s = shadow[ri->offset];
    uint32_t v;
    if (cmd == tlm::TLM_READ_COMMAND) {
      std::memcpy(&v, buf.data(), 4);
      FUZZ_CHECK(v == (rm::readable(ri->access) ? s : 0u),
                 std::string("read of ") + ri->name + " differs from the model");
      continue;
    }
    std::memcpy(&v, sent.data(), 4);
    switch (ri->access) {
      case rm::Access::RW: s = v; break;
      case rm::Access::W1C: s &= ~v; break;
      case rm::Access::W1S:
      case rm::Access::WO:
        FUZZ_CHECK(h.commands.size() == commands0 + (v ? 1 : 0), "a command write not passed on");
        if (v) FUZZ_CHECK(h.commands.back() == std::make_pair(ri->offset, v), "the wrong command passed on");
        break;
      case rm::Access::RO: break;
    }
  }
  for (const auto& r : rm::kRegisters)
    FUZZ_CHECK(b.value(static_cast<rm::Reg>(r.offset)) == shadow[r.offset],
               std::string(r.name) + " differs from the model");
  FUZZ_CHECK(b.errors() >= errors0, "the error counter went back");

  // The decoder on what the sequence programmed, with the default instance's limits.
  vp::DecoderLimits lim;
  lim.ram_size = 1u << 30;
  lim.point_mem_bytes = 256 * 1024;
  lim.state_mem_bytes = 512 * 1024;
  lim.map_mem_bytes = 4 * 1024 * 1024;
  lim.max_trees = 8;
  lim.variants_mask = 0x1f;
  fuzz::check_decode(vp::decode_query([&](rm::Reg r) { return b.value(r); }, lim), lim);
  return 0;
}
