// The ground task as the Python side writes it (format "proassist-task 1",
// docs/native-planner.md): fluents, actions with DNF preconditions and
// conditional effects, costs, a DNF goal. States are fixed-width bitsets of
// W 64-bit words; every mask in the task has the same width.
#pragma once
#include <cstdint>
#include <istream>
#include <string>
#include <vector>

namespace pa {

using Word = uint64_t;

struct Term {  // a conjunction: all of pos true, all of neg false
    std::vector<Word> pos, neg;
};

struct Effect {  // fires when its condition holds in the state before the action
    std::vector<Word> cpos, cneg, add, del;
};

struct Action {
    std::string name;
    double cost = 1.0;
    std::vector<Term> pre;  // DNF; empty = never applicable
    std::vector<Effect> effects;
};

struct Task {
    int nfluents = 0;
    int W = 1;  // words per state
    std::vector<std::string> fluents;
    std::vector<Action> actions;
    std::vector<Term> goal;  // DNF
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
        if (!fires) continue;
        for (int i = 0; i < W; ++i) {
            add[i] |= e.add[i];
            del[i] |= e.del[i];
        }
    }
    for (int i = 0; i < W; ++i) out[i] = (s[i] & ~del[i]) | add[i];
}

inline bool test_bit(const Word* s, int f) { return (s[f >> 6] >> (f & 63)) & 1; }

// Indices of the set bits of a mask.
std::vector<int> bits_of(const std::vector<Word>& m);

}  // namespace pa
