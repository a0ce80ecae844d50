// The SystemC kernel the project builds from Accellera's release links and simulates: a
// clocked process sees the clock edges at the simulated times a 500 MHz clock gives.
#include <gtest/gtest.h>

#include <systemc>

namespace {

SC_MODULE(EdgeCounter) {
  sc_core::sc_in<bool> clk;
  int edges = 0;
  sc_core::sc_time last;
  void on_edge() {
    ++edges;
    last = sc_core::sc_time_stamp();
  }
  SC_CTOR(EdgeCounter) {
    SC_METHOD(on_edge);
    sensitive << clk.pos();
    dont_initialize();
  }
};

}  // namespace

TEST(SystemC, VersionAndClockedProcess) {
  EXPECT_NE(std::string(sc_core::sc_version()).find("2.3.4"), std::string::npos) << sc_core::sc_version();
  sc_core::sc_clock clk("clk", sc_core::sc_time(2, sc_core::SC_NS));
  EdgeCounter counter("counter");
  counter.clk(clk);
  sc_core::sc_start(sc_core::sc_time(100, sc_core::SC_NS));
  EXPECT_EQ(counter.edges, 50);
  EXPECT_EQ(counter.last, sc_core::sc_time(98, sc_core::SC_NS));
}

int sc_main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
