#pragma once
// The flags that define a planning problem, and the planner's options, declared once for
// `arborist plan` and `arborist-vp run` so that each means the same to both tools: added to a
// subcommand's Boost.Program_options table, read into ProblemFlags and PlannerFlags (every value
// checked, no file opened), then resolved into a Problem (the workload loaded; start, goal,
// samples, radius and edge mode) once the tool has checked its outputs.
#include <cstdint>
#include <optional>
#include <string>

#include <boost/program_options/options_description.hpp>
#include <boost/program_options/variables_map.hpp>

#include "arborist/workloads/sampling.hpp"
#include "arborist/workloads/workload.hpp"

namespace arborist {

// The problem: --map, --cfgs, --scenario, --map-seed, --seed, --samples, --samples-in,
// --samples-out, --radius, --start, --goal, --edge-check.
void add_problem_options(boost::program_options::options_description& desc);

// What --help says of the planners a tool runs; the options mean the same on both tools.
struct PlannerChoices {
  std::string default_planner;  // "arborist" (arborist plan) or "fmt" (the chip)
  std::string planners;         // the names --planner takes
  std::string max_trees;        // the bound of --max-trees, e.g. "at most 1000"
  std::string histogram_bins;   // the bound of --histogram-bins, e.g. "2 to 2^20"
};

// The planner's options: --planner, --max-trees, --beta, --split, --histogram-bins, --parents,
// --no-termination-check, --no-heuristic, --iterations.
void add_planner_options(boost::program_options::options_description& desc, const PlannerChoices& choices);

struct ProblemFlags {
  WorkloadOptions workload;             // --map, --cfgs, --scenario, --map-seed
  uint64_t seed = 1;                    // --seed
  size_t samples = 0;                   // --samples; 0: the workload's N
  std::string samples_in, samples_out;  // empty: the samples are drawn / not written
  double radius = 0.0;                  // --radius; 0: r_n
  std::string radius_text;              // as given (empty: r_n)
  std::string start, goal;              // as given (empty: the workload's)
  std::string edge_check;               // as given (empty: the workload's)
};

// Every problem flag, checked (InputError naming the flag and its value).
ProblemFlags read_problem_flags(const boost::program_options::variables_map& vm);

struct PlannerFlags {
  std::string planner;
  int max_trees = 0;            // 0: the workload's MAX_TREE
  std::optional<double> beta;   // none: the workload's
  bool split_histogram = false;  // --split histogram (default gap)
  int histogram_bins = 256;
  bool parents_all_trees = false;  // --parents all (default own)
  bool termination_check = true, heuristic = true;
  int iterations = 4;

  // The workload's MAX_TREE and beta where the flags gave none.
  PlannerFlags with_defaults(const WorkloadSpec& spec) const;
};

// Every planner flag, checked; which planner names a tool runs is the tool's to check.
PlannerFlags read_planner_flags(const boost::program_options::variables_map& vm);

struct Problem {
  std::string name;  // the workload's
  Workload workload;
  std::vector<double> start, goal;
  SampleSet samples;
  double radius = 0.0;
  EdgeMode edge;
  // The user's points that rounding to float32 changed (round_to_float32 only).
  size_t rounded_samples = 0;
  bool rounded_start = false, rounded_goal = false;
  double sampling_ms = 0.0;  // drawing or reading the samples
};

// Loads workload `name` and resolves the flags against it: the user's --start and --goal are
// checked against the map, the samples drawn (--seed, --samples) or read (--samples-in) and
// checked, the radius is --radius or r_n, and the edge mode's steps per edge are bounded. With
// round_to_float32 the user's points are rounded to float32 and counted in rounded_*; without,
// they are used exactly as given. Throws InputError naming the flag (or the file) and the problem;
// running out of memory is InputError naming what was being built.
Problem resolve_problem(const std::string& name, const ProblemFlags& flags, bool round_to_float32);

// What --samples-out writes: the samples, one per line, under a comment naming the workload,
// their dimensions and the seed they were drawn with.
std::string samples_out_text(const std::string& workload, const SampleSet& samples, uint64_t seed);

// "N samples[, the start][, the goal]": what rounding to float32 changed.
std::string rounding_summary(const Problem& p);
bool rounded_any(const Problem& p);

}  // namespace arborist
