// Delete relaxation of the task, one state at a time (negative conditions
// relaxed away): h_max (Bonet & Geffner 2001, admissible) and the FF relaxed
// plan (Hoffmann & Nebel 2001) on h_add best supporters, with helpful actions.
// A relaxed operator is one (action, precondition term, conditional effect)
// triple, so the same action may contribute several effects to a relaxed plan.
#pragma once
#include <limits>
#include <vector>

#include "task.hpp"

namespace pa {

constexpr double INF = std::numeric_limits<double>::infinity();

struct RelaxedPlan {
    double cost = INF;             // sum of costs of its operators
    std::vector<int> ops;          // sorted relaxed operator ids
    std::vector<int> helpful;      // sorted ids of actions applicable in s that start it
};

class Relaxation {
public:
    explicit Relaxation(const Task& t);
    double hmax(const Word* s);
    RelaxedPlan ff(const Word* s);
    int num_ops() const { return static_cast<int>(ops_.size()); }
    double op_cost(int op) const { return ops_[op].cost; }

private:
    struct Op {
        std::vector<int> pre, add;
        double cost;
        int action;
    };
    // Generalised Dijkstra: combine = max (h_max) or sum (h_add).
    void explore(const Word* s, bool additive);
    const Task& task_;
    std::vector<Op> ops_;
    std::vector<std::vector<int>> pre_of_;  // fluent -> ops needing it
    std::vector<int> no_pre_;                 // ops with an empty precondition
    std::vector<std::vector<int>> goal_terms_;
    // scratch
    std::vector<double> cost_, op_acc_;
    std::vector<int> supporter_, remaining_;
    std::vector<char> marked_op_, marked_fluent_;
};

}  // namespace pa
