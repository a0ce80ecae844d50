#pragma once
// FMT* (Janson et al. 2015): lazy collision checking; each unvisited neighbour x of the
// expanded node z connects only to its best open neighbour y (lowest g(y) + c(y, x), ties to
// the lower id) and only that edge is checked; nodes connected while expanding z enter the
// open set after the whole expansion; the search stops when the goal is taken from the open set.
#include "arborist/host/plan_types.hpp"
#include "arborist/host/roadmap.hpp"

namespace arborist {

template <class T>
PlanResult run_fmt(Roadmap<T>& rm, const PlannerOptions& opt);

// Shared by the FMT* family: follows parents from the goal and fills path, waypoints and
// path_cost (summed start to goal in T).
template <class T>
void extract_path(const Roadmap<T>& rm, const std::vector<int32_t>& parent, uint32_t goal, PlanResult& out);

// Given out.path, fills waypoints and path_cost (summed start to goal in T).
template <class T>
void fill_path_geometry(const Roadmap<T>& rm, PlanResult& out);

// Copies the roadmap's counters into the result.
template <class T>
void collect_roadmap_counters(const Roadmap<T>& rm, PlanResult& out);

}  // namespace arborist
