// Heuristic values of beliefs. Optimal mode: max over states of h_max
// (admissible, as a conformant plan is a plan from each state), per-state
// values cached by state id for the worker's lifetime (MCTS beliefs share most
// of their states). Satisficing mode: FF on the joint relaxation of the
// belief's states (joint_relaxed.hpp), with its helpful actions.
#pragma once
#include <vector>

#include "joint_relaxed.hpp"
#include "hmax.hpp"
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
    BeliefValue optimal(const int* ids, int n);
    // helpful (if given): sorted actions applicable in the belief that start the relaxed plan
    BeliefValue satisficing(const int* ids, int n, std::vector<int>* helpful);
    size_t bytes() const { return hmax_.capacity() * sizeof(double) + goal_.capacity(); }

private:
    void grow();
    const Task& task_;
    StateStore& store_;
    HMax relax_;
    JointRelaxation joint_;
    std::vector<signed char> goal_;  // -1 unknown
    std::vector<double> hmax_;       // NaN unknown
    std::vector<int> order_;
};

}  // namespace pa
