// 2D workloads: the Moving AI loaders and their refusals, the two edge modes, the embedded
// generators, the seeded sampler, the sample file and the FMT* radius.
#include <gtest/gtest.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "arborist/workloads/error.hpp"
#include "arborist/workloads/generators.hpp"
#include "arborist/workloads/movingai.hpp"
#include "arborist/workloads/rng.hpp"
#include "arborist/workloads/sampling.hpp"
#include "arborist/workloads/workload.hpp"

using namespace arborist;

namespace {

std::string temp_file(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

GridValidator one_obstacle() {
  GridMap m(10, 10);
  m.set(5, 5, true);
  return GridValidator(m);
}

}  // namespace

TEST(MovingAi, LoadsAMapAndItsScenarios) {
  const auto map = temp_file("m.map", "type octile\nheight 2\nwidth 3\nmap\n.@.\nT.G\n");
  GridMap m = load_movingai_map(map);
  EXPECT_EQ(m.width, 3);
  EXPECT_EQ(m.height, 2);
  EXPECT_FALSE(m.is_blocked(0, 0));
  EXPECT_TRUE(m.is_blocked(1, 0));
  EXPECT_TRUE(m.is_blocked(0, 1));
  EXPECT_FALSE(m.is_blocked(2, 1));
  EXPECT_TRUE(m.is_blocked(3, 0)) << "outside the map is blocked";
  const auto scen = temp_file("m.map.scen", "version 1\n0\tm.map\t3\t2\t0\t0\t2\t1\t2.5\n");
  const auto s = load_movingai_scen(scen);
  ASSERT_EQ(s.size(), 1u);
  EXPECT_EQ(s[0].goal_x, 2);
  EXPECT_EQ(s[0].goal_y, 1);
}

TEST(MovingAi, RefusesMalformedAndTruncatedMaps) {
  auto expect_error = [](const std::string& text, const std::string& needle) {
    const auto path = temp_file("bad.map", text);
    try {
      load_movingai_map(path);
      ADD_FAILURE() << "accepted: " << text;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  expect_error("type octile\nheight 3\nwidth 3\nmap\n...\n...\n", "truncated");
  expect_error("type octile\nheight 2\nwidth 3\nmap\n...\n..\n", "row 1");
  expect_error("type octile\nheight 2\nwidth 3\nmap\n...\n.x.\n", "unknown cell");
  expect_error("hello\n", "not a Moving AI map");
  expect_error("type octile\nheight -2\nwidth 3\nmap\n", "height");
  EXPECT_THROW(load_movingai_map("/nonexistent/file.map"), InputError);
}

TEST(EdgeModes, DiscretePointsAndExactTraversal) {
  const GridValidator v = one_obstacle();
  const double a[2] = {4.5, 4.5}, b[2] = {6.5, 6.5};
  EdgeMode discrete = EdgeMode::parse("discrete:0.5");
  EXPECT_FALSE(v.edge_valid(a, b, discrete));
  EXPECT_FALSE(v.edge_valid(a, b, EdgeMode::parse("traversal")));
  // A segment that clips the obstacle's corner: coarse discrete steps miss it, traversal sees it.
  const double c[2] = {4.9, 4.0}, d[2] = {5.1, 7.0};
  EXPECT_TRUE(v.edge_valid(c, d, EdgeMode::parse("discrete:5")));
  EXPECT_FALSE(v.edge_valid(c, d, EdgeMode::parse("traversal")));
  // Passing exactly through a corner of the obstacle touches it (supercover).
  const double e[2] = {4.0, 4.0}, f[2] = {5.0, 5.0};
  EXPECT_FALSE(v.edge_valid(e, f, EdgeMode::parse("traversal")));
  const double g[2] = {1.2, 8.5}, h[2] = {9.7, 8.5};
  EXPECT_TRUE(v.edge_valid(g, h, EdgeMode::parse("traversal")));
  EXPECT_THROW(EdgeMode::parse("discrete:-1"), InputError);
  EXPECT_THROW(EdgeMode::parse("bogus"), InputError);
}

TEST(EdgeModes, TraversalIsNeverLooserThanAFineDiscreteCheck) {
  const Workload w = load_workload("2d-city", {});
  Rng rng(4);
  int valid = 0, invalid = 0;
  for (int i = 0; i < 4000; ++i) {
    double a[2] = {rng.uniform(0, 1024), rng.uniform(0, 1024)};
    double b[2] = {a[0] + rng.uniform(-30, 30), a[1] + rng.uniform(-30, 30)};
    if (!w.validator->valid(a) || !w.validator->valid(b)) continue;
    const bool t = w.validator->edge_valid(a, b, EdgeMode::parse("traversal"));
    const bool fine = w.validator->edge_valid(a, b, EdgeMode::parse("discrete:0.01"));
    if (t) {
      EXPECT_TRUE(fine) << a[0] << "," << a[1] << " -> " << b[0] << "," << b[1];
    }
    (t ? valid : invalid)++;
  }
  EXPECT_GT(valid, 100);
  EXPECT_GT(invalid, 30);
}

TEST(Generators, DeterministicAndSeedDependent) {
  EXPECT_EQ(generate_city(512, 3).blocked, generate_city(512, 3).blocked);
  EXPECT_NE(generate_city(512, 3).blocked, generate_city(512, 4).blocked);
  EXPECT_EQ(generate_maze(512, 31, 2).blocked, generate_maze(512, 31, 2).blocked);
  EXPECT_NE(generate_maze(512, 31, 2).blocked, generate_maze(512, 31, 5).blocked);
  const GridMap city = generate_city(1024, 1);
  const double free_fraction = static_cast<double>(city.free_cells()) / (1024.0 * 1024.0);
  EXPECT_GT(free_fraction, 0.3);
  EXPECT_LT(free_fraction, 0.9);
}

TEST(Workloads, TwoDimensionalDefaultsAreValid) {
  for (const char* name : {"2d-city", "2d-maze"}) {
    const Workload w = load_workload(name, {});
    EXPECT_TRUE(w.validator->valid(w.start.data())) << name;
    EXPECT_TRUE(w.validator->valid(w.goal.data())) << name;
    EXPECT_GT(w.free_volume, 0.0);
  }
  EXPECT_THROW(load_workload("4d-nothing", {}), InputError);
}

TEST(Sampler, DeterministicFreeAndFloatRepresentable) {
  const Workload w = load_workload("2d-maze", {});
  const SampleSet a = sample_free(*w.validator, 5000, 9);
  const SampleSet b = sample_free(*w.validator, 5000, 9);
  const SampleSet c = sample_free(*w.validator, 5000, 10);
  EXPECT_EQ(a.coords, b.coords);
  EXPECT_NE(a.coords, c.coords);
  ASSERT_EQ(a.size(), 5000u);
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_TRUE(w.validator->valid(a[i]));
    for (int d = 0; d < 2; ++d) EXPECT_EQ(a[i][d], static_cast<double>(static_cast<float>(a[i][d])));
  }
  // A fully blocked map cannot be sampled: a clear error, not a hang.
  GridMap full(8, 8);
  for (auto& x : full.blocked) x = 1;
  EXPECT_THROW(sample_free(GridValidator(full), 10, 1), InputError);
}

TEST(SampleFile, RoundTripsExactlyAndRefusesWrongDimension) {
  const Workload w = load_workload("2d-city", {});
  const SampleSet s = sample_free(*w.validator, 300, 2);
  const std::string path = ::testing::TempDir() + "samples.txt";
  write_samples(path, s, "test");
  const SampleSet r = read_samples(path, 2);
  EXPECT_EQ(r.coords, s.coords);
  try {
    read_samples(path, 3);
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("dimensions"), std::string::npos) << e.what();
  }
  EXPECT_THROW(read_samples(temp_file("nan.txt", "1 2\n3 nan\n"), 2), InputError);
  EXPECT_THROW(read_samples(temp_file("empty.txt", "# nothing\n"), 2), InputError);
}

namespace {

// The sample-file rule written plainly: lines split by operator>> (the C locale's whitespace),
// each token read by strtod whole, without errno, finite. Returns the values, or the error.
std::string reference_read(const std::string& text, std::vector<double>& out) {
  std::istringstream in(text);
  std::string line;
  int lineno = 0;
  while (std::getline(in, line)) {
    ++lineno;
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ls(line);
    std::string tok;
    int count = 0;
    while (ls >> tok) {
      char* end = nullptr;
      errno = 0;
      const double v = std::strtod(tok.c_str(), &end);
      if (*end != '\0' || errno != 0 || !std::isfinite(v)) return "line " + std::to_string(lineno) + ": not a number";
      ++count;
      out.push_back(v);
    }
    if (count != 2) return "line " + std::to_string(lineno) + ": count";
  }
  return out.empty() ? "empty" : "";
}

}  // namespace

// Every token form the reader may meet reads as strtod reads it: the same values, bit for bit,
// and the same tokens refused.
TEST(SampleFile, ReadsEveryTokenAsStrtodDoes) {
  const std::vector<std::string> tokens = {
      "587.88421630859375", "0", "-0", "0.0", "+1.5", "-2.25", ".5", "5.", "1e5", "1E-5", "0x1p3", "0X1.8P1",
      "1e-310", "4.9406564584124654e-324", "2.2250738585072014e-308", "1e-400", "1e308", "1.7976931348623157e308",
      "1e309", "inf", "-infinity", "nan", "1.5x", "x", "1,5", "--1", "+-1", "1e", "1e+", "0x", "00012.5000",
      "123456789012345678901234567890", "0.1000000000000000055511151231257827", std::string("1\0x", 3)};
  const std::vector<std::string> seps = {" ", "\t", "  \t ", "\v", "\f", "\r "};
  int accepted = 0, refused = 0, k = 0;
  for (const std::string& tok : tokens)
    for (const std::string& sep : seps) {
      const std::string text = "# comment\n\n" + sep + "3.5" + sep + tok + sep + "\r\n";
      std::vector<double> expect;
      const std::string err = reference_read(text, expect);
      const std::string path = temp_file("tok" + std::to_string(k++) + ".txt", text);
      SCOPED_TRACE("token '" + tok + "' separator " + std::to_string(sep.size()));
      if (err.empty()) {
        ++accepted;
        const SampleSet s = read_samples(path, 2);
        ASSERT_EQ(s.coords.size(), expect.size());
        for (size_t i = 0; i < expect.size(); ++i)
          EXPECT_EQ(std::signbit(s.coords[i]), std::signbit(expect[i])) << i;
        EXPECT_EQ(s.coords, expect);
      } else {
        ++refused;
        EXPECT_THROW(read_samples(path, 2), InputError);
      }
    }
  EXPECT_GT(accepted, 60);
  EXPECT_GT(refused, 60);
  // A line that starts with whitespace before '#' is not a comment.
  EXPECT_THROW(read_samples(temp_file("hash.txt", "1 2\n  # x\n"), 2), InputError);
  try {
    read_samples(temp_file("junk.txt", "1 2\n3\t4.5e\n"), 2);
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("line 2: '4.5e' is not a finite number"), std::string::npos) << e.what();
  }
}

// A file cut short: its last sample has no newline, and its last number may be cut ("3" of
// "35.5"), so it is refused, never read as the number it was cut to.
TEST(SampleFile, RefusesATruncatedFile) {
  for (const char* text : {"10 10\n20 30\n40 3", "10 10\n20 30\n40."}) {
    try {
      read_samples(temp_file("truncated.txt", text), 2);
      ADD_FAILURE() << text;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("line 3: truncated"), std::string::npos) << e.what();
    }
  }
  EXPECT_EQ(read_samples(temp_file("whole.txt", "10 10\n20 30\n# end"), 2).size(), 2u);
}

TEST(Radius, JansonFormula) {
  // d = 2, mu = pi, n = e^2 (log n / n = 2 / e^2): r = 1.1 * 2 * sqrt(1/2) * 1 * sqrt(2 / e^2) = 2.2 / e.
  const double n = std::exp(2.0);
  EXPECT_NEAR(fmt_radius(2, static_cast<size_t>(n), M_PI), 1.1 * 2 * std::sqrt(0.5) * std::sqrt(std::log(7.0) / 7.0), 1e-12);
  EXPECT_NEAR(fmt_radius(3, 1000, 1000.0, 0.0),
              2.0 * std::cbrt(1.0 / 3) * std::cbrt(1000.0 / (4.0 / 3 * M_PI)) * std::cbrt(std::log(1000.0) / 1000.0), 1e-12);
}
