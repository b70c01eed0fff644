#include "joint_relaxed.hpp"

#include <algorithm>
#include <queue>

namespace pa {

JointRelaxation::JointRelaxation(const Task& t) : task_(t), gates_(t) {
    const int n = t.nfluents;
    neg_fact_.assign(n, -1);
    nfacts_ = n;
    auto need_negation = [&](int f) {
        if (neg_fact_[f] < 0) {
            neg_fact_[f] = nfacts_++;
            neg_fluents_.push_back(f);
        }
    };
    auto need_negations = [&](const std::vector<Word>& neg) {
        for (int f : bits_of(neg)) need_negation(f);
    };
    for (const Action& act : t.actions) {
        for (const Term& term : act.pre.dnf) need_negations(term.neg);
        for (const Effect& e : act.effects) need_negations(e.cneg);
    }
    for (const Term& g : t.goal.dnf) need_negations(g.neg);
    for (const Gate& g : gates_.gates)
        for (int f : g.of().neg) need_negation(f);
    gate0_ = nfacts_;
    nfacts_ += static_cast<int>(gates_.gates.size());
    gate_of_.resize(nfacts_);
    for (int g = 0; g < static_cast<int>(gates_.gates.size()); ++g) {
        const Gate& gate = gates_.gates[g];
        std::vector<int> in(gate.of().pos);
        for (int f : gate.of().neg) in.push_back(neg_fact_[f]);
        for (int k : gate.kids) in.push_back(gate0_ + k);
        for (int f : in) gate_of_[f].push_back(g);
        gate_in_.push_back(std::move(in));
    }
    auto facts = [&](const std::vector<Word>& pos, const std::vector<Word>& neg) {
        std::vector<int> out = bits_of(pos);
        for (int f : bits_of(neg)) out.push_back(neg_fact_[f]);
        return out;
    };
    // the facts of a condition: a DNF's terms, or a formula's root gate
    auto terms = [&](const Condition& c) {
        std::vector<std::vector<int>> out;
        if (c.formula) out.push_back({gate0_ + gates_.root(*c.formula)});
        for (const Term& term : c.dnf) out.push_back(facts(term.pos, term.neg));
        return out;
    };
    op_pre_of_.resize(nfacts_);
    unit_cond_of_.resize(nfacts_);
    for (int a = 0; a < static_cast<int>(t.actions.size()); ++a) {
        const Action& act = t.actions[a];
        for (std::vector<int>& term : terms(act.pre)) {
            int o = static_cast<int>(ops_.size());
            ops_.push_back({a, std::move(term), {}});
            for (int f : ops_[o].pre) op_pre_of_[f].push_back(o);
            for (const Effect& e : act.effects) {
                std::vector<int> add = bits_of(e.add);
                for (int f : bits_of(e.del))
                    if (neg_fact_[f] >= 0 && !test_bit(e.add.data(), f)) add.push_back(neg_fact_[f]);
                if (add.empty()) continue;
                int u = static_cast<int>(units_.size());
                units_.push_back({o, facts(e.cpos, e.cneg), std::move(add)});
                if (e.cond) units_[u].cond.push_back(gate0_ + gates_.root(*e.cond));
                for (int f : units_[u].cond) unit_cond_of_[f].push_back(u);
                ops_[o].units.push_back(u);
            }
        }
    }
    goal_terms_ = terms(t.goal);
}

JointValue JointRelaxation::ff(const StateStore& store, const int* ids, int k) {
    const int n = task_.nfluents;
    const size_t nf = static_cast<size_t>(nfacts_) * k, nu = units_.size() * k;
    const size_t ng = gates_.gates.size() * k;
    fact_cost_.assign(nf, INF);
    fact_sup_.assign(nf, -1);
    op_acc_.assign(ops_.size(), 0);
    op_left_.resize(ops_.size());
    unit_acc_.assign(nu, 0);
    unit_left_.resize(nu);
    gate_acc_.assign(ng, 0);
    gate_left_.resize(ng);
    gate_sup_.resize(ng);
    using Entry = std::pair<double, size_t>;
    std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> q;
    auto reach = [&](size_t fi, double c) {
        if (c < fact_cost_[fi]) {
            fact_cost_[fi] = c;
            q.push({c, fi});
        }
    };
    for (int s = 0; s < k; ++s) {
        const Word* st = store.get(ids[s]);
        auto initially = [&](int fact) { reach(static_cast<size_t>(fact) * k + s, 0.0); };
        for (int f = 0; f < n; ++f)
            if (test_bit(st, f)) initially(f);
        for (int f : neg_fluents_)
            if (!test_bit(st, f)) initially(neg_fact_[f]);
    }
    for (size_t g = 0; g < gates_.gates.size(); ++g) {
        // an and-gate waits for all its inputs, an or-gate for the first
        int left = gates_.gates[g].of().conj ? static_cast<int>(gate_in_[g].size()) : 1;
        for (int s = 0; s < k; ++s) {
            gate_left_[g * k + s] = left;
            if (left == 0) reach((gate0_ + g) * k + s, 0.0);  // an and of nothing: true
        }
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
        for (int g : gate_of_[f]) {
            size_t gi = static_cast<size_t>(g) * k + s;
            if (gate_left_[gi] == 0) continue;  // an or-gate reached already
            gate_acc_[gi] += c;
            gate_sup_[gi] = fi;
            if (--gate_left_[gi] == 0) reach(static_cast<size_t>(gate0_ + g) * k + s, gate_acc_[gi]);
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
    // true in its state before any action: a gate's formula node holds there
    auto initial = [&](size_t fi) {
        int f = static_cast<int>(fi / k);
        if (f < gate0_) return fact_sup_[fi] < 0 && fact_cost_[fi] == 0;
        const Gate& g = gates_.gates[f - gate0_];
        return g.formula->node_holds(g.node, store.get(ids[fi % k]));
    };
    while (!stack.empty()) {
        size_t fi = stack.back();
        stack.pop_back();
        if (fact_mark_[fi]) continue;
        fact_mark_[fi] = 1;
        if (static_cast<int>(fi / k) >= gate0_) {  // a gate: what reached it
            size_t g = fi / k - gate0_, s = fi % k;
            if (!gates_.gates[g].of().conj) {
                stack.push_back(gate_sup_[g * k + s]);
                continue;
            }
            for (int f : gate_in_[g]) stack.push_back(static_cast<size_t>(f) * k + s);
            continue;
        }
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
                starts_here = starts_here && initial(pi);
                stack.push_back(pi);
            }
        for (int c : u.cond) {
            size_t ci = static_cast<size_t>(c) * k + s;
            starts_here = starts_here && initial(ci);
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
