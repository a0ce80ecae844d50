#include "arborist/vp/soc/params.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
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
}  // namespace

void ParamSet::declare(const std::string& name, const std::string& default_value, const std::string& unit,
                       const std::string& description) {
  index_[name] = params_.size();
  params_.push_back({name, default_value, unit, description, default_value});
}

ParamSet::Param& ParamSet::find(const std::string& name, const std::string& origin) {
  auto it = index_.find(name);
  if (it == index_.end()) throw InputError(origin, "unknown parameter '" + name + "' (see arborist-vp params)");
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
  // Validate by type, as the default shows it, so a bad value fails here and names its origin.
  try {
    if (p.default_value == "true" || p.default_value == "false") (void)get_bool(name);
    else if (p.unit != "text") (void)get_double(name);
  } catch (const InputError&) {
    p.value = old;
    throw InputError(origin, "'" + value + "' is not a valid value for " + name + " (" + p.unit + ")");
  }
}

void ParamSet::set_assignment(const std::string& text, const std::string& origin) {
  const auto eq = text.find('=');
  if (eq == std::string::npos) throw InputError(origin, "expected name=value, got '" + text + "'");
  set(trim(text.substr(0, eq)), trim(text.substr(eq + 1)), origin);
}

void ParamSet::load_file(const std::string& path) {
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
}

const std::string& ParamSet::get(const std::string& name) const { return find(name).value; }

uint64_t ParamSet::get_u64(const std::string& name) const {
  const std::string& v = get(name);
  char* end = nullptr;
  errno = 0;
  uint64_t x = std::strtoull(v.c_str(), &end, 0);
  if (v.empty() || errno != 0 || v[0] == '-') throw InputError(name + "=" + v, "not a non-negative integer");
  std::string suffix(end);
  if (suffix == "K" || suffix == "KiB") x <<= 10;
  else if (suffix == "M" || suffix == "MiB") x <<= 20;
  else if (suffix == "G" || suffix == "GiB") x <<= 30;
  else if (!suffix.empty()) throw InputError(name + "=" + v, "not an integer (suffixes: K, M, G)");
  return x;
}

double ParamSet::get_double(const std::string& name) const {
  const std::string& v = get(name);
  if (v.find_first_of("KMG") != std::string::npos) return static_cast<double>(get_u64(name));
  char* end = nullptr;
  const double x = std::strtod(v.c_str(), &end);
  if (v.empty() || *end != '\0' || !std::isfinite(x)) throw InputError(name + "=" + v, "not a number");
  return x;
}

bool ParamSet::get_bool(const std::string& name) const {
  const std::string& v = get(name);
  if (v == "true" || v == "on" || v == "1") return true;
  if (v == "false" || v == "off" || v == "0") return false;
  throw InputError(name + "=" + v, "expected true or false");
}

std::string ParamSet::listing() const {
  std::ostringstream o;
  size_t w = 0;
  for (const auto& p : params_) w = std::max(w, p.name.size());
  for (const auto& p : params_) {
    o << p.name << std::string(w + 2 - p.name.size(), ' ') << p.value;
    if (p.value != p.default_value) o << " (default " << p.default_value << ")";
    o << "  [" << p.unit << "]  " << p.description << "\n";
  }
  return o.str();
}

}  // namespace arborist::vp
