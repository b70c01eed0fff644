// The delete relaxation of the conformant task over a set of states, taken
// together: fluent p in state s is its own fact p@s; an action is reachable
// when its precondition is reachable in every state (as it must hold in every
// state of the belief), and its conditional effect e then adds e's adds in
// state s once e's condition is reachable in s. FF's relaxed plan (Hoffmann &
// Nebel 2001) on h_add supporters in this relaxation counts an effect used for
// many states once, which is what makes shared actions cheap; its helpful
// actions are those applicable in the belief that start it. A fluent that some
// condition needs false gets a fact of its own, "not p", reached by deleting p
// (so, e.g., a repair that must make a fault false is seen as needed). A formula
// condition is the fact of its root's gate (gates.hpp), per state: an and-node
// is reached at the sum of its inputs' costs, an or-node at its cheapest input's,
// which the relaxed plan then follows.
#pragma once
#include <vector>

#include "gates.hpp"
#include "hmax.hpp"
#include "states.hpp"

namespace pa {

struct JointValue {
    double h = INF;    // cost of the distinct effects of the relaxed plan
    double tie = INF;  // relaxed plan size counting each state's use
    std::vector<int> helpful;
};

class JointRelaxation {
public:
    explicit JointRelaxation(const Task& t);
    JointValue ff(const StateStore& store, const int* ids, int k);

private:
    struct Op {  // one action with one precondition term
        int action;
        std::vector<int> pre;
        std::vector<int> units;
    };
    struct Unit {  // one conditional effect of an op, with adds
        int op;
        std::vector<int> cond, add;
    };
    const Task& task_;
    int nfacts_;                    // fluents, the negations that conditions use, then one per gate
    int gate0_;                     // the first gate's fact
    std::vector<int> neg_fact_;     // fluent -> its "not" fact, or -1
    std::vector<int> neg_fluents_;  // the fluents that have one
    Gates gates_;
    std::vector<std::vector<int>> gate_in_;  // gate -> its inputs (facts)
    std::vector<Op> ops_;
    std::vector<Unit> units_;
    std::vector<std::vector<int>> op_pre_of_, unit_cond_of_, gate_of_;  // fact -> ops / units / gates
    std::vector<std::vector<int>> goal_terms_;
    // scratch, sized per call: index = fact * k + state, unit * k + state, gate * k + state
    std::vector<double> fact_cost_, op_acc_, unit_acc_, gate_acc_;
    std::vector<int> fact_sup_, op_left_, unit_left_, gate_left_;
    std::vector<size_t> gate_sup_;  // an or-gate's input that reached it
    std::vector<char> fact_mark_, unit_used_, inst_mark_;
};

}  // namespace pa
