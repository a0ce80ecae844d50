#pragma once
// Test-bench glue: an expecting traffic generator behind a protocol checker, bound to the
// target socket under test, and the gtest checks every test ends with.
#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

#include <systemc>
#include <tlm>

#include "support/protocol_checker.hpp"
#include "support/traffic_generator.hpp"

namespace arborist::vp::test {

using TargetSocket = tlm::tlm_base_target_socket_b<32, tlm::tlm_fw_transport_if<>, tlm::tlm_bw_transport_if<>>;

struct CheckedInitiator {
  TrafficGenerator tg;
  ProtocolChecker checker;

  CheckedInitiator(const std::string& name, std::vector<Transfer> script, TargetSocket& target)
      : tg(name.c_str(), std::move(script)), checker((name + "_checker").c_str()) {
    tg.socket.bind(checker.target_socket);
    checker.initiator_socket.bind(target);
  }
  const Result& operator[](size_t i) const { return tg.results().at(i); }
};

inline void expect_clean(const TrafficGenerator& tg) {
  EXPECT_TRUE(tg.done()) << tg.name() << " did not finish its script";
  EXPECT_TRUE(tg.errors().empty()) << tg.report();
}

inline void expect_clean(const CheckedInitiator& i) {
  expect_clean(i.tg);
  EXPECT_TRUE(i.checker.violations().empty()) << i.checker.report();
}

}  // namespace arborist::vp::test
