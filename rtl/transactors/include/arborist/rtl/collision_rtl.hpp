#pragma once
// The Collision Detection Units' RTL (rtl/toolbox/collision_unit_2d.sv, Verilated, one model a
// unit) behind the block's one interface, CollisionIf: chosen by accel.collision.model=rtl. The
// RTL is the 2D grid in the traversal edge mode (the block): a query on such a map runs
// every state and edge request on the RTL; any other map (3D voxels, arms) or the discrete edge
// mode, and a geometry the TLM model refuses (BadMap), runs on the TLM model given at
// construction, its rules and cycles, with a one-time warning. The units' pool is the TLM
// model's (a request takes the unit free earliest, ties to the lowest index, from the cycle of
// its issue); each unit's Verilated model keeps its own line buffer from request to request, as
// the TLM model's units do. A request clocks its unit's model itself, cycle by cycle from the
// cycle the unit takes it: the transactor performs each row read the RTL issues through
// map_port (the platform's map memory, at the RTL's issue cycle, so bank conflicts and errors
// are the memory's), hands the row back in the cycle the read completes, and returns the
// completion at the cycle the RTL raises `done`, as the TLM model returns its own.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <systemc>

#include "arborist/rtl/rtl_block.hpp"
#include "arborist/vp/common/counter_list.hpp"
#include "arborist/vp/common/mem_port.hpp"
#include "arborist/vp/toolbox/collision_detector.hpp"
#include "arborist/vp/toolbox/collision_if.hpp"

namespace arborist::rtl {

class CollisionRtl : public sc_core::sc_module, public vp::toolbox::CollisionIf, public RtlBlock {
 public:
  static constexpr const char* kMsgType = "arborist/rtl/collision";
  using Detector = vp::toolbox::CollisionDetector;
  // NoSupercover: the test-only broken build (a corner crossed without its two side cells).
  // Slow: a test-only build with other stage cycles (the timing calibration's second point).
  enum class Variant { Chip, NoSupercover, Slow };
  // The build's line buffer and stage cycles (Detector::Config's fields of the same names),
  // fixed when it is Verilated (rtl/CMakeLists.txt); the other fields are the defaults.
  static Detector::Config built(Variant v = Variant::Chip);
  // "" when `c` is what the build implements, else what is not, naming the parameter (under
  // `prefix`).
  static std::string config_error(const Detector::Config& c, const std::string& prefix, Variant v = Variant::Chip);

  vp::accel::MemPort map_port;  // -> the map memory (map bytes at address 0)

  // `tlm`: the TLM model the other maps run on (its map_port bound by the owner). Throws
  // std::invalid_argument on a config_error.
  CollisionRtl(sc_core::sc_module_name name, const Detector::Config& cfg, Detector& tlm,
               Variant variant = Variant::Chip);
  ~CollisionRtl() override;

  void configure(const vp::toolbox::MapGeometry& geometry) override;
  bool inside_space(const float* q) const override;
  bool state_valid(const float* q, sc_core::sc_time& t) override;
  bool edge_valid(const float* a, const float* b, sc_core::sc_time& t) override;
  void edge_valid_batch(const std::vector<vp::toolbox::EdgeRequest>& in,
                        std::vector<vp::toolbox::EdgeResponse>& out) override;
  bool read_error() const override;

  // Whether the configured map runs on the RTL (a usable 2D grid, traversal edges).
  bool on_rtl() const { return on_rtl_; }
  Detector::Status status() const;
  uint64_t error_address() const;

  // The TLM model's counters (CollisionDetector::add_counters, its names): the RTL's requests
  // and the TLM model's together.
  void add_counters(vp::CounterList& list, const std::string& prefix) const override;
  void reset_counters() override;
  // Unit 0's signals (the others run untraced).
  void trace(const std::string& path) override;

  // What the RTL did in the last request it ran, in cycles from the cycle its unit took it: each
  // cell tested (the cycle its test started, its x and y), each row read (issue and completion
  // cycle), and the cycle `done` rose.
  struct Observed {
    struct Cell {
      uint64_t at;
      int64_t x, y;
    };
    std::vector<Cell> cells;
    std::vector<std::pair<uint64_t, uint64_t>> reads;
    uint64_t done = 0;
    unsigned unit = 0;
  };
  const Observed& last() const { return last_; }

 private:
  struct Model;

  bool run(const float* a, const float* b, bool is_edge, sc_core::sc_time& t);

  Detector::Config cfg_;
  Detector& tlm_;
  Variant variant_;
  std::vector<std::unique_ptr<Model>> units_;
  std::vector<uint64_t> free_;  // the cycle each unit is free from
  std::vector<Detector::UnitCounters> unit_ctr_;
  std::vector<uint32_t> order_;  // edge_valid_batch: the issue order
  std::vector<uint8_t> row_;
  vp::toolbox::MapGeometry geom_;
  bool on_rtl_ = false, warned_ = false;
  Detector::Status status_ = Detector::Status::BadMap;
  uint64_t error_address_ = 0;
  uint64_t trace_last_ = 0;
  Observed last_;
  Detector::Counters ctr_;
};

}  // namespace arborist::rtl
