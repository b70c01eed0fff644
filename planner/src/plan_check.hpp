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
// when the plan depends on few components. When they are many, case splitting
// decides the group instead (case_split.hpp), exact too (docs/native-planner.md).
#pragma once
#include <vector>

#include "belief_input.hpp"
#include "limits.hpp"

namespace pa {

struct CheckResult {
    bool decided = true;  // false: the deadline passed before every check was decided
    std::vector<std::vector<Word>> counterexamples;
};

// Product beliefs: groups of checks whose components have more than `enumerate`
// combinations are decided by case splitting, the others by trying each.
CheckResult check_plan(const Task& task, const BeliefInput& belief, const std::vector<int>& plan,
                       size_t max_counterexamples, const Deadline& deadline, long double enumerate);

// The first failing check of the plan from s0 (its step, or plan.size() for the
// goal), or -1; checks after last_step are not made. a, b: W words of scratch.
long first_failure(const Task& task, const std::vector<int>& plan, const Word* s0, std::vector<Word>& a,
                   std::vector<Word>& b, size_t last_step = static_cast<size_t>(-1));

// The default of check_plan's `enumerate` (case_split.hpp: the other way).
constexpr long double CHECK_BUDGET = 4e6;

}  // namespace pa
