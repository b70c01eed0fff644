#include "hmax.hpp"

#include <algorithm>
#include <queue>

#include "gates.hpp"

namespace pa {

void HMax::add_op(Op op) {
    std::sort(op.pre.begin(), op.pre.end());
    op.pre.erase(std::unique(op.pre.begin(), op.pre.end()), op.pre.end());
    int id = static_cast<int>(ops_.size());
    for (int f : op.pre) pre_of_[f].push_back(id);
    if (op.pre.empty()) no_pre_.push_back(id);
    ops_.push_back(std::move(op));
}

HMax::HMax(const Task& t) : task_(t) {
    int n = t.nfluents;
    Gates gates(t);
    nfacts_ = n + static_cast<int>(gates.gates.size());
    pre_of_.resize(nfacts_);
    for (int g = 0; g < static_cast<int>(gates.gates.size()); ++g) {
        const Gate& gate = gates.gates[g];
        const Formula::Node& node = gate.of();
        std::vector<int> in(node.pos);
        for (int k : gate.kids) in.push_back(n + k);
        if (node.conj) {
            add_op({in, {n + g}, 0.0, -1});
        } else if (!node.neg.empty()) {
            add_op({{}, {n + g}, 0.0, -1});
        } else {
            for (int f : in) add_op({{f}, {n + g}, 0.0, -1});
        }
    }
    // the positive facts of a condition: a DNF's terms, or a formula's root gate
    auto terms = [&](const Condition& c) {
        std::vector<std::vector<int>> out;
        if (c.formula) out.push_back({n + gates.root(*c.formula)});
        for (const Term& term : c.dnf) out.push_back(bits_of(term.pos));
        return out;
    };
    for (int a = 0; a < static_cast<int>(t.actions.size()); ++a) {
        const Action& act = t.actions[a];
        for (const std::vector<int>& term : terms(act.pre)) {
            for (const Effect& e : act.effects) {
                bool any_add = false;
                for (int i = 0; i < t.W; ++i) any_add |= e.add[i] != 0;
                if (!any_add) continue;
                Op op{term, bits_of(e.add), act.cost, a};
                for (int f : bits_of(e.cpos)) op.pre.push_back(f);
                if (e.cond) op.pre.push_back(n + gates.root(*e.cond));
                add_op(std::move(op));
            }
        }
    }
    goal_terms_ = terms(t.goal);
    cost_.assign(nfacts_, INF);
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
    std::fill(cost_.begin() + n, cost_.end(), INF);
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
