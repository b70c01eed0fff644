// A query's belief: explicit states, or a product of independent components
// (the initial belief's constraint components, as InitialBelief computes them):
// every state is base with one assignment chosen from each component.
#pragma once
#include <vector>

#include "task.hpp"

namespace pa {

struct Component {
    std::vector<Word> mask;     // the fluents it decides
    std::vector<Word> choices;  // size() / W assignments, each W words, inside mask
    int count(int W) const { return static_cast<int>(choices.size() / W); }
};

struct BeliefInput {
    bool product = false;
    std::vector<Word> states;  // explicit: size() / W states
    std::vector<Word> base;    // product
    std::vector<Component> comps;
    long double size(int W) const;  // number of states (product: may be astronomically large)
    // State of a product belief for one choice per component.
    void compose(const std::vector<int>& choice, Word* out, int W) const;
};

}  // namespace pa
