// An exact check of a plan on a product belief without listing it: three-valued
// simulation (each fluent true, false or unknown) from a partial choice of the
// components, splitting on a component only where a check comes out unknown.
//
// A fluent is unknown when the open components can give it either value; an
// effect whose condition is unknown may fire, so what it adds or deletes becomes
// unknown unless it is decided otherwise. This over-approximates the states
// reachable from the partial choice, so a check that holds (or fails) here holds
// (or fails) for every completion of the choice. An unknown check is split on one
// of the open components its unknown fluents come from (dependencies are tracked
// through the conditions that made them unknown), depth first. Components a
// plan's effects decide (an unconditional add or delete, a condition already
// known) are never split, which is what relevance by the plan's effects alone
// (plan_check.cpp) cannot see: there the work grows with the product of every
// component a check might read; here with those it does read on the way.
#pragma once
#include <vector>

#include "belief_input.hpp"
#include "limits.hpp"

namespace pa {

enum class SplitVerdict { Holds, Fails, Undecided };  // Undecided: the deadline passed

// Do the plan's checks up to step last_step (its precondition there, and the goal
// if last_step >= plan.size()) hold on every combination of the components in
// `open`, the others at their first choice? On Fails, up to `want` states of the
// belief where one of them fails are appended to counterexamples, one per failing
// branch of the split (so each differs from the others in a component it reads).
SplitVerdict split_check(const Task& task, const BeliefInput& belief, const std::vector<int>& plan,
                         const std::vector<int>& open, size_t last_step, const Deadline& deadline, size_t want,
                         std::vector<std::vector<Word>>& counterexamples);

}  // namespace pa
