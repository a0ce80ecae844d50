#pragma once
// The Query Identifier's interface: a neighbour list (streaming, entry i arriving at at[i])
// in, the entries that pass PropagatingPoints out, with their points and state entries. Times
// are the caller's local time. The TLM model is QueryIdentifier.
#include <array>
#include <cstdint>
#include <vector>

#include <systemc>

#include "arborist/vp/common/limits.hpp"
#include "arborist/vp/common/types.hpp"

namespace arborist::vp::pqr {

struct ValidQuery {
  accel::Slot slot;
  float cost;                         // edge cost from the neighbour list
  std::array<float, kMaxDims> point;  // the neighbour's point (dims floats, rest 0)
  accel::NodeState state;             // the neighbour's state entry as read (g, id, set, owner)
  sc_core::sc_time at;                // when it leaves the identifier (caller's local time)
};

// The expanding node z, for the multi-tree rule.
struct Origin {
  uint32_t tree;           // z's owning tree (NodeState::tree())
  float g;                 // g(z)
  bool overriding = true;  // nodes of other trees propagate (Step 2); false: only unvisited ones
};

struct IdentifyRequest {
  const std::vector<accel::NeighbourEntry>* list;
  const std::vector<sc_core::sc_time>* at;  // arrival of each entry (none before issue)
  const Origin* origin;                     // null: the single-tree rule (valid = Unvisited)
  sc_core::sc_time issue;
};
struct IdentifyResponse {
  std::vector<ValidQuery> valid;
  sc_core::sc_time done;
  bool ok = true;  // false: a read answered an error (that entry is left out)
};

class QueryIdentifierIf {
 public:
  virtual ~QueryIdentifierIf() = default;
  virtual bool identify(const std::vector<accel::NeighbourEntry>& list, const std::vector<sc_core::sc_time>& at,
                        int dims, std::vector<ValidQuery>& out, sc_core::sc_time& t) = 0;
  virtual bool identify(const std::vector<accel::NeighbourEntry>& list, const std::vector<sc_core::sc_time>& at,
                        int dims, const Origin& z, std::vector<ValidQuery>& out, sc_core::sc_time& t) = 0;
  virtual void identify_batch(const std::vector<IdentifyRequest>& in, int dims, std::vector<IdentifyResponse>& out) = 0;
  // The state table read (a tree's own table: BFMT*).
  virtual void set_state_base(uint64_t base) = 0;
};

}  // namespace arborist::vp::pqr
