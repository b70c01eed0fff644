#include "case_split.hpp"

#include "plan_check.hpp"

namespace pa {
namespace {

enum class Truth { False, True, Unknown };

// The simulation's state: lo = fluents surely true, hi = fluents possibly true
// (lo within hi); an unknown fluent (in hi, not in lo) has a row of dependencies:
// the open components (bits over the local numbering) its value comes from.
class TriSim {
public:
    TriSim(const Task& t, const BeliefInput& b, const std::vector<int>& open)
        : task_(t), belief_(b), open_(open), W_(t.W), Wc_((static_cast<int>(open.size()) + 63) / 64) {
        fixed_.assign(W_, 0);
        std::vector<int> zero(b.comps.size(), 0);
        b.compose(zero, fixed_.data(), W_);
        for (int c : open) {
            const Component& comp = b.comps[c];
            std::vector<Word> all(W_, ~Word(0)), any(W_, 0);
            for (int k = 0; k < comp.count(W_); ++k)
                for (int i = 0; i < W_; ++i) {
                    all[i] &= comp.choices[static_cast<size_t>(k) * W_ + i];
                    any[i] |= comp.choices[static_cast<size_t>(k) * W_ + i];
                }
            and_.push_back(std::move(all));
            or_.push_back(std::move(any));
        }
        row_of_.assign(t.nfluents, -1);
        slot_.assign(t.nfluents, -1);
        lo_.resize(W_);
        hi_.resize(W_);
        nlo_.resize(W_);
        nhi_.resize(W_);
        for (auto* v : {&add_def_, &add_may_, &del_def_, &del_may_}) v->resize(W_);
    }

    // Simulate from the partial choice (choice[local] = index, or -1 for open) up
    // to last_step. Unknown: deps holds the open components the first unknown check reads.
    Truth run(const std::vector<int>& plan, const std::vector<int>& choice, size_t last_step, std::vector<Word>& deps) {
        start(choice);
        for (size_t t = 0; t < plan.size(); ++t) {
            const Action& act = task_.actions[plan[t]];
            Truth pre = cond_truth(act.pre, deps);
            if (pre != Truth::True) return pre;
            if (t >= last_step) return Truth::True;
            step(act);
        }
        return cond_truth(task_.goal, deps);
    }

    int words() const { return Wc_; }

private:
    Word* row(int f) {
        if (row_of_[f] < 0) {
            row_of_[f] = static_cast<int>(rows_.size() / Wc_);
            rows_.resize(rows_.size() + Wc_, 0);
        }
        return rows_.data() + static_cast<size_t>(row_of_[f]) * Wc_;
    }

    void start(const std::vector<int>& choice) {
        lo_ = fixed_;
        hi_ = fixed_;
        for (size_t li = 0; li < open_.size(); ++li) {
            const Component& comp = belief_.comps[open_[li]];
            const Word* a = choice[li] >= 0 ? comp.choices.data() + static_cast<size_t>(choice[li]) * W_ : and_[li].data();
            const Word* o = choice[li] >= 0 ? a : or_[li].data();
            for (int i = 0; i < W_; ++i) {
                lo_[i] = (lo_[i] & ~comp.mask[i]) | a[i];
                hi_[i] = (hi_[i] & ~comp.mask[i]) | o[i];
            }
            if (choice[li] >= 0) continue;
            for (int i = 0; i < W_; ++i)
                for (Word w = o[i] & ~a[i]; w; w &= w - 1) {
                    Word* r = row(i * 64 + __builtin_ctzll(w));
                    for (int j = 0; j < Wc_; ++j) r[j] = 0;
                    r[li >> 6] |= Word(1) << (li & 63);
                }
        }
    }

    Truth term_truth(const std::vector<Word>& pos, const std::vector<Word>& neg) const {
        bool sure = true;
        for (int i = 0; i < W_; ++i) {
            if ((pos[i] & ~hi_[i]) || (neg[i] & lo_[i])) return Truth::False;
            if ((pos[i] & ~lo_[i]) || (neg[i] & hi_[i])) sure = false;
        }
        return sure ? Truth::True : Truth::Unknown;
    }

    // deps |= the rows of the unknown fluents that the term reads
    void term_deps(const std::vector<Word>& pos, const std::vector<Word>& neg, std::vector<Word>& deps) {
        for (int i = 0; i < W_; ++i)
            for (Word w = (pos[i] | neg[i]) & hi_[i] & ~lo_[i]; w; w &= w - 1) {
                const Word* r = row(i * 64 + __builtin_ctzll(w));
                for (int j = 0; j < Wc_; ++j) deps[j] |= r[j];
            }
    }

    Truth dnf_truth(const std::vector<Term>& dnf, std::vector<Word>& deps) {
        bool unknown = false;
        for (const Term& t : dnf) {
            Truth v = term_truth(t.pos, t.neg);
            if (v == Truth::True) return v;
            unknown = unknown || v == Truth::Unknown;
        }
        if (!unknown) return Truth::False;
        deps.assign(Wc_, 0);
        for (const Term& t : dnf)
            if (term_truth(t.pos, t.neg) == Truth::Unknown) term_deps(t.pos, t.neg, deps);
        return Truth::Unknown;
    }

    Truth literal(int f, bool positive) const {
        bool sure = test_bit(lo_.data(), f), maybe = test_bit(hi_.data(), f);
        if (sure == maybe) return sure == positive ? Truth::True : Truth::False;
        return Truth::Unknown;
    }

    // Kleene's three-valued and/or over the formula's tree.
    Truth node_truth(const Formula& fm, int i) const {
        const Formula::Node& n = fm.nodes[i];
        const Truth stop = n.conj ? Truth::False : Truth::True;
        bool unknown = false;
        auto see = [&](Truth v) {
            unknown = unknown || v == Truth::Unknown;
            return v == stop;
        };
        for (int f : n.pos)
            if (see(literal(f, true))) return stop;
        for (int f : n.neg)
            if (see(literal(f, false))) return stop;
        for (int k : n.kids)
            if (see(node_truth(fm, k))) return stop;
        return unknown ? Truth::Unknown : (n.conj ? Truth::True : Truth::False);
    }

    // deps |= the rows of the unknown fluents the formula reads (more than the
    // unknown check needs at worst, which only widens the components split on)
    void formula_deps(const Formula& fm, std::vector<Word>& deps) {
        std::vector<Word> reads(W_, 0), none(W_, 0);
        fm.add_reads(fm.root(), reads);
        term_deps(reads, none, deps);
    }

    Truth cond_truth(const Condition& c, std::vector<Word>& deps) {
        if (!c.formula) return dnf_truth(c.dnf, deps);
        Truth v = node_truth(*c.formula, c.formula->root());
        if (v == Truth::Unknown) {
            deps.assign(Wc_, 0);
            formula_deps(*c.formula, deps);
        }
        return v;
    }

    Truth effect_truth(const Effect& ef) const {
        return ef.cond ? node_truth(*ef.cond, ef.cond->root()) : term_truth(ef.cpos, ef.cneg);
    }

    // p' = (p and no delete fires) or an add fires; an effect whose condition is
    // unknown may fire, and what it touches takes the condition's dependencies.
    void step(const Action& act) {
        for (auto* v : {&add_def_, &add_may_, &del_def_, &del_may_}) std::fill(v->begin(), v->end(), 0);
        unsure_.clear();
        for (size_t e = 0; e < act.effects.size(); ++e) {
            const Effect& ef = act.effects[e];
            Truth c = effect_truth(ef);
            if (c == Truth::False) continue;
            for (int i = 0; i < W_; ++i) {
                add_may_[i] |= ef.add[i];
                del_may_[i] |= ef.del[i];
                if (c == Truth::True) {
                    add_def_[i] |= ef.add[i];
                    del_def_[i] |= ef.del[i];
                }
            }
            if (c == Truth::Unknown) unsure_.push_back(static_cast<int>(e));
        }
        for (int i = 0; i < W_; ++i) {
            nlo_[i] = add_def_[i] | (lo_[i] & ~del_may_[i]);
            nhi_[i] = add_may_[i] | (hi_[i] & ~del_def_[i]);
        }
        // new rows of the fluents an unsure effect leaves unknown, all read before any is written
        touched_.clear();
        scratch_.clear();
        std::vector<Word> cdep(Wc_);
        for (int e : unsure_) {
            const Effect& ef = act.effects[e];
            std::fill(cdep.begin(), cdep.end(), 0);
            if (ef.cond) formula_deps(*ef.cond, cdep);
            else term_deps(ef.cpos, ef.cneg, cdep);
            for (int i = 0; i < W_; ++i)
                for (Word w = (ef.add[i] | ef.del[i]) & nhi_[i] & ~nlo_[i]; w; w &= w - 1) {
                    int p = i * 64 + __builtin_ctzll(w);
                    if (slot_[p] < 0) {
                        slot_[p] = static_cast<int>(touched_.size());
                        touched_.push_back(p);
                        scratch_.resize(scratch_.size() + Wc_, 0);
                        bool keeps_own = (hi_[i] & ~lo_[i] & ~del_def_[i]) >> (p & 63) & 1;
                        if (keeps_own) {
                            const Word* r = row(p);
                            for (int j = 0; j < Wc_; ++j) scratch_[scratch_.size() - Wc_ + j] = r[j];
                        }
                    }
                    Word* s = scratch_.data() + static_cast<size_t>(slot_[p]) * Wc_;
                    for (int j = 0; j < Wc_; ++j) s[j] |= cdep[j];
                }
        }
        for (size_t k = 0; k < touched_.size(); ++k) {
            Word* r = row(touched_[k]);
            for (int j = 0; j < Wc_; ++j) r[j] = scratch_[k * Wc_ + j];
            slot_[touched_[k]] = -1;
        }
        lo_.swap(nlo_);
        hi_.swap(nhi_);
    }

    const Task& task_;
    const BeliefInput& belief_;
    const std::vector<int>& open_;
    int W_, Wc_;
    std::vector<Word> fixed_;                  // base with every component at its first choice
    std::vector<std::vector<Word>> and_, or_;  // per open component: bits true in all / some choices
    std::vector<Word> lo_, hi_, nlo_, nhi_, add_def_, add_may_, del_def_, del_may_;
    std::vector<int> row_of_;  // fluent -> its row in rows_ (meaningful while the fluent is unknown)
    std::vector<Word> rows_;
    std::vector<int> unsure_, touched_, slot_;
    std::vector<Word> scratch_;
};

// The k-th choice tried: 1, 2, ..., n-1 and the first (0) last, as the first
// choices of all components make the sample's first state, which the plan passes.
int nth_choice(int k, int n) { return k + 1 < n ? k + 1 : 0; }

}  // namespace

SplitVerdict split_check(const Task& task, const BeliefInput& belief, const std::vector<int>& plan,
                         const std::vector<int>& open, size_t last_step, const Deadline& deadline, size_t want,
                         std::vector<std::vector<Word>>& counterexamples) {
    const int W = task.W;
    TriSim sim(task, belief, open);
    std::vector<int> choice(open.size(), -1);  // per open component: its choice, or -1
    struct Frame {
        int li, k;
    };
    std::vector<Frame> stack;
    std::vector<Word> deps, a(W), b(W), s(W);
    std::vector<int> full(belief.comps.size(), 0);
    long nodes = 0;
    size_t found = 0;
    while (true) {
        if ((++nodes & 15) == 0 && deadline.passed()) return SplitVerdict::Undecided;
        Truth v = sim.run(plan, choice, last_step, deps);
        if (v == Truth::False) {
            // every completion fails; take the one with the other open components at their first choice
            for (size_t li = 0; li < open.size(); ++li) full[open[li]] = std::max(choice[li], 0);
            belief.compose(full, s.data(), W);
            if (first_failure(task, plan, s.data(), a, b, last_step) >= 0) {
                counterexamples.push_back(s);
                if (++found >= want) return SplitVerdict::Fails;
                v = Truth::True;  // done with this branch: the next one may fail for another reason
            } else {
                v = Truth::Unknown;  // cannot happen (the simulation is sound); split on rather than trust it
                deps.assign(sim.words(), ~Word(0));
            }
        }
        int pick = -1;
        if (v == Truth::Unknown) {
            for (size_t li = 0; li < open.size() && pick < 0; ++li)
                if (choice[li] < 0 && (deps[li >> 6] >> (li & 63) & 1)) pick = static_cast<int>(li);
            for (size_t li = 0; li < open.size() && pick < 0; ++li)  // (deps name only open ones; in case)
                if (choice[li] < 0) pick = static_cast<int>(li);
            if (pick < 0) {  // every component chosen: the state is known, the simulation exact
                for (size_t li = 0; li < open.size(); ++li) full[open[li]] = choice[li];
                belief.compose(full, s.data(), W);
                if (first_failure(task, plan, s.data(), a, b, last_step) >= 0) {
                    counterexamples.push_back(s);
                    if (++found >= want) return SplitVerdict::Fails;
                }
            }
        }
        if (pick >= 0) {
            stack.push_back({pick, 0});
            choice[pick] = nth_choice(0, belief.comps[open[pick]].count(W));
            continue;
        }
        // holds here (or nothing left to split, which the exact leaf decides): next branch
        while (!stack.empty()) {
            Frame& f = stack.back();
            int n = belief.comps[open[f.li]].count(W);
            if (++f.k < n) {
                choice[f.li] = nth_choice(f.k, n);
                break;
            }
            choice[f.li] = -1;
            stack.pop_back();
        }
        if (stack.empty()) return found ? SplitVerdict::Fails : SplitVerdict::Holds;
    }
}

}  // namespace pa
