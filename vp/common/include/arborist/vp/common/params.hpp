#pragma once
// The platform's parameters: hierarchical names (platform.ram.size, core.clock_hz, ...), each
// with a default, a unit and a one-line description. `arborist-vp params` lists them; a config
// file (lines `name = value`, `#` comments) and `--set name=value` override them.
//
// Every numeric parameter has a range, checked when a value is set (before anything is built)
// and shown by the listing: integer units (count, cycles, bytes, entries, points, ns, address)
// take integers only, with an upper bound per unit unless the declaration gives its own; Hz
// parameters and core.quantum_ns take real numbers in a declared interval.
//
// Each block declares and reads its own parameters beside its Config: a static pair
// `declare_params(ParamSet&, prefix, ...)` and `read_params(const ParamSet&, prefix, ...)` in the
// block's .cpp, so a knob's name, default (the Config's), unit and description are written
// once. The platform and the accelerator top compose them under their prefixes (accel.*).
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace arborist::vp {

// Bounds of the memories' shapes every memory parameter shares: banks x ports is at most 16384
// calendar columns, a row at most 4 KiB, a memory at most 1 GiB (a cache or the neighbour
// cache ring 16 MiB).
constexpr uint64_t kMaxBanks = 1024, kMaxPorts = 16, kMaxRowBytes = 4096;
constexpr uint64_t kMaxMemoryBytes = uint64_t{1} << 30, kMaxCacheBytes = uint64_t{16} << 20;

class ParamSet {
 public:
  // The values a parameter accepts: none (bool, text), integers in [lo, hi], or reals in [lo, hi].
  struct Range {
    enum Kind { None, Integer, Real } kind = None;
    double lo = 0, hi = 0;
    static Range integer(uint64_t lo, uint64_t hi) { return {Integer, double(lo), double(hi)}; }
    static Range real(double lo, double hi) { return {Real, lo, hi}; }
    std::string text() const;  // "1..1024", "1000..1e+11"
  };
  struct Param {
    std::string name, value, unit, description;
    std::string default_value;
    Range range;
  };
  // The default range of an integer unit (count 1..1024, cycles 0..65536, bytes 0..1 GiB,
  // entries and points 0..65536, ns 0..10^9, address 0..2^32-1); None for other units.
  static Range unit_range(const std::string& unit);

  // Declares a parameter (the platform does this once, at start-up), with its unit's range or
  // the one given.
  void declare(const std::string& name, const std::string& default_value, const std::string& unit,
               const std::string& description);
  void declare(const std::string& name, const std::string& default_value, const std::string& unit,
               const std::string& description, Range range);
  // Overrides; throws InputError naming `origin` for an unknown name or a malformed line.
  void set(const std::string& name, const std::string& value, const std::string& origin);
  void set_assignment(const std::string& text, const std::string& origin);  // "name=value"
  void load_file(const std::string& path);

  const std::string& get(const std::string& name) const;
  // Decimal or 0x hex, with K/M/G suffixes (powers of two); a value beyond 64 bits is refused.
  uint64_t get_u64(const std::string& name) const;
  double get_double(const std::string& name) const;
  bool get_bool(const std::string& name) const;     // true/false/on/off/1/0
  // A block's count or cycle knob: an integer in lo..2^24, else an InputError naming it.
  unsigned get_unsigned(const std::string& name, unsigned lo = 1) const;

  const std::vector<Param>& all() const { return params_; }
  std::string listing() const;
  // A config file of every parameter's value (`name = value`, the unit and description in a
  // comment) that load_file reads back to the same values. A value a config line cannot hold
  // (a '#', a line break, blanks at either end) is an InputError naming the parameter.
  std::string config_text() const;

 private:
  Param& find(const std::string& name, const std::string& origin);
  const Param& find(const std::string& name) const;
  std::vector<Param> params_;
  std::map<std::string, size_t> index_;
};

}  // namespace arborist::vp
