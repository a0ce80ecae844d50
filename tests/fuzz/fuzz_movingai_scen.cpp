// libFuzzer target: Moving AI version-1 .scen files (workloads/src/movingai.cpp).
#include <cmath>

#include "arborist/workloads/movingai.hpp"
#include "fuzz_support.hpp"

using namespace arborist;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string& path = fuzz::input_file().write(data, size);
  try {
    const std::vector<Scenario> v = load_movingai_scen(path);
    FUZZ_CHECK(!v.empty(), "accepted a file without scenarios");
    long last = 1;
    for (const Scenario& s : v) {
      for (int c : {s.bucket, s.start_x, s.start_y, s.goal_x, s.goal_y})
        FUZZ_CHECK(c >= 0 && c <= kMaxGridSide, "coordinate outside 0.." + std::to_string(kMaxGridSide));
      FUZZ_CHECK(std::isfinite(s.optimal_length), "non-finite optimal length");
      FUZZ_CHECK(s.line > last, "scenario lines out of order");
      last = s.line;
    }
  } catch (const InputError& e) {
    fuzz::check_refusal(e, path);
  }
  return 0;
}
