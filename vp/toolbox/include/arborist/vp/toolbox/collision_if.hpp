#pragma once
// The Collision Detector's interface: edge- and state-validity requests in float32, one bit
// back each. Times are the caller's local time. The TLM model is CollisionDetector.
#include <vector>

#include <systemc>

#include "arborist/vp/toolbox/map_image.hpp"

namespace arborist::vp::toolbox {

struct EdgeRequest {
  const float* a;  // the edge a -> b, in the direction the path runs
  const float* b;
  sc_core::sc_time issue;
};
struct EdgeResponse {
  bool valid = false;  // collision-free
  bool error = false;  // a map read answered an error (valid is then false)
  sc_core::sc_time done;
};

class CollisionIf {
 public:
  virtual ~CollisionIf() = default;
  virtual void configure(const MapGeometry& geometry) = 0;  // the map registers, at query start
  virtual bool inside_space(const float* q) const = 0;      // the load stream's comparator: no time
  virtual bool state_valid(const float* q, sc_core::sc_time& t) = 0;
  virtual bool edge_valid(const float* a, const float* b, sc_core::sc_time& t) = 0;
  virtual void edge_valid_batch(const std::vector<EdgeRequest>& in, std::vector<EdgeResponse>& out) = 0;
  virtual bool read_error() const = 0;  // a map read has answered an error since configure()
};

}  // namespace arborist::vp::toolbox
