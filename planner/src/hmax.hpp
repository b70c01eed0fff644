// h_max (Bonet & Geffner 2001) of one state: the delete relaxation with
// negative conditions relaxed away, admissible. A relaxed operator is one
// (action, precondition term, conditional effect) triple; a formula condition
// is one fact, its root's gate (gates.hpp), which zero-cost operators reach:
// an and-node's from all its positive literals and kids, an or-node's from any
// one (at once if it has a negative literal, which the relaxation makes true).
#pragma once
#include <limits>
#include <vector>

#include "task.hpp"

namespace pa {

constexpr double INF = std::numeric_limits<double>::infinity();

class HMax {
public:
    explicit HMax(const Task& t);
    double hmax(const Word* s);

private:
    struct Op {
        std::vector<int> pre, add;
        double cost;
        int action;  // -1: a gate's
    };
    void add_op(Op op);
    void explore(const Word* s);
    const Task& task_;
    int nfacts_;  // fluents, then one per gate
    std::vector<Op> ops_;
    std::vector<std::vector<int>> pre_of_;  // fluent -> ops needing it
    std::vector<int> no_pre_;                 // ops with an empty precondition
    std::vector<std::vector<int>> goal_terms_;
    // scratch
    std::vector<double> cost_, op_acc_;
    std::vector<int> remaining_;
};

}  // namespace pa
