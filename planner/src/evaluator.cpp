#include "evaluator.hpp"

#include <algorithm>
#include <cmath>

namespace pa {

Evaluator::Evaluator(const Task& t, StateStore& store) : task_(t), store_(store), relax_(t) {
    op_mark_.assign(relax_.num_ops(), 0);
    action_mark_.assign(t.actions.size(), 0);
}

void Evaluator::clear() {
    goal_.clear();
    hmax_.clear();
    ff_index_.clear();
    plans_.clear();
    bytes_ = 0;
}

void Evaluator::next_generation() {
    if (++gen_ > 0) return;
    std::fill(op_mark_.begin(), op_mark_.end(), 0);
    std::fill(action_mark_.begin(), action_mark_.end(), 0);
    gen_ = 1;
}

void Evaluator::grow() {
    size_t n = store_.size();
    if (goal_.size() < n) {
        goal_.resize(n, -1);
        hmax_.resize(n, NAN);
        ff_index_.resize(n, -1);
    }
}

bool Evaluator::goal(int id) {
    grow();
    if (goal_[id] < 0) goal_[id] = dnf_holds(task_.goal, store_.get(id), task_.W) ? 1 : 0;
    return goal_[id];
}

double Evaluator::hmax(int id) {
    grow();
    if (std::isnan(hmax_[id])) hmax_[id] = relax_.hmax(store_.get(id));
    return hmax_[id];
}

const RelaxedPlan& Evaluator::ff(int id) {
    grow();
    if (ff_index_[id] < 0) {
        ff_index_[id] = static_cast<int>(plans_.size());
        plans_.push_back(relax_.ff(store_.get(id)));
        const RelaxedPlan& rp = plans_.back();
        bytes_ += sizeof(RelaxedPlan) + (rp.ops.size() + rp.helpful.size()) * sizeof(int);
    }
    return plans_[ff_index_[id]];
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

BeliefValue Evaluator::satisficing(const int* ids, int n) {
    BeliefValue v;
    next_generation();
    for (int i = 0; i < n; ++i) {
        const RelaxedPlan& rp = ff(ids[i]);
        if (rp.cost == INF) return {INF, INF};
        v.tie += rp.cost;
        for (int o : rp.ops)
            if (op_mark_[o] != gen_) {
                op_mark_[o] = gen_;
                v.h += relax_.op_cost(o);
            }
    }
    return v;
}

std::vector<int> Evaluator::helpful(const int* ids, int n) {
    std::vector<int> out;
    next_generation();
    for (int i = 0; i < n; ++i)
        for (int a : ff(ids[i]).helpful)
            if (action_mark_[a] != gen_) {
                action_mark_[a] = gen_;
                out.push_back(a);
            }
    std::sort(out.begin(), out.end());
    return out;
}

}  // namespace pa
