// Per-state heuristic values, cached by state id for the worker's lifetime
// (MCTS beliefs share most of their states), and belief-level aggregates:
// optimal mode uses max over states of h_max (admissible, as a conformant plan
// is a plan from each state); satisficing mode the cost of the union of the
// states' FF relaxed plans, tie-broken by their sum, with the union of their
// helpful actions.
#pragma once
#include <vector>

#include "relaxed.hpp"
#include "states.hpp"

namespace pa {

struct BeliefValue {
    double h = 0;    // primary key (INF = dead end)
    double tie = 0;  // secondary key
};

class Evaluator {
public:
    Evaluator(const Task& t, StateStore& store);
    bool goal(int id);
    double hmax(int id);
    const RelaxedPlan& ff(int id);
    BeliefValue optimal(const int* ids, int n);
    BeliefValue satisficing(const int* ids, int n);
    // Sorted union of the helpful actions of the states.
    std::vector<int> helpful(const int* ids, int n);
    size_t bytes() const { return bytes_; }
    void clear();

private:
    void grow();
    void next_generation();
    const Task& task_;
    StateStore& store_;
    Relaxation relax_;
    std::vector<signed char> goal_;  // -1 unknown
    std::vector<double> hmax_;       // NaN unknown
    std::vector<int> ff_index_;      // -1 unknown
    std::vector<RelaxedPlan> plans_;
    std::vector<int> op_mark_;  // generation marks for unions
    std::vector<int> action_mark_;
    int gen_ = 0;
    size_t bytes_ = 0;
};

}  // namespace pa
