// libFuzzer target: a real ArboristAccel (vp/accel) in a small configuration (3 Tree Units,
// memories of a few KiB) driven through its register block by random access sequences, with a
// 64 KiB system RAM behind its bus master. The input is a RAM image (samples, map bytes) and a
// program of register writes and reads (any register or offset, any value, START and ABORT in
// any state) and waits; then simulated time runs to a bound. Invariants:
//   - no crash, no sanitizer report, no host hang (libFuzzer's -timeout);
//   - every bus access of the accelerator lies in system RAM and in a window the query that
//     runs programmed (samples and map read; result, counters and trees written; the spill
//     regions both), and none happens when no query runs or the query's configuration was
//     refused: the RAM model aborts the run otherwise;
//   - the node state table bounds a query to 126 nodes and the harness writes no START whose
//     edge checks take more than 1024 states each (a tiny EDGE_RES), so every query ends (DONE
//     or ERROR) within the bound: one still BUSY at the end is a finding;
//   - STATUS as read: never DONE and ERROR together, neither while BUSY; after a query, exactly
//     one of them, STATE and FOUND agreeing, ERROR_CODE a known ErrorCode (NONE,
//     START_WHILE_BUSY or HOST_BUILD_UNEXPECTED with DONE, never a refused command's after
//     ERROR: a KD_READY while idle leaves ERROR_CODE alone), CMD_ERROR NONE or a refused
//     command's code; a query waiting in HOST_BUILD is
//     ended by CTRL.ABORT; a DONE result's header in RAM agrees with the registers;
//   - one input in eight that starts a query runs twice in a row and leaves the same registers,
//     RAM (the counter snapshot included) and bus access count: no state kept across queries.
// The platform is elaborated once; each input starts by writing every RW register its reset
// value through the bus and clearing IRQ_STATUS, with the RAM cleared: what the previous input
// left in the RO registers (the last query's STATUS and results) is what the map documents.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include <tlm_utils/simple_initiator_socket.h>
#include <tlm_utils/simple_target_socket.h>
#include <systemc>
#include <tlm>

#include "arborist/vp/accel/arborist_accel.hpp"
#include "arborist/vp/control/query_decoder.hpp"
#include "arborist/vp/soc/accel_params.hpp"
#include "arborist/workloads/collision_semantics.hpp"
#include "fuzz_support.hpp"

using namespace arborist;
namespace rm = arborist::regmap;
using sc_core::SC_NS;
using sc_core::sc_time;

int sc_main(int, char**) { return 0; }  // libsystemc's main is not used: libFuzzer's is

// LeakSanitizer off: once SystemC's threads have run on their own stacks, its scan at exit no
// longer sees libFuzzer's main stack and reports libFuzzer's own data. Memory that grows from
// input to input still ends the run (-rss_limit_mb).
extern "C" const char* __asan_default_options() { return "detect_leaks=0"; }

namespace {

constexpr uint64_t kRamBase = 0x80000000u, kRamSize = 64 * 1024;
constexpr size_t kMaxOps = 256;
constexpr double kMaxEdgeStates = 1024;  // states per edge check a query may take (too_much_work)
// Simulated time the program's waits may take in all, and the time a query gets after them.
const sc_time kProgramTime(2, sc_core::SC_MS), kQueryTime(20, sc_core::SC_MS);

std::string hex(uint64_t v) {
  char b[24];
  std::snprintf(b, sizeof b, "0x%llx", static_cast<unsigned long long>(v));
  return b;
}

// A bus window a running query may touch.
struct Window {
  const char* what;
  uint64_t addr, bytes;
  bool read, write;
};

// System RAM: every access is checked against the RAM and the running query's windows.
struct Ram : sc_core::sc_module {
  tlm_utils::simple_target_socket<Ram> socket;
  std::vector<uint8_t> mem = std::vector<uint8_t>(kRamSize);
  std::vector<Window> windows;  // the running query's; empty: no access is allowed
  bool query_ok = false;        // the running query's configuration passed the decoder
  uint64_t accesses = 0;

  explicit Ram(sc_core::sc_module_name n) : sc_module(n), socket("socket") {
    socket.register_b_transport(this, &Ram::b_transport);
    socket.register_transport_dbg(this, &Ram::transport_dbg);
  }
  void check(const tlm::tlm_generic_payload& t) const {
    const uint64_t a = t.get_address(), n = t.get_data_length();
    const std::string what =
        std::string(t.is_read() ? "read" : "write") + " of " + std::to_string(n) + " bytes at " + hex(a);
    FUZZ_CHECK(t.is_read() || t.is_write(), "a bus access that is neither a read nor a write");
    FUZZ_CHECK(n > 0 && t.get_data_ptr() != nullptr, "an empty bus access: " + what);
    FUZZ_CHECK(t.get_streaming_width() >= n, "a streaming bus access: " + what);
    FUZZ_CHECK(a >= kRamBase && n <= kRamSize && a - kRamBase <= kRamSize - n,
               "a bus access outside system RAM: " + what);
    FUZZ_CHECK(query_ok, "a bus access with no query whose configuration was accepted running: " + what);
    for (const Window& w : windows)
      if (a >= w.addr && a - w.addr <= w.bytes && n <= w.bytes - (a - w.addr) && (t.is_read() ? w.read : w.write))
        return;
    std::string list;
    for (const Window& w : windows)
      list += std::string(" ") + w.what + "=" + hex(w.addr) + "+" + std::to_string(w.bytes);
    FUZZ_CHECK(false, "a bus access outside the query's windows: " + what + " (windows:" + list + ")");
  }
  void b_transport(tlm::tlm_generic_payload& t, sc_time& delay) {
    check(t);
    ++accesses;
    uint8_t* p = mem.data() + (t.get_address() - kRamBase);
    const unsigned n = t.get_data_length();
    const unsigned char* be = t.get_byte_enable_ptr();
    const unsigned bel = t.get_byte_enable_length();
    for (unsigned k = 0; k < n; ++k) {
      if (be && bel && !be[k % bel]) continue;
      if (t.is_read())
        t.get_data_ptr()[k] = p[k];
      else
        p[k] = t.get_data_ptr()[k];
    }
    delay += sc_time(2, SC_NS) * double(1 + n / 8);
    t.set_response_status(tlm::TLM_OK_RESPONSE);
  }
  unsigned transport_dbg(tlm::tlm_generic_payload& t) {
    check(t);
    const unsigned n = t.get_data_length();
    uint8_t* p = mem.data() + (t.get_address() - kRamBase);
    if (t.is_read())
      std::memcpy(t.get_data_ptr(), p, n);
    else
      std::memcpy(p, t.get_data_ptr(), n);
    return n;
  }
};

vp::ArboristAccel::Config small_config() {
  vp::ParamSet p;
  vp::declare_accel_params(p);
  const char* settings[][2] = {
      {"accel.tree.units", "3"},
      {"accel.point_mem.size", "1024"},
      {"accel.point_mem.banks", "4"},
      {"accel.state_mem.size", "2048"},
      {"accel.state_mem.banks", "4"},
      {"accel.heap_mem.size", "64"},
      {"accel.map_mem.size", "4096"},
      {"accel.map_mem.banks", "2"},
      {"accel.kd.index_mem.size", "1024"},
      {"accel.kd.index_mem.banks", "2"},
      {"accel.kd.tree_mem.size", "1024"},
      {"accel.kd.tree_mem.banks", "2"},
      {"accel.kd.bucket_size", "8"},
      {"accel.kd.search.top_tree_units", "4"},
      {"accel.kd.search.bucket_units", "4"},
      {"accel.kd.search.top_cache.size", "256"},
      {"accel.kd.search.bucket_cache.size", "256"},
      {"accel.pqr.ncache.size", "256"},
      {"accel.pqr.ncache.tags", "8"},
      {"accel.pqr.qid.width", "4"},
      {"accel.min_connect.units", "2"},
      {"accel.collision.units", "2"},
      {"accel.split.max_bins", "64"},
  };
  for (const auto& s : settings) p.set(s[0], s[1], "fuzz_accel_query");
  return vp::accel_config(p, kRamBase, kRamSize);
}

bool in(uint32_t v, uint32_t bit) { return (v >> bit) & 1u; }

uint32_t field_state(uint32_t status) { return rm::get<rm::field::STATUS_STATE>(status); }

// STATUS and ERROR_CODE as any read may see them.
void check_status_read(uint32_t status) {
  const bool busy = in(status, 0), done = in(status, 1), error = in(status, 2), found = in(status, 3);
  FUZZ_CHECK(!(done && error), "STATUS with DONE and ERROR: " + hex(status));
  FUZZ_CHECK(!(busy && (done || error)), "STATUS BUSY with DONE or ERROR: " + hex(status));
  FUZZ_CHECK(!found || done, "STATUS FOUND without DONE: " + hex(status));
  FUZZ_CHECK((status & ~0xffu) == 0, "STATUS reserved bits set: " + hex(status));
  const uint32_t st = field_state(status);
  FUZZ_CHECK(rm::is_valid<rm::State>(st), "STATUS.STATE is no State: " + hex(status));
  if (busy)
    FUZZ_CHECK((st >= static_cast<uint32_t>(rm::State::LOAD) && st <= static_cast<uint32_t>(rm::State::WRITEBACK)) ||
                   st == static_cast<uint32_t>(rm::State::HOST_BUILD),
               "BUSY in a state that is not a query phase: " + hex(status));
  if (done) FUZZ_CHECK(st == static_cast<uint32_t>(rm::State::DONE), "DONE with STATE not DONE: " + hex(status));
  if (error) FUZZ_CHECK(st == static_cast<uint32_t>(rm::State::ERROR), "ERROR with STATE not ERROR: " + hex(status));
}

void check_error_code_read(uint32_t code) {
  FUZZ_CHECK(rm::is_valid<rm::ErrorCode>(code), "ERROR_CODE is no ErrorCode: " + hex(code));
  FUZZ_CHECK(code != static_cast<uint32_t>(rm::ErrorCode::CAPACITY_NEIGHBOUR_CACHE),
             "the reserved CAPACITY_NEIGHBOUR_CACHE");
}

struct Op {
  enum Kind { Write, Read, Wait, WaitIdle } kind = Write;
  uint32_t offset = 0, value = 0;
  sc_time wait;
};

// Drives the program through the register block from its own thread (register accesses while
// BUSY synchronise with the accelerator, so they need a thread).
struct Driver : sc_core::sc_module {
  tlm_utils::simple_initiator_socket<Driver> socket;
  vp::ArboristAccel& accel;
  Ram& ram;
  vp::DecoderLimits lim;
  std::vector<Op> ops;
  sc_core::sc_event go, idle;
  bool finished = true, started = false;  // the program ran to its end; it started a query
  uint64_t queries = 0, skipped = 0;      // STARTs accepted; STARTs not written (too_much_work)
  vp::QueryConfig query;                  // the last accepted START's configuration, as decoded then

  Driver(sc_core::sc_module_name n, vp::ArboristAccel& a, Ram& r) : sc_module(n), socket("socket"), accel(a), ram(r) {
    lim = accel.control.decoder_limits();
    SC_HAS_PROCESS(Driver);
    SC_THREAD(run);
  }

  // The bound on a query's work: an edge check of more states than kMaxEdgeStates (a tiny
  // EDGE_RES) is legitimate but takes minutes of host time under the sanitizers, so such a
  // START is not written. Beyond the checker's own limit (kMaxSteppedStates) an edge is refused
  // at once, so those run.
  bool too_much_work() const {
    const vp::DecodeResult d = vp::decode_query([this](rm::Reg r) { return accel.regs.value(r); }, lim);
    if (!d.ok()) return false;
    const vp::QueryConfig& q = d.q;
    const bool arm = q.map_kind == static_cast<uint32_t>(rm::MapKind::ARM);
    const bool discrete = q.edge_mode == static_cast<uint32_t>(rm::EdgeMode::DISCRETE);
    const double res = q.edge_res;
    double states = 0;
    if (discrete)
      states = edge_step_count(q.radius, res);
    else if (arm)
      states = edge_step_count(std::min<double>(M_PI, q.radius), res > 0.0 ? res : M_PI / 180.0);
    return states > kMaxEdgeStates && states <= kMaxSteppedStates;
  }

  tlm::tlm_response_status access(bool write, uint32_t offset, uint32_t& value) {
    if (write && offset == rm::offset_of(rm::Reg::CTRL) && (value & 3) == 1 && !accel.control.busy() &&
        too_much_work()) {
      ++skipped;
      return tlm::TLM_OK_RESPONSE;
    }
    tlm::tlm_generic_payload t;
    t.set_command(write ? tlm::TLM_WRITE_COMMAND : tlm::TLM_READ_COMMAND);
    t.set_address(offset);
    t.set_data_ptr(reinterpret_cast<unsigned char*>(&value));
    t.set_data_length(4);
    t.set_streaming_width(4);
    t.set_response_status(tlm::TLM_INCOMPLETE_RESPONSE);
    sc_time delay = sc_core::SC_ZERO_TIME;
    const bool was_busy = accel.control.busy();
    socket->b_transport(t, delay);
    if (write && !was_busy && accel.control.busy()) on_start();
    wait(delay);
    return t.get_response_status();
  }

  // START was accepted: the windows the query may touch are those of the registers now (they
  // are frozen while BUSY), as the decoder accepts them.
  void on_start() {
    started = true;
    ++queries;
    const vp::DecodeResult d = vp::decode_query([this](rm::Reg r) { return accel.regs.value(r); }, lim);
    ram.windows.clear();
    ram.query_ok = d.ok();
    if (!d.ok()) return;
    const vp::QueryConfig& q = d.q;
    query = q;
    ram.windows.push_back({"samples", q.samples_addr, uint64_t(q.num_samples) * q.dims * 4, true, false});
    ram.windows.push_back({"map", q.map_addr, q.map_bytes, true, false});
    ram.windows.push_back({"result", q.result_addr, q.result_bytes, false, true});
    if (q.point_spill_addr && q.point_spill_bytes)
      ram.windows.push_back({"point_spill", q.point_spill_addr, q.point_spill_bytes, true, true});
    if (q.heap_spill_addr && q.heap_spill_bytes)
      ram.windows.push_back({"heap_spill", q.heap_spill_addr, q.heap_spill_bytes, true, true});
    if (q.counters_addr && q.counters_bytes)
      ram.windows.push_back({"counters", q.counters_addr, q.counters_bytes, false, true});
    if (q.tree_addr) ram.windows.push_back({"trees", q.tree_addr, q.tree_bytes, false, true});
    if (q.kd_host_build) ram.windows.push_back({"host_kd", q.host_kd_addr, q.host_kd_bytes, true, true});
  }

  void checked_read(uint32_t offset) {
    uint32_t v = 0xdeadbeef;
    const bool ok = access(false, offset, v) == tlm::TLM_OK_RESPONSE;
    if (!ok) return;
    if (offset == rm::offset_of(rm::Reg::STATUS)) check_status_read(v);
    if (offset == rm::offset_of(rm::Reg::ERROR_CODE)) check_error_code_read(v);
  }

  // A running query of at most 126 nodes (the state table's) ends within kQueryTime.
  void wait_idle() {
    if (!accel.control.busy()) return;
    wait(kQueryTime, idle);
    // A query in STATE HOST_BUILD waits for the firmware's tree, which this harness does not
    // build: like a firmware that gives up, it writes CTRL.ABORT, which must end the query.
    if (accel.control.busy() &&
        field_state(accel.regs.value(rm::Reg::STATUS)) == static_cast<uint32_t>(rm::State::HOST_BUILD)) {
      uint32_t abort = rm::field::CTRL_ABORT::mask;
      access(true, rm::offset_of(rm::Reg::CTRL), abort);
      if (accel.control.busy()) wait(kQueryTime, idle);
    }
    FUZZ_CHECK(!accel.control.busy(), "a query of at most 126 nodes still BUSY after " + kQueryTime.to_string());
  }

  void run() {
    for (;;) {
      wait(go);
      // Start on a whole microsecond, so every clock of the accelerator is at a cycle edge.
      const sc_time us(1, sc_core::SC_US);
      const double now_us = sc_core::sc_time_stamp() / us;
      wait(us * (std::floor(now_us) + 1) - sc_core::sc_time_stamp());
      // Back to the reset values through the bus (IRQ_STATUS: write 1 to clear).
      for (const rm::RegisterInfo& r : rm::kRegisters) {
        uint32_t v = r.reset;
        if (r.access == rm::Access::RW) access(true, r.offset, v);
      }
      uint32_t all = ~0u;
      access(true, rm::offset_of(rm::Reg::IRQ_STATUS), all);
      sc_time waited = sc_core::SC_ZERO_TIME;
      for (const Op& op : ops) {
        switch (op.kind) {
          case Op::Write: {
            uint32_t v = op.value;
            access(true, op.offset, v);
            break;
          }
          case Op::Read:
            checked_read(op.offset);
            break;
          case Op::Wait:
            if (waited + op.wait > kProgramTime) break;
            waited += op.wait;
            wait(op.wait);
            break;
          case Op::WaitIdle:
            wait_idle();
            break;
        }
      }
      wait_idle();  // the end of the last query
      finished = true;
    }
  }
};

struct Platform {
  vp::ArboristAccel::Config cfg = small_config();
  vp::ArboristAccel accel{"accel", cfg};
  Ram ram{"ram"};
  Driver driver{"driver", accel, ram};
  sc_core::sc_signal<bool, sc_core::SC_MANY_WRITERS> irq{"irq"};  // the bus (W1C, IRQ_ENABLE) and the control unit
  Platform() {
    accel.bus.target.bind(ram.socket);
    driver.socket.bind(accel.regs.socket);
    accel.regs.irq(irq);
    accel.control.on_busy([this](bool busy) {
      if (!busy) driver.idle.notify(sc_core::SC_ZERO_TIME);
    });
  }
};

Platform& platform() {
  static Platform* p = [] {
    sc_core::sc_report_handler::set_actions(sc_core::SC_WARNING, sc_core::SC_DO_NOTHING);
    sc_core::sc_report_handler::set_actions(sc_core::SC_INFO, sc_core::SC_DO_NOTHING);
    Platform* q = new Platform;
    sc_core::sc_start(sc_core::SC_ZERO_TIME);  // elaboration, and the driver waiting for its first program
    return q;
  }();
  return *p;
}

// A register write's value: raw, an address in RAM, a small float, a small integer.
uint32_t value(fuzz::Bytes& in, unsigned mode) {
  switch (mode & 3) {
    case 0:
      return in.u32();
    case 1:
      return static_cast<uint32_t>(kRamBase + (in.u16() & ~3u));
    case 2: {
      const float f = static_cast<float>(static_cast<int16_t>(in.u16())) / 16.0f;
      uint32_t b;
      std::memcpy(&b, &f, 4);
      return b;
    }
    default:
      return in.u8();
  }
}

// Input: u16 length L, L bytes of RAM image at kRamBase, then the program, one op each:
//   byte b; b % 8: 0-1 write a listed register (next byte: which; value mode b >> 3),
//   2 read a listed register, 3 START, 4 a CTRL write (next byte: the bits), 5 wait
//   (u16 cycles << (b >> 5)), 6 wait until the query ends, 7 any offset (u16), read (b & 8)
//   or write a raw value.
std::vector<Op> parse(fuzz::Bytes& in, std::vector<uint8_t>& mem) {
  std::vector<Op> ops;
  const size_t image = std::min<size_t>(in.u16(), in.left());
  for (size_t k = 0; k < image; ++k) {
    const uint8_t b = in.u8();
    if (k < mem.size()) mem[k] = b;
  }
  const sc_time cycle(2, SC_NS);
  const auto reg = [&in] { return rm::kRegisters[in.u8() % rm::kNumRegisters].offset; };
  const uint32_t ctrl = rm::offset_of(rm::Reg::CTRL);
  while (!in.empty() && ops.size() < kMaxOps) {
    const uint8_t b = in.u8();
    Op op;
    switch (b % 8) {
      case 0:
      case 1:
        op.offset = reg();
        op.value = value(in, b >> 3);
        break;
      case 2:
        op.kind = Op::Read;
        op.offset = reg();
        break;
      case 3:
        op.offset = ctrl;
        op.value = 1;
        break;
      case 4:
        op.offset = ctrl;
        op.value = in.u8();
        break;
      case 5:
        op.kind = Op::Wait;
        op.wait = cycle * double(uint64_t(in.u16()) << (b >> 5));
        break;
      case 6:
        op.kind = Op::WaitIdle;
        break;
      default:
        op.kind = b & 8 ? Op::Read : Op::Write;
        op.offset = in.u16();
        op.value = in.u32();
        break;
    }
    ops.push_back(op);
  }
  return ops;
}

// After the program: the query's end state.
void check_end(Platform& p) {
  vp::AccelRegBlock& r = p.accel.regs;
  FUZZ_CHECK(!p.accel.control.busy(), "a query of at most 126 nodes still BUSY after " + kQueryTime.to_string());
  if (!p.driver.started) return;
  const uint32_t status = r.value(rm::Reg::STATUS), code = r.value(rm::Reg::ERROR_CODE);
  check_status_read(status);
  check_error_code_read(code);
  const bool done = in(status, 1), error = in(status, 2), found = in(status, 3);
  FUZZ_CHECK(done != error, "a query ended with neither DONE nor ERROR: STATUS " + hex(status));
  // A START or KD_READY that came while it ran is reported at the end of a query that completed;
  // a KD_READY written while idle is in CMD_ERROR only, ERROR_CODE keeps the query's (docs/control.md).
  const uint32_t swb = static_cast<uint32_t>(rm::ErrorCode::START_WHILE_BUSY);
  const uint32_t hbu = static_cast<uint32_t>(rm::ErrorCode::HOST_BUILD_UNEXPECTED);
  const uint32_t cmd = r.value(rm::Reg::CMD_ERROR);
  FUZZ_CHECK(cmd == 0 || cmd == swb || cmd == hbu, "CMD_ERROR " + std::to_string(cmd));
  if (done) FUZZ_CHECK(code == 0 || code == swb || code == hbu, "DONE with ERROR_CODE " + std::to_string(code));
  if (error) FUZZ_CHECK(code != 0 && code != swb && code != hbu, "ERROR with ERROR_CODE " + std::to_string(code));
  if (!done) return;
  FUZZ_CHECK(p.ram.query_ok, "DONE for a configuration the decoder refuses");
  // The result header in RAM agrees with the registers. The configuration is the one the query
  // started with: the program may rewrite the configuration registers after the query ended.
  const vp::QueryConfig& q = p.driver.query;
  const uint32_t result_addr = q.result_addr, length = r.value(rm::Reg::RESULT_LENGTH);
  const uint32_t points = r.value(rm::Reg::PATH_POINTS);
  FUZZ_CHECK(length >= rm::ARBORIST_RESULT_HEADER_BYTES && length <= q.result_bytes,
             "RESULT_LENGTH " + std::to_string(length) + " outside the header .. RESULT_BYTES");
  uint32_t header[4];
  std::memcpy(header, p.ram.mem.data() + (result_addr - kRamBase), sizeof header);
  FUZZ_CHECK(header[0] == (found ? 1u : 0u), "result FLAGS " + hex(header[0]) + " with STATUS " + hex(status));
  FUZZ_CHECK(header[1] == points, "result POINTS differs from PATH_POINTS");
  FUZZ_CHECK(header[2] == r.value(rm::Reg::PATH_COST), "result COST differs from PATH_COST");
  if (!found) {
    FUZZ_CHECK(points == 0, "PATH_POINTS without FOUND");
    return;
  }
  const uint32_t n = q.num_samples, dims = q.dims;
  FUZZ_CHECK(points >= 2 && points <= n + 2, "a path of " + std::to_string(points) + " states");
  FUZZ_CHECK(length == rm::ARBORIST_RESULT_HEADER_BYTES + uint64_t(points) * 4 * (1 + dims),
             "RESULT_LENGTH differs from the path's size");
  std::vector<uint32_t> ids(points);
  std::memcpy(ids.data(), p.ram.mem.data() + (result_addr - kRamBase) + rm::ARBORIST_RESULT_HEADER_BYTES, points * 4);
  FUZZ_CHECK(ids.front() == 0 && ids.back() == n + 1, "a path that does not run from the start to the goal");
  for (uint32_t id : ids) FUZZ_CHECK(id <= n + 1, "a path node id beyond NUM_SAMPLES + 1");
  float cost;
  const uint32_t cost_bits = r.value(rm::Reg::PATH_COST);
  std::memcpy(&cost, &cost_bits, 4);
  FUZZ_CHECK(std::isfinite(cost) && cost >= 0.0f, "a path cost that is not finite and >= 0");
}

}  // namespace

namespace {

void run(Platform& p, const uint8_t* data, size_t size) {
  std::fill(p.ram.mem.begin(), p.ram.mem.end(), 0);
  p.ram.windows.clear();
  p.ram.query_ok = false;
  fuzz::Bytes in(data, size);
  p.driver.ops = parse(in, p.ram.mem);
  p.driver.finished = p.driver.started = false;
  p.driver.go.notify(sc_core::SC_ZERO_TIME);
  sc_core::sc_start(kProgramTime + kQueryTime * double(kMaxOps + 2), sc_core::SC_EXIT_ON_STARVATION);
  FUZZ_CHECK(p.driver.finished, "the program did not end within the bound");
  check_end(p);
}

// What a program leaves: every register (but the counter window's value, which shows what the
// last COUNTER_SELECT write found, maybe the previous input's snapshot) and system RAM, the
// counter snapshot included (every block's counters start at START).
struct Outcome {
  std::vector<uint32_t> regs;
  std::vector<uint8_t> ram;
  uint64_t accesses;
};
Outcome outcome(const Platform& p, uint64_t accesses0) {
  Outcome o{{}, p.ram.mem, p.ram.accesses - accesses0};
  const vp::AccelRegBlock& r = p.accel.regs;
  for (const rm::RegisterInfo& ri : rm::kRegisters) o.regs.push_back(r.value(static_cast<rm::Reg>(ri.offset)));
  return o;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  Platform& p = platform();
  uint64_t accesses0 = p.ram.accesses;
  run(p, data, size);
  // One input in eight that starts a query runs again at once: the second run starts from the
  // state the first left, and must end the same (the accelerator keeps no state across queries
  // that changes a result, a register or a cycle count).
  uint32_t h = 2166136261u;
  for (size_t k = 0; k < size; ++k) h = (h ^ data[k]) * 16777619u;
  if (h % 8 != 0 || !p.driver.started) return 0;
  const Outcome a = outcome(p, accesses0);
  accesses0 = p.ram.accesses;
  run(p, data, size);
  const Outcome b = outcome(p, accesses0);
  const uint32_t lo = rm::offset_of(rm::Reg::COUNTER_VALUE_LO), hi = rm::offset_of(rm::Reg::COUNTER_VALUE_HI);
  for (size_t i = 0; i < rm::kNumRegisters; ++i) {
    const rm::RegisterInfo& r = rm::kRegisters[i];
    if (r.offset == lo || r.offset == hi) continue;
    FUZZ_CHECK(a.regs[i] == b.regs[i], std::string("the same program run again leaves ") + r.name + " " +
                                           hex(b.regs[i]) + ", not " + hex(a.regs[i]));
  }
  for (size_t k = 0; k < a.ram.size(); ++k)
    FUZZ_CHECK(a.ram[k] == b.ram[k], "the same program run again leaves RAM at " + hex(kRamBase + k) + " " +
                                         std::to_string(b.ram[k]) + ", not " + std::to_string(a.ram[k]));
  FUZZ_CHECK(a.accesses == b.accesses, "the same program run again makes " + std::to_string(b.accesses) +
                                           " bus accesses, not " + std::to_string(a.accesses));
  return 0;
}
