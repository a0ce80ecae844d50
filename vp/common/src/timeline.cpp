#include "arborist/vp/common/timeline.hpp"

#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>

namespace arborist::vp {

namespace {

// A JSON string literal.
void quoted(std::string& out, const std::string& s) {
  out += '"';
  for (const char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", static_cast<unsigned>(c));
      out += buf;
    } else {
      out += c;
    }
  }
  out += '"';
}

// Picoseconds as microseconds with six decimals, from integers only (the same text everywhere).
std::string micros(uint64_t ps) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%llu.%06llu", static_cast<unsigned long long>(ps / 1000000),
                static_cast<unsigned long long>(ps % 1000000));
  return buf;
}

}  // namespace

Timeline::Track Timeline::track(const std::string& block, const std::string& unit) {
  uint32_t pid = 0;
  while (pid < procs_.size() && procs_[pid].name != block) ++pid;
  if (pid == procs_.size()) procs_.push_back({block, {}});
  std::vector<std::string>& th = procs_[pid].threads;
  uint32_t tid = 0;
  while (tid < th.size() && th[tid] != unit) ++tid;
  if (tid == th.size()) th.push_back(unit);
  for (Track k = 0; k < tracks_.size(); ++k)
    if (tracks_[k].pid == pid && tracks_[k].tid == tid) return k;
  tracks_.push_back({pid, tid});
  return static_cast<Track>(tracks_.size() - 1);
}

std::string Timeline::text() const {
  // The time resolution in picoseconds (SystemC's is a power of ten, 1 fs .. 1 s).
  const double res_s = sc_core::sc_get_time_resolution().to_seconds();
  const uint64_t res_ps = res_s >= 1e-12 ? static_cast<uint64_t>(std::llround(res_s * 1e12)) : 1;
  const auto ts = [res_ps](uint64_t v) { return micros(v * res_ps); };
  std::string out = "{\"traceEvents\": [\n";
  bool first = true;
  const auto begin_event = [&] {
    out += first ? "  " : ",\n  ";
    first = false;
  };
  // Pids and tids from 1 (some viewers treat 0 as the idle process).
  for (size_t p = 0; p < procs_.size(); ++p) {
    const std::string pid = std::to_string(p + 1);
    begin_event();
    out += "{\"name\": \"process_name\", \"ph\": \"M\", \"pid\": " + pid + ", \"tid\": 0, \"args\": {\"name\": ";
    quoted(out, procs_[p].name);
    out += "}}";
    begin_event();
    out += "{\"name\": \"process_sort_index\", \"ph\": \"M\", \"pid\": " + pid +
           ", \"tid\": 0, \"args\": {\"sort_index\": " + pid + "}}";
    for (size_t t = 0; t < procs_[p].threads.size(); ++t) {
      const std::string tid = std::to_string(t + 1);
      begin_event();
      out += "{\"name\": \"thread_name\", \"ph\": \"M\", \"pid\": " + pid + ", \"tid\": " + tid +
             ", \"args\": {\"name\": ";
      quoted(out, procs_[p].threads[t]);
      out += "}}";
      begin_event();
      out += "{\"name\": \"thread_sort_index\", \"ph\": \"M\", \"pid\": " + pid + ", \"tid\": " + tid +
             ", \"args\": {\"sort_index\": " + tid + "}}";
    }
  }
  for (const Slice& s : slices_) {
    const TrackId& k = tracks_[s.track];
    begin_event();
    out += "{\"name\": ";
    quoted(out, s.what);
    out += ", \"ph\": \"X\", \"ts\": " + ts(s.begin) + ", \"dur\": " + ts(s.end - s.begin) +
           ", \"pid\": " + std::to_string(k.pid + 1) + ", \"tid\": " + std::to_string(k.tid + 1) + "}";
  }
  for (const Sample& c : counters_) {
    begin_event();
    out += "{\"name\": ";
    quoted(out, c.name);
    out += ", \"ph\": \"C\", \"ts\": " + ts(c.at) + ", \"pid\": " + std::to_string(tracks_[c.track].pid + 1) +
           ", \"args\": {\"value\": " + std::to_string(c.value) + "}}";
  }
  out += "\n],\n\"displayTimeUnit\": \"ns\",\n\"otherData\": {\"tool\": \"arborist-vp\", \"end_us\": " + ts(end_) +
         ", \"slices\": " + std::to_string(slices_.size()) + ", \"counters\": " + std::to_string(counters_.size()) +
         "}}\n";
  return out;
}

std::string Timeline::write(const std::string& path) const {
  namespace fs = std::filesystem;
  if (path.empty()) return "needs a file name";
  std::error_code ec;
  if (fs::is_directory(path, ec)) return "is a folder, not a file";
  const fs::path p(path);
  const fs::path dir = p.has_parent_path() ? p.parent_path() : fs::path(".");
  if (!fs::is_directory(dir, ec)) return "the folder " + dir.string() + " does not exist";
  const std::string temp = (dir / ("." + p.filename().string() + "." + std::to_string(::getpid()) + ".tmp")).string();
  {
    std::ofstream f(temp, std::ios::binary | std::ios::trunc);
    if (!f) return std::string("cannot write there: ") + std::strerror(errno);
    f << text();
    f.close();
    if (!f) {
      ::unlink(temp.c_str());
      return "cannot write the file";
    }
  }
  if (std::rename(temp.c_str(), path.c_str()) != 0) {
    const int err = errno;
    ::unlink(temp.c_str());
    return std::string("cannot write the file: ") + std::strerror(err);
  }
  return "";
}

}  // namespace arborist::vp
