#include "arborist/vp/soc/accel_vcd.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <utility>
#include <vector>

#include <systemc>

#include "arborist/vp/common/timeline.hpp"

namespace arborist::vp {

namespace {

// The control layer's phases in the order of their codes (1..), as the control unit names
// its phase slices on the track control/phases.
const char* const kPhases[] = {"LOAD", "BUILD", "SEARCH", "WRITEBACK", "ITERATIONS"};

std::string vcd_name(const std::string& s) {
  std::string out;
  for (char c : s) out += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  return out;
}

// "TTU 12" -> "TTU": the kind of a block's unit, its index dropped.
std::string unit_kind(const std::string& unit) {
  size_t e = unit.size();
  while (e > 0 && std::isdigit(static_cast<unsigned char>(unit[e - 1]))) --e;
  while (e > 0 && unit[e - 1] == ' ') --e;
  return e == 0 ? unit : unit.substr(0, e);
}

std::string binary(uint64_t v) {
  if (v == 0) return "0";
  std::string b;
  for (; v; v >>= 1) b += char('0' + (v & 1));
  std::reverse(b.begin(), b.end());
  return b;
}

// A VCD identifier of our own: '~' and letters, apart from SystemC's lowercase codes.
std::string ident(size_t k) {
  std::string id = "~";
  do {
    id += char('A' + k % 26);
    k /= 26;
  } while (k);
  return id;
}

// The $timescale of the file in femtoseconds (0: not understood).
uint64_t timescale_fs(const std::string& text) {
  std::istringstream in(text);
  double n = 0;
  std::string unit;
  if (!(in >> n >> unit)) return 0;
  static const std::pair<const char*, double> units[] = {{"s", 1e15}, {"ms", 1e12}, {"us", 1e9},
                                                         {"ns", 1e6}, {"ps", 1e3},  {"fs", 1}};
  for (const auto& [u, f] : units)
    if (unit == u) return uint64_t(std::llround(n * f));
  return 0;
}

struct Signal {
  std::string scope, name;  // scope "" is accel itself
  unsigned width;
  std::vector<std::pair<uint64_t, int64_t>> events;  // (time, +1/-1) counts, or (time, code) for the phase
  bool is_phase = false;
};

}  // namespace

std::string add_accel_signals(const std::string& path, const Timeline& tl) {
  // The signals, from the slices: the phase and busy from the control layer's, and one count
  // per (block, unit kind) from the blocks' units, in name order.
  Signal phase{"", "phase", 8, {}, true}, busy{"", "busy", 1, {}};
  std::map<std::pair<std::string, std::string>, Signal> units;
  tl.for_each_slice([&](const std::string& block, const std::string& unit, const char* what, uint64_t b, uint64_t e) {
    if (block == "control") {
      for (size_t k = 0; k < sizeof kPhases / sizeof kPhases[0]; ++k)
        if (std::string(what) == kPhases[k]) {
          phase.events.insert(phase.events.end(), {{b, int64_t(k + 1)}, {e, -int64_t(k + 1)}});
          busy.events.insert(busy.events.end(), {{b, +1}, {e, -1}});
        }
      return;
    }
    const std::string scope = vcd_name(block), name = vcd_name(unit_kind(unit)) + "_busy";
    Signal& s = units.try_emplace({scope, name}, Signal{scope, name, 16, {}}).first->second;
    s.events.insert(s.events.end(), {{b, +1}, {e, -1}});
  });
  std::vector<Signal> merged{std::move(phase), std::move(busy)};
  for (auto& [key, s] : units) merged.push_back(std::move(s));

  // The file as SystemC wrote it.
  std::ifstream in(path);
  if (!in) return "cannot read the trace file " + path;
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  in.close();
  size_t end_defs = lines.size(), ts_line = lines.size();
  for (size_t i = 0; i < lines.size(); ++i) {
    if (lines[i].find("$timescale") != std::string::npos) ts_line = i + 1;
    if (lines[i].find("$enddefinitions") != std::string::npos) {
      end_defs = i;
      break;
    }
  }
  if (end_defs == lines.size() || ts_line >= end_defs) return "not a VCD file as SystemC writes it: " + path;
  const uint64_t ts = timescale_fs(lines[ts_line]);
  const double res_fs = sc_core::sc_get_time_resolution().to_seconds() * 1e15;
  const uint64_t res = uint64_t(std::llround(res_fs));
  if (ts == 0 || res == 0 || (ts > res ? ts % res : res % ts) != 0)
    return "the trace's timescale '" + lines[ts_line] + "' is not a power-of-ten multiple of the time resolution";
  const auto to_vcd = [&](uint64_t v) { return ts >= res ? v / (ts / res) : v * (res / ts); };

  // Our value changes per VCD time: counts swept in time order, ends before begins at one time.
  std::map<uint64_t, std::vector<std::string>> ours;
  std::vector<std::string> decl, init;
  for (size_t k = 0; k < merged.size(); ++k) {
    Signal& s = merged[k];
    const std::string id = ident(k);
    init.push_back(s.width == 1 ? "0" + id : "b0 " + id);
    std::stable_sort(s.events.begin(), s.events.end(), [](const auto& a, const auto& b) {
      return a.first != b.first ? a.first < b.first : a.second < b.second;  // negative (ends) first
    });
    int64_t count = 0, shown = 0, phase = 0;
    for (size_t i = 0; i < s.events.size();) {
      const uint64_t t = s.events[i].first;
      for (; i < s.events.size() && s.events[i].first == t; ++i) {
        const int64_t d = s.events[i].second;
        if (s.is_phase)
          phase = d > 0 ? d : (phase == -d ? 0 : phase);
        else
          count += d;
      }
      const int64_t v = s.is_phase ? phase : (s.width == 1 ? count > 0 : count);
      if (v == shown) continue;
      shown = v;
      ours[to_vcd(t)].push_back(s.width == 1 ? std::to_string(v) + id : "b" + binary(uint64_t(v)) + " " + id);
    }
  }
  decl.push_back("$scope module accel $end");
  std::string scope;
  for (size_t k = 0; k < merged.size(); ++k) {
    const Signal& s = merged[k];
    if (s.scope != scope) {
      if (!scope.empty()) decl.push_back("$upscope $end");
      if (!s.scope.empty()) decl.push_back("$scope module " + s.scope + " $end");
      scope = s.scope;
    }
    decl.push_back("$var wire " + std::to_string(s.width) + " " + ident(k) + " " + s.name + " $end");
  }
  if (!scope.empty()) decl.push_back("$upscope $end");
  decl.push_back("$upscope $end");

  // The body: the prologue up to the end of $dumpvars, then the time sections.
  std::vector<std::string> out(lines.begin(), lines.begin() + std::ptrdiff_t(end_defs));
  out.insert(out.end(), decl.begin(), decl.end());
  size_t i = end_defs;
  bool in_dump = false, dumped = false;
  for (; i < lines.size() && !(dumped && !lines[i].empty() && lines[i][0] == '#'); ++i) {
    if (lines[i].find("$dumpvars") != std::string::npos) in_dump = true;
    if (in_dump && lines[i].find("$end") != std::string::npos) {
      out.insert(out.end(), init.begin(), init.end());
      in_dump = false;
      dumped = true;
    }
    out.push_back(lines[i]);
  }
  if (!dumped) return "the trace file has no $dumpvars section: " + path;
  std::map<uint64_t, std::vector<std::string>> theirs;
  std::vector<std::string>* cur = nullptr;
  for (; i < lines.size(); ++i) {
    const std::string& l = lines[i];
    if (!l.empty() && l[0] == '#') {
      cur = &theirs[std::stoull(l.substr(1))];
    } else if (!l.empty() && cur) {
      cur->push_back(l);
    }
  }
  for (const auto& [t, v] : ours) theirs[t];  // every time of ours has a section
  for (auto& [t, v] : theirs) {
    out.push_back("#" + std::to_string(t));
    out.insert(out.end(), v.begin(), v.end());
    const auto o = ours.find(t);
    if (o != ours.end()) out.insert(out.end(), o->second.begin(), o->second.end());
    out.push_back("");
  }

  const std::string tmp = path + ".accel";
  std::ofstream f(tmp);
  for (const std::string& l : out) f << l << '\n';
  f.close();
  if (!f || std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    return "cannot rewrite the trace file " + path;
  }
  return "";
}

}  // namespace arborist::vp
