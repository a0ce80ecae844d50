#include "arborist/vp/common/params.hpp"

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "arborist/workloads/error.hpp"

namespace arborist::vp {

namespace {
std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t\r");
  if (a == std::string::npos) return "";
  const auto b = s.find_last_not_of(" \t\r");
  return s.substr(a, b - a + 1);
}

// A value as a message shows it: printable ASCII only (a binary file's bytes become '?'), at
// most 48 characters.
std::string printable(const std::string& s) {
  std::string out;
  for (size_t i = 0; i < s.size() && i < 48; ++i) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    out += (c >= 0x20 && c < 0x7F) ? static_cast<char>(c) : '?';
  }
  if (s.size() > 48) out += "...";
  return out;
}

// The problem part of an InputError's message ("INPUT: PROBLEM"), where INPUT is `input`.
std::string problem_of(const std::string& what, const std::string& input) {
  const std::string prefix = input + ": ";
  return what.rfind(prefix, 0) == 0 ? what.substr(prefix.size()) : what;
}
}  // namespace

std::string ParamSet::Range::text() const {
  char b[64];
  if (kind == Integer) std::snprintf(b, sizeof b, "%.0f..%.0f", lo, hi);
  else if (kind == Real) std::snprintf(b, sizeof b, "%g..%g", lo, hi);
  else b[0] = '\0';
  return b;
}

ParamSet::Range ParamSet::unit_range(const std::string& unit) {
  if (unit == "count") return Range::integer(1, 1024);
  if (unit == "cycles" || unit == "entries" || unit == "points") return Range::integer(0, 65536);
  if (unit == "bytes") return Range::integer(0, uint64_t{1} << 30);
  if (unit == "ns") return Range::integer(0, 1000000000);
  if (unit == "address") return Range::integer(0, 0xffffffffu);
  return {};
}

void ParamSet::declare(const std::string& name, const std::string& default_value, const std::string& unit,
                       const std::string& description) {
  declare(name, default_value, unit, description, unit_range(unit));
}

void ParamSet::declare(const std::string& name, const std::string& default_value, const std::string& unit,
                       const std::string& description, Range range) {
  index_[name] = params_.size();
  params_.push_back({name, default_value, unit, description, default_value, range});
}

ParamSet::Param& ParamSet::find(const std::string& name, const std::string& origin) {
  auto it = index_.find(name);
  if (it == index_.end())
    throw InputError(origin, "unknown parameter '" + printable(name) + "' (see arborist-vp params)");
  return params_[it->second];
}

const ParamSet::Param& ParamSet::find(const std::string& name) const {
  auto it = index_.find(name);
  if (it == index_.end()) throw InputError(name, "unknown parameter");
  return params_[it->second];
}

void ParamSet::set(const std::string& name, const std::string& value, const std::string& origin) {
  Param& p = find(name, origin);
  const std::string old = p.value;
  p.value = value;
  // Validate by type and range, so a bad value fails here, before anything is built, and names
  // its origin and the parameter.
  std::string problem;
  try {
    if (p.default_value == "true" || p.default_value == "false") {
      (void)get_bool(name);
    } else if (p.range.kind == Range::Integer) {
      const uint64_t v = get_u64(name);
      if (double(v) < p.range.lo || double(v) > p.range.hi)
        problem = "out of range: " + name + " takes " + p.range.text() + " (" + p.unit + ")";
    } else if (p.range.kind == Range::Real) {
      const double v = get_double(name);
      if (!(v >= p.range.lo && v <= p.range.hi))
        problem = "out of range: " + name + " takes " + p.range.text() + " (" + p.unit + ")";
    } else if (p.unit != "text") {
      (void)get_double(name);
    }
  } catch (const InputError& e) {
    problem = std::string("not a valid value for ") + name + " (" + p.unit +
              (p.range.kind == Range::Integer ? ", an integer" : "") + "): " + problem_of(e.what(), name + "=" + value);
  }
  if (!problem.empty()) {
    p.value = old;
    throw InputError(origin, "'" + printable(value) + "' is " + problem);
  }
}

void ParamSet::set_assignment(const std::string& text, const std::string& origin) {
  const auto eq = text.find('=');
  if (eq == std::string::npos) throw InputError(origin, "expected name=value, got '" + printable(text) + "'");
  set(trim(text.substr(0, eq)), trim(text.substr(eq + 1)), origin);
}

void ParamSet::load_file(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw InputError(path, "is a directory, not a config file");
  std::ifstream in(path);
  if (!in) throw InputError(path, "cannot open the config file");
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    const std::string t = trim(line.substr(0, line.find('#')));
    if (t.empty()) continue;
    set_assignment(t, path + ":" + std::to_string(n));
  }
  if (in.bad()) throw InputError(path, "read error in the config file");
}

const std::string& ParamSet::get(const std::string& name) const { return find(name).value; }

uint64_t ParamSet::get_u64(const std::string& name) const {
  const std::string& v = get(name);
  char* end = nullptr;
  errno = 0;
  // Decimal, or hex after 0x (a leading 0 is not octal).
  const bool hex = v.size() > 2 && v[0] == '0' && (v[1] == 'x' || v[1] == 'X');
  uint64_t x = std::strtoull(v.c_str(), &end, hex ? 16 : 10);
  if (v.empty() || errno != 0 || !std::isdigit(static_cast<unsigned char>(v[0])))
    throw InputError(name + "=" + v, "not a non-negative integer");
  if (end == v.c_str()) throw InputError(name + "=" + v, "not a non-negative integer");
  const std::string suffix = v.substr(static_cast<size_t>(end - v.c_str()));  // a NUL byte does not end it
  unsigned shift = 0;
  if (suffix == "K" || suffix == "KiB") shift = 10;
  else if (suffix == "M" || suffix == "MiB") shift = 20;
  else if (suffix == "G" || suffix == "GiB") shift = 30;
  else if (!suffix.empty()) throw InputError(name + "=" + v, "not an integer (suffixes: K, M, G)");
  if (x > (std::numeric_limits<uint64_t>::max() >> shift)) throw InputError(name + "=" + v, "does not fit in 64 bits");
  return x << shift;
}

double ParamSet::get_double(const std::string& name) const {
  const std::string& v = get(name);
  if (v.find_first_of("KMG") != std::string::npos) return static_cast<double>(get_u64(name));
  char* end = nullptr;
  const double x = std::strtod(v.c_str(), &end);
  if (v.empty() || end != v.c_str() + v.size() || !std::isfinite(x)) throw InputError(name + "=" + v, "not a number");
  return x;
}

bool ParamSet::get_bool(const std::string& name) const {
  const std::string& v = get(name);
  if (v == "true" || v == "on" || v == "1") return true;
  if (v == "false" || v == "off" || v == "0") return false;
  throw InputError(name + "=" + v, "expected true or false");
}

unsigned ParamSet::get_unsigned(const std::string& name, unsigned lo) const {
  const uint64_t v = get_u64(name);
  if (v < lo || v > 1u << 24)
    throw InputError(name + "=" + get(name),
                     "out of range (" + std::to_string(lo) + ".." + std::to_string(1u << 24) + ")");
  return static_cast<unsigned>(v);
}

std::string ParamSet::config_text() const {
  std::ostringstream o;
  o << "# arborist-vp parameters (arborist-vp params --format cfg); read back with --config FILE.\n";
  size_t w = 0;
  for (const auto& p : params_) w = std::max(w, p.name.size() + 3 + p.value.size());
  for (const auto& p : params_) {
    if (p.value.find_first_of("#\n\r") != std::string::npos || trim(p.value) != p.value)
      throw InputError(p.name + "=" + printable(p.value),
                       "a config file cannot hold this value ('#', a line break or blanks at an end)");
    const std::string line = p.name + " = " + p.value;
    o << line << std::string(w + 2 - line.size(), ' ') << "# [" << p.unit << "] " << p.description << "\n";
  }
  return o.str();
}

std::string ParamSet::listing() const {
  std::ostringstream o;
  size_t w = 0;
  for (const auto& p : params_) w = std::max(w, p.name.size());
  for (const auto& p : params_) {
    o << p.name << std::string(w + 2 - p.name.size(), ' ') << p.value;
    if (p.value != p.default_value) o << " (default " << p.default_value << ")";
    o << "  [" << p.unit;
    if (p.range.kind != Range::None) o << " " << p.range.text();
    o << "]  " << p.description << "\n";
  }
  return o.str();
}

}  // namespace arborist::vp
