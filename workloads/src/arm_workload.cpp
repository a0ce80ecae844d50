// 5d-arm and 7d-arm: RTRBench's arm maps with their start/goal configurations, or the
// embedded generator.
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "arborist/workloads/arm.hpp"
#include "arborist/workloads/error.hpp"
#include "arborist/workloads/generators.hpp"
#include "arborist/workloads/rng.hpp"
#include "arborist/workloads/rtrbench.hpp"
#include "arborist/workloads/sampling.hpp"
#include "arborist/workloads/workload.hpp"

namespace arborist {

namespace {
constexpr double kLinkLength = 10.0;  // cells, RTRBench's LINK_LENGTH, for 5 and 7 links alike
constexpr uint64_t kEndpointSeed = 0xa3b1e5d7c9f20461ULL;
constexpr int kEndpointPool = 64;
constexpr long kEndpointDraws = 20000000;

// Start and goal where no configuration file gives them: valid configurations drawn from a
// fixed-seed Rng stream (as sample_free draws: axis by axis, rounded to float32) until 64
// are found; of those, the pair with the largest wrapped L2 distance (the planners' metric),
// the first such pair in (i, j) order on ties. Depends only on the map and the dof.
void drawn_endpoints(const ArmValidator& v, const std::string& source, std::vector<double>& start,
                     std::vector<double>& goal) {
  const Space& s = v.space();
  Rng rng(kEndpointSeed);
  std::vector<std::vector<double>> pool;
  std::vector<double> q(s.dims);
  for (long draw = 0; draw < kEndpointDraws && static_cast<int>(pool.size()) < kEndpointPool; ++draw) {
    for (int d = 0; d < s.dims; ++d) {
      q[d] = to_float_grid(rng.uniform(s.lo[d], s.hi[d]));
      if (q[d] >= s.hi[d]) q[d] = std::nextafter(static_cast<float>(s.hi[d]), -INFINITY);
    }
    if (v.valid(q.data())) pool.push_back(q);
  }
  if (pool.size() < 2)
    throw InputError(source, "found " + std::to_string(pool.size()) + " valid arm configurations in " +
                                 std::to_string(kEndpointDraws) + " draws: the arm cannot move on this map");
  const Metric<double> metric(s);
  double best = -1.0;
  size_t bi = 0, bj = 1;
  for (size_t i = 0; i < pool.size(); ++i)
    for (size_t j = i + 1; j < pool.size(); ++j) {
      const double d2 = metric.dist2(pool[i].data(), pool[j].data());
      if (d2 > best) {
        best = d2;
        bi = i, bj = j;
      }
    }
  start = pool[bi];
  goal = pool[bj];
}

std::string default_cfg_path(const std::string& map_path) {
  const std::filesystem::path p(map_path);
  return (p.parent_path() / (p.stem().string() + "_cfgs.txt")).string();
}
}  // namespace

Workload make_arm_workload(const WorkloadSpec& spec, const WorkloadOptions& opt) {
  Workload w;
  w.spec = spec;
  const int dof = spec.dims;
  GridMap map;
  if (opt.map_path.empty()) {
    map = generate_arm_map(50, opt.map_seed);
    w.source = "generated arm map 50x50 (seed " + std::to_string(opt.map_seed) + ")";
  } else {
    map = load_rtrbench_arm_map(opt.map_path);
    w.source = opt.map_path;
  }
  // Configurations: an explicit --cfgs always; beside a real map by default for 5 links,
  // the only DOF RTRBench ships; otherwise drawn.
  std::string cfg_path = opt.cfg_path;
  if (cfg_path.empty() && !opt.map_path.empty() && dof == 5) cfg_path = default_cfg_path(opt.map_path);
  ArmConfigs cfgs;
  double link = kLinkLength;
  if (!cfg_path.empty()) {
    if (!std::filesystem::exists(cfg_path))
      throw InputError(cfg_path, "the arm start/goal configuration file does not exist (give one with --cfgs)");
    cfgs = load_rtrbench_arm_cfgs(cfg_path);
    if (cfgs.dof != dof)
      throw InputError(cfg_path, "DOF = " + std::to_string(cfgs.dof) + ", but workload " + spec.name + " has " +
                                     std::to_string(dof) + " joints");
    link = cfgs.link_length;  // the configurations were made for this length (10 in RTRBench)
  }
  auto v = std::make_shared<ArmValidator>(ArmModel(dof, link, std::move(map)));
  std::vector<double> start, goal;
  EndpointSource from;
  if (!cfg_path.empty()) {
    const int k = opt.scenario < 0 ? 0 : opt.scenario;
    if (k >= static_cast<int>(cfgs.starts.size()))
      throw InputError("--scenario " + std::to_string(opt.scenario),
                       cfg_path + " has only " + std::to_string(cfgs.starts.size()) + " tests");
    start = cfgs.starts[k];
    goal = cfgs.goals[k];
    w.source += ", test " + std::to_string(k) + " of " + cfg_path;
    from.start = cfg_path + " line " + std::to_string(cfgs.start_lines[k]) + " (test " + std::to_string(k) + ") START";
    from.goal = cfg_path + " line " + std::to_string(cfgs.goal_lines[k]) + " (test " + std::to_string(k) + ") GOAL";
  } else {
    drawn_endpoints(*v, w.source, start, goal);
    w.source += ", start/goal drawn (far-apart pair of 64 valid configurations)";
  }
  char buf[96];
  std::snprintf(buf, sizeof buf, ", %d links of %g cells", dof, link);
  w.source += buf;
  w.free_volume = estimate_free_volume(*v);
  attach(w, v, start, goal, EdgeMode{EdgeMode::Kind::Traversal, v->joint_step()}, from);
  return w;
}

}  // namespace arborist
