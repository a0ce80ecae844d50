#pragma once
// An expecting traffic generator in the manner of libsystemctlm-soc's: an initiator that
// plays a scripted list of transfers (transport, debug, DMI requests, or a call into the
// test) in its own thread and checks each answer against what the script expects (response
// status, data, added delay, debug byte count, DMI grant). Mismatches are collected, not
// asserted, so a test inspects them after sc_start() returns.
//
// Time: every transfer names the initiator's local time `at` of its request (by default the
// one of the transfer before; the generator does not add the returned delays, so scripts
// say exactly when each request is made). The generator stays at the current simulated time
// and passes `at - sc_time_stamp()` as the b_transport delay (as a temporally decoupled
// initiator does); `synced()` makes it wait() until `at` and pass a zero delay instead.
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <systemc>
#include <tlm>
#include <tlm_utils/simple_initiator_socket.h>

namespace arborist::vp::test {

std::vector<uint8_t> le_bytes(uint64_t value, unsigned length);  // little-endian
uint64_t from_le(const std::vector<uint8_t>& bytes);
std::string status_name(tlm::tlm_response_status status);

struct Transfer {
  enum class Kind { Transport, Debug, Dmi, Call };
  Kind kind = Kind::Transport;
  tlm::tlm_command command = tlm::TLM_READ_COMMAND;
  uint64_t address = 0;
  unsigned length = 0;
  std::vector<uint8_t> data;         // write data; for a read, the buffer's contents before it (default zeros)
  std::vector<uint8_t> byte_enable;  // empty: no byte enables
  unsigned streaming_width = 0;      // 0: the data length
  std::optional<sc_core::sc_time> at;  // unset: the issue time of the transfer before (0 for the first)
  bool sync = false;
  std::function<void()> call;
  std::string label;

  tlm::tlm_response_status expect_status = tlm::TLM_OK_RESPONSE;
  std::optional<std::vector<uint8_t>> expect_data;
  std::optional<sc_core::sc_time> expect_latency;  // returned delay minus issued delay
  std::optional<unsigned> expect_debug_bytes;
  std::optional<bool> expect_granted;

  static Transfer read(uint64_t address, unsigned length);
  static Transfer write(uint64_t address, std::vector<uint8_t> data);
  static Transfer read_u(uint64_t address, unsigned length, uint64_t expected);  // expects a value
  static Transfer write_u(uint64_t address, unsigned length, uint64_t value);
  static Transfer debug_read(uint64_t address, unsigned length);
  static Transfer debug_write(uint64_t address, std::vector<uint8_t> data);
  static Transfer dmi(uint64_t address, tlm::tlm_command command = tlm::TLM_READ_COMMAND);
  static Transfer invoke(std::function<void()> f);

  Transfer& issue_at(const sc_core::sc_time& t) { at = t; return *this; }
  Transfer& synced() { sync = true; return *this; }
  Transfer& named(std::string s) { label = std::move(s); return *this; }
  Transfer& with_byte_enable(std::vector<uint8_t> be) { byte_enable = std::move(be); return *this; }
  Transfer& with_streaming_width(unsigned w) { streaming_width = w; return *this; }
  Transfer& with_initial(std::vector<uint8_t> buffer) { data = std::move(buffer); return *this; }
  Transfer& expect(tlm::tlm_response_status s) { expect_status = s; return *this; }
  Transfer& expect_bytes(std::vector<uint8_t> d) { expect_data = std::move(d); return *this; }
  Transfer& expect_value(uint64_t v) { expect_data = le_bytes(v, length); return *this; }
  Transfer& expect_delay(const sc_core::sc_time& t) { expect_latency = t; return *this; }
  Transfer& expect_debug(unsigned n) { expect_debug_bytes = n; return *this; }
  Transfer& expect_dmi(bool granted) { expect_granted = granted; return *this; }
};

struct Result {
  tlm::tlm_response_status status = tlm::TLM_INCOMPLETE_RESPONSE;
  std::vector<uint8_t> data;
  sc_core::sc_time issued_delay = sc_core::SC_ZERO_TIME;
  sc_core::sc_time returned_delay = sc_core::SC_ZERO_TIME;
  unsigned debug_bytes = 0;
  bool dmi_granted = false;
  tlm::tlm_dmi dmi;
  sc_core::sc_time latency() const { return returned_delay - issued_delay; }
  uint64_t value() const { return from_le(data); }
};

class TrafficGenerator : public sc_core::sc_module {
 public:
  tlm_utils::simple_initiator_socket<TrafficGenerator> socket;

  TrafficGenerator(sc_core::sc_module_name name, std::vector<Transfer> script);

  const std::vector<Result>& results() const { return results_; }
  const std::vector<std::string>& errors() const { return errors_; }
  std::string report() const;  // the errors, one a line
  bool done() const { return done_; }
  // Ranges passed to invalidate_direct_mem_ptr, in order.
  const std::vector<std::pair<uint64_t, uint64_t>>& invalidations() const { return invalidations_; }

 private:
  void run();
  void play(size_t index, const Transfer& t);
  void invalidate_direct_mem_ptr(sc_dt::uint64 start, sc_dt::uint64 end);
  void fail(size_t index, const Transfer& t, const std::string& what);

  std::vector<Transfer> script_;
  std::vector<Result> results_;
  std::vector<std::string> errors_;
  std::vector<std::pair<uint64_t, uint64_t>> invalidations_;
  sc_core::sc_time local_time_ = sc_core::SC_ZERO_TIME;  // the issue time of the last transfer
  bool done_ = false;
};

}  // namespace arborist::vp::test
