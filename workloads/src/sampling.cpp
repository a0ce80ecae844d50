#include "arborist/workloads/sampling.hpp"

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "arborist/workloads/error.hpp"
#include "arborist/workloads/rng.hpp"
#include "input_file.hpp"
#include "text.hpp"

namespace arborist {

double to_float_grid(double v) { return static_cast<double>(static_cast<float>(v)); }

SampleSet sample_free(const StateValidator& v, size_t n, uint64_t seed) {
  const Space& s = v.space();
  if (n > kMaxSamples)
    throw InputError("--samples " + std::to_string(n),
                     "more than the limit of " + std::to_string(kMaxSamples) + " samples");
  SampleSet out;
  out.dims = s.dims;
  out.coords.reserve(n * s.dims);
  Rng rng(seed);
  std::vector<double> q(s.dims);
  // Enough attempts for a free fraction of 0.1%, and never an endless loop.
  const size_t max_attempts = 1000 * n + 1000000;
  size_t attempts = 0;
  while (out.size() < n) {
    if (++attempts > max_attempts)
      throw InputError("sampler", "found only " + std::to_string(out.size()) + " free samples of " + std::to_string(n) +
                                      " in " + std::to_string(max_attempts) + " draws: the free space is too small");
    for (int d = 0; d < s.dims; ++d) {
      q[d] = to_float_grid(rng.uniform(s.lo[d], s.hi[d]));
      if (q[d] >= s.hi[d]) q[d] = std::nextafter(static_cast<float>(s.hi[d]), -INFINITY);
    }
    if (v.valid(q.data())) out.coords.insert(out.coords.end(), q.begin(), q.end());
  }
  return out;
}

double estimate_free_volume(const StateValidator& v, size_t probes) {
  const Space& s = v.space();
  Rng rng(0x5eed5eedULL);
  std::vector<double> q(s.dims);
  size_t free = 0;
  for (size_t i = 0; i < probes; ++i) {
    for (int d = 0; d < s.dims; ++d) q[d] = rng.uniform(s.lo[d], s.hi[d]);
    free += v.valid(q.data()) ? 1 : 0;
  }
  return s.volume() * static_cast<double>(free) / static_cast<double>(probes);
}

double fmt_radius(int dims, size_t n, double free_volume, double eta) {
  const double d = dims;
  const double zeta = std::pow(M_PI, d / 2.0) / std::tgamma(d / 2.0 + 1.0);
  const double nn = static_cast<double>(n);
  return (1.0 + eta) * 2.0 * std::pow(1.0 / d, 1.0 / d) * std::pow(free_volume / zeta, 1.0 / d) *
         std::pow(std::log(nn) / nn, 1.0 / d);
}

std::string samples_text(const SampleSet& s, const std::string& comment) {
  std::string out;
  if (!comment.empty()) out += "# " + comment + "\n";
  char buf[40];
  for (size_t i = 0; i < s.size(); ++i) {
    for (int d = 0; d < s.dims; ++d) {
      std::snprintf(buf, sizeof buf, d ? " %.17g" : "%.17g", s[i][d]);
      out += buf;
    }
    out += '\n';
  }
  return out;
}

void write_samples(const std::string& path, const SampleSet& s, const std::string& comment) {
  // A temporary file beside it, renamed into place: the file is whole or not there.
  const std::string temp = path + ".tmp";
  std::FILE* f = std::fopen(temp.c_str(), "w");
  if (!f) throw InputError(path, "cannot open for writing");
  const std::string text = samples_text(s, comment);
  const bool ok = std::fwrite(text.data(), 1, text.size(), f) == text.size();
  if (std::fclose(f) != 0 || !ok || std::rename(temp.c_str(), path.c_str()) != 0) {
    std::remove(temp.c_str());
    throw InputError(path, "write failed");
  }
}

namespace {
bool parse_number(const std::string& tok, double& out) {
  char* end = nullptr;
  errno = 0;
  out = std::strtod(tok.c_str(), &end);
  return !tok.empty() && *end == '\0' && errno == 0 && std::isfinite(out);
}

// parse_number of the token [first, last): std::from_chars (exact, no locale) when it reads the
// whole token as a normal number, where strtod gives the same value without an error; any
// other token (a zero, a subnormal, '+', hex, inf, junk) goes through parse_number itself.
bool parse_token(const char* first, const char* last, double& out) {
  const std::from_chars_result r = std::from_chars(first, last, out);
  if (r.ec == std::errc() && r.ptr == last && std::isnormal(out)) return true;
  return parse_number(std::string(first, last), out);
}

// The C locale's whitespace, as operator>> splits a line into tokens.
bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\v' || c == '\f' || c == '\r'; }

}  // namespace

SampleSet read_samples(const std::string& path, int dims) {
  std::ifstream in = input::open(path, "a sample file");
  SampleSet s;
  s.dims = dims;
  std::string line;
  int lineno = 0;
  while (std::getline(in, line)) {
    ++lineno;
    if (line.empty() || line[0] == '#') continue;
    // Every line ends with a newline (samples_text writes one): a sample without it is a file
    // cut short, maybe inside a number.
    if (in.eof())
      throw InputError(path, "line " + std::to_string(lineno) +
                                 ": truncated: the file ends inside a sample (no newline after its last number)");
    const char* p = line.data();
    const char* const end = p + line.size();
    int count = 0;
    for (;;) {
      while (p != end && is_space(*p)) ++p;
      if (p == end) break;
      const char* const tok = p;
      while (p != end && !is_space(*p)) ++p;
      double v;
      if (!parse_token(tok, p, v))
        throw InputError(path, "line " + std::to_string(lineno) + ": '" + text::printable(std::string(tok, p)) +
                                   "' is not a finite number");
      if (++count <= dims) s.coords.push_back(v);
    }
    if (count == dims && s.size() > kMaxSamples)
      throw InputError(path, "line " + std::to_string(lineno) + ": more than the limit of " +
                                 std::to_string(kMaxSamples) + " samples");
    if (count != dims)
      throw InputError(path, "line " + std::to_string(lineno) + " has " + std::to_string(count) +
                                 " coordinates, the workload has " + std::to_string(dims) + " dimensions");
  }
  if (s.size() == 0) throw InputError(path, "no samples in the file");
  return s;
}

std::vector<double> parse_point(const std::string& flag, const std::string& text, int dims) {
  std::vector<double> p;
  std::stringstream ss(text);
  std::string tok;
  while (std::getline(ss, tok, ',')) {
    double v;
    if (!parse_number(tok, v)) throw InputError(flag + " " + text::printable(text), "'" + text::printable(tok) + "' is not a finite number");
    p.push_back(v);
  }
  if (static_cast<int>(p.size()) != dims)
    throw InputError(flag + " " + text, "expected " + std::to_string(dims) + " comma-separated coordinates, got " + std::to_string(p.size()));
  return p;
}

}  // namespace arborist
