#include "evaluator.hpp"

#include <algorithm>
#include <cmath>

namespace pa {

Evaluator::Evaluator(const Task& t, StateStore& store) : task_(t), store_(store), relax_(t), joint_(t) {}

void Evaluator::grow() {
    size_t n = store_.size();
    if (goal_.size() < n) {
        goal_.resize(n, -1);
        hmax_.resize(n, NAN);
    }
}

bool Evaluator::goal(int id) {
    grow();
    if (goal_[id] < 0) goal_[id] = holds(task_.goal, store_.get(id), task_.W) ? 1 : 0;
    return goal_[id];
}

double Evaluator::hmax(int id) {
    grow();
    if (std::isnan(hmax_[id])) hmax_[id] = relax_.hmax(store_.get(id));
    return hmax_[id];
}

BeliefValue Evaluator::optimal(const int* ids, int n) {
    BeliefValue v;
    for (int i = 0; i < n; ++i) {
        double h = hmax(ids[i]);
        if (h > v.h) v.h = h;
        if (h == INF) break;
    }
    return v;
}

BeliefValue Evaluator::satisficing(const int* ids, int n, std::vector<int>* helpful) {
    // by content, not id: ids depend on the worker's history, and the relaxed
    // plan's tie-breaking on the order, so this keeps answers deterministic
    order_.assign(ids, ids + n);
    int W = task_.W;
    std::sort(order_.begin(), order_.end(), [&](int a, int b) {
        return std::lexicographical_compare(store_.get(a), store_.get(a) + W, store_.get(b), store_.get(b) + W);
    });
    JointValue j = joint_.ff(store_, order_.data(), n);
    if (helpful) *helpful = std::move(j.helpful);
    return {j.h, j.tie};
}

}  // namespace pa
