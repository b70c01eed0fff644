// Is a plan conformant for the whole belief? If not, return states where it
// fails (counterexamples for the next round of sample-based planning).
//
// Explicit beliefs: simulate every state. Product beliefs too large to list:
// every check (a precondition at step t, the goal at the end) is a function of
// few initial fluents. Time-indexed relevance through the plan's conditional
// effects finds them: after a, fluent p = (p and not D) or A, with A/D the
// conditions of a's effects adding/deleting p (adds win), so p depends on the
// initial fluents its A and D conditions, and p itself, depend on (an
// unconditional add makes p constant; an unconditional delete drops p's own
// past). A check then only needs every combination of the components that
// hold those fluents, the others held at their first choice: exact, and small
// when the plan depends on few components (docs/native-planner.md).
#pragma once
#include <vector>

#include "belief_input.hpp"
#include "limits.hpp"

namespace pa {

struct CheckResult {
    bool decided = true;              // false: some check needs too many combinations
    std::vector<std::vector<Word>> counterexamples;
};

CheckResult check_plan(const Task& task, const BeliefInput& belief, const std::vector<int>& plan,
                       size_t max_counterexamples, const Deadline& deadline);

// The largest product the checker enumerates for one group of checks.
constexpr long double CHECK_BUDGET = 4e6;
// Products up to this size are listed and simulated state by state.
constexpr long double LIST_LIMIT = 2e5;

}  // namespace pa
