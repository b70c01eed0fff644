#include "relaxed.hpp"

#include <algorithm>
#include <queue>

namespace pa {

Relaxation::Relaxation(const Task& t) : task_(t) {
    int n = t.nfluents;
    pre_of_.resize(n);
    for (int a = 0; a < static_cast<int>(t.actions.size()); ++a) {
        const Action& act = t.actions[a];
        for (const Term& term : act.pre) {
            for (const Effect& e : act.effects) {
                std::vector<Word> pre(t.W);
                bool any_add = false;
                for (int i = 0; i < t.W; ++i) {
                    pre[i] = term.pos[i] | e.cpos[i];
                    any_add |= e.add[i] != 0;
                }
                if (!any_add) continue;
                Op op{bits_of(pre), bits_of(e.add), act.cost, a};
                int id = static_cast<int>(ops_.size());
                for (int f : op.pre) pre_of_[f].push_back(id);
                if (op.pre.empty()) no_pre_.push_back(id);
                ops_.push_back(std::move(op));
            }
        }
    }
    for (const Term& g : t.goal) goal_terms_.push_back(bits_of(g.pos));
    cost_.assign(n, INF);
    supporter_.assign(n, -1);
    marked_fluent_.assign(n, 0);
    op_acc_.assign(ops_.size(), 0);
    remaining_.assign(ops_.size(), 0);
    marked_op_.assign(ops_.size(), 0);
}

void Relaxation::explore(const Word* s, bool additive) {
    int n = task_.nfluents;
    using Entry = std::pair<double, int>;
    std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> q;
    for (int f = 0; f < n; ++f) {
        supporter_[f] = -1;
        if (test_bit(s, f)) {
            cost_[f] = 0;
            q.push({0.0, f});
        } else {
            cost_[f] = INF;
        }
    }
    for (size_t o = 0; o < ops_.size(); ++o) {
        remaining_[o] = static_cast<int>(ops_[o].pre.size());
        op_acc_[o] = 0;
    }
    auto fire = [&](int o) {
        const Op& op = ops_[o];
        double c = op_acc_[o] + op.cost;
        for (int f : op.add)
            if (c < cost_[f]) {
                cost_[f] = c;
                supporter_[f] = o;
                q.push({c, f});
            }
    };
    for (int o : no_pre_) fire(o);
    while (!q.empty()) {
        auto [c, f] = q.top();
        q.pop();
        if (c > cost_[f]) continue;
        for (int o : pre_of_[f]) {
            op_acc_[o] = additive ? op_acc_[o] + c : std::max(op_acc_[o], c);
            if (--remaining_[o] == 0) fire(o);
        }
    }
}

double Relaxation::hmax(const Word* s) {
    explore(s, false);
    double best = INF;
    for (const auto& term : goal_terms_) {
        double v = 0;
        for (int f : term) v = std::max(v, cost_[f]);
        best = std::min(best, v);
    }
    return best;
}

RelaxedPlan Relaxation::ff(const Word* s) {
    explore(s, true);
    RelaxedPlan rp;
    int best = -1;
    double best_v = INF;
    for (size_t i = 0; i < goal_terms_.size(); ++i) {
        double v = 0;
        for (int f : goal_terms_[i]) v += cost_[f];
        if (v < best_v) {
            best_v = v;
            best = static_cast<int>(i);
        }
    }
    if (best < 0) return rp;  // dead end
    std::vector<int> stack(goal_terms_[best].begin(), goal_terms_[best].end());
    std::vector<int> touched;
    rp.cost = 0;
    while (!stack.empty()) {
        int f = stack.back();
        stack.pop_back();
        if (marked_fluent_[f]) continue;
        marked_fluent_[f] = 1;
        touched.push_back(f);
        int o = supporter_[f];
        if (o < 0 || marked_op_[o]) continue;  // true in s, or already planned
        marked_op_[o] = 1;
        rp.ops.push_back(o);
        rp.cost += ops_[o].cost;
        bool starts_here = true;
        for (int p : ops_[o].pre) {
            starts_here = starts_here && test_bit(s, p);
            stack.push_back(p);
        }
        if (starts_here) rp.helpful.push_back(ops_[o].action);
    }
    for (int f : touched) marked_fluent_[f] = 0;
    for (int o : rp.ops) marked_op_[o] = 0;
    std::sort(rp.ops.begin(), rp.ops.end());
    std::sort(rp.helpful.begin(), rp.helpful.end());
    rp.helpful.erase(std::unique(rp.helpful.begin(), rp.helpful.end()), rp.helpful.end());
    return rp;
}

}  // namespace pa
