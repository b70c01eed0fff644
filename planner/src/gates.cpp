#include "gates.hpp"

namespace pa {

Gates::Gates(const Task& t) {
    for (const Action& a : t.actions) {
        if (a.pre.formula) root(*a.pre.formula);
        for (const Effect& e : a.effects)
            if (e.cond) root(*e.cond);
    }
    if (t.goal.formula) root(*t.goal.formula);
}

int Gates::root(const Formula& f) {
    auto it = first_.find(&f);
    if (it != first_.end()) return it->second + f.root();
    int base = static_cast<int>(gates.size());
    first_.emplace(&f, base);
    for (int i = 0; i < static_cast<int>(f.nodes.size()); ++i) {
        Gate g{&f, i, {}};
        for (int k : f.nodes[i].kids) g.kids.push_back(base + k);
        gates.push_back(std::move(g));
    }
    return base + f.root();
}

}  // namespace pa
