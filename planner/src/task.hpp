// The ground task as the Python side writes it (format "proassist-task 1" or 2,
// docs/native-planner.md): fluents, actions with preconditions and conditional
// effects, costs, a goal. A condition is a DNF, or (version 2) a formula where
// its DNF would be too large. States are fixed-width bitsets of W 64-bit words;
// every mask in the task has the same width.
#pragma once
#include <cstdint>
#include <istream>
#include <memory>
#include <string>
#include <vector>

namespace pa {

using Word = uint64_t;

inline bool test_bit(const Word* s, int f) { return (s[f >> 6] >> (f & 63)) & 1; }

struct Term {  // a conjunction: all of pos true, all of neg false
    std::vector<Word> pos, neg;
};

// An and/or tree over literals (negation normal form; proassist/ground/formula.py),
// its nodes in postfix order: kids before their parent, the root last.
struct Formula {
    struct Node {
        bool conj;                  // and-node: every literal and kid holds; or-node: some one does
        std::vector<int> pos, neg;  // literals: fluents true, fluents false
        std::vector<int> kids;      // node indices
    };
    std::vector<Node> nodes;
    int root() const { return static_cast<int>(nodes.size()) - 1; }
    bool holds(const Word* s) const { return node_holds(root(), s); }
    bool node_holds(int i, const Word* s) const {
        const Node& n = nodes[i];
        if (n.conj) {
            for (int f : n.pos)
                if (!test_bit(s, f)) return false;
            for (int f : n.neg)
                if (test_bit(s, f)) return false;
            for (int k : n.kids)
                if (!node_holds(k, s)) return false;
            return true;
        }
        for (int f : n.pos)
            if (test_bit(s, f)) return true;
        for (int f : n.neg)
            if (!test_bit(s, f)) return true;
        for (int k : n.kids)
            if (node_holds(k, s)) return true;
        return false;
    }
    // ORs into m (W words) the fluents node i reads.
    void add_reads(int i, std::vector<Word>& m) const;
};

// A DNF (the fast case, used when formula is empty; no terms = false) or a formula.
struct Condition {
    std::vector<Term> dnf;
    std::shared_ptr<const Formula> formula;
};

struct Effect {  // fires when its condition holds in the state before the action
    std::vector<Word> cpos, cneg, add, del;
    std::shared_ptr<const Formula> cond;  // if set, the condition (cpos and cneg are 0)
};

struct Action {
    std::string name;
    double cost = 1.0;
    Condition pre;
    std::vector<Effect> effects;
};

struct Task {
    int nfluents = 0;
    int W = 1;  // words per state
    std::vector<std::string> fluents;
    std::vector<Action> actions;
    Condition goal;
};

// Throws std::runtime_error ("task line N: ...", one line) on any input that is
// not exactly the format: every count, mask, cost and keyword is checked
// (fields.hpp), so a task that loads never indexes past its fluents.
Task read_task(std::istream& in);

inline bool term_holds(const Term& t, const Word* s, int W) {
    for (int i = 0; i < W; ++i)
        if ((s[i] & t.pos[i]) != t.pos[i] || (s[i] & t.neg[i])) return false;
    return true;
}

inline bool dnf_holds(const std::vector<Term>& d, const Word* s, int W) {
    for (const Term& t : d)
        if (term_holds(t, s, W)) return true;
    return false;
}

inline bool holds(const Condition& c, const Word* s, int W) {
    return c.formula ? c.formula->holds(s) : dnf_holds(c.dnf, s, W);
}

// Γ(s, a): effects read s; deletes apply before adds. out may not alias s.
inline void apply_action(const Action& a, const Word* s, Word* out, int W) {
    Word addbuf[64], delbuf[64];
    std::vector<Word> big;
    Word *add = addbuf, *del = delbuf;
    if (W > 64) {
        big.assign(2 * W, 0);
        add = big.data();
        del = big.data() + W;
    } else {
        for (int i = 0; i < W; ++i) add[i] = del[i] = 0;
    }
    for (const Effect& e : a.effects) {
        bool fires = true;
        for (int i = 0; i < W && fires; ++i)
            if ((s[i] & e.cpos[i]) != e.cpos[i] || (s[i] & e.cneg[i])) fires = false;
        if (!fires || (e.cond && !e.cond->holds(s))) continue;
        for (int i = 0; i < W; ++i) {
            add[i] |= e.add[i];
            del[i] |= e.del[i];
        }
    }
    for (int i = 0; i < W; ++i) out[i] = (s[i] & ~del[i]) | add[i];
}

// Indices of the set bits of a mask.
std::vector<int> bits_of(const std::vector<Word>& m);

}  // namespace pa
