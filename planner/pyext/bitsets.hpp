// Shared by the kernels that work on whole states (belief_space_kernel.cpp,
// hstar_kernel.cpp): states as bit sets of a fixed number of words, the table that numbers
// them, and ground actions over them (ground/task.py's GroundAction: a DNF precondition,
// conditional effects that read the state before the action, deletes before adds).
#pragma once
#include "kernels.hpp"

#include <cstdint>
#include <cstring>
#include <vector>

namespace pa_kernels {

using Word = std::uint64_t;
using Words = std::vector<Word>;
const std::uint32_t NONE = 0xFFFFFFFFu;

inline Word mix(Word h) {
    h ^= h >> 33;
    h *= 0xff51afd7ed558ccdULL;
    h ^= h >> 33;
    h *= 0xc4ceb9fe1a85ec53ULL;
    return h ^ (h >> 33);
}

// States numbered in the order first met, in an open-addressing table.
struct StateTable {
    int words = 1;
    Words bits;  // state k at bits[k * words]
    std::vector<std::uint32_t> slots = std::vector<std::uint32_t>(1024, NONE);
    std::uint32_t count = 0;

    const Word* state(std::uint32_t k) const { return bits.data() + std::size_t(k) * words; }

    Word hash(const Word* s) const {
        Word h = 0x9e3779b97f4a7c15ULL;
        for (int w = 0; w < words; ++w) h = mix(h ^ s[w]) + w;
        return h;
    }

    void clear() {
        bits.clear();
        slots.assign(1024, NONE);
        count = 0;
    }

    // the number of s, or NONE
    std::uint32_t find(const Word* s) const {
        std::size_t m = slots.size() - 1;
        for (std::size_t i = hash(s) & m; slots[i] != NONE; i = (i + 1) & m)
            if (std::memcmp(state(slots[i]), s, words * sizeof(Word)) == 0) return slots[i];
        return NONE;
    }

    // The number of s (which must not point into bits), numbering it if new.
    std::uint32_t intern(const Word* s) {
        std::size_t m = slots.size() - 1;
        std::size_t i = hash(s) & m;
        for (; slots[i] != NONE; i = (i + 1) & m)
            if (std::memcmp(state(slots[i]), s, words * sizeof(Word)) == 0) return slots[i];
        if (count == NONE - 1) throw std::bad_alloc();
        bits.insert(bits.end(), s, s + words);
        slots[i] = count++;
        if (std::size_t(count) * 2 > slots.size()) {
            slots.assign(slots.size() * 2, NONE);
            m = slots.size() - 1;
            for (std::uint32_t k = 0; k < count; ++k) {
                std::size_t j = hash(state(k)) & m;
                while (slots[j] != NONE) j = (j + 1) & m;
                slots[j] = k;
            }
        }
        return count - 1;
    }
};

struct Conj {
    Words pos, neg;
};

struct Effect {
    Words cond_pos, cond_neg, add, del;
};

struct Action {
    std::vector<Conj> pre;  // a DNF
    std::vector<Effect> effects;
};

inline bool holds(const Conj& c, const Word* s, int words) {
    for (int w = 0; w < words; ++w)
        if ((s[w] & c.pos[w]) != c.pos[w] || (s[w] & c.neg[w])) return false;
    return true;
}

inline bool holds(const std::vector<Conj>& dnf, const Word* s, int words) {
    for (const Conj& c : dnf)
        if (holds(c, s, words)) return true;
    return false;
}

// act's successor of s into out (words long; not s itself), with del as scratch
inline void apply(const Action& act, const Word* s, int words, Word* out, Word* del) {
    std::fill(out, out + words, 0);
    std::fill(del, del + words, 0);
    for (const Effect& e : act.effects) {
        bool fires = true;
        for (int w = 0; w < words && fires; ++w)
            fires = (s[w] & e.cond_pos[w]) == e.cond_pos[w] && !(s[w] & e.cond_neg[w]);
        if (!fires) continue;
        for (int w = 0; w < words; ++w) {
            out[w] |= e.add[w];
            del[w] |= e.del[w];
        }
    }
    for (int w = 0; w < words; ++w) out[w] = (s[w] & ~del[w]) | out[w];
}

// little-endian bytes of at most nbytes into words; false with a Python error set
inline bool read_words(PyObject* x, Words& out, int words, int nbytes) {
    char* raw;
    Py_ssize_t len;
    if (PyBytes_AsStringAndSize(x, &raw, &len) < 0) return false;
    if (len > nbytes) {
        PyErr_SetString(PyExc_ValueError, "a mask longer than a state");
        return false;
    }
    out.assign(words, 0);
    std::memcpy(out.data(), raw, len);
    return true;
}

inline bool read_dnf(PyObject* seq, std::vector<Conj>& out, int words, int nbytes) {
    return read_seq(seq, out, "pre", [&](PyObject* c, Conj& conj) {
        PyObject *p, *n;
        return PyArg_ParseTuple(c, "OO", &p, &n) && read_words(p, conj.pos, words, nbytes) &&
               read_words(n, conj.neg, words, nbytes);
    });
}

// (pre: [(pos, neg)], effects: [(cond_pos, cond_neg, add, delete)]), each mask as bytes
inline bool read_action(PyObject* pre, PyObject* effects, Action& act, int words, int nbytes) {
    auto w = [&](PyObject* x, Words& out) { return read_words(x, out, words, nbytes); };
    return read_dnf(pre, act.pre, words, nbytes) &&
           read_seq(effects, act.effects, "effects", [&](PyObject* e, Effect& eff) {
               PyObject *cp, *cn, *ad, *de;
               return PyArg_ParseTuple(e, "OOOO", &cp, &cn, &ad, &de) && w(cp, eff.cond_pos) &&
                      w(cn, eff.cond_neg) && w(ad, eff.add) && w(de, eff.del);
           });
}

// Python int <-> words (through int.to_bytes and int.from_bytes: the public API)
inline bool int_to_words(PyObject* x, Word* out, int words, int nbytes) {
    if (!PyLong_Check(x)) {
        PyErr_SetString(PyExc_TypeError, "a state is an int");
        return false;
    }
    PyObject* raw = PyObject_CallMethod(x, "to_bytes", "ns", Py_ssize_t(nbytes), "little");
    if (!raw) return false;
    std::fill(out, out + words, 0);
    std::memcpy(out, PyBytes_AS_STRING(raw), nbytes);
    Py_DECREF(raw);
    return true;
}

inline PyObject* words_to_int(const Word* s, int nbytes) {
    return PyObject_CallMethod(reinterpret_cast<PyObject*>(&PyLong_Type), "from_bytes", "y#s",
                               reinterpret_cast<const char*>(s), Py_ssize_t(nbytes), "little");
}

}  // namespace pa_kernels
