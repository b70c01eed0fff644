#include "hmax.hpp"

#include <algorithm>
#include <queue>

namespace pa {

HMax::HMax(const Task& t) : task_(t) {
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
    op_acc_.assign(ops_.size(), 0);
    remaining_.assign(ops_.size(), 0);
}

void HMax::explore(const Word* s) {
    int n = task_.nfluents;
    using Entry = std::pair<double, int>;
    std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> q;
    for (int f = 0; f < n; ++f) {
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
                q.push({c, f});
            }
    };
    for (int o : no_pre_) fire(o);
    while (!q.empty()) {
        auto [c, f] = q.top();
        q.pop();
        if (c > cost_[f]) continue;
        for (int o : pre_of_[f]) {
            op_acc_[o] = std::max(op_acc_[o], c);
            if (--remaining_[o] == 0) fire(o);
        }
    }
}

double HMax::hmax(const Word* s) {
    explore(s);
    double best = INF;
    for (const auto& term : goal_terms_) {
        double v = 0;
        for (int f : term) v = std::max(v, cost_[f]);
        best = std::min(best, v);
    }
    return best;
}

}  // namespace pa
