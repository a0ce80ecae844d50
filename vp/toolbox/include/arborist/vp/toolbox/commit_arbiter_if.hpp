#pragma once
// The Commit Arbiter's interface: one round's claims in, per claimed node the winner out (in
// ascending x_id). Times are the caller's local time. The TLM model is CommitArbiter.
//
// resolve() is already the round's batch call: a claim carries no issue time because the round
// commits after its step has ended (every claim exists by then), so the claims stream in from
// one issue time, t, and the winners are out at t on return.
#include <cstdint>
#include <vector>

#include <systemc>

#include "arborist/vp/common/types.hpp"

namespace arborist::vp::toolbox {

struct Claim {
  accel::Slot x;       // the claimed node
  uint32_t x_id;       // its id (golden numbering), the arbiter's primary key
  float cost;          // g(y) + c(y, x)
  uint32_t tree;       // the claiming tree
  accel::Slot parent;  // y
  uint32_t parent_id;  // y's id
};

class CommitArbiterIf {
 public:
  virtual ~CommitArbiterIf() = default;
  virtual void resolve(const std::vector<Claim>& claims, std::vector<Claim>& winners, sc_core::sc_time& t) = 0;
};

}  // namespace arborist::vp::toolbox
