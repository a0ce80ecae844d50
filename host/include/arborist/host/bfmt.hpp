#pragma once
// Bidirectional FMT* (Starek et al. 2015). See docs/planners.md.
//
// Our reading, the "swap" variant:
//  - Two FMT* trees on the one roadmap: F grows from the start (node 0), B from the goal
//    (node rm.goal_id()). Each node has its own set (unvisited / open / closed), cost-to-come
//    and parent per tree; each tree has its own OpenHeap ordered by (g, id). The edge cost is
//    the symmetric metric, so B's g(x) is the cost of x .. goal.
//  - The trees alternate every iteration, F first. One iteration is one FMT* expansion of the
//    current tree exactly as run_fmt does it: z = that tree's open top; each neighbour x of z
//    unvisited in that tree connects to its best open neighbour y of the same tree (lowest
//    g(y) + c(y, x), ties to the lower id), one lazy collision check of that edge only; the
//    nodes connected while expanding z enter the open set after the whole expansion, z closes.
//    F checks y -> x and B checks x -> y, i.e. every edge in the direction the path runs.
//  - A meeting is a node reached (open or closed) in both trees; it is recorded when a node
//    enters a tree's open set while the other tree has reached it. The best meeting m has the
//    lowest gF(m) + gB(m) (in T), ties to the lower id.
//  - Stop, checked before each expansion:
//      * either open set is empty: success iff a meeting exists;
//      * a meeting exists and minOpen(F) + minOpen(B) >= gF(m) + gB(m). This is the stop rule
//        of bidirectional Dijkstra (Pohl 1971), where exact costs-to-come make it exact; FMT*'s
//        costs-to-come are those of its lazily built trees, so here it is the same rule
//        without that guarantee (FMT*'s own goal test is not exact either).
//  - Path: start .. m along F's parents, then m .. goal along B's parents; path_cost is the sum
//    of rm.dist over the path's edges start to goal in T (as extract_path does).
//  - Counters: expansions of both trees, rounds = expansions, max/avg_trees_active = 2, and the
//    roadmap's query and collision-check counts.
//  - For drawing: owner 0 for a node in F (whether or not B also reached it) with its F parent,
//    owner 1 for a node reached only by B with its B parent, -1 unvisited.
// Deterministic: no randomness, every choice is ordered by (cost, id).
#include "arborist/host/plan_types.hpp"
#include "arborist/host/roadmap.hpp"

namespace arborist {

template <class T>
PlanResult run_bfmt(Roadmap<T>& rm, const PlannerOptions& opt);

}  // namespace arborist
