// Forward search in the space of explicit beliefs (sorted state-id vectors):
// an action is applicable when its precondition holds in every state, the
// successor is the set of the states' successors, the goal must hold in every
// state. Identical beliefs are detected and merged.
//   optimal:     A* on max-over-states h_max, reopening on cheaper paths.
//   satisficing: greedy best-first on the union of FF relaxed plans, with a
//                second open list for helpful actions, boosted on progress
//                (as in Fast Downward's eager search with preferred operators).
#pragma once
#include <vector>

#include "evaluator.hpp"
#include "limits.hpp"

namespace pa {

Outcome belief_search(const Task& task, StateStore& store, Evaluator& eval, const std::vector<int>& start,
                      Mode mode, const Limits& limits, const Deadline& deadline, size_t base_bytes);

}  // namespace pa
