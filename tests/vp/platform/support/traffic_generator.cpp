#include "support/traffic_generator.hpp"

#include <sstream>

namespace arborist::vp::test {

using sc_core::sc_time;

std::vector<uint8_t> le_bytes(uint64_t value, unsigned length) {
  std::vector<uint8_t> out(length);
  for (unsigned i = 0; i < length; ++i) out[i] = i < 8 ? uint8_t(value >> (8 * i)) : 0;
  return out;
}

uint64_t from_le(const std::vector<uint8_t>& bytes) {
  uint64_t v = 0;
  for (size_t i = 0; i < bytes.size() && i < 8; ++i) v |= uint64_t(bytes[i]) << (8 * i);
  return v;
}

namespace {

std::string hex_bytes(const std::vector<uint8_t>& v) {
  std::ostringstream s;
  s << std::hex;
  for (uint8_t b : v) s << ' ' << (b < 16 ? "0" : "") << unsigned(b);
  return s.str();
}

}  // namespace

std::string status_name(tlm::tlm_response_status s) {
  tlm::tlm_generic_payload p;
  p.set_response_status(s);
  return p.get_response_string();
}

Transfer Transfer::read(uint64_t address, unsigned length) {
  Transfer t;
  t.command = tlm::TLM_READ_COMMAND;
  t.address = address;
  t.length = length;
  return t;
}

Transfer Transfer::write(uint64_t address, std::vector<uint8_t> data) {
  Transfer t;
  t.command = tlm::TLM_WRITE_COMMAND;
  t.address = address;
  t.length = unsigned(data.size());
  t.data = std::move(data);
  return t;
}

Transfer Transfer::read_u(uint64_t address, unsigned length, uint64_t expected) {
  Transfer t = read(address, length);
  t.expect_value(expected);
  return t;
}

Transfer Transfer::write_u(uint64_t address, unsigned length, uint64_t value) {
  return write(address, le_bytes(value, length));
}

Transfer Transfer::debug_read(uint64_t address, unsigned length) {
  Transfer t = read(address, length);
  t.kind = Kind::Debug;
  return t;
}

Transfer Transfer::debug_write(uint64_t address, std::vector<uint8_t> data) {
  Transfer t = write(address, std::move(data));
  t.kind = Kind::Debug;
  return t;
}

Transfer Transfer::dmi(uint64_t address, tlm::tlm_command command) {
  Transfer t;
  t.kind = Kind::Dmi;
  t.command = command;
  t.address = address;
  return t;
}

Transfer Transfer::invoke(std::function<void()> f) {
  Transfer t;
  t.kind = Kind::Call;
  t.call = std::move(f);
  return t;
}

TrafficGenerator::TrafficGenerator(sc_core::sc_module_name name, std::vector<Transfer> script)
    : sc_module(name), socket("socket"), script_(std::move(script)) {
  socket.register_invalidate_direct_mem_ptr(this, &TrafficGenerator::invalidate_direct_mem_ptr);
  SC_HAS_PROCESS(TrafficGenerator);
  SC_THREAD(run);
}

std::string TrafficGenerator::report() const {
  std::string out;
  for (const std::string& e : errors_) out += e + "\n";
  return out;
}

void TrafficGenerator::fail(size_t index, const Transfer& t, const std::string& what) {
  errors_.push_back(std::string(name()) + " transfer " + std::to_string(index) +
                    (t.label.empty() ? "" : " (" + t.label + ")") + ": " + what);
}

void TrafficGenerator::invalidate_direct_mem_ptr(sc_dt::uint64 start, sc_dt::uint64 end) {
  invalidations_.emplace_back(start, end);
}

void TrafficGenerator::run() {
  results_.resize(script_.size());
  for (size_t i = 0; i < script_.size(); ++i) play(i, script_[i]);
  done_ = true;
}

void TrafficGenerator::play(size_t i, const Transfer& t) {
  Result& r = results_[i];
  const sc_time now = sc_core::sc_time_stamp();
  const sc_time at = t.at ? *t.at : local_time_;
  local_time_ = at;
  sc_time delay = sc_core::SC_ZERO_TIME;
  if (at < now) {
    fail(i, t, "the script goes back in time (" + at.to_string() + " < " + now.to_string() + ")");
  } else if (t.sync) {
    wait(at - now);
  } else {
    delay = at - now;
  }

  if (t.kind == Transfer::Kind::Call) {
    t.call();
    return;
  }

  tlm::tlm_generic_payload trans;
  std::vector<uint8_t> buffer = t.data;
  buffer.resize(t.length, 0);
  std::vector<uint8_t> be = t.byte_enable;
  trans.set_command(t.command);
  trans.set_address(t.address);
  trans.set_data_ptr(buffer.data());
  trans.set_data_length(t.length);
  trans.set_streaming_width(t.streaming_width ? t.streaming_width : t.length);
  trans.set_byte_enable_ptr(be.empty() ? nullptr : be.data());
  trans.set_byte_enable_length(unsigned(be.size()));
  trans.set_dmi_allowed(false);
  trans.set_response_status(tlm::TLM_INCOMPLETE_RESPONSE);

  if (t.kind == Transfer::Kind::Dmi) {
    r.dmi_granted = socket->get_direct_mem_ptr(trans, r.dmi);
    if (t.expect_granted && *t.expect_granted != r.dmi_granted) {
      fail(i, t, std::string("DMI ") + (r.dmi_granted ? "granted" : "denied") + ", expected the opposite");
    }
    return;
  }
  if (t.kind == Transfer::Kind::Debug) {
    r.debug_bytes = socket->transport_dbg(trans);
    r.status = trans.get_response_status();
    r.data = buffer;
    if (t.expect_debug_bytes && *t.expect_debug_bytes != r.debug_bytes) {
      fail(i, t, "debug transport moved " + std::to_string(r.debug_bytes) + " bytes, expected " +
                     std::to_string(*t.expect_debug_bytes));
    }
    if (t.expect_data && *t.expect_data != r.data) {
      fail(i, t, "data" + hex_bytes(r.data) + ", expected" + hex_bytes(*t.expect_data));
    }
    return;
  }

  r.issued_delay = delay;
  socket->b_transport(trans, delay);
  r.returned_delay = delay;
  r.status = trans.get_response_status();
  r.data = buffer;
  if (r.status != t.expect_status) {
    fail(i, t, "response " + status_name(r.status) + ", expected " + status_name(t.expect_status));
  }
  if (t.expect_data && *t.expect_data != r.data) {
    fail(i, t, "data" + hex_bytes(r.data) + ", expected" + hex_bytes(*t.expect_data));
  }
  if (t.expect_latency && *t.expect_latency != r.latency()) {
    fail(i, t, "added delay " + r.latency().to_string() + ", expected " + t.expect_latency->to_string());
  }
}

}  // namespace arborist::vp::test
