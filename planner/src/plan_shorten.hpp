// Shortening a satisficing plan for a set of states: cut loops (a belief the
// plan reaches twice), then greedy action elimination (Nakhost & Mueller 2010):
// drop a step whenever the rest is still a conformant plan for the states.
// Conditional effects make many steps do nothing in every state; this removes
// them. The result is checked again on the whole belief by the caller. Past the
// deadline the plan is returned as far as it is shortened (still a plan).
#pragma once
#include <vector>

#include "limits.hpp"
#include "states.hpp"

namespace pa {

std::vector<int> shorten_plan(const Task& task, const StateStore& store, const std::vector<int>& states,
                              std::vector<int> plan, const Deadline& deadline);

}  // namespace pa
