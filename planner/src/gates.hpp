// A task's formula conditions as gates of a delete relaxation: each node of a
// formula becomes an auxiliary fact, reached once all (and-node) or any one
// (or-node) of its inputs — its literals and kids — is. Costed as a fact, a
// gate's value is then the max (h_max) or sum (h_add) over an and-node's inputs
// and the min over an or-node's, which is the value its DNF would have: the
// relaxation is exact without expanding anything.
#pragma once
#include <map>
#include <vector>

#include "task.hpp"

namespace pa {

struct Gate {
    const Formula* formula;
    int node;               // its node in formula: conj and the literals are there
    std::vector<int> kids;  // gate ids
    const Formula::Node& of() const { return formula->nodes[node]; }
};

class Gates {
public:
    // The gate of f's root; f's nodes become gates the first time f is seen.
    int root(const Formula& f);
    // Every formula of the task (preconditions, effect conditions, goal) made gates,
    // in the task's order, so gate ids do not depend on who asks first.
    explicit Gates(const Task& t);
    std::vector<Gate> gates;

private:
    std::map<const Formula*, int> first_;  // formula -> gate id of its node 0
};

}  // namespace pa
