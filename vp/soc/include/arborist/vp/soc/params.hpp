#pragma once
// The platform's parameters: hierarchical names (platform.ram.size, core.clock_hz, ...), each
// with a default, a unit and a one-line description. `arborist-vp params` lists them; a config
// file (lines `name = value`, `#` comments) and `--set name=value` override them.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace arborist::vp {

class ParamSet {
 public:
  struct Param {
    std::string name, value, unit, description;
    std::string default_value;
  };

  // Declares a parameter (the platform does this once, at start-up).
  void declare(const std::string& name, const std::string& default_value, const std::string& unit,
               const std::string& description);
  // Overrides; throws InputError naming `origin` for an unknown name or a malformed line.
  void set(const std::string& name, const std::string& value, const std::string& origin);
  void set_assignment(const std::string& text, const std::string& origin);  // "name=value"
  void load_file(const std::string& path);

  const std::string& get(const std::string& name) const;
  uint64_t get_u64(const std::string& name) const;  // decimal, 0x hex, with K/M/G suffixes (powers of two)
  double get_double(const std::string& name) const;
  bool get_bool(const std::string& name) const;     // true/false/on/off/1/0

  const std::vector<Param>& all() const { return params_; }
  std::string listing() const;

 private:
  Param& find(const std::string& name, const std::string& origin);
  const Param& find(const std::string& name) const;
  std::vector<Param> params_;
  std::map<std::string, size_t> index_;
};

}  // namespace arborist::vp
