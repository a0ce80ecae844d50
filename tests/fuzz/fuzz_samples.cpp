// libFuzzer target: sample files and --start/--goal points (workloads/src/sampling.cpp). The first
// byte picks the dimension (2..7); the rest is the file, and its first line is also parsed as a
// point.
#include <cmath>

#include "arborist/workloads/sampling.hpp"
#include "fuzz_support.hpp"

using namespace arborist;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  const int dims = 2 + data[0] % 6;
  const std::string& path = fuzz::input_file().write(data + 1, size - 1);
  try {
    const SampleSet s = read_samples(path, dims);
    FUZZ_CHECK(s.dims == dims && s.size() >= 1 && s.coords.size() == s.size() * size_t(dims), "ragged sample set");
    for (double v : s.coords) FUZZ_CHECK(std::isfinite(v), "a non-finite coordinate accepted");
    // What write_samples would write reads back as the same points.
    const std::string text = samples_text(s, "fuzz");
    const std::string& again = fuzz::input_file().write(reinterpret_cast<const uint8_t*>(text.data()), text.size());
    const SampleSet t = read_samples(again, dims);
    FUZZ_CHECK(t.coords == s.coords, "samples_text does not read back");
  } catch (const InputError& e) {
    fuzz::check_refusal(e, path);
  }
  const std::string text(reinterpret_cast<const char*>(data + 1), size - 1);
  const std::string line = text.substr(0, text.find('\n'));
  try {
    const std::vector<double> p = parse_point("--start", line, dims);
    FUZZ_CHECK(p.size() == size_t(dims), "a point of the wrong dimension accepted");
    for (double v : p) FUZZ_CHECK(std::isfinite(v), "a non-finite coordinate accepted");
  } catch (const InputError& e) {
    const std::string what = e.what();
    FUZZ_CHECK(what.rfind("--start ", 0) == 0, "the message does not name the flag: '" + what + "'");
  }
  return 0;
}
