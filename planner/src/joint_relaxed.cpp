#include "joint_relaxed.hpp"

#include <algorithm>
#include <queue>

namespace pa {

JointRelaxation::JointRelaxation(const Task& t) : task_(t) {
    const int n = t.nfluents;
    neg_fact_.assign(n, -1);
    nfacts_ = n;
    auto need_negations = [&](const std::vector<Word>& neg) {
        for (int f : bits_of(neg))
            if (neg_fact_[f] < 0) {
                neg_fact_[f] = nfacts_++;
                neg_fluents_.push_back(f);
            }
    };
    for (const Action& act : t.actions) {
        for (const Term& term : act.pre) need_negations(term.neg);
        for (const Effect& e : act.effects) need_negations(e.cneg);
    }
    for (const Term& g : t.goal) need_negations(g.neg);
    auto facts = [&](const std::vector<Word>& pos, const std::vector<Word>& neg) {
        std::vector<int> out = bits_of(pos);
        for (int f : bits_of(neg)) out.push_back(neg_fact_[f]);
        return out;
    };
    op_pre_of_.resize(nfacts_);
    unit_cond_of_.resize(nfacts_);
    for (int a = 0; a < static_cast<int>(t.actions.size()); ++a) {
        const Action& act = t.actions[a];
        for (const Term& term : act.pre) {
            int o = static_cast<int>(ops_.size());
            ops_.push_back({a, facts(term.pos, term.neg), {}});
            for (int f : ops_[o].pre) op_pre_of_[f].push_back(o);
            for (const Effect& e : act.effects) {
                std::vector<int> add = bits_of(e.add);
                for (int f : bits_of(e.del))
                    if (neg_fact_[f] >= 0 && !test_bit(e.add.data(), f)) add.push_back(neg_fact_[f]);
                if (add.empty()) continue;
                int u = static_cast<int>(units_.size());
                units_.push_back({o, facts(e.cpos, e.cneg), std::move(add)});
                for (int f : units_[u].cond) unit_cond_of_[f].push_back(u);
                ops_[o].units.push_back(u);
            }
        }
    }
    for (const Term& g : t.goal) goal_terms_.push_back(facts(g.pos, g.neg));
}

JointValue JointRelaxation::ff(const StateStore& store, const int* ids, int k) {
    const int n = task_.nfluents;
    const size_t nf = static_cast<size_t>(nfacts_) * k, nu = units_.size() * k;
    fact_cost_.assign(nf, INF);
    fact_sup_.assign(nf, -1);
    op_acc_.assign(ops_.size(), 0);
    op_left_.resize(ops_.size());
    unit_acc_.assign(nu, 0);
    unit_left_.resize(nu);
    using Entry = std::pair<double, size_t>;
    std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> q;
    for (int s = 0; s < k; ++s) {
        const Word* st = store.get(ids[s]);
        auto initially = [&](int fact) {
            fact_cost_[static_cast<size_t>(fact) * k + s] = 0;
            q.push({0.0, static_cast<size_t>(fact) * k + s});
        };
        for (int f = 0; f < n; ++f)
            if (test_bit(st, f)) initially(f);
        for (int f : neg_fluents_)
            if (!test_bit(st, f)) initially(neg_fact_[f]);
    }
    auto fire_unit = [&](size_t inst) {  // inst = unit * k + state
        const Unit& u = units_[inst / k];
        int s = static_cast<int>(inst % k);
        double c = op_acc_[u.op] + unit_acc_[inst] + task_.actions[ops_[u.op].action].cost;
        for (int f : u.add) {
            size_t fi = static_cast<size_t>(f) * k + s;
            if (c < fact_cost_[fi]) {
                fact_cost_[fi] = c;
                fact_sup_[fi] = static_cast<int>(inst);
                q.push({c, fi});
            }
        }
    };
    auto reach_op = [&](int o) {
        for (int u : ops_[o].units)
            for (int s = 0; s < k; ++s) {
                size_t inst = static_cast<size_t>(u) * k + s;
                if (--unit_left_[inst] == 0) fire_unit(inst);
            }
    };
    for (size_t u = 0; u < units_.size(); ++u)
        for (int s = 0; s < k; ++s) unit_left_[u * k + s] = static_cast<int>(units_[u].cond.size()) + 1;
    for (size_t o = 0; o < ops_.size(); ++o) {
        op_left_[o] = static_cast<int>(ops_[o].pre.size()) * k;
        if (op_left_[o] == 0) reach_op(static_cast<int>(o));
    }
    while (!q.empty()) {
        auto [c, fi] = q.top();
        q.pop();
        if (c > fact_cost_[fi]) continue;
        int f = static_cast<int>(fi / k), s = static_cast<int>(fi % k);
        for (int o : op_pre_of_[f]) {
            op_acc_[o] += c;
            if (--op_left_[o] == 0) reach_op(o);
        }
        for (int u : unit_cond_of_[f]) {
            size_t inst = static_cast<size_t>(u) * k + s;
            unit_acc_[inst] += c;
            if (--unit_left_[inst] == 0) fire_unit(inst);
        }
    }
    // relaxed plan: goals of every state, backwards through supporters
    JointValue v;
    std::vector<size_t> stack;
    for (int s = 0; s < k; ++s) {
        double best = INF;
        const std::vector<int>* term = nullptr;
        for (const auto& t : goal_terms_) {
            double sum = 0;
            for (int f : t) sum += fact_cost_[static_cast<size_t>(f) * k + s];
            if (sum < best) {
                best = sum;
                term = &t;
            }
        }
        if (!term) return v;  // a dead end
        for (int f : *term) stack.push_back(static_cast<size_t>(f) * k + s);
    }
    fact_mark_.assign(nf, 0);
    unit_used_.assign(units_.size(), 0);
    inst_mark_.assign(nu, 0);
    v.h = v.tie = 0;
    std::vector<int> helpful;
    while (!stack.empty()) {
        size_t fi = stack.back();
        stack.pop_back();
        if (fact_mark_[fi]) continue;
        fact_mark_[fi] = 1;
        int inst = fact_sup_[fi];
        if (inst < 0 || inst_mark_[inst]) continue;
        inst_mark_[inst] = 1;
        const Unit& u = units_[inst / k];
        const Op& op = ops_[u.op];
        int s = inst % k;
        double cost = task_.actions[op.action].cost;
        v.tie += cost;
        if (!unit_used_[inst / k]) {
            unit_used_[inst / k] = 1;
            v.h += cost;
        }
        bool starts_here = true;
        for (int p : op.pre)
            for (int s2 = 0; s2 < k; ++s2) {
                size_t pi = static_cast<size_t>(p) * k + s2;
                starts_here = starts_here && fact_sup_[pi] < 0 && fact_cost_[pi] == 0;
                stack.push_back(pi);
            }
        for (int c : u.cond) {
            size_t ci = static_cast<size_t>(c) * k + s;
            starts_here = starts_here && fact_sup_[ci] < 0 && fact_cost_[ci] == 0;
            stack.push_back(ci);
        }
        if (starts_here) helpful.push_back(op.action);
    }
    std::sort(helpful.begin(), helpful.end());
    helpful.erase(std::unique(helpful.begin(), helpful.end()), helpful.end());
    v.helpful = std::move(helpful);
    return v;
}

}  // namespace pa
