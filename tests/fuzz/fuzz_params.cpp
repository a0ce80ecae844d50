// libFuzzer target: config files and --set assignments (vp/common/src/params.cpp). The parameter
// set has one parameter of every shape the platform declares (bool, integer units with their
// default and with declared ranges, real ranges, text, a number without a range). Invariants:
// a refusal is an InputError naming the file line or the --set text and leaves the value as it
// was; every value that was accepted reads back by its type and inside its range.
#include <cmath>

#include "arborist/vp/common/params.hpp"
#include "fuzz_support.hpp"

using namespace arborist;
using arborist::vp::ParamSet;

namespace {

ParamSet make_set() {
  using Range = ParamSet::Range;
  ParamSet p;
  p.declare("core.clock_hz", "500000000", "Hz", "clock", Range::real(1e3, 1e11));
  p.declare("core.quantum_ns", "1000", "ns", "quantum", Range::real(0.001, 1e9));
  p.declare("core.dmi", "true", "bool", "dmi");
  p.declare("core.boot_pc", "0x80000000", "address", "reset pc");
  p.declare("core.cycles.alu", "1", "cycles", "alu cycles");
  p.declare("platform.ram.size", "1048576", "bytes", "RAM size", Range::integer(1, uint64_t{1} << 31));
  p.declare("platform.ram.banks", "1", "count", "banks");
  p.declare("platform.ram.interleave", "word", "text", "interleave");
  p.declare("accel.kd.bucket_size", "32", "points", "bucket size");
  p.declare("accel.pqr.ncache.tags", "64", "count", "tags", Range::integer(1, 65536));
  p.declare("accel.kd.ncache.size", "16384", "entries", "entries");
  p.declare("accel.timeout", "1000", "ns", "timeout");
  p.declare("accel.beta", "0.75", "ratio", "a number without a range");
  return p;
}

// Every value reads back by its parameter's type, inside its range.
void check_values(const ParamSet& p) {
  for (const auto& q : p.all()) {
    try {
      if (q.default_value == "true" || q.default_value == "false") {
        (void)p.get_bool(q.name);
      } else if (q.range.kind == ParamSet::Range::Integer) {
        const double v = double(p.get_u64(q.name));
        FUZZ_CHECK(v >= q.range.lo && v <= q.range.hi, q.name + "=" + q.value + " outside its range");
      } else if (q.range.kind == ParamSet::Range::Real) {
        const double v = p.get_double(q.name);
        FUZZ_CHECK(v >= q.range.lo && v <= q.range.hi, q.name + "=" + q.value + " outside its range");
      } else if (q.unit != "text") {
        FUZZ_CHECK(std::isfinite(p.get_double(q.name)), q.name + " not finite");
      }
    } catch (const InputError& e) {
      fuzz::fail("accepted value " + q.name + "=" + q.value + " does not read back: " + e.what());
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  {
    ParamSet p = make_set();
    const std::string& path = fuzz::input_file().write(data, size);
    try {
      p.load_file(path);
    } catch (const InputError& e) {
      // "<path>: problem" or "<path>:<line>: problem".
      const std::string what = e.what();
      FUZZ_CHECK(what.rfind(path + ":", 0) == 0 && what.find(": ", path.size()) != std::string::npos &&
                      what.size() > what.find(": ", path.size()) + 2,
                  "the message does not name the file: '" + what + "'");
    }
    check_values(p);
  }
  // Every line as --set.
  ParamSet p = make_set();
  const std::string text(reinterpret_cast<const char*>(data), size);
  size_t at = 0;
  while (at <= text.size()) {
    const size_t nl = std::min(text.find('\n', at), text.size());
    std::string line = text.substr(at, nl - at);
    at = nl + 1;
    line = line.substr(0, line.find('\0'));  // as a command-line argument holds it
    std::vector<std::string> before;
    for (const auto& q : p.all()) before.push_back(q.value);
    const std::string origin = "--set " + line;
    try {
      p.set_assignment(line, origin);
    } catch (const InputError& e) {
      fuzz::check_refusal(e, origin);
      for (size_t i = 0; i < before.size(); ++i)
        FUZZ_CHECK(p.all()[i].value == before[i], "a refused --set changed a value: " + origin);
    }
    check_values(p);
  }
  (void)p.listing();
  return 0;
}
