#include "plan_check.hpp"

#include "case_split.hpp"

#include <algorithm>
#include <map>

namespace pa {

long double BeliefInput::size(int W) const {
    if (!product) return static_cast<long double>(states.size() / W);
    long double n = 1;
    for (const Component& c : comps) n *= c.count(W);
    return n;
}

void BeliefInput::compose(const std::vector<int>& choice, Word* out, int W) const {
    for (int i = 0; i < W; ++i) out[i] = base[i];
    for (size_t c = 0; c < comps.size(); ++c) {
        const Word* ch = comps[c].choices.data() + static_cast<size_t>(choice[c]) * W;
        for (int i = 0; i < W; ++i) out[i] = (out[i] & ~comps[c].mask[i]) | ch[i];
    }
}

long first_failure(const Task& task, const std::vector<int>& plan, const Word* s0, std::vector<Word>& a,
                   std::vector<Word>& b, size_t last_step) {
    int W = task.W;
    std::copy(s0, s0 + W, a.begin());
    for (size_t t = 0; t < plan.size(); ++t) {
        const Action& act = task.actions[plan[t]];
        if (!holds(act.pre, a.data(), W)) return static_cast<long>(t);
        if (t >= last_step) return -1;
        apply_action(act, a.data(), b.data(), W);
        a.swap(b);
    }
    return holds(task.goal, a.data(), W) ? -1 : static_cast<long>(plan.size());
}

namespace {

int distance(const Word* a, const Word* b, int W) {
    int d = 0;
    for (int i = 0; i < W; ++i) d += __builtin_popcountll(a[i] ^ b[i]);
    return d;
}

// The first literal of a conjunction (the DNF's first term, a formula's and-root) false in s, or -1.
int false_literal(const Condition& c, const Word* s, int W) {
    if (c.formula) {
        const Formula::Node& root = c.formula->nodes[c.formula->root()];
        if (!root.conj) return -1;
        for (int f : root.pos)
            if (!test_bit(s, f)) return f;
        for (int f : root.neg)
            if (test_bit(s, f)) return f;
        return -1;
    }
    if (c.dnf.empty()) return -1;
    const Term& t = c.dnf[0];
    for (int i = 0; i < W; ++i) {
        Word bad = (t.pos[i] & ~s[i]) | (t.neg[i] & s[i]);
        if (bad) return i * 64 + __builtin_ctzll(bad);
    }
    return -1;
}

// One pass over the states. A failure's reason is (step, first false literal);
// for each reason (at most max_cex of them, in order of discovery) the failing
// state closest to the list's first state (where sampling starts) is taken:
// like the relevance check's counterexamples, each differs from the start as
// little as that failure allows, so each adds one new reason to plan for.
CheckResult check_listed(const Task& task, const Word* states, size_t n, const std::vector<int>& plan,
                         size_t max_cex, const Deadline& deadline) {
    CheckResult r;
    int W = task.W;
    std::vector<Word> a(W), b(W);
    std::map<long, std::pair<int, size_t>> best;  // reason -> (distance, state index)
    std::vector<long> order;
    for (size_t i = 0; i < n; ++i) {
        if ((i & 1023) == 1023 && deadline.passed()) {
            r.decided = false;
            return r;
        }
        const Word* s = states + i * W;
        long f = first_failure(task, plan, s, a, b);
        if (f < 0) continue;
        // a holds the state where the check at step f failed
        const Condition& c = f < static_cast<long>(plan.size()) ? task.actions[plan[f]].pre : task.goal;
        long reason = f * (task.nfluents + 1L) + false_literal(c, a.data(), W) + 1;
        int d = distance(s, states, W);
        auto it = best.find(reason);
        if (it == best.end()) {
            if (order.size() >= max_cex) continue;
            best[reason] = {d, i};
            order.push_back(reason);
        } else if (d < it->second.first) {
            it->second = {d, i};
        }
    }
    for (long k : order) {
        const Word* s = states + best[k].second * W;
        r.counterexamples.emplace_back(s, s + W);
    }
    return r;
}

CheckResult check_by_relevance(const Task& task, const BeliefInput& belief, const std::vector<int>& plan,
                               size_t max_cex, const Deadline& deadline, long double enumerate) {
    int W = task.W, n = task.nfluents;
    // rel[p]: initial fluents p's current value depends on
    std::vector<std::vector<Word>> rel(n, std::vector<Word>(W, 0));
    for (int p = 0; p < n; ++p) rel[p][p >> 6] |= Word(1) << (p & 63);
    std::map<std::vector<int>, size_t> group_of;  // component set -> group
    std::vector<std::vector<int>> groups;
    std::vector<size_t> group_last;  // last step a group's checks look at
    auto add_check = [&](const std::vector<Word>& fluents, size_t step) {
        std::vector<Word> dep(W, 0);
        for (int f : bits_of(fluents))
            for (int i = 0; i < W; ++i) dep[i] |= rel[f][i];
        std::vector<int> comps;
        for (size_t c = 0; c < belief.comps.size(); ++c)
            for (int i = 0; i < W; ++i)
                if (dep[i] & belief.comps[c].mask[i]) {
                    comps.push_back(static_cast<int>(c));
                    break;
                }
        auto it = group_of.find(comps);
        if (it == group_of.end()) {
            it = group_of.emplace(comps, groups.size()).first;
            groups.push_back(comps);
            group_last.push_back(step);
        }
        group_last[it->second] = std::max(group_last[it->second], step);
    };
    auto add_literal_checks = [&](const std::vector<int>& fluents, size_t step) {
        for (int f : fluents) {
            std::vector<Word> one(W, 0);
            one[f >> 6] |= Word(1) << (f & 63);
            add_check(one, step);
        }
    };
    // A conjunction is checked literal by literal, and a formula's and-root part by part;
    // a disjunction as a whole.
    auto add_checks = [&](const Condition& c, size_t step) {
        std::vector<Word> all(W, 0);
        if (c.formula) {
            const Formula& f = *c.formula;
            const Formula::Node& root = f.nodes[f.root()];
            if (!root.conj) {
                f.add_reads(f.root(), all);
                return add_check(all, step);
            }
            add_literal_checks(root.pos, step);
            add_literal_checks(root.neg, step);
            for (int k : root.kids) {
                std::vector<Word> part(W, 0);
                f.add_reads(k, part);
                add_check(part, step);
            }
            return;
        }
        for (const Term& t : c.dnf)
            for (int i = 0; i < W; ++i) all[i] |= t.pos[i] | t.neg[i];
        if (c.dnf.size() != 1) return add_check(all, step);
        add_literal_checks(bits_of(all), step);
    };
    for (size_t t = 0; t < plan.size(); ++t) {
        const Action& act = task.actions[plan[t]];
        add_checks(act.pre, t);
        // new dependencies of the fluents a touches, all computed from the old ones
        std::map<int, std::vector<Word>> updated;
        std::map<int, int> uncond;  // fluent -> 2 added unconditionally, 1 deleted unconditionally
        for (const Effect& e : act.effects) {
            bool unconditional = !e.cond;
            std::vector<Word> cdep(W, 0), touched(W);
            for (int i = 0; i < W; ++i) {
                unconditional = unconditional && !e.cpos[i] && !e.cneg[i];
                touched[i] = e.add[i] | e.del[i];
            }
            std::vector<Word> cm(W);
            for (int i = 0; i < W; ++i) cm[i] = e.cpos[i] | e.cneg[i];
            if (e.cond) e.cond->add_reads(e.cond->root(), cm);
            for (int f : bits_of(cm))
                for (int i = 0; i < W; ++i) cdep[i] |= rel[f][i];
            for (int p : bits_of(touched)) {
                auto& u = updated.try_emplace(p, std::vector<Word>(W, 0)).first->second;
                for (int i = 0; i < W; ++i) u[i] |= cdep[i];
                if (unconditional) {
                    bool adds = test_bit(e.add.data(), p);
                    int& k = uncond[p];
                    k = std::max(k, adds ? 2 : 1);
                }
            }
        }
        for (auto& [p, u] : updated) {
            int k = uncond.count(p) ? uncond[p] : 0;
            if (k == 2) {
                std::fill(rel[p].begin(), rel[p].end(), 0);  // constant true
                continue;
            }
            if (k == 0)
                for (int i = 0; i < W; ++i) u[i] |= rel[p][i];
            // k == 1: p = A; only the adders' conditions matter, a superset is still sound
            rel[p] = u;
        }
    }
    add_checks(task.goal, plan.size());

    CheckResult r;
    std::vector<Word> a(W), b(W), s(W);
    for (size_t gi = 0; gi < groups.size() && r.counterexamples.size() < max_cex; ++gi) {
        const std::vector<int>& cs = groups[gi];
        long double combos = 1;
        for (int c : cs) combos *= belief.comps[c].count(W);
        if (combos > enumerate) {
            // a group this large stands for many checks: it may give several counterexamples
            size_t want = max_cex - r.counterexamples.size();
            if (split_check(task, belief, plan, cs, group_last[gi], deadline, want, r.counterexamples) ==
                SplitVerdict::Undecided) {
                r.decided = false;
                return r;
            }
            continue;
        }
        std::vector<int> choice(belief.comps.size(), 0);
        long k = 0;
        while (true) {
            if ((++k & 1023) == 0 && deadline.passed()) {
                r.decided = false;
                return r;
            }
            belief.compose(choice, s.data(), W);
            if (first_failure(task, plan, s.data(), a, b, group_last[gi]) >= 0) {
                r.counterexamples.push_back(s);
                break;
            }
            size_t j = 0;
            for (; j < cs.size(); ++j) {
                if (++choice[cs[j]] < belief.comps[cs[j]].count(W)) break;
                choice[cs[j]] = 0;
            }
            if (j == cs.size()) break;
        }
    }
    return r;
}

}  // namespace

CheckResult check_plan(const Task& task, const BeliefInput& belief, const std::vector<int>& plan,
                       size_t max_cex, const Deadline& deadline, long double enumerate) {
    int W = task.W;
    if (!belief.product) return check_listed(task, belief.states.data(), belief.states.size() / W, plan, max_cex, deadline);
    // one counterexample per failing group of checks, diverse ones
    return check_by_relevance(task, belief, plan, max_cex, deadline, enumerate);
}

}  // namespace pa
