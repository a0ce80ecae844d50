#pragma once
// Samples, the FMT* connection radius and the sample file format.
#include <cstdint>
#include <string>
#include <vector>

#include "arborist/workloads/validator.hpp"

namespace arborist {

// A set of points in a D-dimensional space, stored row-major.
struct SampleSet {
  int dims = 0;
  std::vector<double> coords;
  size_t size() const { return dims ? coords.size() / dims : 0; }
  const double* operator[](size_t i) const { return coords.data() + i * dims; }
};

// Rounds a coordinate to the nearest float32. All of the project's points (samples, start
// and goal) are float-representable, so the float64 and float32 modes see the same points
// and differ only in arithmetic.
double to_float_grid(double v);

// The most samples a problem may have (--samples, a sample file): 10^8, checked before anything
// is allocated for them.
constexpr size_t kMaxSamples = 100000000;

// N collision-free samples drawn uniformly from the space by rejection, deterministic in the
// seed: coordinates are drawn axis by axis from one xoshiro256** stream, rounded to float32,
// and the rounded point is tested. Throws InputError if n exceeds kMaxSamples or too few free
// points are found.
SampleSet sample_free(const StateValidator& v, size_t n, uint64_t seed);

// Estimated free volume mu(X_free): the box volume times the fraction of `probes` uniform
// points (fixed seed) that are valid. Grid workloads compute theirs exactly instead.
double estimate_free_volume(const StateValidator& v, size_t probes = 200000);

// The FMT* radius of Janson et al. 2015 (Thm. 4.1):
//   r_n = (1 + eta) * 2 * (1/d)^(1/d) * (mu(X_free) / zeta_d)^(1/d) * (log(n) / n)^(1/d)
// with zeta_d = pi^(d/2) / Gamma(d/2 + 1) the unit-ball volume and n the number of samples.
double fmt_radius(int dims, size_t n, double free_volume, double eta = 0.1);

// Text, one sample per line, coordinates separated by spaces, printed with %.17g. Lines that
// start with '#' are comments.
void write_samples(const std::string& path, const SampleSet& s, const std::string& comment);
std::string samples_text(const SampleSet& s, const std::string& comment);  // what write_samples writes
SampleSet read_samples(const std::string& path, int dims);

// Parses "x,y[,...]" (as --start/--goal take it) into exactly `dims` numbers.
std::vector<double> parse_point(const std::string& flag, const std::string& text, int dims);

}  // namespace arborist
