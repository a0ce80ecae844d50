#pragma once
// The order a block serves one wavefront step's batch of requests in: by issue time, requests
// issued at the same time in the order given. Every TLM block's batch call serves its requests
// one at a time in this order, each as its single call at its issue time would.
#include <algorithm>
#include <cstdint>
#include <numeric>
#include <vector>

#include <systemc>

namespace arborist::vp::accel {

template <class Request>
void issue_order(const std::vector<Request>& requests, std::vector<uint32_t>& order) {
  order.resize(requests.size());
  std::iota(order.begin(), order.end(), 0u);
  std::stable_sort(order.begin(), order.end(),
                   [&](uint32_t a, uint32_t b) { return requests[a].issue < requests[b].issue; });
}

}  // namespace arborist::vp::accel
