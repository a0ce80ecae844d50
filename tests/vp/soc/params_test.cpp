// The parameter set's parsing of config-file lines (vp/common/src/params.cpp), for inputs found by
// tests/fuzz/fuzz_params: bytes that a C string would cut short.
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "arborist/vp/common/params.hpp"
#include "arborist/workloads/error.hpp"

namespace {

using arborist::InputError;
using arborist::vp::ParamSet;

ParamSet params() {
  ParamSet p;
  p.declare("platform.ram.banks", "1", "count", "banks");
  p.declare("core.clock_hz", "500000000", "Hz", "clock", ParamSet::Range::real(1e3, 1e11));
  return p;
}

std::string file(const std::string& name, const std::string& content) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path, std::ios::binary) << content;
  return path;
}

// The message is what() up to its first NUL: the problem must come before any.
std::string message_of_file(const std::string& content) {
  ParamSet p = params();
  const std::string path = file("params_test.cfg", content);
  try {
    p.load_file(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "accepted";
}

TEST(ParamSet, ControlBytesInALineShowAsQuestionMarks) {
  const std::string m = message_of_file(std::string("banks\0 4 # x\n", 13));
  EXPECT_NE(m.find(":1: expected name=value, got 'banks? 4'"), std::string::npos) << m;
  const std::string u = message_of_file(std::string("no.such\x01 = 4\n", 13));
  EXPECT_NE(u.find("unknown parameter 'no.such?'"), std::string::npos) << u;
}

TEST(ParamSet, ANulByteDoesNotEndANumber) {
  const std::string m = message_of_file(std::string("platform.ram.banks = 4\0junk\n", 28));
  EXPECT_NE(m.find(":1: '4?junk' is not a valid value for platform.ram.banks"), std::string::npos) << m;
  const std::string r = message_of_file(std::string("core.clock_hz = 1e9\0\n", 21));
  EXPECT_NE(r.find(":1: '1e9?' is not a valid value for core.clock_hz"), std::string::npos) << r;
  // Without the NUL both are fine.
  EXPECT_EQ(message_of_file("platform.ram.banks = 4\ncore.clock_hz = 1e9\n"), "accepted");
}

}  // namespace
